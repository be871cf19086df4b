// Print figures (issue 15.3): each widget's SVG, painted by the same painters as its canvases, parses and looks like
// the canvas it stands for; Save PNG is one image of every panel; Save SVG downloads the combined figure.
import { assert, eq, openPage } from './common.mjs';
import { WIDGET_SELECTOR } from '../../web/interface.js';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

/** In the page: canvas k of widget `id` (painted afresh) against its SVG rendered at the same size, as the share of
 * pixels within 48 of each other per channel and the mean difference. Both go through the same rasterizer and the
 * SVG's text is measured by the page, so its labels are placed as the canvas's: they agree to the pixel (100.0 %,
 * mean ≤ 0.1 here); an SVG that lost only its labels scores 99.7 % and 0.46, and fails. */
function compare({ id, k }) {
  const e = document.getElementById(id);
  e.repaint();
  const canvas = e.canvases[k];
  const svg = e._handle.svg(k, canvas.getContext('2d'));
  const parsed = new DOMParser().parseFromString(svg, 'image/svg+xml');
  if (parsed.querySelector('parsererror')) return { error: parsed.querySelector('parsererror').textContent };
  return new Promise((resolve) => {
    const img = new Image();
    img.onload = () => {
      const off = document.createElement('canvas');
      off.width = canvas.width;
      off.height = canvas.height;
      const ctx = off.getContext('2d');
      ctx.drawImage(img, 0, 0, canvas.width, canvas.height);
      const a = ctx.getImageData(0, 0, off.width, off.height).data;
      const b = canvas.getContext('2d').getImageData(0, 0, off.width, off.height).data;
      let near = 0;
      let sum = 0;
      for (let i = 0; i < a.length; i += 4) {
        const d = Math.max(Math.abs(a[i] - b[i]), Math.abs(a[i + 1] - b[i + 1]), Math.abs(a[i + 2] - b[i + 2]));
        sum += d;
        if (d <= 48) near++;
      }
      resolve({ near: near / (a.length / 4), mean: sum / (a.length / 4), elements: parsed.documentElement.querySelectorAll('*').length });
    };
    img.onerror = () => resolve({ error: 'the SVG did not load as an image' });
    img.src = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  });
}

test('every panel of every widget as SVG parses and matches its canvas to within a small pixel difference', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  // At rest: the Studio plays its first merge step for 450 ms after it is ready, and mid-play its figure has the
  // moving scan hand's extra element (34 against 33) and does not match the canvas as closely.
  await page.waitForTimeout(700);
  for (const [id, n] of [['morph-lab', 2], ['morph-micro', 2], ['studio', 2], ['studio-f7', 2], ['doorway', 1], ['lens', 2], ['t3', 3], ['planner', 2]]) {
    for (let k = 0; k < n; k++) {
      const r = await page.evaluate(compare, { id, k });
      console.log(`    ${id} panel ${k}: ${r.error ?? `${(100 * r.near).toFixed(1)} % of pixels within 48, mean difference ${r.mean.toFixed(1)}, ${r.elements} elements`}`);
      assert(!r.error, `${id} ${k}: ${r.error}`);
      assert(r.near >= 0.998 && r.mean <= 0.3, `${id} panel ${k} differs: ${(100 * r.near).toFixed(1)} % near, mean ${r.mean.toFixed(1)}`);
    }
  }
  eq(problems, [], 'console problems');
  await page.close();
});

test('Save PNG is one image of every panel, and Save SVG downloads the combined figure', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator('#morph-lab').scrollIntoViewIfNeeded();
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('#morph-lab .cs-save')]);
  eq(png.suggestedFilename(), 'morph-lab.png', 'one PNG');
  const size = await page.evaluate(async (u) => {
    const img = new Image();
    img.src = u;
    await img.decode();
    return [img.width, img.height];
  }, png.url());
  const widths = await page.$eval('#morph-lab', (e) => e.figureCanvases.map((c) => [c.width, c.height]));
  eq(widths.length, 3, 'the lab shows its glued torus');
  const keys = await page.$eval('#morph-lab', (e) => e._handle.legend().length);
  eq(size, [widths.reduce((w, c) => w + c[0], 0) + 16 * (widths.length - 1), Math.max(...widths.map((c) => c[1])) + 10 + 18 * keys], 'the three panels side by side, the legend under them (issue 32)');
  const [svg] = await Promise.all([page.waitForEvent('download'), page.click('#morph-lab .cs-save-svg')]);
  eq(svg.suggestedFilename(), 'morph-lab.svg', 'one SVG');
  const text = await (await import('node:fs')).promises.readFile(await svg.path(), 'utf8');
  assert(text.startsWith('<svg') && text.includes('translate(') && text.includes('data:image/png;base64,'), 'the SVG holds both panels and the raster');
  const legend = await page.$$eval('#morph-lab .cs-legend li', (li) => li.map((l) => l.textContent.trim()));
  assert(text.includes('class="cs-legend"') && legend.every((t) => text.includes(t.replace(/&/g, '&amp;'))), `the SVG carries the legend: ${legend}`);
  assert(text.length < 150_000, `the SVG is ${text.length} bytes (it was 702 KB with the raster stored uncompressed)`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('printed, a widget keeps its figures, legend and readout together and drops its controls', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.emulateMedia({ media: 'print' });
  const seen = await page.$$eval(WIDGET_SELECTOR, (ws) => ws.map((w) => ({
    id: w.id,
    avoid: getComputedStyle(w).breakInside,
    controls: [...w.querySelectorAll('.cs-controls')].every((c) => getComputedStyle(c).display === 'none'),
    canvases: w.figureCanvases.every((c) => c.getBoundingClientRect().width > 100),
    readout: getComputedStyle(w.querySelector('.cs-readout')).display !== 'none',
  })));
  for (const s of seen) eq([s.avoid, s.controls, s.canvases, s.readout], ['avoid', true, true, true], `${s.id} in print`);
  const pdf = await page.pdf({ format: 'A4' });
  assert(pdf.length > 50000, `the page prints (${pdf.length} bytes of PDF)`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('an author\'s fallback shows in reserved space until the element is defined, then hides', async ({ browser, url }) => {
  const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  let release;
  const held = new Promise((r) => (release = r));
  await page.route('**/cspace-widgets.js', async (route) => {
    await held;
    await route.continue();
  });
  // A module script holds DOMContentLoaded back, so wait for the parsed element instead.
  await page.goto(url + 'index.html', { waitUntil: 'commit' });
  await page.waitForSelector('#morph-top p', { state: 'attached' });
  await page.waitForFunction(() => document.querySelector('#morph-top').getBoundingClientRect().height > 0);
  const before = await page.$eval('#morph-top', (e) => ({
    defined: !!customElements.get('cspace-morph'),
    text: e.querySelector('p')?.checkVisibility() ? e.querySelector('p').textContent : null,
    height: e.getBoundingClientRect().height,
  }));
  eq(before.defined, false, 'the script is held back');
  assert(before.text?.startsWith('Interactive figure: the C-Space Morph'), `the fallback sentence shows: ${before.text}`);
  assert(before.height >= 600, `the space is reserved (${before.height} px)`);
  release();
  await page.waitForFunction(() => document.querySelector('#morph-top').readout);
  const after = await page.$eval('#morph-top', (e) => ({ hidden: e.querySelector('.cs-fallback').hidden, visible: e.querySelector('.cs-fallback p').checkVisibility(), height: e.getBoundingClientRect().height }));
  eq([after.hidden, after.visible], [true, false], 'the fallback is hidden once the widget is built');
  console.log(`    reserved ${before.height.toFixed(0)} px, the widget takes ${after.height.toFixed(0)} px`);
  await page.close();
});
