// The planner panel in the lab Morph (issue 30): chosen from its menu, stepped with its buttons and the keyboard,
// scrubbed back and forward to the same frontier the native command dumps, played to its end, and its verdict in
// words; hostile values are in hostile.spec.mjs.
import { assert, cspace, eq, widgetPage } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

test('A* on the lab: the menu runs it, the buttons and the slider scrub it, the frontier equals the command\'s at every step checked', async ({ browser, url }) => {
  const { page, problems } = await widgetPage(browser, url, 'planners-test');
  await page.evaluate(() => make('cspace-morph', { preset: 'lab', id: 'lab' }));
  const sel = '#lab';
  await page.selectOption(`${sel} .cs-planner`, 'astar');
  const r0 = await page.$eval(sel, (e) => e.readout.plan);
  eq([r0.planner, r0.verdict, r0.steps, r0.step], ['astar', 'no path', 20026, 20026], 'A* exhausts the start\'s component');
  const native = cspace('plan', '--preset', 'lab', '--planner', 'astar');
  eq([native.verdict, native.expanded], ['no path', r0.steps], 'the command agrees');
  // Back a hundred, then scrub with the slider to a few steps, and compare the frontier with the command's dump.
  await page.click(`${sel} .cs-plan-step[data-d="-100"]`);
  eq(await page.$eval(sel, (e) => e.readout.plan.step), 19926, 'back a hundred');
  for (const k of [0, 1, 250, 5000, 19999]) {
    await page.$eval(`${sel} .cs-plan-scrub`, (s, k) => { s.value = String(k); s.dispatchEvent(new Event('input', { bubbles: true })); }, k);
    const p = await page.$eval(sel, (e) => e.readout.plan);
    const dump = cspace('plan', '--preset', 'lab', '--planner', 'astar', '--step', String(k)).frontier;
    eq([p.step, p.frontier, p.verdict], [k, dump.cells, 'running'], `step ${k}: the frontier the command dumps`);
  }
  // The keyboard: the +10 button takes Enter.
  await page.focus(`${sel} .cs-plan-step[data-d="10"]`);
  await page.keyboard.press('Enter');
  eq(await page.$eval(sel, (e) => e.readout.plan.step), 20009, 'forward ten from the keyboard');
  // Play runs to the end and stops there.
  await page.click(`${sel} .cs-plan-play`);
  await page.waitForFunction((s) => !document.querySelector(s).readout.plan.playing, sel, { timeout: 15000 });
  const end = await page.$eval(sel, (e) => { e.flushSentences(); return { p: e.readout.plan, text: e.querySelector('.cs-readout').textContent }; });
  eq([end.p.step, end.p.verdict], [20026, 'no path'], 'played to the end');
  assert(end.text.includes('It concludes: no path') && end.text.includes('20,026 cells, is exhausted'), `in words: ${end.text.slice(-400)}`);
  // The permalink carries the planner and the step.
  const state = await page.$eval(sel, (e) => { e['plan-step'] = 77; return e.state; });
  eq([state.planner, state['plan-step']], ['astar', 77], 'state');
  eq(problems, [], 'page errors');
  await page.close();
});

test('the field stalls, the PRM stays in pieces, and with the clamp out A* finds the 258-move path, drawn on the chart', async ({ browser, url }) => {
  const { page, problems } = await widgetPage(browser, url, 'planners-test-2');
  const seen = await page.evaluate(async () => {
    const el = await make('cspace-morph', { preset: 'lab', planner: 'field' });
    const field = el.readout.plan.verdict;
    el.planner = 'prm';
    const prm = el.readout.plan;
    el.state = { centres: { clamp: [-1.3, 0.9] }, planner: 'astar' };
    const astar = el.readout.plan;
    const legend = [...el.querySelectorAll('.cs-legend li')].map((li) => li.textContent);
    return { field, prm: [prm.verdict, prm.nodes > 100, prm.components > 1], astar: [astar.verdict, astar.pathMoves, astar.steps < 56865], legend };
  });
  eq(seen.field, 'local minimum', 'the field');
  eq(seen.prm, ['not joined', true, true], 'the PRM');
  eq(seen.astar, ['path', 258, true], 'A* with the clamp out of reach');
  assert(seen.legend.some((t) => t.includes('frontier')), `the legend names the frontier: ${seen.legend}`);
  eq(problems, [], 'page errors');
  await page.close();
});
