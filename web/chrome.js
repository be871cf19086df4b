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

/** One legend key on a saved PNG: its swatch (as the page's legend draws it) and its words, centred on line y. */
function drawKey(ctx, key, style, dpr, y) {
  const c = style.getPropertyValue(key.colour).trim() || '#000';
  ctx.save();
  ctx.fillStyle = c;
  ctx.strokeStyle = c;
  ctx.lineWidth = 3 * dpr;
  const [x0, x1] = [2 * dpr, 24 * dpr];
  if (key.mark === 'fill') ctx.fillRect(x0, y - 6 * dpr, x1 - x0, 12 * dpr);
  else if (key.mark === 'dot' || key.mark === 'ring') {
    ctx.beginPath();
    ctx.arc(13 * dpr, y, 5 * dpr, 0, 2 * Math.PI);
    if (key.mark === 'dot') ctx.fill();
    else { ctx.lineWidth = 2 * dpr; ctx.stroke(); }
  } else {
    ctx.setLineDash(key.mark === 'dash' ? [6 * dpr, 3 * dpr] : key.mark === 'dots' ? [2 * dpr, 3 * dpr] : []);
    ctx.beginPath();
    ctx.moveTo(x0, y);
    ctx.lineTo(x1, y);
    ctx.stroke();
  }
  ctx.fillStyle = style.getPropertyValue('--cs-ink').trim() || '#000';
  ctx.font = `${12 * dpr}px system-ui, sans-serif`;
  ctx.textBaseline = 'middle';
  ctx.fillText(key.text, 30 * dpr, y);
  ctx.restore();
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
    const keys = this.guard(() => this._handle.keys());
    if (!keys) return;
    this._keysHelp = keysHelp(keys, this.canvasNames ?? []);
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

  /** Save PNG: every panel of the widget side by side in one image, at the screen's resolution, with the legend
   * under them unless `legend` is false (a saved figure says what its colours mean). */
  savePng({ legend = true } = {}) {
    const dpr = window.devicePixelRatio || 1;
    const gap = Math.round(16 * dpr);
    const cs = this.figureCanvases;
    const keys = legend ? this._handle.legend() : [];
    const line = Math.round(18 * dpr);
    const panels = Math.max(...cs.map((c) => c.height));
    const out = h('canvas', { width: cs.reduce((w, c) => w + c.width, 0) + gap * (cs.length - 1),
      height: panels + (keys.length ? Math.round(10 * dpr) + line * keys.length : 0) });
    const ctx = out.getContext('2d');
    const style = getComputedStyle(this);
    ctx.fillStyle = style.getPropertyValue('--cs-panel') || '#fff';
    ctx.fillRect(0, 0, out.width, out.height);
    let x = 0;
    for (const c of cs) {
      this.drawPanel(ctx, c, x);
      x += c.width + gap;
    }
    keys.forEach((k, i) => drawKey(ctx, k, style, dpr, panels + Math.round(10 * dpr) + line * i + line / 2));
    download(out.toDataURL('image/png'), `${this.figureName}.png`);
  }

  /** Save SVG: the same panels as vectors, drawn by the same painters (for print and PDF), with the legend unless
   * `legend` is false. */
  saveSvg({ legend = true } = {}) {
    this.guard(() => {
      const svg = this._handle.figure(this.figureCanvases.length, this.figureCanvases[0].getContext('2d'), legend);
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
