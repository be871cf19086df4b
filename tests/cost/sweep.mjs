// The hostile-cost sweep (issue 35.4): the `cspace` command on inputs at and over its limits and at their products
// (many obstacles × many vertices × the finest resolution, a fine heading sweep, T³ at 1°, the largest polygons,
// an endless input). Each must finish or be refused within 10 s, with a bounded peak memory; a refusal must name
// its limit; an input run on purpose without a limit must say on stderr how far it is, and stop on SIGINT. Prints
// one table row per input (input, outcome, time, peak memory) and "N passed, N failed".
//   node tests/cost/sweep.mjs [path/to/cspace]   (the release build: the budgets are set for it)
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const cli = path.resolve(process.argv[2] || 'target/release/cspace');
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'cspace-cost-'));
const LIMIT_S = 10;
const LIMIT_MB = 1024;

// Coordinates to 7 decimals (a 600-gon of 9 cm stays convex): 200 polygons of 600 vertices stay under the 4 MB a
// scene's text may have.
const round = (x) => Math.round(x * 1e7) / 1e7;
const ngon = (n, r, [cx, cy] = [0, 0], at = round) => Array.from({ length: n }, (_, k) => [at(cx + r * Math.cos((2 * Math.PI * k) / n)), at(cy + r * Math.sin((2 * Math.PI * k) / n))]);
const exact = (x) => x;
const file = (name, scene) => {
  const f = path.join(dir, name);
  fs.writeFileSync(f, JSON.stringify(scene));
  return f;
};
/** A Workbench scene of k polygons of v vertices on an n² raster, with an arm of `lengths`. */
const workbench = (k, v, n, lengths = [1, 1]) => ({ arm: { lengths }, obstacles: Array.from({ length: k }, (_, i) => ({ name: `o${i}`, polygon: ngon(v, 0.09, [-1.5 + (3 * (i % 16)) / 16, -1.5 + (3 * Math.floor(i / 16)) / 16]) })), raster: { n1: n, n2: n } });
/** A translation scene of k long bars crossing at the centre. */
const bars = (k) => ({ robot: [[-0.05, -0.05], [0.05, -0.05], [0.05, 0.05], [-0.05, 0.05]], bounds: [-3, -3, 3, 3], start: [2.9, 2.9], goal: [-2.9, -2.9],
  obstacles: Array.from({ length: k }, (_, i) => {
    const a = (Math.PI * i) / k;
    return { name: `b${i}`, polygon: [[-2.5, -0.02], [2.5, -0.02], [2.5, 0.02], [-2.5, 0.02]].map(([x, y]) => [x * Math.cos(a) - y * Math.sin(a), x * Math.sin(a) + y * Math.cos(a)]) };
  }) });

const CASES = [
  ['raster: the lab preset', ['raster', '--preset', 'lab'], 'runs'],
  ['raster: a scene text over 4 MB', ['raster', file('big.json', { ...workbench(256, 600, 1440), pad: 'x'.repeat(4.2e6) })], 'refused', /4 MB/],
  ['raster: 200 × 600 vertices at 1,440² (fast engine)', ['raster', file('w200x600.json', workbench(200, 600, 1440))], 'runs'],
  ['raster: 64 × 100 vertices at 720², per-cell engine', ['raster', file('w64x100.json', workbench(64, 100, 720)), '--engine', 'per-cell'], 'refused', /per-cell|--max-cost/],
  ['raster: a three-link arm, 256 × 100 at 1,440²', ['raster', file('w3.json', workbench(256, 100, 1440, [0.7, 0.7, 0.6]))], 'either', /raster3|two links|links/],
  ['raster: /dev/zero', ['raster', '/dev/zero'], 'refused', /bytes|large|at most|JSON/i],
  ['raster --certify: 26 × 400 vertices at 1,440², refined 4 levels', ['raster', file('c26x400.json', workbench(26, 400, 1440)), '--certify', 'on', '--refine', '4'], 'refused', /certified cells.*--max-cost/],
  ['raster --certify: 26 × 40 vertices at 360², refined 4 levels', ['raster', file('c26x40.json', workbench(26, 40, 360)), '--certify', 'on', '--refine', '4'], 'either', /certified cells.*--max-cost/],
  ['raster3: the Workbench at 1°', ['raster3', '--preset', 'workbench', '--l3', '0.5', '--n', '360'], 'runs'],
  ['raster3: 60 blocks at 1°', ['raster3', file('t60.json', workbench(60, 4, 180)), '--l3', '0.5', '--n', '360'], 'either', /MB|at most|budget|cost/i],
  ['raster3: --n 8.9', ['raster3', '--preset', 'workbench', '--l3', '0.5', '--n', '8.9'], 'refused', /whole|integer|n/],
  ['translate: 16 crossing bars, a 1° sweep', ['translate', file('b16.json', bars(16)), '--sweep', '1'], 'runs'],
  ['translate: 64 crossing bars, a 1° sweep', ['translate', file('b64.json', bars(64)), '--sweep', '1'], 'refused', /max-cost|edges/],
  ['translate: 8 crossing bars, a 0.001° sweep', ['translate', file('b8.json', bars(8)), '--sweep', '0.001'], 'either', /sweep|step|max-cost|at least/i],
  ['star: two 1,000-vertex polygons', ['star', '--robot', JSON.stringify(ngon(1000, 0.3, [0, 0], exact)), '--obstacle', JSON.stringify(ngon(1000, 0.5, [0, 0], exact)), '--theta-deg', '10'], 'runs'],
  ['star: a 1,001-vertex polygon', ['star', '--robot', JSON.stringify(ngon(1001, 0.3, [0, 0], exact)), '--obstacle', JSON.stringify(ngon(3, 0.5)), '--theta-deg', '0'], 'refused', /at most|vertices/],
];

/** Runs the command with a time limit, sampling its peak resident memory (VmHWM) until it exits. */
function run(args) {
  return new Promise((resolve) => {
    const t0 = performance.now();
    const child = spawn(cli, args, { stdio: ['ignore', 'ignore', 'pipe'] });
    let stderr = '';
    let peakKb = 0;
    child.stderr.on('data', (d) => (stderr += d));
    const sample = () => {
      try {
        const m = /VmHWM:\s+(\d+) kB/.exec(fs.readFileSync(`/proc/${child.pid}/status`, 'utf8'));
        if (m) peakKb = Math.max(peakKb, Number(m[1]));
      } catch {
        // Gone, or no /proc here: the last sample stands.
      }
    };
    const poll = setInterval(sample, 5);
    const kill = setTimeout(() => child.kill('SIGKILL'), (LIMIT_S + 5) * 1000);
    child.on('close', (code, signal) => {
      clearInterval(poll);
      clearTimeout(kill);
      resolve({ code, signal, s: (performance.now() - t0) / 1000, mb: peakKb / 1024, stderr: stderr.trim().split('\n').pop() ?? '' });
    });
  });
}

let passed = 0;
let failed = 0;
console.log('| input | outcome | time | peak memory |\n|---|---|---|---|');
for (const [name, args, want, says] of CASES) {
  const r = await run(args);
  const outcome = r.signal ? `killed (${r.signal})` : r.code === 0 ? 'runs' : r.code === 2 ? 'refused' : `exit ${r.code}`;
  const problems = [];
  if (r.s > LIMIT_S) problems.push(`took ${r.s.toFixed(1)} s (limit ${LIMIT_S} s)`);
  if (r.mb > LIMIT_MB) problems.push(`peak ${r.mb.toFixed(0)} MB (limit ${LIMIT_MB} MB)`);
  if (want !== 'either' && outcome !== want) problems.push(`${outcome}, not ${want}`);
  if (outcome === 'refused' && says && !says.test(r.stderr)) problems.push(`the refusal does not say its limit: ${r.stderr}`);
  if (!['runs', 'refused'].includes(outcome)) problems.push(outcome);
  const said = outcome === 'refused' ? `: ${r.stderr.slice(0, 110)}` : '';
  const mb = r.mb > 0 ? `${r.mb.toFixed(0)} MB` : 'done before the first 5 ms sample';
  console.log(`| ${name} | ${outcome}${said} | ${r.s.toFixed(2)} s | ${mb} |`);
  if (problems.length) {
    failed++;
    console.log(`  FAIL ${name}: ${problems.join('; ')}`);
  } else passed++;
}

// Long on purpose (`--max-cost none`): a progress line on stderr within the first seconds, and Ctrl-C (SIGINT) stops
// the command at once, with nothing written to stdout.
const LONG = [
  ['raster: 256 × 100 at 360², per-cell engine, --max-cost none', ['raster', file('w256x100.json', workbench(256, 100, 360)), '--engine', 'per-cell', '--max-cost', 'none']],
  ['raster --certify: 26 × 100 at 720², refined 4 levels, --max-cost none', ['raster', file('c26x100.json', workbench(26, 100, 720)), '--certify', 'on', '--refine', '4', '--max-cost', 'none']],
  ['translate: 64 crossing bars, a 1° sweep, --max-cost none', ['translate', file('b64.json', bars(64)), '--sweep', '1', '--max-cost', 'none']],
];
const PROGRESS_S = 3;

/** Runs the command until its first progress line (or 5 s), then sends SIGINT: when the line came, how long the
 * command took to stop, how it ended, and what it wrote. */
function interrupt(args) {
  return new Promise((resolve) => {
    const t0 = performance.now();
    const child = spawn(cli, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    let [stdout, line, said, asked] = ['', '', null, null];
    const stop = () => {
      asked ??= performance.now();
      child.kill('SIGINT');
    };
    child.stdout.on('data', (d) => (stdout += d));
    child.stderr.on('data', (d) => {
      const m = /cspace: [^\n]* of [^\n]*/.exec(String(d));
      if (m && said === null) {
        [line, said] = [m[0], (performance.now() - t0) / 1000];
        stop();
      }
    });
    const late = setTimeout(stop, 5000);
    const kill = setTimeout(() => child.kill('SIGKILL'), 10000);
    child.on('close', (code, signal) => {
      clearTimeout(late);
      clearTimeout(kill);
      resolve({ said, line, stopS: asked ? (performance.now() - asked) / 1000 : null, code, signal, stdout });
    });
  });
}

for (const [name, args] of LONG) {
  const r = await interrupt(args);
  const problems = [];
  if (r.said === null || r.said > PROGRESS_S) problems.push(`no progress line within ${PROGRESS_S} s`);
  if (!(r.signal === 'SIGINT' || r.code === 130)) problems.push(`ended with ${r.signal ?? r.code}, not by SIGINT`);
  if (r.stopS === null || r.stopS > 1) problems.push(`stopped ${r.stopS?.toFixed(2)} s after SIGINT (limit 1 s)`);
  if (r.stdout) problems.push(`wrote ${r.stdout.length} bytes to stdout`);
  console.log(`| ${name} | "${r.line}" after ${r.said?.toFixed(2)} s; SIGINT stopped it in ${r.stopS?.toFixed(2)} s | | |`);
  if (problems.length) {
    failed++;
    console.log(`  FAIL ${name}: ${problems.join('; ')}`);
  } else passed++;
}
fs.rmSync(dir, { recursive: true, force: true });
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
