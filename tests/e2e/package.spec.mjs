// The author's package (issue 15.1, 15.2): `npm pack` of target/package installs into an empty folder, and a page
// that imports it from node_modules works in Chromium under the strict CSP; its custom-elements.json and TypeScript
// declarations match what the elements observe and read out.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ELEMENTS, WIDGET_TAGS } from '../../web/interface.js';
import { serve } from './browser.mjs';
import { assert, eq, isProblem } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

/** Packs once per run: the tarball's path. */
let packed = null;
function pack() {
  packed ??= execFileSync(process.execPath, ['scripts/package.mjs', '--pack'], { encoding: 'utf8' }).trim().split('\n').pop();
  return packed;
}

test('npm pack: a versioned tarball with the elements, the hashed wasm, the manifest, the types and a README', async () => {
  const tgz = pack();
  const version = JSON.parse(fs.readFileSync('package.json', 'utf8')).version;
  eq(path.basename(tgz), `cspace-widgets-${version}.tgz`, 'tarball name');
  const files = execFileSync('tar', ['tzf', tgz], { encoding: 'utf8' }).trim().split('\n').map((f) => f.replace(/^package\//, '')).sort();
  console.log(`    ${path.basename(tgz)}: ${files.length} files: ${files.join(', ')}`);
  for (const f of ['package.json', 'README.md', 'LICENSE', 'cspace-widgets.js', 'cspace-widgets.css', 'cspace-palette.css', 'custom-elements.json', 'cspace-widgets.d.ts', 'wasm.js']) {
    assert(files.includes(f), `the tarball holds ${f}`);
  }
  const hashed = files.filter((f) => /^pkg\/cspace_wasm(_bg)?\.[0-9a-f]{10}\.(js|wasm)$/.test(f));
  eq(hashed.length, 2, `the wasm and its glue under content-hashed names: ${hashed}`);
  assert(!files.some((f) => /\.html$|^tests\/|\.rs$/.test(f)), 'no pages, tests or sources');
  const manifest = JSON.parse(execFileSync('tar', ['xzfO', tgz, 'package/package.json'], { encoding: 'utf8' }));
  eq([manifest.name, manifest.version, manifest.types, manifest.customElements, manifest.license], ['cspace-widgets', version, './cspace-widgets.d.ts', './custom-elements.json', 'MIT OR Apache-2.0'], 'package.json (with its licence, issue 32)');
});

test('the package installs into an empty folder and a page importing it from node_modules works (strict CSP)', async ({ browser }) => {
  const tgz = pack();
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cspace-author-'));
  fs.writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ name: 'my-chapter', private: true }));
  execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', tgz], { cwd: dir, stdio: 'pipe' });
  fs.writeFileSync(path.join(dir, 'favicon.ico'), '');
  fs.writeFileSync(path.join(dir, 'index.html'), `<!doctype html><meta charset="utf-8"><title>My chapter</title>
<script type="module" src="node_modules/cspace-widgets/cspace-widgets.js"></script>
<cspace-morph id="m" preset="micro"></cspace-morph>
<torus-slices id="t" resolution="3"></torus-slices>`);
  const srv = await serve(dir, { csp: true });
  const page = await browser.newPage();
  const problems = [];
  const wasm = [];
  page.on('console', (m) => { if (isProblem(m)) problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('request', (r) => { if (r.url().endsWith('.wasm')) wasm.push(r.url()); });
  page.on('response', (r) => { if (r.status() >= 400) problems.push(`${r.status()} ${r.url()}`); });
  try {
    await page.goto(srv.url + 'index.html');
    await page.waitForFunction(() => document.querySelector('#m').readout && document.querySelector('#t').readout, null, { timeout: 30000 });
    const r = await page.evaluate(() => [document.querySelector('#m').readout.occupied, document.querySelector('#t').readout.occupied]);
    eq(r[0], 2015, 'the micro Morph from the installed package');
    assert(r[1] > 0, 'the T³ widget from the installed package');
    assert(wasm.length === 1 && /cspace_wasm_bg\.[0-9a-f]{10}\.wasm$/.test(wasm[0]), `one hashed wasm fetched: ${wasm}`);
    eq(problems, [], 'console problems');
  } finally {
    await page.close();
    srv.close();
    fs.rmSync(dir, { recursive: true, force: true });
  }
});

/** The packed tarball installed into a fresh folder (offline, from the tarball alone): the folder. */
function installed(prefix) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), prefix));
  fs.writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ name: 'my-chapter', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', pack()], { cwd: dir, stdio: 'pipe' });
  return dir;
}

/** Serves `dir` under the strict CSP and waits until the page's two widgets are ready: their readouts, the files
 * that failed, and the page's problems. */
async function readyIn(browser, dir, page = 'index.html') {
  const srv = await serve(dir, { csp: true });
  const tab = await browser.newPage();
  const problems = [];
  tab.on('console', (m) => { if (isProblem(m)) problems.push(m.text()); });
  tab.on('pageerror', (e) => problems.push(e.message));
  tab.on('response', (r) => { if (r.status() >= 400) problems.push(`${r.status()} ${r.url()}`); });
  try {
    await tab.goto(srv.url + page);
    await tab.waitForFunction(() => document.querySelector('#m')?.readout && document.querySelector('#bar')?.readout, null, { timeout: 30000 });
    const seen = await tab.evaluate(() => ({ occupied: document.querySelector('#m').readout.occupied, pieces: document.querySelector('#bar').readout.components,
      panel: getComputedStyle(document.querySelector('#m')).backgroundColor }));
    return { seen, problems };
  } finally {
    await tab.close();
    srv.close();
  }
}

const CONSUMER_HTML = (script) => `<!doctype html><meta charset="utf-8"><title>My chapter</title>
<script type="module" src="${script}"></script>
<cspace-morph id="m" preset="micro"></cspace-morph>
<four-bar-linkage id="bar"></four-bar-linkage>`;

// Issue 32: an author's bundler finds the wasm and the stylesheet with no hand edits, by either route.
test('bundled by Vite (the default entry: assets found through new URL(…, import.meta.url)) and by esbuild (the inline entry)', async ({ browser }) => {
  const vite = installed('cspace-vite-');
  const esb = installed('cspace-esbuild-');
  try {
    fs.writeFileSync(path.join(vite, 'main.js'), "import 'cspace-widgets';\n");
    fs.writeFileSync(path.join(vite, 'index.html'), CONSUMER_HTML('/main.js'));
    execFileSync(process.execPath, [path.resolve('node_modules/vite/bin/vite.js'), 'build', '--logLevel', 'error'], { cwd: vite, stdio: 'pipe' });
    fs.writeFileSync(path.join(vite, 'dist/favicon.ico'), '');
    const v = await readyIn(browser, path.join(vite, 'dist'));
    fs.writeFileSync(path.join(esb, 'main.js'), "import 'cspace-widgets/inline';\n");
    fs.mkdirSync(path.join(esb, 'out'));
    execFileSync(path.resolve('node_modules/.bin/esbuild'), ['main.js', '--bundle', '--format=esm', '--log-level=error', '--outfile=out/app.js'], { cwd: esb, stdio: 'pipe' });
    fs.writeFileSync(path.join(esb, 'out/index.html'), CONSUMER_HTML('app.js'));
    fs.writeFileSync(path.join(esb, 'out/favicon.ico'), '');
    const e = await readyIn(browser, path.join(esb, 'out'));
    for (const [name, r] of [['Vite', v], ['esbuild', e]]) {
      eq([r.seen.occupied, r.seen.pieces], [2015, 2], `${name}: the micro Morph and the four-bar`);
      eq(r.seen.panel, 'rgb(255, 253, 249)', `${name}: the stylesheet and its palette applied`);
      eq(r.problems, [], `${name}: nothing failed to load`);
    }
    console.log(`    Vite: ${fs.readdirSync(path.join(vite, 'dist/assets')).join(', ')}; esbuild: out/app.js ${fs.statSync(path.join(esb, 'out/app.js')).size} bytes`);
  } finally {
    fs.rmSync(vite, { recursive: true, force: true });
    fs.rmSync(esb, { recursive: true, force: true });
  }
});

test('custom-elements.json and the TypeScript declarations match the elements: attributes, events, readout keys', async ({ browser, url }) => {
  pack();
  const cem = JSON.parse(fs.readFileSync('target/package/custom-elements.json', 'utf8'));
  const dts = fs.readFileSync('target/package/cspace-widgets.d.ts', 'utf8');
  const decls = Object.fromEntries(cem.modules.map((m) => [m.declarations[0].tagName, m.declarations[0]]));
  eq(Object.keys(decls).sort(), Object.keys(ELEMENTS).sort(), 'every element in the manifest');
  const page = await browser.newPage();
  await page.goto(url + 'index.html');
  await page.waitForFunction((tags) => tags.every((t) => document.querySelector(t)?.readout), WIDGET_TAGS);
  const live = await page.evaluate((tags) => Object.fromEntries(tags.map((t) => [t, {
    observed: customElements.get(t).observedAttributes ?? [],
    readout: document.querySelector(t)?.readout ? Object.keys(document.querySelector(t).readout) : null,
  }])), Object.keys(ELEMENTS));
  for (const [tag, d] of Object.entries(decls)) {
    const attrs = d.attributes.map((a) => a.name);
    for (const a of live[tag].observed) assert(attrs.includes(a), `${tag}: observed attribute ${a} is in the manifest`);
    assert(d.attributes.every((a) => a.type?.text && a.description), `${tag}: every attribute has a type and a description`);
    eq(d.events.map((e) => e.name), ELEMENTS[tag].events.map((e) => e.name), `${tag}: events`);
    assert(dts.includes(`${JSON.stringify(tag)}: ${ELEMENTS[tag].className}Element;`), `${tag} in HTMLElementTagNameMap`);
    if (!live[tag].readout) continue;
    const name = ELEMENTS[tag].className.replace(/Element$/, '');
    const body = dts.slice(dts.indexOf(`export interface ${name}Readout {`)).split('\n}\n')[0];
    const keys = [...body.matchAll(/^  ([A-Za-z0-9_]+):/gm)].map((m) => m[1]);
    eq(keys.sort(), [...live[tag].readout].sort(), `${tag}: the declared readout keys are the live readout's`);
  }
  await page.close();
});

test('the author\'s guide lists every attribute of every element, as the interface declares it', async ({ browser, url }) => {
  const page = await browser.newPage();
  await page.goto(url + 'embed.html');
  const tables = await page.$$eval('table.cs-attributes', (ts) => ts.map((t) => [t.dataset.element, [...t.querySelectorAll('tbody tr td:first-child')].map((td) => td.textContent)]));
  eq(tables.map(([tag]) => tag).sort(), Object.keys(ELEMENTS).sort(), 'one table per element');
  for (const [tag, names] of tables) {
    eq(names, [...ELEMENTS[tag].attributes, ...ELEMENTS[tag].flags].map((a) => a.name), `${tag}: the guide's rows`);
  }
  assert(!(await page.content()).includes('<!-- attributes of'), 'no table left unwritten');
  await page.close();
});
