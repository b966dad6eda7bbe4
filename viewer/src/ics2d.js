// The ICS region V(δ*) of a grasp seen from above: every slice T(δ*, θ)
// (the positions of the object frame's origin for which the three pins
// stay clear of the part), coloured by θ, the scrubbed slice filled, the
// pins and the immobilizing configuration.

import { fitTransform } from './plan2d.js';

/** Colour of slice k of n (blue → orange along θ). */
export function sliceColor(k, n) {
  const f = n > 1 ? k / (n - 1) : 0;
  const r = Math.round(40 + 200 * f);
  const g = Math.round(110 + 60 * (1 - f));
  const b = Math.round(220 - 150 * f);
  return `rgb(${r}, ${g}, ${b})`;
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
  const tf = fitTransform(pts, w, h, 16);
  const n = ics.slices.length;
  ics.slices.forEach((s, i) => {
    ctx.beginPath();
    s.triangle.forEach((p, j) => {
      const q = tf.map(p);
      if (j === 0) ctx.moveTo(q[0], q[1]);
      else ctx.lineTo(q[0], q[1]);
    });
    ctx.closePath();
    if (i === k) {
      ctx.fillStyle = sliceColor(i, n);
      ctx.globalAlpha = 0.6;
      ctx.fill();
      ctx.globalAlpha = 1;
      ctx.lineWidth = 2;
    } else {
      ctx.lineWidth = 0.7;
    }
    ctx.strokeStyle = sliceColor(i, n);
    ctx.stroke();
  });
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
    return q[0] >= 0 && q[0] <= w && q[1] >= 0 && q[1] <= h;
  }).length;
  ctx.fillText(`slice ${k + 1}/${n}: θ = ${ics.slices[k].theta.toFixed(4)} rad; red: immobilizing configuration` + (inView ? '; dots: pins' : ''), 6, 6);
  ctx.fillStyle = '#d55e00';
  for (const p of pins) {
    const q = tf.map(p);
    ctx.beginPath();
    ctx.arc(q[0], q[1], 3, 0, 2 * Math.PI);
    ctx.fill();
  }
}
