import { test } from 'node:test';
import assert from 'node:assert/strict';
import { fmt, itemNumbers, listLabel, sortOrder, sortKeys, planNumbers } from '../src/format.js';

test('numbers are shown with a few significant digits', () => {
  assert.equal(fmt(0.658247859), '0.6582');
  assert.equal(fmt(-12.3456, 3), '-12.3');
  assert.equal(fmt(0), '0');
  assert.equal(fmt(null), '—');
  assert.equal(fmt(NaN), '—');
  assert.equal(fmt(1.5e-7, 2), '1.5e-7');
});

const fixtures = {
  kind: 'fixture',
  items: [0.2, 0.9, 0.5].map((margin, index) => ({
    index,
    type: 'I',
    faces: [0, 1, 2, 3],
    margin,
    weights: [0.25, 0.25, 0.25, 0.25],
    stable: index !== 2,
    separation: 1,
    plateLevels: [0, 2],
    locators: [{ plate: 1, cell: [0, 0], height: 0 }],
  })),
};

test('picking another fixture changes its numbers: margin, weights, stability', () => {
  const a = itemNumbers(fixtures, fixtures.items[0]);
  const b = itemNumbers(fixtures, fixtures.items[2]);
  assert.notDeepEqual(a, b);
  const get = (rows, k) => rows.find((r) => r[0].startsWith(k))[1];
  assert.equal(get(a, 'immobility margin'), '0.2');
  assert.equal(get(b, 'immobility margin'), '0.5');
  assert.equal(get(a, 'stable'), 'yes');
  assert.equal(get(b, 'stable'), 'no');
  assert.equal(get(a, 'equilibrium weights'), '[0.25, 0.25, 0.25, 0.25]');
  assert.match(listLabel(fixtures, fixtures.items[1]), /#1 .*margin 0.9/);
});

test('sorting by margin puts the most robust first, ties in result order', () => {
  assert.deepEqual(sortOrder(fixtures, 'margin'), [1, 2, 0]);
  assert.deepEqual(sortOrder(fixtures, 'index'), [0, 1, 2]);
  assert.deepEqual(sortKeys(fixtures).map((k) => k[0]), ['index', 'margin']);
  const tied = { kind: 'fixture', items: [{ margin: 1 }, { margin: 2 }, { margin: 1 }] };
  assert.deepEqual(sortOrder(tied, 'margin'), [1, 0, 2]);
});

test('grasps sort by ICS range when they have one', () => {
  const g = (k, range) => ({ index: k, margin: 1, jaw: 1, deltaStar: null, thetaRange: null, ics: range ? { deltaStar: 2, delta0: 1, thetaRange: range } : null, pins: [], pinFaces: [], weights: [] });
  const m = { kind: 'grasp', items: [g(0, [0, 0.1]), g(1, null), g(2, [-1, 1])] };
  assert.deepEqual(sortOrder(m, 'range'), [2, 0, 1]);
  assert.ok(sortKeys(m).some((k) => k[0] === 'range'));
});

test('plan numbers tell immobilized from caged', () => {
  const m = { kind: 'robots plan', steps: [{ robot: 0, motion: 'line' }, { robot: 1, motion: 'arc', angle: 0.5 }] };
  const rows = planNumbers(m, 2, { immobilized: false, pose: { theta: 0, t: [1, 2] }, robots: [[0, 0], [1, 1], [2, 2]], parked: 0 });
  const text = rows.map((r) => r.join(': ')).join('\n');
  assert.match(text, /caged/);
  assert.match(text, /robot 1 arc of 28.6°/);
  assert.match(text, /parked in capture triangle: robot 0/);
});
