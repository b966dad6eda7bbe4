import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  applyPose2,
  applyPose3,
  holeWindow,
  icsPose,
  manipulationState,
  plateLift,
  robotTimeline,
  robotsAt,
  rotZ,
  stepPoint,
  captureTriangleAt,
  discsAt,
  lerpPose2,
  planGroups,
} from '../src/geom.js';

const close = (a, b, eps = 1e-9) => assert.ok(Math.abs(a - b) < eps, `${a} vs ${b}`);
const closeV = (a, b, eps = 1e-9) => a.forEach((x, i) => close(x, b[i], eps));

test('poses map points as p -> R p + t', () => {
  closeV(applyPose2({ theta: Math.PI / 2, t: [1, 0] }, [1, 0]), [1, 1]);
  closeV(applyPose3({ R: rotZ(Math.PI / 2), t: [0, 0, 1] }, [1, 0, 0]), [0, 1, 1]);
});

test('arc steps turn about their centre and end at `to`', () => {
  const s = { motion: 'arc', from: [1, 0], to: [0, 1], center: [0, 0], angle: Math.PI / 2 };
  closeV(stepPoint(s, 1), s.to);
  closeV(stepPoint(s, 0.5), [Math.SQRT1_2, Math.SQRT1_2]);
  closeV(stepPoint({ motion: 'line', from: [0, 0], to: [2, 4] }, 0.25), [0.5, 1]);
});

// A plan: robot 0 closes (immobilized), parks (caged), robot 1 turns, robot 0 closes again.
const pose0 = { theta: 0, t: [0, 0] };
const pose1 = { theta: 0.3, t: [0.1, 0] };
const plan = {
  start: pose0,
  robotsStart: [[0, -3], [2, 2], [-2, 2]],
  steps: [
    { robot: 0, group: 0, motion: 'line', from: [0, -3], to: [0, -2], poseAfter: pose0 },
    { robot: 0, group: 1, motion: 'line', from: [0, -2], to: [0, -2.5], poseAfter: null },
    { robot: 1, group: 2, motion: 'arc', from: [2, 2], to: [1.5, 2.4], center: [-2, 2], angle: 0.1, poseAfter: null },
    { robot: 0, group: 3, motion: 'line', from: [0, -2.5], to: [0.5, -2], poseAfter: pose1 },
  ],
  captureTriangles: [{ robot: 0, triangle: [[0, -3], [-1, -2], [1, -2]] }],
};

test('robot timeline: positions, guaranteed poses and the parked robot', () => {
  const tl = robotTimeline(plan);
  assert.equal(tl.length, 5);
  assert.deepEqual(tl[0].robots, plan.robotsStart);
  assert.equal(tl[1].immobilized, true);
  assert.equal(tl[1].parked, null);
  assert.equal(tl[2].immobilized, false);
  assert.equal(tl[2].parked, 0);
  assert.equal(tl[3].parked, 0);
  assert.deepEqual(tl[3].pose, pose0);
  assert.deepEqual(tl[4].pose, pose1);
  assert.deepEqual(tl[4].robots, [[0.5, -2], [1.5, 2.4], [-2, 2]]);
  // Only the moving robot moves, continuously.
  const mid = robotsAt(plan, tl, 2.5);
  closeV(mid[1], stepPoint(plan.steps[2], 0.5));
  assert.deepEqual(mid[0], [0, -2.5]);
  assert.deepEqual(robotsAt(plan, tl, 99), tl[4].robots);
  assert.deepEqual(robotsAt(plan, tl, -1), tl[0].robots);
  // The capture triangle follows the pose.
  closeV(captureTriangleAt(plan, 0, { theta: 0, t: [1, 1] })[0], [1, -2]);
  assert.equal(captureTriangleAt(plan, 2, pose0), null);
});

// A ch. 6 plan: two groups of three simultaneous line motions; the start is
// immobilized, the first group leaves the polygon caged, the second
// immobilizes it at pose1.
const line = (robot, group, from, to, poseAfter = null) => ({ robot, group, motion: 'line', from, to, poseAfter });
const follow = {
  start: pose0,
  startImmobilized: true,
  robotsStart: [[0, -3], [2, 2], [-2, 2]],
  steps: [
    line(0, 0, [0, -3], [1, -3]),
    line(1, 0, [2, 2], [3, 2]),
    line(2, 0, [-2, 2], [-1, 2]),
    line(0, 1, [1, -3], [2, -3]),
    line(1, 1, [3, 2], [4, 2]),
    line(2, 1, [-1, 2], [0, 2], pose1),
  ],
  captureTriangles: [],
};

test('grouped plans: the three robots of a group move together', () => {
  assert.deepEqual(planGroups(follow), [[0, 1, 2], [3, 4, 5]]);
  const tl = robotTimeline(follow);
  assert.equal(tl.length, 3);
  assert.equal(tl[0].immobilized, true);
  assert.equal(tl[0].poseIndex, 0);
  assert.equal(tl[1].immobilized, false);
  assert.equal(tl[1].parked, null);
  assert.deepEqual(tl[1].robots, [[1, -3], [3, 2], [-1, 2]]);
  assert.equal(tl[2].immobilized, true);
  assert.deepEqual(tl[2].pose, pose1);
  const mid = robotsAt(follow, tl, 1.5);
  closeV(mid[0], [1.5, -3]);
  closeV(mid[1], [3.5, 2]);
  closeV(mid[2], [-0.5, 2]);
  const p = lerpPose2({ theta: 0, t: [0, 0] }, { theta: 1, t: [2, 4] }, 0.25);
  close(p.theta, 0.25);
  closeV(p.t, [0.5, 1]);
  const d = discsAt({ centers: [[1, 0], [0, 1], [0, 0]] }, { theta: Math.PI / 2, t: [1, 1] });
  closeV(d[0], [1, 2]);
  closeV(d[1], [0, 1]);
  closeV(d[2], [1, 1]);
});

test('hole windows hold every used cell and centre them', () => {
  const w = holeWindow([[0, 0], [-2, 1], [1, -1]], 5);
  for (const c of [[0, 0], [-2, 1], [1, -1]]) {
    assert.ok(c[0] >= w[0] && c[0] < w[0] + 5 && c[1] >= w[1] && c[1] < w[1] + 5);
  }
  assert.deepEqual(holeWindow([[0, 0]], 5), [-2, -2]);
});

test('manipulation states: pins retract, reappear, the jaws close and open', () => {
  const I = { R: rotZ(0), t: [0, 0, 0] };
  const P = { R: rotZ(0.5), t: [1, 0, 0] };
  const m = {
    device: { pitch: 1, heightStep: 0.5 },
    steps: [
      { pins: [[0, 0, 0], [1, 0, 1], [0, 1, 2]], closeTo: 2, openTo: 2.5, config: { pose: I } },
      { pins: [[1, 1, 0], [2, 1, 1], [1, 2, 0]], closeTo: 2.2, openTo: 2.6, config: { pose: P } },
    ],
  };
  const lift = 1;
  const s0 = manipulationState(m, 0, lift);
  assert.equal(s0.jaw, 2.5);
  closeV(s0.pins[2], [0, 1, 2.5 - 2 * 0.5]);
  const up = manipulationState(m, 0.25 - 1e-12, lift);
  closeV(up.pins[0], [0, 0, 2.5 + lift], 1e-6);
  assert.deepEqual(up.cells, m.steps[0].pins);
  const down = manipulationState(m, 0.5 - 1e-12, lift);
  assert.deepEqual(down.cells, m.steps[1].pins);
  closeV(down.pins[1], [2, 1, 2.5 - 0.5], 1e-6);
  const closing = manipulationState(m, 0.65, lift);
  assert.ok(closing.jaw < 2.5 && closing.jaw > 2.2);
  assert.ok(closing.u > 0 && closing.u < 1);
  const end = manipulationState(m, 1, lift);
  close(end.jaw, 2.6);
  assert.equal(end.u, 1);
  assert.equal(end.to, P);
  // The jaws never go below the step's close_to, and pins never go below z = 0 here.
  for (let t = 0; t <= 1; t += 0.01) {
    const s = manipulationState(m, t, lift);
    assert.ok(s.jaw >= 2.2 - 1e-12);
    for (const p of s.pins) assert.ok(p[2] >= 0);
  }
});

test('the top plate is drawn above the part at every jaw opening', () => {
  close(plateLift([[3, 1], [2, 1.5]], 1), 2 + 0.6);
  close(plateLift([[0.5, 1]], 2), 1.2);
});

test('ICS pose: the object frame origin goes to (x, y) and rotations compose about z', () => {
  // Grasp pose: part rotated by 0.3 about z and moved; reference (x0, y0).
  const pose = { R: rotZ(0.3), t: [1, 2, 0.5] };
  const ics = { theta0: 0.3, reference: [1.5, 2.5] };
  // The part point that sits at the reference in the grasp's pose:
  const c = Math.cos(-0.3);
  const s = Math.sin(-0.3);
  const d = [0.5, 0.5, -0.5];
  const o = [c * d[0] - s * d[1], s * d[0] + c * d[1], d[2]];
  closeV(applyPose3(pose, o), [1.5, 2.5, 0]);
  const q = icsPose(pose, ics, 4, -1, 1.0);
  closeV(applyPose3(q, o), [4, -1, 0]);
  const R = q.R;
  close(Math.atan2(R[1][0], R[0][0]), 1.0);
  // At the immobilizing configuration the pose is the grasp's.
  const same = icsPose(pose, ics, 1.5, 2.5, 0.3);
  closeV(same.t, pose.t);
});

test('the ICS stack puts larger θ higher and keeps θ₀ at the plane', async () => {
  const { stackPoint, sliceColor } = await import('../src/ics2d.js');
  const a = stackPoint(1, 2, 0.5, 0.5, 3);
  const b = stackPoint(1, 2, 0.7, 0.5, 3);
  close(b[1] - a[1], 0.6);
  close(a[0], b[0]);
  assert.notEqual(sliceColor(0, 5), sliceColor(4, 5));
});
