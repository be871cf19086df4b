// Colours and legends. The palette lives in Rust (crates/cspace-wasm/src/draw/palette.rs) and reaches the page as
// custom properties (cspace-palette.css, generated from it): the light set, the dark set under
// prefers-color-scheme: dark, and either set forced by data-cs-theme="light" | "dark" on any ancestor. A widget
// reads the properties it inherits and hands them to its handle, so canvases, legends and controls agree.

let probe = null;

/** A CSS colour as `rgb(…)`/`rgba(…)`, whatever form the author wrote it in (a named colour, hsl(), …). */
function normalise(value) {
  if (!probe) {
    probe = document.createElement('span');
    probe.hidden = true;
    document.body.append(probe);
  }
  probe.style.color = '';
  probe.style.color = value;
  return probe.style.color ? getComputedStyle(probe).color : '';
}

const seen = new WeakMap();

/** Hands every palette property the element inherits to its handle; true when a colour differs from last time. */
export function applyTheme(el, handle, properties) {
  const style = getComputedStyle(el);
  const values = properties.map((prop) => style.getPropertyValue(prop).trim());
  const signature = values.join('|');
  if (seen.get(el) === signature) return false;
  seen.set(el, signature);
  properties.forEach((prop, i) => {
    const raw = values[i];
    if (!raw) return;
    const css = /^#[0-9a-f]{3,8}$/i.test(raw) ? raw : normalise(raw);
    if (css) handle.setColour(prop, css);
  });
  return true;
}

/** Forgets what an element last read, so the next read applies every colour (a new handle starts light). */
export function forgetTheme(el) {
  seen.delete(el);
}

/** Calls `fn` whenever the page's theme may have changed: the system scheme, or a data-cs-theme attribute anywhere
 * (a page that restyles the properties some other way calls the element's `refreshTheme()`). Returns a function
 * that stops listening. */
export function onThemeChange(fn) {
  const media = window.matchMedia?.('(prefers-color-scheme: dark)');
  media?.addEventListener?.('change', fn);
  const observer = new MutationObserver(fn);
  observer.observe(document.documentElement, { attributes: true, subtree: true, attributeFilter: ['data-cs-theme'] });
  return () => {
    media?.removeEventListener?.('change', fn);
    observer.disconnect();
  };
}

/** The legend as swatches: one item per key `{colour, mark, text}`, the swatch coloured by the key's property. */
export function renderLegend(list, keys) {
  const items = keys.map((k) => {
    const li = document.createElement('li');
    const sw = document.createElement('span');
    sw.className = 'cs-sw';
    sw.dataset.mark = k.mark;
    sw.setAttribute('aria-hidden', 'true');
    sw.style.setProperty('--sw', `var(${k.colour})`);
    li.append(sw, document.createTextNode(k.text));
    return li;
  });
  list.replaceChildren(...items);
}

const KEY_NAMES = { ArrowLeft: '←', ArrowRight: '→', ArrowUp: '↑', ArrowDown: '↓', PageUp: 'Page Up', PageDown: 'Page Down' };

/** The keyboard help as a disclosure: "On the workspace: ← → ↑ ↓ move the selected block …", one line per entry
 * of the handle's keys(); canvas k is called names[k]. */
export function keysHelp(help, names) {
  const details = document.createElement('details');
  details.className = 'cs-keys';
  const summary = document.createElement('summary');
  summary.textContent = 'Keyboard';
  const list = document.createElement('ul');
  list.append(...help.map((line) => {
    const li = document.createElement('li');
    const keys = line.keys.map((k) => {
      const kbd = document.createElement('kbd');
      kbd.textContent = KEY_NAMES[k] ?? k;
      return kbd;
    });
    li.append(`On the ${names[line.canvas] ?? 'figure'}: `, ...keys.flatMap((k, i) => (i ? [' ', k] : [k])), ` ${line.does}.`);
    return li;
  }));
  const tab = document.createElement('li');
  tab.textContent = 'Tab moves between the figures and the controls; a focused figure shows what its keys move.';
  list.append(tab);
  details.append(summary, list);
  return details;
}
