// Resolution made honest (issue 29): the Morph's Certify control in a browser. The pocket the first drag leaves is
// marked and one click refines it to a proof that it is joined; the needle's sampled path collides between cell
// centres (checked with the core's exact contact test) and the certified path does not; the control round-trips
// through its attributes, properties, its Cells control and a permalink, and refuses bad depths in words.
import { assert, eq, widgetPage } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const certifyPage = (browser, url) => widgetPage(browser, url, 'certify-test');

test('the pocket: the first drag marks it, and one click refines it to a proof that it is joined', async ({ browser, url }) => {
  const { page, problems } = await certifyPage(browser, url);
  const seen = await page.evaluate(async () => {
    const el = await make('cspace-morph', { preset: 'workbench' });
    el.state = { centres: { block: [0.75, 0.35] } };
    const before = el.readout;
    const button = el.querySelector('.cs-refine-pocket');
    const shown = !button.hidden;
    el.flushSentences?.();
    const asked = el.querySelector('.cs-readout').textContent;
    button.click();
    const frames = { n: 0 };
    const count = () => { frames.n += 1; if (el.readout.certify.pending) requestAnimationFrame(count); };
    requestAnimationFrame(count);
    const r = await settled(el);
    return { before: { free: before.freeComponents, pockets: before.pockets }, shown, asked, after: r.pockets, depth: r.certify.depth,
      cells: r.certify.refinedCells, frames: frames.n, hidden: button.hidden, text: el.querySelector('.cs-readout').textContent,
      view: el.querySelector('.cs-cells').value };
  });
  eq(seen.before.free, 2, 'the 1° raster: two free components');
  eq(seen.before.pockets.map((p) => [p.cells, p.at, p.verdict]), [[2, [4, -2], null]], 'the pocket: two cells at (4°, −2°)');
  assert(seen.shown, 'the Refine the pocket button shows');
  assert(/Pocket: 2\u00a0free cells at \(4°, −2°\)/.test(seen.asked), `the pocket in words: ${seen.asked.slice(0, 300)}`);
  eq([seen.depth, seen.cells, seen.view], [3, [2880, 2880], 'on:3'], 'refined three levels: 0.125° cells');
  eq(seen.after[0].verdict, 'joined', 'the pocket is joined');
  assert(seen.after[0].joinedCells > 0, 'fine cells of the pocket are in the main certified-free piece');
  assert(seen.frames > 3, `the work was spread over frames, not one long task (${seen.frames} frames)`);
  assert(seen.hidden, 'the button goes once the pocket is decided');
  assert(seen.text.includes('the pocket is joined to the rest, proved'), 'the proof in words');
  eq(problems, [], 'page errors');
  await page.close();
});

test('the needle: the sampled path collides between cell centres by the exact test, the certified path does not', async ({ browser, url }) => {
  const { page, problems } = await certifyPage(browser, url);
  const seen = await page.evaluate(async () => {
    const el = await make('cspace-morph', { preset: 'needle', certify: 'on' });
    const r = await settled(el);
    const scene = JSON.stringify(el.state.scene);
    const exact = (q) => Array.from(el.wasm.contactsAt(scene, new Float64Array(q)));
    const hit = r.sampledPathCollision;
    // The certified path, checked densely between its cell centres (64 points a move).
    let bad = null;
    const p = r.certifiedPath;
    for (let k = 0; k + 1 < p.length && !bad; k++) {
      for (let s = 0; s <= 64; s++) {
        const d = (a, b) => ((((b - a) % 360) + 540) % 360) - 180;
        const q = [p[k][0] + (s / 64) * d(p[k][0], p[k + 1][0]), p[k][1] + (s / 64) * d(p[k][1], p[k + 1][1])];
        if (exact(q).length) { bad = q; break; }
      }
    }
    return { hit, contacts: hit && exact(hit.q), moves: r.path?.moves, proved: r.certify.certifiedPathMoves, status: r.certify.status,
      path: r.certify.path, bad, text: el.querySelector('.cs-readout').textContent, keys: el.legend?.map?.((k) => k.text) ?? [] };
  });
  assert(seen.hit, 'the sampled path collides somewhere');
  eq([seen.hit.link, seen.hit.obstacle], [2, 'needle'], 'link 2 meets the needle');
  eq(seen.contacts, [1, 0], 'the exact test agrees: link 2 (index 1) meets obstacle 0 there');
  assert(seen.proved > seen.moves, `the certified path goes round (${seen.proved} moves against ${seen.moves})`);
  eq(seen.bad, null, 'no point of the certified path collides');
  eq([seen.status, seen.path], ['proved', true], 'a path exists, proved');
  assert(seen.text.includes('The sampled path is not safe'), 'the readout says the sampled path is wrong');
  eq(problems, [], 'page errors');
  await page.close();
});

test('certify and refine: attributes, properties, the Cells control, keys, a permalink and refusals', async ({ browser, url }) => {
  const { page, problems } = await certifyPage(browser, url);
  const seen = await page.evaluate(async () => {
    const el = await make('cspace-morph', { preset: 'lab', resolution: '2', certify: 'on', refine: '1' });
    const r = await settled(el);
    const props = [el.certify, el.refine];
    const state = el.state;
    el.setAttribute('refine', '9');
    const refused = el.querySelector('.cs-error span')?.textContent ?? '';
    const kept = el.readout.certify.depth;
    el.removeAttribute('refine');
    el.removeAttribute('certify');
    const off = [el.readout.certify.on, el.certify, el.refine];
    const pick = el.querySelector('.cs-cells');
    pick.focus();
    pick.value = 'on:0';
    pick.dispatchEvent(new Event('change', { bubbles: true }));
    const r0 = await settled(el);
    return { r: r.certify, sampled: r.freeComponents, props, state: [state.certify, state.refine], refused, kept, off, r0: r0.certify };
  });
  // The lab at 2°: 2 sampled components, 3 certified-free ones (the price of a proof); refined once they are 2 again.
  eq([seen.sampled, seen.r.depth], [2, 1]);
  eq([seen.r.refinedFreeComponents, seen.r.refinedPossiblyFreeComponents, seen.r.separateAtLeast], [2, 2, 2], 'refined once: two pieces, proved');
  eq(seen.props, ['on', 1], 'the properties reflect');
  eq(seen.state, ['on', 1], 'a permalink carries them');
  assert(/refine "?9"? is not accepted; give a whole depth from 0 to 4/.test(seen.refused), `refused in words: ${seen.refused}`);
  eq(seen.kept, 1, 'the last valid depth stays');
  eq(seen.off, [false, 'off', 0], 'removed, both go back to their defaults');
  eq([seen.r0.on, seen.r0.depth, seen.r0.certifiedFree, seen.r0.certifiedFreeComponents], [true, 0, 20110, 3], 'certified at 2°: the pinned numbers');
  eq(problems, [], 'page errors');
  await page.close();
});
