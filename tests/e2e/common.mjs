// Helpers shared by the end-to-end spec files.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { WIDGET_SELECTOR } from '../../web/interface.js';

export const shots = 'target/e2e-shots';
fs.mkdirSync(shots, { recursive: true });
// The native command: CSPACE_CLI, or the release build (npm test points it at the debug build cargo test made).
const cli = path.resolve(process.env.CSPACE_CLI || 'target/release/cspace');

export function assert(cond, msg) {
  if (!cond) throw new Error(msg);
}
export function eq(a, b, msg) {
  if (JSON.stringify(a) !== JSON.stringify(b)) throw new Error(`${msg}: got ${JSON.stringify(a)}, want ${JSON.stringify(b)}`);
}
export function close(a, b, tol, msg) {
  if (!(Math.abs(a - b) <= tol)) throw new Error(`${msg}: got ${a}, want ${b} ± ${tol}`);
}

/** Runs the native `cspace` command and parses its JSON. */
export function cspace(...args) {
  return JSON.parse(execFileSync(cli, args, { encoding: 'utf8' }));
}

/** The native `cspace raster` readout for a scene object. */
export function nativeRaster(scene, extra = []) {
  const f = path.join(os.tmpdir(), `cspace-e2e-${process.pid}.json`);
  fs.writeFileSync(f, JSON.stringify(scene));
  return cspace('raster', f, ...extra);
}

/** A console error or warning of the page's own. Software WebGL's driver notes ("GL Driver Message … Performance",
 * e.g. a stall while a screenshot reads the glued torus's canvas back) are the browser's, not the page's. */
export function isProblem(m) {
  if (m.type() !== 'error' && m.type() !== 'warning') return false;
  return !(m.type() === 'warning' && /GL Driver Message \(OpenGL, Performance/.test(m.text()));
}

/** Opens a page, collecting console errors and warnings, and waits until every widget has a readout. */
export async function openPage(browser, url, { width = 1100, height = 900 } = {}) {
  const page = await browser.newPage({ viewport: { width, height } });
  const problems = [];
  page.on('console', (m) => { if (isProblem(m)) problems.push(`console.${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`requestfailed: ${r.url()}`));
  await page.goto(url);
  await page.waitForFunction((sel) => [...document.querySelectorAll(`.cspace-widget, ${sel}`)].every((e) => e.readout), WIDGET_SELECTOR);
  return { page, problems };
}

export const readout = (page, sel) => page.$eval(sel, (e) => e.readout);

/** A blank page of the served site that loads the elements (same origin, so the module and the wasm load), at
 * `name`.html: for tests that make their own elements. */
export async function blankPage(browser, url, name = 'blank') {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  await page.route(`${url}${name}.html`, (r) => r.fulfill({ contentType: 'text/html',
    body: `<!doctype html><meta charset="utf-8"><title>${name}</title><script type="module" src="cspace-widgets.js"></script><main></main>` }));
  await page.goto(`${url}${name}.html`);
  await page.waitForFunction(() => customElements.get('cspace-morph'));
  return { page, problems };
}

/** A blank page (as `blankPage`) with two helpers in it: `make(tag, attrs)` mounts an element in <main> and resolves
 * once it is ready; `settled(el)` waits (up to 20 s) until its deferred work is done and flushes its sentences. */
export async function widgetPage(browser, url, name) {
  const { page, problems } = await blankPage(browser, url, name);
  await page.evaluate(() => {
    window.make = async (tag, attrs = {}) => {
      const el = document.createElement(tag);
      for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, v);
      document.querySelector('main').append(el);
      await el.ready;
      return el;
    };
    window.settled = async (el) => {
      const t0 = performance.now();
      while (el.readout.certify?.pending) {
        if (performance.now() - t0 > 20000) throw new Error('the deferred work never settled');
        await new Promise((r) => requestAnimationFrame(r));
      }
      el.flushSentences?.();
      return el.readout;
    };
  });
  return { page, problems };
}
