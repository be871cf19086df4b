// The notebook tier (issue 16.2): node tests/notebook/run.mjs VENV
//   1. the Python side, in the package's virtual environment (python/tests: the attribute checks, the refusals'
//      messages against the `cspace` command, the example notebook executed headless by nbclient);
//   2. the pure wheel installed in a fresh venv, and its attribute check run in Pyodide (tests/notebook/wheel.mjs);
//   3. JupyterLab for real: a server on loopback started here (its own config, data and runtime folders, a random
//      token), the example notebook opened in Chromium and its cells run one by one; the widget paints, refuses the
//      bad scene in Python, and the readout the notebook prints equals `cspace raster` of the scene it set;
//   4. JupyterLite the same way: the static site scripts/lite.sh built, its kernel Pyodide in the browser, offline;
//   5. the bundled front end under a JSON-model host (MyST's {anywidget}).
// Prints one line per test and a closing "N passed, N failed" (exit 1 on failure).
import { spawn, spawnSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { launch, serve } from '../e2e/browser.mjs';
import { assert, cspace, eq, nativeRaster, shots } from '../e2e/common.mjs';
import { freshVenvTest, pyodideTest } from './wheel.mjs';

const venv = process.argv[2] || path.join(os.homedir(), '.cache/cspace/venv');
const cli = path.resolve(process.env.CSPACE_CLI || 'target/release/cspace');
let passed = 0;
let failed = 0;

function pythonSide() {
  const run = spawnSync(path.join(venv, 'bin/python'), ['-m', 'unittest', 'discover', '-s', 'python/tests', '-v'], {
    encoding: 'utf8',
    env: { ...process.env, CSPACE_CLI: cli },
  });
  process.stdout.write(run.stderr.replace(/^/gm, '    '));
  const ran = Number(/^Ran (\d+) tests?/m.exec(run.stderr)?.[1] ?? 0);
  const bad = [...run.stderr.matchAll(/(?:failures|errors)=(\d+)/g)].reduce((s, m) => s + Number(m[1]), 0);
  const n = run.status === 0 ? ran : Math.max(bad, 1);
  passed += ran - (run.status === 0 ? 0 : bad);
  failed += run.status === 0 ? 0 : n;
  console.log(`  ${run.status === 0 ? 'ok  ' : 'FAIL'} python: ${ran} tests in the package's environment`);
}

const freePort = () => new Promise((resolve) => {
  const s = net.createServer().listen(0, '127.0.0.1', () => {
    const { port } = s.address();
    s.close(() => resolve(port));
  });
});

/** A JupyterLab server on loopback over a copy of the example notebook; resolves to { url, token, stop }. */
async function startLab() {
  const home = fs.mkdtempSync(path.join(os.tmpdir(), 'cspace-lab-'));
  const root = path.join(home, 'notebooks');
  fs.mkdirSync(root);
  fs.copyFileSync('examples/jupyter/lab.ipynb', path.join(root, 'lab.ipynb'));
  const [port, token] = [await freePort(), crypto.randomBytes(16).toString('hex')];
  // No "official Jupyter news?" toast over the cells.
  fs.mkdirSync(path.join(home, 'config/labconfig'), { recursive: true });
  fs.writeFileSync(path.join(home, 'config/labconfig/page_config.json'),
    JSON.stringify({ disabledExtensions: { '@jupyterlab/apputils-extension:announcements': true } }));
  // Every cell in the DOM: JupyterLab 4 draws a long notebook's cells lazily ("windowing"), and a cell not yet drawn
  // has no prompt to read.
  const tracker = path.join(home, 'config/lab/user-settings/@jupyterlab/notebook-extension');
  fs.mkdirSync(tracker, { recursive: true });
  fs.writeFileSync(path.join(tracker, 'tracker.jupyterlab-settings'), JSON.stringify({ windowingMode: 'none' }));
  const env = { ...process.env, JUPYTER_CONFIG_DIR: path.join(home, 'config'), JUPYTER_DATA_DIR: path.join(home, 'data'),
    JUPYTER_RUNTIME_DIR: path.join(home, 'runtime'), IPYTHONDIR: path.join(home, 'ipython'), JUPYTER_PLATFORM_DIRS: '1' };
  const lab = spawn(path.join(venv, 'bin/jupyter-lab'), ['--no-browser', '--ServerApp.ip=127.0.0.1', `--ServerApp.port=${port}`,
    '--ServerApp.port_retries=0', `--IdentityProvider.token=${token}`, `--ServerApp.root_dir=${root}`,
    '--allow-root', '--LabApp.extension_manager=readonly', '--LabApp.news_url=None', '--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate'], { env, stdio: ['ignore', 'ignore', 'pipe'] });
  let log = '';
  lab.stderr.on('data', (d) => (log += d));
  const url = `http://127.0.0.1:${port}/`;
  for (let t = 0; ; t++) {
    const ok = await fetch(`${url}api/status?token=${token}`).then((r) => r.ok, () => false);
    if (ok) break;
    if (t > 120 || lab.exitCode !== null) throw new Error(`JupyterLab did not start:\n${log.slice(-2000)}`);
    await new Promise((r) => setTimeout(r, 500));
  }
  return { url, token, stop: () => { lab.kill(); fs.rmSync(home, { recursive: true, force: true }); }, log: () => log };
}

/** A wait that says what it waited for when it times out. */
async function named(what, wait) {
  try {
    return await wait;
  } catch (e) {
    throw new Error(`${what}: ${e.message.split('\n')[0]}`);
  }
}

/** Runs the notebook's cell k (a code cell) from JupyterLab's own keyboard, and waits until its run is over. A
 * Shift+Enter that JupyterLab took before its kernel connection was up leaves the prompt at "[ ]" (or asks which
 * kernel): pressed again. */
async function runCell(page, k, timeout = 60000) {
  const cell = page.locator('.jp-Notebook .jp-Cell').nth(k);
  await named(`cell ${k} is drawn`, page.waitForFunction((i) => document.querySelectorAll('.jp-Notebook .jp-Cell')[i]?.querySelector('.jp-InputPrompt'), k, { timeout: 30000 }));
  const prompt = () => page.evaluate((i) => document.querySelectorAll('.jp-Notebook .jp-Cell')[i]?.querySelector('.jp-InputPrompt')?.textContent.trim() ?? '', k);
  const before = await prompt();
  for (let attempt = 0; attempt < 4 && (await prompt()) === before; attempt++) {
    // Pressed while the session was still connecting, JupyterLab asks for a kernel: the notebook's own, as a reader would.
    const ask = page.locator('.jp-Dialog .jp-mod-accept');
    if (await ask.isVisible()) await ask.click();
    await cell.locator('.jp-InputArea-editor').click();
    await page.keyboard.press('Shift+Enter');
    await page.waitForFunction(([i, was]) => (document.querySelectorAll('.jp-Notebook .jp-Cell')[i]?.querySelector('.jp-InputPrompt')?.textContent.trim() ?? was) !== was, [k, before], { timeout: 5000 }).catch(() => {});
  }
  await named(`cell ${k} ran`, page.waitForFunction(([i, was]) => {
    const p = document.querySelectorAll('.jp-Notebook .jp-Cell')[i]?.querySelector('.jp-InputPrompt')?.textContent.trim() ?? was;
    return p !== was && /\[\d+\]/.test(p);
  }, [k, before], { timeout }));
}

/** Cell k's last output once it has text (the prompt's number can change a moment before the output is drawn). */
async function outputText(page, k) {
  await named(`cell ${k}'s output`, page.waitForFunction((i) => {
    const outs = document.querySelectorAll('.jp-Notebook .jp-Cell')[i]?.querySelectorAll('.jp-OutputArea-output');
    return !!outs?.length && outs[outs.length - 1].innerText.trim() !== '';
  }, k, { timeout: 30000 }));
  return page.locator('.jp-Notebook .jp-Cell').nth(k).locator('.jp-OutputArea-output').last().innerText();
}

const summary = (n) => ({ occupied: n.occupied, qoComponents: n.qo_components, freeComponents: n.free_components, sameComponent: n.same_component });

/** The example notebook's code cells (their indices among all cells; first the cell that installs the package,
 * where the notebook has one, as JupyterLite's does) and the scene it sets. */
function exampleNotebook(file) {
  const nb = JSON.parse(fs.readFileSync(file, 'utf8'));
  const text = (c) => [c.source].flat().join('');
  const code = nb.cells.flatMap((c, k) => (c.cell_type === 'code' ? [k] : []));
  const install = code.filter((k) => text(nb.cells[k]).includes('%pip install'));
  const rest = code.filter((k) => !install.includes(k));
  const scene = JSON.parse(/scene = (\{[\s\S]*?\n\})/.exec(text(nb.cells[rest[1]]))[1].replace(/,(\s*[\]}])/g, '$1'));
  return { install, code: rest, scene };
}

/** The error box's text for a scene set on a fresh element of the page, once it is ready. */
function errorBoxFor(page, scene) {
  return page.evaluate(async (bad) => {
    const m = document.createElement('cspace-morph');
    m.setAttribute('preset', 'micro');
    document.body.append(m);
    await m.ready;
    m.setAttribute('scene', bad);
    const text = m.querySelector('.cs-error span').textContent;
    m.remove();
    return text;
  }, JSON.stringify(scene));
}

/** The notebook run cell by cell: the widget drawn, the scene from Python, the refusal, the printed readout, and
 * the readout again after a reader's drag; each against the native command. */
async function runNotebook(page, file) {
  const { install, code, scene } = exampleNotebook(file);
  const want = nativeRaster(scene);
  for (const k of install) await runCell(page, k, 180000);
  await runCell(page, code[0]);
  await named('the widget has a readout', page.waitForFunction(() => document.querySelector('.jp-OutputArea cspace-morph')?.readout, null, { timeout: 60000 }));
  const lab = await page.$eval('cspace-morph', (e) => e.readout);
  eq([lab.occupied, lab.freeComponents], [cspace('raster', '--preset', 'lab').occupied, 2], 'the lab preset in the notebook');
  // The scene from Python reaches the widget, which recomputes (and sends its readout back to the kernel).
  await runCell(page, code[1]);
  await named('the new scene reaches the widget', page.waitForFunction((n) => document.querySelector('cspace-morph').readout.occupied === n, want.occupied, { timeout: 30000 }));
  // The bad scene is refused in Python with the error box's message; the widget never sees it.
  await runCell(page, code[2]);
  const refused = (await outputText(page, code[2])).trim();
  eq(refused, `refused: ${await errorBoxFor(page, { arm: { lengths: [1.0, -1.0] }, obstacles: [] })}`, 'the message Python raised against the error box');
  eq(await page.$eval('cspace-morph', (e) => [e.readout.occupied, e.querySelector('.cs-error')?.hidden ?? true]), [want.occupied, true], 'the widget kept its scene');
  await runCell(page, code[3]);
  const printed = JSON.parse(await outputText(page, code[3]));
  eq(printed, summary(want), 'the readout printed in the notebook against cspace raster');
  // A reader's drag reaches Python too: the block moved 0.3 m, the cell run again.
  const moved = await dragBlock(page);
  await runCell(page, code[3]);
  const again = JSON.parse(await outputText(page, code[3]));
  eq(again, summary(nativeRaster(moved.scene)), 'the readout printed after a drag against cspace raster of the dragged scene');
  assert(again.occupied !== printed.occupied, `the drag changed the numbers: ${again.occupied}`);
  return { printed, again };
}

/** JupyterLab's dark theme from its own menu: the widget follows it (its canvas background goes dark). */
async function darkTheme(page) {
  await page.click('.lm-MenuBar-itemLabel:text-is("Settings")');
  await page.click('.lm-Menu-itemLabel:text-is("Theme")');
  await page.click('.lm-Menu-itemLabel:text-is("JupyterLab Dark")');
  await named('the dark theme', page.waitForFunction(() => document.body.dataset.jpThemeLight === 'false'));
  await named('the widget follows it', page.waitForFunction(() => {
    const c = document.querySelector('cspace-morph canvas');
    const t = document.createElement('canvas');
    t.getContext('2d').drawImage(c, -2, -2);
    const [r, g, b] = t.getContext('2d').getImageData(0, 0, 1, 1).data;
    return document.querySelector('.cspace-notebook').dataset.csTheme === 'dark' && r + g + b < 150;
  }, null, { timeout: 10000 }));
  await page.screenshot({ path: `${shots}/notebook-jupyterlab-dark.png` });
}

async function labTest(browser) {
  const lab = await startLab();
  const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
  const consoleLog = [];
  page.on('console', (m) => consoleLog.push(`console.${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => consoleLog.push(`pageerror: ${e.message}`));
  try {
    await page.goto(`${lab.url}lab/tree/lab.ipynb?token=${lab.token}`);
    await named('the notebook opens', page.waitForSelector('.jp-Notebook .jp-Cell', { timeout: 60000 }));
    await named('the kernel is idle', page.waitForSelector('.jp-Notebook-ExecutionIndicator[data-status="idle"]', { timeout: 60000 }));
    const { printed, again } = await runNotebook(page, 'examples/jupyter/lab.ipynb');
    const painted = await chartPixels(page);
    assert(painted.amber > 2000, `the chart painted the C-obstacle: ${JSON.stringify(painted)}`);
    await page.locator('cspace-morph').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${shots}/notebook-jupyterlab.png` });
    await darkTheme(page);
    console.log(`    printed ${JSON.stringify(printed)}; after a drag ${JSON.stringify(again)}; chart ${painted.amber} amber pixels of ${painted.total}`);
  } catch (e) {
    // The evidence: what the page showed, its console, and the server's log.
    fs.mkdirSync('target/e2e-failures', { recursive: true });
    await page.screenshot({ path: 'target/e2e-failures/notebook.png' }).catch(() => {});
    fs.writeFileSync('target/e2e-failures/notebook.log', `${consoleLog.join('\n')}\n--- server ---\n${lab.log()}`);
    console.log('       kept target/e2e-failures/notebook.png and .log');
    throw e;
  } finally {
    await page.close();
    lab.stop();
  }
}

/** JupyterLite (issue 32.3): the site scripts/lite.sh built, served as plain files, its kernel Pyodide in a Worker,
 * with no network. The notebook installs the wheel from the site's own pypi/ and runs as in JupyterLab: the widget
 * paints, the bad scene is refused in Python (so the wheel's check ran, in the browser's WebAssembly: without a
 * runtime it accepts everything and the cell prints nothing), and the readouts equal `cspace raster`. */
async function liteTest(browser) {
  const site = 'target/lite/site';
  assert(fs.existsSync(path.join(site, 'files/lab.ipynb')), `${site} is not built (bash scripts/lite.sh)`);
  // Nothing from the network: Pyodide is the site's own copy, and piplite installs from the site's indexes only.
  const kernel = JSON.parse(fs.readFileSync(path.join(site, 'jupyter-lite.json'), 'utf8'))['jupyter-config-data']
    .litePluginSettings['@jupyterlite/pyodide-kernel-extension:kernel'];
  eq([kernel.pyodideUrl, kernel.disablePyPIFallback, kernel.pipliteUrls.every((u) => u.startsWith('./'))],
    ['./static/pyodide/pyodide.mjs', true, true], `the kernel's settings: ${JSON.stringify(kernel)}`);
  const srv = await serve(site);
  const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
  const consoleLog = [];
  page.on('console', (m) => consoleLog.push(`console.${m.type()}: ${m.text()}`));
  page.on('pageerror', (e) => consoleLog.push(`pageerror: ${e.message}`));
  const t0 = Date.now();
  try {
    await page.goto(`${srv.url}lab/index.html?path=lab.ipynb`);
    await named('the notebook opens', page.waitForSelector('.jp-Notebook .jp-Cell', { timeout: 60000 }));
    await named('Pyodide\'s kernel is idle', page.waitForSelector('.jp-Notebook-ExecutionIndicator[data-status="idle"]', { timeout: 180000 }));
    const started = Date.now() - t0;
    const { printed, again } = await runNotebook(page, path.join(site, 'files/lab.ipynb'));
    const painted = await chartPixels(page);
    assert(painted.amber > 2000, `the chart painted the C-obstacle: ${JSON.stringify(painted)}`);
    await page.locator('cspace-morph').scrollIntoViewIfNeeded();
    await page.screenshot({ path: `${shots}/notebook-jupyterlite.png` });
    console.log(`    kernel idle after ${started} ms, notebook run by ${Date.now() - t0} ms; printed ${JSON.stringify(printed)}; after a drag ${JSON.stringify(again)}`);
  } catch (e) {
    fs.mkdirSync('target/e2e-failures', { recursive: true });
    await page.screenshot({ path: 'target/e2e-failures/jupyterlite.png' }).catch(() => {});
    fs.writeFileSync('target/e2e-failures/jupyterlite.log', consoleLog.join('\n'));
    console.log('       kept target/e2e-failures/jupyterlite.png and .log');
    throw e;
  } finally {
    await page.close();
    srv.close();
  }
}

/** Drags the Morph's block 0.3 m to the right with the mouse; resolves to the widget's readout and scene after. */
async function dragBlock(page) {
  const canvas = page.locator('cspace-morph canvas').first();
  await canvas.scrollIntoViewIfNeeded();
  const box = await canvas.boundingBox();
  const [[x0, y0], [x1, y1]] = await page.$eval('cspace-morph', (el) => [el.worldToScreen(0.75, 0.35), el.worldToScreen(1.05, 0.35)]);
  await page.mouse.move(box.x + x0, box.y + y0);
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + x0 + ((x1 - x0) * k) / 10, box.y + y0 + ((y1 - y0) * k) / 10);
  await page.mouse.up();
  return page.$eval('cspace-morph', (el) => ({ readout: el.readout, scene: el.scene }));
}

/** Pixels of the Morph's chart near its C-obstacle colour. */
function chartPixels(page) {
  return page.$eval('cspace-morph', (el) => {
    const amber = getComputedStyle(el).getPropertyValue('--cs-amber').trim();
    const probe = document.createElement('canvas').getContext('2d');
    probe.fillStyle = amber;
    probe.fillRect(0, 0, 1, 1);
    const [ar, ag, ab] = probe.getImageData(0, 0, 1, 1).data;
    const c = el.querySelectorAll('canvas')[1];
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - ar) + Math.abs(d[i + 1] - ag) + Math.abs(d[i + 2] - ab) < 60) n++;
    return { amber: n, total: d.length / 4 };
  });
}

/** The bundled front end under a host with a JSON model only (as MyST's {anywidget}): the wasm by `wasmUrl`, under
 * the strict CSP; a changed `attributes` reaches the element and the readout comes back through `set`. Like
 * myst-theme's renderer, the model throws on `save_changes`, has no `off`, and the widget lives in a shadow root
 * with the style sheet inside it (issue 32: the readouts threw, the cleanup threw, and the palette was lost). */
async function jsonHostTest(browser) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cspace-host-'));
  const staticDir = 'python/src/cspace_widgets/static';
  for (const f of ['cspace_anywidget.js', 'cspace-widgets.css', 'cspace_wasm_bg.wasm']) fs.copyFileSync(path.join(staticDir, f), path.join(dir, f));
  fs.writeFileSync(path.join(dir, 'favicon.ico'), '');
  fs.writeFileSync(path.join(dir, 'index.html'), '<!doctype html><meta charset="utf-8"><title>A JSON-model host</title>\n'
    + '<div id="out"></div><script type="module" src="host.js"></script>\n');
  fs.writeFileSync(path.join(dir, 'host.js'), `import widget from './cspace_anywidget.js';
const state = { _tag: 'disc-doorway', attributes: { radius: '0.2' }, wasmUrl: './cspace_wasm_bg.wasm' };
const handlers = {};
const model = { get: (k) => state[k], set: (k, v) => { state[k] = v; }, save_changes() { throw new Error('save_changes not implemented'); },
  on: (e, f) => { (handlers[e] ??= []).push(f); } };
const root = document.querySelector('#out').attachShadow({ mode: 'open' });
const link = document.createElement('link');
link.rel = 'stylesheet';
link.href = 'cspace-widgets.css';
const el = document.createElement('div');
root.append(link, el);
const cleanup = widget.render({ model, el });
window.host = { state, root, cleanup, change(attributes) { state.attributes = attributes; for (const f of handlers['change:attributes'] ?? []) f(); } };
// A hostile model (issue 35.6): another tag is refused; attribute names the element does not have are not applied.
const hostile = (st) => ({ get: (k) => st[k], set() {}, on() {} });
const refusals = [];
for (const tag of ['script', 'iframe']) {
  try { widget.render({ model: hostile({ _tag: tag, attributes: { src: 'x.js', srcdoc: '<b>x</b>' }, wasmUrl: './cspace_wasm_bg.wasm' }), el: document.createElement('div') }); refusals.push('rendered'); }
  catch (e) { refusals.push(e.message); }
}
const other = document.createElement('div');
document.body.append(other);
widget.render({ model: hostile({ _tag: 'disc-doorway', attributes: { radius: '0.3', onclick: 'window.pwned = 1', style: 'display:none' }, wasmUrl: './cspace_wasm_bg.wasm' }), el: other });
window.hostile = { refusals, element: other.querySelector('disc-doorway') };
`);
  const srv = await serve(dir, { csp: true });
  const page = await browser.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(e.message));
  try {
    await page.goto(srv.url + 'index.html');
    await named('a readout through the model', page.waitForFunction(() => window.host?.state.readout?.radius === 0.2, null, { timeout: 30000 }));
    for (const r of [0.2, 0.33]) {
      if (r !== 0.2) {
        await page.evaluate((t) => window.host.change({ radius: t }), String(r));
        await page.waitForFunction((x) => window.host.state.readout.radius === x, r);
      }
      const got = await page.evaluate(() => window.host.state.readout);
      const n = cspace('doorway', '--radius', String(r));
      eq([got.freeComponents, got.pathExists], [n.free_components, n.path_exists], `the doorway at r = ${r} through a JSON model`);
    }
    const palette = await page.evaluate(() => {
      const w = window.host.root.querySelector('disc-doorway');
      const cs = getComputedStyle(w);
      return [cs.getPropertyValue('--cs-bg').trim(), cs.backgroundColor, getComputedStyle(w.querySelector('canvas')).backgroundColor];
    });
    eq(palette, ['#ffffff', 'rgb(255, 253, 249)', 'rgb(255, 255, 255)'], 'the palette inside the shadow root (--cs-bg, the panel, a canvas)');
    const hostile = await page.evaluate(() => ({ refusals: window.hostile.refusals,
      attributes: window.hostile.element.getAttributeNames().filter((n) => n !== 'class'), scripts: document.querySelectorAll('script:not([src="host.js"]), iframe').length }));
    assert(hostile.refusals.every((m) => m.includes('is not a widget')), `other tags refused: ${hostile.refusals}`);
    eq([hostile.attributes, hostile.scripts], [['radius'], 0], 'only the element\'s own attributes applied; no script or iframe made');
    const cleaned = await page.evaluate(() => { window.host.cleanup(); return window.host.root.querySelector('disc-doorway'); });
    eq(cleaned, null, 'the cleanup frees the widget without throwing');
    eq(problems, [], 'console errors under the strict CSP');
  } finally {
    await page.close();
    srv.close();
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

/** Runs one browser test, counting it. */
async function run(name, fn) {
  const t0 = Date.now();
  try {
    await fn();
    passed++;
    console.log(`  ok   ${name} (${Date.now() - t0} ms)`);
  } catch (e) {
    failed++;
    console.log(`  FAIL ${name}\n       ${e.message}`);
  }
}

pythonSide();
let wasmtimeAnswers = null;
await run('the pure wheel (py3-none-any) in a fresh venv: pip install, a refusal with the command\'s message', () => {
  wasmtimeAnswers = freshVenvTest(path.join(venv, 'bin/python'), cli);
});
await run('the wheel\'s attribute check in Pyodide (JupyterLite\'s runtime): the answers wasmtime gave', async () => {
  assert(wasmtimeAnswers, 'the fresh venv gave no answers to compare with');
  await pyodideTest(wasmtimeAnswers);
});
const browser = await launch();
await run('JupyterLab: the example notebook in Chromium', () => labTest(browser));
await run('JupyterLite: the example notebook with the wheel, Pyodide in the browser, offline', () => liteTest(browser));
await run('the bundled front end under a JSON-model host (MyST\'s {anywidget}), strict CSP', () => jsonHostTest(browser));
await browser.close();
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
