// <cspace-link for="WIDGET-ID" state='{"theta2": 10}' expect='{"ratio": 28.6}'>θ2 = 10°</cspace-link>
// A claim in the prose that sets its widget to the state it talks about: following it applies `state` (the
// permalink's format) to the widget, brings the widget into view and offers a "back" chip that restores what the
// widget showed before. `expect` (optional) is the readout the sentence states; after following, the link says
// whether it holds (data-holds, the `holds` property and the `follow` event), so a test can hold every claim.
import { bringIntoView, disagreements, jsonAttr, setState, widgetFor } from './claims.js';
import { installProperties } from './properties.js';

/** Each widget's back chip and the state it restores. */
const BACK = new WeakMap();

export class CspaceLink extends HTMLElement {
  static tag = 'cspace-link';

  connectedCallback() {
    if (this._a) return;
    this._a = document.createElement('a');
    this._a.className = 'cs-link';
    this._a.href = `#${this.getAttribute('for') ?? ''}`;
    this._a.append(...this.childNodes);
    this._a.addEventListener('click', (e) => {
      e.preventDefault();
      this.follow();
    });
    this.append(this._a);
  }

  /** Whether the readout agreed with `expect` the last time the link was followed (null before). */
  get holds() {
    return this._holds ?? null;
  }

  /** Sets the widget to the link's state, brings it into view and shows the back chip; resolves to the readout. */
  async follow() {
    let w;
    try {
      w = await widgetFor(this.getAttribute('for'), { soon: true });
      const state = jsonAttr(this, 'state');
      const before = w.linkState();
      setState(w, state);
      this.showBack(w, before);
      await w.settled?.();
      const wrong = disagreements(w.readout, jsonAttr(this, 'expect'));
      this._holds = wrong.length === 0;
      this.dataset.holds = String(this._holds);
      if (wrong.length) console.warn(`cspace-link "${this.textContent.trim()}": ${wrong.join('; ')}`);
      bringIntoView(w);
      this.dispatchEvent(new CustomEvent('follow', { detail: { readout: w.readout, holds: this._holds, wrong } }));
      return w.readout;
    } catch (e) {
      this._holds = false;
      this.dataset.holds = 'false';
      console.warn(`cspace-link "${this.textContent.trim()}": ${e.message}`);
      return null;
    }
  }

  /** A small "back" chip after the link; pressing it restores the widget's state from before the first of the
   * claims followed on it since (one chip per widget: following another claim on the same widget moves the chip
   * there and keeps what it goes back to, so chips never pile up or undo each other). */
  showBack(w, before) {
    const prev = BACK.get(w);
    const original = prev ? prev.before : before;
    prev?.chip.remove();
    const chip = document.createElement('button');
    chip.type = 'button';
    chip.className = 'cs-back';
    chip.textContent = '↩ back';
    chip.setAttribute('aria-label', `Put the ${w.localName} back as it was before “${this.textContent.trim()}”`);
    chip.addEventListener('click', () => {
      setState(w, original);
      chip.remove();
      BACK.delete(w);
      this._a.focus();
    });
    BACK.set(w, { chip, before: original });
    this.after(chip);
  }
}

installProperties(CspaceLink, 'cspace-link');
