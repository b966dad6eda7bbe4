import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readEntry, readPose3, readPose2, readMargin, ReadError, KINDS } from '../src/readers.js';

const part3 = {
  name: 'tetrahedron',
  vertices: [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
    [0, 0, 0],
  ],
  faces: [
    [0, 1, 2],
    [0, 3, 1],
    [0, 2, 3],
    [1, 3, 2],
  ],
};
const I = { rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], translation: [0, 0, 0] };
const gripper = { grid: 5, pitch: 1, heights: 10, height_step: 1, pin_radius: 0.25 };

function grasp(margin) {
  return {
    bottom_face: 0,
    pin_faces: [1, 2, 3],
    pins: [[0, 0, 0], [1, 0, 2], [0, 1, 1]],
    pin_tips: [[0, 0, 2], [1, 0, 0], [0, 1, 1]],
    jaw_separation: 2,
    pose: I,
    contacts: [[0, 0, 1.75], [1, 0, 0.25], [0, 1, 0.75]],
    equilibrium_weights: [0.2, 0.2, 0.2, 0.1, 0.2, 0.1],
    immobility_margin: margin,
  };
}

test('poses follow the conventions', () => {
  const p = readPose3({ rotation: [[0, -1, 0], [1, 0, 0], [0, 0, 1]], translation: [1, 2, 3] });
  assert.deepEqual(p.R[0], [0, -1, 0]);
  assert.deepEqual(p.t, [1, 2, 3]);
  assert.deepEqual(readPose2({ theta: 0.5, translation: [3, 4] }), { theta: 0.5, t: [3, 4] });
  assert.throws(() => readPose3({ rotation: [[1, 0, 0]], translation: [0, 0, 0] }), ReadError);
  assert.throws(() => readPose2({ theta: 'x', translation: [0, 0] }), ReadError);
});

test('grasp margins are read with the conventions\' sign (positive when immobile)', () => {
  assert.equal(readMargin(0.5), 0.5);
  assert.throws(() => readMargin(null), ReadError);
  const typed = readEntry({ kind: 'grasp', source: 'b.json', result: { schema_version: 1, command: 'grasp', part: part3, gripper, grasps: [grasp(0.3)] } });
  assert.equal(typed.items[0].margin, 0.3);
  assert.equal(typed.source, 'b.json');
  assert.equal(typed.items[0].ics, null);
  assert.throws(() => readEntry({ kind: 'grasp', result: { part: part3, gripper, grasps: null } }), /count-only/);
});

test('ICS slices from extra are read with their grasp', () => {
  const ics = {
    theta0: 0.1,
    delta0: 2,
    delta_star: 2.5,
    theta_range: [-0.2, 0.4],
    reference: [0.3, 0.3],
    slices: [
      { theta: -0.2, triangle: [[0.3, 0.3], [0.3, 0.3], [0.3, 0.3]] },
      { theta: 0.4, triangle: [[0.3, 0.3], [0.3, 0.3], [0.3, 0.3]] },
    ],
  };
  const m = readEntry({ kind: 'grasp', result: { part: part3, gripper, grasps: [grasp(-1), grasp(-2)] }, extra: { ics: [ics, null] } });
  assert.equal(m.items[0].ics.deltaStar, 2.5);
  assert.equal(m.items[0].ics.slices.length, 2);
  assert.equal(m.items[1].ics, null);
});

const polygon = { name: 'tri', kind: 'polygon', vertices: [[0, 0], [2, 0], [0, 2]] };
const pose = (x, y, theta) => ({ theta, translation: [x, y] });

test('robot plans: the typed robots report', () => {
  const step = { robot: 0, group: 0, motion: 'line', from: [0, -2], to: [0, -1], pose_after: pose(0, 0, 0) };
  const plan = {
    schema_version: 1,
    command: 'robots plan',
    part: polygon,
    robots: { robot_radius: 0.5 },
    start: pose(0, 0, 0),
    final_pose: pose(0, 0, 0),
    robots_start: [[0, -2], [2, 2], [-1, 1]],
    robots_final: [[0, -1], [1.5, 2.3], [-1, 1]],
    steps: [step, { robot: 1, group: 1, motion: 'arc', center: [0, -1], angle: 0.2, from: [2, 2], to: [1.5, 2.3], pose_after: null }],
    roles: [],
  };
  const a = readEntry({ kind: 'robots plan', result: plan, extra: { obstacles: [[[5, 5], [6, 5], [6, 6]]] } });
  assert.equal(a.radius, 0.5);
  assert.equal(a.part.dim, 2);
  assert.deepEqual(a.part.faces[2], [2, 0]);
  assert.equal(a.steps[1].motion, 'arc');
  assert.equal(a.steps[1].poseAfter, null);
  assert.equal(a.steps[1].group, 1);
  assert.deepEqual(a.obstacles[0][2], [6, 6]);
  assert.deepEqual(a.robotsFinal[1], [1.5, 2.3]);
  const bad = (steps) => readEntry({ kind: 'robots plan', result: { ...plan, steps } });
  assert.throws(() => bad([{ ...step, motion: 'jump' }]), /neither "line" nor "arc"/);
  assert.throws(() => bad([{ ...step, group: undefined }]), /steps\[0\]\.group/);
  assert.throws(() => bad([{ ...step, group: 1 }, step]), /groups must not decrease/);
  // The old untyped shape (robot_radius at the top) is refused.
  assert.throws(() => readEntry({ kind: 'robots plan', result: { ...plan, robots: undefined, robot_radius: 0.5 } }), /robots/);
});

const micad = {
  edges: [0, 1, 2],
  radius: 0.2,
  case: 'concurrent',
  immobilizing: [[1, -0.5], [1.5, 1.5], [-0.5, 1]],
  centers: [[1, -0.4], [1.4, 1.4], [-0.4, 1]],
  concurrency_point: [0.6, 0.6],
  capture_distances: [1, 2, 3],
};

test('MICaD results: the chosen triple and the listed ones with their envelopes', () => {
  // The chosen triple is flattened into the result.
  const result = { command: 'robots micad', part: polygon, robots: { robot_radius: 0.1 }, ...micad, triples: [{ edges: [0, 1, 2], radius: 0.2 }, { edges: [0, 2, 1], radius: null }] };
  const m = readEntry({ kind: 'robots micad', result, extra: { micads: [{ ...micad, envelope: [[[0, 0], [1, 0], [0, 1]]] }] } });
  assert.equal(m.items.length, 1);
  assert.equal(m.items[0].rho, 0.2);
  assert.equal(m.items[0].envelope.length, 1);
  assert.equal(m.triples, 2);
  assert.equal(m.withoutDiscs, 1);
  // Without extra (a folder written by hand): the result's own triple.
  assert.equal(readEntry({ kind: 'robots micad', result }).items[0].envelope.length, 0);
  assert.throws(() => readEntry({ kind: 'robots micad', result: { ...result, centers: [[0, 0]] } }), /centers: expected 3/);
});

test('navigations: groups of three motions with the groups from extra', () => {
  const steps = [0, 1, 2].map((i) => ({ robot: i, group: 0, motion: 'line', from: micad.immobilizing[i], to: micad.centers[i], step_size: 0.5, pose_after: null }));
  const result = {
    command: 'robots navigate',
    part: polygon,
    robots: { robot_radius: 0.1 },
    micad,
    path: [pose(0, 0, 0), pose(1, 0, 0)],
    final_pose: pose(1, 0, 0),
    robots_start: micad.immobilizing,
    robots_final: micad.centers,
    steps,
    counts: { obstacles: 2, halvings: 3 },
  };
  const group = { s: 0, hold: pose(0, 0, 0), next: pose(0.5, 0, 0), envelope: { method: 'discs', outlines: [[[0, 0], [1, 0], [0, 1]]] } };
  const m = readEntry({ kind: 'robots navigate', result, extra: { follow: { groups: [group] } } });
  assert.equal(m.groups.length, 1);
  assert.equal(m.startImmobilized, true);
  assert.equal(m.steps[2].stepSize, 0.5);
  assert.equal(m.obstaclesAvoided, 2);
  assert.equal(m.halvings, 3);
  assert.deepEqual(m.groups[0].next.t, [0.5, 0]);
  assert.throws(() => readEntry({ kind: 'robots navigate', result, extra: { follow: { groups: [group, group] } } }), /2 groups for 1/);
  assert.throws(() => readEntry({ kind: 'robots follow', result, extra: {} }), /follow/);
});

test('jamming results: the range and the contact configurations from extra', () => {
  const result = {
    command: 'jamming',
    part: polygon,
    friction: { friction_angle: 0.3, robot_radius: 0.1, force_ratio: null },
    edges: [0, 1, 2],
    robots: micad.immobilizing,
    direction: 1.2,
    theta_cw: -0.1,
    theta_ccw: 0.2,
    method: 'rule',
    ics_range: [-0.3, 0.4],
    sweep_parameter: 'direction',
    sweep: [{ parameter: 1, theta_cw: -0.1, theta_ccw: 0.1 }],
  };
  const c = { theta: 0, jams: true, delta: 0, translation: [0, 0], robots: micad.immobilizing, contacts: micad.centers, normals: [[0, 1], [-1, 0], [1, 0]] };
  const m = readEntry({ kind: 'jamming', result, extra: { jamming: { contacts: [c] } } });
  assert.equal(m.range.cw, -0.1);
  assert.deepEqual(m.range.ics, [-0.3, 0.4]);
  assert.equal(m.friction.forceRatio, null);
  assert.equal(m.sweep.rows[0].ccw, 0.1);
  assert.equal(m.contacts[0].jams, true);
  assert.throws(() => readEntry({ kind: 'jamming', result, extra: { jamming: { contacts: [] } } }), /empty/);
  assert.throws(() => readEntry({ kind: 'jamming', result: { ...result, theta_cw: 'x' }, extra: { jamming: { contacts: [c] } } }), /theta_cw/);
});

test('unknown kinds and count-only results are refused', () => {
  assert.throws(() => readEntry({ kind: 'jamming four-robots', result: {} }), /unknown kind/);
  assert.throws(() => readEntry({ kind: 'fixture', result: { part: part3, fixture: {} } }), /count-only/);
  assert.ok(KINDS.includes('robots plan') && KINDS.includes('jamming'));
});

test('manipulation configs with a flat or nested pose', () => {
  const cfg = { bottom_face: 0, x: 1, y: 2, theta: 0, ...I };
  const nested = { bottom_face: 0, x: 1, y: 2, theta: 0, pose: I };
  const res = (c) => ({
    part: part3,
    gripper,
    from: { config: c },
    plan: [{ node: 0, pins: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], close_to: 1, open_to: 1.5, pose_after: c }],
  });
  assert.deepEqual(readEntry({ kind: 'manipulate', result: res(cfg) }).steps[0].config.pose.t, [0, 0, 0]);
  assert.deepEqual(readEntry({ kind: 'manipulate', result: res(nested) }).steps[0].config.pose.t, [0, 0, 0]);
  assert.throws(() => readEntry({ kind: 'manipulate', result: { ...res(cfg), plan: null } }), /no plan/);
});
