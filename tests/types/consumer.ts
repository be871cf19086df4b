// An author's TypeScript against the packed cspace-widgets.d.ts, compiled with `tsc --strict` (no skipLibCheck) by
// tests/types/check.mjs: every element from the tag map, every documented property and method, typed events, and
// the state and scene shapes the guide shows. A line that stops compiling is a broken promise to authors.
import { loadWasm, defineElements } from 'cspace-widgets';
import type { CspaceMorphReadout, WorkbenchScene, PredictResult } from 'cspace-widgets';

await loadWasm({ url: '/pkg/x.wasm' });
defineElements();

const morph = document.createElement('cspace-morph');
morph.preset = 'micro';
morph.resolution = 2;
morph.thickness = 0.05;
morph.torus = 'off';
morph.permalink = true;
morph.autoplay = false;
const scene: WorkbenchScene = {
  arm: { lengths: [1, 1], link_radius: 0.03 },
  obstacles: [{ name: 'block', rect: [0.55, 0.15, 0.95, 0.55] }, { name: 'wedge', polygon: [[1.2, -0.4], [1.6, -0.4], [1.4, -0.1]] }],
  raster: { n1: 360, n2: 360 },
  query: { start_deg: [90, 57], goal_deg: [-90, 57] },
};
morph.scene = scene;
morph.state = { centres: { block: [0.95, 0] } };
morph.state = { q: [90, 57] };
await morph.ready;
const r: CspaceMorphReadout | null = morph.readout;
const free: number | undefined = r?.freeComponents;
const at: [number, number] | null = morph.worldToScreen(0.5, 0.5);
morph.chartToScreen(90, 57);
morph.torusToScreen(0, 0);
morph.addEventListener('readout', (e) => console.log(e.detail.freeComponents, free, at));
morph.addEventListener('error', (e) => console.log(e.detail.message.length));
morph.addEventListener('change', (e) => console.log(e.detail.occupied));
morph.reset();
morph.savePng();
morph.saveSvg();
morph.refreshTheme();
morph.destroy();

const studio = document.createElement('minkowski-studio');
studio.mode = 'gjk';
studio.theta = 30;
studio.robot = '[[0,0],[0.2,0],[0,0.2]]';
studio.state = { theta: 10 };
studio.vertexToScreen('robot', 0);
studio.addEventListener('readout', (e) => console.log(e.detail.mode));

const doorway = document.createElement('disc-doorway');
doorway.radius = 0.3;
doorway.disc = 'rusty';
doorway.addEventListener('reset', (e) => console.log(e.type));

const lens = document.createElement('jacobian-lens');
lens.theta2 = 10;
lens.theta1 = 45;
lens.transpose = true;
lens.state = { q: [45, 90], lengths: [1, 1] };
lens.toggleElbow();
lens.addEventListener('readout', (e) => console.log(e.detail.ratio));

const slices = document.createElement('torus-slices');
slices.resolution = 3;
slices.l3 = 0.4;
slices.state = { q: [90, -60, 0] };
slices.scene = null;

const planner = document.createElement('heading-planner');
planner.theta = 45;
planner.pick = 'start';
planner.scene = { robot: [[-0.5, -0.1], [0.5, -0.1], [0.5, 0.1], [-0.5, 0.1]], obstacles: [{ rect: [-3, -0.1, -0.3, 0.1] }], bounds: [-3, -3, 3, 3], start: [0, -1.5], goal: [0, 1.5] };

const predict = document.createElement('cspace-predict');
predict.key = 'ratio';
predict.tolerance = '5%';
const result: PredictResult | null = await predict.check({ shown: true });
predict.addEventListener('check', (e) => console.log(e.detail.correct, result, predict.result));

const link = document.createElement('cspace-link');
link.for = 'lens';
link.state = '{"theta2": 10}';
const holds: boolean | null = link.holds;
await link.follow();
link.addEventListener('follow', (e) => console.log(e.detail.holds, holds));

const all: HTMLElement[] = [morph, studio, doorway, lens, slices, planner, predict, link];
console.log(all.length);
