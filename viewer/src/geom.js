// Pure geometry and plan timelines (no DOM, no three.js): unit-tested by
// test/geom.test.js.

/** p ↦ R p + t for a 3D pose {R, t}. */
export function applyPose3(pose, p) {
  const { R, t } = pose;
  return [
    R[0][0] * p[0] + R[0][1] * p[1] + R[0][2] * p[2] + t[0],
    R[1][0] * p[0] + R[1][1] * p[1] + R[1][2] * p[2] + t[1],
    R[2][0] * p[0] + R[2][1] * p[1] + R[2][2] * p[2] + t[2],
  ];
}

/** p ↦ R(θ) p + t for a 2D pose {theta, t}. */
export function applyPose2(pose, p) {
  const c = Math.cos(pose.theta);
  const s = Math.sin(pose.theta);
  return [c * p[0] - s * p[1] + pose.t[0], s * p[0] + c * p[1] + pose.t[1]];
}

/** Rotate the point p about c by angle (counter-clockwise). */
export function rotateAbout(p, c, angle) {
  const co = Math.cos(angle);
  const s = Math.sin(angle);
  const dx = p[0] - c[0];
  const dy = p[1] - c[1];
  return [c[0] + co * dx - s * dy, c[1] + s * dx + co * dy];
}

/** Rotation about z by a, as a 3x3 row-major matrix. */
export function rotZ(a) {
  const c = Math.cos(a);
  const s = Math.sin(a);
  return [
    [c, -s, 0],
    [s, c, 0],
    [0, 0, 1],
  ];
}

/** 3x3 matrix product. */
export function mul3(A, B) {
  return A.map((row) => [0, 1, 2].map((j) => row[0] * B[0][j] + row[1] * B[1][j] + row[2] * B[2][j]));
}

export function lerp(a, b, u) {
  return a + (b - a) * u;
}

export function clamp(x, lo, hi) {
  return Math.min(hi, Math.max(lo, x));
}

/** Axis-aligned bounds of points (any dimension): {min, max}. */
export function bounds(pts) {
  if (pts.length === 0) return null;
  const min = pts[0].slice();
  const max = pts[0].slice();
  for (const p of pts) {
    for (let i = 0; i < p.length; i++) {
      min[i] = Math.min(min[i], p[i]);
      max[i] = Math.max(max[i], p[i]);
    }
  }
  return { min, max };
}

/** Centroid of a polygon's vertices. */
export function centroid(pts) {
  const c = pts[0].map(() => 0);
  for (const p of pts) p.forEach((x, i) => (c[i] += x / pts.length));
  return c;
}

/** Signed area of a 2D polygon (counter-clockwise positive). */
export function area2(pts) {
  let a = 0;
  for (let i = 0; i < pts.length; i++) {
    const p = pts[i];
    const q = pts[(i + 1) % pts.length];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}

/**
 * The K×K window of holes that holds the given cells (each [column, row]):
 * its lowest column and row. Cells in results are relative to the first
 * locator or pin, so the window starts at the smallest cell.
 */
export function holeWindow(cells, grid) {
  const cols = cells.map((c) => c[0]);
  const rows = cells.map((c) => c[1]);
  const c0 = Math.min(...cols);
  const r0 = Math.min(...rows);
  const spanC = Math.max(...cols) - c0;
  const spanR = Math.max(...rows) - r0;
  // Centre the used cells in the plate when they span less than K − 1.
  return [c0 - Math.floor((grid - 1 - spanC) / 2), r0 - Math.floor((grid - 1 - spanR) / 2)];
}

// ---------------------------------------------------------------- robots

/** The position of a moving robot at fraction u of a step. */
export function stepPoint(step, u) {
  if (step.motion === 'arc') return rotateAbout(step.from, step.center, step.angle * u);
  return [lerp(step.from[0], step.to[0], u), lerp(step.from[1], step.to[1], u)];
}

/**
 * The steps of each group of simultaneous motions: `[[k, ...], ...]` in
 * group order (ch. 5 plans: one step per group; ch. 6: three).
 */
export function planGroups(plan) {
  const groups = [];
  plan.steps.forEach((s, k) => {
    if (groups.length === 0 || plan.steps[groups[groups.length - 1][0]].group !== s.group) groups.push([]);
    groups[groups.length - 1].push(k);
  });
  return groups;
}

/**
 * Precomputed states of a robot plan after k groups of motions (k = 0..n):
 * robot centres, the last guaranteed pose, whether the polygon is
 * immobilized (the group ended with a pose) or only caged, and which robot
 * is parked in its capture triangle while caged (ch. 5).
 */
export function robotTimeline(plan) {
  const groups = planGroups(plan);
  const n = groups.length;
  const states = [];
  let robots = plan.robotsStart.map((p) => p.slice());
  let pose = plan.start;
  let poseIndex = plan.startImmobilized ? 0 : -1;
  let immobilized = Boolean(plan.startImmobilized);
  let parked = n > 0 && !immobilized ? plan.steps[groups[0][0]].robot : null;
  states.push({ robots, pose, poseIndex, immobilized, parked });
  for (let k = 0; k < n; k++) {
    robots = robots.map((p) => p.slice());
    let after = null;
    for (const j of groups[k]) {
      const s = plan.steps[j];
      if (immobilized && s.motion === 'line') parked = s.robot;
      robots[s.robot] = s.to.slice();
      if (s.poseAfter) after = s.poseAfter;
    }
    if (after) {
      pose = after;
      poseIndex = k;
      immobilized = true;
    } else {
      immobilized = false;
    }
    states.push({ robots, pose, poseIndex, immobilized, parked: immobilized || plan.captureTriangles.length === 0 ? null : parked });
  }
  states.groups = groups;
  return states;
}

/** Robot centres at time t ∈ [0, n] (group k runs from t = k to k + 1). */
export function robotsAt(plan, timeline, t) {
  const groups = timeline.groups;
  const n = groups.length;
  const tt = clamp(t, 0, n);
  const k = Math.min(Math.floor(tt), n);
  const robots = timeline[k].robots.map((p) => p.slice());
  if (k < n) {
    const u = tt - k;
    if (u > 0) for (const j of groups[k]) robots[plan.steps[j].robot] = stepPoint(plan.steps[j], u);
  }
  return robots;
}

/** The pose interpolated from a to b at fraction u (θ linearly). */
export function lerpPose2(a, b, u) {
  return { theta: lerp(a.theta, b.theta, u), t: [lerp(a.t[0], b.t[0], u), lerp(a.t[1], b.t[1], u)] };
}

/** The capture discs (world centres) of a MICaD triple placed at a pose. */
export function discsAt(micad, pose) {
  return micad.centers.map((c) => applyPose2(pose, c));
}

/** The capture triangle of robot m (polygon frame) placed at a pose, or null. */
export function captureTriangleAt(plan, m, pose) {
  const c = plan.captureTriangles.find((x) => x.robot === m);
  if (!c) return null;
  return c.triangle.map((p) => applyPose2(pose, p));
}

// ---------------------------------------------------------- manipulation

/** Pin tip positions [x, y, z] of absolute pins [c, r, h] at jaw δ. */
export function pinTips(pins, device, jaw) {
  return pins.map((p) => [p[0] * device.pitch, p[1] * device.pitch, jaw - p[2] * device.heightStep]);
}

/**
 * The state of an in-hand manipulation at time t ∈ [0, n] (n steps; the
 * plan's entry 0 is the start), with the top plate `lift` above the jaw
 * separation. Step k (t from k − 1 to k): the jaws are
 * open at the previous `open_to`; the old pins retract into the top plate
 * (first quarter), the new pins come out (second quarter), the jaws close
 * to `close_to` while the part settles into the new configuration, and open
 * to `open_to` again. Returns the jaw separation, the pins shown (`cells`:
 * [c, r, h] each, `pins`: their tips) and the part's pose as {from, to, u} for interpolation.
 */
export function manipulationState(plan, t, lift) {
  const n = plan.steps.length - 1;
  const tt = clamp(t, 0, n);
  const dev = plan.device;
  const retract = lift;
  if (tt === 0 || n === 0) {
    const s = plan.steps[0];
    return { jaw: s.openTo, pins: pinTips(s.pins, dev, s.openTo), cells: s.pins, from: s.config.pose, to: s.config.pose, u: 0, step: 0 };
  }
  const k = Math.min(Math.ceil(tt), n);
  const u = tt - (k - 1);
  const prev = plan.steps[k - 1];
  const cur = plan.steps[k];
  let jaw;
  let pins;
  let cells = cur.pins;
  let v = 0;
  if (u < 0.25) {
    jaw = prev.openTo;
    const a = u / 0.25;
    pins = pinTips(prev.pins, dev, jaw).map((p) => [p[0], p[1], lerp(p[2], jaw + retract, a)]);
    cells = prev.pins;
  } else if (u < 0.5) {
    jaw = prev.openTo;
    const a = (u - 0.25) / 0.25;
    pins = pinTips(cur.pins, dev, jaw).map((p) => [p[0], p[1], lerp(jaw + retract, p[2], a)]);
  } else if (u < 0.8) {
    const a = (u - 0.5) / 0.3;
    jaw = lerp(prev.openTo, cur.closeTo, a);
    pins = pinTips(cur.pins, dev, jaw);
    v = a;
  } else {
    const a = (u - 0.8) / 0.2;
    jaw = lerp(cur.closeTo, cur.openTo, a);
    pins = pinTips(cur.pins, dev, jaw);
    v = 1;
  }
  return { jaw, pins, cells, from: prev.config.pose, to: cur.config.pose, u: v, step: k };
}

/**
 * How far above the jaw separation the top plate is drawn: above the part
 * at every jaw opening given (the thesis's model has only pin tips; rods
 * and plate are not modelled, so they are drawn clear of the part).
 * `pairs` holds [part top z, jaw separation] pairs.
 */
export function plateLift(pairs, pitch) {
  let m = 0;
  for (const [top, jaw] of pairs) m = Math.max(m, top - jaw);
  return m + 0.6 * pitch;
}

/** The highest z of a part placed by a 3D pose. */
export function partTop(part, pose) {
  return Math.max(...part.vertices.map((v) => applyPose3(pose, v)[2]));
}

// ------------------------------------------------------------------ ICS

/**
 * The part's pose when its object frame is at (x, y) with rotation θ
 * about z, from the grasp's pose at the immobilizing configuration
 * (x₀, y₀, θ₀): R' = Rz(θ − θ₀) R and t' = (x, y, 0) − Rz(θ − θ₀)((x₀, y₀, 0) − t).
 */
export function icsPose(pose, ics, x, y, theta) {
  const Rz = rotZ(theta - ics.theta0);
  const d = [ics.reference[0] - pose.t[0], ics.reference[1] - pose.t[1], -pose.t[2]];
  const rd = [0, 1, 2].map((i) => Rz[i][0] * d[0] + Rz[i][1] * d[1] + Rz[i][2] * d[2]);
  return { R: mul3(Rz, pose.R), t: [x - rd[0], y - rd[1], -rd[2]] };
}
