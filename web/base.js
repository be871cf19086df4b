// The element contract every widget follows: `ready`, `readout`, `readout`/`error` events, a visible error box,
// attributes that configure, properties that reflect, and `destroy()` on removal (wasm freed, listeners removed).
import { loadWasm, hasCrashed, onCrash, noteTrap } from './wasm.js';
import { applyTheme, forgetTheme, keysHelp, onThemeChange, renderLegend } from './theme.js';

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

/** Properties that read the readout and set the attribute of the same name (strings as they are, anything else as
 * JSON): `reflect(Cls, { theta: 'theta', theta1: (r) => r.q[0] })`. Setting validates, like the attribute. */
export function reflect(cls, props) {
  for (const [name, read] of Object.entries(props)) {
    Object.defineProperty(cls.prototype, name, {
      configurable: true,
      get() {
        const r = this._readout;
        return r ? (typeof read === 'function' ? read(r, this) : r[read] ?? null) : null;
      },
      set(v) {
        this.setAttribute(name, typeof v === 'string' ? v : JSON.stringify(v));
      },
    });
  }
}

/** A `scene` property for a widget with a Workbench scene: the scene as an object in the scene format; setting it
 * validates and replaces the scene (a refused one shows in the error box). */
export function sceneProperty(cls) {
  Object.defineProperty(cls.prototype, 'scene', {
    configurable: true,
    get() {
      return this._handle ? this.linkState().scene : null;
    },
    set(obj) {
      if (!this._handle) return;
      this.clearError();
      this.guard(() => this.setProperty('scene', obj));
      this.layoutAndPaint();
    },
  });
}

/** Formats a number for readouts. */
import { fmt } from './format.js';

export { fmt };

/** The keys a focused canvas hands to its widget (the widget says whether it used one). */
export const KEYS = new Set(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Home', 'End', 'PageUp', 'PageDown', 'n', 'N']);

export class CspaceElement extends HTMLElement {
  /** The attributes an element observes, in the order they are applied; each sets the handle's property of the
   * same name (`handle.set(name, text)`), which validates it. Subclasses override. */
  static get attrs() {
    return [];
  }

  static get observedAttributes() {
    return this.attrs;
  }

  constructor() {
    super();
    this._readout = null;
    this._handle = null;
    this._abort = null;
    this._built = false;
    this.ready = new Promise((resolve, reject) => {
      this._resolveReady = resolve;
      this._rejectReady = reject;
    });
    this.ready.catch(() => {});
  }

  /** The widget's numbers (a plain object, camelCase keys), or null before the first readout. */
  get readout() {
    return this._readout;
  }

  connectedCallback() {
    if (this._abort) return;
    this._abort = new AbortController();
    const signal = this._abort.signal;
    this.classList.add('cspace-widget');
    if (!this._built) {
      this.hideFallback();
      this.build();
      // The error box sits at the top of the widget, where a refusal cannot be missed.
      if (this.errorBox) this.prepend(this.errorBox);
      this.makeAccessible();
      this._built = true;
    }
    this._offCrash = onCrash(() => this.showCrash());
    this._resize = new ResizeObserver(() => {
      // A canvas that changes size mid-drag ends the drag (the readout growing a line does not).
      const d = this._drag;
      if (d && (d.canvas.clientWidth !== d.w || d.canvas.clientHeight !== d.h)) this.endDrag();
      this.layoutAndPaint();
    });
    this._resize.observe(this);
    loadWasm()
      .then((wasm) => {
        if (signal.aborted) return;
        this.wasm = wasm;
        this._mounting = true;
        this.guard(() => this.mount(wasm));
        this._mounting = false;
        this.addResetButton();
        if (!this._handle) throw new Error(this._lastError || 'the widget could not start');
        forgetTheme(this);
        this.readTheme();
        this.addKeysHelp();
        const offTheme = onThemeChange(() => this.readTheme() && this.repaint());
        signal.addEventListener('abort', offTheme);
        this.noteWrittenState();
        this.restoreFromLink();
        this.settleAnnouncements();
        this.layoutAndPaint();
        this._resolveReady(this);
      })
      .catch((e) => {
        this.fail(e);
        this._rejectReady(e);
      });
    if (hasCrashed()) this.showCrash();
  }

  /** The attribute policy, one place for every widget: a changed attribute is set on the handle (a bad value
   * shows its message and keeps the previous state), then the widget repaints. Setting a value again re-applies it;
   * removing it restores the property's default. */
  attributeChangedCallback(name, old, value) {
    if (!this._handle) return;
    this.clearError();
    if (this.applyAttr(name, value)) this.afterAttr?.(name);
    this.layoutAndPaint();
  }

  /** Sets one property from attribute text (absent: `null`); a refusal is reported. True when it was accepted. */
  applyAttr(name, value) {
    return this.guard(() => {
      this._handle.set(name, value ?? undefined);
      return true;
    }) === true;
  }

  /** Applies every attribute present (of `names`, by default all), in order. */
  applyAttrs(names = this.constructor.attrs) {
    for (const name of names) {
      if (this.hasAttribute(name)) this.applyAttr(name, this.getAttribute(name));
    }
  }

  /** Sets a property from code (a control, a permalink, `el.state`): strings as they are, anything else as JSON. */
  setProperty(name, value) {
    this._handle.set(name, typeof value === 'string' ? value : JSON.stringify(value));
  }

  /** The state a permalink carries: the handle's properties and their values. */
  linkState() {
    return JSON.parse(this._handle.state());
  }

  /** Restores a permalink's state, property by property (a bad one stops with its message). */
  applyLinkState(state) {
    for (const [name, value] of Object.entries(state)) this.setProperty(name, value);
  }

  /** Where a world point (metres) is on the first canvas, in CSS pixels relative to the canvas. */
  worldToScreen(x, y) {
    return this._handle ? Array.from(this._handle.toScreen(0, x, y)) : null;
  }

  /** Where a configuration (degrees) is on the chart (the second canvas), in CSS pixels relative to it. */
  chartToScreen(d1, d2) {
    return this._handle ? Array.from(this._handle.toScreen(1, d1, d2)) : null;
  }

  disconnectedCallback() {
    this.destroy();
  }

  /** Frees the wasm handle and removes every listener; the element can be connected again. */
  destroy() {
    this._abort?.abort();
    this._abort = null;
    this._resize?.disconnect();
    this._resize = null;
    this._offCrash?.();
    if (this._raf) cancelAnimationFrame(this._raf);
    this._raf = 0;
    cancelAnimationFrame(this._refineRaf);
    this._refineRaf = 0;
    this.stopLoop?.();
    try {
      this._handle?.free();
    } catch (e) {
      noteTrap(e);
    }
    this._handle = null;
  }

  /** The AbortSignal that removes this mount's listeners. */
  get signal() {
    return this._abort?.signal;
  }

  listen(target, type, fn, opts = {}) {
    target.addEventListener(type, fn, { ...opts, signal: this.signal });
  }

  /** Runs `fn`; a thrown error becomes the element's error (and a trap the page's crash card). Returns fn's value. */
  guard(fn) {
    if (hasCrashed()) return undefined;
    try {
      return fn();
    } catch (e) {
      if (noteTrap(e)) return undefined;
      this.fail(e);
      return undefined;
    }
  }

  /** Shows a message in the error box and dispatches `error`; the previous valid state stays. */
  fail(e) {
    let message = (e && e.message) || String(e);
    // A bad attribute at start-up: say what the widget shows instead.
    if (this._mounting && this._handle && this.fallbackNote) message += ` The widget shows ${this.fallbackNote} instead.`;
    this._lastError = message;
    if (this.errorBox) {
      const dismiss = h('button', { type: 'button', class: 'cs-dismiss', 'aria-label': 'Dismiss this message' });
      dismiss.addEventListener('click', () => this.clearError());
      this.errorBox.replaceChildren(h('span', { text: message }), dismiss);
      // During a drag it floats over the top, so that no canvas moves under the pointer; it settles on release.
      this.errorBox.classList.toggle('cs-floating', !!this._drag);
      this.errorBox.hidden = false;
    }
    this.dispatchEvent(new CustomEvent('error', { detail: { message }, bubbles: false }));
  }

  clearError() {
    if (this.errorBox) this.errorBox.hidden = true;
  }

  showCrash() {
    if (this.querySelector('.cs-crash')) return;
    this.append(h('div', { class: 'cs-crash', role: 'alert', text: 'This widget crashed — reload the page to start it again.' }));
  }

  /** Screen readers: each canvas is an application (the arrow keys reach the widget, not browse mode) named by its
   * current text alternative and described by how to operate it; one polite live region says what changed once
   * input settles. */
  makeAccessible() {
    const uid = Math.random().toString(36).slice(2, 8);
    this.canvases.forEach((c, k) => {
      c.setAttribute('role', 'application');
      c.setAttribute('aria-roledescription', 'interactive figure');
      const how = h('p', { id: `cs-how-${uid}-${k}`, class: 'cs-vh', text: c.dataset.how ?? '' });
      c.after(how);
      c.setAttribute('aria-describedby', how.id);
    });
    this._say = h('p', { class: 'cs-vh cs-say', 'aria-live': 'polite' });
    this.append(this._say);
  }

  /** Names each canvas by what it shows now (`canvasTexts(readout)` of the element), when that changed. */
  updateCanvasTexts(r) {
    const texts = this.canvasTexts?.(r) ?? [];
    this.canvases.forEach((c, k) => {
      if (texts[k] && c.getAttribute('aria-label') !== texts[k]) c.setAttribute('aria-label', texts[k]);
    });
  }

  /** After the readout settles (half a second after the last change the reader made, never while playing or
   * hovering), the live region says the sentences of the readout that changed since it last spoke, at most two. */
  scheduleAnnouncement() {
    // The first readout is what the page says when it opens: the baseline, never announced.
    if (!this._announced?.length) return this.settleAnnouncements();
    if (this._quiet || this._playing) return;
    clearTimeout(this._sayTimer);
    this._sayTimer = setTimeout(() => {
      if (!this._say) return;
      const now = this.spokenSentences();
      const before = new Set(this._announced);
      this._announced = now;
      const fresh = now.filter((t) => !before.has(t)).slice(0, 2);
      if (fresh.length) this._say.textContent = fresh.join(' ');
    }, 500);
  }

  /** The readout's sentences a screen reader may hear (not the hover's). */
  spokenSentences() {
    this.flushSentences();
    return [...(this.readoutBox?.querySelectorAll('p:not([data-quiet])') ?? [])].map((p) => p.textContent);
  }

  /** What the readout says now becomes what the live region compares with (the page as it opened, a permalink
   * restored): nothing is announced for it. */
  settleAnnouncements() {
    clearTimeout(this._sayTimer);
    this._announced = this.spokenSentences();
  }

  /** Sliders for θ1 and θ2 (native range inputs: the slider role, a value in words): a keyboard, screen-reader and
   * touch way to set the configuration. Returns the group to place among the controls. */
  buildAngleSliders() {
    const uid = Math.random().toString(36).slice(2, 8);
    this._angles = [1, 2].map((i) => h('input', { type: 'range', min: -180, max: 180, step: 1, id: `cs-th${i}-${uid}`, class: 'cs-angle' }));
    return h('span', { class: 'cs-angles', role: 'group', 'aria-label': 'Joint angles' },
      ...this._angles.flatMap((inp, i) => [h('label', { for: inp.id, text: `θ${i + 1} ` }), inp]));
  }

  /** Wires the angle sliders: `set(θ1, θ2)` in degrees. */
  wireAngleSliders(set) {
    for (const inp of this._angles ?? []) {
      this.listen(inp, 'input', () => set(Number(this._angles[0].value), Number(this._angles[1].value)));
    }
  }

  /** Shows q on the angle sliders, with a value in words such as "θ1 45°, collides: link 2 meets block". */
  syncAngles(q, state) {
    (this._angles ?? []).forEach((inp, i) => {
      const v = String(Math.round(q[i]));
      if (inp.value !== v) inp.value = v;
      inp.setAttribute('aria-valuetext', `θ${i + 1} ${fmt(q[i], 0)}°, ${state}`);
    });
  }

  /** Creates the handle in its default state, applies the attributes, and wires the element's events. */
  mount(wasm) {
    this._handle = this.createHandle(wasm);
    this.applyAttrs();
    this.wire();
    this.wireChange();
    this.keepOwnKeys();
    this.afterMount?.();
  }

  /** One `change` event (bubbling, detail: the readout) for each edit the reader commits: a drag's end, a key, a
   * control's change. The controls' own change events stop at the widget, so a page hears the widget, not its
   * inputs; `readout` still fires on every step. */
  wireChange() {
    this.listen(this, 'change', (e) => {
      if (e.target === this) return;
      e.stopPropagation();
      this.emitChange();
    });
  }

  /** The keys a control of the widget uses (a slider's arrows, a canvas's moves) stop at the widget: a host page's
   * shortcuts (mdBook turns the page on ← and →, from anywhere) must not act on them as well. */
  keepOwnKeys() {
    this.listen(this, 'keydown', (e) => {
      if (!KEYS.has(e.key) || e.ctrlKey || e.metaKey || e.altKey) return;
      const t = e.target;
      if (e.defaultPrevented || t.matches?.('input, select, textarea, canvas, [role="slider"]')) e.stopPropagation();
    });
  }

  emitChange() {
    queueMicrotask(() => this.dispatchEvent(new CustomEvent('change', { bubbles: true, detail: this._readout })));
  }

  /** The widget's state in the permalink's format (property → value, e.g. {"q": [90, 57]}); null before ready.
   * Setting it applies each property as an attribute would (a refused one shows in the error box, and what was
   * applied before it stays). */
  get state() {
    return this._handle ? this.linkState() : null;
  }
  set state(obj) {
    if (!this._handle) return;
    this.clearError();
    this.guard(() => this.applyLinkState(obj && typeof obj === 'object' ? obj : JSON.parse(String(obj))));
    this.layoutAndPaint();
  }

  /** A Reset button at the end of the widget's controls (not a panel's own, `.cs-local`), once. */
  addResetButton() {
    const controls = this.querySelector('.cs-controls:not(.cs-local)');
    if (!controls || this._resetBtn) return;
    this._resetBtn = h('button', { type: 'button', class: 'cs-reset', text: 'Reset',
      title: 'Back to the state this figure was written with (and off the page address).' });
    this.listen(this._resetBtn, 'click', () => this.reset());
    this._svgBtn = h('button', { type: 'button', class: 'cs-save-svg', text: 'Save SVG',
      title: 'The figure as vectors, for print and PDF (Save PNG keeps the screen image).' });
    this.listen(this._svgBtn, 'click', () => this.saveSvg());
    controls.querySelector('.cs-save')?.after(this._svgBtn) ?? controls.append(this._svgBtn);
    controls.append(this._resetBtn);
  }

  /** Back to the state the attributes describe: a fresh handle with the attributes applied, the look kept, and
   * this widget's part of the permalink removed. */
  reset() {
    if (!this._handle || !this.wasm) return;
    this.stopLoop?.();
    this.guard(() => {
      const fresh = this.createHandle(this.wasm);
      const old = this._handle;
      this._handle = fresh;
      old.free();
      this.clearError();
      this.applyAttrs();
      this.afterMount?.();
      forgetTheme(this);
      this.readTheme();
      this._handle.setTermFocus(document.documentElement.dataset.csFocus || '');
    });
    this._resetting = true;
    this.layoutAndPaint();
    this._resetting = false;
    this.noteWrittenState();
    this.forgetLink();
    this.dispatchEvent(new CustomEvent('reset'));
  }

  /** Remembers the state the attributes describe, which the page address never needs to carry. */
  noteWrittenState() {
    this._writtenState = this._handle && this.linkState ? JSON.stringify(this.linkState()) : null;
  }

  /** Removes this widget's key from the URL fragment (and any pending write of it). */
  forgetLink() {
    clearTimeout(this._linkTimer);
    const parts = CspaceElement.readFragment();
    if (!parts.delete(this.linkKey)) return;
    const hash = [...parts].map(([k, v]) => `${encodeURIComponent(k)}=${v}`).join('&');
    history.replaceState(null, '', `${location.pathname}${location.search}${hash ? `#${hash}` : ''}`);
  }

  /** The keyboard help, once, after the controls (or at the end). */
  addKeysHelp() {
    if (this._keysHelp) return;
    this._keysHelp = keysHelp(this._handle.keys(), this.canvasNames ?? []);
    const controls = this.querySelector('.cs-controls:not(.cs-local)');
    if (controls) controls.after(this._keysHelp);
    else this.append(this._keysHelp);
  }

  /** Re-reads the theme's colours and repaints: for pages that restyle `--cs-…` properties themselves. */
  refreshTheme() {
    if (this.readTheme()) this.repaint();
  }

  /** Reads the palette's custom properties this element inherits into its handle; true when a colour changed. */
  readTheme() {
    return !!this._handle && this.guard(() => applyTheme(this, this._handle, this.wasm.colourProperties())) === true;
  }

  /** The legend under the figures, rebuilt only when the keys changed. */
  updateLegend() {
    const keys = this._handle.legend();
    const json = JSON.stringify(keys);
    if (json === this._legendJson) return;
    this._legendJson = json;
    if (!this._legend) {
      this._legend = h('ul', { class: 'cs-legend', 'aria-label': 'What the colours mean' });
      (this.querySelector('.cs-figs') ?? this.firstElementChild)?.after(this._legend);
    }
    renderLegend(this._legend, keys);
  }

  /** Work a drag step left for later (the widget's `refinePending(readout)` says there is some: the planner's
   * strip, the T³ component counts): one `refine` action per animation frame once the pointer has rested a frame
   * (a frame with a drag step in it does only the step), until there is none. The canvases are repainted only
   * when the action says the picture changed; the readout is published either way. */
  refineLater() {
    if (this._refineRaf) return;
    this._refineRaf = requestAnimationFrame(() => {
      this._refineRaf = 0;
      if (!this._handle) return;
      if (performance.now() - (this._editedAt ?? 0) < 12) return this.refineLater();
      this.quietly(() => this.guard(() => {
        if (this._handle.act('refine', [])) this.repaint();
        else this.publish(this._handle.readout());
      }));
      if (this.refinePending?.(this._readout)) this.refineLater();
    });
  }

  /** Publishes a new readout: DOM text and a `readout` event (and, with `permalink`, the URL fragment). */
  publish(readout) {
    this._readout = readout;
    if (this.refinePending?.(readout)) this.refineLater();
    this.whenInView('legend', () => this.updateLegend());
    this.renderReadout(readout);
    this.whenInView('readout', () => this.flushSentences());
    this.updateCanvasTexts(readout);
    this.scheduleAnnouncement();
    this.dispatchEvent(new CustomEvent('readout', { detail: readout }));
    if (this.hasAttribute('permalink') && this.linkState && !this._resetting) {
      clearTimeout(this._linkTimer);
      this._linkTimer = setTimeout(() => this.writeLink(), 250);
    }
  }

  /** The key of this widget in the URL fragment: its id (or its tag name). */
  get linkKey() {
    return this.id || this.localName;
  }

  /** Permalinks (opt-in with the `permalink` attribute): `#key=<JSON>&key2=…`, written with replaceState. */
  static readFragment() {
    const out = new Map();
    for (const part of location.hash.replace(/^#/, '').split('&')) {
      const eq = part.indexOf('=');
      if (eq > 0) out.set(decodeURIComponent(part.slice(0, eq)), part.slice(eq + 1));
    }
    return out;
  }

  writeLink() {
    if (!this._handle || !this.linkState) return;
    const state = JSON.stringify(this.linkState());
    // The address carries changes only: back in the written state (a hover, an undo by hand), the key goes.
    if (state === this._writtenState) return this.forgetLink();
    const parts = CspaceElement.readFragment();
    parts.set(this.linkKey, encodeURIComponent(state));
    const hash = [...parts].map(([k, v]) => `${encodeURIComponent(k)}=${v}`).join('&');
    history.replaceState(null, '', `${location.pathname}${location.search}#${hash}`);
  }

  /** Restores the state a permalink carries; a bad fragment is reported like any bad input. */
  restoreFromLink() {
    if (!this.hasAttribute('permalink') || !this.applyLinkState) return;
    const raw = CspaceElement.readFragment().get(this.linkKey);
    if (!raw) return;
    this.guard(() => {
      let state;
      try {
        state = JSON.parse(decodeURIComponent(raw));
      } catch {
        throw new Error(`the link's state for "${this.linkKey}" is not valid JSON; the widget kept its own state`);
      }
      if (!state || typeof state !== 'object') throw new Error(`the link's state for "${this.linkKey}" is not an object`);
      this.applyLinkState(state);
    });
  }

  /** The widget's canvases, in the order its handle's `resize()` and `paint()` take them. */
  get canvases() {
    return [];
  }

  /** Sizes every canvas for the device pixel ratio and tells the handle (CSS sizes, then the ratio). */
  layout() {
    const fits = this.canvases.map((c) => CspaceElement.fitCanvas(c));
    this._handle.resize(new Float64Array(fits.flatMap(([w, hgt]) => [w, hgt])), fits[0]?.[2] ?? 1);
  }

  /** Paints every canvas through the handle and publishes its readout. While a drag is in progress a canvas
   * wholly outside the viewport waits (on a phone most of a tall widget is off screen while a finger holds a
   * handle), as the sentences and the legend do: a scroll that brings it in paints it (`updateArrived`), and the
   * drag's end paints every canvas. */
  repaint() {
    if (!this._handle) return;
    this.guard(() => {
      this.canvases.forEach((c, k) => this.whenInView(k, () => this._handle.paintCanvas(k, c.getContext('2d'))));
      this.publish(this._handle.readout());
    });
  }

  /** What lies wholly outside the viewport: the indices of such canvases, 'readout' for the readout box and
   * 'legend' for the legend. */
  partsAway() {
    const [w, hgt] = [window.innerWidth, window.innerHeight];
    const outside = (el) => {
      const b = el.getBoundingClientRect();
      return b.bottom <= 0 || b.top >= hgt || b.right <= 0 || b.left >= w;
    };
    const away = new Set();
    this.canvases.forEach((c, k) => outside(c) && away.add(k));
    if (this.readoutBox && outside(this.readoutBox)) away.add('readout');
    if (this._legend && outside(this._legend)) away.add('legend');
    return away;
  }

  /** Brings part k (a canvas index, 'readout' or 'legend') up to date with `fn`, or, while a drag leaves it off
   * screen, marks it to be brought up to date later. */
  whenInView(k, fn) {
    if (this._drag?.away.has(k)) this._drag.stale.add(k);
    else fn();
  }

  /** A scroll during a drag: what is off screen now is what waits from here on, and the waiting canvases, sentences
   * and legend that came into view are brought up to date. */
  updateArrived() {
    const d = this._drag;
    if (!d) return;
    d.away = this.partsAway();
    const arrived = [...d.stale].filter((k) => !d.away.has(k));
    arrived.forEach((k) => d.stale.delete(k));
    this.guard(() => arrived.forEach((k) => {
      if (k === 'readout') this.flushSentences();
      else if (k === 'legend') this.updateLegend();
      else this._handle.paintCanvas(k, this.canvases[k].getContext('2d'));
    }));
  }

  /** The readout's new sentences (`make()` builds their elements), which `publish` writes into the readout box.
   * While a drag holds a handle and the box is wholly off screen they wait, since each rewrite costs the page a
   * layout: they are built and written when the box comes into view, before an announcement reads them, and when
   * the drag ends. */
  writeSentences(make) {
    this._sentences = make;
  }

  flushSentences() {
    if (this._sentences) syncChildren(this.readoutBox, this._sentences());
    this._sentences = null;
  }

  /** Runs a handle call and repaints unless it reports no change (returns false). */
  act(fn) {
    this.guard(() => {
      if (fn(this._handle) !== false) this.repaint();
    });
  }

  /** An edit that may be refused (a drag step, a key): the refusal shows its message and the last valid state
   * stays; the next accepted edit clears it. */
  edit(fn) {
    this.guard(() => {
      let changed;
      try {
        changed = fn(this._handle);
      } catch (e) {
        if (e instanceof WebAssembly.RuntimeError) throw e;
        this._refused = true;
        this.fail(e);
        return;
      }
      if (changed && this._refused) {
        this._refused = false;
        this.clearError();
      }
      if (changed !== false) this.repaint();
    });
    // When the last step ended: refineLater waits for a frame without one.
    this._editedAt = performance.now();
  }

  /** One drag controller and one key map for every canvas of every widget. A mouse or pen that goes down on
   * something draggable drags it (listening on the document, so the drag survives leaving the canvas); elsewhere it
   * hovers, and a click acts (the chart sets the configuration). A finger drags only what `hit` says is draggable:
   * any other touch scrolls or zooms the page, and a tap (a touch that barely moves) acts as a click. A second
   * finger, a pointercancel, a lost focus or a resize ends a drag cleanly. `onGrab(k, what)` lets an element react. */
  wireCanvases() {
    this.canvases.forEach((canvas, k) => {
      const at = (e) => CspaceElement.pointerAt(e, canvas);
      this.listen(canvas, 'pointerdown', (e) => {
        const touch = e.pointerType === 'touch';
        if (this._drag || (touch && this._touches?.size)) {
          this.endDrag();
          this._tap = null;
          this._touches?.add(e.pointerId);
          return;
        }
        const [x, y] = at(e);
        if (touch) {
          (this._touches ??= new Set()).add(e.pointerId);
          if (!this.guard(() => this._handle.hit(k, x, y))) {
            this._tap = { k, x, y, id: e.pointerId };
            return;
          }
        }
        this.grab(k, canvas, x, y, e);
      });
      // A touch that starts on a handle must not scroll: cancel its touchstart (the pointerdown came first).
      this.listen(canvas, 'touchstart', (e) => this._drag && e.cancelable && e.preventDefault(), { passive: false });
      this.listen(canvas, 'touchmove', (e) => this._drag && e.cancelable && e.preventDefault(), { passive: false });
      this.listen(canvas, 'pointermove', (e) => {
        if (this._drag || e.pointerType === 'touch') return;
        const [x, y] = at(e);
        this.quietly(() => this.act((m) => m.pointerMove(k, x, y)));
      });
      this.listen(canvas, 'pointerup', (e) => {
        const tap = this._tap;
        if (!tap || tap.id !== e.pointerId) return;
        this._tap = null;
        const [x, y] = at(e);
        if (Math.hypot(x - tap.x, y - tap.y) > 10) return;
        this.guard(() => this._handle.pointerDown(k, x, y));
        this.act((m) => m.release());
      });
      this.listen(canvas, 'pointerleave', (e) => e.pointerType !== 'touch' && !this._drag && this.quietly(() => this.act((m) => m.pointerLeave(k))));
      this.listen(canvas, 'keydown', (e) => {
        if (!KEYS.has(e.key) || e.ctrlKey || e.metaKey || e.altKey) return;
        let used = false;
        this.edit((m) => (used = m.key(k, e.key, e.shiftKey)));
        if (used) {
          e.preventDefault();
          this.emitChange();
        }
      });
      this.listen(canvas, 'focus', () => this.act((m) => m.setKeyboardFocus(k, true)));
      this.listen(canvas, 'blur', () => this.act((m) => m.setKeyboardFocus(k, false)));
    });
    this.listen(document, 'pointermove', (e) => {
      if (!this._drag || e.pointerId !== this._drag.id) return;
      // The canvas's box is read on every move: content above it can change height during a drag (no scroll event
      // says so), and a stale box would put the pointer somewhere else.
      const [x, y] = CspaceElement.pointerAt(e, this._drag.canvas);
      this.edit((m) => m.pointerMove(this._drag.k, x, y));
    });
    const up = (e) => {
      this._touches?.delete(e.pointerId);
      if (this._tap?.id === e.pointerId && e.type === 'pointercancel') this._tap = null;
      if (this._drag?.id === e.pointerId) this.endDrag();
    };
    this.listen(document, 'pointerup', up);
    this.listen(document, 'pointercancel', up);
    // A second finger anywhere on the page ends a drag (the first finger's own pointerdown was on the canvas).
    this.listen(document, 'pointerdown', (e) => {
      if (this._drag && e.pointerId !== this._drag.id) this.endDrag();
    });
    this.listen(window, 'blur', () => this.endDrag());
    this.listen(document, 'scroll', () => this.updateArrived(), { capture: true, passive: true });
  }

  /** A pointer went down on canvas k at (x, y): the handle decides what it grabbed. */
  grab(k, canvas, x, y, e) {
    const grabbed = this.guard(() => this._handle.pointerDown(k, x, y));
    if (grabbed && grabbed !== 'none') {
      e.preventDefault();
      canvas.focus({ preventScroll: true });
      this._drag = { k, canvas, id: e.pointerId, w: canvas.clientWidth, h: canvas.clientHeight, away: this.partsAway(), stale: new Set() };
      this.onGrab?.(k, grabbed);
    }
    this.repaint();
  }

  /** Ends the drag in progress, if any, leaving the last valid state. */
  endDrag() {
    const d = this._drag;
    if (!d) return;
    this._drag = null;
    this.errorBox?.classList.remove('cs-floating');
    // What waited off screen is brought up to date even when the release itself changes nothing.
    this.act((m) => m.release() || d.stale.size > 0);
    this.emitChange();
  }

  /** Runs `fn` without a screen-reader announcement (hover, play): what changes is not the reader's doing. */
  quietly(fn) {
    this._quiet = (this._quiet ?? 0) + 1;
    try {
      return fn();
    } finally {
      this._quiet--;
    }
  }

  /** Sets the term focus ("cobstacle", "robot", "obstacle" or "") and repaints: page-level cross-highlighting. */
  setFocusRole(role) {
    this.guard(() => {
      this._handle?.setTermFocus(role);
      this.repaint();
    });
  }

  /** Fills a picker `<select>` with names (only when they changed) and selects entry k. */
  static syncPicker(select, names, k) {
    const key = JSON.stringify(names);
    if (select._names !== key) {
      select.replaceChildren(...names.map((t, i) => h('option', { value: i, text: t })));
      select._names = key;
    }
    if (select.value !== String(k) && !select.matches(':focus')) select.value = String(k);
  }

  /** A pointer event's position in CSS pixels relative to an element. */
  static pointerAt(e, el) {
    const b = el.getBoundingClientRect();
    return [e.clientX - b.left, e.clientY - b.top];
  }

  /** Sizes canvases for the device pixel ratio and repaints. */
  layoutAndPaint() {
    if (!this._handle) return;
    this.guard(() => {
      this.layout();
      this.repaint();
    });
  }

  /** Sets a canvas's backing store for its CSS size × devicePixelRatio; returns [w, h] in CSS px. */
  static fitCanvas(canvas) {
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth));
    const hgt = Math.max(1, Math.round(canvas.clientHeight));
    const bw = Math.round(w * dpr);
    const bh = Math.round(hgt * dpr);
    if (canvas.width !== bw) canvas.width = bw;
    if (canvas.height !== bh) canvas.height = bh;
    return [w, hgt, dpr];
  }

  /** Saves a canvas as a PNG download. */
  /** What an author put inside the element (an image, a sentence for readers without JavaScript) showed until now;
   * it stays in the document, hidden, once the widget is built. */
  hideFallback() {
    const kids = [...this.childNodes].filter((n) => n.nodeType === Node.ELEMENT_NODE || n.textContent.trim());
    if (!kids.length) return;
    const box = h('div', { class: 'cs-fallback', hidden: true });
    box.append(...kids);
    this.append(box);
  }

  /** The file name figures are saved under, without the extension. */
  get figureName() {
    return this.id || this.localName;
  }

  /** The canvases a figure shows (Save PNG, Save SVG, print): all of them, unless an element hides a panel. */
  get figureCanvases() {
    return this.canvases;
  }

  /** Draws canvas c of the figure at x (an element with a layer under a canvas draws both). */
  drawPanel(ctx, c, x) {
    ctx.drawImage(c, x, 0);
  }

  /** Save PNG: every panel of the widget side by side in one image, at the screen's resolution. */
  savePng() {
    const gap = Math.round(16 * (window.devicePixelRatio || 1));
    const cs = this.figureCanvases;
    const out = h('canvas', { width: cs.reduce((w, c) => w + c.width, 0) + gap * (cs.length - 1), height: Math.max(...cs.map((c) => c.height)) });
    const ctx = out.getContext('2d');
    let x = 0;
    for (const c of cs) {
      this.drawPanel(ctx, c, x);
      x += c.width + gap;
    }
    CspaceElement.download(out.toDataURL('image/png'), `${this.figureName}.png`);
  }

  /** Save SVG: the same panels as vectors, drawn by the same painters (for print and PDF). */
  saveSvg() {
    this.guard(() => {
      const svg = this._handle.figure(this.figureCanvases.length, this.figureCanvases[0].getContext('2d'));
      const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
      CspaceElement.download(url, `${this.figureName}.svg`);
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    });
  }

  static download(href, name) {
    const a = document.createElement('a');
    a.download = name;
    a.href = href;
    a.click();
  }
}

/** Says what focusing a term does: each term is described by a hidden note (aria-describedby) and a tooltip. */
function describeTerms(roles) {
  const words = { cobstacle: 'C-obstacles', robot: 'robots', obstacle: 'obstacles' };
  const describe = () => {
    for (const role of roles) {
      const text = `Highlights the ${words[role]} in every figure on this page and mutes the rest, while hovered or focused.`;
      let note = document.getElementById(`cs-term-${role}`);
      if (!note) {
        note = h('p', { id: `cs-term-${role}`, hidden: true, text });
        document.body.append(note);
      }
      for (const t of document.querySelectorAll(`.term-${role}`)) {
        if (!t.hasAttribute('aria-describedby')) t.setAttribute('aria-describedby', note.id);
        if (!t.hasAttribute('title')) t.setAttribute('title', text);
      }
    }
  };
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', describe, { once: true });
  else describe();
}

/** Page-level cross-highlighting: hovering a term marked term-cobstacle / term-robot / term-obstacle mutes the
 * other roles in every widget. */
export function installTermHighlighting() {
  if (window.__cspaceTerms) return;
  window.__cspaceTerms = true;
  const roles = ['cobstacle', 'robot', 'obstacle'];
  const roleOf = (el) => {
    const t = el?.closest?.('.term-cobstacle, .term-robot, .term-obstacle');
    return t ? roles.find((r) => t.classList.contains(`term-${r}`)) : null;
  };
  describeTerms(roles);
  const set = (role) => {
    document.documentElement.dataset.csFocus = role || '';
    for (const w of document.querySelectorAll('.cspace-widget')) w.setFocusRole?.(role || '');
  };
  document.addEventListener('pointerover', (e) => {
    const r = roleOf(e.target);
    if (r) set(r);
  });
  document.addEventListener('pointerout', (e) => {
    if (roleOf(e.target) && !roleOf(e.relatedTarget)) set('');
  });
  document.addEventListener('focusin', (e) => {
    const r = roleOf(e.target);
    if (r) set(r);
  });
  document.addEventListener('focusout', (e) => {
    if (roleOf(e.target)) set('');
  });
}
