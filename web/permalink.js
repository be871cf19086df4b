// Permalinks (opt-in with the `permalink` attribute): `#key=<JSON>&key2=…` in the URL fragment, written with
// replaceState, keyed by the element's id. A key whose escape is malformed is skipped, so one bad key costs no other
// widget its state. Installed on CspaceElement by base.js.

/** The URL fragment's parts, key → raw (still escaped) value. A key that does not decode is left out. */
export function readFragment(hash = location.hash) {
  const out = new Map();
  for (const part of hash.replace(/^#/, '').split('&')) {
    const eq = part.indexOf('=');
    if (eq <= 0) continue;
    try {
      out.set(decodeURIComponent(part.slice(0, eq)), part.slice(eq + 1));
    } catch {
      // A malformed escape ("%E0") in someone else's key: not ours to read, and no reason to fail.
    }
  }
  return out;
}

/** The fragment text for parts (key → raw value), without the '#'. */
export function fragmentText(parts) {
  return [...parts].map(([k, v]) => `${encodeURIComponent(k)}=${v}`).join('&');
}

export class PermalinkMethods {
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

  /** Remembers the state the attributes describe, which the page address never needs to carry. */
  noteWrittenState() {
    this._writtenState = this._handle ? JSON.stringify(this.linkState()) : null;
  }

  /** Removes this widget's key from the URL fragment (and any pending write of it). */
  forgetLink() {
    clearTimeout(this._linkTimer);
    const parts = readFragment();
    if (!parts.delete(this.linkKey)) return;
    const hash = fragmentText(parts);
    history.replaceState(null, '', `${location.pathname}${location.search}${hash ? `#${hash}` : ''}`);
  }

  /** The key of this widget in the URL fragment: its id (or its tag name). */
  get linkKey() {
    return this.id || this.localName;
  }

  writeLink() {
    if (!this._handle) return;
    const state = JSON.stringify(this.linkState());
    // The address carries changes only: back in the written state (a hover, an undo by hand), the key goes.
    if (state === this._writtenState) return this.forgetLink();
    const parts = readFragment();
    parts.set(this.linkKey, encodeURIComponent(state));
    history.replaceState(null, '', `${location.pathname}${location.search}#${fragmentText(parts)}`);
  }

  /** Restores the state a permalink carries; a bad fragment is reported like any bad input. */
  restoreFromLink() {
    if (!this.hasAttribute('permalink')) return;
    const raw = readFragment().get(this.linkKey);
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
}
