// The 2D view of robot plans: obstacles, the polygon at its last guaranteed
// pose (solid when immobilized, dashed while only caged), the goal, the
// robots (discs) and the capture triangle of the parked robot.

import { applyPose2, bounds, captureTriangleAt, stepPoint } from './geom.js';

const ROBOT_COLORS = ['#d55e00', '#0072b2', '#009e73'];

/** World → canvas transform fitting the given points. */
export function fitTransform(pts, w, h, pad) {
  const b = bounds(pts);
  const sx = (w - 2 * pad) / Math.max(b.max[0] - b.min[0], 1e-9);
  const sy = (h - 2 * pad) / Math.max(b.max[1] - b.min[1], 1e-9);
  const s = Math.min(sx, sy);
  const cx = (b.min[0] + b.max[0]) / 2;
  const cy = (b.min[1] + b.max[1]) / 2;
  return { s, map: (p) => [w / 2 + (p[0] - cx) * s, h / 2 - (p[1] - cy) * s] };
}

/** Every point the plan can show, for a fixed view over the whole plan. */
export function planExtent(plan, timeline) {
  const pts = [];
  const r = plan.radius;
  for (const st of timeline) {
    for (const p of st.robots) pts.push([p[0] - r, p[1] - r], [p[0] + r, p[1] + r]);
    for (const v of plan.part.vertices) pts.push(applyPose2(st.pose, v));
  }
  if (plan.goal) for (const v of plan.part.vertices) pts.push(applyPose2(plan.goal, v));
  for (const o of plan.obstacles) pts.push(...o);
  for (const c of plan.captureTriangles) for (const st of timeline) pts.push(...c.triangle.map((p) => applyPose2(st.pose, p)));
  return pts;
}

function path(ctx, tf, pts) {
  ctx.beginPath();
  pts.forEach((p, i) => {
    const q = tf.map(p);
    if (i === 0) ctx.moveTo(q[0], q[1]);
    else ctx.lineTo(q[0], q[1]);
  });
  ctx.closePath();
}

/** Draw the robots' paths up to time t (lines and arcs, one colour per robot). */
function trails(ctx, tf, plan, t) {
  const n = Math.min(plan.steps.length, Math.ceil(t));
  ctx.lineWidth = 1.2;
  for (let k = 0; k < n; k++) {
    const s = plan.steps[k];
    const u = Math.min(1, t - k);
    ctx.strokeStyle = ROBOT_COLORS[s.robot] + '99';
    ctx.beginPath();
    const m = s.motion === 'arc' ? 12 : 1;
    for (let j = 0; j <= m; j++) {
      const q = tf.map(stepPoint(s, (u * j) / m));
      if (j === 0) ctx.moveTo(q[0], q[1]);
      else ctx.lineTo(q[0], q[1]);
    }
    ctx.stroke();
  }
}

/** Draw the plan at time t with robots at `robots` and the state of its step. */
export function drawPlan(canvas, plan, extent, timeline, robots, state, t) {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, w, h);
  const tf = fitTransform(extent, w, h, 24);
  // Trace of the guaranteed poses.
  ctx.strokeStyle = '#9aa5b1';
  ctx.lineWidth = 1;
  ctx.beginPath();
  timeline.forEach((st, i) => {
    const q = tf.map(st.pose.t);
    if (i === 0) ctx.moveTo(q[0], q[1]);
    else ctx.lineTo(q[0], q[1]);
  });
  ctx.stroke();
  for (const o of plan.obstacles) {
    path(ctx, tf, o);
    ctx.fillStyle = '#8d8d8d';
    ctx.fill();
  }
  if (plan.goal) {
    path(ctx, tf, plan.part.vertices.map((v) => applyPose2(plan.goal, v)));
    ctx.setLineDash([6, 4]);
    ctx.strokeStyle = '#2e7d32';
    ctx.lineWidth = 1.5;
    ctx.stroke();
    ctx.setLineDash([]);
  }
  if (state.parked !== null && state.parked !== undefined) {
    const tri = captureTriangleAt(plan, state.parked, state.pose);
    if (tri) {
      path(ctx, tf, tri);
      ctx.fillStyle = 'rgba(42, 157, 143, 0.25)';
      ctx.fill();
      ctx.strokeStyle = '#2a9d8f';
      ctx.lineWidth = 1.2;
      ctx.stroke();
    }
  }
  path(ctx, tf, plan.part.vertices.map((v) => applyPose2(state.pose, v)));
  if (state.immobilized) {
    ctx.fillStyle = 'rgba(74, 127, 181, 0.85)';
    ctx.fill();
    ctx.strokeStyle = '#1c3550';
    ctx.lineWidth = 1.5;
    ctx.stroke();
  } else {
    ctx.fillStyle = 'rgba(74, 127, 181, 0.25)';
    ctx.fill();
    ctx.setLineDash([5, 4]);
    ctx.strokeStyle = '#1c3550';
    ctx.lineWidth = 1.5;
    ctx.stroke();
    ctx.setLineDash([]);
  }
  trails(ctx, tf, plan, t);
  robots.forEach((p, i) => {
    const q = tf.map(p);
    ctx.beginPath();
    ctx.arc(q[0], q[1], plan.radius * tf.s, 0, 2 * Math.PI);
    ctx.fillStyle = ROBOT_COLORS[i] + 'cc';
    ctx.fill();
    ctx.strokeStyle = '#222';
    ctx.lineWidth = 1;
    ctx.stroke();
    ctx.fillStyle = '#fff';
    ctx.font = 'bold 12px sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(String(i), q[0], q[1]);
  });
  ctx.fillStyle = '#333';
  ctx.font = '12px sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  let caption = 'caged: the polygon is somewhere in its ICS (dashed: last guaranteed pose)';
  if (state.immobilized) caption = 'immobilized: pose guaranteed';
  else if (state.poseIndex === -1 && plan.startNote) caption = plan.startNote;
  ctx.fillText(caption, 8, 8);
}
