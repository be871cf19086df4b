// The reader essentials in Firefox ESR and WebKitGTK (Safari's engine), through W3C WebDriver, against the site
// served under the strict CSP: node tests/webdriver/run.mjs [dist-dir] [engine…]
// For every widget: ready, the preset readouts equal to the native `cspace` command, one mouse drag, one keyboard
// move, one refused attribute with its message, and no error in the page. Prints a line per check and a closing
// "N passed, N failed" (exit 1 on failure). An engine whose browser or driver is missing fails, never skips.
import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { KEY, Session, startDriver } from './client.mjs';
import { torusPicture } from '../e2e/torus-picture.mjs';
import { WIDGET_SELECTOR, WIDGET_TAGS } from '../../web/interface.js';

const dir = process.argv[2] || 'dist';
const only = process.argv.slice(3);
const cli = path.resolve(process.env.CSPACE_CLI || 'target/release/cspace');
const native = (...args) => JSON.parse(execFileSync(cli, args, { encoding: 'utf8' }));
const nativeRaster = (scene) => {
  const f = path.join(os.tmpdir(), `cspace-wd-${process.pid}.json`);
  fs.writeFileSync(f, JSON.stringify(scene));
  return native('raster', f);
};
/** `cspace raster3` of a scene (the Workbench preset when none) with the third link, n and three slices. */
const nativeRaster3 = (scene, l3 = 0.5, n = 180) => {
  const args = ['raster3', '--l3', String(l3), '--n', String(n), '--slices', '3'];
  if (!scene) return native(...args, '--preset', 'workbench');
  const f = path.join(os.tmpdir(), `cspace-wd3-${process.pid}.json`);
  fs.writeFileSync(f, JSON.stringify(scene));
  return native(...args, f);
};
const sameT3 = (r, n, what) => eq([r.occupied, r.qoComponents, r.freeComponents, r.slices.map((x) => x.occupied)],
  [n.occupied, n.qo_components, n.free_components, n.slices.map((x) => x.occupied)], what);
const shots = 'target/webdriver-shots';
fs.mkdirSync(shots, { recursive: true });

const ENGINES = {
  firefox: {
    driver: ['geckodriver', (port) => ['--port', String(port)]],
    capabilities: { browserName: 'firefox', 'moz:firefoxOptions': { binary: '/usr/bin/firefox-esr', args: ['-headless', '-width', '1100', '-height', '900'] } },
  },
  webkit: {
    driver: ['xvfb-run', (port) => ['-a', '-s', '-screen 0 1280x1024x24', 'WebKitWebDriver', `--port=${port}`]],
    // Under Xvfb, WebKit's GPU painting and compositing run on Mesa's software GL, and about one run in ten its web
    // process died mid-test (dmesg: segfaults in swrast_dri.so from SkiaGPUWorker and the compositor thread, and a
    // trap in libwebkit2gtk's compositor, the same instruction each time). Skia's CPU painting without compositing
    // draws the same page: 14 runs in a row without a crash. (WebKit here had no WebGL2 either way: the glued torus
    // is its canvas-2D fallback.) A reader's WebKit paints on a real GPU.
    env: { WEBKIT_SKIA_ENABLE_CPU_RENDERING: '1', WEBKIT_DISABLE_COMPOSITING_MODE: '1' },
    capabilities: { browserName: 'MiniBrowser', 'webkitgtk:browserOptions': { binary: '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser', args: ['--automation'] } },
  },
};

function assert(cond, msg) {
  if (!cond) throw new Error(msg);
}
function eq(a, b, msg) {
  if (JSON.stringify(a) !== JSON.stringify(b)) throw new Error(`${msg}: got ${JSON.stringify(a)}, want ${JSON.stringify(b)}`);
}
function close(a, b, tol, msg) {
  if (!(Math.abs(a - b) <= tol)) throw new Error(`${msg}: got ${a}, want ${b} ± ${tol}`);
}

/** Serves `dir` with the strict CSP; resolves to { url, close }. */
function serve() {
  return new Promise((resolve, reject) => {
    const p = spawn(process.execPath, ['scripts/serve.mjs', dir, '--port', '0', '--csp'], { stdio: ['ignore', 'pipe', 'inherit'] });
    p.stdout.on('data', (d) => {
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(String(d));
      if (m) resolve({ url: m[0], close: () => p.kill() });
    });
    p.on('exit', (code) => reject(new Error(`server exited ${code}`)));
  });
}

/** Loads the chapter and waits until every widget has its first readout; then records page errors from there on. */
async function openChapter(s, url) {
  await s.go(url + 'index.html');
  await s.runAsync(`
    for (const tag of ${JSON.stringify(WIDGET_TAGS)}) await customElements.whenDefined(tag);
    const ws = [...document.querySelectorAll(${JSON.stringify(WIDGET_SELECTOR)})];
    try {
      await Promise.all(ws.map((w) => w.ready));
    } catch (e) {
      // Say what each widget says, and whether the wasm trapped (a start-up failure once showed only a stack).
      const notes = ws.filter((w) => w._lastError || !w.readout).map((w) => (w.id || w.localName) + ': ' + (w._lastError || 'no readout'));
      throw new Error(String(e && e.message) + ' | crash cards: ' + document.querySelectorAll('.cs-crash').length + ' | ' + notes.join('; '));
    }
    window.__problems = [];
    addEventListener('error', (e) => __problems.push('error: ' + e.message));
    addEventListener('unhandledrejection', (e) => __problems.push('rejection: ' + e.reason));
    document.addEventListener('securitypolicyviolation', (e) => __problems.push('csp: ' + e.violatedDirective));
    const err = console.error.bind(console);
    console.error = (...a) => { __problems.push('console.error: ' + a.join(' ')); err(...a); };
    return ws.length;`);
}

/** Scrolls a widget's canvas to the middle and returns the viewport point of a world point on it. */
function screenPoint(s, id, canvas, x, y) {
  return s.run(`
    const [id, canvas, x, y] = arguments;
    const e = document.getElementById(id);
    const c = e.querySelector(canvas);
    c.scrollIntoView({ block: 'center' });
    const b = c.getBoundingClientRect();
    const [px, py] = canvas === '.cs-torus' ? e.torusToScreen(x, y) : e.worldToScreen(x, y);
    return [b.left + px, b.top + py];`, id, canvas, x, y);
}

/** Pixels of the C-obstacle's amber on the lab's glued torus, as the reader sees it (tests/e2e/torus-picture.mjs). */
const torusAmber = async (s) => (await s.runAsync(`return await (${torusPicture})(document.getElementById('morph-lab'));`)).amber;

// As a JSON string, parsed here: a driver that parses the page's numbers itself may round them by an ulp.
const readout = async (s, id) => JSON.parse(await s.run('return JSON.stringify(document.getElementById(arguments[0]).readout);', id));

const checks = [
  ['every widget is ready and its presets read what the native command prints', async (s, url) => {
    await openChapter(s, url);
    const lab = await readout(s, 'morph-lab');
    const n = native('raster', '--preset', 'lab');
    eq([lab.occupied, lab.qoComponents, lab.freeComponents, lab.rowCounts], [n.occupied, n.qo_components, n.free_components, n.row_counts], 'the lab');
    const micro = await readout(s, 'morph-micro');
    eq([micro.occupied, micro.rowCounts[180]], [2015, 29], 'micro');
    const d = await readout(s, 'doorway');
    close(d.freeArea, native('doorway', '--radius', String(d.radius)).free_area, 1e-9, 'doorway free area');
    const l = await readout(s, 'lens');
    eq([l.sigma1, l.sigma2], native('jacobian', '--lengths', '1,1', '--q-deg', '45,90').sigma, 'the Lens');
    const st = await readout(s, 'studio');
    eq([st.vertexCount, st.area], [native('star', '--preset', 'star', '--theta-deg', '0').vertex_count, 1.42], 'the studio');
    const f7 = await readout(s, 'studio-f7');
    eq(f7.collision, true, 'F.7 at qa');
    sameT3(await readout(s, 't3'), nativeRaster3(null), 'the T³ slices');
    const styled = await s.run("return [getComputedStyle(document.getElementById('morph-lab')).borderTopLeftRadius, getComputedStyle(document.querySelector('#morph-lab .cs-sw')).width];");
    eq(styled, ['10px', '18px'], 'the widget styles load under the CSP');
    eq(await s.run('return __problems;'), [], 'page errors');
  }],
  ['a mouse drag on every widget ends where the native command says', async (s) => {
    const scene = async (id) => JSON.parse(await s.run('return JSON.stringify(document.getElementById(arguments[0]).scene);', id));
    for (const [id, canvas, at, after] of [
      ['morph-lab', '.cs-ws', [0.75, 0.35], async (r) => {
        const n = nativeRaster(await scene('morph-lab'));
        eq([r.occupied, r.freeComponents, r.rowCounts], [n.occupied, n.free_components, n.row_counts], 'the lab');
      }],
      ['doorway', '.cs-room', [2, 3.75], async (r) => close(r.freeArea, native('doorway', '--radius', String(r.radius), '--crate-at', r.crate.join(',')).free_area, 1e-9, 'the doorway')],
      ['lens', '.cs-ws', [0, Math.SQRT2], async (r) => {
        // The readout's q is rounded to 1e-9°, so the native σ at that q agrees to about 1e-11.
        const n = native('jacobian', '--lengths', '1,1', '--q-deg', r.q.join(',')).sigma;
        close(r.sigma1, n[0], 1e-9, 'the Lens σ1');
        close(r.sigma2, n[1], 1e-9, 'the Lens σ2');
      }],
      ['t3', '.cs-ws', [0.75, 1.25], async (r) => sameT3(r, nativeRaster3(await scene('t3')), 'the T³ slices, block dragged')],
      ['studio', '.cs-studio-plane', [2, 2], async (r) => {
        const n = native('star', '--robot', JSON.stringify(r.robot), '--obstacle', JSON.stringify(r.obstacle), '--theta-deg', String(r.theta));
        eq([r.vertexCount, r.area], [n.vertex_count, n.area], 'the studio');
      }],
    ]) {
      const before = JSON.stringify(await readout(s, id));
      const [x, y] = await screenPoint(s, id, canvas, ...at);
      try {
        await s.drag(Array.from({ length: 11 }, (_, k) => [x + 3 * k, y - 2 * k]));
      } catch (e) {
        const vp = await s.run('return [innerWidth, innerHeight];');
        throw new Error(`${id}: dragging from (${x}, ${y}) in a ${vp} viewport: ${e.message}`);
      }
      const r = await readout(s, id);
      assert(JSON.stringify(r) !== before, `${id}: the drag changed the readout`);
      await after(r);
    }
    eq(await s.run('return __problems;'), [], 'page errors');
  }],
  ['the arrow keys move what each focused figure holds', async (s) => {
    for (const [id, canvas, read, want] of [
      ['morph-lab', '.cs-ws', (r) => r.obstacles[0].centre[0], 0.06],
      ['doorway', '.cs-room', (r) => r.crate[0], 0.06],
      ['lens', '.cs-ws', (r) => r.q[0], 3],
      ['studio', '.cs-studio-plane', (r) => r.pose[0], 0.06],
    ]) {
      if (id === 'lens') await s.run("const e = document.getElementById('lens'); e.act((h) => h.set('q', '[45, 90]'));");
      if (id === 'studio') await s.run("const e = document.getElementById('studio'); e.act((h) => h.act('pick', [0]));");
      const before = read(await readout(s, id));
      await s.run('document.getElementById(arguments[0]).querySelector(arguments[1]).focus();', id, canvas);
      await s.keys(KEY.ArrowRight, KEY.ArrowRight, KEY.ArrowRight);
      close(read(await readout(s, id)) - before, want, 1e-9, `${id}: three presses of →`);
    }
    const n = nativeRaster(JSON.parse(await s.run("return JSON.stringify(document.getElementById('morph-lab').scene);")));
    eq((await readout(s, 'morph-lab')).occupied, n.occupied, 'the lab after the keys, against the native raster');
  }],
  ['the glued torus draws in this engine (WebGL2 or its canvas-2D fallback), a drag turns it and hover ghosts the cell', async (s) => {
    const before = (await readout(s, 'morph-lab')).torus;
    assert(before.shown && ['webgl2', 'canvas2d'].includes(before.renderer), `the panel: ${JSON.stringify(before)}`);
    const [x, y] = await screenPoint(s, 'morph-lab', '.cs-torus', 20, 30);
    const amber = await torusAmber(s);
    assert(amber > 2000, `the C-obstacle's amber on the surface (${before.renderer}): ${amber} px`);
    await s.drag(Array.from({ length: 7 }, (_, k) => [x + 10 * k, y]));
    const turned = (await readout(s, 'morph-lab')).torus;
    eq(turned.yawDeg, before.yawDeg + 30, `a 60 px drag turns the torus 30° (${before.renderer})`);
    console.log(`       ${before.renderer}: ${amber} amber px on the surface`);
    // WebDriver moves the pointer to whole pixels, so the cell under it may be the next one over.
    const [hx, hy] = await screenPoint(s, 'morph-lab', '.cs-torus', -40, 20);
    await s.hover(hx, hy);
    const q = (await readout(s, 'morph-lab')).hover?.q;
    assert(q && Math.abs(q[0] + 40) <= 1 && Math.abs(q[1] - 20) <= 1, `hover on the surface ghosts the cell at (−40°, 20°) or next to it: ${q}`);
    eq(await s.run('return __problems;'), [], 'page errors');
  }],
  ['a refused attribute on every widget says why, and the widget keeps its state', async (s) => {
    for (const [id, attr, value] of [['morph-top', 'resolution', '7'], ['doorway', 'radius', '-1'], ['lens', 'lengths', '[1]'], ['studio', 'robot', '[[0,0],[1,0]]']]) {
      const res = await s.runAsync(`
        const [id, attr, value] = args;
        const e = document.getElementById(id);
        const before = JSON.stringify(e.readout);
        const msg = await new Promise((resolve) => {
          e.addEventListener('error', (ev) => resolve(ev.detail.message), { once: true });
          e.setAttribute(attr, value);
          setTimeout(() => resolve(null), 3000);
        });
        const box = e.querySelector('.cs-error');
        return { msg, shown: !box.hidden && box.textContent.includes(msg), kept: JSON.stringify(e.readout) === before };`, id, attr, value);
      assert(res.msg && res.msg.includes(attr), `${id}: the message names ${attr}: ${res.msg}`);
      assert(res.shown && res.kept, `${id}: shown and kept: ${JSON.stringify(res)}`);
    }
    eq(await s.run('return __problems;'), [], 'page errors');
  }],
  ['the chapter\'s formulas are MathML this engine lays out, displays as blocks, and a concealed answer stays hidden', async (s) => {
    const res = await s.run(`
      for (const d of document.querySelectorAll('details')) d.open = true;
      const maths = [...document.querySelectorAll('.tex > math')];
      const visible = maths.filter((m) => !m.closest('[hidden]'));
      const sized = visible.filter((m) => { const b = m.getBoundingClientRect(); return b.width > 0 && b.height > 0; }).length;
      const blocks = [...document.querySelectorAll('div.tex > math')].filter((m) => !m.closest('[hidden]') && getComputedStyle(m).display.startsWith('block')).length;
      const displays = [...document.querySelectorAll('div.tex > math')].filter((m) => !m.closest('[hidden]')).length;
      const strip = document.querySelector('#doorway .cs-readout')?.textContent ?? '';
      return { n: maths.length, visible: visible.length, sized, blocks, displays, concealed: !/separate at r = 0\\.300/.test(strip) };`);
    assert(res.n >= 40 && res.sized === res.visible, `formulas laid out: ${JSON.stringify(res)}`);
    eq(res.blocks, res.displays, 'display formulas are blocks');
    assert(res.concealed, 'the doorway exercise\'s answer is not in the readout before Check');
  }],
];

const srv = await serve();
let passed = 0;
let failed = 0;
for (const [engine, spec] of Object.entries(ENGINES).filter(([e]) => !only.length || only.includes(e))) {
  let driver;
  let s;
  try {
    driver = await startDriver(spec.driver[0], spec.driver[1], spec.env);
    s = await Session.create(driver, spec.capabilities);
    await s.cmd('POST', '/timeouts', { script: 60000, pageLoad: 60000 });
  } catch (e) {
    failed += checks.length;
    console.log(`  FAIL ${engine}: the browser did not start\n       ${e.message}`);
    driver?.stop();
    continue;
  }
  for (const [name, fn] of checks) {
    const t0 = Date.now();
    try {
      await fn(s, srv.url);
      passed++;
      console.log(`  ok   ${engine}: ${name} (${Date.now() - t0} ms)`);
    } catch (e) {
      failed++;
      console.log(`  FAIL ${engine}: ${name}\n       ${e.message}`);
    }
  }
  try {
    fs.writeFileSync(`${shots}/${engine}-chapter.png`, await s.screenshot());
  } catch { /* a screenshot is for people */ }
  await s.close();
  driver.stop();
}
srv.close();
console.log(`webdriver: ${passed} passed, ${failed} failed`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
