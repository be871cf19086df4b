// The places a new widget is registered (issue 27): docs/new-widget.md lists them, at most 8; each names every widget
// today, and no other source file names every widget's tag (a hand-made list the registries should have replaced).
// Adds no files: it counts the tree's.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import test from 'node:test';
import { ELEMENTS, WIDGET_TAGS } from '../../web/interface.js';

const root = new URL('../../', import.meta.url);
const read = (f) => fs.readFileSync(new URL(f, root), 'utf8');

/** The places in the doc's table: `| n | \`path\` | … |`. */
function places() {
  return [...read('docs/new-widget.md').matchAll(/^\| \d+ \| `([^`]+)` \|/gm)].map((m) => m[1]);
}

/** A widget's short name (its web/NAME.js module, and its Rust folder). */
const moduleOf = (tag) => {
  const cls = ELEMENTS[tag].className;
  const file = fs.readdirSync(new URL('web/', root)).find((f) => new RegExp(`export class ${cls}\\b`).test(read(`web/${f}`)));
  assert.ok(file, `${tag}: no web/ module exports ${cls}`);
  return file.replace(/\.js$/, '');
};

test('at most 8 places, each one that exists and names every widget', () => {
  const list = places();
  assert.ok(list.length >= 5 && list.length <= 8, `${list.length} places: ${list.join(', ')}`);
  for (const f of list) {
    const text = read(f);
    for (const tag of WIDGET_TAGS) {
      const name = moduleOf(tag);
      assert.ok(text.includes(tag) || new RegExp(`\\b${name}\\b`).test(text), `${f} does not name ${tag} (nor ${name})`);
    }
  }
});

test('no other source file names every widget: lists elsewhere read the registries', () => {
  const listed = new Set(places());
  const files = execFileSync('git', ['ls-files'], { cwd: root, encoding: 'utf8' }).trim().split('\n');
  // Prose and pages may name every widget (they describe or show them); tests may exercise each by name.
  const prose = (f) => /\.(md|html|txt)$/.test(f) || /^(tests|crates\/[^/]+\/tests)\//.test(f) || f === 'examples/jupyter/lab.ipynb';
  const lists = files.filter((f) => fs.existsSync(new URL(f, root)) && !listed.has(f) && !prose(f))
    .filter((f) => { const t = read(f); return WIDGET_TAGS.every((tag) => t.includes(tag)); });
  assert.deepEqual(lists, [], 'files naming every widget\'s tag outside docs/new-widget.md\'s places');
  // The end-to-end sweep is a place; other tests iterate WIDGET_TAGS rather than list the tags.
  // (a line that names four or more widgets' tags is a hand-made list or selector).
  const testLists = files.filter((f) => /^(tests|scripts)\/.*\.m?js$/.test(f) && !listed.has(f))
    .filter((f) => read(f).split('\n').some((line) => WIDGET_TAGS.filter((tag) => line.includes(tag)).length >= 4));
  assert.deepEqual(testLists, [], 'tests listing the widgets\' tags by hand (use WIDGET_TAGS or WIDGET_SELECTOR)');
});
