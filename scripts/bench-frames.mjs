// The frame benchmark (issue 34): what a reader feels during a drag, deferred work included. Chromium at 360 × 740
// with touch and DPR 2, CPU ×1 and ×4 in the same process; real mouse input through the DevTools protocol, one move
// per animation frame, along each widget's main handles (and a click on T³'s 1°, whose raster runs in a Worker).
// The page records its own frame deltas (requestAnimationFrame) and Long Animation Frame entries, with their script
// attribution, for the whole drag, until its deferred work and jobs are done, and 500 ms after, so work deferred
// to later frames counts. Also the page load: the longest main-thread task and the
// time until every widget is ready. One JSON line per handle and per load, then a summary with the ×4/×1 ratios.
// Not a test: machines are noisy; the ratio to the unthrottled run in this process is the comparable number.
//   node scripts/bench-frames.mjs [dist] [moves] [only: a substring of the handles' names]
import { launch, serve } from '../tests/e2e/browser.mjs';
import { WIDGET_SELECTOR } from '../web/interface.js';

const dir = process.argv[2] || 'dist';
const moves = Number(process.argv[3] || 40);
const only = process.argv[4] || '';
const HANDLES = [
  { id: 'morph-top', canvas: '.cs-ws', at: [0.75, 1.25], what: 'block' },
  { id: 'morph-lab', canvas: '.cs-ws', at: [0.75, 0.35], what: 'block' },
  { id: 'morph-lab', canvas: '.cs-torus', at: [20, 30], what: 'torus turn', torus: true },
  { id: 'morph-buried', canvas: '.cs-ws', at: [0.55, 0], what: 'pin' },
  { id: 'doorway', canvas: '.cs-room', at: [2, 3.75], what: 'crate' },
  { id: 'lens', canvas: '.cs-ws', at: [0, Math.SQRT2], what: 'tip' },
  { id: 'studio', canvas: '.cs-studio-plane', at: [2, 2], what: 'vertex' },
  { id: 't3', canvas: '.cs-ws', at: [0.75, 1.25], what: 'T³ block' },
  // Not a drag: a click on 1°, whose raster runs in a Worker; the frames until it is taken back, and 500 ms after.
  { id: 't3', click: 'input[type="radio"][value="1"]', what: 'T³ 1° (click, Worker)' },
  // The certified cells refine over frames after the drag (every frame until they are done counts).
  { id: 'morph-needle', canvas: '.cs-ws', obstacle: 0, what: 'needle block (certified cells)' },
  { id: 'planner', canvas: '.cs-plane', obstacle: 1, what: 'wall' },
  // After its two predictions are answered, so that the chart and the torus draw the curves.
  { id: 'fourbar', canvas: '.cs-ws', at: [0.25, 0.5 * Math.sin(Math.PI / 3)], what: 'four-bar crank', reveal: ['predict-pieces', 'predict-pieces-2'] },
];

/** In the page: starts recording frame deltas and Long Animation Frames; `window.__frames.stop()` returns them. */
function startRecording() {
  const deltas = [];
  const loafs = [];
  let last = performance.now();
  let on = true;
  const tick = (now) => {
    deltas.push(now - last);
    last = now;
    if (on) requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  let observer = null;
  try {
    observer = new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        const script = [...(e.scripts ?? [])].sort((a, b) => b.duration - a.duration)[0];
        loafs.push({ ms: e.duration, blocking: e.blockingDuration ?? 0, script: script ? `${script.invoker || ''} ${script.sourceURL || ''}`.trim() : '' });
      }
    });
    observer.observe({ type: 'long-animation-frame', buffered: false });
  } catch {
    observer = null;
  }
  window.__frames = {
    stop() {
      on = false;
      observer?.disconnect();
      return { deltas: deltas.slice(1), loafs, supported: !!observer };
    },
  };
}

/** In the page: where a handle is on screen (viewport pixels), after scrolling its canvas to the middle. */
function handlePoint({ id, canvas, at, torus, obstacle }) {
  const e = document.getElementById(id);
  const c = e.querySelector(canvas);
  c.scrollIntoView({ block: 'center' });
  const b = c.getBoundingClientRect();
  const [wx, wy] = obstacle === undefined ? at : e.readout.obstacles[obstacle].centre;
  const [px, py] = torus ? e.torusToScreen(wx, wy) : e.worldToScreen(wx, wy);
  return [b.left + px, b.top + py];
}

const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.min(s.length - 1, Math.floor(q * s.length))] : 0;
};
const nextFrame = (page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));

/** One handle dragged with real mouse input, one move a frame, and 500 ms after; the page's frames. */
async function dragFrames(page, cdp, h) {
  for (const id of h.reveal ?? []) await page.$eval(`#${id} .cs-predict-show`, (b) => b.click());
  if (h.reveal) await page.$eval(`#${h.id}`, (e) => { e.state = { preset: 'crank-rocker' }; });
  const [x, y] = h.click ? await page.$eval(`#${h.id} ${h.click}`, (b) => {
    b.scrollIntoView({ block: 'center' });
    const r = b.getBoundingClientRect();
    return [r.left + r.width / 2, r.top + r.height / 2];
  }) : await page.evaluate(handlePoint, h);
  await nextFrame(page);
  await page.evaluate(startRecording);
  const mouse = (type, mx, my, buttons = 1) => cdp.send('Input.dispatchMouseEvent', { type, x: mx, y: my, button: 'left', buttons, clickCount: 1 });
  await mouse('mousePressed', x, y);
  for (let k = 1; k <= (h.click ? 0 : moves); k++) {
    const a = (k / moves) * 2 * Math.PI;
    await mouse('mouseMoved', x + 25 * Math.sin(a), y + 18 * (1 - Math.cos(a)));
    await nextFrame(page);
  }
  await mouse('mouseReleased', x, y, 0);
  // Deferred work and a Worker's job count until they are done, then 500 ms more.
  await page.$eval(`#${h.id}`, (e) => e.settled?.());
  await page.waitForTimeout(500);
  const r = await page.evaluate(() => window.__frames.stop());
  await page.evaluate((id) => document.getElementById(id).reset?.(), h.id);
  const longest = r.loafs.reduce((m, l) => (l.ms > m.ms ? l : m), { ms: 0, script: '' });
  return {
    p50_ms: +quantile(r.deltas, 0.5).toFixed(1),
    p95_ms: +quantile(r.deltas, 0.95).toFixed(1),
    max_ms: +Math.max(0, ...r.deltas).toFixed(1),
    frames: r.deltas.length,
    loaf_count: r.loafs.length,
    loaf_longest_ms: +longest.ms.toFixed(1),
    loaf_longest_script: longest.script,
    loaf_supported: r.supported,
  };
}

/** The page load at a CPU rate: the longest main-thread task and the time until every widget is ready. */
async function loadAt(browser, rate) {
  const page = await browser.newPage({ viewport: { width: 360, height: 740 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true });
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate });
  await page.addInitScript(() => {
    window.__longest = 0;
    window.__long = [];
    try {
      new PerformanceObserver((l) => {
        for (const e of l.getEntries()) {
          window.__longest = Math.max(window.__longest, e.duration);
          window.__long.push([e.startTime, e.duration]);
        }
      })
        .observe({ type: 'longtask', buffered: true });
    } catch {
      // No long-task timing in this engine: the longest task reads 0.
    }
  });
  await page.goto(srv.url + 'index.html');
  await page.waitForFunction((sel) => [...document.querySelectorAll(sel)].every((e) => e.readout), WIDGET_SELECTOR, { timeout: 120000 });
  const ready = await page.evaluate(() => performance.now());
  await page.waitForTimeout(300);
  const longest = await page.evaluate(() => window.__longest);
  // The widgets' two start tasks, longest first (base.js measures each), and what each long task held.
  const [starts, tasks] = await page.evaluate(() => {
    const ms = performance.getEntriesByType('measure').filter((m) => /^cspace (start|paint) /.test(m.name));
    const held = ([t, d]) => ms.filter((m) => m.startTime >= t && m.startTime < t + d).map((m) => m.name.slice(7)).join(', ') || 'no widget';
    return [[...ms].sort((a, b) => b.duration - a.duration).slice(0, 4).map((m) => `${m.name.slice(7)} ${m.duration.toFixed(0)} ms`),
      window.__long.map(([t, d]) => `${d.toFixed(0)} ms at ${t.toFixed(0)} ms: ${held([t, d])}`)];
  });
  return { page, cdp, load: { ready_ms: +ready.toFixed(0), longest_task_ms: +longest.toFixed(0), longest_starts: starts, long_tasks: tasks } };
}

const srv = await serve(dir);
const browser = await launch();
const results = {};
const loads = {};
for (const rate of [1, 4]) {
  const { page, cdp, load } = await loadAt(browser, rate);
  loads[rate] = load;
  for (const h of HANDLES.filter((x) => `${x.id} ${x.what}`.includes(only))) {
    (results[`${h.id} ${h.what}`] ??= {})[rate] = await dragFrames(page, cdp, h);
  }
  await page.close();
}
console.log(JSON.stringify({ bench: 'frames', what: 'page load', cpu_x1: loads[1], cpu_x4: loads[4] }));
let worst = { p95: 0, key: '' };
for (const [key, r] of Object.entries(results)) {
  const ratio = +(r[4].p95_ms / Math.max(r[1].p95_ms, 1e-9)).toFixed(2);
  console.log(JSON.stringify({ bench: 'frames', widget: key, cpu_x1: r[1], cpu_x4: r[4], ratio_p95: ratio }));
  if (r[4].p95_ms > worst.p95) worst = { p95: r[4].p95_ms, key };
}
console.log(JSON.stringify({ bench: 'frames', summary: `worst frame p95 at CPU ×4, 360 px: ${worst.p95} ms (${worst.key}); a 60 Hz frame is 16.7 ms` }));
await browser.close();
srv.close();
