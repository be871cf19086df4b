// The author's package (issue 15.1): `node scripts/package.mjs` (after scripts/build.sh) writes target/package/, a
// folder `npm pack` turns into cspace-widgets-X.Y.Z.tgz:
//   the elements (web/*.js, the CSS), the wasm and its glue under content-hashed names (a redeploy never pairs new
//   glue with a cached old wasm), custom-elements.json and cspace-widgets.d.ts generated from web/interface.js and
//   from the widgets' own readouts (each handle run under node in the states listed below), and the author README.
// Prints the folder. `--pack` also runs `npm pack` into target/ and prints the tarball's path.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { ELEMENTS, WIDGET_TAGS } from '../web/interface.js';
import { hashAssets } from './hash-assets.mjs';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const dist = path.join(root, 'dist');
const out = path.join(root, 'target/package');
const version = JSON.parse(fs.readFileSync(path.join(root, 'package.json'), 'utf8')).version;

/** Copies the elements and the site's hashed wasm and glue (scripts/hash-assets.mjs), wasm.js pointing at them. */
function copyAssets() {
  fs.rmSync(out, { recursive: true, force: true });
  fs.mkdirSync(path.join(out, 'pkg'), { recursive: true });
  const web = fs.readdirSync(path.join(root, 'web')).filter((f) => /\.(js|css)$/.test(f));
  for (const f of web) fs.copyFileSync(path.join(root, 'web', f), path.join(out, f));
  for (const f of ['cspace_wasm.js', 'cspace_wasm_bg.wasm']) fs.copyFileSync(path.join(dist, 'pkg', f), path.join(out, 'pkg', f));
  const hashed = hashAssets(out);
  for (const f of ['cspace_wasm.js', 'cspace_wasm_bg.wasm']) fs.rmSync(path.join(out, 'pkg', f));
  return [...web, ...hashed];
}

/** A Morph with `setUp` applied and its certificate worked to the end (the element does it a frame at a time). */
function certified(m, setUp) {
  setUp(m);
  while (m.readout().certify.pending) m.act('refine', new Float64Array());
  return m;
}

/** Each widget's handle in the states whose readouts show every key with a value (hover, a path, a contact …). */
const SAMPLES = {
  'cspace-morph': (w) => [new w.Morph('lab'), (() => { const m = new w.Morph('lab'); m.resize(new Float64Array([300, 300, 300, 300]), 1); m.pointerMove(1, 150, 150); m.set('centres', '{"clamp": [-1.8, 1.8]}'); return m; })(),
    // Certified: the needle's colliding sampled path and certified path; the Workbench's pocket refined and joined.
    certified(new w.Morph('needle'), (m) => m.set('certify', 'on')),
    certified(new w.Morph('workbench'), (m) => { m.set('centres', '{"block": [0.75, 0.35]}'); m.act('refine-pocket', new Float64Array()); }),
    // The planner panel mid-run and at a path's end.
    (() => { const m = new w.Morph('lab'); m.set('centres', '{"clamp": [-1.3, 0.9]}'); m.set('planner', 'astar'); return m; })(),
    (() => { const m = new w.Morph('lab'); m.set('planner', 'prm'); m.set('plan-step', '40'); return m; })()],
  'minkowski-studio': (w) => [new w.Studio('star'), (() => { const s = new w.Studio('contacts_f7'); s.set('mode', 'gjk'); s.set('at', 'qb'); return s; })()],
  'disc-doorway': (w) => [new w.Doorway(), (() => { const d = new w.Doorway(); d.set('radius', '0.35'); return d; })()],
  'jacobian-lens': (w) => [new w.Lens(), (() => { const l = new w.Lens(); l.set('theta2', '0'); l.set('transpose', 'true'); return l; })()],
  'torus-slices': (w) => [(() => { const t = new w.TorusSlices('workbench3'); t.set('resolution', '3'); return t; })(),
    (() => { const t = new w.TorusSlices('workbench3'); t.set('resolution', '3'); t.resize(new Float64Array([300, 300, 660, 240, 300, 300]), 1); t.pointerMove(1, 100, 100); return t; })()],
  'heading-planner': (w) => [new w.HeadingPlanner('rod'),
    (() => { const p = new w.HeadingPlanner('rod'); p.set('theta', '90'); p.resize(new Float64Array([400, 400, 600, 76]), 1); p.pointerMove(0, 100, 100); return p; })()],
  'four-bar-linkage': (w) => [new w.Linkage(),
    (() => { const l = new w.Linkage(); l.set('preset', 'non-grashof'); l.set('block', '[0.5, 0.7]'); l.set('config', '[134.1, 0]'); l.act('play', new Float64Array([1])); l.act('step', new Float64Array([0.1])); l.pointerDown(0, 1, 1); return l; })()],
};

/** A property name as TypeScript writes it: quoted unless it is an identifier (`"force-angle"`). */
const key = (k) => (/^[A-Za-z_$][\w$]*$/.test(k) ? k : JSON.stringify(k));

/** The TypeScript type of a sampled value; `null` seen in one sample and a value in another makes `T | null`. */
function typeOf(values, indent = '  ') {
  const seen = values.filter((v) => v !== null && v !== undefined);
  const nullable = seen.length < values.length ? ' | null' : '';
  if (!seen.length) return 'unknown | null';
  const v = seen[0];
  if (Array.isArray(v)) {
    const items = seen.flat();
    const tuple = seen.every((a) => a.length === v.length) && v.length > 0 && v.length <= 3 && v.every((x) => typeof x === 'number');
    const item = items.length ? typeOf(items, indent) : 'unknown';
    return `${tuple ? `[${v.map(() => 'number').join(', ')}]` : `Array<${item}>`}${nullable}`;
  }
  if (typeof v === 'object') {
    const keys = [...new Set(seen.flatMap((o) => Object.keys(o)))];
    const body = keys.map((k) => `${indent}  ${key(k)}: ${typeOf(seen.map((o) => o[k]), `${indent}  `)};`).join('\n');
    return `{\n${body}\n${indent}}${nullable}`;
  }
  return `${typeof v}${nullable}`;
}

/** Every widget's readout samples and its bare state, from the handles under node. */
async function sampleWidgets() {
  const glue = await import(path.join(dist, 'pkg/cspace_wasm.js'));
  glue.initSync({ module: fs.readFileSync(path.join(dist, 'pkg/cspace_wasm_bg.wasm')) });
  const found = {};
  for (const [tag, make] of Object.entries(SAMPLES)) {
    const handles = make(glue);
    found[tag] = { readouts: handles.map((h) => h.readout()), states: handles.map((h) => JSON.parse(h.state())) };
    handles.forEach((h) => h.free());
  }
  return found;
}

const pascal = (tag) => ELEMENTS[tag].className;

/** A member's type with the element's own names for R (readout), S (state) and E (element). */
function memberType(tag, m) {
  const name = pascal(tag);
  return m.type.replace(/\bR\b/g, `${name}Readout`).replace(/\bS\b/g, `${name}State`).replace(/\bE\b/g, `${ELEMENTS[tag].className}Element`);
}

/** What an event's detail is, by element. */
const detailOf = (tag, ev) => (ev.detail === 'Readout' ? `${pascal(tag)}Readout` : ev.detail);

/** The Custom Elements Manifest (schema 2.0.0): one module per element, attributes with types and the defaults the
 * interface states, members, slots, events with their detail, and the palette's CSS custom properties. */
function manifest(cssProperties) {
  const modules = Object.entries(ELEMENTS).map(([tag, e]) => ({
    kind: 'javascript-module',
    path: 'cspace-widgets.js',
    declarations: [{
      kind: 'class', name: e.className, tagName: tag, customElement: true, description: e.summary,
      attributes: [...e.attributes, ...e.flags].map((a) => ({ name: a.name, fieldName: a.name, type: { text: a.type }, description: a.description,
        ...(a.default != null ? { default: JSON.stringify(a.default) } : {}) })),
      members: [
        ...[...e.attributes, ...e.flags].map((a) => ({ kind: 'field', name: a.name, attribute: a.name, type: { text: a.type }, description: a.description })),
        ...e.members.map((m) => (/^\(.*\) =>/.test(m.type)
          ? { kind: 'method', name: m.name, description: m.description, signature: memberType(tag, m) }
          : { kind: 'field', name: m.name, type: { text: memberType(tag, m) }, description: m.description, ...(m.readonly ? { readonly: true } : {}) })),
      ],
      ...(e.slots ? { slots: e.slots } : {}),
      events: e.events.map((ev) => ({ name: ev.name, type: { text: `CustomEvent<${detailOf(tag, ev)}>` }, description: ev.description })),
      cssProperties: WIDGET_TAGS.includes(tag) ? cssProperties.map((name) => ({ name, description: 'A palette colour (web/cspace-palette.css).' })) : [],
    }],
    exports: [{ kind: 'custom-element-definition', name: tag, declaration: { name: e.className, module: 'cspace-widgets.js' } }],
  }));
  return { schemaVersion: '2.0.0', readme: 'README.md', modules };
}

/** An attribute's property type: what it reads (a number for a number, the JSON value for a list). */
function propertyType(a) {
  if (a.type === 'boolean') return 'boolean';
  if (a.name === 'scene') return null; // a member with the scene's own type
  if (/^\[|\bstring\b/.test(a.type) && /^'\[|\[\d/.test(String(a.default ?? ''))) return 'number[] | string | null';
  return `${a.type} | null`;
}

/** The scene formats (docs/scene-format.md) as types, so `el.scene = {...}` and `el.state = { scene }` check. */
const SCENE_TYPES = `/** A Workbench scene (docs/scene-format.md): an arm, obstacles, an optional raster and query. */
export interface WorkbenchScene {
  arm: { lengths: number[]; link_radius?: number };
  obstacles: Array<{ name?: string; rect?: [number, number, number, number]; polygon?: Array<[number, number]> }>;
  raster?: { n1?: number; n2?: number };
  query?: { start_deg?: [number, number]; goal_deg?: [number, number] };
  about?: string;
}

/** A translation scene (docs/scene-format.md, Exercise 6). */
export interface TranslationScene {
  robot: Array<[number, number]>;
  obstacles: Array<{ name?: string; rect?: [number, number, number, number]; polygon?: Array<[number, number]> }>;
  bounds: [number, number, number, number];
  theta_deg?: number;
  start: [number, number];
  goal: [number, number];
  about?: string;
}

/** What <cspace-predict>'s check event and result carry. */
export interface PredictResult {
  guess: number | string | null;
  value: unknown;
  answer: unknown;
  correct: boolean | null;
  shown: boolean;
}
`;

/** A widget's state type: the sampled keys (the scene typed by its format), any of them, plus the properties the
 * handle takes that its state does not carry (`centres`, the attributes). */
function stateType(tag, samples) {
  const name = pascal(tag);
  const sampled = samples[tag].states;
  const keys = [...new Set(sampled.flatMap((s) => Object.keys(s)))];
  const scene = tag === 'heading-planner' ? 'TranslationScene' : 'WorkbenchScene';
  const body = keys.map((k) => `  ${key(k)}?: ${k === 'scene' ? scene : typeOf(sampled.map((s) => s[k]), '  ')};`);
  const extra = ELEMENTS[tag].attributes.filter((a) => !keys.includes(a.name)).map((a) => `  ${key(a.name)}?: ${a.name === 'scene' ? scene : propertyType(a)};`);
  if (['cspace-morph', 'torus-slices'].includes(tag) && !keys.includes('centres')) extra.push('  /** Obstacle centroids by name, in metres. */', '  centres?: Record<string, [number, number]>;');
  return [`/** The state of <${tag}>: what a permalink carries and el.state gets and sets (any part of it). */`,
    `export interface ${name}State {`, ...body, ...extra, '}', ''];
}

/** TypeScript declarations: the scene formats, the readouts and states as sampled, every element with its
 * attribute properties and members, the tag map and typed events. */
function declarations(samples) {
  const lines = ['// Generated by scripts/package.mjs from web/interface.js and the widgets\' readouts; do not edit.', '', SCENE_TYPES];
  for (const [tag, e] of Object.entries(ELEMENTS)) {
    const name = pascal(tag);
    if (samples[tag]) {
      lines.push(`/** The readout of <${tag}> (el.readout, the readout and change events' detail). */`);
      lines.push(`export interface ${name}Readout ${typeOf(samples[tag].readouts, '')}`, '');
      lines.push(...stateType(tag, samples));
    }
    const events = e.events.map((ev) => `  ${JSON.stringify(ev.name)}: CustomEvent<${detailOf(tag, ev)}>;`);
    const own = e.events.map((ev) => JSON.stringify(ev.name)).join(' | ');
    lines.push(`export interface ${e.className}EventMap extends Omit<HTMLElementEventMap, ${own}> {`, ...events, '}', '');
    lines.push(`/** <${tag}>: ${e.summary} */`);
    lines.push(`export interface ${e.className}Element extends HTMLElement {`);
    for (const a of [...e.attributes, ...e.flags]) {
      const ty = propertyType(a);
      if (ty) lines.push(`  /** ${a.description.replace(/\*\//g, '* /')} */`, `  ${key(a.name)}: ${ty};`);
    }
    for (const m of e.members) {
      lines.push(`  /** ${m.description.replace(/\*\//g, '* /')} */`, `  ${m.readonly ? 'readonly ' : ''}${key(m.name)}: ${memberType(tag, m)};`);
    }
    lines.push(`  addEventListener<K extends keyof ${e.className}EventMap>(type: K, listener: (this: ${e.className}Element, ev: ${e.className}EventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;`);
    lines.push('  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;');
    lines.push(`  removeEventListener<K extends keyof ${e.className}EventMap>(type: K, listener: (this: ${e.className}Element, ev: ${e.className}EventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;`);
    lines.push('  removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;');
    lines.push('}', '');
  }
  lines.push('declare global {', '  interface HTMLElementTagNameMap {');
  for (const [tag, e] of Object.entries(ELEMENTS)) lines.push(`    ${JSON.stringify(tag)}: ${e.className}Element;`);
  lines.push('  }', '}', '');
  lines.push('/** Loads the wasm once (the first call\'s options win): `url` where the .wasm is, or `module` its bytes. */');
  lines.push('export function loadWasm(options?: { url?: string | URL; module?: WebAssembly.Module | BufferSource }): Promise<unknown>;', '');
  lines.push('/** Defines every element (done on import; a second call keeps the first definitions). */');
  lines.push('export function defineElements(): void;', '');
  return lines.join('\n');
}

function packageJson(files) {
  return {
    name: 'cspace-widgets',
    version,
    description: 'Configuration-space widgets for robot-motion chapters: custom elements over a Rust geometry core in WebAssembly.',
    license: 'MIT OR Apache-2.0',
    type: 'module',
    main: './cspace-widgets.js',
    module: './cspace-widgets.js',
    types: './cspace-widgets.d.ts',
    customElements: './custom-elements.json',
    exports: {
      '.': { types: './cspace-widgets.d.ts', default: './cspace-widgets.js' },
      './cspace-widgets.css': './cspace-widgets.css',
      './custom-elements.json': './custom-elements.json',
      './package.json': './package.json',
      './pkg/*': './pkg/*',
    },
    files: [...files, 'custom-elements.json', 'cspace-widgets.d.ts', 'README.md', 'LICENSE'].sort(),
    sideEffects: true,
    keywords: ['configuration-space', 'robotics', 'custom-elements', 'webassembly', 'textbook'],
  };
}

const files = copyAssets();
const samples = await sampleWidgets();
const css = fs.readFileSync(path.join(root, 'web/cspace-palette.css'), 'utf8');
const cssProperties = [...new Set([...css.matchAll(/(--cs-[a-z0-9-]+):/g)].map((m) => m[1]))];
fs.writeFileSync(path.join(out, 'custom-elements.json'), `${JSON.stringify(manifest(cssProperties), null, 2)}\n`);
fs.writeFileSync(path.join(out, 'cspace-widgets.d.ts'), declarations(samples));
fs.copyFileSync(path.join(root, 'docs/package-readme.md'), path.join(out, 'README.md'));
fs.copyFileSync(path.join(root, 'LICENSE'), path.join(out, 'LICENSE'));
fs.writeFileSync(path.join(out, 'package.json'), `${JSON.stringify(packageJson(files), null, 2)}\n`);
console.log(out);
if (process.argv.includes('--pack')) {
  const name = execFileSync('npm', ['pack', '--pack-destination', path.join(root, 'target'), '--silent'], { cwd: out, encoding: 'utf8' }).trim().split('\n').pop();
  console.log(path.join(root, 'target', name));
}
