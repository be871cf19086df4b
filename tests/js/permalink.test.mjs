// The permalink's fragment reader (web/permalink.js): one malformed escape in any key costs no other key its
// state (a "#x%E0=1" in the address once made every permalink widget fail to start, "URI malformed").
import assert from 'node:assert/strict';
import test from 'node:test';
import { fragmentText, readFragment } from '../../web/permalink.js';

test('a malformed escape in one key is skipped, the other keys read', () => {
  const parts = readFragment('#x%E0=1&morph-lab=%7B%22q%22%3A%5B90%2C57%5D%7D&%=2&lens=%7B%7D');
  assert.deepEqual([...parts.keys()], ['morph-lab', 'lens']);
  assert.equal(decodeURIComponent(parts.get('morph-lab')), '{"q":[90,57]}');
});

test('keys round-trip through fragmentText', () => {
  const parts = new Map([['a b', '1'], ['c', '%7B%7D']]);
  assert.equal(fragmentText(parts), 'a%20b=1&c=%7B%7D');
  assert.deepEqual([...readFragment(`#${fragmentText(parts)}`)], [...parts]);
});

test('an empty or key-less fragment reads as nothing', () => {
  assert.equal(readFragment('').size, 0);
  assert.equal(readFragment('#=1&&x').size, 0);
});
