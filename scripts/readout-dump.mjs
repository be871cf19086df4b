// Every widget's readout and state over scripted sequences of edits, as JSON lines, from a wasm-bindgen package
// directory: run it on the package before and after a refactor and compare the two outputs (no value may differ).
//   node scripts/readout-dump.mjs [PKG_DIR=dist/pkg] > target/readouts.jsonl
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const dir = path.resolve(process.argv[2] || 'dist/pkg');
const w = await import(pathToFileURL(path.join(dir, 'cspace_wasm.js')).href);
w.initSync({ module: fs.readFileSync(path.join(dir, 'cspace_wasm_bg.wasm')) });

/** Each widget: how a handle opens, its canvases' CSS sizes, and its edits: [method, ...arguments]. */
const SCRIPTS = {
  morph: [() => new w.Morph('lab'), [300, 300, 300, 300, 300, 300], [
    ['set', 'resolution', '2'], ['set', 'thickness', '0.05'], ['set', 'thickness', undefined], ['set', 'q', '[10, 20]'],
    ['act', 'move-obstacle', [0, 0.6, 0.5]], ['pointerDown', 1, 150, 150], ['pointerMove', 1, 170, 140], ['release'],
    ['key', 1, 'ArrowLeft', true], ['key', 0, 'n', false], ['set', 'view', '{"yaw": 40, "pitch": 20}'], ['set', 'preset', 'micro'],
    ['set', 'centres', '{"square": [1.2, 0.3]}'], ['set', 'torus', 'on'], ['set', 'resolution', undefined]]],
  studio: [() => new w.Studio('star'), [300, 300, 300, 300], [
    ['set', 'theta', '30'], ['set', 'mode', 'stack'], ['set', 'mode', 'gjk'], ['set', 'pose', '[0.4, 0.9]'],
    ['set', 'robot', '[[0, 0], [0.4, 0], [0.2, 0.3]]'], ['key', 0, 'ArrowUp', false], ['set', 'theta', undefined],
    ['set', 'preset', 'contacts_f7'], ['set', 'at', 'qb'], ['act', 'step', [3]], ['set', 'mode', undefined]]],
  doorway: [() => new w.Doorway(), [300, 300], [
    ['set', 'radius', '0.3'], ['set', 'disc', 'point'], ['set', 'crate', '[1, 1]'], ['set', 'goal', '[0.5, 2]'],
    ['key', 0, 'ArrowRight', true], ['set', 'radius', undefined], ['set', 'disc', undefined]]],
  lens: [() => new w.Lens(), [300, 300, 300, 300], [
    ['set', 'theta2', '0'], ['set', 'transpose', 'true'], ['set', 'force-angle', '30'], ['set', 'qdot', '[0, 1]'],
    ['set', 'lengths', '[1, 0.5]'], ['act', 'toggle-elbow', []], ['key', 0, 'PageUp', false], ['set', 'q', '[10, 170]'],
    ['set', 'theta1', undefined], ['set', 'lengths', undefined], ['set', 'transpose', undefined]]],
  slices: [() => new w.TorusSlices('workbench3'), [300, 300, 660, 240, 300, 300], [
    ['set', 'resolution', '3'], ['set', 'l3', '0.3'], ['set', 'slices', '2'], ['set', 'q', '[0, 10, 20]'],
    ['set', 'yaw', '20'], ['act', 'move-obstacle', [0, 0.2, 0.6]], ['key', 1, 'PageUp', false], ['set', 'preset', 'micro'],
    ['set', 'l3', undefined], ['set', 'yaw', undefined]]],
  planner: [() => new w.HeadingPlanner('rod'), [400, 400, 600, 76], [
    ['set', 'theta', '90'], ['act', 'move', [1, 1.2, 0]], ['set', 'pick', 'goal'], ['key', 0, 'ArrowLeft', true],
    ['set', 'theta', undefined], ['set', 'preset', 'rod'], ['set', 'theta', '37']]],
};

const sorted = (v) => (Array.isArray(v) ? v.map(sorted) : v && typeof v === 'object'
  ? Object.fromEntries(Object.keys(v).sort().map((k) => [k, sorted(v[k])])) : v);

for (const [name, [open, sizes, edits]] of Object.entries(SCRIPTS)) {
  const h = open();
  h.resize(new Float64Array(sizes), 1);
  const dump = (step, edit, outcome) => console.log(JSON.stringify({ widget: name, step, edit, outcome, readout: sorted(h.readout()), state: sorted(JSON.parse(h.state())) }));
  dump(0, null, null);
  edits.forEach((edit, k) => {
    const [method, ...args] = edit;
    let outcome;
    try {
      const r = method === 'resize' ? h.resize(new Float64Array(args[0]), 1) : h[method](...args.map((a) => (Array.isArray(a) ? new Float64Array(a) : a)));
      outcome = r === undefined ? 'ok' : r;
    } catch (e) {
      outcome = `refused: ${e.message}`;
    }
    dump(k + 1, edit, outcome);
  });
  h.free();
}
