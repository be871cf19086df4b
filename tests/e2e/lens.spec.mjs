// End-to-end tests of <jacobian-lens> and its prediction exercise on the chapter page, cross-checked against the
// native `cspace jacobian` command.
import { assert, close, cspace, eq, openPage, readout, shots } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });
const sel = '#lens';

/** The native command at the widget's configuration (degrees as the readout prints them). */
const native = (r, extra = []) => cspace('jacobian', '--lengths', r.lengths.join(','), '--q-deg', r.q.join(','), ...extra);

/** Drags with the real mouse from a to b (canvas CSS px) in n steps, calling `each(k)` after every move. */
async function drag(page, canvasSel, a, b, n, each = async () => {}) {
  const box = await page.locator(canvasSel).boundingBox();
  await page.mouse.move(box.x + a[0], box.y + a[1]);
  await page.mouse.down();
  for (let k = 1; k <= n; k++) {
    await page.mouse.move(box.x + a[0] + ((b[0] - a[0]) * k) / n, box.y + a[1] + ((b[1] - a[1]) * k) / n);
    await each(k);
  }
  await page.mouse.up();
}

const text = (page, s) => page.$eval(s, (e) => e.textContent);

test('the Lens opens at Choset\'s example and every number equals the native command', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator(sel).scrollIntoViewIfNeeded();
  const r = await readout(page, sel);
  eq([r.q, r.lengths, r.qdot, r.transpose], [[45, 90], [1, 1], [1, 0], false], 'initial state');
  close(r.j[0][0], -Math.SQRT2, 1e-12, 'J11');
  close(r.j[0][1], -Math.SQRT1_2, 1e-12, 'J12');
  close(r.j[1][0], 0, 1e-12, 'J21');
  close(r.j[1][1], -Math.SQRT1_2, 1e-12, 'J22');
  close(r.det, 1, 1e-12, 'det J');
  close(r.tipVelocity[0], -1.4142135623730951, 1e-12, 'J·(1,0) x');
  close(r.tipVelocity[1], 0, 1e-12, 'J·(1,0) y');
  const n = native(r);
  eq([r.j, r.det, [r.sigma1, r.sigma2], r.ratio, r.manipulability, r.singular, r.tipVelocity, r.torques],
    [n.j, n.det, n.sigma, n.ratio, n.manipulability, n.singular, n.tip_velocity, n.torques], 'wasm vs native');
  close(r.l1l2SinTheta2, n.l1_l2_sin_theta2, 1e-15, 'L1 L2 sin θ2');
  const t = await text(page, `${sel} .cs-readout`);
  for (const want of ['det J = 1.0000, and L1 L2 sin θ2 = 1.0000', 'σ1 = 1.618, σ2 = 0.618, σ1/σ2 = 2.6',
    'J q̇ = (−1.414, 0.000) m/s', 'Not singular']) assert(t.includes(want), `readout text has "${want}": ${t}`);
  eq(await page.$$eval(`${sel} .cs-lens-matrix td`, (tds) => tds.map((td) => td.textContent)),
    ['−1.4142', '−0.7071', '0.0000', '−0.7071'], 'J in the DOM');
  eq(await page.$eval(`${sel} .cs-say`, (e) => e.getAttribute('aria-live')), 'polite', 'the widget has one polite live region');
  await page.locator(sel).screenshot({ path: `${shots}/lens.png` });
  eq(problems, [], 'console problems');
  await page.close();
});

test('dragging the tip toward full extension drives σ2 to 0 and turns on the singular readout', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  // The drag ends beyond the reach: with the canvas in the middle of the viewport every point of it is on screen
  // (a move outside the viewport reaches no element, and the drag would stop short).
  await page.$eval(`${sel} .cs-ws`, (c) => c.scrollIntoView({ block: 'center' }));
  const r0 = await readout(page, sel);
  const [tx, ty] = r0.tip;
  const d = Math.hypot(tx, ty);
  const a = await page.$eval(sel, (e, [x, y]) => e.worldToScreen(x, y), [tx, ty]);
  const b = await page.$eval(sel, (e, [x, y]) => e.worldToScreen(x, y), [(tx / d) * 2.3, (ty / d) * 2.3]);
  const sigmas = [r0.sigma2];
  const singular = [r0.singular];
  await drag(page, `${sel} .cs-ws`, a, b, 12, async (k) => {
    const r = await readout(page, sel);
    sigmas.push(r.sigma2);
    singular.push(r.singular);
    // A viewport shot: an element shot would scroll the page under the pointer mid-drag.
    if (k === 6) await page.screenshot({ path: `${shots}/lens-dragging.png` });
  });
  console.log(`    σ2 along the drag: ${sigmas.map((s) => s.toFixed(3)).join(' → ')}`);
  for (let k = 1; k < sigmas.length; k++) assert(sigmas[k] <= sigmas[k - 1] + 1e-12, `σ2 decreases: ${sigmas}`);
  assert(new Set(sigmas.map((s) => s.toFixed(4))).size >= 6, `σ2 changed during the drag: ${sigmas}`);
  assert(!singular[0] && !singular[4], 'not singular while bent');
  const r = await readout(page, sel);
  eq([r.sigma2, r.singular, r.singularKind, r.q[1], r.ratio], [0, true, 'straight', 0, null], 'fully stretched');
  const status = await text(page, `${sel} .cs-lens-status`);
  eq(status, 'Singular: the arm is straight, motion along the arm is impossible.', 'status sentence');
  const n = native(r);
  for (let i = 0; i < 2; i++) for (let k = 0; k < 2; k++) close(r.j[i][k], n.j[i][k], 1e-9, `J${i}${k} vs native`);
  close(n.sigma[1], 0, 1e-9, 'native σ2');
  eq(n.singular, true, 'native agrees it is singular');
  await page.locator(sel).screenshot({ path: `${shots}/lens-straight.png` });
  eq(problems, [], 'console problems');
  await page.close();
});

test('the Jᵀ toggle shows torques and the force ellipse; dragging the force turns it; torques equal the native command', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator(sel).scrollIntoViewIfNeeded();
  const btn = `${sel} .cs-lens-transpose`;
  eq(await page.$eval(btn, (e) => e.getAttribute('aria-pressed')), 'false', 'off at first');
  await page.click(btn);
  eq(await page.$eval(btn, (e) => e.getAttribute('aria-pressed')), 'true', 'aria-pressed');
  eq(await page.$eval(sel, (e) => e.hasAttribute('transpose')), true, 'the attribute reflects');
  let r = await readout(page, sel);
  eq(r.transpose, true, 'readout.transpose');
  let n = native(r, ['--force', '1,0']);
  eq(r.torques, n.torques, 'τ = Jᵀ(1, 0) vs native');
  let t = await text(page, `${sel} .cs-readout`);
  assert(t.includes('τ = Jᵀf = (−1.414, −0.707) N·m'), `torques in words: ${t}`);
  close(r.forceEllipse.long, 1 / r.sigma2, 1e-12, 'force ellipse long axis 1/σ2');
  close(Math.abs(Math.cos((r.forceEllipse.angleDeg - r.ellipseAngleDeg) * Math.PI / 180)), 0, 1e-9, 'force long axis ⟂ velocity long axis');
  // Drag the force head to point straight up.
  const head = await page.$eval(sel, (e) => e.forceHeadScreen());
  const tip = await page.$eval(sel, (e, [x, y]) => e.worldToScreen(x, y), r.tip);
  await drag(page, `${sel} .cs-ws`, head, [tip[0], tip[1] - 90], 8);
  r = await readout(page, sel);
  close(r.forceAngleDeg, 90, 0.5, 'force direction after the drag');
  eq(r.q, [45, 90], 'dragging the force does not move the arm');
  n = native(r, ['--force', r.force.join(',')]);
  eq(r.torques, n.torques, 'torques vs native after the drag');
  close(r.power[0], r.power[1], 1e-12, 'τ·q̇ = f·(J q̇)');
  t = await text(page, `${sel} .cs-readout`);
  assert(t.includes(`τ = Jᵀf = (${r.torques.map((x) => x.toFixed(3).replace('-', '−')).join(', ')}) N·m`), `torques after drag: ${t}`);
  await page.locator(sel).screenshot({ path: `${shots}/lens-transpose.png` });
  // Near a singularity: the arm at θ2 = 10°, force along the arm costs little torque.
  await page.$eval(sel, (e) => e.setAttribute('theta2', '10'));
  await page.locator(sel).screenshot({ path: `${shots}/lens-transpose-10deg.png` });
  await page.click(btn);
  eq([await page.$eval(btn, (e) => e.getAttribute('aria-pressed')), (await readout(page, sel)).transpose], ['false', false], 'toggled off');
  eq(problems, [], 'console problems');
  await page.close();
});

test('the torus chart, the arrow keys, the joint drags and the elbow button set q', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.locator(sel).scrollIntoViewIfNeeded();
  const chart = `${sel} .cs-chart`;
  // The canvas's place is read at every click: an element screenshot may scroll the page.
  const click = async (d1, d2) => {
    const box = await page.locator(chart).boundingBox();
    const [x, y] = await page.$eval(sel, (e, [a, b]) => e.chartToScreen(a, b), [d1, d2]);
    await page.mouse.click(box.x + x, box.y + y);
  };
  await click(-60, 0.4);
  let r = await readout(page, sel);
  eq([r.q, r.singular, r.singularKind], [[-60, 0], true, 'straight'], 'chart click on θ2 = 0');
  for (let k = 0; k < 3; k++) await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Shift+ArrowRight');
  r = await readout(page, sel);
  eq([r.q, r.singular], [[-50, 3], false], 'chart keys: 3 × 1° up, 10° right');
  await page.locator(sel).screenshot({ path: `${shots}/lens-chart-3deg.png` });
  await click(30, -179); // within 1.5° of the line: the chart snaps onto it
  r = await readout(page, sel);
  eq([r.q, r.singular, r.singularKind], [[30, -180], true, 'folded'], 'chart click on the folded line');
  assert((await text(page, `${sel} .cs-lens-status`)).includes('the arm is folded, motion along the arm is impossible'), 'folded status');
  await page.locator(sel).screenshot({ path: `${shots}/lens-folded.png` });
  await page.focus(`${sel} .cs-ws`);
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('ArrowLeft');
  r = await readout(page, sel);
  eq([r.q, r.singular], [[29, 179], false], 'workspace keys wrap θ2 through ±180°');
  // Drag the chart marker.
  const [cx, cy] = await page.$eval(sel, (e) => e.chartToScreen(...e.readout.q));
  const [ex, ey] = await page.$eval(sel, (e) => e.chartToScreen(-90, 45));
  await drag(page, chart, [cx, cy], [ex, ey], 6);
  eq((await readout(page, sel)).q, [-90, 45], 'chart drag');
  // Drag the elbow: θ1 follows it, θ2 stays.
  await page.$eval(sel, (e) => { e.setAttribute('theta1', '20'); e.setAttribute('theta2', '60'); });
  r = await readout(page, sel);
  const el = await page.$eval(sel, (e, [x, y]) => e.worldToScreen(x, y), r.elbow);
  const to = await page.$eval(sel, (e) => e.worldToScreen(0, 1));
  await drag(page, `${sel} .cs-ws`, el, to, 6);
  r = await readout(page, sel);
  close(r.q[0], 90, 0.6, 'θ1 after the elbow drag');
  eq(r.q[1], 60, 'θ2 kept by the elbow drag');
  // Flip the elbow: the tip stays, θ2 changes sign.
  const before = r.tip;
  await page.click(`${sel} .cs-elbow`);
  r = await readout(page, sel);
  close(r.tip[0], before[0], 1e-12, 'tip x kept');
  close(r.tip[1], before[1], 1e-12, 'tip y kept');
  eq([r.q[1], r.elbowUp], [-60, false], 'elbow down');
  const n = native(r);
  for (let i = 0; i < 2; i++) for (let k = 0; k < 2; k++) close(r.j[i][k], n.j[i][k], 1e-9, `J${i}${k} vs native after the flip`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('bad Lens attributes show a clear error and keep the previous state; good ones apply', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const keep = (r) => JSON.stringify([r.q, r.lengths, r.transpose, r.qdot, r.j]);
  const before = keep(await readout(page, sel));
  const cases = [
    ['theta1', 'north', 'angle in degrees'],
    ['theta2', '', 'angle in degrees'],
    ['lengths', '[1]', 'two positive link lengths'],
    ['lengths', '[1, -2]', 'two positive link lengths'],
    ['lengths', 'one metre', 'such as [1, 1]'],
    ['transpose', 'maybe', 'boolean attribute'],
    ['qdot', 'fast', 'joint speeds in rad/s'],
  ];
  for (const [attr, value, words] of cases) {
    const msg = await page.$eval(sel, (e, [a, v]) => new Promise((resolve) => {
      e.addEventListener('error', (ev) => resolve(ev.detail.message), { once: true });
      e.setAttribute(a, v);
      setTimeout(() => resolve(null), 2000);
    }), [attr, value]);
    assert(msg && msg.includes(words) && msg.includes(attr), `${attr}=${value}: message ${JSON.stringify(msg)} should name ${attr} and say "${words}"`);
    const shown = await page.$eval(`${sel} .cs-error`, (e) => [e.hidden, e.textContent]);
    assert(!shown[0] && shown[1] === msg, `${attr}: the error box shows the message`);
    eq(keep(await readout(page, sel)), before, `${attr}=${value}: previous state kept`);
  }
  await page.locator(sel).screenshot({ path: `${shots}/lens-error.png` });
  await page.$eval(sel, (e) => { e.setAttribute('lengths', '[1.5, 0.5]'); e.setAttribute('qdot', '[0.5, -1]'); e.setAttribute('theta2', '-30'); });
  eq(await page.$eval(`${sel} .cs-error`, (e) => e.hidden), true, 'a good value clears the error');
  const r = await readout(page, sel);
  eq([r.lengths, r.qdot, r.q], [[1.5, 0.5], [0.5, -1], [45, -30]], 'good attributes apply');
  const n = native(r, ['--qdot', '0.5,-1']);
  eq([r.j, r.det, [r.sigma1, r.sigma2], r.tipVelocity], [n.j, n.det, n.sigma, n.tip_velocity], 'wasm vs native, L = (1.5, 0.5)');
  const unexpected = problems.filter((p) => !p.includes('error'));
  eq(unexpected, [], 'no console problems beyond the reported ones');
  await page.close();
});

test('removing a Lens frees its handle; a new one mounts from its attributes', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const res = await page.evaluate(async () => {
    const host = document.querySelector('main');
    const out = [];
    for (let k = 0; k < 20; k++) {
      const el = document.createElement('jacobian-lens');
      el.setAttribute('theta1', String(k));
      el.setAttribute('theta2', '0');
      if (k % 2) el.setAttribute('transpose', '');
      host.append(el);
      await el.ready;
      out.push([el.readout.q[0], el.readout.singular, el.readout.transpose]);
      el.remove();
      if (el._handle !== null) return null;
    }
    return out;
  });
  assert(res, 'handles freed on removal');
  eq(res[3], [3, true, true], 'attributes applied at mount');
  eq(problems, [], 'console problems');
  await page.close();
});
