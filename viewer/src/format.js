// What the list and the numbers panel show (pure; test/format.test.js).

/** A number with `d` significant digits, or "—" when absent. */
export function fmt(x, d = 4) {
  if (x === null || x === undefined || !Number.isFinite(x)) return '—';
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e6 || a < 1e-4) return x.toExponential(d - 1);
  return Number(x.toPrecision(d)).toString();
}

export function fmtList(xs, d = 3) {
  return '[' + xs.map((x) => fmt(x, d)).join(', ') + ']';
}

function deg(rad) {
  return (rad * 180) / Math.PI;
}

/** One line of the list for item k of a fixture or grasp set. */
export function listLabel(model, item) {
  if (model.kind === 'robots micad') {
    return `#${item.index} edges ${item.edges.join(',')}: ρ ${fmt(item.rho, 4)} (${item.case})${item.index === 0 ? ', chosen' : ''}`;
  }
  if (model.kind === 'fixture') {
    return `#${item.index} type ${item.type}, faces ${item.faces.join(',')}, margin ${fmt(item.margin, 3)}`;
  }
  const ds = item.ics ? item.ics.deltaStar : item.deltaStar;
  return `#${item.index} bottom ${item.bottomFace}, pins ${item.pinFaces.join(',')}, margin ${fmt(item.margin, 3)}` + (ds !== null && ds !== undefined ? `, δ* ${fmt(ds, 3)}` : '');
}

/** The numbers panel of a picked fixture or grasp: [label, value] rows. */
export function itemNumbers(model, item) {
  const rows = [];
  if (model.kind === 'robots micad') {
    rows.push(['triple', `#${item.index}${item.index === 0 ? ' (the one the result reports)' : ''}`]);
    rows.push(['edges', item.edges.join(', ')]);
    rows.push(['disc radius ρ', fmt(item.rho, 6)]);
    rows.push(['case', `${item.case}${item.lemma5Root ? ' (root of Lemma 5)' : ''}`]);
    rows.push(['capture distances R₀₁, R₁₂, R₂₀', fmtList(item.captureDistances, 5)]);
    rows.push(['normals meet at', fmtList(item.concurrency, 5)]);
    item.immobilizing.forEach((p, i) => rows.push([`robot ${i} (immobilizing)`, fmtList(p, 5)]));
    rows.push(['robot radius', fmt(model.radius, 6)]);
    rows.push(['triples', `${model.triples} (${model.withoutDiscs} without discs)`]);
    return rows;
  }
  if (model.kind === 'fixture') {
    rows.push(['fixture', `#${item.index} (type ${item.type})`]);
    rows.push(['faces touched', item.faces.join(', ')]);
    rows.push(['immobility margin', fmt(item.margin, 6)]);
    rows.push(['equilibrium weights', fmtList(item.weights, 4)]);
    rows.push(['stable (§3.3.2)', item.stable === null ? '—' : item.stable ? 'yes' : 'no']);
    rows.push(['plate separation δ', fmt(item.separation, 6)]);
    rows.push(['plate levels z₁, z₂', fmtList(item.plateLevels, 4)]);
    item.locators.forEach((l, i) => {
      rows.push([`locator ${i}`, `plate ${l.plate}, cell [${l.cell.join(', ')}], height ${l.height}`]);
    });
    return rows;
  }
  rows.push(['grasp', `#${item.index}`]);
  rows.push(['bottom face', String(item.bottomFace)]);
  rows.push(['pin faces', item.pinFaces.join(', ')]);
  rows.push(['immobility margin', fmt(item.margin, 6)]);
  rows.push(['equilibrium weights', fmtList(item.weights, 4)]);
  rows.push(['jaw separation δ₀', fmt(item.jaw, 6)]);
  item.pins.forEach((p, i) => rows.push([`pin ${i}`, `cell [${p[0]}, ${p[1]}], height ${p[2]}`]));
  const ics = item.ics;
  const ds = ics ? ics.deltaStar : item.deltaStar;
  const tr = ics ? ics.thetaRange : item.thetaRange;
  rows.push(['δ* (max ICS opening)', fmt(ds, 6)]);
  rows.push(['θ range at δ*', tr ? `${fmtList(tr, 4)} (${fmt(deg(tr[1] - tr[0]), 3)}° wide)` : '—']);
  return rows;
}

/** Numbers of a plan model at step k. */
export function planNumbers(model, k, state) {
  const rows = [];
  if (model.kind === 'manipulate') {
    const n = model.steps.length - 1;
    const s = model.steps[Math.min(k, n)];
    rows.push(['step', `${k} of ${n}`]);
    rows.push(['node', String(s.node)]);
    rows.push(['pins [c, r, h]', s.pins.map((p) => `[${p.join(',')}]`).join(' ')]);
    rows.push(['close to δ₀', fmt(s.closeTo, 6)]);
    rows.push(['open to δ*', fmt(s.openTo, 6)]);
    rows.push(['configuration x, y, θ', fmtList([s.config.x, s.config.y, s.config.theta], 5)]);
    rows.push(['bottom face', String(s.config.bottomFace)]);
    return rows;
  }
  if (model.groups) return followNumbers(model, k, state);
  const n = model.steps.length;
  rows.push(['step', `${k} of ${n}`]);
  if (k > 0) {
    const s = model.steps[k - 1];
    rows.push(['last move', `robot ${s.robot} ${s.motion === 'arc' ? `arc of ${fmt(deg(s.angle), 3)}°` : 'line'}`]);
  }
  rows.push(['polygon', state.immobilized ? 'immobilized (pose guaranteed)' : 'caged (somewhere in its ICS)']);
  const p = state.pose;
  rows.push([state.immobilized ? 'pose x, y, θ' : 'last guaranteed pose', fmtList([p.t[0], p.t[1], p.theta], 5)]);
  state.robots.forEach((r, i) => rows.push([`robot ${i}`, fmtList(r, 5)]));
  if (state.parked !== null && state.parked !== undefined) rows.push(['parked in capture triangle', `robot ${state.parked}`]);
  if (model.grasp) {
    const g = model.grasp;
    rows.push(['δ* (robot 0)', fmt(g.deltaStar, 6)]);
    rows.push(['equilibrium weights', fmtList(g.weights, 4)]);
    if (g.thetaRange) rows.push(['θ range at δ*', fmtList(g.thetaRange, 4)]);
    if (g.gamma !== null) rows.push(['capture angle γ', `${fmt(deg(g.gamma), 4)}°`]);
  }
  return rows;
}

/** Numbers of a path-following plan (ch. 6) after k of its groups. */
function followNumbers(model, k, state) {
  const rows = [];
  const n = model.groups.length;
  rows.push(['group', `${k} of ${n} (three robots move together)`]);
  const g = model.groups[Math.min(k, n - 1)];
  const size = model.steps.find((s) => s.group === Math.min(k, n - 1))?.stepSize;
  if (k < n) {
    rows.push(['path parameter s', fmt(g.s, 6)]);
    rows.push(['next advance δ', size === 0 ? '0 (closing onto the goal)' : fmt(size, 5)]);
  }
  const im = state.immobilizedNow ?? state.immobilized;
  rows.push(['polygon', im ? 'immobilized (pose guaranteed)' : 'caged but loose (somewhere in the envelope)']);
  rows.push(['guaranteed pose x, y, θ', im ? fmtList([state.pose.t[0], state.pose.t[1], state.pose.theta], 5) : '— (none while caged)']);
  if (k < n && !im) rows.push(['path pose p(s) x, y, θ', fmtList([g.hold.t[0], g.hold.t[1], g.hold.theta], 5)]);
  if (k < n && g.envelope) rows.push(['envelope', g.envelope.method === 'corners' ? "Lemma 8's eight corners (the discs' one meets an obstacle)" : 'robots anywhere in the capture discs']);
  state.robots.forEach((r, i) => rows.push([`robot ${i}`, fmtList(r, 5)]));
  rows.push(['capture discs', `edges ${model.micad.edges.join(', ')}, radius ρ ${fmt(model.micad.rho, 5)}`]);
  rows.push(['path', `${model.path.length} poses${model.grownBy > 0 ? `, planned for the polygon grown by ${fmt(model.grownBy, 4)}` : ''}`]);
  if (model.obstaclesAvoided > 0) rows.push(['obstacles', `${model.obstaclesAvoided}${model.obstacles.length === 0 ? ' (not drawn: pass --obstacles FILE)' : ''}`]);
  if (model.halvings !== null) rows.push(['steps halved by CLEAR', String(model.halvings)]);
  return rows;
}

/** Numbers of a jamming result at configuration k. */
export function jammingNumbers(model, k) {
  const c = model.contacts[k];
  const r = model.range;
  const rows = [];
  rows.push(['orientation θ', `${fmt(deg(c.theta), 4)}° (${k + 1} of ${model.contacts.length})`]);
  rows.push(['equilibrium with friction', c.jams ? 'possible: the push can jam' : 'none: no jamming here']);
  rows.push(['jamming range θ′, θ″', `${fmt(deg(r.cw), 5)}° … ${fmt(deg(r.ccw), 5)}° (${r.method})`]);
  rows.push(['caged range (ch. 5)', r.ics ? `${fmt(deg(r.ics[0]), 5)}° … ${fmt(deg(r.ics[1]), 5)}°` : '—']);
  rows.push(['friction angle α_f', `${fmt(deg(model.friction.angle), 4)}°`]);
  rows.push(['robot radius', fmt(model.friction.radius, 5)]);
  rows.push(['support friction F/W', model.friction.forceRatio === null ? 'none' : fmt(model.friction.forceRatio, 4)]);
  rows.push(['edges (robot 0 pushes the first)', model.edges.join(', ')]);
  rows.push(['push direction', `${fmt(deg(model.direction), 5)}°`]);
  rows.push(['robot 0 opening δ', fmt(c.delta, 5)]);
  if (model.sweep.rows.length > 0) rows.push(['sweep', `${model.sweep.rows.length} rows over ${model.sweep.parameter}`]);
  return rows;
}

/** The sort keys offered for a fixture or grasp set: [key, label]. */
export function sortKeys(model) {
  if (model.kind === 'robots micad') {
    return [
      ['index', 'in result order (largest discs first)'],
      ['rho', 'largest ρ first'],
    ];
  }
  const keys = [
    ['index', 'in result order'],
    ['margin', 'largest margin first'],
  ];
  if (model.kind === 'grasp' && model.items.some((it) => it.ics || it.deltaStar !== null)) {
    keys.push(['opening', 'largest δ* − δ₀ first'], ['range', 'widest ICS θ range first']);
  }
  return keys;
}

function opening(it) {
  if (it.ics) return it.ics.deltaStar - it.ics.delta0;
  return it.deltaStar !== null ? it.deltaStar - it.jaw : -Infinity;
}

function range(it) {
  const r = it.ics ? it.ics.thetaRange : it.thetaRange;
  return r ? r[1] - r[0] : -Infinity;
}

/** Item indices in the order of a sort key (ties keep result order). */
export function sortOrder(model, key) {
  const idx = model.items.map((_, k) => k);
  const val = { margin: (it) => it.margin, opening, range, rho: (it) => it.rho }[key];
  if (!val) return idx;
  const v = model.items.map(val);
  return idx.sort((a, b) => v[b] - v[a] || a - b);
}
