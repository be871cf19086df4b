// The core's modules import each other by module (`crate::polygon::ConvexPolygon`), never through the crate root's
// re-exports (`crate::ConvexPolygon`): lib.rs sits above every module, and an import through it runs upward.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import test from 'node:test';

const src = new URL('../../crates/cspace/src/', import.meta.url).pathname;
const files = (dir) => fs.readdirSync(dir, { withFileTypes: true })
  .flatMap((e) => (e.isDirectory() ? files(path.join(dir, e.name)) : e.name.endsWith('.rs') ? [path.join(dir, e.name)] : []));

test('no core module imports through the crate root', () => {
  const lib = fs.readFileSync(path.join(src, 'lib.rs'), 'utf8');
  const reexported = [...lib.matchAll(/^pub use [\w:]+::\{?([^};]+)\}?;/gm)].flatMap((m) => m[1].split(',').map((s) => s.trim()));
  assert.ok(reexported.includes('Vec2') && reexported.includes('Scene'), `re-exports: ${reexported}`);
  const upward = [];
  for (const f of files(src).filter((f) => !f.endsWith('/lib.rs'))) {
    const text = fs.readFileSync(f, 'utf8');
    for (const name of reexported) {
      if (new RegExp(`crate::${name}\\b`).test(text)) upward.push(`${path.relative(src, f)}: crate::${name}`);
    }
    for (const m of text.matchAll(/use crate::\{([^}]*)\}/g)) {
      for (const name of m[1].split(',').map((s) => s.trim())) if (reexported.includes(name)) upward.push(`${path.relative(src, f)}: use crate::{${name}}`);
    }
  }
  assert.deepEqual(upward, []);
});
