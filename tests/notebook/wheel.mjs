// The Python package as an author installs it (issue 32.3): the one wheel scripts/python.sh builds is pure
// (py3-none-any, nothing of a platform inside), installs with pip into a fresh virtual environment from wheels alone,
// and refuses a bad value there with the `cspace` command's message; its attribute check gives the same answers
// in Pyodide (the runtime of JupyterLite's kernel, the version jupyterlite-pyodide-kernel 0.8.8 loads), where it runs
// the widgets' wasm through the host's WebAssembly instead of wasmtime.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { assert, eq } from '../e2e/common.mjs';

const WHEELS = process.env.CSPACE_WHEELS || path.join(os.homedir(), '.cache/cspace/wheels');
const BAD_SCENE = { arm: { lengths: [1.0, -1.0] }, obstacles: [] };

/** The wheel scripts/python.sh built. */
export function theWheel() {
  const dir = 'target/python';
  const found = fs.existsSync(dir) ? fs.readdirSync(dir).filter((f) => f.endsWith('.whl')) : [];
  eq(found.length, 1, `one wheel in ${dir} (${found})`);
  return path.resolve(dir, found[0]);
}

/** Questions to the check, each [tag, current, name, value], with what the answer must contain (null: accepted). */
const QUESTIONS = [
  [['cspace-morph', [], 'scene', JSON.stringify(BAD_SCENE)], 'lengths'],
  [['cspace-morph', [], 'resolution', '3'], 'resolution'],
  [['cspace-morph', [['preset', 'lab']], 'resolution', '1'], null],
  [['disc-doorway', [], 'radius', '0.9'], '0.5'],
  [['disc-doorway', [['radius', '0.2']], 'radius', null], null],
  [['minkowski-studio', [], 'at', 'qa'], 'at'],
  [['minkowski-studio', [['preset', 'contacts_f7']], 'at', 'qa'], null],
  [['jacobian-lens', [], 'lengths', '[1, -1]'], 'positive'],
  [['torus-slices', [], 'slices', '9'], '6'],
  [['four-bar-linkage', [], 'lengths', '[1, 0.1, 0.1, 5]'], 'no one of them longer than the other three'],
  [['cspace-nothing', [], 'x', null], 'heading-planner'],
];

/** A Python program that prints the check's answers to QUESTIONS as JSON, `load` making `check` (the module). */
const asker = (load) => `${load}
import json
print(json.dumps({"checking": check.checking(), "runtime": type(check._runtime()).__name__,
                  "answers": [check.refusal(*q) for q in json.loads(${JSON.stringify(JSON.stringify(QUESTIONS.map(([q]) => q)))})]}))`;

function checkAnswers(got, runtime) {
  eq([got.checking, got.runtime], [null, runtime], 'the check runs in Python');
  got.answers.forEach((a, i) => {
    const [q, hint] = QUESTIONS[i];
    if (hint === null) eq(a, null, `${q[0]}.${q[2]} = ${q[3]} accepted`);
    else assert(typeof a === 'string' && a.includes(hint), `${q[0]}.${q[2]} = ${q[3]}: "${a}" should say "${hint}"`);
  });
}

/** What `cspace raster` says of a scene, after its "cspace: FILE: " prefix. */
function cliRefusal(cli, scene) {
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'cspace-scene-')), 'scene.json');
  fs.writeFileSync(file, JSON.stringify(scene));
  const run = spawnSync(cli, ['raster', file], { encoding: 'utf8' });
  eq(run.status, 2, `cspace raster refuses the scene (${run.stderr})`);
  return run.stderr.slice(`cspace: ${file}: `.length).trim();
}

/** The wheel's name and its WHEEL file say py3-none-any and purelib, and nothing inside is a platform's. */
function wheelIsPure(whl, python) {
  assert(/^cspace_widgets-[\d.]+-py3-none-any\.whl$/.test(path.basename(whl)), `the wheel's tags: ${path.basename(whl)}`);
  const listing = spawnSync(python, ['-c', `import zipfile, sys, json
z = zipfile.ZipFile(sys.argv[1])
wheel = next(n for n in z.namelist() if n.endswith(".dist-info/WHEEL"))
print(json.dumps({"names": z.namelist(), "wheel": z.read(wheel).decode()}))`, whl], { encoding: 'utf8' });
  const { names, wheel } = JSON.parse(listing.stdout);
  assert(/^Root-Is-Purelib: true$/m.test(wheel) && /^Tag: py3-none-any$/m.test(wheel), `WHEEL:\n${wheel}`);
  eq(names.filter((n) => /\.(so|dylib|dll|pyd)$/.test(n)), [], 'no platform library inside');
  for (const f of ['cspace_anywidget.js', 'cspace-widgets.css', 'cspace_wasm_bg.wasm', 'elements.json']) {
    assert(names.includes(`cspace_widgets/static/${f}`), `static/${f} inside`);
  }
}

/** The wheel installed by pip into a fresh venv from wheels alone (no index), a bad scene refused there with the
 * command's message, and the check's answers. */
export function freshVenvTest(python, cli) {
  const whl = theWheel();
  wheelIsPure(whl, python);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cspace-fresh-'));
  try {
    eq(spawnSync('python3', ['-m', 'venv', dir]).status, 0, 'python3 -m venv');
    const pip = spawnSync(path.join(dir, 'bin/pip'), ['install', '-q', '--disable-pip-version-check', '--no-index',
      '--find-links', WHEELS, whl], { encoding: 'utf8' });
    eq(pip.status, 0, `pip install the wheel into a fresh venv: ${pip.stderr.slice(-800)}`);
    const py = path.join(dir, 'bin/python');
    const refused = spawnSync(py, ['-c', `import json, sys
from cspace_widgets import Morph, WidgetError
w = Morph(preset="lab")
try:
    w.scene = json.loads(sys.argv[1])
    print("accepted")
except WidgetError as e:
    print(json.dumps([str(e), w.attributes]))`, JSON.stringify(BAD_SCENE)], { encoding: 'utf8' });
    eq(refused.status, 0, `the refusal in the fresh venv: ${refused.stderr.slice(-800)}`);
    eq(JSON.parse(refused.stdout), [cliRefusal(cli, BAD_SCENE), { preset: 'lab' }], 'refused with the command\'s message; the widget keeps its attributes');
    const asked = spawnSync(py, ['-c', asker('import cspace_widgets._check as check')], { encoding: 'utf8' });
    eq(asked.status, 0, `the check's answers: ${asked.stderr.slice(-800)}`);
    const got = JSON.parse(asked.stdout);
    checkAnswers(got, '_Wasmtime');
    return got.answers;
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

/** The wheel unpacked into Pyodide's site-packages (as micropip would) and its check asked the same questions: the
 * browser's WebAssembly gives the answers wasmtime gave. */
export async function pyodideTest(wasmtimeAnswers) {
  const { loadPyodide } = await import('pyodide');
  const py = await loadPyodide();
  const sitePackages = py.runPython('import site; site.getsitepackages()[0]');
  py.unpackArchive(new Uint8Array(fs.readFileSync(theWheel())), 'wheel', { extractDir: sitePackages });
  // The check alone: the package's __init__ needs anywidget, which a Pyodide without its packages lacks.
  const load = `import importlib.util, site
spec = importlib.util.spec_from_file_location("check", site.getsitepackages()[0] + "/cspace_widgets/_check.py")
check = importlib.util.module_from_spec(spec)
spec.loader.exec_module(check)`;
  let out = '';
  py.setStdout({ batched: (s) => (out += s) });
  py.runPython(asker(load));
  const got = JSON.parse(out);
  checkAnswers(got, '_Browser');
  eq(got.answers, wasmtimeAnswers, 'the answers of wasmtime and of the browser\'s WebAssembly');
}
