// Hardening across every element: CSP, many widgets on a page, memory under long drags and mount/unmount cycles,
// no network beyond the widgets' own files.
import { assert, eq, openPage, readout } from './common.mjs';
import { serve } from './browser.mjs';
import { WIDGET_SELECTOR, WIDGET_TAGS } from '../../web/interface.js';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

test('the page and the bundle work under the strict Content-Security-Policy', async ({ browser, dir }) => {
  const srv = await serve(dir, { csp: true });
  try {
    const { page, problems } = await openPage(browser, srv.url + 'index.html');
    const csp = await page.evaluate(async () => (await fetch(location.href)).headers.get('content-security-policy'));
    assert(csp && csp.includes("script-src 'self' 'wasm-unsafe-eval'"), `served with CSP: ${csp}`);
    eq((await readout(page, '#morph-lab')).freeComponents, 2, 'lab works under CSP');
    eq(problems, [], 'no CSP violation or other console problem');
    await page.close();
  } finally {
    srv.close();
  }
});

/** The ids of the widgets in the order they started (base.js measures each start). */
const startOrder = (page) => page.evaluate(() => performance.getEntriesByType('measure')
  .filter((m) => m.name.startsWith('cspace start ')).sort((a, b) => a.startTime - b.startTime).map((m) => m.name.slice(13)));

test('widgets start nearest the reader first: the top of the page, or the widget the address names', async ({ browser, url }) => {
  let { page, problems } = await openPage(browser, url + 'index.html');
  let order = await startOrder(page);
  // From the top of the page the nearest are the first in it, so the widgets start in page order.
  const inPage = await page.$$eval('.cspace-widget', (w) => w.filter((e) => e.id && !e.closest('cspace-predict')).map((e) => e.id));
  eq(order, inPage, 'from the top: page order, every widget started');
  await page.close();
  ({ page, problems } = await openPage(browser, url + 'index.html#planner'));
  order = await startOrder(page);
  eq(order[0], 'planner', `the widget the address names starts first: ${order.join(', ')}`);
  // Those on screen with it come next, before the top of the page.
  const top = order.indexOf('morph-top');
  assert(top > 1, `the top of the page waits for the planner's neighbours: ${order.join(', ')}`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('the widgets request nothing beyond their own files', async ({ browser, url }) => {
  const page = await browser.newPage();
  const foreign = [];
  page.on('request', (r) => { if (!r.url().startsWith(url) && !r.url().startsWith('data:')) foreign.push(r.url()); });
  await page.goto(url + 'index.html');
  await page.waitForFunction(() => document.querySelector('#morph-lab')?.readout);
  eq(foreign, [], 'foreign requests');
  await page.close();
});

test('ten Morphs on one page load the wasm once and stay responsive; removal frees them', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  let wasmFetches = 0;
  page.on('request', (r) => { if (r.url().endsWith('.wasm')) wasmFetches++; });
  const res = await page.evaluate(async () => {
    const host = document.createElement('div');
    document.body.append(host);
    const els = [];
    for (let k = 0; k < 10; k++) {
      const el = document.createElement('cspace-morph');
      el.setAttribute('preset', ['micro', 'lab', 'workbench'][k % 3]);
      host.append(el);
      els.push(el);
    }
    await Promise.all(els.map((e) => e.ready));
    const t0 = performance.now();
    for (const el of els) el.setAttribute('thickness', '0.05');
    const ms = performance.now() - t0;
    const counts = els.map((e) => e.readout.occupied);
    host.remove();
    return { ms, counts, freed: els.every((e) => e._handle === null) };
  });
  eq(wasmFetches, 0, 'no second fetch of the wasm');
  assert(res.freed, 'removed elements freed their handles');
  assert(res.ms < 2000, `ten thickness changes took ${res.ms} ms`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('10,000 scripted drag moves and 100 mount/unmount cycles leave wasm memory and the JS heap flat', async ({ browser, url }) => {
  const { page } = await openPage(browser, url + 'index.html');
  const cdp = await page.context().newCDPSession(page);
  const measure = async () => {
    await cdp.send('HeapProfiler.collectGarbage');
    return page.evaluate(async () => {
      const { wasmMemoryBytes } = await import('./wasm.js');
      return { wasm: wasmMemoryBytes(), heap: performance.memory.usedJSHeapSize };
    });
  };
  // n drag moves, in drags of 20 moves each (pointer down on the block, 20 moves, pointer up).
  const drag = (n) => page.$eval('#morph-lab', (el, n) => {
    const ws = el.querySelector('.cs-ws');
    const b = ws.getBoundingClientRect();
    for (let k = 0; k < n; k += 20) {
      const [x0, y0] = el.worldToScreen(...el.readout.obstacles[0].centre);
      ws.dispatchEvent(new PointerEvent('pointerdown', { clientX: b.left + x0, clientY: b.top + y0, bubbles: true }));
      for (let m = k; m < k + 20; m++) {
        const [x, y] = el.worldToScreen(0.75 + 0.3 * Math.sin(m * 0.05), 0.35 + 0.3 * Math.cos(m * 0.035));
        document.dispatchEvent(new PointerEvent('pointermove', { clientX: b.left + x, clientY: b.top + y, bubbles: true }));
      }
      document.dispatchEvent(new PointerEvent('pointerup', { bubbles: true }));
    }
  }, n);
  await drag(500);
  const before = await measure();
  await drag(10000);
  const after = await measure();
  const cycles = async (n) => page.evaluate(async (n) => {
    for (let k = 0; k < n; k++) {
      const el = document.createElement('cspace-morph');
      el.setAttribute('preset', 'lab');
      document.body.append(el);
      await el.ready;
      el.remove();
    }
  }, n);
  await cycles(10);
  const m0 = await measure();
  await cycles(100);
  const m1 = await measure();
  console.log(`    10,000 drag moves (500 drags): wasm memory ${before.wasm} → ${after.wasm} bytes, JS heap ${(before.heap / 1e6).toFixed(2)} → ${(after.heap / 1e6).toFixed(2)} MB`);
  console.log(`    100 mount/unmount cycles: wasm memory ${m0.wasm} → ${m1.wasm} bytes, JS heap ${(m0.heap / 1e6).toFixed(2)} → ${(m1.heap / 1e6).toFixed(2)} MB`);
  eq(after.wasm, before.wasm, 'wasm memory after 10,000 drag moves');
  assert(after.heap < before.heap * 1.25 + 2e6, 'JS heap flat after 10,000 drag moves');
  eq(m1.wasm, m0.wasm, 'wasm memory after 100 mount/unmount cycles');
  assert(m1.heap < m0.heap * 1.25 + 2e6, 'JS heap flat after 100 cycles');
  await page.close();
});

test('a page in another directory includes the bundle; dist/ works from a plain static server', async ({ browser, dir }) => {
  const { spawn } = await import('node:child_process');
  const port = 18000 + (process.pid % 1000);
  const py = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', dir], { stdio: 'ignore' });
  try {
    const base = `http://127.0.0.1:${port}/`;
    for (let k = 0; k < 50; k++) {
      try {
        await fetch(base);
        break;
      } catch {
        await new Promise((r) => setTimeout(r, 100));
      }
    }
    const { page, problems } = await openPage(browser, base + 'authors/example.html');
    const r = await readout(page, '#author-morph');
    assert(r.n1 === 180 && r.obstacles.map((o) => o.name).join() === 'wedge,bar', `author scene: ${r.n1} ${r.obstacles.map((o) => o.name)}`);
    assert(r.start && r.goal, 'the author query is read');
    const { page: chapter } = await openPage(browser, base + 'index.html');
    eq((await readout(chapter, '#morph-micro')).occupied, 2015, 'the chapter page from python3 -m http.server');
    eq(problems, [], 'console problems');
    await page.close();
    await chapter.close();
  } finally {
    py.kill();
  }
});

const TAGS = WIDGET_TAGS;

test('ten of each widget on one page load the wasm once; 100 mount/unmount cycles of each free everything', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  let wasmFetches = 0;
  page.on('request', (r) => { if (r.url().endsWith('.wasm')) wasmFetches++; });
  const cdp = await page.context().newCDPSession(page);
  const res = await page.evaluate(async (tags) => {
    const { wasmMemoryBytes } = await import('./wasm.js');
    const host = document.createElement('div');
    document.body.append(host);
    const els = [];
    for (const tag of tags) for (let k = 0; k < 10; k++) { const el = document.createElement(tag); host.append(el); els.push(el); }
    const t0 = performance.now();
    await Promise.all(els.map((e) => e.ready));
    const mountMs = performance.now() - t0;
    const ok = els.every((e) => e.readout);
    host.remove();
    const freed = els.every((e) => e._handle === null);
    const cycle = async (n) => {
      for (let k = 0; k < n; k++) for (const tag of tags) { const el = document.createElement(tag); document.body.append(el); await el.ready; el.remove(); }
    };
    await cycle(5);
    const m0 = wasmMemoryBytes();
    await cycle(100);
    return { mountMs, ok, freed, m0, m1: wasmMemoryBytes() };
  }, TAGS);
  await cdp.send('HeapProfiler.collectGarbage');
  console.log(`    40 widgets mounted in ${res.mountMs.toFixed(0)} ms; wasm memory over 400 mount/unmount cycles ${res.m0} → ${res.m1} bytes`);
  assert(res.ok && res.freed, 'every widget read out, and every removed one freed its handle');
  eq(wasmFetches, 0, 'no second fetch of the wasm');
  eq(res.m1, res.m0, 'wasm memory after 100 cycles of each widget');
  eq(problems, [], 'console problems');
  await page.close();
});

test('a panic shows "this widget crashed" on every widget instead of freezing the page', async ({ browser, url }) => {
  const { page } = await openPage(browser, url + 'index.html');
  const cards = await page.evaluate(async (sel) => {
    const el = document.querySelector('#morph-micro');
    // A trap, as a Rust panic is in wasm (`unreachable`), from a one-function module made here: the product's wasm
    // has no hook that panics on purpose, and no reachable input makes it panic.
    const trap = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 4, 1, 96, 0, 0, 3, 2, 1, 0, 7, 5, 1, 1, 102, 0, 0, 10, 5, 1, 3, 0, 0, 11]);
    const { f } = new WebAssembly.Instance(new WebAssembly.Module(trap)).exports;
    el.guard(() => f());
    const widgets = [...document.querySelectorAll(sel)];
    return { widgets: widgets.length, cards: widgets.filter((w) => w.querySelector('.cs-crash')?.textContent.includes('crashed')).length };
  }, WIDGET_SELECTOR);
  assert(cards.widgets >= 5, `widgets on the page: ${cards.widgets}`);
  eq(cards.cards, cards.widgets, 'every widget shows the crash card');
  await page.close();
});

test('touch targets are at least 24 px and every control has a label', async ({ browser, url }) => {
  const { page } = await openPage(browser, url + 'index.html');
  const small = await page.evaluate(() => {
    const out = [];
    for (const el of document.querySelectorAll('.cspace-widget button, .cspace-widget input, .cspace-widget select, .cspace-widget canvas')) {
      const r = el.getBoundingClientRect();
      if (r.width === 0 && r.height === 0) continue;
      // A decorative layer hidden from assistive technology and the pointer (the torus's WebGL2 picture, under
      // the canvas that takes input) is not a control.
      if (el.getAttribute('aria-hidden') === 'true' && getComputedStyle(el).pointerEvents === 'none') continue;
      if (r.width < 24 || r.height < 24) out.push(`${el.tagName.toLowerCase()}.${el.className} ${r.width.toFixed(0)}×${r.height.toFixed(0)}`);
      const named = el.labels?.length || el.getAttribute('aria-label') || el.textContent.trim() || el.getAttribute('title');
      if (!named) out.push(`${el.tagName.toLowerCase()}.${el.className} has no label`);
    }
    return out;
  });
  eq(small, [], 'controls smaller than 24 px or unlabelled');
  await page.close();
});

test('every widget restores its state from a permalink', async ({ browser, url }) => {
  const page = await browser.newPage();
  await page.goto(url + 'index.html');
  await page.waitForFunction(() => [...document.querySelectorAll('.cspace-widget')].every((e) => e.readout));
  const states = await page.evaluate(() => [...document.querySelectorAll('.cspace-widget')].filter((e) => e.linkState && e.id)
    .map((e) => [e.id, e.localName, JSON.stringify(e.linkState())]));
  assert(new Set(states.map((s) => s[1])).size === WIDGET_TAGS.length, `every kind of widget has link state: ${states.map((s) => s[1])}`);
  for (const [id, tag] of states) {
    // Change the widget, link it, and load the link in a fresh page with the permalink attribute added.
    const changed = await page.evaluate(([id, tag]) => {
      const el = document.getElementById(id);
      const m = el._handle;
      if (tag === 'cspace-morph') { const c = el.readout.obstacles[0].centre; m.act('move-obstacle', [0, c[0] + 0.1, c[1] - 0.05]); }
      if (tag === 'minkowski-studio') m.set('theta', '40');
      if (tag === 'disc-doorway') { m.set('crate', '[2.6, 3.9]'); m.set('radius', '0.2'); }
      if (tag === 'jacobian-lens') m.set('q', '[-30, 50]');
      if (tag === 'heading-planner') { m.set('theta', '50'); m.act('move', [1, 1.2, 0]); }
      if (tag === 'four-bar-linkage') { m.set('preset', 'double-rocker'); m.set('block', '[0.6, 0.9]'); m.set('config', '[100, 20]'); }
      if (tag === 'torus-slices') { m.set('l3', '0.3'); m.set('q', '[30, 60, -90]'); m.act('move-obstacle', [1, 1.2, -0.3]); }
      el.repaint();
      return JSON.stringify(el.linkState());
    }, [id, tag]);
    const fresh = await browser.newPage();
    await fresh.goto(`${url}index.html#${id}=${encodeURIComponent(changed)}`);
    await fresh.waitForFunction((id) => document.getElementById(id)?.readout, id);
    const restored = await fresh.evaluate(async (id) => {
      const el = document.getElementById(id);
      el.setAttribute('permalink', '');
      el.remove();
      document.body.append(el);
      await new Promise((r) => setTimeout(r, 50));
      await el.ready;
      await new Promise((r) => requestAnimationFrame(r));
      return JSON.stringify(el.linkState());
    }, id);
    eq(restored, changed, `${tag}#${id} restored from its permalink`);
    await fresh.close();
  }
  await page.close();
});
