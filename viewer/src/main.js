// The page: reads window.ICS_DATA (pushed by the data/*.js scripts that
// `ics view` and `ics demo` write), lets the user pick a result, a fixture
// or grasp, scrub ICS slices and play plans.

import { KINDS_2D, readEntry } from './readers.js';
import { applyPose3, centroid, icsPose, manipulationState, partTop, plateLift, robotTimeline, robotsAt } from './geom.js';
import { itemNumbers, jammingNumbers, listLabel, planNumbers, sortKeys, sortOrder } from './format.js';
import { View3D } from './scene3d.js';
import { fixtureGroup, graspGroup, icsGroup, manipulationGroup } from './builders.js';
import { drawPlan, planExtent } from './plan2d.js';
import { drawIcs } from './ics2d.js';
import { drawMicad } from './micad2d.js';
import { drawJamming, drawSweep, jammingExtent } from './jamming2d.js';

const $ = (id) => document.getElementById(id);

/** Results shown as a pickable list (fixtures, grasps, MICaD triples). */
const isSet = (m) => m.kind === 'fixture' || m.kind === 'grasp' || m.kind === 'robots micad';
/** Robot plans drawn in 2D with a step slider. */
const isRobotPlan = (m) => ['robots plan', 'robots grasp', 'robots follow', 'robots navigate'].includes(m.kind);
/** What one slider position is called. */
const STEP_WORD = { jamming: 'orientation', 'robots follow': 'group', 'robots navigate': 'group' };

/** How many rows the list shows at once (more with "show more"). */
const LIST_PAGE = 500;

const app = {
  models: [],
  model: null,
  item: 0,
  icsSlice: 0,
  icsOn: false,
  t: 0,
  playing: false,
  timeline: null,
  extent: null,
  view3d: null,
  listShown: 0,
  order: [],
  lift: 0,
};

function setRows(table, rows) {
  table.replaceChildren(
    ...rows.map(([k, v]) => {
      const tr = document.createElement('tr');
      const th = document.createElement('th');
      th.textContent = k;
      const td = document.createElement('td');
      td.textContent = v;
      tr.append(th, td);
      return tr;
    }),
  );
}

/** Stands in for the 3D view where the browser has no WebGL. */
const NO_3D = { show() {}, fit() {}, render() {}, screenOf: () => [0, 0] };

function view3d() {
  if (!app.view3d) {
    try {
      app.view3d = new View3D($('view3d'), (info) => {
        $('picked').textContent = info ? info.text : 'nothing here (click the part, a plate, a locator or a pin)';
      });
    } catch (err) {
      console.warn(`ics viewer: no 3D view: ${err.message}`);
      const p = document.createElement('p');
      p.className = 'error';
      p.textContent = 'This browser cannot draw 3D (WebGL is unavailable); the numbers, lists, ICS slices and robot plans still work.';
      $('view3d').append(p);
      app.view3d = NO_3D;
    }
  }
  return app.view3d;
}

function show(id, on) {
  $(id).hidden = !on;
}

// ------------------------------------------------------------ item lists

function renderList() {
  const m = app.model;
  const ol = $('items');
  const n = Math.min(m.items.length, app.listShown);
  const frag = document.createDocumentFragment();
  for (let j = ol.children.length; j < n; j++) {
    const k = app.order[j];
    const li = document.createElement('li');
    const b = document.createElement('button');
    b.type = 'button';
    b.dataset.index = String(k);
    b.classList.toggle('active', k === app.item);
    b.textContent = listLabel(m, m.items[k]);
    b.addEventListener('click', () => selectItem(k));
    li.append(b);
    frag.append(li);
  }
  ol.append(frag);
  $('more').hidden = n >= m.items.length;
  $('more').textContent = `show ${Math.min(LIST_PAGE, m.items.length - n)} more of ${m.items.length - n}`;
}

function resort(key) {
  app.order = sortOrder(app.model, key);
  $('items').replaceChildren();
  app.listShown = LIST_PAGE;
  renderList();
}

function selectItem(k) {
  const m = app.model;
  app.item = k;
  for (const b of $('items').querySelectorAll('button')) b.classList.toggle('active', Number(b.dataset.index) === k);
  const it = m.items[k];
  setRows($('numbers'), itemNumbers(m, it));
  if (m.kind === 'robots micad') {
    drawMicad($('view2d'), m, it);
    return;
  }
  $('picked').textContent = 'click an object in the 3D view';
  const hasIcs = m.kind === 'grasp' && it.ics && it.ics.slices.length > 0;
  show('ics-box', hasIcs);
  if (hasIcs) {
    const s = $('ics-slider');
    s.max = String(it.ics.slices.length - 1);
    app.icsSlice = Math.floor((it.ics.slices.length - 1) / 2);
    s.value = String(app.icsSlice);
  } else {
    app.icsOn = false;
  }
  $('ics-on').checked = app.icsOn;
  draw3dItem(true);
}

function draw3dItem(fit) {
  const m = app.model;
  const it = m.items[app.item];
  if (m.kind === 'fixture') {
    view3d().show(fixtureGroup(m, it), fit);
    return;
  }
  if (app.icsOn && it.ics) {
    const s = it.ics.slices[app.icsSlice];
    const c = s.triangle.reduce((a, p) => [a[0] + p[0] / 3, a[1] + p[1] / 3], [0, 0]);
    view3d().show(icsGroup(m, it, s, icsPose(it.pose, it.ics, c[0], c[1], s.theta)), fit);
  } else {
    view3d().show(graspGroup(m, it), fit);
  }
  if (it.ics) {
    drawIcs($('ics2d'), it, m.device, app.icsSlice);
    const [a, b] = it.ics.thetaRange;
    const single = b - a < 1e-9 ? ' — δ* = δ₀: the region is the immobilizing configuration alone' : '';
    $('ics-label').textContent = `θ = ${it.ics.slices[app.icsSlice].theta.toFixed(4)} rad (range ${a.toFixed(4)} … ${b.toFixed(4)}), δ* = ${it.ics.deltaStar.toPrecision(6)}${single}`;
  }
}

// ----------------------------------------------------------------- plans

function planLength() {
  const m = app.model;
  if (m.kind === 'manipulate') return m.steps.length - 1;
  if (m.kind === 'jamming') return m.contacts.length - 1;
  return app.timeline.length - 1;
}

function drawPlanAt(t) {
  const m = app.model;
  app.t = t;
  const n = planLength();
  const k = Math.max(0, Math.min(Math.floor(t + 1e-9), n));
  $('slider').value = String(k);
  $('step-label').textContent = `${STEP_WORD[m.kind] ?? 'step'} ${k} / ${n}`;
  if (m.kind === 'jamming') {
    const canvas = $('view2d');
    drawJamming(canvas, m, app.extent, k);
    canvas.dataset.theta = m.contacts[k].theta.toFixed(9);
    setRows($('numbers'), jammingNumbers(m, k));
    return;
  }
  if (m.kind === 'manipulate') {
    const st = manipulationState(m, t, app.lift);
    view3d().show(manipulationGroup(m, st, st.cells, app.lift), false);
    $('view3d').dataset.jaw = st.jaw.toFixed(6);
    setRows($('numbers'), planNumbers(m, k));
    return;
  }
  const robots = robotsAt(m, app.timeline, t);
  const state = { ...app.timeline[k], robots };
  // Ch. 6 plans: the polygon is immobilized only between groups.
  if (m.groups) state.immobilizedNow = state.immobilized && t - k < 1e-9;
  const canvas = $('view2d');
  drawPlan(canvas, m, app.extent, app.timeline, robots, state, t);
  canvas.dataset.robots = JSON.stringify(robots.map((p) => p.map((x) => Number(x.toFixed(6)))));
  setRows($('numbers'), planNumbers(m, k, state));
}

function play(on) {
  app.playing = on;
  $('play').textContent = on ? 'Pause' : 'Play';
  if (!on) return;
  const n = planLength();
  if (app.t >= n) app.t = 0;
  const rate = Math.max(1, n / 20) * Number($('speed').value);
  let last = performance.now();
  const tick = (now) => {
    if (!app.playing) return;
    // The first frame's timestamp may precede `last`.
    const t = Math.min(n, app.t + (Math.max(0, now - last) / 1000) * rate);
    last = now;
    drawPlanAt(t);
    if (t >= n) play(false);
    else requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}

// -------------------------------------------------------------- datasets

function selectModel(i) {
  play(false);
  const m = app.models[i];
  app.model = m;
  $('source').textContent = `${m.source} — ${m.kind}: ${m.part.name}`;
  const set = isSet(m);
  const is2d = KINDS_2D.includes(m.kind);
  const what = { fixture: 'fixtures', grasp: 'grasps', 'robots micad': 'triples with capture discs' }[m.kind];
  show('list-box', set);
  show('controls', !set);
  show('view3d', !is2d);
  show('view2d', is2d);
  show('ics-box', false);
  show('sweep2d', m.kind === 'jamming' && m.sweep.rows.length > 0);
  $('picked-box').hidden = is2d;
  if (set) {
    $('list-title').textContent = `${m.items.length} ${what}`;
    const sort = $('sort');
    sort.replaceChildren(
      ...sortKeys(m).map(([key, label]) => {
        const o = document.createElement('option');
        o.value = key;
        o.textContent = label;
        return o;
      }),
    );
    app.item = 0;
    resort('index');
    if (m.items.length > 0) selectItem(0);
    else setRows($('numbers'), [['', `no ${what} in this result`]]);
    return;
  }
  let t0 = 0;
  if (m.kind === 'jamming') {
    app.extent = jammingExtent(m);
    // Start at the immobilized orientation.
    t0 = Math.max(0, m.contacts.findIndex((c) => c.theta === 0));
    if (m.sweep.rows.length > 0) drawSweep($('sweep2d'), m);
  } else if (is2d) {
    app.timeline = robotTimeline(m);
    app.extent = planExtent(m, app.timeline);
  } else {
    app.lift = plateLift(m.steps.map((s) => [partTop(m.part, s.config.pose), s.closeTo]), m.device.pitch);
    view3d();
  }
  $('slider').max = String(planLength());
  app.t = t0;
  drawPlanAt(t0);
  if (!is2d) {
    view3d().fit();
    view3d().render();
  }
}

function fail(msg) {
  const p = document.createElement('p');
  p.className = 'error';
  p.textContent = msg;
  $('errors').append(p);
}

function init() {
  const entries = window.ICS_DATA ?? [];
  for (const e of entries) {
    try {
      app.models.push(readEntry(e));
    } catch (err) {
      fail(`${e.source ?? 'an entry'}: ${err.message}`);
      console.error(`ics viewer: ${e.source ?? 'an entry'}: ${err.message}`);
    }
  }
  if (app.models.length === 0) {
    fail('No results to show: this folder has no data (write one with `ics view RESULT.json...`).');
    show('main', false);
    return;
  }
  const sel = $('dataset');
  app.models.forEach((m, i) => {
    const o = document.createElement('option');
    o.value = String(i);
    o.textContent = `${m.source} (${m.kind})`;
    sel.append(o);
  });
  sel.addEventListener('change', () => selectModel(Number(sel.value)));
  $('sort').addEventListener('change', () => resort($('sort').value));
  $('more').addEventListener('click', () => {
    app.listShown += LIST_PAGE;
    renderList();
  });
  $('slider').addEventListener('input', () => {
    play(false);
    drawPlanAt(Number($('slider').value));
  });
  $('play').addEventListener('click', () => play(!app.playing));
  $('ics-slider').addEventListener('input', () => {
    app.icsSlice = Number($('ics-slider').value);
    draw3dItem(false);
  });
  $('ics-on').addEventListener('change', () => {
    app.icsOn = $('ics-on').checked;
    draw3dItem(false);
  });
  window.addEventListener('resize', () => {
    const m = app.model;
    if (!m) return;
    if (isRobotPlan(m) || m.kind === 'jamming') drawPlanAt(app.t);
    if (m.kind === 'robots micad') drawMicad($('view2d'), m, m.items[app.item]);
    if (m.kind === 'jamming' && m.sweep.rows.length > 0) drawSweep($('sweep2d'), m);
  });
  // Which result to show first: ?result=K, or the page's data-result.
  const params = new URLSearchParams(location.search);
  const want = Number(params.get('result') ?? document.body.dataset.result ?? 0);
  const start = Number.isInteger(want) && want >= 0 && want < app.models.length ? want : 0;
  sel.value = String(start);
  selectModel(start);
  window.icsViewer = {
    models: app.models,
    select: (i) => {
      sel.value = String(i);
      selectModel(i);
    },
    // Show a plan at time t (step k runs from k to k + 1), as playing does.
    seek: (t) => {
      play(false);
      drawPlanAt(t);
    },
    state: () => ({ kind: app.model.kind, item: app.item, t: app.t, playing: app.playing, icsSlice: app.icsSlice }),
    // Where the picked fixture's or grasp's part is drawn (for tests).
    screenOfPart: () => {
      const it = app.model.items[app.item];
      return view3d().screenOf(centroid(app.model.part.vertices.map((v) => applyPose3(it.pose, v))));
    },
  };
  document.body.dataset.ready = 'true';
}

init();
