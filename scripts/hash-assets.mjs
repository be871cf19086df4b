// Gives the wasm and its glue content-hashed names in a built site (node scripts/hash-assets.mjs DIR): DIR/pkg
// gains cspace_wasm.<hash>.js and cspace_wasm_bg.<hash>.wasm, and DIR/wasm.js loads those, so a redeploy never
// pairs new glue with a cached old wasm. The plain names stay for tools that import them (bench, tests).
// Prints the two hashed paths, relative to DIR.
import { createHash } from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';

export function hashAssets(dir) {
  const pkg = path.join(dir, 'pkg');
  const h = createHash('sha256');
  for (const f of ['cspace_wasm.js', 'cspace_wasm_bg.wasm']) h.update(fs.readFileSync(path.join(pkg, f)));
  const hash = h.digest('hex').slice(0, 10);
  const glue = `pkg/cspace_wasm.${hash}.js`;
  const wasm = `pkg/cspace_wasm_bg.${hash}.wasm`;
  for (const f of fs.readdirSync(pkg).filter((f) => /^cspace_wasm(_bg)?\.[0-9a-f]{10}\.(js|wasm)$/.test(f))) fs.rmSync(path.join(pkg, f));
  fs.copyFileSync(path.join(pkg, 'cspace_wasm.js'), path.join(dir, glue));
  fs.copyFileSync(path.join(pkg, 'cspace_wasm_bg.wasm'), path.join(dir, wasm));
  const file = path.join(dir, 'wasm.js');
  const loader = fs.readFileSync(file, 'utf8');
  const hashed = loader.replace("'./pkg/cspace_wasm.js'", `'./${glue}'`).replace("'./pkg/cspace_wasm_bg.wasm'", `'./${wasm}'`);
  if (!hashed.includes(glue) || !hashed.includes(wasm)) throw new Error(`${file} does not name ./pkg/cspace_wasm.js and ./pkg/cspace_wasm_bg.wasm as expected`);
  fs.writeFileSync(file, hashed);
  return [glue, wasm];
}

if (import.meta.url === `file://${process.argv[1]}`) console.log(hashAssets(process.argv[2] || 'dist').join('\n'));
