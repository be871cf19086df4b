// The mdBook example (issue 16.1): examples/mdbook built by scripts/book.sh into dist/book/, opened in Chromium.
// Every widget is ready with the native command's numbers, takes the book's theme (Light, Coal, Navy) with legible
// text, and the book's own search, navigation and arrow-key page turns still work beside the widgets' keys.
import fs from 'node:fs';
import { assert, close, cspace, eq, isProblem, nativeRaster, shots } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });
const WIDGETS = 'cspace-morph, jacobian-lens, disc-doorway';

/** Opens a page of the book (mdBook's theme preset in its own storage key), waiting until every widget has a
 * readout; collects console problems, failed requests and error responses. */
async function openBook(browser, url, file, { theme = 'light', width = 1100, height = 900, touch = false } = {}) {
  assert(fs.existsSync('dist/book/index.html'), 'dist/book/ is built (npm run book)');
  const page = await browser.newPage({ viewport: { width, height }, hasTouch: touch, isMobile: touch });
  const problems = [];
  page.on('console', (m) => { if (isProblem(m)) problems.push(`console.${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  // A request cut short by the next navigation (the favicon, say) is aborted, not missing: a missing file is a 404.
  page.on('requestfailed', (r) => { if (r.failure()?.errorText !== 'net::ERR_ABORTED') problems.push(`requestfailed: ${r.url()}`); });
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`${r.status()} ${r.url()}`); });
  await page.addInitScript((t) => localStorage.setItem('mdbook-theme', t), theme);
  await page.goto(`${url}book/${file}`);
  await widgetsReady(page);
  return { page, problems };
}

const widgetsReady = (page) =>
  page.waitForFunction((sel) => [...document.querySelectorAll(sel)].every((e) => e.readout), WIDGETS, { timeout: 30000 });

/** The lowest text contrast inside the widgets: each visible text's colour against the first opaque background
 * behind it (WCAG relative luminance). */
function worstContrast(page) {
  return page.evaluate((sel) => {
    const rgba = (c) => (c.match(/[\d.]+/g) || []).map(Number);
    const lum = (c) => {
      const [r, g, b] = rgba(c).slice(0, 3).map((v) => (v / 255 <= 0.03928 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4));
      return 0.2126 * r + 0.7152 * g + 0.0722 * b;
    };
    const opaque = (c) => (rgba(c)[3] ?? 1) > 0.5;
    const background = (el) => {
      for (let e = el; e; e = e.parentElement) {
        const c = getComputedStyle(e).backgroundColor;
        if (opaque(c)) return c;
      }
      return 'rgb(255, 255, 255)';
    };
    const found = [];
    for (const w of document.querySelectorAll(sel)) {
      const walk = document.createTreeWalker(w, NodeFilter.SHOW_TEXT);
      for (let n = walk.nextNode(); n; n = walk.nextNode()) {
        const el = n.parentElement;
        const box = el.getBoundingClientRect();
        if (!n.textContent.trim() || !box.width || !el.checkVisibility({ visibilityProperty: true })) continue;
        if (el.closest('[disabled], [aria-disabled="true"]')) continue;
        const [fg, bg] = [getComputedStyle(el).color, background(el)];
        const [a, b] = [lum(fg), lum(bg)];
        found.push({ text: n.textContent.trim().slice(0, 30), ratio: (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05), fg, bg });
      }
    }
    found.sort((x, y) => x.ratio - y.ratio);
    return { count: found.length, worst: found[0] };
  }, WIDGETS);
}

/** Relative luminance of each widget's first canvas at its top-left corner (its background). */
function canvasBackgrounds(page) {
  return page.$$eval(WIDGETS, (els) => els.map((el) => {
    const c = el.querySelector('canvas');
    const t = document.createElement('canvas');
    [t.width, t.height] = [8, 8];
    const tc = t.getContext('2d', { willReadFrequently: true });
    tc.drawImage(c, 2, 2, 8, 8, 0, 0, 8, 8);
    const [r, g, b] = tc.getImageData(4, 4, 1, 1).data;
    return (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255;
  }));
}

test('every widget in the book is ready with the native command\'s numbers, and nothing fails to load', async ({ browser, url }) => {
  const { page, problems } = await openBook(browser, url, 'arm.html');
  const [m, l] = await page.evaluate(() => [document.querySelector('#lab').readout, document.querySelector('#lens').readout]);
  const lab = cspace('raster', '--preset', 'lab');
  eq([m.occupied, m.qoComponents, m.freeComponents, m.rowCounts], [lab.occupied, lab.qo_components, lab.free_components, lab.row_counts], 'the lab Morph in the book');
  const j = cspace('jacobian', '--lengths', l.lengths.join(','), '--q-deg', l.q.join(','));
  eq([l.q, l.lengths], [[45, 90], [1, 1]], 'the Lens at its default configuration');
  close(l.det, j.det, 1e-12, 'the Lens determinant');
  eq([l.sigma1, l.sigma2], j.sigma, 'the Lens singular values');
  await page.goto(`${url}book/doorway.html`);
  await widgetsReady(page);
  const d = await page.$eval('#doorway', (e) => e.readout);
  const n = cspace('doorway', '--radius', String(d.radius));
  eq([d.freeComponents, d.pathExists], [n.free_components, n.path_exists], 'the doorway in the book');
  close(d.freeArea, n.free_area, 1e-9, 'the doorway free area');
  eq(problems, [], 'console errors, failed requests or error responses');
  console.log(`    lab ${m.occupied} occupied, ${m.freeComponents} free components; Lens det ${l.det}; doorway r ${d.radius}: ${d.freeComponents} free`);
});

test('Light, Coal and Navy: the widgets take the book\'s theme, and their text stays legible', async ({ browser, url }) => {
  for (const theme of ['light', 'coal', 'navy']) {
    const { page, problems } = await openBook(browser, url, 'arm.html', { theme });
    const dark = theme !== 'light';
    eq(await page.evaluate(() => document.documentElement.dataset.csTheme), dark ? 'dark' : 'light', `${theme}: the widgets' scheme`);
    const bg = await canvasBackgrounds(page);
    assert(bg.every((v) => (dark ? v < 0.2 : v > 0.8)), `${theme}: canvas backgrounds ${bg.map((v) => v.toFixed(2))}`);
    const c = await worstContrast(page);
    assert(c.count > 20 && c.worst.ratio >= 4.5, `${theme}: the least legible text of ${c.count}: ${JSON.stringify(c.worst)}`);
    console.log(`    ${theme}: canvas backgrounds ${bg.map((v) => v.toFixed(2)).join(', ')}; lowest text contrast ${c.worst.ratio.toFixed(2)} ("${c.worst.text}")`);
    await page.screenshot({ path: `${shots}/book-${theme}.png` });
    eq(problems, [], `${theme}: console problems`);
    await page.close();
  }
  // The theme menu while reading: the figures follow without a reload.
  const { page } = await openBook(browser, url, 'doorway.html', { width: 360, height: 740, touch: true });
  await page.click('#theme-toggle');
  await page.click('#navy');
  await page.waitForFunction(() => document.documentElement.classList.contains('navy'));
  await page.waitForFunction(() => {
    const c = document.querySelector('#doorway canvas');
    const t = document.createElement('canvas');
    t.getContext('2d').drawImage(c, -2, -2);
    const [r, g, b] = t.getContext('2d').getImageData(0, 0, 1, 1).data;
    return r + g + b < 150;
  }, null, { timeout: 5000 });
  const c = await worstContrast(page);
  assert(c.worst.ratio >= 4.5, `navy at 360 px: ${JSON.stringify(c.worst)}`);
  await page.screenshot({ path: `${shots}/book-navy-360.png`, fullPage: true });
});

test('the book\'s search and page turns still work, and a widget keeps the arrow keys it uses', async ({ browser, url }) => {
  const { page } = await openBook(browser, url, 'arm.html');
  // Search: "s" opens it, a word from the other chapter finds it, the result opens it with its widget.
  await page.keyboard.press('s');
  await page.waitForFunction(() => document.activeElement?.id === 'searchbar');
  await page.keyboard.type('doorway');
  const hit = page.locator('#searchresults a[href*="doorway.html"]').first();
  await hit.waitFor({ timeout: 10000 });
  await hit.click();
  await page.waitForURL(/doorway\.html/);
  await widgetsReady(page);
  // The previous-chapter arrow, then the widgets' keys: a focused canvas and a focused slider keep ← and →.
  await page.locator('a[rel="prev"]').filter({ visible: true }).first().click();
  await page.waitForURL(/arm\.html/);
  await widgetsReady(page);
  const before = await page.$eval('#lens', (e) => e.readout.q);
  await page.focus('#lens canvas');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  const after = await page.$eval('#lens', (e) => e.readout.q);
  assert(/arm\.html/.test(page.url()), `the Lens's keys turned the page: ${page.url()}`);
  assert(JSON.stringify(after) !== JSON.stringify(before), `the Lens moved: ${before} → ${after}`);
  const slider = page.locator('#lens input[type="range"]').first();
  const v0 = await slider.inputValue();
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  assert(/arm\.html/.test(page.url()), `a slider's key turned the page: ${page.url()}`);
  assert((await slider.inputValue()) !== v0, 'the slider moved');
  // Outside the widgets, → is still mdBook's: the next chapter.
  await page.evaluate(() => document.activeElement.blur());
  await page.keyboard.press('ArrowRight');
  await page.waitForURL(/doorway\.html/);
  await widgetsReady(page);
});

test('the guide\'s mdBook recipe is the example\'s theme/head.hbs, word for word', async ({ browser, url }) => {
  const page = await browser.newPage();
  await page.goto(url + 'embed.html');
  const shown = await page.$eval('#mdbook-head', (e) => e.textContent);
  eq(shown, fs.readFileSync('examples/mdbook/theme/head.hbs', 'utf8').trimEnd(), 'the recipe the guide shows');
  const built = fs.readFileSync('dist/book/arm.html', 'utf8');
  assert(built.includes('<script type="module" src="cspace/cspace-widgets.js"></script>'), 'the built chapter loads the module by a relative path');
  await page.close();
});

test('a mouse drag in the book: the lab block moved, the readout is the native command\'s for the dragged scene', async ({ browser, url }) => {
  const { page, problems } = await openBook(browser, url, 'arm.html', { theme: 'coal' });
  const canvas = page.locator('#lab canvas').first();
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  const [[x0, y0], [x1, y1]] = await page.$eval('#lab', (e) => [e.worldToScreen(0.75, 0.35), e.worldToScreen(0.75, -0.25)]);
  const before = await page.$eval('#lab', (e) => e.readout.occupied);
  await page.mouse.move(box.x + x0, box.y + y0);
  await page.mouse.down();
  for (let k = 1; k <= 12; k++) await page.mouse.move(box.x + x0 + ((x1 - x0) * k) / 12, box.y + y0 + ((y1 - y0) * k) / 12);
  await page.mouse.up();
  const { r, scene } = await page.$eval('#lab', (e) => ({ r: e.readout, scene: e.scene }));
  const n = nativeRaster(scene);
  eq([r.occupied, r.qoComponents, r.freeComponents, r.sameComponent], [n.occupied, n.qo_components, n.free_components, n.same_component], 'after the drag');
  assert(r.occupied !== before, `the drag changed the C-obstacle: ${before} → ${r.occupied}`);
  assert(/arm\.html/.test(page.url()), 'still on the chapter');
  await page.screenshot({ path: `${shots}/book-coal-dragged.png` });
  eq(problems, [], 'console problems');
});
