// The chapter itself (issue 28): its mathematics typeset as MathML that renders, its six exercises in order, and
// predictions that do not give themselves away (no answer visible on the page, nor drawn on a canvas, before Check).
import { assert, eq, openPage } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });

test('the mathematics is MathML with a size, its TeX kept as the annotation; the notation, Table 3.1 and the references are there', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const seen = await page.evaluate(() => {
    // Worked answers and passages that wait for an exercise are opened, so that their formulas are laid out too.
    for (const d of document.querySelectorAll('details')) d.open = true;
    for (const a of document.querySelectorAll('[data-after]')) a.hidden = false;
    const maths = [...document.querySelectorAll('.tex > math')];
    const sizes = maths.map((m) => { const b = m.getBoundingClientRect(); return b.width > 0 && b.height > 0; });
    const tex = maths.map((m) => m.querySelector('annotation[encoding="application/x-tex"]')?.textContent ?? '');
    return { n: maths.length, sized: sizes.filter(Boolean).length, unannotated: tex.filter((t) => !t).length,
      leftover: document.querySelectorAll('.tex:not(:has(> math))').length,
      has: (s) => document.body.textContent.includes(s),
      ids: ['notation', 'exercise-1', 'dof', 'exercise-2', 'half-planes', 'algo-star', 'algo-gjk', 'algo-raster', 'references'].filter((id) => !document.getElementById(id)),
      texts: ['Grübler', 'Table 3.1', 'Type A', 'Type B', 'Yoshikawa', 'Lozano-Pérez'].filter((t) => !document.body.textContent.includes(t)),
      formulas: ['\\QO_i = \\{', 'M = N\\,(n - 1 - k)', '\\det J = L_1 L_2 \\sin\\theta_2', '\\arctan\\frac14', '\\lvert \\WO \\oplus B_r \\rvert', 'f^R_{ij}(q)', '\\tau = J^{\\mathsf T} f']
        .filter((f) => !tex.some((t) => t.includes(f))) };
  });
  assert(seen.n >= 40, `at least 40 formulas (${seen.n})`);
  eq(seen.sized, seen.n, 'every formula is laid out with a non-zero size');
  eq([seen.unannotated, seen.leftover], [0, 0], 'each keeps its TeX, none is left untypeset');
  eq(seen.ids, [], 'the sections and algorithms are on the page');
  eq(seen.texts, [], 'the named results and references are on the page');
  eq(seen.formulas, [], 'the key formulas are typeset');
  eq(problems, [], 'page errors');
  await page.close();
});

test('the six exercises appear in order, each with a check or a worked answer', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const order = await page.evaluate(() => {
    const found = [];
    const walker = document.createTreeWalker(document.querySelector('main'), NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      for (const m of n.textContent.matchAll(/Exercise (\d)[.:]/g)) {
        const k = Number(m[1]);
        const box = n.parentElement.closest('section');
        const checked = box && (box.querySelector(`cspace-predict`) || box.querySelector('details.cs-answer'));
        if (!found.some((f) => f.k === k)) found.push({ k, checked: !!checked });
      }
    }
    return found;
  });
  eq(order.map((f) => f.k), [1, 2, 3, 4, 5, 6], 'exercises 1 to 6, in page order');
  assert(order.every((f) => f.checked), `each with a check or a worked answer: ${JSON.stringify(order)}`);
  eq(problems, [], 'page errors');
  await page.close();
});

/** What a reader sees: the page's prose (its text with the widgets set aside) and, per widget, its visible text and
 * every canvas's drawn text (from the widget's SVG, painted by the same painter). */
async function visibleText(page) {
  return page.evaluate(() => {
    const widgets = {};
    for (const w of document.querySelectorAll('.cspace-widget')) {
      w.flushSentences?.();
      const drawn = w.canvases.filter((c) => c.offsetParent !== null).map((c) => {
        const svg = w._handle.svg(w.canvases.indexOf(c), c.getContext('2d'));
        return [...svg.matchAll(/<text[^>]*>([^<]*)<\/text>/g)].map((m) => m[1]).join(' ');
      });
      widgets[w.id] = [w.innerText, ...drawn].join('\n');
    }
    const all = [...document.querySelectorAll('.cspace-widget')];
    all.forEach((w) => (w.style.display = 'none'));
    const prose = document.querySelector('main').innerText;
    all.forEach((w) => (w.style.display = ''));
    return { prose, widgets };
  });
}

test('no prediction gives itself away: before Check its answer is nowhere on the page or its canvases, and after it is', async ({ browser, url }) => {
  // The answers, from a page where every exercise is shown.
  const a = await openPage(browser, url + 'index.html');
  const answers = await a.page.evaluate(async () => {
    const out = [];
    for (const p of document.querySelectorAll('cspace-predict')) {
      const r = await p.check({ shown: true });
      out.push({ id: p.id, for: p.getAttribute('for'), key: p.getAttribute('key'), digits: Number(p.getAttribute('digits') ?? 3), answer: r?.answer });
    }
    return out;
  });
  await a.page.close();
  const numeric = answers.filter((x) => typeof x.answer === 'number' && Math.abs(x.answer) >= 10 || (typeof x.answer === 'number' && !Number.isInteger(x.answer)));
  assert(numeric.length >= 5, `numeric answers to look for: ${JSON.stringify(answers)}`);
  const forms = (x) => {
    const v = x.answer;
    const out = new Set();
    if (Number.isInteger(v)) out.add(v.toLocaleString('en')).add(String(v));
    else for (const d of [x.digits, 2, 3].filter((d) => d >= 1)) out.add(v.toFixed(d));
    return [...out];
  };
  const { page, problems } = await openPage(browser, url + 'index.html');
  const seen = await visibleText(page);
  // A number on its own: not part of a longer one ("13" is not in "13,317" or "0.13").
  const shows = (text, f) => new RegExp(`(^|[^\\d.,])${f.replace(/[.]/g, '\\.')}(?![\\d]|[.,]\\d)`).test(text);
  const found = numeric.flatMap((x) => forms(x).filter((f) => shows(seen.prose, f) || shows(seen.widgets[x.for] ?? '', f)).map((f) => `${x.key}: "${f}"`));
  eq(found, [], 'answers visible before Check');
  // After Show me, each answer is on the page (in the verdict and the solution).
  const after = await page.evaluate(async () => {
    for (const p of document.querySelectorAll('cspace-predict')) await p.check({ shown: true });
    return document.querySelector('main').innerText;
  });
  const missing = numeric.filter((x) => !forms(x).some((f) => after.includes(f))).map((x) => x.key);
  eq(missing, [], 'answers shown after Check');
  const notes = await page.evaluate(() => [document.querySelectorAll('.cs-after-note').length, document.querySelectorAll('.cs-concealed').length, document.querySelectorAll('[data-after][hidden]').length]);
  eq(notes, [0, 0, 0], 'nothing stays concealed once every exercise is answered');
  eq(problems, [], 'page errors');
  await page.close();
});

test('the STAR and GJK boxes mark the line each studio\'s stepper is on', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const marked = (id) => page.$eval(`#${id}`, (p) => [...p.closest('.cs-algo').querySelectorAll('li[aria-current="step"]')].map((li) => Number(li.dataset.line)));
  await page.$eval('#studio .cs-step', (s) => { s.value = '0'; s.dispatchEvent(new Event('input', { bubbles: true })); });
  eq(await marked('algo-star'), [2], 'star step 0: the start');
  await page.click('#studio .cs-next');
  const kind = await page.$eval('#studio', (e) => e.readout.current.kind);
  eq(await marked('algo-star'), [kind === 'A' ? 4 : 5, 6], `star step 1 (Type ${kind}): its slide and the emit`);
  // The F.7 studio is in GJK mode at qb: step to its last iteration, the answer (apart).
  await page.$eval('#studio-f7 .cs-step', (s) => { s.value = s.max; s.dispatchEvent(new Event('input', { bubbles: true })); });
  const g = await page.$eval('#studio-f7', (e) => e.readout.gjk);
  eq(await marked('algo-gjk'), [g.intersecting ? 5 : 3], 'GJK at its last iteration: the answer');
  eq(problems, [], 'page errors');
  await page.close();
});

test('printing opens the worked answers, and closes them again after', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  const seen = await page.evaluate(() => {
    const closed = () => [...document.querySelectorAll('details.cs-answer')].filter((d) => !d.open).length;
    const before = closed();
    dispatchEvent(new Event('beforeprint'));
    const printing = closed();
    dispatchEvent(new Event('afterprint'));
    return [before, printing, closed()];
  });
  assert(seen[0] >= 3, `closed worked answers on the page (${seen[0]})`);
  eq([seen[1], seen[2]], [0, seen[0]], 'all open while printing, closed again after');
  eq(problems, [], 'page errors');
  await page.close();
});
