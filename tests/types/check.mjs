// The TypeScript tier: packs the author's package (scripts/package.mjs, after the release site), installs it as
// node_modules/cspace-widgets of a scratch consumer, and compiles tests/types/consumer.ts with `tsc --strict` and no
// skipLibCheck, the DOM library and ES2022 modules. Prints "1 passed, 0 failed" or tsc's errors and "0 passed, 1 failed".
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
const out = execFileSync(process.execPath, [path.join(root, 'scripts/package.mjs')], { cwd: root, encoding: 'utf8' }).trim().split('\n').pop();
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cspace-ts-'));
fs.mkdirSync(path.join(dir, 'node_modules'), { recursive: true });
fs.symlinkSync(out, path.join(dir, 'node_modules/cspace-widgets'));
fs.copyFileSync(path.join(root, 'tests/types/consumer.ts'), path.join(dir, 'consumer.ts'));
const tsc = path.join(root, 'node_modules/typescript/bin/tsc');
try {
  execFileSync(process.execPath, [tsc, '--strict', '--noEmit', '--target', 'es2022', '--module', 'es2022', '--moduleResolution', 'bundler',
    '--lib', 'es2022,dom,dom.iterable', 'consumer.ts'], { cwd: dir, encoding: 'utf8', stdio: 'pipe' });
  console.log(`tsc --strict: consumer.ts compiles against ${path.relative(root, out)}/cspace-widgets.d.ts`);
  console.log('1 passed, 0 failed');
} catch (e) {
  console.log(`${e.stdout ?? ''}${e.stderr ?? ''}`);
  console.log('0 passed, 1 failed');
  process.exitCode = 1;
} finally {
  fs.rmSync(dir, { recursive: true, force: true });
}
