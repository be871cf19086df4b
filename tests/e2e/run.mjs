// End-to-end tests in Debian's Chromium against the served site: node tests/e2e/run.mjs [dist-dir] [filter]
// Runs every tests/e2e/*.spec.mjs; prints one line per test and a closing "N passed, N failed" (exit 1 on failure).
// Each test has E2E_TIMEOUT_MS (default 120 s); a failing or hung test leaves a screenshot and the console of each
// page it had open in target/e2e-failures/, and its pages are closed before the next test.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, serve } from './browser.mjs';

const dir = process.argv[2] || 'dist';
const filter = process.argv[3] || '';
const here = path.dirname(new URL(import.meta.url).pathname);
const tests = [];
for (const f of fs.readdirSync(here).filter((f) => f.endsWith('.spec.mjs')).sort()) {
  const mod = await import(pathToFileURL(path.join(here, f)).href);
  for (const t of mod.tests) tests.push({ ...t, name: `${f.replace('.spec.mjs', '')}: ${t.name}` });
}

const srv = await serve(dir);
const browser = await launch();
const TIMEOUT_MS = Number(process.env.E2E_TIMEOUT_MS || 120000);
const failures = 'target/e2e-failures';
let passed = 0;
let failed = 0;

/** The browser as a test sees it: every page it opens is kept, with its console, so a failure can be shown. */
function watched(pages) {
  return new Proxy(browser, {
    get(target, prop) {
      if (prop !== 'newPage') {
        const v = Reflect.get(target, prop);
        return typeof v === 'function' ? v.bind(target) : v;
      }
      return async (...a) => {
        const page = await target.newPage(...a);
        const log = [];
        page.on('console', (m) => log.push(`console.${m.type()}: ${m.text()}`));
        page.on('pageerror', (e) => log.push(`pageerror: ${e.message}`));
        pages.push({ page, log });
        return page;
      };
    },
  });
}

/** After a failure: a screenshot and the console of every page the test left open, under target/e2e-failures. */
async function keepEvidence(name, pages) {
  fs.mkdirSync(failures, { recursive: true });
  const slug = name.replace(/[^a-z0-9]+/gi, '-').slice(0, 80);
  for (const [k, { page, log }] of pages.entries()) {
    if (page.isClosed()) continue;
    await page.screenshot({ path: `${failures}/${slug}-${k}.png`, timeout: 10000 }).catch(() => {});
    fs.writeFileSync(`${failures}/${slug}-${k}.log`, `${page.url()}\n${log.join('\n')}\n`);
    console.log(`       kept ${failures}/${slug}-${k}.png and .log`);
  }
}

for (const t of tests.filter((t) => t.name.includes(filter))) {
  const t0 = Date.now();
  const pages = [];
  let timer;
  try {
    const timeout = new Promise((_, reject) => (timer = setTimeout(() => reject(new Error(`timed out after ${TIMEOUT_MS / 1000} s`)), TIMEOUT_MS)));
    await Promise.race([t.fn({ browser: watched(pages), url: srv.url, dir }), timeout]);
    passed++;
    console.log(`  ok   ${t.name} (${Date.now() - t0} ms)`);
  } catch (e) {
    failed++;
    console.log(`  FAIL ${t.name}\n       ${e.message}`);
    await keepEvidence(t.name, pages);
  } finally {
    clearTimeout(timer);
    for (const { page } of pages) if (!page.isClosed()) await page.close().catch(() => {});
  }
}
await browser.close();
srv.close();
console.log(`e2e: ${passed} passed, ${failed} failed`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
