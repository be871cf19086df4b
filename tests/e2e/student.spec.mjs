// What a student found (issue 33), item by item where a fix landed: each check failed before its fix.
import { assert, eq, openPage, widgetPage } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

const studentPage = (browser, url) => widgetPage(browser, url, 'student-test');

test('33.2: the Morph says where each block is, as the exercises name places', async ({ browser, url }) => {
  const { page, problems } = await studentPage(browser, url);
  const text = await page.evaluate(async () => {
    const el = await make('cspace-morph', { preset: 'lab' });
    el.flushSentences?.();
    return el.querySelector('.cs-readout').textContent;
  });
  assert(/block centre \(0\.75, 0\.35\)/.test(text), `the lab's block centre in the sentences: ${text.slice(0, 400)}`);
  eq(problems, [], 'page errors');
  await page.close();
});

test('33.15: a cleared number box is refused in words, a straight arm has no elbow side, a strip with one verdict says so', async ({ browser, url }) => {
  const { page, problems } = await studentPage(browser, url);
  const seen = await page.evaluate(async () => {
    const door = await make('disc-doorway');
    door.setAttribute('radius', '');
    const refusal = door.querySelector('.cs-error span')?.textContent ?? '';
    const lens = await make('jacobian-lens', { theta2: '0' });
    const lensText = lens.textContent;
    const planner = await make('heading-planner');
    planner.scene = { robot: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]], obstacles: [], bounds: [0, 0, 4, 4], theta_deg: 0, start: [1, 1], goal: [3, 3] };
    await new Promise((r) => setTimeout(r, 50));
    planner.flushSentences?.();
    return { refusal, lensText, plannerText: planner.textContent, headings: planner.readout.headingsWithPath };
  });
  assert(!seen.refusal.includes('NaN') && seen.refusal.includes('radius ""'), `the doorway's refusal quotes the empty text: ${seen.refusal}`);
  assert(seen.lensText.includes('arm straight') && !seen.lensText.includes('elbow up'), 'θ2 = 0 is a straight arm');
  eq(seen.headings, 360, 'an empty room: every heading has a path');
  assert(seen.plannerText.includes('every heading has the same verdict') && !seen.plannerText.includes('no heading'), 'the strip says the verdict never changes');
  eq(problems, [], 'page errors');
  await page.close();
});

test('33.10: a near miss says by how much, never "0 % high" (Exercise 6 answered 37°, the first whole degree that passes)', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const ex = page.locator('cspace-predict[for="planner"]').first();
  await ex.scrollIntoViewIfNeeded();
  await ex.locator('.cs-predict-guess').fill('37');
  await ex.locator('.cs-predict-check').click();
  await page.waitForFunction(() => document.querySelector('cspace-predict[for="planner"]').result);
  const verdict = await ex.locator('.cs-predict-verdict').textContent();
  assert(!verdict.includes(' 0 %') && /is 0\.13\d*° high \(0\.35 %\), outside the tolerance of 0\.05\d*°/.test(verdict), verdict);
  eq(problems, [], 'console problems');
  await page.close();
});

test('33.7: the prose about the glued torus says what its button says and shows (it opens glued; the flat chart is a strip)', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const seen = await page.$eval('#morph-micro', (m) => {
    const prose = m.nextElementSibling.textContent.replace(/\s+/g, ' ');
    return { prose, button: m.querySelector('.cs-roll').textContent, stage: m.readout.torus.stage };
  });
  eq(seen.stage, 'torus', 'the panel opens glued');
  assert(seen.prose.includes(seen.button), `the prose names the button as it reads: "${seen.button}"`);
  assert(!/Press Roll and the square curls/.test(seen.prose), 'no instruction for a button the panel does not show');
  assert(/2\.4 times/.test(seen.prose), 'the flat chart is said to be a strip, with its proportion');
  eq(problems, [], 'console problems');
  await page.close();
});

test('33.13: no caption or legend names a colour that dark mode does not draw ("slate obstacles" are light grey there)', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  await page.emulateMedia({ colorScheme: 'dark' });
  const words = await page.$$eval('figcaption, .cs-legend li, #problem p', (els) => els.map((e) => e.textContent).filter((t) => /\bslate\b/i.test(t)));
  eq(words, [], 'captions, legends and prose that say "slate"');
  eq(problems, [], 'console problems');
  await page.close();
});

test('33.4: on a phone the Studio\'s Previous, Next and Play stay on screen while its plane is in view', async ({ browser, url }) => {
  const page = await browser.newPage({ viewport: { width: 360, height: 740 }, hasTouch: true, isMobile: true });
  await page.goto(url + 'index.html');
  await page.waitForFunction(() => document.querySelector('#studio')?.readout);
  await page.$eval('#studio .cs-studio-plane, #studio canvas', (c) => c.scrollIntoView({ block: 'start' }));
  await page.waitForTimeout(200);
  const seen = await page.$eval('#studio', (e) => {
    const plane = e.querySelector('canvas').getBoundingClientRect();
    const buttons = ['.cs-prev', '.cs-next', '.cs-play'].map((s) => e.querySelector(s).getBoundingClientRect());
    return { plane: [plane.top, plane.bottom], buttons: buttons.map((b) => [b.top, b.bottom]), h: innerHeight };
  });
  assert(seen.plane[0] >= -1 && seen.plane[1] <= seen.h, `the plane is in view: ${seen.plane}`);
  for (const [top, bottom] of seen.buttons) assert(top >= 0 && bottom <= seen.h, `a step button at ${top}–${bottom}, the screen ${seen.h} px tall`);
  await page.close();
});

test('33.16: an exercise\'s choices sit on one line together, at 1280 px and on a phone', async ({ browser, url }) => {
  for (const [width, height] of [[1280, 900], [360, 740]]) {
    const page = await browser.newPage({ viewport: { width, height } });
    await page.goto(url + 'index.html');
    await page.waitForFunction(() => document.querySelector('.cs-predict-choice'));
    const lines = await page.$$eval('.cs-predict-choices', (fs) => fs.map((f) => {
      const tops = [...f.querySelectorAll('.cs-predict-choice')].map((c) => Math.round(c.getBoundingClientRect().top));
      return { text: f.textContent.slice(-40), tops };
    }));
    assert(lines.length > 0, 'an exercise with choices');
    for (const l of lines) assert(new Set(l.tops).size === 1, `${width} px: the choices of "…${l.text}" are on lines ${l.tops}`);
    await page.close();
  }
});

test('33.9: back chips do not pile up: one per widget, and it returns to the state before the first claim', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const seen = await page.evaluate(async () => {
    const links = [...document.querySelectorAll('cspace-link[for="doorway"]')];
    const w = document.getElementById('doorway');
    const before = JSON.stringify(w.linkState());
    for (const l of links.slice(0, 4)) await l.follow();
    const chips = [...document.querySelectorAll('.cs-back')].filter((c) => c.previousElementSibling?.getAttribute('for') === 'doorway');
    chips.at(-1)?.click();
    return { n: links.length, chips: chips.length, restored: JSON.stringify(w.linkState()) === before, left: document.querySelectorAll('.cs-back').length };
  });
  assert(seen.n >= 4, `four doorway links (${seen.n})`);
  eq([seen.chips, seen.restored, seen.left], [1, true, 0], 'one chip, back to the state before the first link');
  eq(problems, [], 'page errors');
  await page.close();
});

test('33.12: the highlighted contact row\'s bar does not cut its first letter, on a phone and at 1280 px', async ({ browser, url }) => {
  for (const width of [1280, 360]) {
    const { page, problems } = await openPage(browser, url + 'index.html', { width });
    // At qb the robot is apart: one row separates, and it is highlighted.
    await page.$eval('#studio-f7', (e) => e.setAttribute('at', 'qb'));
    const gap = await page.$eval('#studio-f7 .cs-studio-contacts tr.cs-separating', (tr) => {
      const cell = tr.firstElementChild;
      const range = document.createRange();
      range.selectNodeContents(cell);
      return range.getBoundingClientRect().left - tr.getBoundingClientRect().left;
    });
    assert(gap >= 4 + 3, `${width} px: the row's text starts ${gap.toFixed(1)} px from its edge, the bar is 4 px wide`);
    eq(problems, [], 'console problems');
    await page.close();
  }
});

test('33.16: a three-panel Morph leaves no gap under its workspace and chart (the torus column is about as tall), at 1280 px', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html', { width: 1280 });
  const [ws, torus] = await page.$eval('#morph-micro', (e) => [e.querySelector('.cs-ws').closest('figure'), e.querySelector('.cs-torus-fig')]
    .map((f) => { const kids = [...f.children].map((c) => c.getBoundingClientRect()); return Math.max(...kids.map((r) => r.bottom)); }));
  assert(Math.abs(torus - ws) < 40, `the workspace's figure ends at ${ws.toFixed(0)} px, the torus's at ${torus.toFixed(0)} px`);
  eq(problems, [], 'console problems');
  await page.close();
});

test('33.16: what a widget hides is hidden: no control under a `hidden` element is drawn or takes a tab stop (the planner row showed with no planner)', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const shown = await page.$$eval('.cspace-widget [hidden], .cs-predict [hidden]', (hs) => hs.filter((e) => e.getClientRects().length > 0)
    .map((e) => `${e.closest('.cspace-widget, .cs-predict').id} ${e.tagName.toLowerCase()}.${e.className}`));
  eq(shown, [], 'hidden elements drawn');
  const row = await page.$eval('#morph-micro .cs-plan-row', (r) => [r.hidden, r.getClientRects().length]);
  eq(row, [true, 0], 'with no planner the run controls are gone');
  eq(problems, [], 'console problems');
  await page.close();
});
