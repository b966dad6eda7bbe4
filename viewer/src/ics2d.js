// The ICS region V(δ*) of a grasp: on the left seen from above, every slice
// T(δ*, θ) (the positions of the object frame's origin for which the three
// pins stay clear of the part) coloured by θ, the scrubbed slice filled,
// the pins and the immobilizing configuration; on the right the same slices
// stacked along θ (vertical), as in the thesis's Fig. 4.13.

import { fitTransform } from './plan2d.js';

/** Colour of slice k of n (blue → purple → orange along θ). */
export function sliceColor(k, n, alpha = 1) {
  const f = n > 1 ? k / (n - 1) : 0;
  return `hsla(${Math.round(220 + 170 * f) % 360}, 70%, 50%, ${alpha})`;
}

/**
 * Oblique projection of (x, y, θ) for the stacked view: the plane turned by
 * 30° and squashed, θ (scaled by `zs` about θ₀) vertical.
 */
export function stackPoint(x, y, theta, theta0, zs) {
  const c = Math.cos(Math.PI / 6);
  const s = Math.sin(Math.PI / 6);
  return [c * x - s * y, 0.4 * (s * x + c * y) + (theta - theta0) * zs];
}

function polygon(ctx, tf, pts) {
  ctx.beginPath();
  pts.forEach((p, j) => {
    const q = tf.map(p);
    if (j === 0) ctx.moveTo(q[0], q[1]);
    else ctx.lineTo(q[0], q[1]);
  });
  ctx.closePath();
}

export function drawIcs(canvas, gr, device, k) {
  const ics = gr.ics;
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  canvas.width = Math.round(w * dpr);
  canvas.height = Math.round(h * dpr);
  const ctx = canvas.getContext('2d');
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, w, h);
  const pins = gr.pins.map((p) => [p[0] * device.pitch, p[1] * device.pitch]);
  const pts = ics.slices.flatMap((s) => s.triangle).concat([ics.reference]);
  const half = w / 2;
  const tf = fitTransform(pts, half, h, 18);
  const n = ics.slices.length;
  ics.slices.forEach((s, i) => {
    polygon(ctx, tf, s.triangle);
    if (i === k) {
      ctx.fillStyle = sliceColor(i, n, 0.55);
      ctx.fill();
      ctx.lineWidth = 2;
    } else {
      ctx.lineWidth = 0.7;
    }
    ctx.strokeStyle = sliceColor(i, n);
    ctx.stroke();
  });
  // The stack along θ.
  const b = pts.reduce((m, p) => Math.max(m, Math.abs(p[0] - ics.reference[0]), Math.abs(p[1] - ics.reference[1])), 1e-9);
  const width = Math.max(ics.thetaRange[1] - ics.thetaRange[0], 1e-9);
  const zs = (2.2 * b) / width;
  const proj = (p, th) => stackPoint(p[0] - ics.reference[0], p[1] - ics.reference[1], th, ics.theta0, zs);
  const stackPts = ics.slices.flatMap((s) => s.triangle.map((p) => proj(p, s.theta)));
  const fit = fitTransform(stackPts, half, h, 18);
  const tf2 = { s: fit.s, map: (p) => { const q = fit.map(p); return [q[0] + half, q[1]]; } };
  ctx.strokeStyle = '#ddd';
  ctx.beginPath();
  ctx.moveTo(half, 8);
  ctx.lineTo(half, h - 8);
  ctx.stroke();
  ics.slices.forEach((s, i) => {
    polygon(ctx, tf2, s.triangle.map((p) => proj(p, s.theta)));
    ctx.fillStyle = sliceColor(i, n, i === k ? 0.9 : 0.18);
    ctx.fill();
    ctx.lineWidth = i === k ? 2 : 0.6;
    ctx.strokeStyle = i === k ? '#222' : sliceColor(i, n);
    ctx.stroke();
  });
  ctx.fillStyle = '#555';
  ctx.font = '11px sans-serif';
  ctx.textAlign = 'right';
  ctx.fillText(`θ'' = ${ics.thetaRange[1].toFixed(3)} ↑`, w - 6, 18);
  ctx.fillText(`θ' = ${ics.thetaRange[0].toFixed(3)}`, w - 6, h - 10);
  const r = tf.map(ics.reference);
  ctx.fillStyle = '#c00000';
  ctx.beginPath();
  ctx.arc(r[0], r[1], 3.5, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = '#333';
  ctx.font = '11px sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  const inView = pins.filter((p) => {
    const q = tf.map(p);
    return q[0] >= 0 && q[0] <= half && q[1] >= 0 && q[1] <= h;
  });
  ctx.fillText(`slice ${k + 1}/${n}: θ = ${ics.slices[k].theta.toFixed(4)} rad; red: immobilizing configuration` + (inView.length ? '; orange: pins' : ''), 6, 6);
  ctx.fillStyle = '#d55e00';
  for (const p of inView) {
    const q = tf.map(p);
    ctx.beginPath();
    ctx.arc(q[0], q[1], 3, 0, 2 * Math.PI);
    ctx.fill();
  }
}
