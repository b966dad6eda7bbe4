// Readers: the only module that knows the JSON shapes of `ics ... --json`
// (docs/json.md and the conventions: 3D pose {rotation 3x3 row-major,
// translation}, 2D pose {theta, translation}, positive immobility margin,
// `part` and the device object `robots` / `gripper` / `friction`).
// Every other module works on the plain models returned here, so a change
// of the output format is adapted in this file alone (and in the typed
// report structs `ics view` reads them with, so it cannot go unnoticed).
//
// An entry, as written by `ics view` into data/*.js, is
//   {kind, source, result, extra}
// where `kind` was detected by `ics view` (one of KINDS), `result` is the
// command's JSON unchanged and `extra` holds what `ics view` computed for
// the viewer (ICS slices of grasps, capture triangles and obstacles of
// robot plans, the groups and swept envelopes of navigations, the MICaD
// triples, the contact configurations of a jamming result).

/** The kinds `ics view` writes. */
export const KINDS = [
  'fixture',
  'grasp',
  'manipulate',
  'robots grasp',
  'robots plan',
  'robots micad',
  'robots follow',
  'robots navigate',
  'jamming',
];

/** The kinds drawn in 2D. */
export const KINDS_2D = ['robots grasp', 'robots plan', 'robots micad', 'robots follow', 'robots navigate', 'jamming'];

/** A reader error: the entry does not have the documented shape. */
export class ReadError extends Error {}

function need(obj, key, what) {
  if (obj === null || typeof obj !== 'object' || !(key in obj)) {
    throw new ReadError(`${what}: missing "${key}"`);
  }
  return obj[key];
}

function num(x, what) {
  if (typeof x !== 'number' || !Number.isFinite(x)) {
    throw new ReadError(`${what}: expected a number, got ${JSON.stringify(x)}`);
  }
  return x;
}

function vec(a, n, what) {
  if (!Array.isArray(a) || a.length !== n) {
    throw new ReadError(`${what}: expected ${n} numbers`);
  }
  return a.map((x, i) => num(x, `${what}[${i}]`));
}

function points(a, n, what) {
  if (!Array.isArray(a)) throw new ReadError(`${what}: expected an array of points`);
  return a.map((p, i) => vec(p, n, `${what}[${i}]`));
}

/** Exactly n points of dimension d. */
function nPoints(a, n, d, what) {
  if (!Array.isArray(a) || a.length !== n) throw new ReadError(`${what}: expected ${n} points`);
  return points(a, d, what);
}

/** A 3D pose {rotation: 3x3 row-major, translation: [x,y,z]} → {R, t}. */
export function readPose3(p, what = 'pose') {
  const rot = need(p, 'rotation', what);
  if (!Array.isArray(rot) || rot.length !== 3) throw new ReadError(`${what}.rotation: expected 3 rows`);
  return {
    R: rot.map((row, i) => vec(row, 3, `${what}.rotation[${i}]`)),
    t: vec(need(p, 'translation', what), 3, `${what}.translation`),
  };
}

/** A 2D pose {theta, translation: [x, y]} → {theta, t}. */
export function readPose2(p, what = 'pose') {
  return {
    theta: num(need(p, 'theta', what), `${what}.theta`),
    t: vec(need(p, 'translation', what), 2, `${what}.translation`),
  };
}

/** The part: {name, kind, vertices, faces, normals}. */
export function readPart(result) {
  const part = need(result, 'part', 'result');
  const vertices = need(part, 'vertices', 'part');
  const dim = Array.isArray(vertices[0]) ? vertices[0].length : 0;
  if (dim !== 2 && dim !== 3) throw new ReadError('part.vertices: expected [x,y] or [x,y,z] points');
  const v = points(vertices, dim, 'part.vertices');
  let faces = part.faces;
  if (!Array.isArray(faces)) {
    if (dim === 3) throw new ReadError('part: missing "faces"');
    faces = v.map((_, k) => [k, (k + 1) % v.length]);
  }
  for (const f of faces) {
    for (const i of f) {
      if (!Number.isInteger(i) || i < 0 || i >= v.length) {
        throw new ReadError(`part.faces: bad vertex index ${i}`);
      }
    }
  }
  return { name: part.name ?? 'part', dim, vertices: v, faces };
}

function weights(w, what) {
  if (!Array.isArray(w)) throw new ReadError(`${what}: expected an array`);
  return w.map((x, i) => num(x, `${what}[${i}]`));
}

/** The immobility margin (positive when immobile, the conventions' sign). */
export function readMargin(m) {
  return num(m, 'immobility_margin');
}

function readFixtureItem(f, k) {
  const what = `fixtures[${k}]`;
  const locs = need(f, 'locators', what);
  const centers = points(need(f, 'locator_centers', what), 3, `${what}.locator_centers`);
  return {
    index: k,
    type: f.type ?? '',
    faces: f.faces ?? [],
    locators: locs.map((l, i) => ({
      plate: need(l, 'plate', `${what}.locators[${i}]`),
      cell: vec(need(l, 'cell', `${what}.locators[${i}]`), 2, `${what}.locators[${i}].cell`),
      height: l.height,
      center: centers[i],
    })),
    plateLevels: vec(need(f, 'plate_levels', what), 2, `${what}.plate_levels`),
    separation: num(need(f, 'plate_separation', what), `${what}.plate_separation`),
    pose: readPose3(need(f, 'pose', what), `${what}.pose`),
    contacts: points(need(f, 'contacts', what), 3, `${what}.contacts`),
    weights: weights(need(f, 'equilibrium_weights', what), `${what}.equilibrium_weights`),
    margin: readMargin(need(f, 'immobility_margin', what)),
    stable: f.stable ?? null,
  };
}

function readDevice(obj, what) {
  return {
    grid: need(obj, 'grid', what),
    pitch: num(need(obj, 'pitch', what), `${what}.pitch`),
    heights: need(obj, 'heights', what),
    heightStep: num(need(obj, 'height_step', what), `${what}.height_step`),
    radius: num(obj.locator_radius ?? obj.pin_radius ?? 0.25, `${what} radius`),
  };
}

/** `ics fixture --json`. */
export function readFixtures(result) {
  const list = result.fixtures;
  if (!Array.isArray(list)) {
    throw new ReadError('no "fixtures" list (a --count-only result has nothing to show)');
  }
  return {
    kind: 'fixture',
    part: readPart(result),
    device: readDevice(need(result, 'fixture', 'result'), 'fixture'),
    items: list.map((f, k) => readFixtureItem(f, k)),
  };
}

function readIcs(x, k) {
  if (x === null || x === undefined) return null;
  const what = `ics[${k}]`;
  return {
    theta0: num(need(x, 'theta0', what), `${what}.theta0`),
    delta0: num(need(x, 'delta0', what), `${what}.delta0`),
    deltaStar: num(need(x, 'delta_star', what), `${what}.delta_star`),
    thetaRange: vec(need(x, 'theta_range', what), 2, `${what}.theta_range`),
    reference: vec(need(x, 'reference', what), 2, `${what}.reference`),
    slices: need(x, 'slices', what).map((s, i) => ({
      theta: num(need(s, 'theta', `${what}.slices[${i}]`), `${what}.slices[${i}].theta`),
      triangle: points(need(s, 'triangle', `${what}.slices[${i}]`), 2, `${what}.slices[${i}].triangle`),
    })),
  };
}

/** `ics grasp --json [--with-ics]`, with the ICS slices `ics view` adds. */
export function readGrasps(result, extra = {}) {
  const list = result.grasps;
  if (!Array.isArray(list)) throw new ReadError('no "grasps" list (a --count-only result has nothing to show)');
  const ics = extra.ics ?? [];
  return {
    kind: 'grasp',
    part: readPart(result),
    device: readDevice(need(result, 'gripper', 'result'), 'gripper'),
    items: list.map((g, k) => {
      const what = `grasps[${k}]`;
      const range = g.theta_range;
      return {
        index: k,
        bottomFace: g.bottom_face,
        pinFaces: g.pin_faces ?? [],
        pins: points(need(g, 'pins', what), 3, `${what}.pins`),
        pinTips: points(need(g, 'pin_tips', what), 3, `${what}.pin_tips`),
        jaw: num(need(g, 'jaw_separation', what), `${what}.jaw_separation`),
        pose: readPose3(need(g, 'pose', what), `${what}.pose`),
        contacts: points(need(g, 'contacts', what), 3, `${what}.contacts`),
        weights: weights(need(g, 'equilibrium_weights', what), `${what}.equilibrium_weights`),
        margin: readMargin(need(g, 'immobility_margin', what)),
        deltaStar: typeof g.delta_star === 'number' ? g.delta_star : null,
        thetaRange: Array.isArray(range) ? vec(range, 2, `${what}.theta_range`) : null,
        ics: readIcs(ics[k], k),
      };
    }),
  };
}

function readConfig(c, what) {
  // Since issue 14: {bottom_face, pose: Pose2, part_pose: Pose3}. Before
  // issue 10: {bottom_face, x, y, theta, rotation, translation}; the
  // conventions may also nest the 3D pose as {pose: {rotation, translation}}.
  if (c.part_pose) {
    const p2 = need(c, 'pose', what);
    const t = vec(need(p2, 'translation', `${what}.pose`), 2, `${what}.pose.translation`);
    return {
      bottomFace: c.bottom_face,
      x: t[0],
      y: t[1],
      theta: num(need(p2, 'theta', `${what}.pose`), `${what}.pose.theta`),
      pose: readPose3(c.part_pose, `${what}.part_pose`),
    };
  }
  const pose = c.pose ? readPose3(c.pose, `${what}.pose`) : readPose3(c, what);
  return {
    bottomFace: c.bottom_face,
    x: c.x,
    y: c.y,
    theta: c.theta,
    pose,
  };
}

/** `ics manipulate --json`. */
export function readManipulation(result) {
  // `steps` since issue 14 (`plan` before).
  const plan = Array.isArray(result.steps) ? result.steps : result.plan;
  if (!Array.isArray(plan) || plan.length === 0) {
    throw new ReadError('no plan (the goal was unreachable): nothing to animate');
  }
  const from = need(need(result, 'from', 'result'), 'config', 'from');
  return {
    kind: 'manipulate',
    part: readPart(result),
    device: readDevice(need(result, 'gripper', 'result'), 'gripper'),
    start: readConfig(from, 'from.config'),
    steps: plan.map((s, k) => {
      const what = `steps[${k}]`;
      return {
        node: s.node,
        pins: points(need(s, 'pins', what), 3, `${what}.pins`),
        closeTo: num(need(s, 'close_to', what), `${what}.close_to`),
        openTo: num(need(s, 'open_to', what), `${what}.open_to`),
        config: readConfig(need(s, 'pose_after', what), `${what}.pose_after`),
      };
    }),
  };
}

/** The robot radius, in the device object `robots`. */
function robotRadius(result) {
  return num(need(need(result, 'robots', 'result'), 'robot_radius', 'robots'), 'robots.robot_radius');
}

function readStep(s, k, what = `steps[${k}]`) {
  const motion = need(s, 'motion', what);
  if (motion !== 'line' && motion !== 'arc') {
    throw new ReadError(`${what}.motion: "${motion}" is neither "line" nor "arc"`);
  }
  const step = {
    robot: need(s, 'robot', what),
    motion,
    from: vec(need(s, 'from', what), 2, `${what}.from`),
    to: vec(need(s, 'to', what), 2, `${what}.to`),
    poseAfter: s.pose_after ? readPose2(s.pose_after, `${what}.pose_after`) : null,
    group: need(s, 'group', what),
    stepSize: s.step_size ?? null,
  };
  if (![0, 1, 2].includes(step.robot)) throw new ReadError(`${what}.robot: ${step.robot}`);
  if (!Number.isInteger(step.group) || step.group < 0) throw new ReadError(`${what}.group: ${step.group}`);
  if (motion === 'arc') {
    step.center = vec(need(s, 'center', what), 2, `${what}.center`);
    step.angle = num(need(s, 'angle', what), `${what}.angle`);
  }
  return step;
}

function readSteps(list) {
  const steps = list.map((s, k) => readStep(s, k));
  steps.forEach((s, k) => {
    if (k > 0 && s.group < steps[k - 1].group) throw new ReadError(`steps[${k}].group: groups must not decrease`);
  });
  return steps;
}

function readPoses(list, what) {
  if (!Array.isArray(list)) throw new ReadError(`${what}: expected an array of poses`);
  return list.map((p, k) => readPose2(p, `${what}[${k}]`));
}

function readObstacles(list) {
  if (!Array.isArray(list)) return [];
  return list.map((o, k) => points(Array.isArray(o) ? o : need(o, 'vertices', `obstacles[${k}]`), 2, `obstacles[${k}]`));
}

/** `ics robots plan --json`, with the capture triangles `ics view` adds. */
export function readRobotPlan(result, extra = {}) {
  const steps = readSteps(need(result, 'steps', 'result'));
  const start = readPose2(need(result, 'start', 'result'), 'start');
  const tris = (extra.capture_triangles ?? []).map((c, k) => ({
    robot: need(c, 'robot', `capture_triangles[${k}]`),
    triangle: points(need(c, 'triangle', `capture_triangles[${k}]`), 2, `capture_triangles[${k}].triangle`),
  }));
  return {
    kind: 'robots plan',
    part: readPart(result),
    radius: robotRadius(result),
    start,
    startImmobilized: false,
    goal: readPose2(need(result, 'final_pose', 'result'), 'final_pose'),
    robotsStart: nPoints(need(result, 'robots_start', 'result'), 3, 2, 'robots_start'),
    robotsFinal: nPoints(need(result, 'robots_final', 'result'), 3, 2, 'robots_final'),
    path: readPoses(result.path ?? [], 'path'),
    steps,
    captureTriangles: tris,
    obstacles: readObstacles(extra.obstacles),
    roles: Array.isArray(result.roles) ? result.roles : [],
  };
}

/**
 * `ics robots grasp --json` as a two-state plan: the robots placed around
 * the polygon (caged, robot 0 open by δ*), then robot 0 pushed in
 * (immobilized). The capture triangle of robot 0 is given in the world.
 */
export function readRobotGrasp(result) {
  const pose = readPose2(need(result, 'pose', 'result'), 'pose');
  const exec = need(result, 'execution', 'result');
  const place = points(need(exec, 'place', 'execution'), 2, 'execution.place');
  const push = readStep(need(exec, 'push', 'execution'), 0, 'execution.push');
  const tri = points(need(result, 'capture_triangle', 'result'), 2, 'capture_triangle');
  // In polygon coordinates, so that the plan model is the same as above.
  const inv = (p) => {
    const c = Math.cos(pose.theta);
    const s = Math.sin(pose.theta);
    const dx = p[0] - pose.t[0];
    const dy = p[1] - pose.t[1];
    return [c * dx + s * dy, -s * dx + c * dy];
  };
  return {
    kind: 'robots grasp',
    part: readPart(result),
    radius: robotRadius(result),
    start: pose,
    startImmobilized: false,
    goal: push.poseAfter,
    robotsStart: place,
    robotsFinal: points(need(result, 'immobilizing', 'result'), 2, 'immobilizing'),
    path: [],
    steps: [push],
    captureTriangles: [{ robot: 0, triangle: tri.map(inv) }],
    obstacles: [],
    roles: [],
    // Before the push the polygon is anywhere in its ICS; `pose` is where it
    // was analyzed (and where the robots' placement is given from).
    startNote: 'caged: the polygon is somewhere in its ICS (dashed: the pose the grasp was analyzed at)',
    grasp: {
      weights: weights(need(result, 'equilibrium_weights', 'result'), 'equilibrium_weights'),
      deltaStar: num(need(result, 'delta_star', 'result'), 'delta_star'),
      captureDelta: result.capture_delta ?? null,
      thetaRange: result.theta_range ?? null,
      gamma: result.capture_gamma ?? null,
      edges: result.edges ?? [],
    },
  };
}

/** A MICaD triple: the `micad` object of a result or an entry of extra.micads. */
function readMicadTriple(m, what) {
  return {
    edges: vec(need(m, 'edges', what), 3, `${what}.edges`),
    rho: num(need(m, 'radius', what), `${what}.radius`),
    case: need(m, 'case', what),
    immobilizing: nPoints(need(m, 'immobilizing', what), 3, 2, `${what}.immobilizing`),
    centers: nPoints(need(m, 'centers', what), 3, 2, `${what}.centers`),
    concurrency: vec(need(m, 'concurrency_point', what), 2, `${what}.concurrency_point`),
    captureDistances: vec(need(m, 'capture_distances', what), 3, `${what}.capture_distances`),
    lemma5Root: Boolean(m.lemma5_root),
    envelope: Array.isArray(m.envelope) ? m.envelope.map((o, k) => points(o, 2, `${what}.envelope[${k}]`)) : [],
  };
}

/**
 * `ics robots micad --json`: the triples with discs (extra.micads, the
 * chosen one first) as a pickable list, with the count of triples without.
 */
export function readMicad(result, extra = {}) {
  // Without extra.micads (a folder written by hand), the chosen triple of
  // the result itself (flattened into it), without its envelope.
  const list = Array.isArray(extra.micads) && extra.micads.length > 0 ? extra.micads : [result];
  const items = list.map((m, k) => ({ index: k, ...readMicadTriple(m, `micads[${k}]`) }));
  const triples = Array.isArray(result.triples) ? result.triples : null;
  return {
    kind: 'robots micad',
    part: readPart(result),
    radius: robotRadius(result),
    items,
    triples: triples ? triples.length : 1,
    withoutDiscs: triples ? triples.filter((t) => t.radius === null).length : 0,
  };
}

/**
 * `ics robots follow|navigate --json`: groups of three simultaneous line
 * motions along the object path; extra.follow gives, per group, the path
 * pose whose capture discs hold the robots (`hold`), the next one and the
 * envelope swept.
 */
export function readNavigation(result, extra = {}, kind = 'robots navigate') {
  const steps = readSteps(need(result, 'steps', 'result'));
  const path = readPoses(need(result, 'path', 'result'), 'path');
  if (path.length === 0) throw new ReadError('path: no pose');
  const groups = need(need(extra, 'follow', 'extra'), 'groups', 'extra.follow').map((g, k) => {
    const what = `extra.follow.groups[${k}]`;
    const env = g.envelope;
    return {
      s: num(need(g, 's', what), `${what}.s`),
      hold: readPose2(need(g, 'hold', what), `${what}.hold`),
      next: readPose2(need(g, 'next', what), `${what}.next`),
      envelope: env
        ? { method: need(env, 'method', `${what}.envelope`), outlines: need(env, 'outlines', `${what}.envelope`).map((o, j) => points(o, 2, `${what}.envelope.outlines[${j}]`)) }
        : null,
    };
  });
  const nGroups = steps.length > 0 ? steps[steps.length - 1].group + 1 : 0;
  if (groups.length !== nGroups) throw new ReadError(`extra.follow: ${groups.length} groups for ${nGroups} in the steps`);
  const counts = result.counts ?? {};
  return {
    kind,
    part: readPart(result),
    radius: robotRadius(result),
    micad: readMicadTriple(need(result, 'micad', 'result'), 'micad'),
    start: path[0],
    startImmobilized: true,
    goal: readPose2(need(result, 'final_pose', 'result'), 'final_pose'),
    robotsStart: nPoints(need(result, 'robots_start', 'result'), 3, 2, 'robots_start'),
    robotsFinal: nPoints(need(result, 'robots_final', 'result'), 3, 2, 'robots_final'),
    path,
    steps,
    groups,
    grownBy: typeof result.grown_by === 'number' ? result.grown_by : 0,
    captureTriangles: [],
    obstacles: readObstacles(extra.obstacles),
    obstaclesAvoided: typeof counts.obstacles === 'number' ? counts.obstacles : 0,
    halvings: typeof counts.halvings === 'number' ? counts.halvings : null,
    roles: [],
  };
}

function readContact(c, k) {
  const what = `extra.jamming.contacts[${k}]`;
  return {
    theta: num(need(c, 'theta', what), `${what}.theta`),
    jams: Boolean(need(c, 'jams', what)),
    delta: num(need(c, 'delta', what), `${what}.delta`),
    t: vec(need(c, 'translation', what), 2, `${what}.translation`),
    robots: nPoints(need(c, 'robots', what), 3, 2, `${what}.robots`),
    contacts: nPoints(need(c, 'contacts', what), 3, 2, `${what}.contacts`),
    normals: nPoints(need(c, 'normals', what), 3, 2, `${what}.normals`),
  };
}

/**
 * `ics jamming --json [--sweep P]`: the push grasp (polygon immobilized at
 * the identity), its jamming range, the three-contact configurations
 * across its orientations (extra.jamming) and the sweep's rows.
 */
export function readJamming(result, extra = {}) {
  const fr = need(result, 'friction', 'result');
  const contacts = need(need(extra, 'jamming', 'extra'), 'contacts', 'extra.jamming').map(readContact);
  if (contacts.length === 0) throw new ReadError('extra.jamming.contacts: empty');
  const ics = result.ics_range;
  const sweep = Array.isArray(result.sweep) ? result.sweep : [];
  return {
    kind: 'jamming',
    part: readPart(result),
    friction: {
      angle: num(need(fr, 'friction_angle', 'friction'), 'friction.friction_angle'),
      radius: num(need(fr, 'robot_radius', 'friction'), 'friction.robot_radius'),
      forceRatio: typeof fr.force_ratio === 'number' ? fr.force_ratio : null,
    },
    edges: vec(need(result, 'edges', 'result'), 3, 'edges'),
    robots: nPoints(need(result, 'robots', 'result'), 3, 2, 'robots'),
    direction: num(need(result, 'direction', 'result'), 'direction'),
    range: {
      cw: num(need(result, 'theta_cw', 'result'), 'theta_cw'),
      ccw: num(need(result, 'theta_ccw', 'result'), 'theta_ccw'),
      method: need(result, 'method', 'result'),
      ics: Array.isArray(ics) ? vec(ics, 2, 'ics_range') : null,
    },
    contacts,
    sweep: {
      parameter: result.sweep_parameter ?? null,
      rows: sweep.map((r, k) => ({
        parameter: num(need(r, 'parameter', `sweep[${k}]`), `sweep[${k}].parameter`),
        cw: num(need(r, 'theta_cw', `sweep[${k}]`), `sweep[${k}].theta_cw`),
        ccw: num(need(r, 'theta_ccw', `sweep[${k}]`), `sweep[${k}].theta_ccw`),
      })),
    },
  };
}

/** Read one entry of window.ICS_DATA into its model. */
export function readEntry(entry) {
  const kind = need(entry, 'kind', 'entry');
  const result = need(entry, 'result', 'entry');
  const extra = entry.extra ?? {};
  let model;
  switch (kind) {
    case 'fixture':
      model = readFixtures(result);
      break;
    case 'grasp':
      model = readGrasps(result, extra);
      break;
    case 'manipulate':
      model = readManipulation(result);
      break;
    case 'robots plan':
      model = readRobotPlan(result, extra);
      break;
    case 'robots grasp':
      model = readRobotGrasp(result);
      break;
    case 'robots micad':
      model = readMicad(result, extra);
      break;
    case 'robots follow':
    case 'robots navigate':
      model = readNavigation(result, extra, kind);
      break;
    case 'jamming':
      model = readJamming(result, extra);
      break;
    default:
      throw new ReadError(`unknown kind "${kind}"`);
  }
  model.source = entry.source ?? '';
  return model;
}
