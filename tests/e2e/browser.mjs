// Shared Playwright set-up for the end-to-end tests: Debian's Chromium, quiet networking, a served directory.
import { chromium } from 'playwright-core';
import { spawn } from 'node:child_process';

export async function launch() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run', '--disable-dev-shm-usage',
      // WebGL2 in software, so the glued torus's WebGL2 layer is what the tests see in Chromium.
      '--enable-unsafe-swiftshader', '--use-angle=swiftshader'],
  });
}

/** Serves `dir` on a free port (optionally with the CSP header); resolves to { url, close }. */
export function serve(dir, { csp = false } = {}) {
  return new Promise((resolve, reject) => {
    const args = ['scripts/serve.mjs', dir, '--port', '0'];
    args.push(csp ? '--csp' : '--no-csp');
    const p = spawn(process.execPath, args, { stdio: ['ignore', 'pipe', 'inherit'] });
    p.stdout.on('data', (d) => {
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(String(d));
      if (m) resolve({ url: m[0], close: () => p.kill() });
    });
    p.on('exit', (code) => reject(new Error(`server exited ${code}`)));
  });
}
