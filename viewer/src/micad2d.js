// The 2D view of a MICaD triple (thesis §6.2, Fig. 6.13): the polygon at
// the identity pose, the envelope of every pose caged by robots anywhere in
// the discs (outlines of K(θ)), the three capture discs of radius ρ, the
// robots immobilizing the polygon (radius r) and where the normals meet.

import { clearCanvas, circle, fitTransform, path, ROBOT_COLORS } from './plan2d.js';

/** Every point the triple's picture shows. */
export function micadExtent(model, item) {
  const pts = model.part.vertices.slice();
  const r = item.rho + model.radius;
  for (const c of item.centers) pts.push([c[0] - r, c[1] - r], [c[0] + r, c[1] + r]);
  for (const o of item.envelope) pts.push(...o);
  return pts;
}

export function drawMicad(canvas, model, item) {
  const { ctx, w, h } = clearCanvas(canvas);
  const tf = fitTransform(micadExtent(model, item), w, h, 24);
  for (const o of item.envelope) {
    path(ctx, tf, o);
    ctx.strokeStyle = 'rgba(122, 155, 181, 0.6)';
    ctx.lineWidth = 0.6;
    ctx.stroke();
  }
  path(ctx, tf, model.part.vertices);
  ctx.fillStyle = 'rgba(74, 127, 181, 0.85)';
  ctx.fill();
  ctx.strokeStyle = '#1c3550';
  ctx.lineWidth = 1.5;
  ctx.stroke();
  // The grasped edges, thick.
  const n = model.part.vertices.length;
  item.edges.forEach((e, i) => {
    const a = tf.map(model.part.vertices[e]);
    const b = tf.map(model.part.vertices[(e + 1) % n]);
    ctx.beginPath();
    ctx.moveTo(a[0], a[1]);
    ctx.lineTo(b[0], b[1]);
    ctx.strokeStyle = ROBOT_COLORS[i];
    ctx.lineWidth = 3;
    ctx.stroke();
  });
  item.centers.forEach((c, i) => {
    circle(ctx, tf, c, item.rho);
    ctx.fillStyle = ROBOT_COLORS[i] + '33';
    ctx.fill();
    ctx.strokeStyle = ROBOT_COLORS[i];
    ctx.lineWidth = 1.4;
    ctx.stroke();
    const q = tf.map(c);
    ctx.fillStyle = ROBOT_COLORS[i];
    ctx.fillRect(q[0] - 2, q[1] - 2, 4, 4);
  });
  item.immobilizing.forEach((p, i) => {
    circle(ctx, tf, p, model.radius);
    ctx.strokeStyle = ROBOT_COLORS[i];
    ctx.lineWidth = 1;
    ctx.setLineDash([4, 3]);
    ctx.stroke();
    ctx.setLineDash([]);
    const q = tf.map(p);
    ctx.fillStyle = '#222';
    ctx.font = 'bold 12px sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(String(i), q[0], q[1]);
  });
  const c = tf.map(item.concurrency);
  ctx.beginPath();
  ctx.arc(c[0], c[1], 3, 0, 2 * Math.PI);
  ctx.fillStyle = '#000';
  ctx.fill();
  ctx.fillStyle = '#333';
  ctx.font = '12px sans-serif';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillText(`capture discs of edges ${item.edges.join(', ')}: radius ρ = ${item.rho.toPrecision(5)}; dashed: the immobilizing robots; grey: K(θ) of every pose caged by robots in the discs`, 8, 8);
}
