// The readout paths a <cspace-predict> key or a <cspace-link> expect names (web/claims.js): own data only.
import assert from 'node:assert/strict';
import test from 'node:test';
import { readPath } from '../../web/claims.js';

test('a path reads own data, never a prototype\'s function', () => {
  const r = { ratio: 2, rowCounts: { 180: 7 }, list: [1, 2] };
  assert.equal(readPath(r, 'ratio'), 2);
  assert.equal(readPath(r, 'rowCounts.180'), 7);
  assert.equal(readPath(r, 'list.1'), 2);
  for (const bad of ['constructor', '__proto__', 'toString', 'ratio.constructor', 'list.length.x', 'nope.deeper']) {
    assert.equal(readPath(r, bad), undefined, bad);
  }
});
