// Writes the author's guide's attribute tables from the elements' interface (web/interface.js), so the guide lists
// exactly what the elements accept: node scripts/guide-tables.mjs dist/embed.html replaces each
// <!-- attributes of TAG --> with a table of TAG's attributes, their types, defaults and what they accept.
import fs from 'node:fs';
import { ELEMENTS } from '../web/interface.js';

const esc = (t) => String(t).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** One element's attribute table. */
export function attributeTable(tag) {
  const e = ELEMENTS[tag];
  if (!e) throw new Error(`no element ${tag} in web/interface.js`);
  const rows = [...e.attributes, ...e.flags].map((a) => {
    const dflt = a.default == null ? '' : ` Default <code>${esc(a.default)}</code>.`;
    return `      <tr><td><code>${esc(a.name)}</code></td><td><code>${esc(a.type)}</code></td><td>${esc(a.description)}${dflt}</td></tr>`;
  });
  return ['<table class="cs-attributes" data-element="' + tag + '">',
    '    <thead><tr><th scope="col">Attribute</th><th scope="col">Type</th><th scope="col">Accepts</th></tr></thead>',
    '    <tbody>', ...rows, '    </tbody>', '  </table>'].join('\n');
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const file = process.argv[2];
  const html = fs.readFileSync(file, 'utf8');
  let n = 0;
  const out = html.replace(/<!-- attributes of ([a-z-]+) -->/g, (_, tag) => {
    n++;
    return attributeTable(tag);
  });
  fs.writeFileSync(file, out);
  console.log(`${file}: ${n} attribute tables`);
}
