// <heading-planner> (issue 14, Exercise 6): the rod's verdicts and its strip of headings against the native command,
// a real mouse drag of a wall that moves the strip, the strip and keys setting the heading, Play, and a finger.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { assert, cspace, eq, openPage, readout, shots } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

/** What `cspace translate --sweep 1` prints for a scene object (or the rod) at a heading. */
function native(scene, theta) {
  const args = ['translate', '--theta-deg', String(theta), '--sweep', '1'];
  if (!scene) return cspace(...args, '--preset', 'rod');
  const f = path.join(os.tmpdir(), `cspace-hp-${process.pid}.json`);
  fs.writeFileSync(f, JSON.stringify(scene));
  return cspace(...args, f);
}
const asNative = (r) => ({ start_free: r.startFree, goal_free: r.goalFree, free_components: r.freeComponents, path_exists: r.pathExists,
  headings_with_path_count: r.headingsWithPath, headings_with_path: r.headingIntervals, boundary_headings: r.boundaryHeadings, path_length: r.pathLength });
const pick = (c) => ({ start_free: c.start_free, goal_free: c.goal_free, free_components: c.free_components, path_exists: c.path_exists,
  headings_with_path_count: c.headings_with_path_count, headings_with_path: c.headings_with_path, boundary_headings: c.boundary_headings, path_length: c.path_length });

test('the rod: two components and no path at 0°, a path at 90°, 214 headings; equal to `cspace translate`', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  let r = await readout(page, '#planner');
  eq([r.freeComponents, r.pathExists, r.headingsWithPath], [2, false, 214], 'θ = 0°');
  eq(r.boundaryHeadings, [-143.130102, -36.869898, 36.869898, 143.130102], 'the exact boundaries');
  eq(asNative(r), pick(native(null, 0)), 'the widget against the command at 0°');
  await page.$eval('#planner', (e) => e.setAttribute('theta', '90'));
  r = await readout(page, '#planner');
  eq([r.freeComponents, r.pathExists], [1, true], 'θ = 90°');
  eq(asNative(r), pick(native(null, 90)), 'the widget against the command at 90°');
  await page.locator('#planner').screenshot({ path: `${shots}/planner.png` });
  eq(problems, [], 'console problems');
  await page.close();
});

test('a mouse drag of a wall moves the strip; the readout equals the command for the dragged scene', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.$eval('#planner .cs-plane', (e) => e.scrollIntoView({ block: 'center' }));
  const before = await readout(page, '#planner');
  const box = await page.locator('#planner .cs-plane').boundingBox();
  const east = before.obstacles[1].centre;
  const [x, y] = await page.$eval('#planner', (e, c) => Array.from(e._handle.toScreen(0, c[0], c[1])), east);
  let steps = 0;
  await page.$eval('#planner', (e) => e.addEventListener('readout', () => (e._n = (e._n ?? 0) + 1)));
  await page.mouse.move(box.x + x, box.y + y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(box.x + x + 2.5 * i, box.y + y);
  await page.mouse.up();
  steps = await page.$eval('#planner', (e) => e._n);
  const after = await readout(page, '#planner');
  assert(after.obstacles[1].centre[0] > east[0] + 0.05, `the wall followed the mouse: ${east} → ${after.obstacles[1].centre}`);
  assert(steps >= 8, `the readout followed every move: ${steps}`);
  assert(after.headingsWithPath > before.headingsWithPath, `a wider gap passes more headings: ${before.headingsWithPath} → ${after.headingsWithPath}`);
  const scene = await page.$eval('#planner', (e) => e.state.scene);
  eq(asNative(after), pick(native(scene, after.theta)), 'the widget against the command, dragged scene');
  eq(problems, [], 'console problems');
  await page.close();
});

test('the strip sets the heading by click and by key; Play walks the rod to the goal', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.$eval('#planner .cs-strip', (e) => e.scrollIntoView({ block: 'center' }));
  const box = await page.locator('#planner .cs-strip').boundingBox();
  const [x, y] = await page.$eval('#planner', (e) => Array.from(e._handle.toScreen(1, 60, 0)));
  await page.mouse.click(box.x + x, box.y + y);
  let r = await readout(page, '#planner');
  assert(Math.abs(r.theta - 60) <= 1 && r.pathExists, `a click at 60° on the strip: θ = ${r.theta}, path ${r.pathExists}`);
  await page.keyboard.press('Shift+ArrowLeft');
  r = await readout(page, '#planner');
  assert(Math.abs(r.theta - 50) <= 1, `Shift+← turns 10°: ${r.theta}`);
  await page.$eval('#planner .cs-play', (b) => b.click());
  await page.waitForFunction(() => !document.querySelector('#planner').readout.playing, null, { timeout: 20000 });
  eq((await readout(page, '#planner')).pathExists, true, 'played to the goal and stopped');
  eq(problems, [], 'console problems');
  await page.close();
});

test('phone: a swipe on empty plane scrolls; a finger on the start drags it', async ({ browser, url }) => {
  const page = await browser.newPage({ viewport: { width: 360, height: 740 }, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  await page.goto(url + 'index.html');
  await page.waitForFunction(() => document.querySelector('#planner')?.readout);
  const cdp = await page.context().newCDPSession(page);
  const touch = async (a, b) => {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: a[0], y: a[1] }] });
    for (let i = 1; i <= 12; i++) {
      const t = i / 12;
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: a[0] + (b[0] - a[0]) * t, y: a[1] + (b[1] - a[1]) * t }] });
    }
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await page.waitForTimeout(300);
  };
  await page.$eval('#planner .cs-plane', (e) => e.scrollIntoView({ block: 'center' }));
  await page.waitForTimeout(100);
  let box = await page.locator('#planner .cs-plane').boundingBox();
  const [ex, ey] = await page.$eval('#planner', (e) => Array.from(e._handle.toScreen(0, -2, 2)));
  const y0 = await page.evaluate(() => scrollY);
  await touch([box.x + ex, box.y + ey + 60], [box.x + ex, box.y + ey - 180]);
  const scrolled = (await page.evaluate(() => scrollY)) - y0;
  assert(scrolled >= 150, `a swipe on empty plane scrolls the page: ${scrolled} px`);
  await page.$eval('#planner .cs-plane', (e) => e.scrollIntoView({ block: 'center' }));
  await page.waitForTimeout(100);
  box = await page.locator('#planner .cs-plane').boundingBox();
  const [sx, sy] = await page.$eval('#planner', (e) => Array.from(e._handle.toScreen(0, 0, -1.5)));
  await touch([box.x + sx, box.y + sy], [box.x + sx + 30, box.y + sy]);
  const r = await readout(page, '#planner');
  assert(r.start[0] > 0.2, `the start followed the finger: ${r.start}`);
  await page.locator('#planner').screenshot({ path: `${shots}/planner-phone.png` });
  await page.close();
});

test('the caption sits on a plate of the background, not on the wall it overlaps, in light and dark', async ({ browser, url }) => {
  for (const scheme of ['light', 'dark']) {
    const page = await browser.newPage({ viewport: { width: 1100, height: 900 }, colorScheme: scheme });
    await page.goto(url + 'index.html');
    await page.waitForFunction(() => document.getElementById('planner')?.readout);
    // In the plate just above the caption's letters (its baseline is 8 px from the bottom, the plate reaches 3 px
    // past its 12 px type), over the bottom wall; for contrast the same wall past the caption's end, and the room.
    const [plate, wall, bg] = await page.$eval('#planner .cs-plane', (c) => {
      const ctx = c.getContext('2d');
      const k = c.width / c.clientWidth;
      const lum = (x, y) => { const d = ctx.getImageData(Math.round(x * k), Math.round(y * k), 1, 1).data; return (0.2126 * d[0] + 0.7152 * d[1] + 0.0722 * d[2]) / 255; };
      const y = c.clientHeight - 19;
      return [lum(40, y), lum(c.clientWidth - 60, y), lum(c.clientWidth / 2, c.clientHeight / 4)];
    });
    const dark = scheme === 'dark';
    assert(Math.abs(plate - bg) < 0.12 && Math.abs(wall - bg) > 0.3, `${scheme}: plate ${plate.toFixed(2)} like the background ${bg.toFixed(2)}, unlike the wall ${wall.toFixed(2)}`);
    assert(dark ? plate < 0.3 : plate > 0.7, `${scheme}: the plate is the ${scheme} background (${plate.toFixed(2)})`);
    await page.close();
  }
});

// Issue 33.16: on a wide page the plane's right used to stay empty; the controls and the readout sit there now, and
// on a phone they come under the plane, before the strip.
test('the controls and the readout beside the plane on a wide page, under it on a phone', async ({ browser, url }) => {
  for (const [width, beside] of [[1280, true], [360, false]]) {
    const { page, problems } = await openPage(browser, url + 'index.html', { width, height: 900 });
    const r = await page.$eval('#planner', (e) => {
      const box = (sel) => e.querySelector(sel).getBoundingClientRect();
      const [plane, readout, strip] = [box('.cs-plane'), box('.cs-readout'), box('.cs-strip')];
      return { planeRight: plane.right, planeBottom: plane.bottom, readoutLeft: readout.left, readoutTop: readout.top, stripTop: strip.top };
    });
    if (beside) assert(r.readoutLeft >= r.planeRight && r.readoutTop < r.planeBottom, `1280 px: the readout beside the plane ${JSON.stringify(r)}`);
    else assert(r.readoutTop >= r.planeBottom && r.readoutTop < r.stripTop, `360 px: the readout under the plane, before the strip ${JSON.stringify(r)}`);
    eq(problems, [], 'console problems');
    await page.close();
  }
});
