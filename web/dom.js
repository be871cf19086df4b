// DOM helpers with no element state (pure enough for node --test with a DOM): create, write in place, diff a box's
// children, and size a canvas for the device pixel ratio. Every element writes its readouts through these.
/** Creates an element with attributes and children (text is always text, never HTML). */
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === false || v == null) continue;
    if (k === 'class') el.className = v;
    else if (k === 'text') el.textContent = v;
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) el.append(c);
  return el;
}

/** Sets an element's text only when it differs: assigning textContent always replaces the text node, so a readout
 * rewritten on every drag step would be shaped and laid out anew even where nothing changed. */
export function setText(el, text) {
  if (el.textContent !== text) el.textContent = text;
}

/** Sets properties (and, for names with a dash, attributes) only where they differ: a write of the same value on
 * every drag step still invalidates style and layout (a range input's value, a button's aria-pressed), which costs
 * a phone milliseconds a step. `update(input, { value: '3', hidden: false, 'aria-pressed': 'true' })`. */
export function update(el, changes) {
  for (const [k, v] of Object.entries(changes)) {
    if (!k.includes('-')) {
      if (el[k] !== v) el[k] = v;
    } else if (el.getAttribute(k) !== String(v)) {
      el.setAttribute(k, String(v));
    }
  }
}

/** Makes `els` the children of `box`, changing only what differs from what is there: where an element has the
 * same shape as its new version (tags and numbers of children), its words and attributes are written in place; a new
 * element costs style and layout objects of its own on every drag step, and loses a reader's place. */
export function syncChildren(box, els) {
  els.forEach((el, i) => {
    const old = box.children[i];
    if (!old) box.append(el);
    else morph(old, el);
  });
  while (box.children.length > els.length) box.lastElementChild.remove();
}

/** Makes `old` equal to `el` (as `isEqualNode` compares), in place where their shapes agree, else by replacing it. */
function morph(old, el) {
  if (old.isEqualNode(el)) return;
  if (old.nodeType !== el.nodeType || old.nodeName !== el.nodeName || old.childNodes.length !== el.childNodes.length) {
    old.replaceWith(el);
  } else if (old.nodeType === Node.TEXT_NODE) {
    old.data = el.data;
  } else {
    for (const at of [...old.attributes]) if (!el.hasAttribute(at.name)) old.removeAttribute(at.name);
    for (const at of el.attributes) if (old.getAttribute(at.name) !== at.value) old.setAttribute(at.name, at.value);
    const kids = [...el.childNodes];
    [...old.childNodes].forEach((c, i) => morph(c, kids[i]));
  }
}

/** Sets a canvas's backing store for its CSS size × devicePixelRatio; returns [w, h, dpr] with w, h in CSS px. */
export function fitCanvas(canvas) {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(canvas.clientWidth));
  const hgt = Math.max(1, Math.round(canvas.clientHeight));
  const bw = Math.round(w * dpr);
  const bh = Math.round(hgt * dpr);
  if (canvas.width !== bw) canvas.width = bw;
  if (canvas.height !== bh) canvas.height = bh;
  return [w, hgt, dpr];
}

/** A pointer event's position in CSS pixels relative to an element. */
export function pointerAt(e, el) {
  const b = el.getBoundingClientRect();
  return [e.clientX - b.left, e.clientY - b.top];
}

/** Fills a picker `<select>` with names (only when they changed) and selects entry k. */
export function syncPicker(select, names, k) {
  const key = JSON.stringify(names);
  if (select._names !== key) {
    select.replaceChildren(...names.map((t, i) => h('option', { value: i, text: t })));
    select._names = key;
  }
  if (select.value !== String(k) && !select.matches(':focus')) select.value = String(k);
}

/** Starts a download of `href` as `name`. */
export function download(href, name) {
  const a = document.createElement('a');
  a.download = name;
  a.href = href;
  a.click();
}
