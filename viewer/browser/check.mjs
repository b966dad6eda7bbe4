// The browser test of a viewer folder written by `ics view` (see
// .ci/browser.sh): loads it from file:// in headless Debian chromium through
// playwright-core (which never downloads a browser here) and checks that
//  - no console error or page error happens on any result;
//  - the 3D canvas is not blank (enough non-background pixels in a screenshot);
//  - picking a fixture from the list changes the numbers shown;
//  - picking an object in 3D names it;
//  - the ICS slice slider changes the slice shown;
//  - the plan slider moves the robots (their centres and the pixels), and
//    moves the pins of the in-hand manipulation plan;
//  - picking a MICaD triple changes the discs drawn; the group slider of a
//    navigation moves the three robots together and ends at robots_final;
//    the orientation slider of a jamming result turns the polygon and
//    marks the jamming range, and its sweep is plotted.
//
// Usage: node browser/check.mjs VIEWER_DIR SHOTS_DIR
// The folder must hold, in this order: a fixture result, a grasp result,
// a manipulation plan, a robot plan, a robot grasp, a MICaD result, a
// navigation and a jamming sweep.

import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const [dir, shots] = process.argv.slice(2);
if (!dir || !shots) {
  console.error('usage: node browser/check.mjs VIEWER_DIR SHOTS_DIR');
  process.exit(2);
}
mkdirSync(shots, { recursive: true });
const base = pathToFileURL(resolve(dir, 'index.html')).href;
const executablePath = process.env.CHROMIUM ?? '/usr/bin/chromium';
const userDataDir = mkdtempSync(join(tmpdir(), 'ics-viewer-chromium-'));

let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) {
    passed++;
    console.log(`ok   ${name}${detail ? ` (${detail})` : ''}`);
  } else {
    failed++;
    console.log(`FAIL ${name}${detail ? ` (${detail})` : ''}`);
  }
}

/** Pixels of a PNG that differ from the background colour. */
function nonBackground(png, bg, tol = 6) {
  const img = PNG.sync.read(png);
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    const d = Math.abs(img.data[i] - bg[0]) + Math.abs(img.data[i + 1] - bg[1]) + Math.abs(img.data[i + 2] - bg[2]);
    if (d > tol) n++;
  }
  return { n, total: img.width * img.height };
}

/** Pixels that differ between two PNGs of the same size. */
function changed(a, b) {
  const x = PNG.sync.read(a);
  const y = PNG.sync.read(b);
  if (x.width !== y.width || x.height !== y.height) return x.width * x.height;
  let n = 0;
  for (let i = 0; i < x.data.length; i += 4) {
    if (Math.abs(x.data[i] - y.data[i]) + Math.abs(x.data[i + 1] - y.data[i + 1]) + Math.abs(x.data[i + 2] - y.data[i + 2]) > 24) n++;
  }
  return n;
}

const BG3D = [0xf4, 0xf6, 0xf8];
const BG2D = [0xff, 0xff, 0xff];

const t0 = Date.now();
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath,
  headless: true,
  viewport: { width: 1280, height: 900 },
  args: [
    '--headless',
    '--no-sandbox',
    '--disable-gpu',
    '--disable-background-networking',
    '--disable-component-update',
    '--disable-sync',
    '--no-first-run',
    // Software WebGL (SwiftShader) since there is no GPU.
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
  ],
});
const errors = [];
const page = context.pages()[0] ?? (await context.newPage());
page.on('console', (m) => {
  if (m.type() === 'error') errors.push(m.text());
});
page.on('pageerror', (e) => errors.push(String(e)));
// Nothing may come from the network: count every non-file request.
const remote = [];
page.on('request', (r) => {
  if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) remote.push(r.url());
});

async function open(k) {
  const t = Date.now();
  await page.goto(`${base}?result=${k}`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  const kind = await page.evaluate(() => window.icsViewer.state().kind);
  console.log(`     result ${k} (${kind}) ready in ${Date.now() - t} ms`);
  return kind;
}

async function shot(sel, name) {
  const png = await page.locator(sel).screenshot();
  writeFileSync(join(shots, name), png);
  return png;
}

async function setRange(sel, value) {
  await page.evaluate(
    ([s, v]) => {
      const el = document.querySelector(s);
      el.value = String(v);
      el.dispatchEvent(new Event('input', { bubbles: true }));
    },
    [sel, value],
  );
}

try {
  // 0: fixtures.
  check('result 0 is a fixture set', (await open(0)) === 'fixture');
  const f0 = await shot('#canvas3d', 'fixture.png');
  const nb = nonBackground(f0, BG3D);
  check('fixture: 3D canvas is not blank', nb.n > 0.02 * nb.total, `${nb.n} of ${nb.total} pixels drawn`);
  const before = await page.locator('#numbers').innerText();
  const count = await page.locator('#items button').count();
  await page.locator(`#items button[data-index="${count - 1}"]`).click();
  const after = await page.locator('#numbers').innerText();
  check('fixture: picking a fixture from the list changes the numbers', before !== after && after.includes(`#${count - 1}`), `${count} fixtures listed`);
  check('fixture: the numbers show margin, weights and stability', /immobility margin/.test(after) && /equilibrium weights/.test(after) && /stable/.test(after));
  const f1 = await shot('#canvas3d', 'fixture-picked.png');
  check('fixture: the 3D view shows the picked fixture', changed(f0, f1) > 100);
  // Pick in 3D: click where the part is drawn.
  const where = await page.evaluate(() => window.icsViewer.screenOfPart());
  const box = await page.locator('#canvas3d').boundingBox();
  await page.mouse.click(box.x + where[0], box.y + where[1]);
  const picked = await page.locator('#picked').innerText();
  check('fixture: clicking the part in 3D picks what is drawn there', /decahedron|tetrahedron|locator|plate|contact/.test(picked) && !/click an object/.test(picked), picked);

  // 1: grasps with ICS slices.
  check('result 1 is a grasp set', (await open(1)) === 'grasp');
  const g0 = await shot('#canvas3d', 'grasp.png');
  const gb = nonBackground(g0, BG3D);
  check('grasp: 3D canvas is not blank', gb.n > 0.02 * gb.total, `${gb.n} of ${gb.total} pixels drawn`);
  const gNumbers = await page.locator('#numbers').innerText();
  check('grasp: the numbers show margin, weights and δ*', /immobility margin/.test(gNumbers) && /equilibrium weights/.test(gNumbers) && /δ\*/.test(gNumbers));
  check('grasp: the ICS panel is shown', await page.locator('#ics-box').isVisible());
  // The grasp with the widest ICS orientation range, first when sorted so.
  await page.locator('#sort').selectOption('range');
  await page.locator('#items button').first().click();
  await page.locator('#ics-on').check();
  const i0 = await shot('#ics2d', 'ics-slices.png');
  const label0 = await page.locator('#ics-label').innerText();
  const s3d0 = await shot('#canvas3d', 'ics-3d.png');
  const max = Number(await page.locator('#ics-slider').getAttribute('max'));
  await setRange('#ics-slider', max);
  const i1 = await shot('#ics2d', 'ics-slices-last.png');
  const s3d1 = await shot('#canvas3d', 'ics-3d-last.png');
  const label1 = await page.locator('#ics-label').innerText();
  check('grasp: scrubbing the ICS slider changes the slice', label0 !== label1 && changed(i0, i1) > 50 && changed(s3d0, s3d1) > 50, `${label0} → ${label1}`);

  // 2: in-hand manipulation plan in 3D.
  check('result 2 is a manipulation plan', (await open(2)) === 'manipulate');
  const m0 = await shot('#canvas3d', 'manipulate-start.png');
  const mb = nonBackground(m0, BG3D);
  check('manipulate: 3D canvas is not blank', mb.n > 0.02 * mb.total, `${mb.n} pixels drawn`);
  const mmax = Number(await page.locator('#slider').getAttribute('max'));
  const numbers0 = await page.locator('#numbers').innerText();
  await setRange('#slider', mmax);
  const m1 = await shot('#canvas3d', 'manipulate-end.png');
  const numbers1 = await page.locator('#numbers').innerText();
  check('manipulate: the step slider moves the pins and the part', changed(m0, m1) > 100 && numbers0 !== numbers1, `${mmax} steps`);
  await setRange('#slider', 0);
  await page.locator('#play').click();
  await page.waitForFunction(() => window.icsViewer.state().t > 0.3, null, { timeout: 20000 });
  const played = await page.evaluate(() => window.icsViewer.state());
  if (played.playing) await page.locator('#play').click();
  check('manipulate: play advances the plan', played.t > 0.3, `t = ${played.t.toFixed(2)}`);

  // 3: robot plan in 2D.
  check('result 3 is a robot plan', (await open(3)) === 'robots plan');
  const r0 = await shot('#view2d', 'robots-plan-start.png');
  const rb = nonBackground(r0, BG2D);
  check('robots plan: 2D canvas is not blank', rb.n > 0.01 * rb.total, `${rb.n} pixels drawn`);
  const pos0 = await page.locator('#view2d').getAttribute('data-robots');
  const rmax = Number(await page.locator('#slider').getAttribute('max'));
  await setRange('#slider', Math.floor(rmax / 2));
  const pos1 = await page.locator('#view2d').getAttribute('data-robots');
  const r1 = await shot('#view2d', 'robots-plan-middle.png');
  check('robots plan: the plan slider moves the robots', pos0 !== pos1 && changed(r0, r1) > 100, `${pos0} → ${pos1}`);
  await setRange('#slider', 3);
  await shot('#view2d', 'robots-plan-step3.png');
  await setRange('#slider', rmax);
  await shot('#view2d', 'robots-plan-end.png');
  // Replaying every step ends where the planner says the robots end.
  const end = JSON.parse(await page.locator('#view2d').getAttribute('data-robots'));
  const final = await page.evaluate(() => window.ICS_DATA[3].result.robots_final);
  const err = Math.max(...end.flatMap((p, i) => p.map((x, j) => Math.abs(x - final[i][j]))));
  check('robots plan: the last step puts the robots at robots_final', err < 1e-4, `max error ${err.toExponential(2)}`);

  // 4: robot grasp execution.
  check('result 4 is a robot grasp', (await open(4)) === 'robots grasp');
  const q0 = await page.locator('#view2d').getAttribute('data-robots');
  const a0 = await shot('#view2d', 'robots-grasp-placed.png');
  await setRange('#slider', 1);
  const q1 = await page.locator('#view2d').getAttribute('data-robots');
  const a1 = await shot('#view2d', 'robots-grasp-pushed.png');
  check('robots grasp: the slider pushes robot 0 in', q0 !== q1 && changed(a0, a1) > 100);
  await page.screenshot({ path: join(shots, 'page-robots-grasp.png') });

  // 5: MICaD triples, a list drawn in 2D.
  check('result 5 is a MICaD result', (await open(5)) === 'robots micad');
  const c0 = await shot('#view2d', 'micad.png');
  const cb = nonBackground(c0, BG2D);
  check('micad: 2D canvas is not blank', cb.n > 0.01 * cb.total, `${cb.n} pixels drawn`);
  const cNumbers0 = await page.locator('#numbers').innerText();
  const nTriples = await page.locator('#items button').count();
  await page.locator(`#items button[data-index="${nTriples - 1}"]`).click();
  const c1 = await shot('#view2d', 'micad-picked.png');
  const cNumbers1 = await page.locator('#numbers').innerText();
  check('micad: picking a triple changes its discs and numbers', nTriples > 1 && cNumbers0 !== cNumbers1 && /disc radius/.test(cNumbers1) && changed(c0, c1) > 100, `${nTriples} triples`);

  // 6: navigation (ch. 6): groups of three simultaneous motions.
  check('result 6 is a navigation', (await open(6)) === 'robots navigate');
  const n0 = await shot('#view2d', 'navigate-start.png');
  const nb0 = nonBackground(n0, BG2D);
  check('navigate: 2D canvas is not blank', nb0.n > 0.01 * nb0.total, `${nb0.n} pixels drawn`);
  const npos0 = JSON.parse(await page.locator('#view2d').getAttribute('data-robots'));
  const nmax = Number(await page.locator('#slider').getAttribute('max'));
  await page.evaluate((t) => window.icsViewer.seek(t), Math.floor(nmax / 2) + 0.5);
  const npos1 = JSON.parse(await page.locator('#view2d').getAttribute('data-robots'));
  const caged = await page.locator('#numbers').innerText();
  await shot('#view2d', 'navigate-middle.png');
  const moved = npos1.filter((p, i) => Math.hypot(p[0] - npos0[i][0], p[1] - npos0[i][1]) > 1e-6).length;
  check('navigate: the group slider moves all three robots', moved === 3, `${moved} robots moved`);
  check('navigate: between groups the polygon is only caged', /caged but loose/.test(caged));
  await setRange('#slider', nmax);
  const n1 = await shot('#view2d', 'navigate-end.png');
  const nend = JSON.parse(await page.locator('#view2d').getAttribute('data-robots'));
  const nfinal = await page.evaluate(() => window.ICS_DATA[6].result.robots_final);
  const nerr = Math.max(...nend.flatMap((p, i) => p.map((x, j) => Math.abs(x - nfinal[i][j]))));
  check('navigate: the last group puts the robots at robots_final', nerr < 1e-4 && changed(n0, n1) > 100, `${nmax} groups, max error ${nerr.toExponential(2)}`);
  check('navigate: at the end the pose is guaranteed', /immobilized/.test(await page.locator('#numbers').innerText()));

  // 7: jamming with a sweep (ch. 7).
  check('result 7 is a jamming result', (await open(7)) === 'jamming');
  const j0 = await shot('#view2d', 'jamming-immobilized.png');
  const jb = nonBackground(j0, BG2D);
  check('jamming: 2D canvas is not blank', jb.n > 0.01 * jb.total, `${jb.n} pixels drawn`);
  const th0 = await page.locator('#view2d').getAttribute('data-theta');
  const jN0 = await page.locator('#numbers').innerText();
  await setRange('#slider', 0);
  const j1 = await shot('#view2d', 'jamming-first.png');
  const th1 = await page.locator('#view2d').getAttribute('data-theta');
  const jN1 = await page.locator('#numbers').innerText();
  check('jamming: the slider turns the polygon', th0 !== th1 && changed(j0, j1) > 100, `θ ${th0} → ${th1}`);
  check('jamming: the numbers tell where the push can jam', /possible: the push can jam/.test(jN0) && /none: no jamming here/.test(jN1));
  check('jamming: the sweep is plotted', (await page.locator('#sweep2d').isVisible()) && nonBackground(await shot('#sweep2d', 'jamming-sweep.png'), BG2D).n > 2000);
  await page.screenshot({ path: join(shots, 'page-jamming.png') });
  await open(0);
  await page.screenshot({ path: join(shots, 'page-fixture.png') });
} catch (e) {
  check('browser test ran to the end', false, String(e));
} finally {
  await context.close();
  rmSync(userDataDir, { recursive: true, force: true });
}
check('no console errors', errors.length === 0, errors.slice(0, 5).join(' | '));
check('no network requests', remote.length === 0, remote.slice(0, 3).join(' '));
console.log(`browser test: ${((Date.now() - t0) / 1000).toFixed(1)} s`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
