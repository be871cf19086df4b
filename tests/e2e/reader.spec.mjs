// What a student reading the page found (issue 18), each held end to end: the prose that drives the widgets, the
// predict-then-check exercises, and the defects at the layer where a reader meets them.
import { assert, close, cspace, eq, openPage, readout, shots } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });
const text = (page, s) => page.$eval(s, (e) => e.textContent);

test('every claim link on the page sets its widget to the readout its sentence states, and "back" undoes it', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const n = await page.$$eval('cspace-link', (ls) => ls.length);
  assert(n >= 8, `at least eight claim links (${n})`);
  for (let i = 0; i < n; i++) {
    const res = await page.evaluate(async (i) => {
      const l = document.querySelectorAll('cspace-link')[i];
      const w = document.getElementById(l.getAttribute('for'));
      const before = JSON.stringify(w.linkState());
      let detail = null;
      l.addEventListener('follow', (e) => (detail = e.detail), { once: true });
      await l.follow();
      const back = l.nextElementSibling;
      const hasBack = back?.classList.contains('cs-back');
      back?.click();
      return { text: l.textContent.replace(/\s+/g, ' ').trim(), holds: l.holds, wrong: detail?.wrong, hasBack, restored: JSON.stringify(w.linkState()) === before };
    }, i);
    assert(res.holds, `link "${res.text}" holds its claim: ${JSON.stringify(res.wrong)}`);
    assert(res.hasBack && res.restored, `link "${res.text}": a back chip that restores the widget (${JSON.stringify(res)})`);
  }
  // A real click: the page scrolls the widget into view.
  await page.evaluate(() => window.scrollTo(0, 0));
  await page.click('cspace-link[for="studio-f7"][state*="qb"] a');
  await page.waitForFunction(() => {
    const b = document.getElementById('studio-f7').getBoundingClientRect();
    return b.top < innerHeight && b.bottom > 0;
  });
  eq((await readout(page, '#studio-f7')).separating, 'E4W, r2', 'qb: E4W, r2 separates');
  eq(problems, [], 'console problems');
  await page.close();
});

test('every section has a prediction to commit before checking, a hint, and a worked answer from the readout', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  // A section without a figure to check on (degrees of freedom) asks for a committed answer before a worked one;
  // the references ask nothing.
  const sections = await page.$$eval('main section:not(#references)', (ss) => ss.map((s) => [s.id, s.querySelectorAll('cspace-predict, details.cs-answer').length]));
  for (const [id, k] of sections) assert(k >= 1, `section #${id} has a prediction exercise`);
  const n = await page.$$eval('cspace-predict', (ps) => ps.length);
  for (let i = 0; i < n; i++) {
    const ex = `cspace-predict >> nth=${i}`;
    const loc = page.locator(ex);
    await loc.scrollIntoViewIfNeeded();
    eq(await loc.locator('.cs-predict-check').isDisabled(), true, `exercise ${i}: Check waits for a prediction`);
    assert(await loc.locator('[slot="solution"]').isHidden(), `exercise ${i}: the solution is hidden before the check`);
    await loc.locator('.cs-predict-hint').click();
    assert(await loc.locator('[slot="hint"]').isVisible(), `exercise ${i}: the hint shows on request`);
    const choices = await loc.evaluate((e) => e.choices);
    if (choices) await loc.locator('input[type="radio"]').first().check();
    else await loc.locator('.cs-predict-guess').fill('1');
    await loc.locator('.cs-predict-check').click();
    await page.waitForFunction((i) => document.querySelectorAll('cspace-predict')[i].result, i);
    const r = await loc.evaluate((e) => ({ ...e.result, verdict: e.querySelector('.cs-predict-verdict').textContent, outputs: [...e.querySelectorAll('output')].map((o) => o.textContent) }));
    assert(r.verdict.startsWith("The widget's answer") && r.verdict.includes('Your prediction'), `exercise ${i} compares: ${r.verdict}`);
    assert(typeof r.correct === 'boolean', `exercise ${i} judged the prediction`);
    assert(r.outputs.length > 0 && r.outputs.every((o) => o && o !== '—' && o !== 'undefined'), `exercise ${i}: the worked answer's numbers come from the readout: ${r.outputs}`);
    assert(await loc.locator('[slot="solution"]').isVisible(), `exercise ${i}: the solution shows after the check`);
  }
  await page.locator('#lab cspace-predict').first().screenshot({ path: `${shots}/predict-lab.png` });
  eq(problems, [], 'console problems');
  await page.close();
});

test('Exercise 4: the embedded Lens answers 28.6, says how far a prediction is off, and that θ1 does not matter', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const ex = page.locator('#jacobian cspace-predict').first();
  await ex.scrollIntoViewIfNeeded();
  await ex.locator('.cs-predict-guess').fill('25');
  await ex.locator('.cs-predict-check').click();
  await page.waitForFunction(() => document.querySelector('#jacobian cspace-predict').result);
  const verdict = await ex.locator('.cs-predict-verdict').textContent();
  assert(verdict.includes('28.6') && /Your prediction, 25, is 3\.6\d* low \(13 %\), outside the tolerance/.test(verdict), verdict);
  const copy = await page.$eval('#jacobian .cs-predict-copy', (e) => e.readout);
  eq([copy.q, copy.ratio.toFixed(1)], [[45, 10], '28.6'], 'the embedded Lens at θ2 = 10°');
  const n = cspace('jacobian', '--lengths', '1,1', '--q-deg', '45,10');
  eq([copy.sigma1, copy.sigma2], n.sigma, 'the embedded Lens against the native command');
  const sol = await ex.locator('[slot="solution"]').textContent();
  for (const want of ['0.1736', '4.9696', '2.228', '0.078', '28.6']) assert(sol.includes(want), `the worked answer has ${want}: ${sol}`);
  // The copy is in view: the reader does not have to scroll back a thousand pixels.
  const b = await page.locator('#jacobian .cs-predict-copy').boundingBox();
  const vh = page.viewportSize().height;
  assert(b.y < vh && b.y + 80 > 0, `the embedded Lens is in view (${b.y})`);
  await ex.locator('.cs-predict-guess').fill('28.6');
  await ex.locator('.cs-predict-check').click();
  assert((await ex.locator('.cs-predict-verdict').textContent()).includes('is right'), 'a right prediction is called right');
  const dep = page.locator('#jacobian cspace-predict').nth(1);
  await dep.locator('input[value="no"]').check();
  await dep.locator('.cs-predict-check').click();
  await page.waitForFunction(() => document.querySelectorAll('#jacobian cspace-predict')[1].result);
  eq(await dep.evaluate((e) => [e.result.answer, e.result.correct]), ['no', true], 'σ1/σ2 does not depend on θ1');
  eq(await page.$$eval('#jacobian .cs-predict-copy', (c) => c.length), 1, 'the two exercises share one embedded Lens');
  await page.locator('#jacobian cspace-predict').first().screenshot({ path: `${shots}/exercise-4.png` });
  eq(problems, [], 'console problems');
  await page.close();
});

test('18.1: on a fresh page Flip elbow mirrors the arm with the same tip, and a small tip drag moves the tip a little', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#morph-top';
  await page.locator(sel).scrollIntoViewIfNeeded();
  const r0 = await readout(page, sel);
  eq([r0.q, r0.elbowUp], [[90, -60], false], 'the first Morph opens elbow-down at (90°, −60°)');
  await page.click(`${sel} .cs-elbow`);
  const r1 = await readout(page, sel);
  eq([r1.q[1], r1.elbowUp], [60, true], 'Flip: θ2 changes sign and the label follows');
  close(Math.hypot(r1.tip[0] - r0.tip[0], r1.tip[1] - r0.tip[1]), 0, 1e-9, 'the tip stays');
  const box = await page.locator(`${sel} .cs-ws`).boundingBox();
  const [tx, ty] = await page.$eval(sel, (e, t) => e.worldToScreen(t[0], t[1]), r1.tip);
  await page.mouse.move(box.x + tx, box.y + ty);
  await page.mouse.down();
  await page.mouse.move(box.x + tx + 2, box.y + ty);
  await page.mouse.up();
  const r2 = await readout(page, sel);
  const [px] = await page.$eval(sel, (e, t) => e.worldToScreen(t[0], t[1]), r2.tip);
  assert(Math.abs(px - tx - 2) < 1.5 && r2.elbowUp, `a 2 px drag moved the tip ${px - tx} px on the same branch`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('18.2: star step k emits point k, in the readout, the list and on the plane', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const S = '#studio';
  await page.locator(S).scrollIntoViewIfNeeded();
  for (const k of [1, 3, 7]) {
    await page.$eval(S, (e, k) => e.act((h) => h.act('step', [k])), k);
    const r = await readout(page, S);
    eq(r.current.point, k % 7, `step ${k} ends on point ${k % 7}`);
    eq(r.current.to, r.emitted[k % 7], `step ${k}: current.to is emitted[${k % 7}]`);
    const row = await text(page, `${S} .cs-studio-merged li:nth-child(${k})`);
    assert(row.includes(`to point ${k % 7} `), `list row ${k}: ${row}`);
    const words = await text(page, `${S} .cs-readout`);
    assert(words.includes(`reaching point ${k % 7}`), `readout ${k}: ${words}`);
  }
  eq(problems, [], 'console problems');
  await page.close();
});

test('18.3: Play says what it animates and Stop returns block and arm; a block dragged far stays in view', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#morph-lab';
  await page.locator(sel).scrollIntoViewIfNeeded();
  const r0 = await readout(page, sel);
  assert((await page.getAttribute(`${sel} .cs-play`, 'title')).includes('Stop puts both back'), 'Play says what it does');
  await page.click(`${sel} .cs-play`);
  await page.waitForTimeout(600);
  const playing = await readout(page, sel);
  eq(await text(page, `${sel} .cs-play`), 'Stop', 'the button says Stop while playing');
  assert(playing.playing && (await text(page, `${sel} .cs-readout`)).includes('Playing'), 'the readout says what is playing');
  await page.click(`${sel} .cs-play`);
  const r1 = await readout(page, sel);
  eq([r1.q, r1.obstacles[0].centre, r1.occupied], [r0.q, r0.obstacles[0].centre, r0.occupied], 'Stop puts block and arm back');
  // Drag the block toward (2.6, 2.6): it stops at the edge of the drawn workspace.
  const box = await page.locator(`${sel} .cs-ws`).boundingBox();
  const [bx, by] = await page.$eval(sel, (e) => e.worldToScreen(0.75, 0.35));
  await page.mouse.move(box.x + bx, box.y + by);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width + 200, box.y - 200, { steps: 8 });
  await page.mouse.up();
  const r2 = await readout(page, sel);
  const block = r2.obstacles[0];
  const [sx, sy] = await page.$eval(sel, (e, c) => e.worldToScreen(c[0], c[1]), block.centre);
  assert(sx > 0 && sx < box.width && sy > 0 && sy < box.height, `the block stays on the canvas (${sx}, ${sy})`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('18.4: the lab says the clamp is already there, and tints its two free components with a legend', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const prose = await text(page, '#lab p');
  assert(prose.includes('already made') && !/add a 0\.3 m clamp/.test(prose), `the lab prose: ${prose}`);
  const legend = await page.$$eval('#morph-lab .cs-legend li', (ls) => ls.map((l) => l.textContent));
  for (const want of ['holding the start', 'holding the goal']) assert(legend.some((l) => l.includes(want)), `legend: ${legend}`);
  const tinted = await page.$eval('#morph-lab .cs-chart', (c) => {
    const t = document.createElement('canvas');
    [t.width, t.height] = [c.width, c.height];
    const x = t.getContext('2d', { willReadFrequently: true });
    x.drawImage(c, 0, 0);
    const d = x.getImageData(0, 0, t.width, t.height).data;
    const count = ([r, g, b]) => { let n = 0; for (let k = 0; k < d.length; k += 4) if (Math.abs(d[k] - r) < 4 && Math.abs(d[k + 1] - g) < 4 && Math.abs(d[k + 2] - b) < 4) n++; return n; };
    return [count([0x9f, 0xdc, 0xc3]), count([0xd9, 0xc2, 0xf0])];
  });
  assert(tinted.every((n) => n > 1000), `both components tinted on the chart: ${tinted}`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('18.6: a start inside the crate is said to collide, with no gap or separation talk; the radius box shows the selected disc', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const sel = '#doorway';
  await page.locator(sel).scrollIntoViewIfNeeded();
  await page.check(`${sel} input[value="rusty"]`);
  eq(await page.inputValue(`${sel} .cs-radius-n`), '0.11', 'Rusty selected: the box shows 0.11');
  await page.check(`${sel} input[value="point"]`);
  eq(await page.inputValue(`${sel} .cs-radius-n`), '0', 'the point: 0');
  await page.check(`${sel} input[value="rusty"]`);
  await page.$eval(sel, (e) => e.act((h) => h.set('start', '[2, 3.75]')));
  const words = await text(page, `${sel} .cs-readout`);
  assert(words.includes('Collision: the start is inside the grown map'), words);
  for (const nonsense of ['to spare', 'narrowest gap', 'separate at']) assert(!words.includes(nonsense), `no "${nonsense}": ${words}`);
  await page.locator(sel).screenshot({ path: `${shots}/doorway-start-in-crate.png` });
  eq(problems, [], 'console problems');
  await page.close();
});

test('18.8–18.10: every widget has a legend and keyboard help; readouts use the minus sign, agree in number, never "−0"', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  for (const id of ['morph-top', 'doorway', 'morph-micro', 'studio', 'studio-f7', 'lens', 'morph-lab']) {
    eq(await page.$$eval(`#${id} .cs-legend li`, (l) => l.length > 2), true, `#${id} has a legend`);
    const keys = await text(page, `#${id} .cs-keys`);
    assert(keys.includes('Keyboard') && keys.includes('Tab'), `#${id} keyboard help: ${keys}`);
  }
  assert((await text(page, '#morph-lab .cs-keys')).includes('N'), 'the n key is documented');
  assert((await text(page, '#lens .cs-keys')).includes('Page Up'), 'the force keys are documented');
  // Sweep states that used to print badly, then read every readout.
  await page.$eval('#lens', (e) => e.act((h) => h.set('theta2', '0.01')));
  await page.$eval('#morph-micro', (e) => e.act((h) => h.set('q', '[-0.2, 0]')));
  await page.$eval('#studio-f7', (e) => e.setAttribute('at', 'qb'));
  const all = await page.$$eval('.cs-readout', (rs) => rs.map((r) => r.textContent).join('\n'));
  for (const [bad, why] of [[/(^|[\s(,=])-\d/m, 'a hyphen for a minus'], [/−0(\.0+)?(°|\b(?!\.\d*[1-9]))/, 'minus zero'], [/\b1\s(occupied\s)?(cells|components|iterations|points|pieces)\b/, 'a plural after 1'], [/0\.0 % of/, 'a positive share printed as 0.0 %']]) {
    const m = bad.exec(all);
    assert(!m, `${why}: "${m && all.slice(Math.max(0, m.index - 40), m.index + 40)}"`);
  }
  assert(all.includes('< 0.1'), 'a tiny σ2 share reads "< 0.1 %"');
  // Tables keep their column widths as values change.
  const widths = async () => page.$$eval('#studio-f7 .cs-studio-contacts th[scope="col"]', (t) => t.map((c) => Math.round(c.getBoundingClientRect().width)));
  const w0 = await widths();
  await page.$eval('#studio-f7', (e) => e.setAttribute('at', 'qa'));
  eq(await widths(), w0, 'contact table columns keep their widths');
  eq(problems, [], 'console problems');
  await page.close();
});

test('18.11–18.12: prose and guide say what the widgets show; a bad scene is reported at the top, naming what is shown', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const prose = await page.$eval('main', (m) => m.textContent);
  for (const [bad, why] of [[/θ1 = 0° row|rows ±49°/, 'rows for what the chart shows as columns'], [/on the left|on the right/i, 'left/right, which phones stack'], [/ is violated/, '"violated" for the good case']]) {
    assert(!bad.test(prose), `the prose avoids ${why}`);
  }
  assert(prose.includes('mirror images') && prose.includes('conservative') && prose.includes('resolution complete'), 'the prose explains Z vs QO and the raster terms');
  await page.close();
  const guide = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  const gp = [];
  guide.on('pageerror', (e) => gp.push(e.message));
  await guide.goto(url + 'embed.html');
  const g = await guide.$eval('main', (m) => m.textContent);
  assert(!/four custom elements/.test(g), 'the guide counts its elements right');
  for (const want of ['<cspace-predict>', '<cspace-link>', 'tolerance', 'choices', 'expect']) assert(g.includes(want), `the guide documents ${want}`);
  await guide.evaluate(() => {
    const m = document.createElement('cspace-morph');
    m.id = 'bad-scene';
    m.setAttribute('scene', '{bad');
    document.querySelector('main').append(m);
  });
  await guide.waitForFunction(() => document.querySelector('#bad-scene .cs-error') && !document.querySelector('#bad-scene .cs-error').hidden);
  const err = await guide.$eval('#bad-scene', (e) => ({ first: e.firstElementChild.className, text: e.querySelector('.cs-error').textContent }));
  assert(err.first.includes('cs-error') && err.text.includes('shows the lab preset instead'), `the error is first and says what is shown: ${JSON.stringify(err)}`);
  eq([...problems, ...gp], [], 'console problems');
  await guide.close();
});

test('the star merge plays as one scene, and hovering a row of the step list lights that step', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const S = '#studio';
  await page.locator(S).scrollIntoViewIfNeeded();
  const ink = (k) => page.$eval(`${S} .cs-studio-${k === 0 ? 'plane' : 'aux'}`, (c) => c.toDataURL());
  await page.$eval(S, (e) => e.act((h) => h.act('step', [0])));
  await page.waitForTimeout(100);
  // Mid-animation the robot copy slides and the scan hand shows on the circle (for step 1 it has no previous entry
  // to sweep from, so it stands at the entry until the step ends): frames differ from the rest frame. The frames are
  // read in the page, one per animation frame for 600 ms after Next (reads from the test between waits can all fall
  // on one side of the 450 ms scene on a loaded machine).
  const frames = await page.$eval(S, (e) => new Promise((resolve) => {
    const aux = e.querySelector('.cs-studio-aux');
    const seen = new Set();
    e.querySelector('.cs-next').click();
    const t0 = performance.now();
    const grab = () => {
      seen.add(aux.toDataURL());
      if (performance.now() - t0 < 600) requestAnimationFrame(grab);
      else resolve(seen.size);
    };
    requestAnimationFrame(grab);
  }));
  await page.waitForTimeout(200);
  const rest = [await ink(0), await ink(1)];
  assert(frames >= 2, `the normal circle animates during the step (${frames} distinct frames)`);
  eq(await page.$eval(S, (e) => e._handle && e.readout.step), 1, 'one step taken');
  await page.hover(`${S} .cs-studio-merged li[data-step="5"]`);
  const lit = [await ink(0), await ink(1)];
  assert(lit[0] !== rest[0] && lit[1] !== rest[1], 'hovering row 5 lights its edge on the plane and its arrow on the circle');
  await page.locator(S).screenshot({ path: `${shots}/studio-hover-row5.png` });
  await page.mouse.move(0, 0);
  eq([await ink(0), await ink(1)], rest, 'leaving the list puts the picture back');
  eq(problems, [], 'console problems');
  await page.close();
});

// Issue 33.10: after Check, the verdict is on screen with the widget it speaks of (Exercise 3's landed 380 px below
// the fold when the page brought only the widget into view).
test('after Check the verdict is on screen, with as much of its widget as fits', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html', { width: 1280, height: 900 });
  await page.emulateMedia({ reducedMotion: 'reduce' });
  for (const id of ['exercise-3', 'predict-column', 'predict-pieces']) {
    const box = page.locator(`#${id}`);
    await box.scrollIntoViewIfNeeded();
    const choices = await box.evaluate((e) => e.choices);
    if (choices) await box.locator('input[type="radio"]').first().check();
    else await box.locator('.cs-predict-guess').fill('1');
    await box.locator('.cs-predict-check').click();
    await page.waitForFunction((i) => document.getElementById(i).result, id);
    await page.waitForTimeout(100);
    const seen = await page.evaluate((i) => {
      const v = document.querySelector(`#${i} .cs-predict-verdict`).getBoundingClientRect();
      return { top: Math.round(v.top), bottom: Math.round(v.bottom), h: innerHeight };
    }, id);
    assert(seen.top >= 0 && seen.bottom <= seen.h, `#${id}: the verdict at ${seen.top}…${seen.bottom} of a ${seen.h} px window`);
  }
  eq(problems, [], 'console problems');
  await page.close();
});
