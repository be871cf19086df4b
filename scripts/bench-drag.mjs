// The drag benchmark on a phone-class CPU (issue 12): Chromium at 360 × 740 with CPU throttling ×4, the real
// pointer path of each widget's main handle (pointer event → wasm → readout → paint → layout, on the main thread), timed
// in the page around each dispatched pointermove. Prints one JSON line per widget and a summary line; the same run
// without throttling is the baseline, so the ratio is measured in this process. Not a test: machines are noisy.
//   node scripts/bench-drag.mjs [dist] [moves] [only: a substring of the handles' names, e.g. "doorway"]
import { launch, serve } from '../tests/e2e/browser.mjs';
import { WIDGET_SELECTOR } from '../web/interface.js';

const dir = process.argv[2] || 'dist';
const moves = Number(process.argv[3] || 60);
const only = process.argv[4] || '';
const HANDLES = [
  { id: 'morph-lab', canvas: '.cs-ws', at: [0.75, 0.35], what: 'block' },
  { id: 'doorway', canvas: '.cs-room', at: [2, 3.75], what: 'crate' },
  { id: 'doorway', canvas: '.cs-room', at: [1, 1], what: 'start disc' },
  { id: 'lens', canvas: '.cs-ws', at: [0, Math.SQRT2], what: 'tip' },
  { id: 'studio', canvas: '.cs-studio-plane', at: [2, 2], what: 'vertex' },
  { id: 'studio', canvas: '.cs-studio-plane', at: [0.55, 1.38], what: 'robot' },
  // The glued torus turned by a drag that starts on its surface at (θ1, θ2) = (20°, 30°).
  { id: 'morph-lab', canvas: '.cs-torus', at: [20, 30], what: 'torus turn', torus: true },
  // Exercise 5's block (every slice and the stack follow it) and Exercise 6's east wall (the heading strip follows).
  { id: 't3', canvas: '.cs-ws', at: [0.75, 1.25], what: 'T³ block' },
  { id: 'planner', canvas: '.cs-plane', obstacle: 1, what: 'wall' },
];

/** Drags one handle `moves` times in the page; returns the per-move times in ms. */
function dragInPage({ id, canvas, at, moves, torus, obstacle }) {
  const e = document.getElementById(id);
  const c = e.querySelector(canvas);
  c.scrollIntoView({ block: 'center' });
  const b = c.getBoundingClientRect();
  const [wx, wy] = obstacle === undefined ? at : e.readout.obstacles[obstacle].centre;
  const [px, py] = torus ? e.torusToScreen(wx, wy) : e.worldToScreen(wx, wy);
  const ev = (type, x, y, target) => target.dispatchEvent(new PointerEvent(type, {
    bubbles: true, cancelable: true, pointerId: 7, pointerType: 'mouse', isPrimary: true, buttons: 1,
    clientX: b.left + x, clientY: b.top + y,
  }));
  ev('pointerdown', px, py, c);
  const times = [];
  for (let k = 1; k <= moves; k++) {
    const a = (k / moves) * 2 * Math.PI;
    const t0 = performance.now();
    ev('pointermove', px + 25 * Math.sin(a), py + 18 * (1 - Math.cos(a)), document);
    void document.documentElement.offsetHeight; // the readout's layout is part of reaching the reader
    times.push(performance.now() - t0);
  }
  ev('pointerup', px, py, document);
  e.reset?.();
  return times;
}

const quantile = (xs, q) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
};

const srv = await serve(dir);
const browser = await launch();
const results = {};
for (const rate of [1, 4]) {
  const page = await browser.newPage({ viewport: { width: 360, height: 740 }, deviceScaleFactor: 2, hasTouch: true, isMobile: true });
  await page.goto(srv.url + 'index.html');
  await page.waitForFunction((sel) => [...document.querySelectorAll(sel)].every((e) => e.readout), WIDGET_SELECTOR);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate });
  for (const h of HANDLES.filter((x) => `${x.id} ${x.what}`.includes(only))) {
    const times = await page.evaluate(dragInPage, { ...h, moves });
    const key = `${h.id} ${h.what}`;
    const r = { median_ms: +quantile(times, 0.5).toFixed(2), p95_ms: +quantile(times, 0.95).toFixed(2), moves };
    (results[key] ??= {})[rate] = r;
  }
  await page.close();
}
let worst = 0;
for (const [key, r] of Object.entries(results)) {
  const line = { bench: 'drag', widget: key, cpu_x1: r[1], cpu_x4: r[4], ratio_p95: +(r[4].p95_ms / r[1].p95_ms).toFixed(2), budget_ms: 16, within: r[4].p95_ms <= 16 };
  worst = Math.max(worst, r[4].p95_ms);
  console.log(JSON.stringify(line));
}
console.log(JSON.stringify({ bench: 'drag', summary: `worst p95 at CPU ×4, 360 px: ${worst.toFixed(2)} ms (budget 16 ms)`, within: worst <= 16 }));
await browser.close();
srv.close();
