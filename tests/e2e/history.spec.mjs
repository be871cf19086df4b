// Reset and Undo/Redo on every widget (issue 33, items 1 and 17): Reset pressed with a real mouse right after a drag
// (the press takes the focus from the canvas, whose ring leaves the legend above the controls: the layout shifted
// under the pointer and the click missed Reset), Reset after random sequences of drags, keys and states, and the
// last 20 edits undone and redone.
import { WIDGET_TAGS } from '../../web/interface.js';
import { assert, blankPage, eq, openPage } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });


test('Reset pressed with the mouse right after a drag puts every widget of the chapter back as written', async ({ browser, url }) => {
  const { page, problems } = await openPage(browser, url + 'index.html');
  for (const tag of WIDGET_TAGS) {
    const sel = `${tag}`;
    await page.$eval(sel, (e) => e.scrollIntoView({ block: 'start' }));
    const written = await page.$eval(sel, (e) => JSON.stringify(e.state));
    // A point a mouse can drag, found by the handle's own hit test on the first canvas.
    const spot = await page.$eval(sel, (e) => {
      const c = e.canvases[0];
      for (let y = 10; y < c.clientHeight; y += 8) for (let x = 10; x < c.clientWidth; x += 8) if (e._handle.hit(0, x, y)) return [x, y];
      return null;
    });
    assert(spot, `${tag}: something to drag on its first canvas`);
    const box = await (await page.$(`${sel} canvas`)).boundingBox();
    await page.mouse.move(box.x + spot[0], box.y + spot[1]);
    await page.mouse.down();
    for (let k = 1; k <= 6; k++) await page.mouse.move(box.x + spot[0] + 4 * k, box.y + spot[1] + 3 * k);
    await page.mouse.up();
    const dragged = await page.$eval(sel, (e) => JSON.stringify(e.state));
    assert(dragged !== written, `${tag}: the drag changed the state`);
    await page.click(`${sel} .cs-reset`);
    eq(await page.$eval(sel, (e) => JSON.stringify(e.state)), written, `${tag}: Reset after the drag`);
  }
  eq(problems, [], 'console problems');
  await page.close();
});

test('Reset after 50 random sequences of drags, keys and states leaves every widget as a fresh element', async ({ browser, url }) => {
  const { page, problems } = await blankPage(browser, url, 'history-test');
  const report = await page.evaluate(async (tags) => {
    const out = [];
    let seed = 0x5eed;
    const rand = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
    const pick = (xs) => xs[Math.floor(rand() * xs.length)];
    const keys = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown', 'Home', 'End', 'n', 'N'];
    const pointer = (target, type, x, y) => {
      const b = target.getBoundingClientRect();
      target.dispatchEvent(new PointerEvent(type, { bubbles: true, clientX: b.left + x, clientY: b.top + y, pointerId: 1, pointerType: 'mouse', button: 0, buttons: type === 'pointerup' ? 0 : 1 }));
    };
    for (const tag of tags) {
      const el = document.createElement(tag);
      document.querySelector('main').append(el);
      await el.ready;
      const bare = JSON.stringify(el.state);
      const seen = [];
      let edits = 0;
      for (let s = 0; s < 50; s++) {
        for (let n = 1 + Math.floor(rand() * 6); n > 0; n--) {
          const k = Math.floor(rand() * el.canvases.length);
          const c = el.canvases[k];
          const op = rand();
          if (op < 0.5) {
            const [x, y] = [rand() * c.clientWidth, rand() * c.clientHeight];
            pointer(c, 'pointerdown', x, y);
            for (let m = 1; m <= 3; m++) pointer(c, 'pointermove', x + m * (rand() * 30 - 15), y + m * (rand() * 30 - 15));
            pointer(c, 'pointerup', x, y);
          } else if (op < 0.85) {
            c.dispatchEvent(new KeyboardEvent('keydown', { key: pick(keys), shiftKey: rand() < 0.3, bubbles: true, cancelable: true }));
          } else if (seen.length) {
            el.state = pick(seen);
          }
          const now = JSON.stringify(el.state);
          if (now !== bare) edits++;
          if (rand() < 0.2) seen.push(JSON.parse(now));
        }
        el.querySelector('.cs-reset').click();
        const after = JSON.stringify(el.state);
        if (after !== bare) {
          out.push(`${tag} sequence ${s}: after Reset ${after.slice(0, 160)}, a fresh element ${bare.slice(0, 160)}`);
          break;
        }
      }
      if (edits < 20) out.push(`${tag}: only ${edits} operations changed the state`);
      el.remove();
    }
    return out;
  }, WIDGET_TAGS);
  eq(report, [], 'every Reset equals a fresh element');
  eq(problems, [], 'page errors');
  await page.close();
});

test('Undo steps back through the last 20 edits of every widget, Redo forward; a new edit ends the redo', async ({ browser, url }) => {
  const { page, problems } = await blankPage(browser, url, 'history-test');
  const report = await page.evaluate(async (tags) => {
    const out = [];
    const key = (el, k, opts = {}) => el.canvases[0].dispatchEvent(new KeyboardEvent('keydown', { key: k, bubbles: true, cancelable: true, ...opts }));
    const state = (el) => JSON.stringify(el.state);
    for (const tag of tags) {
      const el = document.createElement(tag);
      document.querySelector('main').append(el);
      await el.ready;
      const undoBtn = el.querySelector('.cs-undo');
      if (!undoBtn || !undoBtn.disabled) out.push(`${tag}: no Undo button, or it is enabled with nothing to undo`);
      const states = [state(el)];
      const moves = ['ArrowRight', 'ArrowUp', 'ArrowLeft', 'ArrowUp', 'ArrowRight', 'ArrowDown'];
      for (let i = 0; i < 25; i++) {
        key(el, moves[i % moves.length]);
        const now = state(el);
        if (now !== states.at(-1)) states.push(now);
      }
      if (states.length < 22) { out.push(`${tag}: only ${states.length - 1} keyed edits changed the state`); continue; }
      const last = states.length - 1;
      for (let u = 1; u <= 20; u++) {
        key(el, 'z', { ctrlKey: true });
        if (state(el) !== states[last - u]) { out.push(`${tag}: undo ${u} is not the state ${u} edits back`); break; }
      }
      if (!undoBtn.disabled) out.push(`${tag}: Undo still enabled after 20 steps back`);
      key(el, 'z', { ctrlKey: true });
      if (state(el) !== states[last - 20]) out.push(`${tag}: a 21st undo changed the state`);
      for (let r = 1; r <= 20; r++) {
        if (r % 2) key(el, 'z', { ctrlKey: true, shiftKey: true });
        else el.querySelector('.cs-redo').click();
        if (state(el) !== states[last - 20 + r]) { out.push(`${tag}: redo ${r} is not the state it undid`); break; }
      }
      undoBtn.click();
      undoBtn.click();
      key(el, 'ArrowDown', { shiftKey: true });
      if (!el.querySelector('.cs-redo').disabled) out.push(`${tag}: a new edit after Undo left Redo enabled`);
      el.remove();
    }
    return out;
  }, WIDGET_TAGS);
  eq(report, [], 'undo and redo on every widget');
  eq(problems, [], 'page errors');
  await page.close();
});
