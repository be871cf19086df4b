// The number words every widget prints (issue 18, defect 10): node --test tests/js
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { count, fmt, plural, pct, metres, deg, pair } from '../../web/format.js';

test('the minus sign, and never minus zero', () => {
  assert.equal(fmt(-1, 3), '−1.000');
  assert.equal(fmt(-0.0004, 3), '0.000');
  assert.equal(fmt(-0.3, 0), '0');
  assert.equal(deg(-0.2), '0°');
  assert.equal(deg(-49), '−49°');
  assert.equal(fmt(null), '—');
  assert.equal(fmt(Infinity, 1), '∞');
  assert.ok(!pair([-0.001, -2], 2).includes('-'));
});

test('plurals agree with their count', () => {
  assert.equal(plural(1, 'occupied cell'), '1\u00a0occupied cell');
  assert.equal(plural(2015, 'cell'), '2,015\u00a0cells');
  assert.equal(plural(0, 'component'), '0\u00a0components');
  assert.equal(count(9004), '9,004');
  assert.equal(count(-6), '−6', 'a count keeps the true minus sign');
  assert.equal(count(-12345), '−12,345');
});

test('a small positive share is never printed as zero, and the sign stays with its number', () => {
  assert.equal(pct(33.5185, 2), '33.52\u00a0%');
  assert.equal(pct(0.004, 2), '<\u00a00.01\u00a0%');
  assert.equal(pct(0.04, 1), '<\u00a00.1\u00a0%');
  assert.equal(pct(0, 1), '0.0\u00a0%');
  assert.equal(metres(0.38, 3), '0.380\u00a0m');
});

test('any digits an author writes are held to what toFixed takes (no RangeError in a predict box)', () => {
  assert.equal(fmt(1.5, 200), (1.5).toFixed(20));
  assert.equal(fmt(1.5, -3), '2');
  assert.equal(fmt(1.25, Number('abc')), '1.25');
});

test('a straight or folded arm has no elbow side (issue 33.15: "(elbow up)" at θ2 = 0)', async () => {
  const { elbowWords } = await import('../../web/format.js');
  assert.equal(elbowWords(0, true), 'arm straight');
  assert.equal(elbowWords(360, false), 'arm straight');
  assert.equal(elbowWords(180, true), 'arm folded');
  assert.equal(elbowWords(-180, false), 'arm folded');
  assert.equal(elbowWords(90, true), 'elbow up');
  assert.equal(elbowWords(-60, false), 'elbow down');
});
