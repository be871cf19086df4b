// A widget's chrome: the error box and crash card, the Reset / Save SVG / Save PNG buttons, the keys help, the
// legend, the author's fallback content, and the saved figures. Installed on CspaceElement by base.js.
import { download, h } from './dom.js';
import { applyTheme, keysHelp, renderLegend } from './theme.js';

/** A message of at most about 400 characters: a refusal that quotes a huge value (a 1 MB scene) keeps its start, which
 * says what is wrong, and its end, which says what is accepted. */
export function shortened(message, max = 400) {
  if (message.length <= max) return message;
  const keep = Math.floor((max - 40) / 2);
  return `${message.slice(0, keep)} … (${message.length - 2 * keep} characters left out) … ${message.slice(-keep)}`;
}

export class ChromeMethods {
  /** Shows a message in the error box and dispatches `error`; the previous valid state stays. */
  fail(e) {
    let message = shortened((e && e.message) || String(e));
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
    // It does not bubble: a page's window 'error' handlers (error reporters, test harnesses) must not take it for a script error.
    this.dispatchEvent(new CustomEvent('error', { detail: { message } }));
  }

  clearError() {
    if (this.errorBox) this.errorBox.hidden = true;
  }

  showCrash() {
    if (this.querySelector('.cs-crash')) return;
    this.append(h('div', { class: 'cs-crash', role: 'alert', text: 'This widget crashed — reload the page to start it again.' }));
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
    this.addHistoryButtons(this._resetBtn);
  }

  /** The keyboard help, once, after the controls (or at the end). */
  addKeysHelp() {
    if (this._keysHelp) return;
    this._keysHelp = keysHelp(this._handle.keys(), this.canvasNames ?? []);
    const controls = this.querySelector('.cs-controls:not(.cs-local)');
    if (controls) controls.after(this._keysHelp);
    else this.append(this._keysHelp);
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
      this.watchPart?.(this._legend, 'legend');
    }
    renderLegend(this._legend, keys);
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
    download(out.toDataURL('image/png'), `${this.figureName}.png`);
  }

  /** Save SVG: the same panels as vectors, drawn by the same painters (for print and PDF). */
  saveSvg() {
    this.guard(() => {
      const svg = this._handle.figure(this.figureCanvases.length, this.figureCanvases[0].getContext('2d'));
      const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
      download(url, `${this.figureName}.svg`);
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    });
  }

  /** Re-reads the theme's colours and repaints: for pages that restyle `--cs-…` properties themselves. */
  refreshTheme() {
    if (this.readTheme()) this.repaint();
  }

  /** Reads the palette's custom properties this element inherits into its handle; true when a colour changed. */
  readTheme() {
    return !!this._handle && this.guard(() => applyTheme(this, this._handle, this.wasm.colourProperties())) === true;
  }

  /** Sets the term focus ("cobstacle", "robot", "obstacle" or "") and repaints: page-level cross-highlighting. */
  setFocusRole(role) {
    this.guard(() => {
      this._handle?.setTermFocus(role);
      this.repaint();
    });
  }
}
