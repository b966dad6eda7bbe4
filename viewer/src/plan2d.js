// The 2D view of robot plans: obstacles, the polygon at its last guaranteed
// pose (solid when immobilized, dashed while only caged), the goal, the
// robots (discs), and the capture triangle of the parked robot (ch. 5) or
// the capture discs and the envelope swept by the group of motions under
// way (ch. 6).

import { applyPose2, bounds, captureTriangleAt, discsAt, lerpPose2, stepPoint } from './geom.js';

export const ROBOT_COLORS = ['#d55e00', '#0072b2', '#009e73'];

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
  for (const p of plan.path) pts.push(p.t);
  for (const g of plan.groups ?? []) {
    for (const v of plan.part.vertices) pts.push(applyPose2(g.hold, v));
    for (const o of g.envelope?.outlines ?? []) pts.push(...o);
  }
  return pts;
}

/** Size the canvas to its box and clear it: the 2D context, width, height. */
export function clearCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, w, h);
  return { ctx, w, h };
}

/** A closed polygon path (world points through the transform). */
export function path(ctx, tf, pts) {
  ctx.beginPath();
  pts.forEach((p, i) => {
    const q = tf.map(p);
    if (i === 0) ctx.moveTo(q[0], q[1]);
    else ctx.lineTo(q[0], q[1]);
  });
  ctx.closePath();
}

/**
 * Draw the robots' paths up to time t (lines and arcs, one colour per
 * robot); group g of `groups` (step indices) runs from t = g to g + 1.
 */
function trails(ctx, tf, plan, groups, t) {
  const n = Math.min(groups.length, Math.ceil(t));
  ctx.lineWidth = 1.2;
  for (let g = 0; g < n; g++) {
    const u = Math.min(1, t - g);
    for (const k of groups[g]) {
      const s = plan.steps[k];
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
}

/** A circle of radius r (world) about c. */
export function circle(ctx, tf, c, r) {
  const q = tf.map(c);
  ctx.beginPath();
  ctx.arc(q[0], q[1], Math.max(r * tf.s, 0.5), 0, 2 * Math.PI);
}

function polyline(ctx, tf, pts) {
  ctx.beginPath();
  pts.forEach((p, i) => {
    const q = tf.map(p);
    if (i === 0) ctx.moveTo(q[0], q[1]);
    else ctx.lineTo(q[0], q[1]);
  });
}

/**
 * What a ch. 6 plan shows at time t in group k: the path pose whose capture
 * discs hold the robots (interpolated toward the next one), the discs of
 * both, and the envelope swept during the group. Null for ch. 5 plans and
 * once the plan is done.
 */
export function groupOverlay(plan, t) {
  if (!plan.groups) return null;
  const n = plan.groups.length;
  const k = Math.min(Math.floor(t + 1e-9), n);
  if (k >= n) return null;
  const g = plan.groups[k];
  const u = Math.min(1, Math.max(0, t - k));
  return {
    group: k,
    hold: g.hold,
    next: g.next,
    pose: lerpPose2(g.hold, g.next, u),
    discs: discsAt(plan.micad, g.hold),
    nextDiscs: discsAt(plan.micad, g.next),
    envelope: g.envelope,
  };
}

/** Draw the plan at time t with robots at `robots` and the state of its step. */
export function drawPlan(canvas, plan, extent, timeline, robots, state, t) {
  const { ctx, w, h } = clearCanvas(canvas);
  const tf = fitTransform(extent, w, h, 24);
  const overlay = groupOverlay(plan, t);
  if (plan.path.length > 1) {
    // The object path (global planner or --path).
    ctx.strokeStyle = '#000000';
    ctx.setLineDash([4, 3]);
    ctx.lineWidth = 1;
    polyline(ctx, tf, plan.path.map((p) => p.t));
    ctx.stroke();
    ctx.setLineDash([]);
  } else {
    // Trace of the guaranteed poses.
    ctx.strokeStyle = '#9aa5b1';
    ctx.lineWidth = 1;
    polyline(ctx, tf, timeline.map((st) => st.pose.t));
    ctx.stroke();
  }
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
  if (overlay && !state.immobilizedNow) {
    // The envelope swept during this group: every pose the polygon can take.
    for (const o of overlay.envelope?.outlines ?? []) {
      path(ctx, tf, o);
      ctx.fillStyle = 'rgba(122, 155, 181, 0.10)';
      ctx.fill();
      ctx.strokeStyle = 'rgba(122, 155, 181, 0.7)';
      ctx.lineWidth = 0.6;
      ctx.stroke();
    }
  }
  if (overlay) {
    // Capture discs of the holding pose (solid) and of the next (dashed).
    overlay.discs.forEach((c, i) => {
      circle(ctx, tf, c, plan.micad.rho);
      ctx.fillStyle = ROBOT_COLORS[i] + '33';
      ctx.fill();
      ctx.strokeStyle = ROBOT_COLORS[i];
      ctx.lineWidth = 1.2;
      ctx.stroke();
    });
    ctx.setLineDash([3, 3]);
    overlay.nextDiscs.forEach((c, i) => {
      circle(ctx, tf, c, plan.micad.rho);
      ctx.strokeStyle = ROBOT_COLORS[i];
      ctx.lineWidth = 0.8;
      ctx.stroke();
    });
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
  const shown = overlay && !state.immobilizedNow ? overlay.pose : state.pose;
  path(ctx, tf, plan.part.vertices.map((v) => applyPose2(shown, v)));
  if (state.immobilizedNow ?? state.immobilized) {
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
  trails(ctx, tf, plan, timeline.groups, t);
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
  ctx.fillText(planCaption(plan, state, overlay), 8, 8);
}

/** The line above a plan: what is guaranteed about the polygon now. */
export function planCaption(plan, state, overlay) {
  if (state.immobilizedNow ?? state.immobilized) return 'immobilized: pose guaranteed';
  if (overlay) {
    const how = overlay.envelope?.method === 'corners' ? "Lemma 8's eight corner envelopes" : 'robots anywhere in the discs';
    return `caged but loose: somewhere in the envelope (blue outlines: ${how}); dashed: the path pose; circles: the capture discs`;
  }
  if (state.poseIndex === -1 && plan.startNote) return plan.startNote;
  return 'caged: the polygon is somewhere in its ICS (dashed: last guaranteed pose)';
}
