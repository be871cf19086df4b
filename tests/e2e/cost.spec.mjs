// The page side of the hostile-cost sweep (issue 35.4): each widget given an input at its budget and one just over.
// At the budget it finishes with no main-thread task over 200 ms (CPU ×1; T³ hands its raster to a Worker); just
// over, it is refused at once in words that name the limit, keeps its state, and still answers a key. Each case
// prints a row: input, outcome, the longest task, wasm memory.
import { assert, eq, openPage } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const ngon = (n, r, [cx, cy]) => Array.from({ length: n }, (_, k) => [cx + r * Math.cos((2 * Math.PI * k) / n), cy + r * Math.sin((2 * Math.PI * k) / n)]);
/** k polygons of v vertices in rows above the base, on an n² raster. */
const blocks = (k, v, n) => JSON.stringify({ arm: { lengths: [1, 1] }, raster: { n1: n, n2: n },
  obstacles: Array.from({ length: k }, (_, i) => ({ name: `o${i}`, polygon: ngon(v, 0.05, [-1.6 + 0.13 * (i % 25), 0.9 + 0.13 * Math.floor(i / 25)]) })) });

/** In the page: sets `el[prop] = value`, waits for deferred work and jobs, and reports the longest task meanwhile,
 * the error box, the readout and wasm memory. */
function apply([id, prop, value]) {
  return new Promise((resolve) => {
    const el = document.getElementById(id);
    let longest = 0;
    const seen = new PerformanceObserver((l) => { for (const e of l.getEntries()) longest = Math.max(longest, e.duration); });
    seen.observe({ type: 'longtask' });
    const t0 = performance.now();
    el[prop] = value;
    const sync = performance.now() - t0;
    el.settled().then(async (r) => {
      await new Promise((f) => setTimeout(f, 100));
      seen.disconnect();
      const { wasmMemoryBytes } = await import('./wasm.js');
      const box = el.querySelector('.cs-error');
      resolve({ sync, longest: Math.max(longest, sync), error: box && !box.hidden ? box.textContent : '', readout: r, mb: wasmMemoryBytes() / 2 ** 20 });
    });
  });
}

/** A key on the widget's first canvas (the selected block one step right): true when the readout changed. */
const answersKey = (page, id) => page.$eval(`#${id}`, (el) => {
  const before = JSON.stringify(el.readout);
  el.querySelector('canvas').dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight', bubbles: true }));
  return JSON.stringify(el.readout) !== before;
});

const row = (what, r) => console.log(`    | ${what} | ${r.error ? `refused: ${r.error.slice(0, 70)}…` : 'runs'} | ${r.longest.toFixed(0)} ms | ${r.mb.toFixed(0)} MB |`);

test('the Morph at its budget (26 polygons × 400 vertices at 1,440²) runs; one step over is refused in words; it still works', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const at = await page.evaluate(apply, ['morph-lab', 'scene', blocks(26, 400, 1440)]);
  row('Morph: 26 × 400 at 1,440² (1.50 × 10⁷)', at);
  eq([at.error, at.readout.obstacles.length, at.readout.n1], ['', 26, 1440], 'at the budget: the scene is taken');
  assert(at.longest <= 200, `its longest task: ${at.longest.toFixed(0)} ms`);
  const over = await page.evaluate(apply, ['morph-lab', 'scene', blocks(26, 402, 1440)]);
  row('Morph: 26 × 402 at 1,440² (1.51 × 10⁷)', over);
  assert(/1\.51 × 10⁷ column–edge tests.*allow 1\.50 × 10⁷/.test(over.error), `the refusal names both: ${over.error}`);
  eq(over.readout.obstacles.length, 26, 'the scene before is kept');
  assert(over.longest <= 50, `refused at once: ${over.longest.toFixed(0)} ms`);
  eq(await answersKey(page, 'morph-lab'), true, 'the widget still answers a key');
  eq(problems, [], 'console problems');
  await page.close();
});

test('T³ with 40 blocks at 2° and at 1° (Workers\' jobs) runs without a long task; 50 blocks at 1° would not fit and are refused; it still works', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const at = await page.evaluate(apply, ['t3', 'scene', blocks(40, 4, 180)]);
  row('T³: 40 blocks at 2° (5.2 × 10⁶, in a Worker)', at);
  eq([at.error, at.readout.obstacles.length, at.readout.n, at.readout.computing], ['', 40, 180, null], 'taken, from the Worker');
  assert(at.longest <= 200, `its longest task: ${at.longest.toFixed(0)} ms`);
  const fine = await page.evaluate(apply, ['t3', 'resolution', 1]);
  row('T³: the same at 1° (42 rasters of 360³, 245 MB whole)', fine);
  eq([fine.error, fine.readout.n], ['', 360], '1°, from the Worker');
  assert(fine.longest <= 200, `its longest task: ${fine.longest.toFixed(0)} ms`);
  const over = await page.evaluate(apply, ['t3', 'scene', blocks(50, 4, 180)]);
  row('T³: 50 blocks at 1° (52 rasters of 360³)', over);
  assert(/MB of T³ rasters.*allows 268 MB/.test(over.error), `the refusal names the memory: ${over.error}`);
  eq(over.readout.obstacles.length, 40, 'the scene before is kept');
  eq(await answersKey(page, 't3'), true, 'the widget still answers a key');
  eq(problems, [], 'console problems');
  await page.close();
});
