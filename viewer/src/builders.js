// three.js objects for fixtures, grasps, ICS slices and manipulation states.

import {
  BoxGeometry,
  BufferGeometry,
  CircleGeometry,
  CylinderGeometry,
  DoubleSide,
  EdgesGeometry,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineLoop,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshStandardMaterial,
  Quaternion,
  SphereGeometry,
  Vector3,
} from 'three';
import { applyPose3, bounds, holeWindow, partTop, plateLift } from './geom.js';

export const COLORS = {
  part: 0x4a7fb5,
  plate: 0xb9bec4,
  hole: 0x50565c,
  locator: 0xd55e00,
  locator2: 0x009e73,
  contact: 0xc00000,
  ics: 0x2a9d8f,
};

function std(color, opts = {}) {
  return new MeshStandardMaterial({ color, roughness: 0.6, metalness: 0.1, ...opts });
}

/** The part as a solid with its edges, placed by a 3D pose. */
export function partMesh(part, pose, pick, opacity = 1) {
  const pts = part.vertices.map((v) => applyPose3(pose, v));
  const pos = [];
  for (const f of part.faces) {
    for (let k = 1; k + 1 < f.length; k++) {
      for (const i of [f[0], f[k], f[k + 1]]) pos.push(...pts[i]);
    }
  }
  const geo = new BufferGeometry();
  geo.setAttribute('position', new Float32BufferAttribute(pos, 3));
  geo.computeVertexNormals();
  const mat = std(COLORS.part, { transparent: opacity < 1, opacity, flatShading: true });
  const mesh = new Mesh(geo, mat);
  mesh.userData.pick = pick;
  const g = new Group();
  g.add(mesh);
  g.add(new LineSegments(new EdgesGeometry(geo, 10), new LineBasicMaterial({ color: 0x1c3550 })));
  return g;
}

function sphere(c, r, color, pick) {
  const m = new Mesh(new SphereGeometry(r, 24, 16), std(color));
  m.position.set(c[0], c[1], c[2]);
  if (pick) m.userData.pick = pick;
  return m;
}

/** A cylinder between two points. */
function rod(a, b, r, color, pick) {
  const va = new Vector3(...a);
  const vb = new Vector3(...b);
  const len = va.distanceTo(vb);
  const m = new Mesh(new CylinderGeometry(r, r, Math.max(len, 1e-6), 16), std(color));
  m.position.copy(va).add(vb).multiplyScalar(0.5);
  if (len > 0) {
    m.quaternion.copy(new Quaternion().setFromUnitVectors(new Vector3(0, 1, 0), vb.clone().sub(va).normalize()));
  }
  if (pick) m.userData.pick = pick;
  return m;
}

/**
 * A plate at height z, spanning [x0, x1] × [y0, y1], with holes at the
 * given (x, y) points; `face` is +1 when its working surface faces up.
 */
function plate(x0, x1, y0, y1, z, thick, face, holes, holeR, pick, opacity = 1) {
  const g = new Group();
  const box = new Mesh(
    new BoxGeometry(x1 - x0, y1 - y0, thick),
    std(COLORS.plate, { transparent: opacity < 1, opacity, depthWrite: opacity >= 1 }),
  );
  box.position.set((x0 + x1) / 2, (y0 + y1) / 2, z - (face * thick) / 2);
  box.userData.pick = pick;
  g.add(box);
  const holeGeo = new CircleGeometry(holeR, 16);
  const holeMat = new MeshBasicMaterial({ color: COLORS.hole, side: DoubleSide });
  for (const h of holes) {
    const m = new Mesh(holeGeo, holeMat);
    m.position.set(h[0], h[1], z + face * 0.05 * thick);
    g.add(m);
  }
  return g;
}

function gridHoles(c0, r0, grid, pitch) {
  const holes = [];
  for (let i = 0; i < grid; i++) for (let j = 0; j < grid; j++) holes.push([(c0 + i) * pitch, (r0 + j) * pitch]);
  return holes;
}

/** The span of a set of (x, y) points, padded. */
function span(pts, pad) {
  const b = bounds(pts);
  return [b.min[0] - pad, b.max[0] + pad, b.min[1] - pad, b.max[1] + pad];
}

/** A fixture: the part, both plates with their hole grids, the locators and contacts. */
export function fixtureGroup(model, f) {
  const d = model.device;
  const g = new Group();
  const placed = model.part.vertices.map((v) => applyPose3(f.pose, v));
  g.add(partMesh(model.part, f.pose, { what: 'part', text: `${model.part.name} (fixture #${f.index})` }));
  const thick = 0.15 * d.pitch;
  for (const plateNo of [1, 2]) {
    const locs = f.locators.filter((l) => l.plate === plateNo);
    const z = f.plateLevels[plateNo - 1];
    const face = plateNo === 1 ? 1 : -1;
    const [c0, r0] = holeWindow(locs.length ? locs.map((l) => l.cell) : [[0, 0]], d.grid);
    const holes = gridHoles(c0, r0, d.grid, d.pitch);
    const [x0, x1, y0, y1] = span(holes.concat(placed.map((p) => [p[0], p[1]])), 0.6 * d.pitch);
    g.add(plate(x0, x1, y0, y1, z, thick, face, holes, 0.12 * d.pitch, { what: `plate ${plateNo}`, text: `plate ${plateNo} at z = ${z.toPrecision(4)}` }, plateNo === 2 ? 0.45 : 1));
  }
  f.locators.forEach((l, i) => {
    const z = f.plateLevels[l.plate - 1];
    const base = [l.center[0], l.center[1], z];
    const text = `locator ${i}: plate ${l.plate}, cell [${l.cell.join(', ')}], height ${l.height}`;
    // As in the SVG pictures: plate-1 locators orange, plate-2 green.
    const color = l.plate === 1 ? COLORS.locator : COLORS.locator2;
    g.add(rod(base, l.center, 0.35 * d.radius, color, { what: 'locator', index: i, text }));
    g.add(sphere(l.center, d.radius, color, { what: 'locator', index: i, text }));
  });
  f.contacts.forEach((c, i) => g.add(sphere(c, 0.3 * d.radius, COLORS.contact, { what: 'contact', index: i, text: `contact ${i} at [${c.map((x) => x.toPrecision(4)).join(', ')}]` })));
  return g;
}

/**
 * Gripper parts common to grasps and manipulation: the bottom plate at
 * z = 0, the top plate `lift` above the jaw separation, the three pins and
 * their tips.
 */
function gripperGroup(model, tips, jaw, cells, window, extraPts, lift) {
  const d = model.device;
  const g = new Group();
  const holes = gridHoles(window[0], window[1], d.grid, d.pitch);
  const [x0, x1, y0, y1] = span(holes.concat(extraPts), 0.6 * d.pitch);
  const thick = 0.15 * d.pitch;
  g.add(plate(x0, x1, y0, y1, 0, thick, 1, [], 0, { what: 'bottom plate', text: 'bottom plate (z = 0)' }));
  const top = jaw + lift;
  g.add(plate(x0, x1, y0, y1, top, thick, -1, holes, 0.12 * d.pitch, { what: 'top plate', text: `top plate: jaw separation ${jaw.toPrecision(5)}` }, 0.35));
  tips.forEach((t, i) => {
    const text = `pin ${i}: cell [${cells[i][0]}, ${cells[i][1]}], height ${cells[i][2]}`;
    if (t[2] < top - 1e-9) {
      g.add(rod([t[0], t[1], top], t, 0.35 * d.radius, COLORS.locator, { what: 'pin', index: i, text }));
      g.add(sphere(t, d.radius, COLORS.locator, { what: 'pin', index: i, text }));
    }
  });
  return g;
}

/** A grasp: the part, the pin array, the bottom plate and the contacts. */
export function graspGroup(model, gr) {
  const placed = model.part.vertices.map((v) => applyPose3(gr.pose, v));
  const window = holeWindow(gr.pins.map((p) => [p[0], p[1]]), model.device.grid);
  const lift = plateLift([[partTop(model.part, gr.pose), gr.jaw]], model.device.pitch);
  const g = gripperGroup(model, gr.pinTips, gr.jaw, gr.pins, window, placed.map((p) => [p[0], p[1]]), lift);
  g.add(partMesh(model.part, gr.pose, { what: 'part', text: `${model.part.name} (grasp #${gr.index})` }));
  gr.contacts.forEach((c, i) => g.add(sphere(c, 0.3 * model.device.radius, COLORS.contact, { what: 'contact', index: i, text: `contact ${i} at [${c.map((x) => x.toPrecision(4)).join(', ')}]` })));
  return g;
}

/**
 * A grasp opened to δ* with the part at a configuration of one ICS slice:
 * the slice's triangle (positions of the object frame's origin) is drawn on
 * the bottom plate.
 */
export function icsGroup(model, gr, slice, pose) {
  const d = model.device;
  const tips = gr.pins.map((p) => [p[0] * d.pitch, p[1] * d.pitch, gr.ics.deltaStar - p[2] * d.heightStep]);
  const placed = model.part.vertices.map((v) => applyPose3(pose, v));
  const window = holeWindow(gr.pins.map((p) => [p[0], p[1]]), d.grid);
  const lift = plateLift([[partTop(model.part, pose), gr.ics.deltaStar]], d.pitch);
  const g = gripperGroup(model, tips, gr.ics.deltaStar, gr.pins, window, placed.map((p) => [p[0], p[1]]), lift);
  g.add(partMesh(model.part, pose, { what: 'part', text: `${model.part.name} inside V(δ*) at θ = ${slice.theta.toFixed(4)}` }, 0.85));
  const z = 2e-3 * d.pitch;
  const tri = new BufferGeometry().setFromPoints(slice.triangle.map((p) => new Vector3(p[0], p[1], z)));
  g.add(new LineLoop(tri, new LineBasicMaterial({ color: COLORS.ics, linewidth: 2 })));
  const fill = new BufferGeometry();
  fill.setAttribute('position', new Float32BufferAttribute(slice.triangle.flatMap((p) => [p[0], p[1], z]), 3));
  g.add(new Mesh(fill, new MeshBasicMaterial({ color: COLORS.ics, transparent: true, opacity: 0.45, side: DoubleSide })));
  return g;
}

/** Interpolate two 3D poses {R, t} (slerp of rotations) into a pose. */
export function interpolatePose(a, b, u) {
  const qa = quat(a.R);
  const qb = quat(b.R);
  const q = qa.slerp(qb, u);
  const m = new Matrix4().makeRotationFromQuaternion(q).elements;
  // Matrix4 elements are column-major.
  const R = [
    [m[0], m[4], m[8]],
    [m[1], m[5], m[9]],
    [m[2], m[6], m[10]],
  ];
  const t = a.t.map((x, i) => x + (b.t[i] - x) * u);
  return { R, t };
}

function quat(R) {
  const m = new Matrix4().set(R[0][0], R[0][1], R[0][2], 0, R[1][0], R[1][1], R[1][2], 0, R[2][0], R[2][1], R[2][2], 0, 0, 0, 0, 1);
  return new Quaternion().setFromRotationMatrix(m);
}

/** A state of an in-hand manipulation (geom.manipulationState). */
export function manipulationGroup(model, state, cells, lift) {
  const pose = interpolatePose(state.from, state.to, state.u);
  const all = [];
  for (const s of model.steps) for (const v of model.part.vertices) {
    const p = applyPose3(s.config.pose, v);
    all.push([p[0], p[1]]);
  }
  const g = gripperGroup(model, state.pins, state.jaw, cells, [0, 0], all, lift);
  g.add(partMesh(model.part, pose, { what: 'part', text: `${model.part.name} at step ${state.step}` }));
  // The goal, faint.
  const goal = partMesh(model.part, model.steps[model.steps.length - 1].config.pose, null, 0.18);
  goal.children[0].material.depthWrite = false;
  g.add(goal);
  return g;
}
