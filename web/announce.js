// Screen readers: every canvas an application named by what it shows now, and one polite live region that says
// what changed once input settles (never while hovering or playing). Installed on CspaceElement by base.js.
import { h, syncChildren } from './dom.js';

export class AnnounceMethods {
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

  /** Notes the reader's first touch of the widget (a pointer, a key, a control, a claim followed). */
  watchReader() {
    for (const type of ['pointerdown', 'keydown', 'input', 'change']) {
      this.listen(this, type, () => { this._readerActed = true; }, { capture: true });
    }
  }

  /** Deferred work has finished (a certificate): until the reader has touched the widget, what it says now is still
   * the page as it opened, not news. */
  deferredDone() {
    if (!this._readerActed) this.settleAnnouncements();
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

  /** The readout's new sentences (`make()` builds their elements), which `publish` writes into the readout box.
   * While a drag holds a handle and the box is wholly off screen they wait, since each rewrite costs the page a
   * layout: they are built and written when the box comes into view, before an announcement reads them, and when
   * the drag ends. */
  writeSentences(make) {
    this._sentences = make;
  }

  flushSentences() {
    if (this._sentences) syncChildren(this.readoutBox, mergedNotes(this._sentences().map((p) => this.concealed(p))));
    this._sentences = null;
  }

  /** Hides (`on`) or shows again every readout sentence that states readout key `key` (its `data-states` names it):
   * a `<cspace-predict>` asking for that key conceals it until the reader has checked or asked to be shown. Calls
   * nest: a key stays hidden while any predict box still asks for it. */
  conceal(key, on) {
    const c = (this._concealed ??= new Map());
    const n = (c.get(key) ?? 0) + (on ? 1 : -1);
    if (n > 0) c.set(key, n);
    else c.delete(key);
    this.concealChanged?.(new Set(c.keys()));
    if (this._handle) this.repaint();
  }

  /** A sentence as the page may show it: replaced by a note while a key it states is concealed. */
  concealed(p) {
    const states = p.dataset?.states?.split(' ') ?? [];
    if (!states.some((k) => this._concealed?.has(k))) return p;
    return concealedNote(1);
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
}

/** The note standing in for `n` concealed sentences. */
function concealedNote(n) {
  const what = n === 1 ? 'this line gives' : `these ${n} lines give`;
  return h('p', { class: 'cs-concealed', 'data-quiet': '', 'data-lines': String(n),
    text: `Predict first: ${what} away an exercise on this figure; ${n === 1 ? 'it comes' : 'they come'} back once you check your answer or press “Show me without guessing”.` });
}

/** Sentences with each run of concealed notes merged into one note. */
function mergedNotes(ps) {
  const out = [];
  for (const p of ps) {
    const last = out[out.length - 1];
    if (p.classList?.contains('cs-concealed') && last?.classList?.contains('cs-concealed')) {
      out[out.length - 1] = concealedNote(Number(last.dataset.lines) + 1);
    } else out.push(p);
  }
  return out;
}
