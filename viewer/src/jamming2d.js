// The 2D views of a jamming result (thesis §7.3–7.4): the push grasp with
// the polygon at one orientation θ touching the three robots, the friction
// cones at the contacts, and a gauge of the orientations (the ch. 5 range
// where the polygon stays caged, the jamming range [θ′, θ″] where an
// equilibrium with friction exists, and θ); and the sweep's θ′, θ″ against
// the swept parameter as a plot.

import { applyPose2 } from './geom.js';
import { clearCanvas, circle, fitTransform, path, ROBOT_COLORS } from './plan2d.js';

const JAM = '#c0392b';
const FREE = '#2e7d32';

/** Every point the pictures of the result show (fixed over the slider). */
export function jammingExtent(model) {
  const pts = model.part.vertices.slice();
  const r = model.friction.radius;
  for (const c of model.contacts) {
    for (const v of model.part.vertices) pts.push(applyPose2({ theta: c.theta, t: c.t }, v));
    for (const q of c.robots) pts.push([q[0] - r, q[1] - r], [q[0] + r, q[1] + r]);
  }
  return pts;
}

function cone(ctx, tf, p, n, alpha, len, color) {
  const rot = (a) => [Math.cos(a) * n[0] - Math.sin(a) * n[1], Math.sin(a) * n[0] + Math.cos(a) * n[1]];
  const a = rot(alpha);
  const b = rot(-alpha);
  const q = [p, [p[0] + a[0] * len, p[1] + a[1] * len], [p[0] + b[0] * len, p[1] + b[1] * len]];
  path(ctx, tf, q);
  ctx.fillStyle = color + '2e';
  ctx.fill();
  ctx.strokeStyle = color;
  ctx.lineWidth = 1;
  ctx.stroke();
}

/** The push grasp with the polygon at configuration k. */
export function drawJamming(canvas, model, extent, k) {
  const { ctx, w, h } = clearCanvas(canvas);
  const tf = fitTransform(extent, w, h - 40, 24);
  const c = model.contacts[k];
  const color = c.jams ? JAM : FREE;
  const diam = Math.max(...model.part.vertices.flatMap((p) => model.part.vertices.map((q) => Math.hypot(p[0] - q[0], p[1] - q[1]))));
  // The immobilized polygon.
  path(ctx, tf, model.part.vertices);
  ctx.fillStyle = 'rgba(74, 127, 181, 0.25)';
  ctx.fill();
  ctx.strokeStyle = '#1c3550';
  ctx.lineWidth = 1;
  ctx.stroke();
  // Robot 0's push line.
  const u = [Math.cos(model.direction), Math.sin(model.direction)];
  const q0 = model.robots[0];
  const a = tf.map([q0[0] - u[0] * 0.6 * diam, q0[1] - u[1] * 0.6 * diam]);
  const b = tf.map([q0[0] + u[0] * 0.2 * diam, q0[1] + u[1] * 0.2 * diam]);
  ctx.beginPath();
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.setLineDash([2, 3]);
  ctx.strokeStyle = '#555';
  ctx.stroke();
  ctx.setLineDash([]);
  // The polygon at θ, its cones and robots.
  path(ctx, tf, model.part.vertices.map((v) => applyPose2({ theta: c.theta, t: c.t }, v)));
  ctx.setLineDash([6, 4]);
  ctx.strokeStyle = color;
  ctx.lineWidth = 1.6;
  ctx.stroke();
  ctx.setLineDash([]);
  for (let i = 0; i < 3; i++) cone(ctx, tf, c.contacts[i], c.normals[i], model.friction.angle, 0.5 * diam, color);
  c.robots.forEach((p, i) => {
    if (model.friction.radius > 0) {
      circle(ctx, tf, p, model.friction.radius);
      ctx.fillStyle = ROBOT_COLORS[i] + '99';
      ctx.fill();
      ctx.strokeStyle = '#222';
      ctx.lineWidth = 1;
      ctx.stroke();
    }
    const q = tf.map(p);
    ctx.beginPath();
    ctx.arc(q[0], q[1], 3, 0, 2 * Math.PI);
    ctx.fillStyle = ROBOT_COLORS[i];
    ctx.fill();
  });
  ctx.fillStyle = '#333';
  ctx.font = '12px sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  const deg = (x) => ((x * 180) / Math.PI).toFixed(2);
  ctx.fillText(
    c.jams
      ? `θ = ${deg(c.theta)}°: in the jamming range, an equilibrium with friction exists (the push can stop here)`
      : `θ = ${deg(c.theta)}°: outside the jamming range, no equilibrium (the push turns the polygon on)`,
    8,
    8,
  );
  gauge(ctx, model, c.theta, 24, h - 30, w - 48);
}

/** The orientation gauge: caged range (grey), jamming range, θ. */
function gauge(ctx, model, theta, x, y, width) {
  const r = model.range;
  const lo = Math.min(r.cw, r.ics ? r.ics[0] : r.cw, ...model.contacts.map((c) => c.theta));
  const hi = Math.max(r.ccw, r.ics ? r.ics[1] : r.ccw, ...model.contacts.map((c) => c.theta));
  const X = (t) => x + ((t - lo) / Math.max(hi - lo, 1e-12)) * width;
  ctx.fillStyle = '#dde3ea';
  ctx.fillRect(X(lo), y, X(hi) - X(lo), 10);
  ctx.fillStyle = JAM + 'aa';
  ctx.fillRect(X(r.cw), y, Math.max(1, X(r.ccw) - X(r.cw)), 10);
  ctx.fillStyle = '#000';
  ctx.fillRect(X(0) - 0.5, y - 3, 1, 16);
  ctx.beginPath();
  ctx.moveTo(X(theta), y - 2);
  ctx.lineTo(X(theta) - 5, y - 9);
  ctx.lineTo(X(theta) + 5, y - 9);
  ctx.closePath();
  ctx.fill();
  ctx.font = '11px sans-serif';
  ctx.textBaseline = 'top';
  ctx.textAlign = 'left';
  const deg = (v) => `${((v * 180) / Math.PI).toFixed(1)}°`;
  ctx.fillText(`${deg(lo)}`, X(lo), y + 12);
  ctx.textAlign = 'right';
  ctx.fillText(`${deg(hi)}`, X(hi), y + 12);
  ctx.textAlign = 'center';
  ctx.fillText(`jamming range θ′ = ${deg(r.cw)} … θ″ = ${deg(r.ccw)} (red); grey: caged (ch. 5)`, x + width / 2, y + 12);
}

/** Nice tick step for a span. */
export function tickStep(span, n = 6) {
  const raw = span / n;
  const p = 10 ** Math.floor(Math.log10(raw));
  for (const m of [1, 2, 5, 10]) if (m * p >= raw) return m * p;
  return 10 * p;
}

/** The sweep plot: θ′ and θ″ (degrees) against the parameter. */
export function drawSweep(canvas, model) {
  const { ctx, w, h } = clearCanvas(canvas);
  const rows = model.sweep.rows;
  const isDir = model.sweep.parameter === 'direction';
  const xs = rows.map((r) => (isDir ? (r.parameter * 180) / Math.PI : r.parameter));
  const deg = (v) => (v * 180) / Math.PI;
  const ys = rows.flatMap((r) => [deg(r.cw), deg(r.ccw)]);
  const af = deg(model.friction.angle);
  ys.push(af, -af);
  const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  const [y0, y1] = [Math.min(...ys), Math.max(...ys)];
  const L = 56;
  const R = 16;
  const T = 24;
  const B = 40;
  const X = (v) => L + ((v - x0) / Math.max(x1 - x0, 1e-12)) * (w - L - R);
  const Y = (v) => h - B - ((v - y0) / Math.max(y1 - y0, 1e-12)) * (h - T - B);
  ctx.strokeStyle = '#999';
  ctx.lineWidth = 1;
  ctx.strokeRect(L, T, w - L - R, h - T - B);
  ctx.fillStyle = '#333';
  ctx.font = '11px sans-serif';
  const sx = tickStep(x1 - x0 || 1);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (let v = Math.ceil(x0 / sx) * sx; v <= x1 + 1e-9; v += sx) {
    ctx.fillText(Number(v.toPrecision(6)).toString(), X(v), h - B + 4);
  }
  const sy = tickStep(y1 - y0 || 1);
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (let v = Math.ceil(y0 / sy) * sy; v <= y1 + 1e-9; v += sy) {
    ctx.fillText(Number(v.toPrecision(6)).toString(), L - 4, Y(v));
    ctx.strokeStyle = '#eee';
    ctx.beginPath();
    ctx.moveTo(L, Y(v));
    ctx.lineTo(w - R, Y(v));
    ctx.stroke();
  }
  ctx.setLineDash([4, 3]);
  ctx.strokeStyle = '#888';
  for (const v of [af, -af]) {
    ctx.beginPath();
    ctx.moveTo(L, Y(v));
    ctx.lineTo(w - R, Y(v));
    ctx.stroke();
  }
  ctx.setLineDash([]);
  for (const [key, color] of [
    ['ccw', FREE],
    ['cw', ROBOT_COLORS[1]],
  ]) {
    ctx.beginPath();
    rows.forEach((r, i) => {
      const q = [X(xs[i]), Y(deg(r[key]))];
      if (i === 0) ctx.moveTo(q[0], q[1]);
      else ctx.lineTo(q[0], q[1]);
    });
    ctx.strokeStyle = color;
    ctx.lineWidth = 2;
    ctx.stroke();
  }
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  ctx.fillStyle = '#333';
  const what = { direction: 'push direction (degrees)', radius: 'robot radius', 'force-ratio': 'F / W' }[model.sweep.parameter] ?? model.sweep.parameter;
  ctx.fillText(`θ″ (green) and θ′ (blue), degrees, against the ${what}; dashed: ±α_f`, w / 2, T - 4);
  ctx.textBaseline = 'bottom';
  ctx.fillText(what, w / 2, h - 4);
}
