// End-to-end tests in Debian's Chromium against the served site: node tests/e2e/run.mjs [dist-dir] [filter]
// Runs every tests/e2e/*.spec.mjs; prints one line per test and a closing "N passed, N failed" (exit 1 on failure).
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
let passed = 0;
let failed = 0;
for (const t of tests.filter((t) => t.name.includes(filter))) {
  const t0 = Date.now();
  try {
    await t.fn({ browser, url: srv.url, dir });
    passed++;
    console.log(`  ok   ${t.name} (${Date.now() - t0} ms)`);
  } catch (e) {
    failed++;
    console.log(`  FAIL ${t.name}\n       ${e.message}`);
  }
}
await browser.close();
srv.close();
console.log(`e2e: ${passed} passed, ${failed} failed`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
