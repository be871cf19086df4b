// What an author's page relies on (issue 15.1, the API part): `el.state` in the permalink's format, one `change`
// event per committed edit (not per drag step), and a wasm found where the host put it (`data-wasm-url`).
import fs from 'node:fs';
import { assert, eq, openPage, readout, widgetPage } from './common.mjs';
import { WIDGET_TAGS } from '../../web/interface.js';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

test('el.state reads and writes the permalink state; a refused value keeps the rest and says why', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const s = await page.$eval('#lens', (e) => e.state);
  eq(s.q, [45, 90], `the Lens's state holds q: ${JSON.stringify(s)}`);
  await page.$eval('#lens', (e) => (e.state = { q: [-30, 60] }));
  eq((await readout(page, '#lens')).q, [-30, 60], 'setting the state moves the arm');
  eq(await page.$eval('#lens', (e) => e.state.q), [-30, 60], 'and reads back');
  await page.$eval('#lens', (e) => (e.state = { q: 'north' }));
  const err = await page.$eval('#lens .cs-error', (e) => (e.hidden ? '' : e.textContent));
  assert(err.includes('q'), `a refused value says which: ${err}`);
  eq((await readout(page, '#lens')).q, [-30, 60], 'and the state stays');
  eq(problems, [], 'console problems');
  await page.close();
});

test('one change event per committed edit: a drag\'s end, a key, a control; readout on every step', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#morph-lab';
  await page.locator(sel).scrollIntoViewIfNeeded();
  await page.$eval(sel, (e) => {
    window.__events = { change: [], readout: 0, outside: [] };
    e.addEventListener('readout', () => window.__events.readout++);
    document.addEventListener('change', (ev) => window.__events.outside.push([ev.target.id || ev.target.localName, !!ev.detail?.occupied]));
  });
  const box = await page.locator(`${sel} .cs-ws`).boundingBox();
  const [bx, by] = await page.$eval(sel, (e) => e.worldToScreen(0.75, 0.35));
  await page.mouse.move(box.x + bx, box.y + by);
  await page.mouse.down();
  for (let k = 1; k <= 12; k++) await page.mouse.move(box.x + bx + 3 * k, box.y + by + 2 * k);
  await page.mouse.up();
  await page.waitForTimeout(50);
  let ev = await page.evaluate(() => window.__events);
  eq(ev.outside, [['morph-lab', true]], 'the drag: one change, from the widget, with the readout');
  assert(ev.readout >= 12, `readout on every step (${ev.readout})`);
  await page.focus(`${sel} .cs-ws`);
  await page.keyboard.press('ArrowLeft');
  await page.waitForTimeout(50);
  ev = await page.evaluate(() => window.__events);
  eq(ev.outside.length, 2, 'a key: one more change');
  await page.$eval(`${sel} .cs-thick`, (i) => {
    i.value = '0.05';
    i.dispatchEvent(new Event('input', { bubbles: true }));
    i.dispatchEvent(new Event('change', { bubbles: true }));
  });
  await page.waitForTimeout(50);
  ev = await page.evaluate(() => window.__events);
  eq(ev.outside.at(-1), ['morph-lab', true], 'a control: the widget says change, not its input');
  eq(ev.outside.length, 3, 'and only once');
  eq(problems, [], 'console problems');
  await page.close();
});

test('data-wasm-url: a host that moves the wasm points the widgets at it', async ({ browser, url, dir }) => {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  let asked = 0;
  await page.route('**/assets/cspace-9f3a.wasm', (route) => {
    asked++;
    route.fulfill({ body: fs.readFileSync(`${dir}/pkg/cspace_wasm_bg.wasm`), contentType: 'application/wasm' });
  });
  await page.route('**/pkg/cspace_wasm_bg.wasm', (route) => route.abort());
  await page.route('**/moved.html', (route) => route.fulfill({ contentType: 'text/html', body: `<!doctype html><meta charset="utf-8">
    <script type="module" src="cspace-widgets.js" data-wasm-url="assets/cspace-9f3a.wasm"></script>
    <cspace-morph id="m" preset="micro"></cspace-morph>` }));
  await page.goto(url + 'moved.html');
  await page.waitForFunction(() => document.getElementById('m')?.readout, null, { timeout: 15000 });
  eq((await readout(page, '#m')).occupied, 2015, 'the micro-example, from the moved wasm');
  eq(asked, 1, 'fetched once, from where the tag said');
  eq(errors, [], 'page errors');
  await page.close();
});

/** What a hostile course stylesheet sets on bare elements (issue 32: `button { text-transform: uppercase }` once
 * uppercased every widget's buttons). */
const HOSTILE_CSS = `* { box-sizing: content-box; line-height: 3; letter-spacing: 2px; }
button, select { text-transform: uppercase; font: italic 700 22px serif; padding: 18px; border-radius: 0; background: hotpink; color: lime; box-shadow: 0 0 8px red; }
input { font: 24px serif; padding: 12px; text-transform: uppercase; }
p, figcaption, label, legend { font-family: serif; font-size: 21px; text-transform: uppercase; letter-spacing: 4px; text-indent: 3em; }`;

test('a hostile page stylesheet does not reach the widgets\' controls and text', async ({ browser, url }) => {
  const look = async (css) => {
    const { page, problems } = await widgetPage(browser, url, css ? 'hostile-css' : 'plain-css');
    if (css) await page.addStyleTag({ content: css });
    const out = await page.evaluate(async (tags) => {
      const props = ['text-transform', 'font-family', 'font-size', 'font-style', 'font-weight', 'letter-spacing', 'line-height', 'text-indent', 'box-sizing', 'padding-top', 'border-radius', 'background-color', 'color', 'box-shadow'];
      const rows = {};
      for (const tag of tags) {
        const el = await make(tag);
        el.flushSentences?.();
        for (const sel of ['button', 'select', 'input[type="number"]', '.cs-readout p', 'figcaption', 'label']) {
          const e = el.querySelector(sel);
          if (!e) continue;
          const cs = getComputedStyle(e);
          rows[`${tag} ${sel}`] = [...props.map((p) => `${p}: ${cs.getPropertyValue(p)}`), `height: ${Math.round(e.getBoundingClientRect().height)}`];
        }
        el.remove();
      }
      return rows;
    }, WIDGET_TAGS);
    await page.close();
    return { out, problems };
  };
  const plain = await look(null);
  const hostile = await look(HOSTILE_CSS);
  const leaks = Object.entries(plain.out).flatMap(([k, v]) => v.filter((x, i) => hostile.out[k]?.[i] !== x).map((x, i) => `${k}: ${x} → ${hostile.out[k]?.[v.indexOf(x)]}`));
  assert(Object.keys(plain.out).length >= 20, `controls compared: ${Object.keys(plain.out).length}`);
  eq(leaks, [], 'styles that leaked in');
  eq([...plain.problems, ...hostile.problems], [], 'page errors');
});
