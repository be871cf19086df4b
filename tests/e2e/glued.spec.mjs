// End-to-end tests of the Morph's glued torus panel (issue 17): the raster on a torus in 3-D, WebGL2 in Chromium
// and the canvas-2D fallback where a browser has no WebGL2.
import { assert, eq, nativeRaster, openPage, readout, shots } from './common.mjs';
import { torusPicture } from './torus-picture.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });
const sel = '#morph-lab';

const picture = (page) => page.$eval(sel, torusPicture);

/** A cell centre (degrees) that faces the viewer, in page pixels on the torus canvas. */
async function surfacePoint(page, d1, d2) {
  const box = await page.locator(`${sel} .cs-torus`).boundingBox();
  const [x, y] = await page.$eval(sel, (e, [a, b]) => e.torusToScreen(a, b), [d1, d2]);
  return [box.x + x, box.y + y];
}

async function rollTo(page, stage) {
  await page.click(`${sel} .cs-roll`);
  await page.waitForFunction(([s, want]) => document.querySelector(s).readout.torus.stage === want, [sel, stage], { timeout: 5000 });
}

test('the glued torus in WebGL2: the raster in its colours, changed by a block drag, turned by a drag and the keys, hover ghosts the cell', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator(`${sel} .cs-torus`).scrollIntoViewIfNeeded();
  let r = await readout(page, sel);
  eq([r.torus.shown, r.torus.renderer, r.torus.stage, r.torus.triangles], [true, 'webgl2', 'torus', 3600], 'the lab shows the torus');
  const first = await picture(page);
  assert(first.amber > 2000, `the C-obstacle's amber is on the surface: ${first.amber} px`);
  await page.locator(`${sel} .cs-torus-fig`).screenshot({ path: `${shots}/torus-front.png` });

  // A drag of the block changes the texture and the torus agrees with the native raster.
  const ws = await page.locator(`${sel} .cs-ws`).boundingBox();
  const [bx, by] = await page.$eval(sel, (e) => e.worldToScreen(0.75, 0.35));
  await page.mouse.move(ws.x + bx, ws.y + by);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(ws.x + bx + 8 * k, ws.y + by - 9 * k);
  await page.mouse.up();
  const dragged = await picture(page);
  r = await readout(page, sel);
  const native = nativeRaster(await page.$eval(sel, (e) => e.scene));
  eq([r.occupied, r.freeComponents], [native.occupied, native.free_components], 'the raster on the torus is the native one');
  assert(dragged.hash !== first.hash && dragged.amber !== first.amber, `the drag changed the surface (${first.amber} → ${dragged.amber} amber px)`);

  // Hover on the surface ghosts the arm at the hovered cell.
  const [hx, hy] = await surfacePoint(page, 20, 30);
  await page.mouse.move(hx, hy);
  r = await readout(page, sel);
  eq(r.hover?.q, [20, 30], 'the ghost is at the cell under the pointer');

  // A drag on the surface turns it; the keys turn it too.
  await page.mouse.down();
  await page.mouse.move(hx + 60, hy, { steps: 6 });
  await page.mouse.up();
  r = await readout(page, sel);
  eq(r.torus.yawDeg, -25 + 30, 'a 60 px drag turns the torus 30°');
  const turned = await picture(page);
  assert(turned.hash !== dragged.hash, 'turning changed the picture');
  await page.locator(`${sel} .cs-torus-fig`).screenshot({ path: `${shots}/torus-turned.png` });
  await page.focus(`${sel} .cs-torus`);
  for (let k = 0; k < 4; k++) await page.keyboard.press('ArrowDown');
  r = await readout(page, sel);
  eq(r.torus.pitchDeg, -10, 'four ArrowDown tilt it 40° down');
  await page.locator(`${sel} .cs-torus-fig`).screenshot({ path: `${shots}/torus-below.png` });

  // The turn travels in the lab's permalink: a reload shows the torus as it was left; Reset turns it back.
  await page.waitForFunction(() => decodeURIComponent(location.hash).includes('"view":{"yaw":5,"pitch":-10,"roll":2}'));
  await page.reload();
  await page.waitForFunction((s) => document.querySelector(s).readout, sel);
  r = await readout(page, sel);
  eq([r.torus.yawDeg, r.torus.pitchDeg], [5, -10], 'the permalink brought the turn back');
  await page.click(`${sel} .cs-reset`);
  r = await readout(page, sel);
  eq([r.torus.yawDeg, r.torus.pitchDeg], [-25, 30], 'Reset: the camera as the page opens');
  await page.waitForTimeout(400);
  assert(!(await page.evaluate(() => location.hash)).includes('morph-lab='), 'Reset took the lab out of the address');
  eq(problems.filter((p) => !p.includes('favicon')), [], 'console problems');
  await page.close();
});

test('Roll unrolls the torus to the square and rolls it back, through the cylinder; reduced motion jumps', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator(`${sel} .cs-torus`).scrollIntoViewIfNeeded();
  const torus = await picture(page);
  await page.click(`${sel} .cs-roll`);
  await page.waitForFunction((s) => document.querySelector(s).readout.torus.roll < 1.3, sel);
  await page.locator(`${sel} .cs-torus-fig`).screenshot({ path: `${shots}/torus-rolling.png` });
  await page.waitForFunction((s) => document.querySelector(s).readout.torus.stage === 'square', sel, { timeout: 5000 });
  let r = await readout(page, sel);
  eq([r.torus.roll, r.torus.rolling], [0, false], 'the roll stops at the square');
  const square = await picture(page);
  assert(square.hash !== torus.hash && square.amber > 2000, `the square shows the raster too (${square.amber} amber px)`);
  await page.locator(`${sel} .cs-torus-fig`).screenshot({ path: `${shots}/torus-square.png` });
  await page.$eval(`${sel} .cs-glue`, (g) => { g.value = '1'; g.dispatchEvent(new Event('input')); });
  eq((await readout(page, sel)).torus.stage, 'cylinder', 'Glue at 1 is the cylinder');
  await rollTo(page, 'torus');
  eq(problems, [], 'console problems');
  await page.close();

  const ctx = await browser.newContext({ viewport: { width: 1100, height: 900 }, reducedMotion: 'reduce' });
  const still = await ctx.newPage();
  await still.goto(url + 'index.html');
  await still.waitForFunction((s) => document.querySelector(s)?.readout, sel);
  await still.click(`${sel} .cs-roll`);
  r = await readout(still, sel);
  eq([r.torus.stage, r.torus.rolling], ['square', false], 'under reduced motion Roll jumps to the square');
  await ctx.close();
});

test('without WebGL2 the canvas paints the surface itself (the fallback Firefox sees), and hover still ghosts the cell', async ({ browser, url }) => {
  const ctx = await browser.newContext({ viewport: { width: 1100, height: 900 } });
  await ctx.addInitScript(() => {
    for (const C of [HTMLCanvasElement, OffscreenCanvas]) {
      const get = C.prototype.getContext;
      C.prototype.getContext = function (type, ...rest) {
        return type === 'webgl2' ? null : get.call(this, type, ...rest);
      };
    }
  });
  const page = await ctx.newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  await page.goto(url + 'index.html');
  await page.waitForFunction((s) => document.querySelector(s)?.readout, sel);
  await page.locator(`${sel} .cs-torus`).scrollIntoViewIfNeeded();
  let r = await readout(page, sel);
  eq(r.torus.renderer, 'canvas2d', 'no WebGL2: the 2-D fallback');
  const p = await picture(page);
  assert(p.amber > 2000, `the fallback paints the C-obstacle's amber: ${p.amber} px`);
  const [hx, hy] = await surfacePoint(page, -30, 10);
  await page.mouse.move(hx, hy);
  r = await readout(page, sel);
  eq(r.hover?.q, [-30, 10], 'hover ghosts the cell in the fallback too');
  await page.locator(`${sel} .cs-torus-fig`).screenshot({ path: `${shots}/torus-fallback.png` });
  eq(problems, [], 'page errors');
  await ctx.close();
});

test('the buried preset: the cells an edge-crossing test calls free are counted as `cspace raster --edge-test on` counts them, and inked on the chart', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const b = '#morph-buried';
  await page.locator(b).scrollIntoViewIfNeeded();
  let r = await readout(page, b);
  const scene = await page.$eval(b, (e) => e.scene);
  const native = nativeRaster(scene, ['--edge-test', 'on']);
  eq([r.occupied, r.edgeTestMisses], [native.occupied, native.edge_test_misses], 'widget = command');
  assert(r.edgeTestMisses > 1000, `the edge test misses ${r.edgeTestMisses} cells`);
  const text = await page.$eval(`${b} .cs-readout`, (e) => e.textContent.replace(/\u00a0/g, ' '));
  assert(text.includes(`it calls ${r.edgeTestMisses.toLocaleString('en-US')} cells of the C-obstacle free`), `the sentence: ${text}`);
  // The chart shows them in ink: at the pin's band (θ1 = 0°, θ2 = 90°) the chart's pixel is the palette's ink.
  const [x, y] = await page.$eval(b, (e) => e.chartToScreen(0, 90));
  const ink = await page.$eval(b, (el, [px, py]) => {
    const c = el.querySelector('.cs-chart');
    const t = document.createElement('canvas');
    [t.width, t.height] = [c.width, c.height];
    const g = t.getContext('2d');
    g.drawImage(c, 0, 0);
    const d = devicePixelRatio;
    const probe = document.createElement('canvas').getContext('2d');
    probe.fillStyle = getComputedStyle(el).getPropertyValue('--cs-ink').trim();
    probe.fillRect(0, 0, 1, 1);
    return [[...g.getImageData(Math.round(px * d), Math.round(py * d), 1, 1).data.slice(0, 3)], [...probe.getImageData(0, 0, 1, 1).data.slice(0, 3)]];
  }, [x, y]);
  eq(ink[0], ink[1], 'a missed cell is inked on the chart');
  // A thin link swallows nothing: the ink and the count go.
  await page.locator(`${b} .cs-thick`).fill('0.04');
  r = await readout(page, b);
  eq(r.edgeTestMisses, 0, 'at a 4 cm link radius the edge test misses nothing');
  eq(problems, [], 'console problems');
  await page.close();
});

test('during a drag, a torus scrolled out of view is not drawn by WebGL2 every frame; it is drawn when the drag ends (a long frame on a phone)', async ({ browser, url }) => {
  const page = await browser.newPage({ viewport: { width: 360, height: 560 }, deviceScaleFactor: 2 });
  await page.goto(url + 'index.html');
  await page.waitForFunction(() => document.getElementById('morph-micro')?.readout);
  const drawn = await page.$eval('#morph-micro', async (el) => {
    if (!el.gl) return null;
    const ws = el.querySelector('.cs-ws');
    ws.scrollIntoView({ block: 'start' });
    await new Promise((r) => setTimeout(r, 300));
    let draws = 0;
    const draw = el.gl.draw.bind(el.gl);
    el.gl.draw = (...a) => { draws++; return draw(...a); };
    const frame = () => new Promise((r) => requestAnimationFrame(() => r()));
    const b = ws.getBoundingClientRect();
    const [x, y] = el.worldToScreen(...el.readout.obstacles[0].centre);
    ws.dispatchEvent(new PointerEvent('pointerdown', { clientX: b.left + x, clientY: b.top + y, bubbles: true, pointerId: 1 }));
    for (let k = 1; k <= 10; k++) {
      document.dispatchEvent(new PointerEvent('pointermove', { clientX: b.left + x - 2 * k, clientY: b.top + y, bubbles: true, pointerId: 1 }));
      await frame();
    }
    const during = draws;
    const away = el.querySelector('.cs-torus').getBoundingClientRect().top > innerHeight;
    document.dispatchEvent(new PointerEvent('pointerup', { bubbles: true, pointerId: 1 }));
    await frame();
    await frame();
    return { away, during, after: draws - during };
  });
  if (drawn === null) return console.log('    (no WebGL2 in this browser: nothing to check)');
  eq(drawn.away, true, 'the torus is below the screen while the block is dragged');
  eq(drawn.during, 0, 'no WebGL2 draw of the torus during the drag');
  assert(drawn.after >= 1, `drawn once the drag ends: ${drawn.after}`);
  await page.close();
});
