// <four-bar-linkage> (issue 31): the pinned table in the browser equals the native command's, the crank of the 2026
// crank-rocker dragged through a full turn with the mouse stays on its circuit at every step, a pull onto the
// mirror assembly is refused in words, Play stops at a toggle and at the block, the keys, the permalink, and the
// chapter's predictions hide the curve until they are answered. Hostile values are in hostile.spec.mjs.
import { assert, cspace, eq, openPage, widgetPage } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const PRESETS = { 'crank-rocker': '1,0.5,1.2,0.8', 'non-grashof': '1,0.9,0.9,0.85', 'double-crank': '0.5,1,1.2,0.8', 'double-rocker': '1,0.8,0.5,1.2', 'change-point': '1,0.5,1.2,0.7' };

test('every preset\'s class, pieces, windings, ranges and limits equal the command\'s', async ({ browser, url }) => {
  const { page, problems } = await widgetPage(browser, url, 'linkage-table');
  await page.evaluate(() => make('four-bar-linkage', { id: 'bar' }));
  for (const [preset, lengths] of Object.entries(PRESETS)) {
    const r = await page.$eval('#bar', (e, p) => { e.preset = p; return e.readout; }, preset);
    const n = cspace('linkage', '--lengths', lengths);
    eq([r.class, r.components, r.circuits.map((c) => c.wraps)], [n.class, n.components, n.circuits.map((c) => c.wraps)], `${preset}: class, pieces, windings`);
    for (const [k, c] of r.circuits.entries()) {
      for (const key of ['theta2', 'theta4']) {
        const a = c[key];
        const b = n.circuits[k][`${key}_deg`];
        assert((a === null) === (b === null) && (a === null || a.every((x, i) => Math.abs(x - b[i]) < 1e-9)), `${preset} circuit ${k + 1} ${key}: ${a} vs ${b}`);
      }
    }
    eq(r.limits.length, n.limits_deg.length, `${preset}: limits`);
    assert(r.limits.every((x, i) => Math.abs(x - n.limits_deg[i]) < 1e-9), `${preset}: limits ${r.limits} vs ${n.limits_deg}`);
    assert(Math.abs(r.closureError) < 1e-9, `${preset}: the loop closes (${r.closureError})`);
  }
  eq(problems, [], 'page errors');
  await page.close();
});

test('the 2026 crank-rocker: a mouse drag of the crank through a full turn stays on its circuit; a pull onto the mirror is refused in words', async ({ browser, url }) => {
  const { page, problems } = await widgetPage(browser, url, 'linkage-drag');
  await page.evaluate(() => make('four-bar-linkage', { id: 'bar' }));
  const box = await page.$eval('#bar .cs-ws', (c) => { const b = c.getBoundingClientRect(); return [b.left, b.top]; });
  const at = async (x, y) => { const [px, py] = await page.$eval('#bar', (e, p) => e.worldToScreen(p[0], p[1]), [x, y]); return [box[0] + px, box[1] + py]; };
  const r0 = await page.$eval('#bar', (e) => e.readout);
  await page.mouse.move(...(await at(...r0.a)));
  await page.mouse.down();
  const seen = new Set();
  let worst = 0;
  for (let k = 1; k <= 180; k++) {
    const t = (60 + 2 * k) * Math.PI / 180;
    await page.mouse.move(...(await at(0.5 * Math.cos(t), 0.5 * Math.sin(t))));
    const r = await page.$eval('#bar', (e) => e.readout);
    seen.add(r.circuit);
    worst = Math.max(worst, Math.abs(r.closureError));
  }
  await page.mouse.up();
  const r1 = await page.$eval('#bar', (e) => e.readout);
  eq([...seen], [r0.circuit], 'the circuit at every one of 180 steps');
  assert(Math.abs(((r1.theta2 - r0.theta2 + 540) % 360) - 180) < 1.5, `back at the start after a full turn: ${r0.theta2} → ${r1.theta2}`);
  assert(worst < 1e-9, `the loop stays closed: ${worst}`);
  // Pull B onto the other assembly's B (the dashed ghost).
  const ghost = await page.$eval('#bar', (e) => e.readout.mirror);
  const rad = (d) => d * Math.PI / 180;
  const gb = [1 + 0.8 * Math.cos(rad(ghost[1])), 0.8 * Math.sin(rad(ghost[1]))];
  await page.mouse.move(...(await at(...r1.b)));
  await page.mouse.down();
  for (let s = 1; s <= 10; s++) await page.mouse.move(...(await at(r1.b[0] + (gb[0] - r1.b[0]) * s / 10, r1.b[1] + (gb[1] - r1.b[1]) * s / 10)));
  const pulled = await page.$eval('#bar', (e) => ({ r: e.readout, notice: e.querySelector('.cs-notice').textContent }));
  await page.mouse.up();
  eq(pulled.r.circuit, r0.circuit, 'still on its circuit');
  assert(pulled.notice.includes('the other assembly') && pulled.notice.includes('Take it apart'), `the sentence: ${pulled.notice}`);
  eq(problems, [], 'page errors');
  await page.close();
});

test('Drive the crank stops at the triple rocker\'s toggle and drives back; the block stops it where its arc ends', async ({ browser, url }) => {
  const { page, problems } = await widgetPage(browser, url, 'linkage-play');
  await page.evaluate(() => make('four-bar-linkage', { id: 'bar', preset: 'non-grashof' }));
  await page.click('#bar .cs-play');
  await page.waitForFunction(() => !document.querySelector('#bar').readout.playing, null, { timeout: 15000 });
  const t = await page.$eval('#bar', (e) => ({ r: e.readout, notice: e.querySelector('.cs-notice').textContent }));
  const native = cspace('linkage', '--lengths', PRESETS['non-grashof']).limits_deg;
  assert(t.r.atToggle && native.some((l) => Math.abs(l - t.r.theta2) < 1e-6), `stopped at a limit the command names: ${t.r.theta2} (${native})`);
  assert(t.notice.startsWith('Toggle at θ2 = 134.1°'), `the toggle in words: ${t.notice}`);
  await page.click('#bar .cs-play');
  await page.waitForFunction(() => document.querySelector('#bar').readout.theta2 < 120, null, { timeout: 15000 });
  await page.click('#bar .cs-play');
  // The block beside the crank-rocker's rocker: the arcs it cuts are the command's, and Play stops short of it.
  await page.$eval('#bar', (e) => { e.preset = 'crank-rocker'; e.block = [0.52, 0.68]; });
  const b = await page.$eval('#bar', (e) => e.readout);
  const cut = cspace('linkage', '--lengths', PRESETS['crank-rocker'], '--block', '0.52,0.68').circuits;
  eq(b.circuits.map((c) => [c.blockedArcs, c.freeArcs]), cut.map((c) => [c.blocked_arcs, c.free_arcs]), 'blocked and free arcs per circuit');
  await page.click('#bar .cs-play');
  await page.waitForFunction(() => !document.querySelector('#bar').readout.playing, null, { timeout: 15000 });
  const s = await page.$eval('#bar', (e) => ({ r: e.readout, notice: e.querySelector('.cs-notice').textContent }));
  assert(!s.r.collision && s.notice.startsWith('Blocked'), `stopped by the block: ${s.notice}`);
  const legend = await page.$$eval('#bar .cs-legend li', (li) => li.map((l) => l.textContent));
  assert(legend.some((l) => l.includes('blocked arcs')), `the legend names the blocked arcs: ${legend}`);
  eq(problems, [], 'page errors');
  await page.close();
});

test('keys move the linkage along its circuit and, after n, the block; the permalink carries lengths, configuration and block', async ({ browser, url }) => {
  const { page, problems } = await widgetPage(browser, url, 'linkage-keys');
  await page.evaluate(() => make('four-bar-linkage', { id: 'bar', block: '[0.5, 0.7]' }));
  await page.focus('#bar .cs-ws');
  const before = await page.$eval('#bar', (e) => e.readout.theta2);
  await page.keyboard.press('ArrowRight');
  const after = await page.$eval('#bar', (e) => e.readout.theta2);
  assert(Math.abs(after - before - 1) < 1e-6, `one degree along the crank's circuit: ${before} → ${after}`);
  await page.keyboard.press('n');
  await page.keyboard.press('Shift+ArrowUp');
  const moved = await page.$eval('#bar', (e) => [e.readout.keysMove, e.readout.block]);
  eq(moved[0], 'block', 'n switches the keys to the block');
  assert(Math.abs(moved[1][1] - 0.8) < 1e-9, `the block up 10 cm: ${moved[1]}`);
  await page.$eval('#bar', (e) => { e.lengths = [1, 0.6, 1.1, 0.9]; });
  const state = await page.$eval('#bar', (e) => e.state);
  eq([state.preset, state.lengths, state.block], ['custom', [1, 0.6, 1.1, 0.9], [0.5, 0.8]], 'the state');
  const back = await page.evaluate(async (st) => { const el = await make('four-bar-linkage', { id: 'bar2' }); el.state = st; return el.state; }, state);
  eq(back, state, 'the state sets the same state');
  eq(problems, [], 'page errors');
  await page.close();
});

test('on the chapter page the four-bar\'s curve and its count wait for the two predictions', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const look = () => page.$eval('#fourbar', (e) => {
    e.flushSentences();
    const svg = e._handle.svg(1);
    return { chart: svg.includes('Predict first'), legend: [...e.querySelectorAll('.cs-legend li')].some((l) => l.textContent.includes('circuit 1')),
      text: e.querySelector('.cs-readout').textContent, concealed: e.querySelectorAll('.cs-concealed').length };
  });
  const hidden = await look();
  eq([hidden.chart, hidden.legend, hidden.concealed], [true, false, 1], 'chart hidden, no circuit in the legend, one merged note');
  assert(!/closed curves? on the torus|crank-rocker/.test(hidden.text), `the readout does not say it: ${hidden.text}`);
  for (const id of ['predict-pieces', 'predict-pieces-2']) await page.click(`#${id} .cs-predict-show`);
  const shown = await look();
  eq([shown.chart, shown.legend, shown.concealed], [false, true, 0], 'after both: the curves, the legend and the sentences');
  assert(/closed curves? on the torus/.test(shown.text), `the count in words: ${shown.text.slice(0, 300)}`);
  eq(problems, [], 'page errors');
  await page.close();
});
