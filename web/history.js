// Undo and Redo: each edit a reader commits (a drag's end, a key, a control, a link or an exercise that sets the
// widget, Reset) is a step, and the state before it is kept, the last 20 of them. Ctrl+Z (⌘Z on a Mac) or the Undo
// button steps back; Ctrl+Shift+Z, Ctrl+Y or Redo steps forward again. A step is the permalink's state (the
// handle's `state()`), so going back is setting that state, as a permalink would. Installed on CspaceElement by
// base.js.
import { h } from './dom.js';

/** How many steps back a widget keeps. */
export const HISTORY_LIMIT = 20;

export class HistoryMethods {
  /** The state is now where the next step starts from, without being a step itself (mount, an author's attribute). */
  noteCommitted() {
    this._committed = this._handle ? this._handle.state() : null;
    this.syncHistoryButtons();
  }

  /** The reader committed an edit: the state before it becomes a step back (when the state changed at all), and
   * what was undone can no longer be redone. */
  recordStep() {
    if (!this._handle) return;
    const now = this._handle.state();
    if (this._committed != null && now !== this._committed) {
      (this._undo ??= []).push(this._committed);
      if (this._undo.length > HISTORY_LIMIT) this._undo.shift();
      this._redo = [];
    }
    this._committed = now;
    this.syncHistoryButtons();
  }

  /** Back one step; false when there is none. */
  undo() {
    return this.travel((this._undo ??= []), (this._redo ??= []));
  }

  /** Forward one undone step; false when there is none. */
  redo() {
    return this.travel((this._redo ??= []), (this._undo ??= []));
  }

  /** Sets the state at the end of `from`, keeping the present one at the end of `to`. */
  travel(from, to) {
    if (!this._handle) return false;
    // A drag or a Play under way ends first: its end is a step of its own (recorded now, before going back).
    this.endDrag?.();
    this.stopLoop?.();
    if (!from.length) return false;
    const target = from.pop();
    to.push(this._committed);
    this.clearError();
    this.guard(() => this.applyLinkState(JSON.parse(target)));
    this.layoutAndPaint();
    this._committed = this._handle?.state() ?? target;
    this.syncHistoryButtons();
    queueMicrotask(() => this.dispatchEvent(new CustomEvent('change', { bubbles: true, detail: this._readout })));
    return true;
  }

  /** The Undo and Redo buttons, beside Reset. */
  addHistoryButtons(before) {
    if (this._undoBtn) return;
    this._undoBtn = h('button', { type: 'button', class: 'cs-undo', text: 'Undo', disabled: true,
      title: 'Back one edit (Ctrl+Z); the last 20 are kept.' });
    this._redoBtn = h('button', { type: 'button', class: 'cs-redo', text: 'Redo', disabled: true,
      title: 'Forward again (Ctrl+Shift+Z or Ctrl+Y).' });
    this.listen(this._undoBtn, 'click', () => this.undo());
    this.listen(this._redoBtn, 'click', () => this.redo());
    before.before(this._undoBtn, this._redoBtn);
    this.listen(this, 'keydown', (e) => {
      if (!(e.ctrlKey || e.metaKey) || e.altKey || e.target.matches?.('input[type="text"], input:not([type]), textarea')) return;
      const key = e.key.toLowerCase();
      const done = key === 'z' ? (e.shiftKey ? this.redo() : this.undo()) : key === 'y' ? this.redo() : null;
      if (done !== null) {
        e.preventDefault();
        e.stopPropagation();
      }
    });
  }

  syncHistoryButtons() {
    if (this._undoBtn) this._undoBtn.disabled = !this._undo?.length;
    if (this._redoBtn) this._redoBtn.disabled = !this._redo?.length;
  }
}
