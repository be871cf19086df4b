// `npm run bench` reads JSON lines from the native benchmark: every benches/*.rs of a crate must be declared with
// `harness = false`, or cargo runs libtest's empty harness instead of its main (this broke once, unnoticed).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

test('every benchmark file runs its own main', () => {
  for (const crate of fs.readdirSync('crates')) {
    const dir = path.join('crates', crate, 'benches');
    if (!fs.existsSync(dir)) continue;
    const toml = fs.readFileSync(path.join('crates', crate, 'Cargo.toml'), 'utf8');
    for (const f of fs.readdirSync(dir).filter((f) => f.endsWith('.rs'))) {
      const name = f.replace(/\.rs$/, '');
      const block = new RegExp(`\\[\\[bench\\]\\]\\s*name\\s*=\\s*"${name}"\\s*harness\\s*=\\s*false`);
      assert.match(toml, block, `${crate}/benches/${f} needs [[bench]] name = "${name}" harness = false`);
    }
  }
});
