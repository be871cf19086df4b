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

/** In the page: sets `el[prop] = value` (`@name`: the attribute), waits for deferred work and jobs, and reports the longest task meanwhile,
 * the error box, the readout and wasm memory. */
function apply([id, prop, value]) {
  return new Promise((resolve) => {
    const el = document.getElementById(id);
    let longest = 0;
    const seen = new PerformanceObserver((l) => { for (const e of l.getEntries()) longest = Math.max(longest, e.duration); });
    seen.observe({ type: 'longtask' });
    const t0 = performance.now();
    if (prop.startsWith('@')) el.setAttribute(prop.slice(1), value);
    else el[prop] = value;
    const sync = performance.now() - t0;
    el.settled().then(async (r) => {
      // Past the permalink's debounced write (250 ms), which belongs to this input.
      await new Promise((f) => setTimeout(f, 350));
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

const row = (what, r) => console.log(`    | ${what} | ${r.error ? `refused: ${r.error.slice(0, 70)}…` : 'runs'} | ${r.longest.toFixed(0)} ms (${r.sync.toFixed(0)} ms in the setter) | ${r.mb.toFixed(0)} MB |`);

test('the Morph at its budget (26 polygons × 400 vertices at 1,440²) runs in a Worker; one step over is refused in words; it still works', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const at = await page.evaluate(apply, ['morph-lab', 'scene', blocks(26, 400, 1440)]);
  row('Morph: 26 × 400 at 1,440² (1.50 × 10⁷)', at);
  eq([at.error, at.readout.obstacles.length, at.readout.n1, at.readout.computing], ['', 26, 1440, null], 'at the budget: the scene is taken, from the Worker');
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
  row('T³: the same at 1° (40 rasters of 360³, 233 MB if whole)', fine);
  eq([fine.error, fine.readout.n], ['', 360], '1°, from the Worker');
  assert(fine.longest <= 200, `its longest task: ${fine.longest.toFixed(0)} ms`);
  // A block moved at 1°: each obstacle's raster is kept as its occupied rows, so nothing is made whole but the
  // union and the moved block's (before, every raster was: 245 MB, and wasm memory never shrinks).
  eq(await answersKey(page, 't3'), true, 'a block moves at 1°');
  const moved = await page.$eval('#t3', async (el) => {
    await el.settled();
    const { wasmMemoryBytes } = await import('./wasm.js');
    return wasmMemoryBytes() / 2 ** 20;
  });
  console.log(`    | T³: a block of the 40 moved at 1° | runs | | ${moved.toFixed(0)} MB |`);
  assert(moved < 128, `wasm memory after a move at 1°: ${moved.toFixed(0)} MB`);
  const over = await page.evaluate(apply, ['t3', 'scene', blocks(50, 4, 180)]);
  row('T³: 50 blocks at 1° (52 rasters of 360³)', over);
  assert(/MB of T³ rasters.*allows 268 MB/.test(over.error), `the refusal names the memory: ${over.error}`);
  eq(over.readout.obstacles.length, 40, 'the scene before is kept');
  eq(await answersKey(page, 't3'), true, 'the widget still answers a key');
  eq(problems, [], 'console problems');
  await page.close();
});

test('the Morph: certified cells at the deepest refinement and each planner on the finest raster (the lab at 1°) run in bounded steps; it still works', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.evaluate(apply, ['morph-lab', '@resolution', '1']);
  for (const [attr, value, what] of [['certify', 'on', 'certified cells'], ['refine', '4', 'refined 4 times (0.0625° cells)'],
    ['planner', 'prm', 'a PRM'], ['planner', 'rrt', 'an RRT'], ['planner', 'field', 'a potential field'], ['planner', 'dijkstra', 'Dijkstra']]) {
    const r = await page.evaluate(apply, ['morph-lab', `@${attr}`, value]);
    row(`Morph: the lab at 1°, ${what}`, r);
    eq(r.error, '', `${attr}=${value} taken`);
    assert(r.longest <= 200, `${attr}=${value}: its longest task: ${r.longest.toFixed(0)} ms`);
  }
  const r = await page.$eval('#morph-lab', (el) => el.readout);
  eq([r.certify.on, r.certify.depth, r.plan.planner], [true, 4, 'dijkstra'], 'the readout: certify on at depth 4, Dijkstra');
  assert(r.certify.certifiedFree > 0 && r.certify.mixed > 0 && r.certify.certifiedOccupied > 0, `cells counted: ${JSON.stringify(r.certify)}`);
  eq(await answersKey(page, 'morph-lab'), true, 'the widget still answers a key');
  eq(problems, [], 'console problems');
  await page.close();
});

test('the Morph at its raster budget (26 × 400 at 1,440²): certified cells are refused at once (2.2 × 10¹⁰ cell–edge tests), and each planner runs in bounded steps', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const at = await page.evaluate(apply, ['morph-lab', 'scene', blocks(26, 400, 1440)]);
  eq(at.error, '', 'the scene is taken');
  for (const [attr, value, what] of [['certify', 'on', 'certified cells'], ['refine', '4', 'refined 4 times'],
    ['planner', 'prm', 'a PRM'], ['planner', 'rrt', 'an RRT'], ['planner', 'field', 'a potential field'], ['planner', 'astar', 'A*']]) {
    const r = await page.evaluate(apply, ['morph-lab', `@${attr}`, value]);
    row(`Morph: 26 × 400 at 1,440², ${what}`, { ...r, error: attr === 'planner' ? r.error : r.readout.certify.refused });
    eq(r.error, '', `${attr}=${value} taken`);
    assert(r.longest <= 200, `${attr}=${value}: its longest task: ${r.longest.toFixed(0)} ms`);
    // 2.2 × 10¹⁰ cell–edge tests: no certificate, said at once in the readout's words, and nothing computed.
    assert(/needs about 2\.2 × 10¹⁰ cell–edge tests for certified cells.*allow 8(\.0)? × 10⁸/.test(r.readout.certify.refused), `certify: ${r.readout.certify.refused}`);
  }
  const text = await page.$eval('#morph-lab', (el) => el.textContent);
  assert(text.includes('No certificate for this scene: this scene needs about 2.2 × 10¹⁰ cell–edge tests'), 'the widget says why there is no certificate');
  // 26 × 40 at 1°: the coarse pass fits (1.5 × 10⁸), four levels of refinement outgrow the budget (about 10⁹), a
  // step a frame: the certificate stops there and says so.
  const t0 = Date.now();
  const stopped = await page.evaluate(apply, ['morph-lab', 'scene', blocks(26, 40, 360)]);
  row(`Morph: 26 × 40 at 1°, refined 4 times (stopped after ${((Date.now() - t0) / 1000).toFixed(1)} s)`, { ...stopped, error: stopped.readout.certify.refused });
  assert(/refined 4 levels were stopped after \d+ of 360 rows/.test(stopped.readout.certify.refused), `stopped: ${stopped.readout.certify.refused}`);
  assert(stopped.longest <= 200, `its longest task: ${stopped.longest.toFixed(0)} ms`);
  eq(await answersKey(page, 'morph-lab'), true, 'the widget still answers a key');
  eq(problems, [], 'console problems');
  await page.close();
});

/** A translation scene of k bars 4 m long crossing at the origin (each 4 vertices), the rod's robot and query. */
const bars = (k) => JSON.stringify({ robot: [[-0.5, -0.1], [0.5, -0.1], [0.5, 0.1], [-0.5, 0.1]], bounds: [-3, -3, 3, 3],
  theta_deg: 0, start: [2.8, -2.8], goal: [-2.8, 2.8],
  obstacles: Array.from({ length: k }, (_, i) => {
    const a = (Math.PI * i) / k;
    const [c, s] = [Math.cos(a), Math.sin(a)];
    const corner = (u, v) => [2 * u * c - 0.02 * v * s, 2 * u * s + 0.02 * v * c];
    return { name: `bar ${i}`, polygon: [corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1)] };
  }) });

test('the heading planner at its budget (9 crossing bars: 360 × 72³ steps) runs in bounded steps; 10 bars are refused in words; it still works', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const at = await page.evaluate(apply, ['planner', 'scene', bars(9)]);
  row('heading planner: 9 crossing bars (1.34 × 10⁸)', at);
  eq([at.error, at.readout.obstacles.length], ['', 9], 'at the budget: the scene is taken');
  assert(at.longest <= 200, `its longest task: ${at.longest.toFixed(0)} ms`);
  const over = await page.evaluate(apply, ['planner', 'scene', bars(10)]);
  row('heading planner: 10 crossing bars (1.84 × 10⁸)', over);
  assert(/decomposition steps.*allow 1\.50? × 10⁸/.test(over.error), `the refusal names the limit: ${over.error}`);
  assert(over.longest <= 50, `refused at once: ${over.longest.toFixed(0)} ms`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('the four-bar at the ends of its lengths (0.01 m beside 100 m, the change point) and with a block runs in bounded steps; it still works', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  for (const [prop, value, what] of [['@lengths', '[100, 0.01, 100, 0.02]', 'lengths 0.01 m beside 100 m'],
    ['@lengths', '[1, 1, 1, 1]', 'the change point (a square: the branches cross)'],
    ['@lengths', '[1, 0.4, 1.2, 0.9]', 'a crank-rocker'], ['@block', '[0.2, 0.9]', 'a block on the coupler\'s sweep']]) {
    const r = await page.evaluate(apply, ['fourbar', prop, value]);
    row(`four-bar: ${what}`, r);
    eq(r.error, '', `${prop}=${value} taken`);
    assert(r.longest <= 200, `${prop}=${value}: its longest task: ${r.longest.toFixed(0)} ms`);
  }
  eq(await answersKey(page, 'fourbar'), true, 'the widget still answers a key');
  eq(problems, [], 'console problems');
  await page.close();
});
