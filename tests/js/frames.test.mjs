// The page's one animation loop (web/frames.js): one frame callback serves every running animation.
import assert from 'node:assert/strict';
import test from 'node:test';

let scheduled = 0;
const queue = [];
let now = 0;
globalThis.requestAnimationFrame = (f) => { scheduled++; queue.push(f); return queue.length; };
globalThis.cancelAnimationFrame = (id) => { queue[id - 1] = null; };
const { animate, stop, isRunning, runningCount } = await import('../../web/frames.js');
/** Runs one frame 16 ms after the last. */
const tick = () => { now += 16; const fs = queue.splice(0); fs.forEach((f) => f?.(now)); };

test('two animations share one frame callback, each gets its seconds, and ends by returning false', () => {
  const seen = { a: [], b: 0 };
  animate('a', (dt) => { seen.a.push(dt); return seen.a.length < 3; });
  animate('b', () => ++seen.b < 2);
  assert.equal(scheduled, 1, 'one requestAnimationFrame for both');
  tick();
  assert.equal(scheduled, 2, 'one more for the next frame, not one each');
  tick();
  assert.equal(isRunning('b'), false, 'b returned false on its second frame');
  tick();
  assert.equal(seen.a.length, 3);
  assert.ok(seen.a.slice(1).every((dt) => Math.abs(dt - 0.016) < 1e-9), `${seen.a}`);
  assert.equal(runningCount(), 0);
  tick();
  assert.equal(seen.a.length, 3, 'ended animations are not called again');
});

test('stop ends one; an error ends only the animation that threw; the same key replaces', () => {
  let calls = 0;
  animate('x', () => { throw new Error('boom'); });
  animate('y', () => { calls++; return true; });
  const errors = [];
  const queued = globalThis.queueMicrotask;
  // The error is rethrown outside the loop (to the console); caught here instead.
  globalThis.queueMicrotask = (f) => { try { f(); } catch (e) { errors.push(e.message); } };
  tick();
  globalThis.queueMicrotask = queued;
  assert.deepEqual(errors, ['boom']);
  assert.equal(isRunning('x'), false);
  assert.equal(isRunning('y'), true);
  animate('y', () => { calls += 10; return true; });
  tick();
  assert.equal(calls, 11, 'the replacing step ran, not the first');
  stop('y');
  assert.equal(runningCount(), 0);
  tick();
  assert.equal(calls, 11);
});
