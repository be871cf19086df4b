// The wasm half of the benchmark: the same kernels (crates/cspace-wasm/src/bench.rs, the `bench` feature; scripts/bench.sh
// builds them into target/pkg-bench) compiled to wasm, timed under node. Reads the native lines from argv[2] and ends with the summary line of fast/per-cell ratios.
import fs from 'node:fs';
import { initSync, BenchKernel, CertifyKernel, GluedKernel, PlanKernel, SlicesKernel, TranslateKernel } from '../target/pkg-bench/cspace_wasm.js';

const wasmExports = initSync({ module: fs.readFileSync(new URL('../target/pkg-bench/cspace_wasm_bg.wasm', import.meta.url)) });
const wasmMemoryBytes = () => wasmExports.memory.buffer.byteLength;
const lines = fs.existsSync(process.argv[2] || '') ? fs.readFileSync(process.argv[2], 'utf8').trim().split('\n').map((l) => JSON.parse(l)) : [];

function median(runs, f) {
  f();
  const t = [];
  for (let k = 0; k < runs; k++) {
    const t0 = performance.now();
    f();
    t.push(performance.now() - t0);
  }
  t.sort((a, b) => a - b);
  return t[Math.floor(t.length / 2)];
}

for (const scene of ['micro', 'lab']) {
  for (const [engine, runs] of [['fast', 400], ['per-cell', 12]]) {
    const k = new BenchKernel(scene, engine);
    const extra = engine === 'fast' ? ['pixels', ...(scene === 'lab' ? ['path'] : [])] : [];
    for (const what of ['raster', 'frame', ...extra]) {
      const fn = { raster: () => k.raster(), frame: () => k.frame(), pixels: () => k.pixels_only(), path: () => k.path() }[what];
      if (what === 'path') k.raster();
      const line = { target: 'wasm', scene, n: 360, engine, what, median_ms: Number(median(runs, fn).toFixed(5)), runs };
      console.log(JSON.stringify(line));
      lines.push(line);
    }
    k.free();
  }
}
const get = (target, scene, engine, what) => lines.find((l) => l.target === target && l.scene === scene && l.engine === engine && l.what === what)?.median_ms;
const summary = {};
for (const target of ['native', 'wasm']) {
  for (const scene of ['micro', 'lab']) {
    for (const what of ['raster', 'frame']) {
      const fast = get(target, scene, 'fast', what);
      const slow = get(target, scene, 'per-cell', what);
      if (fast && slow) summary[`${target}/${scene}/${what}`] = { fast_ms: fast, per_cell_ms: slow, speedup: Number((slow / fast).toFixed(1)) };
    }
    const px = get(target, scene, 'fast', 'pixels');
    if (px) summary[`${target}/${scene}/pixels_only_ms`] = px;
  }
}
const labFrame = get('wasm', 'lab', 'fast', 'frame');
// The torus path (issue 13.1), against the raster it searches, in the same process.
for (const target of ['native', 'wasm']) {
  const path = get(target, 'lab', 'fast', 'path');
  const raster = get(target, 'lab', 'fast', 'raster');
  if (path) summary[`${target}/lab/path`] = { path_ms: path, per_raster: Number((path / raster).toFixed(2)), max_ms: target === 'native' ? 1 : 2, met: path <= (target === 'native' ? 1 : 2) };
}
summary.targets = { wasm_lab_frame_ms_max: 0.25, wasm_lab_frame_ms: labFrame, met: labFrame <= 0.25, speedup_min: 50 };
console.log(JSON.stringify({ summary }));

// Exercise 5 (issue 13.3): <torus-slices>' drag step at 2° against its whole recompute at 2° (same process), and
// the 1° recompute, with the wasm memory it needs.
{
  const two = new SlicesKernel(2);
  const drag = median(40, () => two.drag_step());
  const key = median(15, () => two.key_step());
  const whole2 = median(9, () => two.recompute());
  const pixels = median(15, () => two.pixels());
  two.free();
  const one = new SlicesKernel(1);
  const whole1 = median(3, () => one.recompute());
  const memory = wasmMemoryBytes();
  one.free();
  for (const [what, n, ms, runs] of [['t3-drag-step', 180, drag, 40], ['t3-key-step', 180, key, 15], ['t3-recompute', 180, whole2, 9], ['t3-pixels', 180, pixels, 15], ['t3-recompute', 360, whole1, 3]]) {
    console.log(JSON.stringify({ target: 'wasm', scene: 'workbench3', n, engine: 'fast', what, median_ms: Number(ms.toFixed(3)), runs }));
  }
  console.log(JSON.stringify({ summary_t3: {
    drag_step_2deg_ms: Number(drag.toFixed(2)), max_ms: 16, met: drag <= 16,
    drag_vs_recompute: Number((whole2 / drag).toFixed(2)), key_vs_drag: Number((key / drag).toFixed(2)),
    recompute_1deg_ms: Number(whole1.toFixed(1)), recompute_1deg_max_ms: 250, recompute_met: whole1 <= 250,
    wasm_memory_mb_at_1deg: Number((memory / 1048576).toFixed(1)),
  } }));
}

// Exercise 6 (issue 14): the rod preset's verdict at one heading, and the strip of 360 whole-degree headings.
{
  const k = new TranslateKernel();
  const heading = median(50, () => k.heading());
  const strip = median(9, () => k.strip());
  k.free();
  for (const [what, n, ms, runs] of [['translate-heading', 1, heading, 50], ['translate-strip', 360, strip, 9]]) {
    console.log(JSON.stringify({ target: 'wasm', scene: 'rod', n, engine: 'exact', what, median_ms: Number(ms.toFixed(3)), runs }));
  }
  const native = (what) => lines.find((l) => l.target === 'native' && l.scene === 'rod' && l.what === what)?.median_ms;
  console.log(JSON.stringify({ summary_translate: {
    heading_ms: Number(heading.toFixed(3)), heading_max_ms: 1, heading_met: heading <= 1,
    strip_ms: Number(strip.toFixed(2)), strip_max_ms: 50, strip_met: strip <= 50,
    wasm_per_native: native('translate-strip') ? Number((strip / native('translate-strip')).toFixed(2)) : null,
  } }));
}

// Certified cells (issue 29): the pocket scene certified at 1° and refined three levels (its proof of one free
// component), against its plain raster in the same process; the refinement's target is 250 ms in wasm.
{
  const k = new CertifyKernel();
  const raster = median(40, () => k.raster());
  const certify = median(9, () => k.certify());
  const refine3 = median(5, () => k.refine(3));
  // The whole job the reader waits for after "Refine the pocket" (spread over frames in the page).
  const proof3 = median(5, () => k.proof(3));
  k.free();
  for (const [what, n, ms, runs] of [['raster', 360, raster, 40], ['certify', 360, certify, 9], ['refine3', 2880, refine3, 5], ['proof3', 2880, proof3, 5]]) {
    console.log(JSON.stringify({ target: 'wasm', scene: 'pocket', n, engine: what === 'raster' ? 'fast' : 'exact', what, median_ms: Number(ms.toFixed(3)), runs }));
  }
  console.log(JSON.stringify({ summary_certify: {
    certify_ms: Number(certify.toFixed(2)), refine3_ms: Number(refine3.toFixed(2)), refine3_max_ms: 250, refine3_met: refine3 <= 250,
    proof3_ms: Number(proof3.toFixed(2)), proof3_per_raster: Number((proof3 / raster).toFixed(1)),
    certify_per_raster: Number((certify / raster).toFixed(1)), refine3_per_raster: Number((refine3 / raster).toFixed(1)),
  } }));
}

// The planners (issue 30): a full A* run on the lab at 1° (clamp out of reach, 258 moves) against one frame, and a
// PRM of 10,000 samples against 250 ms, each beside the raster it runs on, in the same process.
{
  const k = new PlanKernel();
  const raster = median(20, () => k.raster());
  const astar = median(9, () => k.astar());
  const prm = median(5, () => k.prm());
  k.free();
  for (const [what, ms, runs] of [['raster', raster, 20], ['astar', astar, 9], ['prm10k', prm, 5]]) {
    console.log(JSON.stringify({ target: 'wasm', scene: 'lab', n: 360, engine: 'plan', what, median_ms: Number(ms.toFixed(3)), runs }));
  }
  console.log(JSON.stringify({ summary_plan: { astar_ms: Number(astar.toFixed(2)), astar_max_ms: 16, astar_met: astar <= 16,
    prm10k_ms: Number(prm.toFixed(2)), prm10k_max_ms: 250, prm10k_met: prm <= 250, astar_per_raster: Number((astar / raster).toFixed(1)) } }));
}

// The glued torus (issue 17): a drag step's texture update against the lab's whole frame (raster, labels, pixels)
// in the same process, and a turn, a roll step and the 2-D fallback's surface against the 60 fps frame budget.
{
  const k = new GluedKernel();
  const texture = median(200, () => k.texture());
  const turn = median(100, () => k.turn());
  const roll = median(50, () => k.roll());
  const paint2d = median(50, () => k.paint2d());
  k.free();
  for (const [what, ms, runs] of [['glued-texture', texture, 200], ['glued-turn', turn, 100], ['glued-roll-step', roll, 50], ['glued-paint2d', paint2d, 50]]) {
    console.log(JSON.stringify({ target: 'wasm', scene: 'lab', n: 360, engine: 'fast', what, median_ms: Number(ms.toFixed(3)), runs }));
  }
  console.log(JSON.stringify({ summary_glued: {
    texture_ms: Number(texture.toFixed(3)), texture_max_ms: 1, texture_met: texture <= 1,
    texture_per_lab_frame: labFrame ? Number((texture / labFrame).toFixed(2)) : null,
    turn_ms: Number(turn.toFixed(3)), roll_step_ms: Number(roll.toFixed(3)), paint2d_wasm_ms: Number(paint2d.toFixed(3)),
    frame_budget_ms: 16.7,
  } }));
}
