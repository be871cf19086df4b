// End-to-end tests of <disc-doorway> on the chapter page, cross-checked against the native `cspace doorway` command.
import { assert, close, cspace, eq, openPage, readout, shots } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });
const sel = '#doorway';

/** The widget's numbers against `cspace doorway --radius R [--crate-at X,Y]`. */
function sameAsNative(r, extra = [], msg = '') {
  const n = cspace('doorway', '--radius', String(r.radius), ...extra);
  eq([r.freeComponents, r.pathExists], [n.free_components, n.path_exists], `${msg} components and path`);
  close(r.freeArea, n.free_area, 1e-9, `${msg} free area`);
  close(r.crateCobstacleArea, n.crate_cobstacle_area, 1e-12, `${msg} crate C-obstacle area`);
  close(r.crateChordArea, n.crate_chord_area, 1e-12, `${msg} chord polygon area`);
  close(r.clearancePerSide, n.clearance_per_side, 1e-9, `${msg} clearance per side`);
  if (n.path_length == null) eq(r.pathLength, null, `${msg} no path length`);
  else close(r.pathLength, n.path_length, 1e-9, `${msg} path length`);
  return n;
}

/** Canvas pixels within a few units of each of the given colours (device pixels). */
async function countColours(page, colours) {
  return page.$eval(`${sel} canvas`, (c, cols) => {
    // Read a copy, so the widget's own context is never read back.
    const t = document.createElement('canvas');
    t.width = c.width;
    t.height = c.height;
    const tc = t.getContext('2d', { willReadFrequently: true });
    tc.drawImage(c, 0, 0);
    const d = tc.getImageData(0, 0, t.width, t.height).data;
    const counts = cols.map(() => 0);
    for (let k = 0; k < d.length; k += 4) {
      cols.forEach(([r, g, b], i) => {
        if (Math.abs(d[k] - r) <= 3 && Math.abs(d[k + 1] - g) <= 3 && Math.abs(d[k + 2] - b) <= 3) counts[i]++;
      });
    }
    return counts;
  }, colours);
}
const PURPLE = [0x7c, 0x3a, 0xed];
const TINT_START = [0x9f, 0xdc, 0xc3];
const TINT_GOAL = [0xd9, 0xc2, 0xf0];

test('the chapter numbers for the point and Rusty, as the native command prints them', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator(sel).scrollIntoViewIfNeeded();
  let r = await readout(page, sel);
  eq([r.disc, r.radius, r.freeComponents, r.pathExists], ['rusty', 0.11, 1, true], 'Rusty by default');
  close(r.crateCobstacleArea, 0.7240, 5e-5, 'Rusty crate C-obstacle 0.7240');
  close(r.clearancePerSide, 0.19, 1e-9, '0.19 m to spare each side');
  close(r.closingRadius, 0.30, 1e-6, 'closing radius');
  assert(r.crateChordArea < r.crateCobstacleArea, 'the chord polygon lies inside the closed form');
  sameAsNative(r, [], 'Rusty:');
  const text = await page.$eval(`${sel} .cs-readout`, (e) => e.textContent.replace(/\u00a0/g, ' '));
  for (const words of ['0.7240 m²', '0.190 m to spare', '1 component', 'Path from start to goal: yes']) {
    assert(text.includes(words), `readout text mentions "${words}": ${text}`);
  }
  eq(await page.$eval(`${sel} .cs-say`, (e) => e.getAttribute('aria-live')), 'polite', 'the widget has one polite live region');
  const [purple] = await countColours(page, [PURPLE]);
  assert(purple > 150, `the purple path is drawn (${purple} px)`);
  await page.locator(sel).screenshot({ path: `${shots}/doorway-rusty-0.11.png` });
  await page.check(`${sel} input[value="point"]`);
  r = await readout(page, sel);
  eq([r.disc, r.radius, r.freeComponents, r.pathExists], ['point', 0, 1, true], 'the point');
  close(r.freeArea, 19.60, 1e-9, 'point free area 19.60');
  sameAsNative(r, [], 'point:');
  eq(problems, [], 'console problems');
  await page.close();
});

test('the slider moved across 0.30 flips one component to two and removes the path', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator(sel).scrollIntoViewIfNeeded();
  const slider = page.locator(`${sel} .cs-radius`);
  await slider.fill('0.29');
  let r = await readout(page, sel);
  eq([r.disc, r.radius, r.freeComponents, r.pathExists], ['custom', 0.29, 1, true], 'r = 0.29 selects your disc');
  sameAsNative(r, [], 'r = 0.29:');
  const [purple] = await countColours(page, [PURPLE]);
  assert(purple > 150, `r = 0.29: purple path drawn (${purple} px)`);
  // Arrow keys on the focused slider: 0.005 m a step.
  await slider.focus();
  const seen = [];
  for (let k = 0; k < 4; k++) {
    await page.keyboard.press('ArrowRight');
    r = await readout(page, sel);
    seen.push([r.radius, r.freeComponents, r.pathExists]);
  }
  eq(seen, [[0.295, 1, true], [0.3, 2, false], [0.305, 2, false], [0.31, 2, false]], 'readouts across 0.30');
  eq([r.pathLength, r.path], [null, []], 'no path at 0.31');
  sameAsNative(r, [], 'r = 0.31:');
  const [after] = await countColours(page, [PURPLE]);
  eq(after, 0, 'r = 0.31: no purple on the map');
  const text = await page.$eval(`${sel} .cs-readout`, (e) => e.textContent.replace(/\u00a0/g, ' '));
  assert(text.includes('2 components') && text.includes('none. They lie in different components'), `text: ${text}`);
  // Two tints at 0.35, through the number box.
  await page.locator(`${sel} .cs-radius-n`).fill('0.35');
  await page.locator(`${sel} .cs-radius-n`).press('Enter');
  await page.locator(`${sel} .cs-radius-n`).blur();
  r = await readout(page, sel);
  eq([r.radius, r.freeComponents, r.pathExists], [0.35, 2, false], 'r = 0.35');
  assert(r.startComponent && r.goalComponent && r.startComponent !== r.goalComponent, 'start and goal apart');
  sameAsNative(r, [], 'r = 0.35:');
  const [a, b] = await countColours(page, [TINT_START, TINT_GOAL]);
  assert(a > 2000 && b > 2000, `both tints painted (${a}, ${b} px)`);
  eq(await page.$eval(`${sel} .cs-legend`, (e) => e.hidden), false, 'the tint legend shows');
  await page.locator(sel).screenshot({ path: `${shots}/doorway-0.35-two-components.png` });
  // Back below: one component, the path returns.
  await slider.fill('0.2');
  r = await readout(page, sel);
  eq([r.freeComponents, r.pathExists], [1, true], 'r = 0.2 again');
  eq(problems, [], 'console problems');
  await page.close();
});

test('dragging the crate changes the free area as the native command computes for that crate', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator(sel).scrollIntoViewIfNeeded();
  const before = await readout(page, sel);
  const box = await page.locator(`${sel} canvas`).boundingBox();
  const [cx, cy] = await page.$eval(sel, (e) => e.worldToScreen(...e.readout.crate));
  const [tx, ty] = await page.$eval(sel, (e) => e.worldToScreen(0.9, 2.7));
  await page.mouse.move(box.x + cx, box.y + cy);
  await page.mouse.down();
  const seen = new Set();
  for (let k = 1; k <= 12; k++) {
    await page.mouse.move(box.x + cx + ((tx - cx) * k) / 12, box.y + cy + ((ty - cy) * k) / 12);
    const r = await readout(page, sel);
    seen.add(r.freeArea);
    eq(r.dragging, 'crate', 'dragging the crate');
  }
  await page.locator(sel).screenshot({ path: `${shots}/doorway-crate-dragged.png` });
  await page.mouse.up();
  const r = await readout(page, sel);
  assert(Math.abs(r.crate[0] - 0.9) < 0.01 && Math.abs(r.crate[1] - 2.7) < 0.01, `crate at ${r.crate}`);
  assert(r.freeArea > before.freeArea + 0.05, `the crate on the wall frees area: ${before.freeArea} → ${r.freeArea}`);
  assert(seen.size >= 3, `the free area changed during the drag (${seen.size} values)`);
  const n = sameAsNative(r, ['--crate-at', `${r.crate[0]},${r.crate[1]}`], 'after the drag:');
  assert(n.free_area !== cspace('doorway', '--radius', '0.11').free_area, 'the native free area moved too');
  // Keyboard: pick the goal, focus the map, Shift+Left moves it 10 cm.
  await page.selectOption(`${sel} .cs-pick`, 'goal');
  await page.focus(`${sel} canvas`);
  await page.keyboard.press('Shift+ArrowLeft');
  const k = await readout(page, sel);
  close(k.goal[0], 2.9, 1e-12, 'goal x after Shift+Left');
  eq([k.goal[1], k.selected], [4, 'goal'], 'goal y and selection');
  close(k.freeArea, r.freeArea, 0, 'moving the goal leaves the free area');
  eq(problems, [], 'console problems');
  await page.close();
});

test('bad attributes show a clear error and keep the previous state; removal frees the handle', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const before = await readout(page, sel);
  const cases = [
    ['radius', '0.7', 'from 0 to 0.5'],
    ['radius', 'wide', 'from 0 to 0.5'],
    ['disc', 'huge', 'use point'],
  ];
  for (const [attr, value, words] of cases) {
    const msg = await page.$eval(sel, (e, [a, v]) => new Promise((resolve) => {
      e.addEventListener('error', (ev) => resolve(ev.detail.message), { once: true });
      e.setAttribute(a, v);
      setTimeout(() => resolve(null), 2000);
    }), [attr, value]);
    assert(msg && msg.includes(words), `${attr}=${value}: message ${JSON.stringify(msg)} should mention "${words}"`);
    const shown = await page.$eval(`${sel} .cs-error`, (e) => [e.hidden, e.textContent]);
    assert(!shown[0] && shown[1] === msg, `${attr}: the error box shows the message`);
    const now = await readout(page, sel);
    eq([now.disc, now.radius, now.freeArea], [before.disc, before.radius, before.freeArea], `${attr}=${value}: state kept`);
  }
  await page.$eval(sel, (e) => e.setAttribute('radius', '0.25'));
  let r = await readout(page, sel);
  eq([r.disc, r.radius, r.freeComponents, r.pathExists], ['custom', 0.25, 1, true], 'radius="0.25" selects your disc');
  eq(await page.$eval(`${sel} .cs-error`, (e) => e.hidden), true, 'a good value clears the error');
  await page.$eval(sel, (e) => e.setAttribute('disc', 'point'));
  r = await readout(page, sel);
  eq([r.disc, r.radius, r.customRadius], ['point', 0, 0.25], 'disc="point"');
  const freed = await page.evaluate(async () => {
    const host = document.querySelector('main');
    for (let k = 0; k < 10; k++) {
      const el = document.createElement('disc-doorway');
      el.setAttribute('radius', String(0.05 * k));
      host.append(el);
      await el.ready;
      if (el.readout.radius !== 0.05 * k) return `radius ${el.readout.radius}`;
      el.remove();
      if (el._handle !== null) return 'handle kept';
    }
    return 'ok';
  });
  eq(freed, 'ok', 'mount and free ten doorways');
  const unexpected = problems.filter((p) => !p.includes('error'));
  eq(unexpected, [], 'no console problems beyond the reported ones');
  await page.close();
});
