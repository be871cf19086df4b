// The handle contract is written in one place in code (crates/cspace-wasm/src/widget.rs, whose macro generates the
// methods) and described for authors of widgets in docs/handle-contract.md: the two method tables name the same
// methods, and every one of them is a method the macro exports.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import test from 'node:test';

const read = (f) => fs.readFileSync(new URL(`../../${f}`, import.meta.url), 'utf8');
/** The methods a markdown table's first column names: `| \`name(…)\`, \`other(…)\` | … |`. */
const methods = (text) => [...new Set([...text.matchAll(/^(?:\/\/! )?\| (`[^|]+`) \|/gm)]
  .flatMap((m) => [...m[1].matchAll(/`(\w+)\(/g)].map((x) => x[1])))].sort();

test('docs/handle-contract.md and widget.rs name the same methods, each one the macro exports', () => {
  const rust = read('crates/cspace-wasm/src/widget.rs');
  const inCode = methods(rust);
  assert.ok(inCode.length >= 20, `${inCode.length} methods in widget.rs`);
  assert.deepEqual(methods(read('docs/handle-contract.md')), inCode);
  const macro = rust.slice(rust.indexOf('macro_rules! export_widget'));
  const camel = (s) => s.replace(/_(\w)/g, (_, c) => c.toUpperCase());
  const exported = new Set([...macro.matchAll(/js_name = (\w+)\)\]\s*pub fn|pub fn (\w+)/g)].map((m) => m[1] ?? camel(m[2])));
  for (const m of inCode.filter((m) => m !== 'free')) assert.ok(exported.has(m), `${m} is not exported by export_widget!`);
});
