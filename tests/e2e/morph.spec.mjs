// End-to-end tests of <cspace-morph> on the chapter page.
import { assert, close, eq, nativeRaster, openPage, readout, shots } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

test('the chapter page loads with no console error and every preset reads its numbers', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const micro = await readout(page, '#morph-micro');
  eq([micro.occupied, micro.rowCounts[180], micro.qoComponents, micro.touchesSeam], [2015, 29, 1, false], 'micro');
  assert(Math.abs(micro.percent - 1.55) < 0.005, `micro percent ${micro.percent}`);
  const lab = await readout(page, '#morph-lab');
  eq([lab.qoComponents, lab.freeComponents, lab.sameComponent, lab.start.free, lab.goal.free], [3, 2, false, true, true], 'lab');
  assert(Math.abs(lab.percent - 33.5) < 0.05, `lab percent ${lab.percent}`);
  const wb = await readout(page, '#morph-top');
  eq(wb.freeComponents, 1, 'workbench free components');
  const text = await page.$eval('#morph-lab .cs-readout', (e) => e.textContent.replace(/\u00a0/g, ' '));
  assert(text.includes('33.50 %') && text.includes('2 components'), `lab text: ${text}`);
  eq(await page.$eval('#morph-lab .cs-say', (e) => e.getAttribute('aria-live')), 'polite', 'the widget has one polite live region');
  await page.screenshot({ path: `${shots}/page.png`, fullPage: true });
  await page.locator('#morph-lab').screenshot({ path: `${shots}/lab.png` });
  await page.locator('#morph-micro').screenshot({ path: `${shots}/micro.png` });
  eq(problems, [], 'console problems');
  await page.close();
});

test('dragging the block updates the torus during the drag, to what the native core computes', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#morph-lab';
  await page.locator(sel).scrollIntoViewIfNeeded();
  const before = await readout(page, sel);
  const box = await page.locator(`${sel} .cs-ws`).boundingBox();
  const [bx, by] = await page.$eval(sel, (e) => e.worldToScreen(0.75, 0.35));
  const [tx, ty] = await page.$eval(sel, (e) => e.worldToScreen(1.25, -0.3));
  await page.mouse.move(box.x + bx, box.y + by);
  await page.mouse.down();
  const seen = new Set();
  for (let k = 1; k <= 10; k++) {
    await page.mouse.move(box.x + bx + ((tx - bx) * k) / 10, box.y + by + ((ty - by) * k) / 10);
    seen.add((await readout(page, sel)).occupied);
  }
  const during = await readout(page, sel);
  const scene = await page.$eval(sel, (e) => e.scene);
  await page.locator(sel).screenshot({ path: `${shots}/lab-dragging.png` });
  await page.mouse.up();
  assert(seen.size >= 5, `the readout changed during the drag (${seen.size} distinct values)`);
  assert(during.occupied !== before.occupied, 'the drag changed the C-obstacle');
  const centre = during.obstacles[0].centre;
  assert(Math.abs(centre[0] - 1.25) < 0.02 && Math.abs(centre[1] + 0.3) < 0.02, `block centre ${centre}`);
  const native = nativeRaster(scene);
  eq([during.occupied, during.qoComponents, during.freeComponents, during.touchesSeam, during.rowCounts],
    [native.occupied, native.qo_components, native.free_components, native.touches_seam, native.row_counts], 'wasm vs native after the drag');
  eq(native.free_components, 1, 'with the block out of link 1 reach, free space is one piece');
  eq(problems, [], 'console problems');
  await page.close();
});

test('arrow keys move the focused obstacle; the chart keys move the arm', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#morph-lab';
  const before = await readout(page, sel);
  await page.selectOption(`${sel} .cs-pick`, { label: 'clamp' });
  await page.focus(`${sel} .cs-ws`);
  for (let k = 0; k < 5; k++) await page.keyboard.press('Shift+ArrowUp');
  const after = await readout(page, sel);
  const c0 = before.obstacles[1].centre;
  const c1 = after.obstacles[1].centre;
  assert(Math.abs(c1[1] - c0[1] - 0.5) < 1e-9 && Math.abs(c1[0] - c0[0]) < 1e-9, `clamp moved ${c0} → ${c1}`);
  const native = nativeRaster(await page.$eval(sel, (e) => e.scene));
  eq([after.occupied, after.freeComponents], [native.occupied, native.free_components], 'wasm vs native after keys');
  await page.focus(`${sel} .cs-chart`);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  const moved = await readout(page, sel);
  eq(moved.q, [after.q[0] + 2, after.q[1]], 'q after two right-arrows');
  eq(problems, [], 'console problems');
  await page.close();
});

test('clicking the torus sets the arm; hovering ghosts it; thickness and resolution controls work', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#morph-micro';
  await page.locator(sel).scrollIntoViewIfNeeded();
  const box = await page.locator(`${sel} .cs-chart`).boundingBox();
  const [x, y] = await page.$eval(sel, (e) => e.chartToScreen(0, 5));
  await page.mouse.click(box.x + x, box.y + y);
  let r = await readout(page, sel);
  eq([r.q, r.collides, r.contacts], [[0, 5], true, [{ link: 2, obstacle: 'square' }]], 'arm set by a click');
  const [hx, hy] = await page.$eval(sel, (e) => e.chartToScreen(90, 0));
  await page.mouse.move(box.x + hx, box.y + hy);
  r = await readout(page, sel);
  eq([r.hover.q, r.hover.collides, r.hover.rowCount], [[90, 0], false, 0], 'hover ghost');
  await page.locator(`${sel} .cs-thick`).fill('0.05');
  r = await readout(page, sel);
  const native = nativeRaster(await page.$eval(sel, (e) => e.scene), ['--thicken', '0']);
  eq([r.thickness, r.occupied], [0.05, native.occupied], 'thickness 5 cm');
  await page.check(`${sel} input[value="2"]`);
  r = await readout(page, sel);
  eq([r.n1, r.resolutionDeg], [180, 2], '2° raster');
  eq(problems, [], 'console problems');
  await page.close();
});

test('bad attributes show a clear error and keep the previous state; the rest of the page keeps working', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#morph-micro';
  const before = await readout(page, sel);
  const cases = [
    ['scene', '{"arm": {"lengths": [1, 1]}, "obstacles": [{"name": "w", "polygon": [[0,0],[0,1],[1,0]]}]}', 'clockwise'],
    ['scene', '{"arm": ', 'line'],
    ['thickness', '0.5', 'between 0 and 0.1'],
    ['resolution', '3', 'use 1 or 2'],
    ['preset', 'nope', 'use one of'],
  ];
  for (const [attr, value, words] of cases) {
    const msg = await page.$eval(sel, (e, [a, v]) => new Promise((resolve) => {
      e.addEventListener('error', (ev) => resolve(ev.detail.message), { once: true });
      e.setAttribute(a, v);
      setTimeout(() => resolve(null), 2000);
    }), [attr, value]);
    assert(msg && msg.includes(words), `${attr}=${value}: message ${JSON.stringify(msg)} should mention "${words}"`);
    const box = await page.$eval(`${sel} .cs-error`, (e) => [e.hidden, e.textContent]);
    assert(!box[0] && box[1] === msg, `${attr}: the error box shows the message`);
    eq((await readout(page, sel)).occupied, before.occupied, `${attr}: previous state kept`);
  }
  eq((await readout(page, '#morph-lab')).freeComponents, 2, 'the other widgets are unaffected');
  const unexpected = problems.filter((p) => !p.includes('error'));
  eq(unexpected, [], 'no console problems beyond the reported ones');
  await page.close();
});

test('removing an element frees it; a new one mounts', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const ok = await page.evaluate(async () => {
    const host = document.querySelector('main');
    for (let k = 0; k < 20; k++) {
      const el = document.createElement('cspace-morph');
      el.setAttribute('preset', k % 2 ? 'micro' : 'lab');
      host.append(el);
      await el.ready;
      el.remove();
      if (el._handle !== null) return false;
    }
    return true;
  });
  assert(ok, 'handles freed on removal');
  eq(problems, [], 'console problems');
  await page.close();
});

test('drag latency: pointer move to repainted readout at 1°, 200 moves', async ({ browser, url }) => {
  const { page } = await openPage(browser, url + 'index.html');
  const stats = await page.$eval('#morph-lab', async (el) => {
    const ws = el.querySelector('.cs-ws');
    const b = ws.getBoundingClientRect();
    const [x0, y0] = el.worldToScreen(0.75, 0.35);
    ws.dispatchEvent(new PointerEvent('pointerdown', { clientX: b.left + x0, clientY: b.top + y0, bubbles: true }));
    const times = [];
    let last = el.readout.occupied;
    let changes = 0;
    for (let k = 0; k < 240; k++) {
      const t = k / 240;
      const [x, y] = el.worldToScreen(0.75 + 0.6 * Math.sin(6.28 * t), 0.35 + 0.5 * Math.sin(12.56 * t));
      const t0 = performance.now();
      document.dispatchEvent(new PointerEvent('pointermove', { clientX: b.left + x, clientY: b.top + y, bubbles: true }));
      const occ = el.readout.occupied;
      times.push(performance.now() - t0);
      if (occ !== last) changes++;
      last = occ;
    }
    document.dispatchEvent(new PointerEvent('pointerup', { bubbles: true }));
    const s = times.slice(20).sort((a, b) => a - b);
    return { n: s.length, median: s[Math.floor(s.length / 2)], p95: s[Math.floor(s.length * 0.95)], changes };
  });
  console.log(`    latency over ${stats.n} moves at 1°: median ${stats.median.toFixed(2)} ms, p95 ${stats.p95.toFixed(2)} ms (${stats.changes} readout changes)`);
  assert(stats.changes > 150, 'the readout changed on most moves');
  await page.close();
});


test('a permalink restores "this block, here"; a bad fragment is reported and ignored', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#morph-lab';
  await page.$eval(sel, (e) => e.readout && e.querySelector('.cs-ws').focus());
  for (let k = 0; k < 3; k++) await page.keyboard.press('Shift+ArrowDown');
  const moved = await readout(page, sel);
  await page.waitForTimeout(600); // the fragment is written 250 ms after the last change
  assert(await page.evaluate(() => location.hash.includes('morph-lab=')), 'the fragment holds the state');
  const link = await page.evaluate(() => location.href);
  const other = await browser.newPage();
  await other.goto(link);
  await other.waitForFunction((s) => document.querySelector(s)?.readout, sel);
  const restored = await readout(other, sel);
  eq([restored.obstacles[0].centre, restored.occupied, restored.q], [moved.obstacles[0].centre, moved.occupied, moved.q], 'restored from the link');
  await other.close();
  const bad = await browser.newPage();
  await bad.goto(url + 'index.html#morph-lab=%7Bnot-json');
  await bad.waitForFunction((s) => document.querySelector(s)?.readout, sel);
  const err = await bad.$eval(`${sel} .cs-error`, (e) => [e.hidden, e.textContent]);
  assert(!err[0] && err[1].includes('not valid JSON'), `bad fragment reported: ${err}`);
  eq((await readout(bad, sel)).freeComponents, 2, 'the preset state kept');
  eq(problems, [], 'console problems');
  await bad.close();
  await page.close();
});

test('hovering a term mutes the other roles; hovering an obstacle lights its own C-obstacle', async ({ browser, url }) => {
  const { page } = await openPage(browser, url + 'index.html');
  const sel = '#morph-lab';
  const pixelAt = (d1, d2) => page.$eval(sel, (el, [d1, d2]) => {
    const c = el.querySelector('.cs-chart');
    const [x, y] = el.chartToScreen(d1, d2);
    const dpr = c.width / c.clientWidth;
    return Array.from(c.getContext('2d').getImageData(Math.floor(x * dpr), Math.floor(y * dpr), 1, 1).data);
  }, [d1, d2]);
  const amber = await pixelAt(20, 0); // inside the block's band
  await page.hover('.lede .term-robot');
  const muted = await pixelAt(20, 0);
  assert(JSON.stringify(muted) !== JSON.stringify(amber), `muted C-obstacle differs: ${amber} vs ${muted}`);
  eq(await page.evaluate(() => document.documentElement.dataset.csFocus), 'robot', 'focus role');
  await page.mouse.move(0, 0);
  eq(await pixelAt(20, 0), amber, 'unmuted again');
  await page.locator(sel).scrollIntoViewIfNeeded();
  const box = await page.locator(`${sel} .cs-ws`).boundingBox();
  const [cx, cy] = await page.$eval(sel, (e) => e.worldToScreen(-0.55, 0.55));
  await page.mouse.move(box.x + cx, box.y + cy);
  eq((await readout(page, sel)).hoveredObstacle, 'clamp', 'hovered obstacle');
  const hot = await pixelAt(135, 0); // inside the clamp's band
  assert(JSON.stringify(hot) !== JSON.stringify(amber), `the clamp's own C-obstacle is lit: ${hot}`);
  await page.close();
});

test('sharp on HiDPI screens and usable at 360 px wide', async ({ browser, url }) => {
  const ctx = await browser.newContext({ viewport: { width: 360, height: 800 }, deviceScaleFactor: 2 });
  const page = await ctx.newPage();
  await page.goto(url + 'index.html');
  await page.waitForFunction(() => document.querySelector('#morph-lab')?.readout);
  const dims = await page.$eval('#morph-lab .cs-chart', (c) => [c.width, c.clientWidth, c.height, c.clientHeight]);
  assert(dims[0] === 2 * dims[1] && dims[2] === 2 * dims[3], `backing store is 2× the CSS size: ${dims}`);
  assert(dims[1] <= 340 && dims[1] >= 250, `the chart fits a 360 px screen: ${dims[1]} px`);
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth);
  assert(overflow <= 360, `no horizontal scrolling (${overflow} px)`);
  await page.locator('#morph-lab').screenshot({ path: `${shots}/lab-360px.png` });
  await ctx.close();
});

test('autoplay plays the seeded path, but never under prefers-reduced-motion; Play and Pause work', async ({ browser, url }) => {
  for (const reduced of [false, true]) {
    const ctx = await browser.newContext({ reducedMotion: reduced ? 'reduce' : 'no-preference' });
    const page = await ctx.newPage();
    await page.goto(url + 'index.html');
    const r = await page.evaluate(async () => {
      const el = document.createElement('cspace-morph');
      el.setAttribute('preset', 'lab');
      el.setAttribute('autoplay', '');
      document.body.append(el);
      await el.ready;
      const c0 = el.readout.obstacles[0].centre;
      await new Promise((res) => setTimeout(res, 400));
      return { playing: el.readout.playing, moved: JSON.stringify(el.readout.obstacles[0].centre) !== JSON.stringify(c0) };
    });
    eq([r.playing, r.moved], [!reduced, !reduced], `autoplay with reduced motion ${reduced}`);
    await ctx.close();
  }
  const { page } = await openPage(browser, url + 'index.html');
  await page.click('#morph-lab .cs-play');
  await page.waitForTimeout(300);
  const moving = await readout(page, '#morph-lab');
  eq([moving.playing, await page.$eval('#morph-lab .cs-play', (b) => b.getAttribute('aria-pressed'))], [true, 'true'], 'Play');
  await page.click('#morph-lab .cs-play');
  const stopped = await readout(page, '#morph-lab');
  await page.waitForTimeout(200);
  eq([stopped.playing, (await readout(page, '#morph-lab')).obstacles[0].centre], [false, stopped.obstacles[0].centre], 'Pause stops the path');
  await page.close();
});

test('the torus path: drawn when start and goal share a component, played, and re-searched when an end is dragged or keyed', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#morph-lab';
  await page.locator(sel).scrollIntoViewIfNeeded();
  eq((await readout(page, sel)).path, null, 'the lab: start and goal apart, no path');
  eq(await page.$eval(`${sel} .cs-play-path`, (b) => b.disabled), true, 'Play path waits for a path');
  // Push the clamp into the corner with the mouse.
  const ws = await page.locator(`${sel} .cs-ws`).boundingBox();
  const [cx, cy] = await page.$eval(sel, (e) => e.worldToScreen(-0.55, 0.55));
  const [tx, ty] = await page.$eval(sel, (e) => e.worldToScreen(-1.8, 1.8));
  await page.mouse.move(ws.x + cx, ws.y + cy);
  await page.mouse.down();
  for (let k = 1; k <= 8; k++) await page.mouse.move(ws.x + cx + ((tx - cx) * k) / 8, ws.y + cy + ((ty - cy) * k) / 8);
  await page.mouse.up();
  let r = await readout(page, sel);
  let native = nativeRaster(await page.$eval(sel, (e) => e.scene));
  eq([r.path?.moves, r.path?.wraps], [native.path_moves, native.path_wraps], 'the drawn path is the native one');
  assert(r.path.moves >= 244, `a path of ${r.path.moves} moves (244 with no clamp at all)`);
  const text = await page.$eval(`${sel} .cs-readout`, (e) => e.textContent.replace(/\u00a0/g, ' '));
  assert(text.includes(`${r.path.moves} moves`) && text.includes('glued edge'), `the readout says so: ${text}`);
  await page.locator(sel).screenshot({ path: `${shots}/lab-path.png` });
  // Play path: the arm walks to the goal cell and stops there; every configuration it passes is free.
  await page.click(`${sel} .cs-play-path`);
  eq((await readout(page, sel)).playingPath, true, 'playing');
  const seenFree = [];
  for (let k = 0; k < 60 && (await readout(page, sel)).playingPath; k++) {
    seenFree.push(!(await readout(page, sel)).collides);
    await page.waitForTimeout(100);
  }
  r = await readout(page, sel);
  eq([r.playingPath, r.q], [false, r.goal.q], 'the walk ends at the goal');
  assert(seenFree.length > 3 && seenFree.every(Boolean), `free all the way (${seenFree.length} samples)`);
  // Drag the goal on the chart to another cell: the path is searched again, equal to the native one.
  await page.$eval(`${sel} .cs-chart`, (c) => c.scrollIntoView({ block: 'center' }));
  const chart = await page.locator(`${sel} .cs-chart`).boundingBox();
  const [gx, gy] = await page.$eval(sel, (e) => e.chartToScreen(-90, 57));
  const [hx, hy] = await page.$eval(sel, (e) => e.chartToScreen(-160, 140));
  await page.mouse.move(chart.x + gx, chart.y + gy);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(chart.x + gx + ((hx - gx) * k) / 6, chart.y + gy + ((hy - gy) * k) / 6);
  await page.mouse.up();
  r = await readout(page, sel);
  close(r.goal.q[0], -160, 1.01, 'the goal moved in θ1');
  close(r.goal.q[1], 140, 1.01, 'the goal moved in θ2');
  assert(r.goal.free && r.path, 'the new goal is free and joined');
  native = nativeRaster(await page.$eval(sel, (e) => e.scene));
  eq(r.path?.moves, native.path_moves, 'after dragging the goal');
  // Keyboard: the dragged goal is what the arrows move; n cycles to q, then to the start.
  eq((await readout(page, sel)).chartPick, 'goal', 'the dragged end is picked');
  await page.focus(`${sel} .cs-chart`);
  await page.keyboard.press('n');
  eq((await readout(page, sel)).chartPick, 'q', 'n: q');
  await page.keyboard.press('n');
  eq((await readout(page, sel)).chartPick, 'start', 'n: the start');
  const s0 = (await readout(page, sel)).start.q;
  await page.keyboard.press('ArrowUp');
  r = await readout(page, sel);
  eq(r.start.q, [s0[0], s0[1] + 1], 'ArrowUp moves the start one cell');
  native = nativeRaster(await page.$eval(sel, (e) => e.scene));
  eq(r.path?.moves ?? null, native.path_moves, 'after keying the start');
  eq(problems, [], 'console problems');
  await page.close();
});

test('Exercise 3: predict the band, then slide the square there (or drag it): the reveal is computed live and equals the native raster', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const ex = '#exercise-3';
  await page.locator(ex).scrollIntoViewIfNeeded();
  await page.fill(`${ex} .cs-predict-guess`, '13.4');
  await page.click(`${ex} .cs-predict-check`);
  await page.waitForFunction((s) => document.querySelector(s).result, ex, { timeout: 5000 });
  const result = await page.$eval(ex, (e) => e.result);
  const r = await readout(page, '#morph-micro');
  const native = nativeRaster(await page.$eval('#morph-micro', (e) => e.scene));
  close(r.obstacles[0].centre[0], 0.95, 1e-9, 'the square slid to x = 0.95');
  close(r.obstacles[0].centre[1], 0, 1e-9, 'and y = 0');
  eq([r.occupied, r.fullRowBandsDeg, r.rowCounts], [native.occupied, native.full_row_bands_deg, native.row_counts], 'the raster equals the native one');
  eq(native.full_row_bands_deg, [[-6, 6]], 'one full band, θ1 from −6° to 6°');
  eq(result.value, 13, 'the raster band is 13° of columns');
  eq(result.correct, true, '13.4 is within a degree');
  close(r.link1Bands[0].widthDeg, 2 * Math.atan(0.1 / 0.85) * 180 / Math.PI, 1e-9, 'the exact width is 2 atan(0.1/0.85)');
  close(native.link1_bands[0].width_deg, r.link1Bands[0].widthDeg, 1e-12, 'the command prints the same exact band');
  const solution = await page.$eval(`${ex} [slot="solution"]`, (e) => ({ hidden: e.hidden, text: e.textContent.replace(/\s+/g, ' ').replace(/\u00a0/g, ' ') }));
  eq(solution.hidden, false, 'the solution is shown');
  for (const want of ['13.42°', `${native.occupied.toLocaleString('en-US')} of the`, 'θ1 = −6° to 6°']) {
    assert(solution.text.includes(want), `the solution says ${want}: ${solution.text}`);
  }
  // A reader who drags the square there instead is checked on release.
  await page.click('#morph-micro .cs-reset');
  await page.fill(`${ex} .cs-predict-guess`, '20');
  // The workspace sits above the exercise, out of view once the Morph has its torus panel: scroll to it first.
  await page.locator('#morph-micro .cs-ws').scrollIntoViewIfNeeded();
  const ws = await page.locator('#morph-micro .cs-ws').boundingBox();
  const [ax, ay] = await page.$eval('#morph-micro', (e) => e.worldToScreen(1.5, 0));
  const [bx, by] = await page.$eval('#morph-micro', (e) => e.worldToScreen(0.95, 0));
  await page.mouse.move(ws.x + ax, ws.y + ay);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(ws.x + ax + ((bx - ax) * k) / 10, ws.y + ay + ((by - ay) * k) / 10);
  await page.mouse.up();
  await page.waitForFunction((s) => document.querySelector(s).result?.guess === 20, ex, { timeout: 5000 });
  eq(await page.$eval(ex, (e) => [e.result.value, e.result.correct]), [13, false], 'the drag checked the new prediction: 20 is wrong');
  eq(problems, [], 'console problems');
  await page.close();
});

/** Eight 200-gons around the base on a 1,440² raster: over the 2 × 10⁶ column–edge tests a frame allows. */
const costly = (radius) => ({ arm: { lengths: [1, 1], link_radius: radius }, raster: { n1: 1440, n2: 1440 },
  obstacles: Array.from({ length: 8 }, (_, k) => ({ name: `o${k}`,
    polygon: Array.from({ length: 200 }, (_, j) => [0.9 * Math.cos(0.8 * k) + 0.1 * Math.cos(j * Math.PI / 100), 0.9 * Math.sin(0.8 * k) + 0.1 * Math.sin(j * Math.PI / 100)]) })) });

/** Sets `prop` (a property, or `.cs-thick` for the slider) and reads at once: the readout, the status line, the
 * slider's value and its label. */
const askMorph = (page, prop, value) => page.$eval('#morph-lab', (e, [prop, value]) => {
  if (prop === 'thickness') {
    const s = e.querySelector('.cs-thick');
    s.value = value;
    s.dispatchEvent(new Event('input', { bubbles: true }));
  } else e[prop] = value;
  const status = e.querySelector('.cs-job');
  return { r: e.readout, status: status && !status.hidden ? status.textContent : null,
    slider: e.querySelector('.cs-thick').value, label: e.querySelector('.cs-thick + output, output[for$="-thick"]')?.textContent ?? null };
}, [prop, value]);

test('a costly scene waits for a Worker: the figure keeps its scene and says so, then the raster equal to the command; Cancel keeps it; the slider waits too', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator('#morph-lab').scrollIntoViewIfNeeded();
  const lab = await readout(page, '#morph-lab');
  let now = await askMorph(page, 'scene', costly(0.02));
  eq([now.r.obstacles.length, now.r.n1, now.r.computing], [lab.obstacles.length, lab.n1, 'the C-obstacles on 1440 × 1440 cells (8 obstacles)'], 'at once: the lab stays, the new scene is asked for');
  assert(now.status?.startsWith('Computing the C-obstacles on 1440 × 1440 cells (8 obstacles) in the background'), `status: ${now.status}`);
  await page.locator('#morph-lab').screenshot({ path: `${shots}/morph-waiting.png` });
  let r = await page.$eval('#morph-lab', (e) => e.settled());
  eq([r.obstacles.length, r.n1, r.computing], [8, 1440, null], 'the new scene, from the Worker');
  eq(r.occupied, nativeRaster(await page.$eval('#morph-lab', (e) => e.scene)).occupied, 'its raster against the command');
  eq(await page.$eval('#morph-lab .cs-job', (b) => b.hidden), true, 'the status line goes');
  // The slider on a costly scene: it keeps what the reader asked for while the numbers are the state before.
  now = await askMorph(page, 'thickness', '0.05');
  eq([now.r.thickness, now.r.computing !== null, now.slider, now.label], [0.02, true, '0.05', '5.0 cm'], 'the slider waits');
  r = await page.$eval('#morph-lab', (e) => e.settled());
  const native = nativeRaster(await page.$eval('#morph-lab', (e) => e.scene));
  eq([r.thickness, r.occupied], [0.05, native.occupied], 'thickness 5 cm, against the command');
  // Cancel: the 5 cm scene stays, and nothing arrives after.
  now = await askMorph(page, 'scene', costly(0.08));
  eq(now.r.computing !== null, true, 'another asked for');
  await page.$eval('#morph-lab .cs-job-cancel', (b) => b.click());
  await page.waitForTimeout(300);
  r = await readout(page, '#morph-lab');
  eq([r.thickness, r.occupied, r.computing], [0.05, native.occupied, null], 'Cancel keeps the 5 cm scene');
  eq(await answersKey(page), true, 'the widget still answers a key');
  eq(problems, [], 'console problems');
  await page.close();
});

test('a Worker that fails: the error box says why, the state on screen stays, and the job is not started again after every readout', async ({ browser, url }) => {
  const { page } = await openPage(browser, url + 'index.html');
  await page.locator('#morph-lab').scrollIntoViewIfNeeded();
  const lab = await readout(page, '#morph-lab');
  // A Worker that starts, then reports an error (as one whose wasm ran out of memory would).
  await page.evaluate(() => {
    window.workersMade = 0;
    window.Worker = class {
      constructor() {
        window.workersMade++;
        setTimeout(() => { this.onmessage?.({ data: { started: true } }); this.onmessage?.({ data: { error: 'the worker ran out of memory' } }); }, 20);
      }
      postMessage() {}
      terminate() {}
    };
  });
  await askMorph(page, 'scene', costly(0.02));
  await page.waitForFunction(() => !document.querySelector('#morph-lab .cs-error').hidden);
  const after = await page.$eval('#morph-lab', (e) => ({ error: e.querySelector('.cs-error span').textContent, r: e.readout,
    status: e.querySelector('.cs-job')?.hidden ?? true }));
  assert(after.error.includes('the worker ran out of memory'), `the error box: ${after.error}`);
  eq([after.r.obstacles.length, after.r.computing, after.status], [lab.obstacles.length, null, true], 'the lab stays; nothing waits; no status line');
  eq(await answersKey(page), true, 'the widget still answers a key');
  await page.waitForTimeout(200);
  eq(await page.evaluate(() => window.workersMade), 1, 'one Worker, not one per readout');
  await page.close();
});

/** A key on the Morph's workspace canvas: true when the readout changed. */
const answersKey = (page) => page.$eval('#morph-lab', (el) => {
  const before = JSON.stringify(el.readout);
  el.querySelector('canvas').dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight', bubbles: true }));
  return JSON.stringify(el.readout) !== before;
});
