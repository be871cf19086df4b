// End-to-end tests of <minkowski-studio> on the chapter page, its numbers held to the native `cspace` command.
import { assert, close, cspace, eq, openPage, readout, shots } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const S = '#studio';
const F7 = '#studio-f7';

/** Points equal to 1e-12, in the same cyclic order (a polygon may start anywhere). */
function samePolygon(a, b, msg) {
  eq(a.length, b.length, `${msg}: vertex count`);
  const n = a.length;
  const ok = [...Array(n).keys()].some((s) => a.every((p, k) => Math.abs(p[0] - b[(k + s) % n][0]) <= 1e-12 && Math.abs(p[1] - b[(k + s) % n][1]) <= 1e-12));
  assert(ok, `${msg}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`);
}

function closePoints(a, b, tol, msg) {
  eq(a.length, b.length, `${msg}: length`);
  a.forEach((p, k) => {
    close(p[0], b[k][0], tol, `${msg}[${k}].x`);
    close(p[1], b[k][1], tol, `${msg}[${k}].y`);
  });
}

/** Non-white pixels in a canvas (device pixels), to know something was painted. */
const inked = (page, sel) => page.$eval(sel, (c) => {
  const copy = document.createElement('canvas');
  copy.width = c.width;
  copy.height = c.height;
  const ctx = copy.getContext('2d', { willReadFrequently: true });
  ctx.drawImage(c, 0, 0);
  const d = ctx.getImageData(0, 0, c.width, c.height).data;
  let n = 0;
  for (let k = 0; k < d.length; k += 4) if (d[k] < 240 || d[k + 1] < 240 || d[k + 2] < 240) n++;
  return n / (c.width * c.height);
});

async function shotBoth(page, sel, name) {
  await page.locator(sel).scrollIntoViewIfNeeded();
  await page.locator(sel).screenshot({ path: `${shots}/${name}.png` });
}

async function clickMode(page, sel, mode) {
  await page.click(`${sel} .cs-studio-mode[data-mode="${mode}"]`);
  eq((await readout(page, sel)).mode, mode, `mode ${mode}`);
  eq(await page.$eval(`${sel} .cs-studio-mode[data-mode="${mode}"]`, (b) => b.getAttribute('aria-pressed')), 'true', `${mode} button pressed`);
}

test('studio: each mode renders, and star, stack and GJK numbers equal the native command', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  let r = await readout(page, S);
  const native0 = cspace('star', '--preset', 'star', '--theta-deg', '0');
  eq([r.mode, r.vertexCount, r.steps, r.step, r.bruteForceAgrees], ['star', 5, 7, 7, true], 'star preset at 0°');
  eq(r.vertexCount, native0.vertex_count, 'vertex count vs native');
  close(r.area, 1.42, 1e-12, 'area');
  eq(r.area, native0.area, 'area vs native');
  samePolygon(r.vertices, native0.vertices, 'QO(0°) vs native');
  closePoints(r.emitted, native0.emitted, 0, 'emitted points vs native');
  eq(r.merged.map((e) => Math.round(e.angleDeg * 1e9) / 1e9), [0, 0, 90, 90, 180, 225, 270], 'merged angles');
  eq(r.merged.map((e) => e.angleDeg), native0.merged_deg, 'merged angles vs native');
  eq(r.scan.map((s) => s.label), native0.steps.map((s) => s.contact), 'contact tags vs native');
  eq(r.scan.map((s) => s.label), ['E3R, o1', 'E1W, r1', 'E1R, o2', 'E2W, r2', 'E3W, r2', 'E2R, o4', 'E4W, r3'], 'contact tags');
  assert((await inked(page, `${S} .cs-studio-plane`)) > 0.05 && (await inked(page, `${S} .cs-studio-aux`)) > 0.01, 'star: both canvases painted');
  eq(await page.$$eval(`${S} .cs-studio-merged li`, (l) => l.length), 7, 'merged list items');
  await shotBoth(page, S, 'studio-star-0');
  // The heading slider turns the robot: 7 vertices at 30°.
  await page.locator(`${S} .cs-theta`).fill('30');
  r = await readout(page, S);
  const native30 = cspace('star', '--preset', 'star', '--theta-deg', '30');
  eq([r.theta, r.vertexCount, r.bruteForceAgrees], [30, 7, true], 'star at 30°');
  samePolygon(r.vertices, native30.vertices, 'QO(30°) vs native');
  eq(r.area, native30.area, 'area at 30° vs native');
  await page.click(`${S} .cs-brute`);
  r = await readout(page, S);
  eq([r.showBruteForce, r.bruteForceAgrees, r.bruteForceVertexCount], [true, true, 7], 'brute-force overlay');
  close(r.bruteForceArea, r.area, 1e-12, 'brute-force area');
  assert((await page.$eval(`${S} .cs-readout`, (e) => e.textContent)).includes('agrees'), 'the readout says they agree');
  await shotBoth(page, S, 'studio-star-30-brute');
  // Stack mode: 24 slices; the current heading's slice highlighted.
  await clickMode(page, S, 'stack');
  r = await readout(page, S);
  eq([r.slices, r.sliceIndex, r.onSlice], [24, 14, true], 'stack at 30°');
  assert((await inked(page, `${S} .cs-studio-aux`)) > 0.05, 'stack painted');
  assert((await page.$eval(`${S} .cs-note`, (e) => e.textContent)).includes('untested'), 'the stack note says the gaps are untested');
  await shotBoth(page, S, 'studio-stack');
  // Rotate the stack by dragging it.
  await page.$eval(`${S} .cs-studio-aux`, (c) => c.scrollIntoView({ block: 'center' }));
  const aux = await page.locator(`${S} .cs-studio-aux`).boundingBox();
  await page.mouse.move(aux.x + aux.width / 2, aux.y + aux.height / 2);
  await page.mouse.down();
  await page.mouse.move(aux.x + aux.width / 2 + 60, aux.y + aux.height / 2 + 20, { steps: 6 });
  await page.mouse.up();
  const rot = await readout(page, S);
  close(rot.yaw, r.yaw + 30, 1e-9, 'yaw after a 60 px drag');
  close(rot.elevation, r.elevation + 8, 1e-9, 'elevation after a 20 px drag');
  await shotBoth(page, S, 'studio-stack-rotated');
  // GJK mode: distance, iterations and witnesses vs the native command.
  await clickMode(page, S, 'gjk');
  r = await readout(page, S);
  const g = cspace('gjk', '--preset', 'star', '--pose', `${r.pose[0]},${r.pose[1]},${r.theta}`);
  eq([r.gjk.distance, r.gjk.iterations, r.gjk.intersecting], [g.distance, g.iterations, g.intersecting], 'GJK vs native');
  eq([r.gjk.witnessA, r.gjk.witnessB], [g.witness_a, g.witness_b], 'witnesses vs native');
  eq([r.gjk.shown, r.gjk.last], [r.gjk.iterations, true], 'GJK shows the answer first');
  assert((await inked(page, `${S} .cs-studio-aux`)) > 0.02, 'Z painted');
  await shotBoth(page, S, 'studio-gjk');
  eq(problems, [], 'console problems');
  await page.close();
});

test('studio: stepping changes the readout, from buttons, the slider, play and the keyboard', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  let r = await readout(page, S);
  eq(r.step, 7, 'starts complete');
  await page.click(`${S} .cs-prev`);
  r = await readout(page, S);
  eq([r.step, r.current.label, r.current.kind], [6, 'E2R, o4', 'A'], 'one step back');
  await page.locator(`${S} .cs-step`).fill('0');
  r = await readout(page, S);
  eq([r.step, r.current], [0, null], 'slider to the start');
  // Keyboard: Next is a real button; Enter on it steps.
  await page.focus(`${S} .cs-next`);
  await page.keyboard.press('Enter');
  r = await readout(page, S);
  eq([r.step, r.current.label, r.current.from, r.current.to], [1, 'E3R, o1', [2, 0.8], [2, 1]], 'first step');
  await page.keyboard.press('Enter');
  r = await readout(page, S);
  eq([r.step, r.current.kind, r.current.label], [2, 'B', 'E1W, r1'], 'second step');
  assert((await page.$eval(`${S} .cs-readout`, (e) => e.textContent)).includes('Type B (E1W, r1)'), 'readout in words');
  eq(await page.$eval(`${S} .cs-studio-merged li[aria-current="step"]`, (e) => e.textContent.startsWith('n1W')), true, 'current list item');
  await shotBoth(page, S, 'studio-star-step2');
  // Play runs to the end.
  await page.click(`${S} .cs-play`);
  await page.waitForFunction((s) => document.querySelector(s).readout.step === 7, S, { timeout: 10000 });
  eq(await page.$eval(`${S} .cs-play`, (b) => b.getAttribute('aria-pressed')), 'false', 'play stops at the end');
  // GJK iterations step one at a time.
  await page.click(`${S} .cs-studio-mode[data-mode="gjk"]`);
  r = await readout(page, S);
  const n = r.gjk.iterations;
  assert(n >= 2, `the default pose takes ${n} iterations`);
  await page.click(`${S} .cs-prev`);
  r = await readout(page, S);
  eq([r.gjk.shown, r.gjk.last], [n - 1, false], 'one GJK iteration back');
  assert(r.gjk.simplex.length >= 1, 'simplex shown');
  await shotBoth(page, S, 'studio-gjk-iteration');
  // Stack: Next moves the heading to the next slice.
  await page.click(`${S} .cs-studio-mode[data-mode="stack"]`);
  const t0 = (await readout(page, S)).theta;
  await page.click(`${S} .cs-next`);
  r = await readout(page, S);
  eq([r.theta, r.onSlice], [t0 + 15, true], 'next slice');
  // Keyboard on the stack view rotates it.
  await page.focus(`${S} .cs-studio-aux`);
  await page.keyboard.press('ArrowRight');
  close((await readout(page, S)).yaw, r.yaw + 5, 1e-9, 'arrow key rotates the stack');
  await page.click(`${S} .cs-studio-mode[data-mode="star"]`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('studio: dragging vertices and the robot with the mouse updates everything, to the native numbers', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  let box;
  const frame = async () => {
    await page.$eval(`${S} .cs-studio-plane`, (c) => c.scrollIntoView({ block: 'center' }));
    box = await page.locator(`${S} .cs-studio-plane`).boundingBox();
  };
  const drag = async (from, to, steps = 8) => {
    await frame();
    const [ax, ay] = await page.$eval(S, (e, p) => e.worldToScreen(p[0], p[1]), from);
    const [bx, by] = await page.$eval(S, (e, p) => e.worldToScreen(p[0], p[1]), to);
    await page.mouse.move(box.x + ax, box.y + ay);
    await page.mouse.down();
    const seen = [];
    for (let k = 1; k <= steps; k++) {
      await page.mouse.move(box.x + ax + ((bx - ax) * k) / steps, box.y + ay + ((by - ay) * k) / steps);
      seen.push(await readout(page, S));
    }
    await page.mouse.up();
    return seen;
  };
  const before = await readout(page, S);
  // Drag the obstacle's o2 = (2, 2) out to (2.3, 2.25).
  const seen = await drag([2, 2], [2.3, 2.25]);
  const after = await readout(page, S);
  assert(new Set(seen.map((r) => r.area)).size >= 4, `the area changed during the drag: ${seen.map((r) => r.area)} ${JSON.stringify(seen.at(-1).obstacle)}`);
  close(after.obstacle[1][0], 2.3, 0.01, 'o2.x');
  close(after.obstacle[1][1], 2.25, 0.01, 'o2.y');
  assert(after.area > before.area, 'QO grew');
  const native = cspace('star', '--robot', JSON.stringify(after.robot), '--obstacle', JSON.stringify(after.obstacle), '--theta-deg', String(after.theta));
  samePolygon(after.vertices, native.vertices, 'QO after the drag vs native');
  eq([after.vertexCount, after.area, after.bruteForceAgrees], [native.vertex_count, native.area, native.brute_force_agrees], 'after the drag vs native');
  const nc = cspace('contacts', '--robot', JSON.stringify(after.robot), '--obstacle', JSON.stringify(after.obstacle), '--pose', `${after.pose[0]},${after.pose[1]},${after.theta}`);
  eq(after.contacts.map((c) => [c.kind, c.robot, c.obstacle, c.label, c.value]), nc.contacts.map((c) => [c.kind, c.robot, c.obstacle, c.label, c.value]), 'contacts vs native');
  await shotBoth(page, S, 'studio-after-vertex-drag');
  // A drag that would make the obstacle non-convex is refused with its reason; the obstacle stays convex.
  const errors = [];
  await page.$eval(S, (e) => e.addEventListener('error', (ev) => (window.__studioErrors ??= []).push(ev.detail.message)));
  await drag([2, 1], [1.3, 1.6], 10);
  const refused = await readout(page, S);
  const msgs = await page.evaluate(() => window.__studioErrors || []);
  errors.push(...msgs);
  assert(errors.length > 0 && errors.every((m) => m.includes('refused')), `refusal events: ${JSON.stringify(errors)}`);
  const [hidden, text] = await page.$eval(`${S} .cs-error`, (e) => [e.hidden, e.textContent]);
  assert(!hidden && text.includes('refused') && text.includes('not be convex') && text.includes('o1'), `the error box says why: ${text}`);
  assert(Math.hypot(refused.obstacle[0][0] - 1.3, refused.obstacle[0][1] - 1.6) > 0.1, 'o1 did not follow into the non-convex place');
  const n2 = cspace('star', '--robot', JSON.stringify(refused.robot), '--obstacle', JSON.stringify(refused.obstacle), '--theta-deg', String(refused.theta));
  eq([refused.vertexCount, refused.area], [n2.vertex_count, n2.area], 'the kept obstacle is valid and the core agrees');
  await shotBoth(page, S, 'studio-refused');
  // Drag the robot's body in GJK mode: the pose moves, GJK follows the native command.
  await page.click(`${S} .cs-studio-mode[data-mode="gjk"]`);
  const r0 = await readout(page, S);
  const inside = [r0.pose[0] + 0.05, r0.pose[1] + 0.05];
  await drag(inside, [inside[0] - 0.2, inside[1] - 0.5]);
  const r1 = await readout(page, S);
  close(r1.pose[0], r0.pose[0] - 0.2, 0.01, 'pose.x');
  close(r1.pose[1], r0.pose[1] - 0.5, 0.01, 'pose.y');
  const g = cspace('gjk', '--robot', JSON.stringify(r1.robot), '--obstacle', JSON.stringify(r1.obstacle), '--pose', `${r1.pose[0]},${r1.pose[1]},${r1.theta}`);
  eq([r1.gjk.distance, r1.gjk.iterations, r1.gjk.witnessA, r1.gjk.witnessB], [g.distance, g.iterations, g.witness_a, g.witness_b], 'GJK after the robot drag vs native');
  // A valid edit clears the refusal.
  await frame();
  const [vx, vy] = await page.$eval(S, (e) => e.vertexToScreen('robot', 1));
  await page.mouse.move(box.x + vx, box.y + vy);
  await page.mouse.down();
  await page.mouse.move(box.x + vx + 12, box.y + vy - 4, { steps: 3 });
  await page.mouse.up();
  eq(await page.$eval(`${S} .cs-error`, (e) => e.hidden), true, 'the error box clears on an accepted edit');
  await shotBoth(page, S, 'studio-gjk-after-drag');
  eq(problems, [], 'console problems');
  await page.close();
});

test('studio: every handle moves from the keyboard (picker + arrow keys); bad attributes are refused with a reason', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const r0 = await readout(page, S);
  await page.selectOption(`${S} .cs-pick`, { label: 'obstacle vertex o3' });
  await page.focus(`${S} .cs-studio-plane`);
  for (let k = 0; k < 3; k++) await page.keyboard.press('Shift+ArrowLeft');
  let r = await readout(page, S);
  close(r.obstacle[2][0], r0.obstacle[2][0] - 0.3, 1e-9, 'o3 moved left by 0.3');
  eq(r.obstacle[2][1], r0.obstacle[2][1], 'o3.y kept');
  await page.keyboard.press('n');
  eq((await readout(page, S)).pick, r.pick + 1, 'N picks the next handle');
  await page.selectOption(`${S} .cs-pick`, { index: 0 });
  await page.focus(`${S} .cs-studio-plane`);
  await page.keyboard.press('ArrowUp');
  r = await readout(page, S);
  close(r.pose[1], r0.pose[1] + 0.02, 1e-9, 'the pose moves up');
  // Pull r2 of the triangle across r1 → r3 from the keyboard: refused as clockwise.
  await page.selectOption(`${S} .cs-pick`, { label: 'robot vertex r2' });
  await page.focus(`${S} .cs-studio-plane`);
  for (let k = 0; k < 4; k++) await page.keyboard.press('Shift+ArrowLeft');
  r = await readout(page, S);
  const text = await page.$eval(`${S} .cs-error`, (e) => e.textContent);
  assert(text.includes('refused') && text.includes('robot'), `keyboard refusal: ${text}`);
  assert(r.robot.length === 3 && r.robot[1][0] > 0, `r2 stayed on the valid side: ${JSON.stringify(r.robot)}`);
  // Bad attributes: a clear message, the previous state kept.
  const cases = [
    ['robot', '[[0,0],[0,0.2],[0.2,0]]', 'clockwise'],
    ['obstacle', '[[0,0],[1,0]', 'not valid JSON'],
    ['obstacle', '[[0,0],[2,0],[1,0.2],[2,2],[0,2]]', 'not convex'],
    ['mode', 'cube', 'use star, stack or gjk'],
    ['theta', 'north', 'degrees'],
    ['at', 'qa', 'contacts_f7'],
    ['preset', 'nope', 'use star or contacts_f7'],
  ];
  const keep = await readout(page, S);
  for (const [attr, value, words] of cases) {
    const msg = await page.$eval(S, (e, [a, v]) => new Promise((resolve) => {
      e.addEventListener('error', (ev) => resolve(ev.detail.message), { once: true });
      e.setAttribute(a, v);
      setTimeout(() => resolve(null), 2000);
    }), [attr, value]);
    assert(msg && msg.includes(words), `${attr}=${value}: message ${JSON.stringify(msg)} should mention "${words}"`);
    const now = await readout(page, S);
    eq([now.robot, now.obstacle, now.mode, now.theta], [keep.robot, keep.obstacle, keep.mode, keep.theta], `${attr}: previous state kept`);
  }
  // Properties reflect and configure.
  await page.$eval(S, (e) => { e.removeAttribute('preset'); e.robot = [[0, 0], [0.3, 0], [0.3, 0.3], [0, 0.3]]; e.theta = 45; });
  r = await readout(page, S);
  eq([r.robot.length, r.theta, await page.$eval(S, (e) => e.theta)], [4, 45, 45], 'robot and theta properties');
  const native = cspace('star', '--robot', JSON.stringify(r.robot), '--obstacle', JSON.stringify(r.obstacle), '--theta-deg', '45');
  eq([r.vertexCount, r.area], [native.vertex_count, native.area], 'a square robot at 45° vs native');
  const unexpected = problems.filter((p) => !p.includes('error'));
  eq(unexpected, [], 'no console problems beyond the reported ones');
  await page.close();
});

test('studio: the F.7 preset reproduces the chapter\'s seven rows at qa and qb, live, to the native command', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  let r = await readout(page, F7);
  const qa = cspace('contacts', '--preset', 'contacts_f7', '--at', 'qa');
  eq([r.preset, r.at, r.mode, r.contacts.length, r.collision], ['contacts_f7', 'qa', 'gjk', 7, true], 'F.7 at qa');
  eq(r.contacts.map((c) => [c.kind, c.robot, c.obstacle, c.label, c.value]), qa.contacts.map((c) => [c.kind, c.robot, c.obstacle, c.label, c.value]), 'qa table vs native');
  const want = { qa: [-0.658, -0.565, -1.236, -0.8, -1.2, -0.7, -0.4], qb: [-0.575, -0.233, -1.715, -0.8, -1.7, -0.7, 0.1] };
  r.contacts.forEach((c, k) => close(c.value, want.qa[k], 5e-4, `qa ${c.label}`));
  eq(r.gjk.intersecting, true, 'GJK agrees at qa');
  const rows = await page.$$eval(`${F7} .cs-studio-contacts tbody tr`, (trs) => trs.map((tr) => [...tr.children].map((c) => c.textContent)));
  eq(rows.map((row) => row[0]), ['E1R, o4', 'E2R, o1', 'E3R, o2', 'E1W, r3', 'E2W, r1', 'E3W, r1', 'E4W, r2'], 'table rows');
  eq(rows.map((row) => row[2]), ['−0.658', '−0.565', '−1.236', '−0.800', '−1.200', '−0.700', '−0.400'], 'table values at qa');
  await shotBoth(page, F7, 'studio-f7-qa');
  await page.click(`${F7} .cs-qb`);
  r = await readout(page, F7);
  const qb = cspace('contacts', '--preset', 'contacts_f7', '--at', 'qb');
  eq(r.contacts.map((c) => c.value), qb.contacts.map((c) => c.value), 'qb table vs native');
  r.contacts.forEach((c, k) => close(c.value, want.qb[k], 5e-4, `qb ${c.label}`));
  eq([r.at, r.collision, r.separating], ['qb', false, 'E4W, r2'], 'qb: separated by E4W, r2');
  const g = cspace('gjk', '--preset', 'contacts_f7', '--pose', '0.3,0.3,0');
  eq([r.gjk.distance, r.gjk.intersecting, r.gjk.iterations], [g.distance, false, g.iterations], 'GJK at qb vs native');
  close(r.gjk.distance, 0.1, 1e-12, 'separation 0.1');
  const sepRow = await page.$eval(`${F7} .cs-studio-contacts tr.cs-separating`, (tr) => tr.textContent);
  assert(sepRow.includes('E4W, r2') && sepRow.includes('+0.100') && sepRow.includes('separating'), `separating row: ${sepRow}`);
  eq(await page.$eval(`${F7} .cs-qb`, (b) => b.getAttribute('aria-pressed')), 'true', 'qb pressed');
  await shotBoth(page, F7, 'studio-f7-qb');
  await page.click(`${F7} .cs-studio-mode[data-mode="star"]`);
  await shotBoth(page, F7, 'studio-f7-qb-star');
  eq(problems, [], 'console problems');
  await page.close();
});

test('studio: removing a studio frees it; a new one mounts', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const ok = await page.evaluate(async () => {
    const host = document.querySelector('main');
    for (let k = 0; k < 12; k++) {
      const el = document.createElement('minkowski-studio');
      el.setAttribute('preset', k % 2 ? 'contacts_f7' : 'star');
      el.setAttribute('mode', ['star', 'stack', 'gjk'][k % 3]);
      host.append(el);
      await el.ready;
      if (!el.readout || el.readout.mode !== ['star', 'stack', 'gjk'][k % 3]) return false;
      el.remove();
      if (el._handle !== null) return false;
    }
    return true;
  });
  assert(ok, 'handles freed on removal');
  eq(problems, [], 'console problems');
  await page.close();
});
