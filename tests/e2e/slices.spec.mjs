// <torus-slices> (issue 13.3, Exercise 5): the three-link arm on T³, its θ3-slices and the stacked view, against the
// native command and the two-link Morph, with a real mouse drag, the keyboard and a finger.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { assert, cspace, eq, openPage, readout, shots } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

/** What `cspace raster3` prints for a scene object (or the Workbench preset), l3 and n, with three slices. */
function native3(scene, l3, n) {
  const args = ['raster3', '--l3', String(l3), '--n', String(n), '--slices', '3'];
  if (!scene) return cspace(...args, '--preset', 'workbench');
  const f = path.join(os.tmpdir(), `cspace-t3-${process.pid}.json`);
  fs.writeFileSync(f, JSON.stringify(scene));
  return cspace(...args, f);
}

/** The widget's readout in the command's terms. */
const asNative = (r) => ({ n: r.n, cells: r.cells, occupied: r.occupied, qo_components: r.qoComponents, free_components: r.freeComponents,
  slices: r.slices.map((s) => ({ theta3_deg: s.theta3Deg, occupied: s.occupied, free_components: s.freeComponents })) });
const fromNative = (c) => ({ n: c.n, cells: c.cells, occupied: c.occupied, qo_components: c.qo_components, free_components: c.free_components,
  slices: c.slices.map((s) => ({ theta3_deg: Math.round(s.theta3_deg * 1e9) / 1e9, occupied: s.occupied, free_components: s.free_components })) });

/** A mouse drag on canvas k of the widget from world point a by (dx, dy) CSS pixels in `steps` moves. */
async function mouseDrag(page, sel, k, a, [dx, dy], steps = 10) {
  const box = await page.locator(`${sel} canvas >> nth=${k}`).boundingBox();
  const [x, y] = await page.$eval(sel, (e, [k, a]) => Array.from(e._handle.toScreen(k, a[0], a[1])), [k, a]);
  await page.mouse.move(box.x + x, box.y + y);
  await page.mouse.down();
  for (let i = 1; i <= steps; i++) await page.mouse.move(box.x + x + (dx * i) / steps, box.y + y + (dy * i) / steps);
  await page.mouse.up();
}

test('ready with the pinned numbers of Exercise 5, equal to `cspace raster3`', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const r = await readout(page, '#t3');
  eq([r.n, r.cells, r.occupied, r.qoComponents, r.freeComponents], [180, 5832000, 749268, 4, 1], 'numbers.md, n = 180');
  eq(r.slices.map((s) => s.occupied), [3327, 4187, 4347], 'slices k = 0, 1, 2 of 3');
  eq(asNative(r), fromNative(native3(null, 0.5, 180)), 'the widget against the command');
  await page.locator('#t3').screenshot({ path: `${shots}/t3.png` });
  eq(problems, [], 'console problems');
  await page.close();
});

test('a mouse drag of a block changes the slices; the readout equals the command for the dragged scene', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.$eval('#t3 .cs-ws', (e) => e.scrollIntoView({ block: 'center' }));
  const before = await readout(page, '#t3');
  const steps = await page.$eval('#t3', (e) => {
    let n = 0;
    e.addEventListener('readout', () => n++);
    e._steps = () => n;
    return 0;
  });
  eq(steps, 0, 'counter armed');
  const block = before.obstacles[0].centre;
  await mouseDrag(page, '#t3', 0, block, [-60, -40]);
  const after = await readout(page, '#t3');
  const moved = after.obstacles[0].centre;
  assert(moved[0] < block[0] - 0.2 && moved[1] > block[1] + 0.1, `the block followed the mouse: ${block} → ${moved}`);
  assert(await page.$eval('#t3', (e) => e._steps()) >= 8, 'the readout followed every move');
  assert(after.slices.some((s, i) => s.occupied !== before.slices[i].occupied), 'the slices changed');
  const scene = await page.$eval('#t3', (e) => e.state.scene);
  eq(asNative(after), fromNative(native3(scene, 0.5, 180)), 'the widget against the command, dragged scene');
  eq(problems, [], 'console problems');
  await page.close();
});

test('with l3 = 0 the θ3 = 0 slice is the two-link Morph of the same scene, cell count and row counts', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.$eval('#morph-top', (e) => e.setAttribute('resolution', '2'));
  await page.$eval('#t3', (e) => { e.state = { l3: 0, q: [90, -60, 0] }; });
  const [t3, morph] = [await readout(page, '#t3'), await readout(page, '#morph-top')];
  eq(t3.armSlice.theta3Deg, 0, 'the arm is on the θ3 = 0 slice');
  eq(t3.armSlice.occupied, morph.occupied, 'occupied cells');
  eq(t3.armSliceRowCounts, morph.rowCounts, 'occupied cells per θ1 row');
  eq(t3.slices.map((s) => s.occupied), [morph.occupied, morph.occupied, morph.occupied], 'every slice is the same chart');
  eq(problems, [], 'console problems');
  await page.close();
});

test('a click on a slice puts the arm there; the keys move it on T³; the stack turns by drag and by key', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.$eval('#t3 .cs-slice-charts', (e) => e.scrollIntoView({ block: 'center' }));
  const box = await page.locator('#t3 .cs-slice-charts').boundingBox();
  const [x, y] = await page.$eval('#t3', (e) => Array.from(e._handle.toScreen(1, -90, 90)));
  await page.mouse.click(box.x + x, box.y + y);
  let r = await readout(page, '#t3');
  eq([r.q, r.onSlice], [[-90, 90, -180], 0], 'q on the first slice, θ3 = −180°');
  await page.keyboard.press('PageUp');
  await page.keyboard.press('ArrowRight');
  r = await readout(page, '#t3');
  eq(r.q, [-88, 90, -178], 'PageUp: one cell up in θ3; → one cell in θ1');
  await page.keyboard.press('n');
  r = await readout(page, '#t3');
  eq([r.q[2], r.onSlice], [-60, 1], 'n: onto the next slice drawn');
  eq(r.collides, r.occupiedAtQ, 'the verdict is the raster cell');
  const yaw = r.yawDeg;
  await page.$eval('#t3 .cs-stack', (e) => e.scrollIntoView({ block: 'center' }));
  const sb = await page.locator('#t3 .cs-stack').boundingBox();
  await page.mouse.move(sb.x + 40, sb.y + 60);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(sb.x + 40 + 5 * i, sb.y + 60);
  await page.mouse.up();
  r = await readout(page, '#t3');
  eq(r.yawDeg, yaw + 20, 'a 40 px drag turns the stack 20°');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowUp');
  r = await readout(page, '#t3');
  eq([r.yawDeg, r.q[2]], [yaw + 15, -58], '← turns it back 5°, ↑ moves q up a cell');
  eq(problems, [], 'console problems');
  await page.close();
});

/** Clicks the 1° button and reads what the widget shows at once: its readout, the status line, and whether a
 * Worker loaded. */
const askFor1 = (page) => page.$eval('#t3', (e) => {
  e.querySelector('input[type="radio"][value="1"]').click();
  const status = e.querySelector('.cs-job');
  return { r: e.readout, status: status && !status.hidden ? status.textContent : null,
    checked: e.querySelector('input[type="radio"]:checked').value };
});

test('1° on demand, in a Worker: the figure keeps 2° and says so, then the whole 360³ torus equal to the command; Cancel keeps 2°; Reset goes back to the written figure', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  let now = await askFor1(page);
  eq([now.r.n, now.r.computing, now.checked], [180, 'T³ at 1° per cell (46.7 million cells)', '1'], 'at once: 2° on screen, 1° asked for');
  assert(now.status?.startsWith('Computing T³ at 1° per cell (46.7 million cells) in the background'), `status: ${now.status}`);
  let r = await page.$eval('#t3', (e) => e.settled());
  eq([r.n, r.occupied, r.computing], [360, 5997560, null], 'n = 360');
  eq(asNative(r), fromNative(native3(null, 0.5, 360)), 'the widget against the command at 1°');
  eq(await page.$eval('#t3', () => performance.getEntriesByType('resource').some((e) => /\/worker\.js$/.test(e.name))), true, 'a Worker loaded');
  eq(await page.$eval('#t3 .cs-job', (b) => b.hidden), true, 'the status line goes');
  // Back to 2° (light: done at once), then 1° again and Cancel: 2° stays, the buttons say so.
  await page.$eval('#t3 input[type="radio"][value="2"]', (b) => b.click());
  eq((await readout(page, '#t3')).n, 180, '2° at once');
  now = await askFor1(page);
  eq(now.r.computing !== null, true, '1° asked for again');
  await page.$eval('#t3 .cs-job-cancel', (b) => b.click());
  r = await readout(page, '#t3');
  eq([r.n, r.computing, await page.$eval('#t3', (e) => e.querySelector('input[type="radio"]:checked').value)], [180, null, '2'], 'Cancel keeps 2°');
  await page.waitForTimeout(300);
  eq((await readout(page, '#t3')).n, 180, 'nothing arrives after Cancel');
  await askFor1(page);
  await page.$eval('#t3 .cs-reset', (b) => b.click());
  r = await page.$eval('#t3', (e) => e.settled());
  eq([r.n, r.computing], [180, null], 'Reset: back to the 2° the page wrote');
  eq(problems, [], 'console problems');
  await page.close();
});

test('1° where no Worker can start (worker.js missing, as in a bundle that did not copy it): the widget computes it itself, equal to the command', async ({ browser, url }) => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.route(/\/worker\.js$/, (route) => route.fulfill({ status: 404, body: 'not here' }));
  const { page, problems } = await openPage(context, url + 'index.html');
  await askFor1(page);
  const r = await page.$eval('#t3', (e) => e.settled());
  eq([r.n, r.occupied, r.computing], [360, 5997560, null], 'n = 360 without a Worker');
  // The next ask is done at once: the page knows no Worker starts.
  await page.$eval('#t3 input[type="radio"][value="2"]', (b) => b.click());
  const again = await askFor1(page);
  eq([again.r.n, again.r.computing], [360, null], 'the widget computes at once from now on');
  eq(problems.filter((p) => !/worker\.js|404|Not Found/i.test(p)), [], 'console problems');
  await context.close();
});

test('phone: a swipe on the stack scrolls the page; a finger on a block drags it', async ({ browser, url }) => {
  const page = await browser.newPage({ viewport: { width: 360, height: 740 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  await page.goto(url + 'index.html');
  await page.waitForFunction(() => document.querySelector('#t3')?.readout);
  const cdp = await page.context().newCDPSession(page);
  const touch = async (a, b, steps = 12) => {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: a[0], y: a[1] }] });
    for (let i = 1; i <= steps; i++) {
      const t = i / steps;
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: a[0] + (b[0] - a[0]) * t, y: a[1] + (b[1] - a[1]) * t }] });
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await page.waitForTimeout(300);
  };
  await page.$eval('#t3 .cs-stack', (e) => e.scrollIntoView({ block: 'center' }));
  await page.waitForTimeout(100);
  let box = await page.locator('#t3 .cs-stack').boundingBox();
  const y0 = await page.evaluate(() => scrollY);
  await touch([box.x + 20, box.y + box.height - 30], [box.x + 20, box.y + 30]);
  const scrolled = (await page.evaluate(() => scrollY)) - y0;
  assert(scrolled >= 200, `a swipe on the stack scrolls the page: ${scrolled} px`);
  await page.$eval('#t3 .cs-ws', (e) => e.scrollIntoView({ block: 'center' }));
  await page.waitForTimeout(100);
  box = await page.locator('#t3 .cs-ws').boundingBox();
  const before = (await readout(page, '#t3')).obstacles[2].centre;
  const [x, y] = await page.$eval('#t3', (e, c) => Array.from(e._handle.toScreen(0, c[0], c[1])), before);
  const y1 = await page.evaluate(() => scrollY);
  await touch([box.x + x, box.y + y], [box.x + x + 40, box.y + y - 30]);
  const after = (await readout(page, '#t3')).obstacles[2].centre;
  eq(await page.evaluate(() => scrollY), y1, 'a drag on a block does not scroll');
  assert(after[0] > before[0] + 0.1, `the shelf followed the finger: ${before} → ${after}`);
  await page.locator('#t3').screenshot({ path: `${shots}/t3-phone.png` });
  await page.close();
});
