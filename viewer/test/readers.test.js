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

test('grasp margins are positive when immobile, before and after the typed output', () => {
  assert.equal(readMargin({}, 'grasp', -0.5), 0.5);
  assert.equal(readMargin({ schema_version: 1 }, 'grasp', 0.5), 0.5);
  assert.equal(readMargin({}, 'fixture', 0.5), 0.5);
  const legacy = readEntry({ kind: 'grasp', source: 'a.json', result: { part: part3, gripper, grasps: [grasp(-0.3)] } });
  const typed = readEntry({ kind: 'grasp', source: 'b.json', result: { schema_version: 1, command: 'grasp', part: part3, gripper, grasps: [grasp(0.3)] } });
  assert.equal(legacy.items[0].margin, 0.3);
  assert.equal(typed.items[0].margin, 0.3);
  assert.equal(legacy.source, 'a.json');
  assert.equal(legacy.items[0].ics, null);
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

test('robots: polygon or part, robot_radius or a robots object', () => {
  const polygon = { name: 'tri', vertices: [[0, 0], [2, 0], [0, 2]] };
  const step = { robot: 0, motion: 'line', from: [0, -2], to: [0, -1], pose_after: { theta: 0, translation: [0, 0] } };
  const base = {
    start: { theta: 0, translation: [0, 0] },
    robots_start: [[0, -2], [2, 2], [-1, 1]],
    steps: [step, { robot: 1, motion: 'arc', center: [0, -1], angle: 0.2, from: [2, 2], to: [1.5, 2.3], pose_after: null }],
    roles: [],
  };
  const a = readEntry({ kind: 'robots plan', result: { ...base, polygon, robot_radius: 0.5 } });
  const b = readEntry({ kind: 'robots plan', result: { ...base, part: polygon, robots: { radius: 0.5 } } });
  assert.equal(a.radius, 0.5);
  assert.equal(b.radius, 0.5);
  assert.equal(a.part.dim, 2);
  assert.deepEqual(a.part.faces[2], [2, 0]);
  assert.equal(a.steps[1].motion, 'arc');
  assert.equal(a.steps[1].poseAfter, null);
  const bad = { ...base, polygon, robot_radius: 0.5, steps: [{ ...step, motion: 'jump' }] };
  assert.throws(() => readEntry({ kind: 'robots plan', result: bad }), /neither "line" nor "arc"/);
});

test('unknown kinds and count-only results are refused', () => {
  assert.throws(() => readEntry({ kind: 'jamming', result: {} }), /unknown kind/);
  assert.throws(() => readEntry({ kind: 'fixture', result: { part: part3, fixture: {} } }), /count-only/);
  assert.ok(KINDS.includes('robots plan'));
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
