// The hostile-input sweep: every attribute of every element fed malformed JSON, wrong types, NaN, ±Infinity, 1e300,
// empty lists, a 10,000-vertex polygon, clockwise and non-convex polygons and out-of-range values. Each must give a
// clear message in the element's error box and its `error` event, keep the previous valid state, leave the other
// widgets working, and log nothing to the console.
import { assert, eq, openPage } from './common.mjs';
import { ELEMENTS, WIDGET_TAGS } from '../../web/interface.js';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const ngon = (n, r = 1) => JSON.stringify(Array.from({ length: n }, (_, k) => [r * Math.cos((2 * Math.PI * k) / n), r * Math.sin((2 * Math.PI * k) / n)]));
const clockwise = '[[0,0],[0,1],[1,1],[1,0]]';
const nonConvex = '[[0,0],[2,0],[1,0.3],[2,2],[0,2]]';
const numbers = ['NaN', 'Infinity', '-Infinity', '1e300', '-1e300', '', 'abc', '[]', '{}'];
const polygons = ['{', '[', '42', '"square"', '{}', '[]', '[[0,0],[1,0]]', '[[0,0],[1,0],[NaN,1]]', '[[0,0],[1e300,0],[0,1]]',
  '[["a","b"],[1,0],[0,1]]', clockwise, nonConvex, ngon(10000)];
const scenes = ['{', 'null', '[]', '42', '{}', '{"arm":{"lengths":[1,1]}}', '{"arm":{"lengths":[1,1]},"obstacles":[],"extra":1}',
  '{"arm":{"lengths":[1,"x"]},"obstacles":[]}', '{"arm":{"lengths":[1,1e300]},"obstacles":[]}', '{"arm":{"lengths":[1,1],"link_radius":-1},"obstacles":[]}',
  `{"arm":{"lengths":[1,1]},"obstacles":[{"name":"cw","polygon":${clockwise}}]}`,
  `{"arm":{"lengths":[1,1]},"obstacles":[{"name":"nc","polygon":${nonConvex}}]}`,
  `{"arm":{"lengths":[1,1]},"obstacles":[{"name":"big","polygon":${ngon(10000)}}]}`,
  '{"arm":{"lengths":[1,1]},"obstacles":[{"name":"r","rect":[1,0,0,1]}]}', '{"arm":{"lengths":[1,1]},"obstacles":[],"raster":{"n1":4,"n2":4}}',
  '{"arm":{"lengths":[1,1]},"obstacles":[],"raster":{"n1":100000,"n2":360}}',
  // Issue 35: each limit allows it, their product does not (64 polygons of 300 vertices on a 1,440² raster).
  `{"arm":{"lengths":[1,1]},"obstacles":[${Array.from({ length: 64 }, (_, k) => `{"name":"o${k}","polygon":${ngon(300, 0.2 + 0.01 * k)}}`).join(',')}],"raster":{"n1":1440,"n2":1440}}`];

/** Per element: a valid starting markup and, per attribute, the hostile values. */
const table = {
  'cspace-morph': { attrs: { preset: 'micro' }, sweep: { scene: [...scenes, '{"arm":{"lengths":[1,1,1]},"obstacles":[]}', `{"arm":{"lengths":${JSON.stringify(Array(1000).fill(0.01))}},"obstacles":[]}`], preset: ['nope', '', '<img src=x onerror=alert(1)>'], resolution: ['3', '0', ...numbers], thickness: ['0.5', '-0.01', ...numbers],
    torus: ['maybe', 'ON', '1', '<img src=x onerror=alert(1)>'], certify: ['maybe', 'ON', '1', '<img src=x onerror=alert(1)>'],
    refine: ['5', '-1', '1.5', '64', ...numbers], planner: ['dfs', 'A*', 'ASTAR', '<img src=x onerror=alert(1)>'],
    'plan-step': ['-1', '1.5', '1e30', 'start', ...numbers] } },
  'minkowski-studio': { attrs: {}, sweep: { robot: polygons, obstacle: polygons, theta: numbers, mode: ['nope', ''],
    preset: ['nope', '', '<img src=x onerror=alert(1)>'], at: ['qc', 'QQ', '1'] } },
  'disc-doorway': { attrs: {}, sweep: { radius: ['-0.1', '5', ...numbers], disc: ['nope', ''] } },
  'jacobian-lens': { attrs: {}, sweep: { theta1: numbers, theta2: numbers, lengths: ['{', '[1]', '[1,2,3]', '[1,-1]', '[0,1]', '[NaN,1]', '[1e300,1]', '"1,1"', '{}', '[]'],
    transpose: ['yes', '1', 'nope'], qdot: ['{', '[1]', '[NaN,0]', '[1e300,0]', '"1,0"', '{}'] } },
  'torus-slices': { attrs: { resolution: '3' }, sweep: { preset: ['nope', '', '<img src=x onerror=alert(1)>'], scene: scenes,
    l3: ['0.81', '-0.01', ...numbers], resolution: ['4', '0', '1.5', ...numbers], slices: ['0', '7', '2.5', ...numbers],
    q: ['[1, 2]', '[1, 2, NaN]', '[1e300, 0, 0]', '"north"', ...numbers], yaw: numbers } },
  'heading-planner': { attrs: {}, sweep: { preset: ['nope', '', '<img src=x onerror=alert(1)>'], theta: numbers, pick: ['nobody', ''],
    scene: ['{', 'null', '[]', '{}', '{"robot": [[0,0],[1,0],[0,1]], "obstacles": [], "bounds": [0,0,1,1], "start": [2,2], "goal": [0,0]}',
      `{"robot": ${clockwise}, "obstacles": [], "bounds": [-1,-1,1,1], "start": [0,0], "goal": [0,0]}`,
      `{"robot": [[0,0],[1,0],[0,1]], "obstacles": [{"polygon": ${nonConvex}}], "bounds": [-1,-1,1,1], "start": [0,0], "goal": [0,0]}`,
      '{"robot": [[0,0],[1,0],[0,1]], "obstacles": [], "bounds": [1,1,-1,-1], "start": [0,0], "goal": [0,0]}',
      `{"robot": ${ngon(10000)}, "obstacles": [], "bounds": [-1,-1,1,1], "start": [0,0], "goal": [0,0]}`] } },
  'four-bar-linkage': { attrs: {}, sweep: { preset: ['nope', 'Crank-Rocker', '<img src=x onerror=alert(1)>'],
    lengths: ['{', '[1]', '[1,2,3]', '[1,0.1,0.1,5]', '[0,1,1,1]', '[NaN,1,1,1]', '[1e300,1,1,1]', '[1,1,1,1,1]', '"1,1,1,1"', '{}', '[]', ...numbers],
    config: ['[1]', '[NaN, 0]', '[1e300, 0]', '"north"', '{}', ...numbers], block: ['[1]', '[1e9, 0]', '[NaN, 0]', 'somewhere', ...numbers] } },
};

test('the sweep covers every attribute of every widget in the interface (web/interface.js) and every one it observes', async ({ browser, url }) => {
  eq(Object.keys(table).sort(), [...WIDGET_TAGS].sort(), 'a sweep for every widget');
  for (const tag of WIDGET_TAGS) {
    eq(ELEMENTS[tag].attributes.map((a) => a.name).filter((a) => !(a in table[tag].sweep)), [], `${tag}: attributes without hostile values`);
  }
  const { page } = await openPage(browser, url + 'index.html');
  const declared = await page.evaluate((tags) => Object.fromEntries(tags.map((t) => [t, customElements.get(t).observedAttributes])), WIDGET_TAGS);
  for (const [tag, attrs] of Object.entries(declared)) {
    eq(attrs.filter((a) => !(a in table[tag].sweep) && !ELEMENTS[tag].flags.some((f) => f.name === a)), [], `${tag}: observed attributes without hostile values (flags take any text)`);
  }
  eq(ELEMENTS['cspace-predict'].attributes.map((a) => a.name).filter((a) => !PREDICT_CASES.some(([k]) => k === a) && !['embed', 'unit'].includes(a)), [],
    'cspace-predict: attributes without hostile values (embed and unit take any text)');
  await page.close();
});

const PREDICT_CASES = [
  ['for', 'no-such-widget'], ['for', ''], ['key', 'no.such.path'], ['state', '{'], ['state', '[1,2]'], ['state', '{"q": "north"}'],
  ['tolerance', 'abc'], ['vary', '{'], ['vary', '{"q": 5}'], ['slide', 'no-such-obstacle'], ['choices', '|'], ['digits', 'abc'],
];

test('cspace-predict: every hostile attribute gives the reader a sentence, not a crash', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const cases = PREDICT_CASES;
  const out = await page.evaluate(async (cases) => {
    const results = [];
    for (const [attr, value] of cases) {
      const p = document.createElement('cspace-predict');
      p.setAttribute('for', 'lens');
      p.setAttribute('key', 'ratio');
      p.setAttribute(attr, value);
      p.innerHTML = '<span slot="question">q</span>';
      document.body.append(p);
      await new Promise((r) => setTimeout(r, 0));
      const input = p.querySelector('.cs-predict-guess');
      if (input) input.value = '1';
      if (input) input.dispatchEvent(new Event('input', { bubbles: true }));
      await p.check({ shown: !input });
      results.push([attr, value, p.querySelector('.cs-predict-verdict')?.textContent ?? '']);
      p.remove();
    }
    return results;
  }, cases);
  for (const [attr, value, verdict] of out) {
    assert(verdict.length > 20 && !/undefined|NaN|\[object/.test(verdict), `${attr}=${JSON.stringify(value)}: the verdict says ${JSON.stringify(verdict)}`);
  }
  console.log(`    e.g. for="no-such-widget" → ${out[0][2]}`);
  eq(problems.filter((p) => !p.startsWith('console.warning')), [], 'console problems');
  await page.close();
});

for (const [tag, spec] of Object.entries(table)) {
  test(`${tag}: every hostile attribute value is refused clearly, the previous state kept`, async ({ browser, url }) => {
    const { page, problems } = await openPage(browser, url + 'index.html');
    const results = await page.evaluate(async ([tag, spec]) => {
      const host = document.createElement('div');
      document.body.append(host);
      const el = document.createElement(tag);
      for (const [k, v] of Object.entries(spec.attrs)) el.setAttribute(k, v);
      host.append(el);
      await el.ready;
      const out = [];
      for (const [attr, values] of Object.entries(spec.sweep)) {
        for (const value of values) {
          const before = JSON.stringify(el.readout);
          let message = null;
          const onError = (e) => { message = e.detail.message; };
          el.addEventListener('error', onError);
          el.setAttribute(attr, value);
          await new Promise((r) => setTimeout(r, 0));
          el.removeEventListener('error', onError);
          const box = el.querySelector('.cs-error');
          const kept = JSON.stringify(el.readout) === before;
          out.push({ attr, value: value.length > 60 ? `${value.slice(0, 60)}… (${value.length} chars)` : value, message,
            shown: box && !box.hidden && box.textContent === message, kept, html: !!el.querySelector('img') });
          el.removeAttribute(attr);
          for (const [k, v] of Object.entries(spec.attrs)) el.setAttribute(k, v);
        }
      }
      host.remove();
      return out;
    }, [tag, spec]);
    const bad = results.filter((r) => !r.message || !r.shown || !r.kept || r.html || r.message.length < 12);
    for (const r of results.slice(0, 3)) console.log(`    ${tag} ${r.attr}=${JSON.stringify(r.value)} → ${r.message}`);
    eq(bad.map((r) => `${r.attr}=${JSON.stringify(r.value)}: message=${JSON.stringify(r.message)} shown=${r.shown} kept=${r.kept}`), [], `${tag}: refusals`);
    eq((await page.$eval('#morph-lab', (e) => e.readout.freeComponents)), 2, 'the other widgets are unaffected');
    eq(problems, [], 'console problems');
    assert(results.length > 10, 'swept');
    await page.close();
  });
}
