// The element contract every widget follows: `ready` (a promise and an event), `readout`, `readout`/`change`/
// `error`/`reset` events, a visible error box, attributes that configure, properties that reflect, and `destroy()`
// on removal (wasm freed, listeners removed). The concerns beside the lifecycle live in their own modules and are
// installed on the class at the end of this file: drag.js (pointer, touch, keys), permalink.js, announce.js
// (screen readers), chrome.js (error box, buttons, legend, saved figures), angles.js (θ sliders), frames.js (the
// page's one animation loop), history.js (Undo, Redo), jobs.js (work too long for a frame, in a Worker); dom.js
// and terms.js hold what needs no element.
//
// What a widget's element provides (the hooks this base calls):
//   required  build()                  its DOM: canvases, controls, `readoutBox`, `errorBox`
//             createHandle(wasm)       its wasm handle in the default state (the attributes are applied after)
//             wire()                   its controls' listeners (this.listen, so destroy() removes them)
//             get canvases()           its canvases, in the order the handle's resize() and paint() take them
//             renderReadout(r)         writes the readout into its controls and, via writeSentences(), its text
//             readoutBox, errorBox     the two boxes build() made
//   optional  afterAttr(name)          after one attribute was applied (a new preset re-applies the others)
//             afterMount()             after mount and after Reset (WebGL, autoplay)
//             canvasTexts(r)           each canvas's text alternative for readout r
//             onGrab(k, what)          a drag began on canvas k
//             refinePending(r)         whether readout r left deferred work (refineLater serves it)
//             stopLoop()               stop a play loop (Reset, destroy)
//             canvasNames              what the keyboard help calls each canvas
//             fallbackNote             what a bad preset or scene leaves on screen, in words
//             figureCanvases, drawPanel(ctx, c, x)   what Save PNG draws
import { loadWasm, hasCrashed, onCrash, noteTrap } from './wasm.js';
import { forgetTheme, onThemeChange } from './theme.js';
import { fitCanvas } from './dom.js';
import { fmt } from './format.js';
import { AngleMethods } from './angles.js';
import { AnnounceMethods } from './announce.js';
import { ChromeMethods } from './chrome.js';
import { DragMethods, KEYS } from './drag.js';
import { PermalinkMethods } from './permalink.js';
import { AnimationMethods } from './frames.js';
import { HistoryMethods } from './history.js';
import { JobMethods } from './jobs.js';
import { takeTurn } from './starts.js';
import { ELEMENTS } from './interface.js';

export { h, setText, update, syncChildren } from './dom.js';
export { installTermHighlighting } from './terms.js';
export { fmt, KEYS };


export class CspaceElement extends HTMLElement {
  /** The element's tag; its attributes and flags are the interface table's (web/interface.js). */
  static tag = '';

  /** The attributes the handle takes, in the order they are applied; each sets the handle's property of the same
   * name (`handle.set(name, text)`), which validates it. */
  static get attrs() {
    return ELEMENTS[this.tag]?.attributes.map((a) => a.name) ?? [];
  }

  /** The boolean attributes the element itself keeps (`permalink`, `autoplay`): no handle property. */
  static get flags() {
    return ELEMENTS[this.tag]?.flags.map((a) => a.name) ?? [];
  }

  static get observedAttributes() {
    return [...this.attrs, ...this.flags];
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

  /** The widget's numbers (a plain object, camelCase keys, frozen: a snapshot no reader can change for another),
   * or null before the first readout. */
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
      // Not between a start's two tasks: the second lays out and paints (a paint before it was a wasted one). And
      // only when a canvas's size changed: a line of text that comes or goes (T³'s status line) moves the canvases
      // but leaves their pictures as they are (it repainted all three, a frame's worth on a phone).
      if (this._shown && this.canvasSizesChanged()) this.layoutAndPaint();
    });
    this._resize.observe(this);
    loadWasm()
      .then(async (wasm) => {
        // A widget moved in the page (removed and connected again) starts at once: its `ready` has resolved already.
        if (!this._startedOnce) await takeTurn(this);
        if (signal.aborted) return;
        this._startedOnce = true;
        const started = performance.now();
        this.wasm = wasm;
        this._mounting = true;
        this.guard(() => this.mount(wasm));
        this._mounting = false;
        this.addResetButton();
        if (!this._handle) throw new Error(this._lastError || 'the widget could not start');
        performance.measure?.(`cspace start ${this.id || this.localName}`, { start: started });
        // The first paint in a task of its own: computing a scene and laying out and painting its canvases made
        // one task of 50–60 ms on a 360 px phone at CPU ×1.
        await new Promise((r) => setTimeout(r, 0));
        if (signal.aborted || !this._handle) return;
        this.show(signal);
      })
      .catch((e) => {
        this.fail(e);
        this._rejectReady(e);
      });
    if (hasCrashed()) this.showCrash();
  }

  /** The second task of a start: the theme, the keyboard help and the link's state, the first layout and paint,
   * then `ready`. */
  show(signal) {
    const painted = performance.now();
    this._shown = true;
    forgetTheme(this);
    this.readTheme();
    this.addKeysHelp();
    const offTheme = onThemeChange(() => this.readTheme() && this.repaint());
    signal.addEventListener('abort', offTheme);
    this.noteWrittenState();
    this.restoreFromLink();
    this.noteCommitted();
    this.settleAnnouncements();
    this.layoutAndPaint();
    // User Timing entries for the two tasks: the frame benchmark names the widget behind a long one.
    performance.measure?.(`cspace paint ${this.id || this.localName}`, { start: painted });
    this._resolveReady(this);
    this.dispatchEvent(new CustomEvent('ready', { bubbles: true, composed: true }));
  }

  /** The attribute policy, one place for every widget: a changed attribute is set on the handle (a bad value
   * shows its message and keeps the previous state), then the widget repaints. Setting a value again re-applies it;
   * removing it restores the property's default. */
  attributeChangedCallback(name, old, value) {
    if (!this._handle) return;
    if (this.constructor.flags.includes(name)) return this.flagChanged(name, value != null);
    this.clearError();
    if (this.applyAttr(name, value)) this.afterAttr?.(name);
    this.layoutAndPaint();
    this.noteCommitted();
  }

  /** A boolean attribute went on or off: `permalink` on restores what the address carries for this widget, as a
   * mount would (and the next change writes it); off forgets this widget's part of the address. A widget with other
   * flags (the Morph's `autoplay`) overrides and calls this. */
  flagChanged(name, on) {
    if (name !== 'permalink') return;
    if (!on) return this.forgetLink();
    this.restoreFromLink();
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
    this.stopLoop?.();
    this.stopAnimations();
    this.stopJob();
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

  /** Creates the handle in its default state, applies the attributes, and wires the element's events. */
  mount(wasm) {
    this._handle = this.createHandle(wasm);
    this.offerWorkers();
    this.applyAttrs();
    this.wire();
    this.watchReader();
    this.wireChange();
    this.keepOwnKeys();
    this.afterMount?.();
  }

  /** Back to the state the attributes describe: a fresh handle with the attributes applied, the look kept, and
   * this widget's part of the permalink removed. */
  reset() {
    if (!this._handle || !this.wasm) return;
    this.stopLoop?.();
    this.stopJob();
    this.guard(() => {
      const fresh = this.createHandle(this.wasm);
      const old = this._handle;
      this._handle = fresh;
      old.free();
      this.offerWorkers();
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
    this.recordStep();
    this.dispatchEvent(new CustomEvent('reset', { bubbles: true, composed: true }));
  }

  /** Publishes a new readout: DOM text and a `readout` event (and, with `permalink`, the URL fragment). */
  publish(readout) {
    this._readout = deepFreeze(readout);
    if (this.refinePending?.(readout)) this.refineLater();
    this.serveJob(readout);
    this.whenInView('legend', () => this.updateLegend());
    this.renderReadout(readout);
    this.whenInView('readout', () => this.flushSentences());
    this.updateCanvasTexts(readout);
    this.scheduleAnnouncement();
    this.dispatchEvent(new CustomEvent('readout', { detail: this._readout, bubbles: true, composed: true }));
    if (this.hasAttribute('permalink') && !this._resetting) {
      clearTimeout(this._linkTimer);
      this._linkTimer = setTimeout(() => this.writeLink(), 250);
    }
  }

  /** The widget's canvases, in the order its handle's `resize()` and `paint()` take them. */
  get canvases() {
    return [];
  }

  /** The canvases' CSS sizes and the device pixel ratio, as one text. */
  canvasSizes() {
    return `${this.canvases.map((c) => `${Math.round(c.clientWidth)}x${Math.round(c.clientHeight)}`).join()}@${devicePixelRatio}`;
  }

  /** Whether a canvas's CSS size or the device pixel ratio changed since the last layout. */
  canvasSizesChanged() {
    return this.canvasSizes() !== this._laidOut;
  }

  /** Sizes every canvas for the device pixel ratio and tells the handle (CSS sizes, then the ratio). */
  layout() {
    this._laidOut = this.canvasSizes();
    const fits = this.canvases.map((c) => fitCanvas(c));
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

  /** Sizes canvases for the device pixel ratio and repaints. */
  layoutAndPaint() {
    if (!this._handle) return;
    this.guard(() => {
      this.layout();
      this.repaint();
    });
  }
}

/** Copies each concern's methods and accessors onto the element class (a subclass's own still win). */
for (const part of [DragMethods, PermalinkMethods, AnnounceMethods, ChromeMethods, AngleMethods, AnimationMethods, HistoryMethods, JobMethods]) {
  const { constructor, ...members } = Object.getOwnPropertyDescriptors(part.prototype);
  Object.defineProperties(CspaceElement.prototype, members);
}

/** Freezes a readout and everything in it (it comes fresh from the handle each time, so nothing else holds it). */
function deepFreeze(o) {
  if (o && typeof o === 'object' && !Object.isFrozen(o)) {
    Object.freeze(o);
    for (const v of Object.values(o)) deepFreeze(v);
  }
  return o;
}
