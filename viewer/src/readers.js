// Readers: the only module that knows the JSON shapes of `ics ... --json`
// (docs/json.md and the conventions: 3D pose {rotation 3x3 row-major,
// translation}, 2D pose {theta, translation}, positive immobility margin).
// Every other module works on the plain models returned here, so a change
// of the output format is adapted in this file alone.
//
// An entry, as written by `ics view` into data/*.js, is
//   {kind, source, result, extra}
// where `kind` was detected by `ics view` (one of KINDS), `result` is the
// command's JSON unchanged and `extra` holds what `ics view` computed for
// the viewer (ICS slices of grasps, capture triangles and obstacles of
// robot plans).

/** The kinds `ics view` writes. */
export const KINDS = ['fixture', 'grasp', 'manipulate', 'robots grasp', 'robots plan'];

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

/** Whether the result is in the typed output model (has schema_version). */
export function isTyped(result) {
  return typeof result.schema_version === 'number';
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

/** The part: `part` (conventions) or `polygon` (robots, before issue 10). */
export function readPart(result) {
  const part = result.part ?? result.polygon;
  if (!part) throw new ReadError('missing "part"');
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

/**
 * The immobility margin with the conventions' sign (positive when
 * immobile). Grasp results before the typed output (no schema_version)
 * printed nᵀKn, which is negative.
 */
export function readMargin(result, kind, m) {
  const x = num(m, 'immobility_margin');
  if (kind === 'grasp' && !isTyped(result)) return -x;
  return x;
}

function readFixtureItem(result, f, k) {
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
    margin: readMargin(result, 'fixture', need(f, 'immobility_margin', what)),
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
    items: list.map((f, k) => readFixtureItem(result, f, k)),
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
  const list = need(result, 'grasps', 'result');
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
        margin: readMargin(result, 'grasp', need(g, 'immobility_margin', what)),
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

/** The robot radius: `robot_radius`, or inside the `robots` device object. */
function robotRadius(result) {
  if (typeof result.robot_radius === 'number') return result.robot_radius;
  const dev = result.robots;
  if (dev && !Array.isArray(dev)) {
    return num(dev.robot_radius ?? dev.radius, 'robots.radius');
  }
  throw new ReadError('missing "robot_radius"');
}

function readStep(s, k) {
  const what = `steps[${k}]`;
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
  };
  if (![0, 1, 2].includes(step.robot)) throw new ReadError(`${what}.robot: ${step.robot}`);
  if (motion === 'arc') {
    step.center = vec(need(s, 'center', what), 2, `${what}.center`);
    step.angle = num(need(s, 'angle', what), `${what}.angle`);
  }
  return step;
}

function readObstacles(list) {
  if (!Array.isArray(list)) return [];
  return list.map((o, k) => points(Array.isArray(o) ? o : need(o, 'vertices', `obstacles[${k}]`), 2, `obstacles[${k}]`));
}

/** `ics robots plan --json`, with the capture triangles `ics view` adds. */
export function readRobotPlan(result, extra = {}) {
  const steps = need(result, 'steps', 'result').map(readStep);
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
    goal: result.final_pose ? readPose2(result.final_pose, 'final_pose') : null,
    robotsStart: points(need(result, 'robots_start', 'result'), 2, 'robots_start'),
    steps,
    captureTriangles: tris,
    obstacles: readObstacles(result.obstacles ?? extra.obstacles),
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
  const push = readStep(need(exec, 'push', 'execution'), 0);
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
    goal: push.poseAfter,
    robotsStart: place,
    steps: [push],
    captureTriangles: [{ robot: 0, triangle: tri.map(inv) }],
    obstacles: [],
    roles: [],
    // Before the push the polygon is anywhere in its ICS; `pose` is where it
    // was analyzed (and where the robots' placement is given from).
    startNote: 'caged: the polygon is somewhere in its ICS (dashed: the pose the grasp was analyzed at)',
    grasp: {
      weights: weights(result.equilibrium_weights ?? [], 'equilibrium_weights'),
      deltaStar: num(need(result, 'delta_star', 'result'), 'delta_star'),
      captureDelta: result.capture_delta ?? null,
      thetaRange: result.theta_range ?? null,
      gamma: result.capture_gamma ?? null,
      edges: result.edges ?? [],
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
    default:
      throw new ReadError(`unknown kind "${kind}"`);
  }
  model.source = entry.source ?? '';
  return model;
}
