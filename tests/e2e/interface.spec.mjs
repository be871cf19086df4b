// The elements' interface against the registry (web/interface.js, web/elements.js), for every element and every
// attribute: the property of the same name exists and reflects it, nothing internal is reachable by an attribute's
// name, the default the table (and so the manifest) states is what a bare element reads, an example value set by
// attribute or by property reads back, and removing it (or assigning null) restores the default and the bare
// element's whole state. Events: readout and ready bubble out of a shadow root (error does not: it would reach window error handlers); el.readout is frozen.
import { ELEMENTS, WIDGET_TAGS } from '../../web/interface.js';
import { assert, blankPage, eq } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });


test('the registry defines every element of the interface table, each class naming its own tag', async ({ browser, url }) => {
  const { page } = await blankPage(browser, url, 'registry-test');
  const found = await page.evaluate((tags) => tags.map((t) => customElements.get(t)?.tag ?? null), Object.keys(ELEMENTS));
  eq(found, Object.keys(ELEMENTS), 'every tag defined, by a class whose static tag is that tag');
  const observed = await page.evaluate((tags) => Object.fromEntries(tags.map((t) => [t, customElements.get(t).observedAttributes ?? []])), WIDGET_TAGS);
  for (const tag of WIDGET_TAGS) {
    const e = ELEMENTS[tag];
    eq(observed[tag], [...e.attributes, ...e.flags].map((a) => a.name), `${tag}: observes every attribute and flag of the table`);
  }
  await page.close();
});

test('every handle\'s property table (Rust) has the attributes and the defaults the interface table states', async ({ browser, url }) => {
  const { page } = await blankPage(browser, url, 'registry-test');
  const tables = await page.evaluate(async (tags) => {
    const out = {};
    for (const tag of tags) {
      const el = document.createElement(tag);
      document.querySelector('main').append(el);
      await el.ready;
      out[tag] = { props: el._handle.properties(), state: Object.keys(el.state) };
      el.remove();
    }
    return out;
  }, WIDGET_TAGS);
  const parsed = (t) => { try { return JSON.parse(t); } catch { return t; } };
  for (const tag of WIDGET_TAGS) {
    const attrs = ELEMENTS[tag].attributes;
    const { props, state } = tables[tag];
    const names = props.map((p) => p.name);
    eq(attrs.filter((a) => !names.includes(a.name)).map((a) => a.name), [], `${tag}: every attribute is a property of the handle`);
    // The others are what a permalink or an exercise's state sets (q, centres, a camera …); the state's every key is one.
    eq(state.filter((k) => !names.includes(k)), [], `${tag}: every key of the state is a property of the handle`);
    for (const p of props.filter((p) => p.default != null)) {
      const a = attrs.find((a) => a.name === p.name);
      if (a) eq(JSON.stringify(parsed(a.default)), JSON.stringify(parsed(p.default)), `${tag} ${p.name}: the interface's default is the handle's`);
    }
  }
  await page.close();
});

for (const tag of WIDGET_TAGS) {
  test(`${tag}: every attribute is a property; removing it restores the stated default and the bare state`, async ({ browser, url }) => {
    const { page, problems } = await blankPage(browser, url, 'registry-test');
    const e = ELEMENTS[tag];
    const report = await page.evaluate(async ({ tag, attributes, flags }) => {
      const out = [];
      const fail = (m) => out.push(m);
      const parsed = (t) => { try { return JSON.parse(t); } catch { return t; } };
      const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
      const el = document.createElement(tag);
      document.querySelector('main').append(el);
      await el.ready;
      const bareState = JSON.stringify(el.state);
      const proto = Object.getPrototypeOf(el);
      for (const a of [...attributes, ...flags]) {
        let p = proto;
        while (p && !Object.getOwnPropertyDescriptor(p, a.name)) p = Object.getPrototypeOf(p);
        const d = p && Object.getOwnPropertyDescriptor(p, a.name);
        if (!d || !d.get || !d.set) fail(`${a.name}: no accessor property`);
        if (Object.hasOwn(el, a.name)) fail(`${a.name}: an own field of the element shadows the property`);
      }
      for (const a of flags) {
        if (el[a.name] !== false) fail(`${a.name}: a bare element's flag reads ${el[a.name]}`);
        el[a.name] = true;
        if (!el.hasAttribute(a.name) || el[a.name] !== true) fail(`${a.name} = true does not set the attribute`);
        el[a.name] = false;
        if (el.hasAttribute(a.name)) fail(`${a.name} = false does not remove it`);
      }
      for (const a of attributes) {
        const bare = el[a.name];
        const stated = a.default == null || /\s/.test(a.default.trim()) ? undefined : parsed(a.default);
        if (stated !== undefined && !same(bare, stated)) fail(`${a.name}: the table states ${a.default}, a bare element reads ${JSON.stringify(bare)}`);
        if (a.example == null) continue;
        el.setAttribute(a.name, a.example);
        const set = el[a.name];
        if (el.querySelector('.cs-error:not([hidden])')) fail(`${a.name}="${a.example}" refused: ${el.querySelector('.cs-error').textContent}`);
        if (!same(set, parsed(a.example))) fail(`${a.name}="${a.example}" reads back ${JSON.stringify(set)}`);
        el.removeAttribute(a.name);
        if (!same(el[a.name], bare)) fail(`${a.name}: after removal reads ${JSON.stringify(el[a.name])}, a bare element ${JSON.stringify(bare)}`);
        if (JSON.stringify(el.state) !== bareState) fail(`${a.name}: after removal the state is ${JSON.stringify(el.state)}, a bare element's ${bareState}`);
        el[a.name] = parsed(a.example);
        if (el.getAttribute(a.name) == null || !same(el[a.name], parsed(a.example))) fail(`${a.name}: assigning the property does not set the attribute`);
        el[a.name] = null;
        if (el.hasAttribute(a.name) || JSON.stringify(el.state) !== bareState) fail(`${a.name} = null does not restore the default`);
      }
      el.remove();
      return out;
    }, { tag, attributes: e.attributes, flags: e.flags });
    eq(report, [], `${tag}: the interface holds`);
    eq(problems, [], 'no page errors');
    await page.close();
  });
}

test('readout and ready bubble out of a shadow root, error does not; el.readout is a frozen snapshot', async ({ browser, url }) => {
  const { page } = await blankPage(browser, url, 'registry-test');
  const got = await page.evaluate(async () => {
    const host = document.createElement('div');
    document.querySelector('main').append(host);
    const root = host.attachShadow({ mode: 'open' });
    const heard = [];
    for (const type of ['ready', 'readout', 'error']) host.addEventListener(type, (e) => heard.push(`${type}:${e.composedPath()[0].localName}`));
    const el = document.createElement('jacobian-lens');
    root.append(el);
    await el.ready;
    await new Promise((r) => setTimeout(r, 0));
    el.setAttribute('theta1', 'north');
    const r = el.readout;
    let threw = false;
    try {
      'use strict';
      r.q[0] = 99;
    } catch {
      threw = true;
    }
    return { heard: [...new Set(heard)].sort(), frozen: Object.isFrozen(r) && Object.isFrozen(r.q), q0: el.readout.q[0], threw };
  });
  eq(got.heard, ['readout:jacobian-lens', 'ready:jacobian-lens'], 'the events a host outside the shadow root hears (error stays on the element: window error handlers must not take it for a script error)');
  assert(got.frozen, 'the readout and its lists are frozen');
  eq(got.q0, 45, 'a write to the snapshot changes nothing');
  await page.close();
});
