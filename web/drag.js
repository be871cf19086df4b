// The drag controller and key map every canvas of every widget shares: mouse, pen and touch (a finger drags only
// what the handle says is draggable; elsewhere the page scrolls), taps, a second finger, and while a drag holds a
// handle, the parts of the widget off screen wait. Installed on CspaceElement by base.js.
import { pointerAt } from './dom.js';

/** The keys a focused canvas hands to its widget (the widget says whether it used one). */
export const KEYS = new Set(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Home', 'End', 'PageUp', 'PageDown', 'n', 'N']);

export class DragMethods {
  /** Watches which of the widget's parts lie wholly outside the viewport (its canvases by index, 'readout' for
   * the readout box, 'legend' for the legend) with one IntersectionObserver: nothing is measured on a scroll or a
   * drag step. Until the observer first reports, every part counts as in view. */
  watchParts() {
    this._away = new Set();
    this._partKeys = new Map();
    this._parts = new IntersectionObserver((entries) => {
      for (const e of entries) {
        const k = this._partKeys.get(e.target);
        if (k === undefined) continue;
        if (e.isIntersecting) this._away.delete(k);
        else this._away.add(k);
      }
      this.updateArrived();
    });
    this.signal.addEventListener('abort', () => this._parts.disconnect());
    this.canvases.forEach((c, k) => this.watchPart(c, k));
    if (this.readoutBox) this.watchPart(this.readoutBox, 'readout');
    if (this._legend) this.watchPart(this._legend, 'legend');
  }

  /** Part k (a canvas index, 'readout' or 'legend') is watched from now on. */
  watchPart(el, k) {
    if (!this._parts || this._partKeys.get(el) === k) return;
    this._partKeys.set(el, k);
    this._parts.observe(el);
  }

  /** Brings part k up to date with `fn`, or, while a drag holds a handle and the part is off screen, marks it to be
   * brought up to date when it comes into view (or the drag ends). */
  whenInView(k, fn) {
    if (this._drag && this._away?.has(k)) this._drag.stale.add(k);
    else fn();
  }

  /** Parts came into view (or left it) during a drag: the waiting canvases, sentences and legend now in view are
   * brought up to date. */
  updateArrived() {
    const d = this._drag;
    if (!d) return;
    const arrived = [...d.stale].filter((k) => !this._away.has(k));
    arrived.forEach((k) => d.stale.delete(k));
    this.guard(() => arrived.forEach((k) => {
      if (k === 'readout') this.flushSentences();
      else if (k === 'legend') this.updateLegend();
      else this._handle.paintCanvas(k, this.canvases[k].getContext('2d'));
    }));
  }

  /** One drag controller and one key map for every canvas of every widget. A mouse or pen that goes down on
   * something draggable drags it (listening on the document, so the drag survives leaving the canvas); elsewhere it
   * hovers, and a click acts (the chart sets the configuration). A finger drags only what `hit` says is draggable:
   * any other touch scrolls or zooms the page, and a tap (a touch that barely moves) acts as a click. A second
   * finger, a pointercancel, a lost focus or a resize ends a drag cleanly. `onGrab(k, what)` lets an element react. */
  wireCanvases() {
    this.watchParts();
    this.canvases.forEach((canvas, k) => {
      this.wirePointer(canvas, k);
      this.wireKeys(canvas, k);
    });
    this.wirePress();
    this.wireDocumentDrag();
  }

  /** Canvas k's pointer: a press grabs (a finger only what `hit` says is draggable, else a tap may follow), a
   * mouse's move hovers, a tap acts as a click, leaving ends the hover. */
  wirePointer(canvas, k) {
    const at = (e) => pointerAt(e, canvas);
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
  }

  /** Canvas k's keys (what it holds moves) and its keyboard focus. */
  wireKeys(canvas, k) {
    this.listen(canvas, 'keydown', (e) => {
      if (!KEYS.has(e.key) || e.ctrlKey || e.metaKey || e.altKey) return;
      let used = false;
      this.edit((m) => (used = m.key(k, e.key, e.shiftKey)));
      if (used) {
        e.preventDefault();
        this.emitChange();
      }
    });
    this.listen(canvas, 'focus', () => (this._grabbing
      ? this.guard(() => this._handle.setKeyboardFocus(k, true))
      : this.act((m) => m.setKeyboardFocus(k, true))));
    this.listen(canvas, 'blur', () => this.afterPress(() => this.act((m) => m.setKeyboardFocus(k, false))));
  }

  /** A drag follows its pointer over the whole document and ends on its release, a cancel, a second finger or a
   * lost focus. */
  wireDocumentDrag() {
    this.listen(document, 'pointermove', (e) => {
      if (!this._drag || e.pointerId !== this._drag.id) return;
      // The canvas's box is read on every move: content above it can change height during a drag (no scroll event
      // says so), and a stale box would put the pointer somewhere else.
      const [x, y] = pointerAt(e, this._drag.canvas);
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
  }

  /** A press inside the widget (a button, a slider) that takes the focus from a canvas must not move what it
   * pressed: the canvas's focus ring leaves the legend, which sits above the controls, so the layout would shift
   * between pointerdown and pointerup and the click land beside the button (Reset did nothing). What a press would
   * shift waits until its click is over. */
  wirePress() {
    this.listen(this, 'pointerdown', () => (this._pressing = true), { capture: true });
    const released = () => {
      if (!this._pressing) return;
      // After the click this release makes (it is dispatched right after pointerup, in the same task).
      setTimeout(() => {
        this._pressing = false;
        const waiting = this._afterPress ?? [];
        this._afterPress = null;
        waiting.forEach((f) => f());
      }, 0);
    };
    this.listen(document, 'pointerup', released, { capture: true });
    this.listen(document, 'pointercancel', released, { capture: true });
  }

  /** Runs `fn` now, or once the press in progress inside the widget has made its click. */
  afterPress(fn) {
    if (this._pressing) (this._afterPress ??= []).push(fn);
    else fn();
  }

  /** A pointer went down on canvas k at (x, y): the handle decides what it grabbed. */
  grab(k, canvas, x, y, e) {
    const grabbed = this.guard(() => this._handle.pointerDown(k, x, y));
    if (grabbed && grabbed !== 'none') {
      e.preventDefault();
      // The focus listener sets the handle's keyboard focus without a repaint of its own: the one below draws both
      // (a press repainted every canvas twice).
      this._grabbing = true;
      canvas.focus({ preventScroll: true });
      this._grabbing = false;
      this._drag = { k, canvas, id: e.pointerId, w: canvas.clientWidth, h: canvas.clientHeight, stale: new Set() };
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

  /** Work a drag step left for later (the widget's `refinePending(readout)` says there is some: the planner's
   * strip, the T³ component counts): one `refine` action per animation frame once the pointer has rested a frame
   * (a frame with a drag step in it does only the step), until there is none. The canvases are repainted only
   * when the action says the picture changed; the readout is published either way. */
  refineLater() {
    if (this.isAnimating('refine')) return;
    this.animate('refine', () => {
      if (!this._handle) return false;
      if (performance.now() - (this._editedAt ?? 0) < 12) return true;
      this.quietly(() => this.guard(() => {
        if (this._handle.act('refine', [])) this.repaint();
        else this.publish(this._handle.readout());
      }));
      const more = !!this.refinePending?.(this._readout);
      if (!more) this.deferredDone();
      return more;
    });
  }

  /** Resolves to the readout once the deferred work a readout left is done (at once when there is none), a
   * Worker's job included: a claim about a certificate is checked against the finished one. */
  async settled() {
    const waiting = () => this.refinePending?.(this._readout) || this._readout?.computing;
    while (this._handle && waiting()) await new Promise((r) => requestAnimationFrame(r));
    return this._readout;
  }

  /** Where a world point (metres) is on the first canvas, in CSS pixels relative to the canvas. */
  worldToScreen(x, y) {
    return this._handle ? Array.from(this._handle.toScreen(0, x, y)) : null;
  }

  /** Where a configuration (degrees) is on the chart (the second canvas), in CSS pixels relative to it. */
  chartToScreen(d1, d2) {
    return this._handle ? Array.from(this._handle.toScreen(1, d1, d2)) : null;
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
    this.recordStep();
    queueMicrotask(() => this.dispatchEvent(new CustomEvent('change', { bubbles: true, detail: this._readout })));
  }
}
