// Every reader (issue 12): phones and touch, screen readers, Reset, dark and forced colours, in Chromium. The
// WebDriver runner (tests/webdriver/) repeats the reader essentials in Firefox and WebKit.
import { assert, close, cspace, eq, nativeRaster, openPage, readout, shots } from './common.mjs';
import { WIDGET_SELECTOR } from '../../web/interface.js';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });
const PHONE = { width: 360, height: 740 };

/** A phone page: touch, 360 × 740, every widget ready. */
async function phone(browser, url) {
  const page = await browser.newPage({ viewport: PHONE, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  const problems = [];
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console.error: ${m.text()}`); });
  await page.goto(url + 'index.html');
  await page.waitForFunction((sel) => [...document.querySelectorAll(sel)].every((e) => e.readout), WIDGET_SELECTOR);
  const cdp = await page.context().newCDPSession(page);
  return { page, problems, cdp };
}

/** One finger from a to b (viewport CSS pixels) in `steps` moves, through CDP touch events. */
async function swipe(cdp, a, b, steps = 12) {
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: a[0], y: a[1] }] });
  for (let i = 1; i <= steps; i++) {
    const t = i / steps;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: a[0] + (b[0] - a[0]) * t, y: a[1] + (b[1] - a[1]) * t }] });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

/** Puts canvas `sel` in the middle of the viewport; returns its box. */
async function centre(page, sel) {
  await page.$eval(sel, (c) => c.scrollIntoView({ block: 'center' }));
  await page.waitForTimeout(50);
  return page.locator(sel).boundingBox();
}

/** A point of canvas `canvasSel` where `hit` finds nothing (searching a coarse grid), in viewport pixels. */
async function emptySpot(page, widget, k, canvasSel) {
  const box = await page.locator(canvasSel).boundingBox();
  const spot = await page.$eval(widget, (e, [k, w, hgt]) => {
    for (let y = hgt * 0.2; y < hgt * 0.8; y += 12) for (let x = w * 0.1; x < w * 0.9; x += 12) if (!e._handle.hit(k, x, y)) return [x, y];
    return null;
  }, [k, box.width, box.height]);
  assert(spot, `${canvasSel} has an empty spot`);
  return [box.x + spot[0], box.y + spot[1]];
}

const CASES = [
  { widget: '#morph-lab', canvas: '#morph-lab .cs-ws', k: 0, handle: (e) => e.worldToScreen(0.75, 0.35) },
  { widget: '#doorway', canvas: '#doorway .cs-room', k: 0, handle: (e) => e.worldToScreen(2, 3.75) },
  { widget: '#lens', canvas: '#lens .cs-ws', k: 0, handle: (e) => e.worldToScreen(0, Math.SQRT2) },
  { widget: '#studio', canvas: '#studio .cs-studio-plane', k: 0, handle: (e) => e.worldToScreen(2, 2) },
];

test('phone: a swipe that starts off the handles scrolls the page and changes nothing, on every widget', async ({ browser, url }) => {
  const { page, problems, cdp } = await phone(browser, url);
  for (const c of CASES) {
    await centre(page, c.canvas);
    const before = await readout(page, c.widget);
    const [x, y] = await emptySpot(page, c.widget, c.k, c.canvas);
    const y0 = await page.evaluate(() => scrollY);
    await swipe(cdp, [x, y + 150], [x, y - 150]);
    await page.waitForTimeout(150);
    const scrolled = (await page.evaluate(() => scrollY)) - y0;
    console.log(`    ${c.widget}: swipe off the handles scrolled ${scrolled} px`);
    assert(scrolled >= 200, `${c.widget}: the swipe scrolled ${scrolled} px`);
    const after = await readout(page, c.widget);
    eq(JSON.stringify({ ...after, hover: null }), JSON.stringify({ ...before, hover: null }), `${c.widget}: the readout is unchanged`);
  }
  eq(problems, [], 'console problems');
  await page.close();
});

test('phone: a drag that starts on a handle moves it and does not scroll; the result is what the native command computes', async ({ browser, url }) => {
  const { page, problems, cdp } = await phone(browser, url);
  for (const c of CASES) {
    const box = await centre(page, c.canvas);
    const [hx, hy] = await page.$eval(c.widget, c.handle);
    // Measured as the canvas's own movement on screen (scroll anchoring may shift scrollY when a widget above
    // changes height; the canvas stays put then).
    const top = () => page.$eval(c.canvas, (e) => e.getBoundingClientRect().top);
    const y0 = await top();
    await swipe(cdp, [box.x + hx, box.y + hy], [box.x + hx + 30, box.y + hy - 40]);
    await page.waitForTimeout(100);
    const scrolled = y0 - (await top());
    console.log(`    ${c.widget}: drag on the handle scrolled ${scrolled} px`);
    assert(Math.abs(scrolled) < 1, `${c.widget}: a handle drag does not scroll (${scrolled} px)`);
    eq(await page.$eval(c.widget, (e) => e._drag ?? null), null, `${c.widget}: nothing stays stuck to the finger`);
  }
  const lab = await readout(page, '#morph-lab');
  const n = nativeRaster(await page.$eval('#morph-lab', (e) => e.scene));
  eq([lab.occupied, lab.freeComponents, lab.rowCounts], [n.occupied, n.free_components, n.row_counts], 'the lab after the touch drag, against the native raster');
  assert(Math.hypot(lab.obstacles[0].centre[0] - 0.75, lab.obstacles[0].centre[1] - 0.35) > 0.05, 'the block moved');
  const d = await readout(page, '#doorway');
  const nd = cspace('doorway', '--radius', String(d.radius), '--crate-at', d.crate.join(','));
  close(d.freeArea, nd.free_area, 1e-9, 'the doorway after moving the crate, against the native command');
  assert(Math.hypot(d.crate[0] - 2, d.crate[1] - 3.75) > 0.05, 'the crate moved');
  const l = await readout(page, '#lens');
  // The command takes q in degrees as the readout prints them; back in radians they can differ from the widget's q in
  // the last bit, so σ agrees to 1e−12, not bit for bit.
  const sigma = cspace('jacobian', '--lengths', '1,1', '--q-deg', l.q.join(',')).sigma;
  close(l.sigma1, sigma[0], 1e-12, 'the Lens after the tip drag, against the native command: σ1');
  close(l.sigma2, sigma[1], 1e-12, 'the Lens after the tip drag, against the native command: σ2');
  const s = await readout(page, '#studio');
  assert(Math.hypot(s.obstacle[1][0] - 2, s.obstacle[1][1] - 2) > 0.05, 'the obstacle vertex o2 moved');
  const ns = cspace('star', '--robot', JSON.stringify(s.robot), '--obstacle', JSON.stringify(s.obstacle), '--theta-deg', String(s.theta));
  eq([s.vertexCount, s.area], [ns.vertex_count, ns.area], 'the studio after moving o2, against the native star');
  await page.screenshot({ path: `${shots}/phone-after-drags.png` });
  eq(problems, [], 'console problems');
  await page.close();
});

test('phone: what a drag leaves off screen waits, and is brought up to date when it comes into view or the drag ends', async ({ browser, url }) => {
  const { page, problems, cdp } = await phone(browser, url);
  const T = '#t3';
  const box = await centre(page, `${T} .cs-ws`);
  // A digest of every pixel of a canvas, and what the widget shows: the slice charts (below, off screen on a
  // phone), the stack (half in view), the sentences and the readout itself.
  const look = () => page.$eval(T, (e) => {
    const digest = (c) => {
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let hsh = 0;
      for (let i = 0; i < d.length; i += 7) hsh = (hsh * 31 + d[i]) | 0;
      return hsh;
    };
    const away = (el) => el.getBoundingClientRect().top >= innerHeight;
    return { ws: digest(e.querySelector('.cs-ws')), charts: digest(e.querySelector('.cs-slice-charts')), stack: digest(e.querySelector('.cs-stack')), text: e.querySelector('.cs-readout').textContent, occupied: e.readout.occupied, away: [away(e.querySelector('.cs-slice-charts')), away(e.querySelector('.cs-readout')), away(e.querySelector('.cs-legend'))] };
  });
  const before = await look();
  eq(before.away, [true, true, true], 'on a phone the slice charts, the sentences and the legend are below the viewport while the workspace is in the middle');
  const [hx, hy] = await page.$eval(T, (e) => e.worldToScreen(...e.readout.obstacles[0].centre));
  const at = (k) => ({ x: box.x + hx - 6 * k, y: box.y + hy + 4 * k });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [at(0)] });
  const grabbed = await look(); // the grab itself paints everything once (the block is ringed, the legend says so)
  for (let k = 1; k <= 6; k++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [at(k)] });
  const held = await look();
  assert(held.occupied !== grabbed.occupied, `the readout follows the finger (${grabbed.occupied} → ${held.occupied} occupied cells)`);
  assert(held.stack !== grabbed.stack, 'the stack, half in view, is repainted at every step');
  eq([held.charts, held.text], [grabbed.charts, grabbed.text], 'the charts and the sentences off screen wait');
  // Brought into view mid-drag (a scroll by other means than the finger): painted and written at once.
  await page.$eval(`${T} .cs-slice-charts`, (c) => c.scrollIntoView({ block: 'start' }));
  await page.waitForFunction(() => document.querySelector('#t3')._drag?.stale.has(1) === false);
  const seen = await look();
  assert(seen.charts !== grabbed.charts, 'the charts are painted when they come into view');
  eq(await page.$eval(T, (e) => { e.repaint(); return null; }), null, 'repaint');
  eq((await look()).charts, seen.charts, 'and show the scene as it is (a fresh paint changes nothing)');
  // The workspace has gone off the top. Even with nothing left waiting (as when every waiting part has been
  // brought up to date), a scroll that brings it back makes it follow the finger again.
  eq(await page.$eval(T, (e) => { e._drag.stale.clear(); return e._away.has(0); }), true, 'the workspace is off screen');
  await page.$eval(`${T} .cs-ws`, (c) => c.scrollIntoView({ block: 'center' }));
  await page.waitForFunction(() => !document.querySelector('#t3')._away.has(0));
  const back = await look();
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [at(8)] });
  const moved = await look();
  assert(moved.occupied !== back.occupied && moved.ws !== back.ws, 'the workspace, back in view, is repainted at the next step');
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  const after = await look();
  // The readout's sentences, as the widget shows them (a line an exercise on the page asks about is concealed).
  const words = await page.$eval(T, (e) => e.constructor.sentences(e.readout).map(([text, , , states]) => {
    const p = document.createElement('p');
    p.textContent = text;
    if (states) p.dataset.states = states;
    return e.concealed(p).textContent;
  }).join(''));
  eq(after.text, words, 'the drag ended: the sentences are the readout\'s');
  assert(after.text.includes(after.occupied.toLocaleString('en-US')), `they give its count (${after.occupied})`);
  eq(await page.$eval(T, (e) => e._drag ?? null), null, 'nothing stays stuck to the finger');
  eq(problems, [], 'console problems');
  await page.close();
});

test('phone: a tap on a chart sets the configuration; a second finger or a touchcancel ends a drag cleanly', async ({ browser, url }) => {
  const { page, problems, cdp } = await phone(browser, url);
  const box = await centre(page, '#morph-lab .cs-chart');
  const [tx, ty] = await page.$eval('#morph-lab', (e) => e.chartToScreen(-120, -30));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: box.x + tx, y: box.y + ty }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForTimeout(50);
  eq((await readout(page, '#morph-lab')).q, [-120, -30], 'the tap set q');
  // Drag the block with one finger, then put a second one down: the drag ends where it was.
  const ws = await centre(page, '#morph-lab .cs-ws');
  const [bx, by] = await page.$eval('#morph-lab', (e) => e.worldToScreen(0.75, 0.35));
  const p = { x: ws.x + bx, y: ws.y + by };
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [p] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: p.x + 20, y: p.y }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: p.x + 20, y: p.y }, { x: p.x - 60, y: p.y + 60 }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: p.x + 80, y: p.y }, { x: p.x - 90, y: p.y + 90 }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForTimeout(50);
  eq(await page.$eval('#morph-lab', (e) => e._drag ?? null), null, 'a second finger ends the drag');
  let r = await readout(page, '#morph-lab');
  const moved = r.obstacles[0].centre;
  const [mx] = await page.$eval('#morph-lab', (e, c) => e.worldToScreen(c[0], c[1]), moved);
  assert(Math.abs(mx - (bx + 20)) < 3, `the block stopped where the first finger was when the second came (${mx} vs ${bx + 20})`);
  eq(r.occupied, nativeRaster(await page.$eval('#morph-lab', (e) => e.scene)).occupied, 'consistent with the native raster');
  // A cancelled touch releases too.
  const [cx, cy] = await page.$eval('#morph-lab', (e, c) => e.worldToScreen(c[0], c[1]), moved);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: ws.x + cx, y: ws.y + cy }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: ws.x + cx + 15, y: ws.y + cy }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchCancel', touchPoints: [] });
  await page.waitForTimeout(50);
  eq(await page.$eval('#morph-lab', (e) => e._drag ?? null), null, 'touchcancel ends the drag');
  r = await readout(page, '#morph-lab');
  eq(r.occupied, nativeRaster(await page.$eval('#morph-lab', (e) => e.scene)).occupied, 'after touchcancel, consistent with the native raster');
  eq(problems, [], 'console problems');
  await page.close();
});

test('screen readers: canvases are named applications, angles are sliders in words, and a 30-step drag is announced at most twice', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const chart = page.getByRole('application', { name: /^Torus chart: C-obstacle in 3\spieces covering 33\.5/ });
  eq(await chart.count(), 1, 'the lab chart is an application named by what it shows');
  const slider = page.locator('#morph-lab .cs-angle').first();
  eq(await slider.getAttribute('aria-valuetext'), 'θ1 90°, free', 'θ1 in words');
  eq(await page.getByRole('slider', { name: 'θ1' }).count() >= 2, true, 'θ sliders on the Morphs and the Lens');
  const snap = await page.locator('#morph-lab').ariaSnapshot();
  assert(/application "Workspace: arm at \(90°, 57°\), free/.test(snap.replace(/\u00a0/g, ' ')), `aria snapshot names the workspace: ${snap.slice(0, 400)}`);
  // Opening the page is not news: after the first readouts settle, every live region is still silent.
  await page.waitForTimeout(800);
  eq(await page.$$eval('.cs-say', (xs) => xs.map((x) => x.textContent).filter(Boolean)), [], 'nothing is announced as the page opens');
  // Count what the live region says during and after a 30-step drag of the block.
  await page.$eval('#morph-lab', (e) => {
    window.__said = [];
    new MutationObserver(() => window.__said.push(e.querySelector('.cs-say').textContent)).observe(e.querySelector('.cs-say'), { childList: true, characterData: true, subtree: true });
  });
  await page.locator('#morph-lab').scrollIntoViewIfNeeded();
  const box = await page.locator('#morph-lab .cs-ws').boundingBox();
  const [bx, by] = await page.$eval('#morph-lab', (e) => e.worldToScreen(0.75, 0.35));
  await page.mouse.move(box.x + bx, box.y + by);
  await page.mouse.down();
  for (let k = 1; k <= 30; k++) await page.mouse.move(box.x + bx + 4 * k, box.y + by + 3 * k);
  await page.mouse.up();
  await page.waitForTimeout(900);
  const said = await page.evaluate(() => window.__said);
  console.log(`    live announcements over a 30-step drag: ${said.length}: ${JSON.stringify(said)}`);
  assert(said.length >= 1 && said.length <= 2, `one or two announcements, not a flood (${said.length})`);
  assert(said.at(-1).length > 0 && !said.at(-1).includes('Cursor'), 'it says what changed, not the hover');
  // Hovering says nothing.
  await page.evaluate(() => (window.__said = []));
  for (let k = 0; k < 10; k++) await page.mouse.move(box.x + 20 + 10 * k, box.y + 30);
  await page.waitForTimeout(700);
  eq(await page.evaluate(() => window.__said.length), 0, 'hovering is not announced');
  eq(await page.$eval('#morph-lab .cs-readout', (e) => e.getAttribute('aria-live')), null, 'the readout itself is not a live region');
  eq(problems, [], 'console problems');
  await page.close();
});

test('Reset puts every widget back as written, and takes the lab out of the page address', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  for (const id of ['morph-top', 'doorway', 'morph-micro', 'studio', 'studio-f7', 'lens', 'morph-lab']) {
    const fresh = await page.$eval(`#${id}`, (e) => JSON.stringify(e.linkState()));
    await page.$eval(`#${id}`, (e) => {
      const change = { 'morph-top': { q: [10, 20] }, doorway: { radius: 0.4, crate: [1, 4] }, 'morph-micro': { q: [0, 0] }, studio: { theta: 77 }, 'studio-f7': { at: 'qb' }, lens: { theta1: -30, transpose: true }, 'morph-lab': { centres: { clamp: [-1.3, 0.9] } } }[e.id];
      e.act(() => e.applyLinkState(change));
    });
    assert((await page.$eval(`#${id}`, (e) => JSON.stringify(e.linkState()))) !== fresh, `#${id} changed`);
    await page.click(`#${id} .cs-reset`);
    eq(await page.$eval(`#${id}`, (e) => JSON.stringify(e.linkState())), fresh, `#${id}: Reset restores the written state`);
  }
  // The lab keeps a permalink: move the clamp, reload (restored), Reset, reload (as written).
  await page.$eval('#morph-lab', (e) => e.act(() => e.applyLinkState({ centres: { clamp: [-1.3, 0.9] } })));
  await page.waitForFunction(() => location.hash.includes('morph-lab='));
  await page.reload();
  await page.waitForFunction(() => document.querySelector('#morph-lab').readout);
  eq((await readout(page, '#morph-lab')).freeComponents, 1, 'the permalink restored the moved clamp');
  await page.click('#morph-lab .cs-reset');
  eq((await readout(page, '#morph-lab')).freeComponents, 2, 'Reset: the clamp is back');
  await page.waitForTimeout(400);
  assert(!(await page.evaluate(() => location.hash)).includes('morph-lab='), 'Reset took the lab out of the address');
  await page.reload();
  await page.waitForFunction(() => document.querySelector('#morph-lab').readout);
  eq((await readout(page, '#morph-lab')).freeComponents, 2, 'after a reload, as written');
  // A reload may abort the favicon request in flight; that is the browser, not the page.
  eq(problems.filter((p) => !p.includes('favicon')), [], 'console problems');
  await page.close();
});

/** The canvas pixel at (x, y) CSS px of every canvas on the page, as [r, g, b]. */
const corners = (page) => page.$$eval('.cs-canvas', (cs) => cs.map((c) => {
  const t = document.createElement('canvas');
  [t.width, t.height] = [c.width, c.height];
  const x = t.getContext('2d', { willReadFrequently: true });
  x.drawImage(c, 0, 0);
  return [...x.getImageData(3, 3, 1, 1).data.slice(0, 3)];
}));
const lum = ([r, g, b]) => (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255;

test('dark mode: every canvas, the page and the controls follow the dark palette; forced colours keep every cue', async ({ browser, url }) => {
  const page = await browser.newPage({ viewport: { width: 1100, height: 900 }, colorScheme: 'dark' });
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  await page.goto(url + 'index.html');
  await page.waitForFunction((sel) => [...document.querySelectorAll(sel)].every((e) => e.readout), WIDGET_SELECTOR);
  const dark = await corners(page);
  assert(dark.length >= 11 && dark.every((c) => lum(c) < 0.15), `every canvas background is dark: ${JSON.stringify(dark)}`);
  const body = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  eq(body, 'rgb(11, 17, 32)', 'the page follows');
  for (const id of ['morph-lab', 'doorway', 'studio', 'lens']) await page.locator(`#${id}`).screenshot({ path: `${shots}/dark-${id}.png` });
  // A page can force a scheme on one widget: data-cs-theme="light" inside the dark page.
  await page.$eval('#morph-micro', (e) => e.setAttribute('data-cs-theme', 'light'));
  await page.waitForTimeout(100);
  const micro = await page.$eval('#morph-micro .cs-ws', (c) => {
    const t = document.createElement('canvas');
    [t.width, t.height] = [c.width, c.height];
    const x = t.getContext('2d');
    x.drawImage(c, 0, 0);
    return [...x.getImageData(3, 3, 1, 1).data.slice(0, 3)];
  });
  assert(lum(micro) > 0.9, `data-cs-theme="light" repaints that widget light: ${micro}`);
  await page.emulateMedia({ colorScheme: 'light', forcedColors: 'active' });
  await page.waitForTimeout(100);
  const cues = await page.evaluate(() => {
    const pressed = document.querySelector('#studio .cs-studio-mode[aria-pressed="true"]');
    const sw = document.querySelector('#morph-lab .cs-sw[data-mark="fill"]');
    return { border: getComputedStyle(pressed).borderTopWidth, swatch: getComputedStyle(sw).backgroundColor, adjust: getComputedStyle(sw).forcedColorAdjust };
  });
  assert(parseFloat(cues.border) >= 3, `a pressed button keeps a cue in forced colours: ${JSON.stringify(cues)}`);
  assert(cues.adjust === 'none' && cues.swatch !== 'rgba(0, 0, 0, 0)', `legend swatches keep their colour: ${JSON.stringify(cues)}`);
  await page.locator('#studio').screenshot({ path: `${shots}/forced-colors-studio.png` });
  eq(problems, [], 'page errors');
  await page.close();
});

test('a drag rewrites readouts in place: the same paragraphs and table rows, with the new words and nothing else', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  // syncChildren itself: words, attributes and shapes that change, against a box built afresh.
  const unit = await page.evaluate(async () => {
    const { h, syncChildren } = await import('./base.js');
    const box = h('div');
    syncChildren(box, [h('p', { text: 'one' }), h('p', { class: 'a', text: 'two' }), h('ul', {}, h('li', { text: 'x' })), h('p', { text: 'gone' })]);
    const kept = [...box.children];
    const next = () => [h('p', { text: 'one!' }), h('p', { 'data-quiet': true, text: 'two' }), h('ul', {}, h('li', { text: 'x' }), h('li', { text: 'y' }))];
    syncChildren(box, next());
    const fresh = h('div', {}, ...next());
    return { equal: box.isEqualNode(fresh), html: box.innerHTML, same: [box.children[0] === kept[0], box.children[1] === kept[1], box.children[2] === kept[2]] };
  });
  eq(unit.equal, true, `syncChildren leaves what a fresh box holds (${unit.html})`);
  eq(unit.same, [true, true, false], 'words and attributes change in place; a new shape (a second item) is a new element');
  // The Studio's robot dragged in GJK mode: its sentences and contact rows stay the same elements.
  const S = '#studio';
  await page.$eval(S, (e) => { e.mode = 'gjk'; });
  await page.$eval(`${S} .cs-studio-plane`, (c) => c.scrollIntoView({ block: 'center' }));
  const mark = () => page.$eval(S, (e) => ['.cs-readout p', 'tbody tr'].map((sel) => [...e.querySelectorAll(sel)].map((n) => { n.__mark ??= Math.random(); return [n.__mark, n.textContent]; })));
  const [pBefore, rowsBefore] = await mark();
  const box = await page.locator(`${S} .cs-studio-plane`).boundingBox();
  const [x, y] = await page.$eval(S, (e) => e.worldToScreen(...e.readout.pose.slice(0, 2)));
  await page.mouse.move(box.x + x, box.y + y);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(box.x + x + 3 * k, box.y + y - 2 * k);
  await page.mouse.up();
  const [pAfter, rowsAfter] = await mark();
  eq(pAfter.map((m) => m[0]), pBefore.map((m) => m[0]), 'the same paragraphs');
  assert(pAfter.filter((m, i) => m[1] !== pBefore[i][1]).length >= 1, `their words changed: ${JSON.stringify(pAfter.map((m) => m[1]))}`);
  // (The number of applicable contacts may change with the pose: the rows that remain are the ones there were.)
  const both = Math.min(rowsBefore.length, rowsAfter.length);
  assert(both >= 3, `rows before and after: ${rowsBefore.length}, ${rowsAfter.length}`);
  eq(rowsAfter.slice(0, both).map((m) => m[0]), rowsBefore.slice(0, both).map((m) => m[0]), 'the same rows');
  assert(rowsAfter.slice(0, both).some((m, i) => m[1] !== rowsBefore[i][1]), 'a row\'s numbers changed');
  eq(problems, [], 'console problems');
  await page.close();
});
