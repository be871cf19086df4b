// <cspace-predict>: predict, then check. The reader commits a prediction (a number, or one of a few choices), then
// the widget named by `for` is set to `state` and the readout value at `key` is compared with it; a hint is there
// on request, and a worked solution (whose <output data-key> numbers are filled from the readout) follows the check.
//
//   <cspace-predict for="lens" key="ratio" state='{"theta2": 10}' tolerance="5%" embed>
//     <span slot="question">σ1/σ2 at θ2 = 10°</span>
//     <p slot="hint">σ1 σ2 = |det J| and σ1² + σ2² = ‖J‖².</p>
//     <div slot="solution">… σ1 = <output data-key="sigma1" data-digits="3"></output> …</div>
//   </cspace-predict>
//
// Attributes: for (widget id), key (readout path), state (JSON, the permalink's format), tolerance ("5%" or an
// absolute number; default 2 %), choices ("yes|no": a truthy value is the first choice), vary (JSON property → list
// of values: the value becomes whether `key` changes across them), embed (check on a copy of the widget shown in
// the exercise instead of scrolling to the original), unit (printed after numbers), slide (the name of the
// obstacle whose centre `state` sets: the check slides it there in view, and a reader who drags it there, to
// within 2 cm, is checked on release).
// Events: `check` with detail {guess, value, correct, shown}. Property: `result` (that detail, or null).
import { bringIntoView, bringIntoViewWith, jsonAttr, readPath, setState, widgetFor } from './claims.js';
import { count, fmt } from './format.js';
import { animate } from './frames.js';
import { installProperties } from './properties.js';

/** A readout number as the prose writes it: whole counts grouped by thousands (9,004), others to `digits`, or to more
 * where `digits` would change it by more than 5% (σ2 = 0.061 to one digit read "0.1"). */
const written = (v, digits) => {
  if (digits === 0 && Number.isInteger(v)) return count(v);
  let d = digits;
  while (d < 12 && v !== 0 && Math.abs(Number(v.toFixed(d)) - v) > 0.05 * Math.abs(v)) d++;
  return fmt(v, d);
};

const uid = () => Math.random().toString(36).slice(2, 8);

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v == null || v === false) continue;
    if (k === 'text') e.textContent = v;
    else if (k === 'class') e.className = v;
    else e.setAttribute(k, v === true ? '' : String(v));
  }
  e.append(...children);
  return e;
}

export class CspacePredict extends HTMLElement {
  static tag = 'cspace-predict';

  connectedCallback() {
    if (this._built) return;
    this._built = true;
    this.classList.add('cs-predict');
    const id = `cs-predict-${uid()}`;
    const slot = (name) => this.querySelector(`:scope > [slot="${name}"]`);
    const question = slot('question') ?? el('span', { text: 'Your prediction' });
    this.hint = slot('hint');
    this.solution = slot('solution');
    for (const s of [this.hint, this.solution]) s?.setAttribute('hidden', '');
    const choices = this.choices;
    let field;
    if (choices) {
      this.radios = choices.map((c, i) => el('input', { type: 'radio', name: `${id}-c`, value: c, id: `${id}-${i}` }));
      // The choices keep to one line together ("yes" never ends a line that "no" wraps from).
      field = el('fieldset', { class: 'cs-predict-choices' }, el('legend', {}, question),
        el('span', { class: 'cs-predict-options' },
          ...this.radios.map((r, i) => el('span', { class: 'cs-predict-choice' }, r, el('label', { for: r.id, text: choices[i] })))));
    } else {
      this.input = el('input', { type: 'number', step: 'any', id: `${id}-in`, inputmode: 'decimal', class: 'cs-predict-guess' });
      field = el('span', { class: 'cs-predict-field' }, el('label', { for: this.input.id }, question, ' '), this.input,
        this.getAttribute('unit') ? ` ${this.getAttribute('unit')}` : '');
    }
    this.checkBtn = el('button', { type: 'button', class: 'cs-predict-check', text: 'Check', disabled: true });
    this.hintBtn = el('button', { type: 'button', class: 'cs-predict-hint', text: 'Hint', hidden: !this.hint });
    this.showBtn = el('button', { type: 'button', class: 'cs-predict-show', text: 'Show me without guessing' });
    if (this.slideName) {
      this.checkBtn.textContent = 'Slide it there and check';
      this.watchDrags();
    }
    this.concealAnswer();
    this.verdict = el('p', { class: 'cs-predict-verdict', 'aria-live': 'polite' });
    this.stage = el('div', { class: 'cs-predict-stage' });
    this.prepend(el('div', { class: 'cs-predict-ask' }, field, this.checkBtn, this.hintBtn, this.showBtn));
    this.append(this.verdict, this.stage);
    if (this.hint) this.insertBefore(this.hint, this.verdict);
    if (this.solution) this.insertBefore(this.solution, this.stage);
    const update = () => (this.checkBtn.disabled = this.guess() == null);
    this.addEventListener('input', update);
    this.addEventListener('change', update);
    this.input?.addEventListener('keydown', (e) => e.key === 'Enter' && this.guess() != null && this.check());
    this.checkBtn.addEventListener('click', () => this.check());
    this.showBtn.addEventListener('click', () => this.check({ shown: true }));
    this.hintBtn.addEventListener('click', () => {
      this.hint.hidden = false;
      this.hintBtn.hidden = true;
    });
  }

  /** Until the reader checks (or asks to be shown), what would give the answer away stays hidden: the widget's
   * sentences that state the readout key asked for (the widget hides them, see announce.js `conceal`), and the
   * page's passages marked `data-after="THIS-ID"` (a placeholder stands in for each). */
  async concealAnswer() {
    const key = this.getAttribute('key')?.split('.')[0];
    this._after = this.id ? [...document.querySelectorAll(`[data-after="${CSS.escape(this.id)}"]`)] : [];
    for (const a of this._after) {
      a.hidden = true;
      a.before(el('p', { class: 'cs-after-note', text: 'What follows gives away the exercise above: answer it (or press “Show me without guessing”) to read on.' }));
    }
    if (!key || this.hasAttribute('embed')) return;
    try {
      this._concealing = await widgetFor(this.getAttribute('for'));
      this._concealing.conceal(key, true);
    } catch {
      this._concealing = null;
    }
  }

  /** The answer is out: what concealAnswer hid comes back. */
  unconceal() {
    for (const a of this._after ?? []) {
      if (a.previousElementSibling?.classList.contains('cs-after-note')) a.previousElementSibling.remove();
      a.hidden = false;
    }
    this._after = [];
    this._concealing?.conceal(this.getAttribute('key')?.split('.')[0], false);
    this._concealing = null;
  }

  /** The choices ("yes|no" → ["yes", "no"]), or null for a number. */
  get choices() {
    const c = this.getAttribute('choices');
    return c ? c.split('|').map((s) => s.trim()).filter(Boolean) : null;
  }

  /** The obstacle `slide` names, or null. */
  get slideName() {
    return this.getAttribute('slide')?.trim() || null;
  }

  /** Where the state puts the sliding obstacle ([x, y]), or null. */
  slideTarget() {
    const to = jsonAttr(this, 'state').centres?.[this.slideName];
    return Array.isArray(to) && to.length === 2 ? to : null;
  }

  /** A drag that ends with the sliding obstacle within 2 cm of its target checks the prediction (once one is
   * typed), as the button would. */
  async watchDrags() {
    let w;
    try {
      w = await widgetFor(this.getAttribute('for'));
    } catch {
      return;
    }
    w.addEventListener('readout', (e) => {
      const to = this.slideTarget();
      const c = e.detail.obstacles?.find((o) => o.name === this.slideName)?.centre;
      if (!to || !c || w._drag || this._checking || this.guess() == null) return;
      if (Math.hypot(c[0] - to[0], c[1] - to[1]) <= 0.02 && !(this._result && this._result.guess === this.guess())) this.check();
    });
  }

  /** Slides the obstacle from where it is to its target, the widget computing every frame (instant when motion is
   * reduced); the exact state follows. */
  async slideThere(w) {
    const to = this.slideTarget();
    const from = w.readout?.obstacles?.find((o) => o.name === this.slideName)?.centre;
    const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
    if (!to || !from || reduced) return;
    bringIntoView(w);
    const ms = 700;
    const t0 = performance.now();
    await new Promise((done) => {
      animate(this, (dt, now) => {
        const t = Math.min(1, (now - t0) / ms);
        const e = t * t * (3 - 2 * t);
        try {
          setState(w, { centres: { [this.slideName]: [from[0] + (to[0] - from[0]) * e, from[1] + (to[1] - from[1]) * e] } }, { step: t >= 1 });
        } catch (err) {
          done();
          throw err;
        }
        if (t < 1) return true;
        done();
        return false;
      });
    });
  }

  /** The reader's prediction: a number, a choice, or null when none is given yet. */
  guess() {
    if (this.radios) return this.radios.find((r) => r.checked)?.value ?? null;
    const v = this.input.value.trim() === '' ? NaN : this.input.valueAsNumber;
    return Number.isFinite(v) ? v : null;
  }

  /** The last check: {guess, value, answer, correct, shown}, or null. */
  get result() {
    return this._result ?? null;
  }

  /** Sets the widget (or its embedded copy) up, reads the answer, compares, and reveals the solution. */
  async check({ shown = false } = {}) {
    const guess = shown ? null : this.guess();
    if (!shown && guess == null) return null;
    this._checking = true;
    try {
      if (this.choices && this.choices.length < 2) throw new Error('choices must name two answers or more, separated by |, such as "yes|no"');
      const w = await this.widget();
      if (this.slideName) await this.slideThere(w);
      const value = this.measure(w);
      const answer = this.choices ? this.choices[value ? 0 : 1] : value;
      const correct = guess == null ? null : this.choices ? guess === answer : this.close(guess, value);
      this.reveal(w, { guess, value, answer, correct, shown });
      return this._result;
    } catch (e) {
      this.verdict.textContent = `This exercise cannot check: ${e.message}.`;
      return null;
    } finally {
      this._checking = false;
    }
  }

  /** The widget to check on: the page's, or (`embed`) a fresh copy of it shown inside the exercise, made once and
   * shared with the exercises after it that embed the same widget. */
  async widget() {
    const id = this.getAttribute('for');
    const original = await widgetFor(id, { soon: true });
    if (!this.hasAttribute('embed')) return original;
    if (!this._copy) {
      const shared = [...document.querySelectorAll('.cs-predict-copy')].find((c) => c.dataset.copyOf === id);
      const copy = shared ?? document.createElement(original.localName);
      if (!shared) {
        for (const a of original.attributes) if (!['id', 'permalink', 'class'].includes(a.name)) copy.setAttribute(a.name, a.value);
        copy.classList.add('cs-predict-copy');
        copy.dataset.copyOf = id;
        this.stage.append(copy);
      }
      this._copy = copy;
    }
    await this._copy.ready;
    return this._copy;
  }

  /** The value the question asks for, at the exercise's state (with `vary`: whether it changes across them). */
  measure(w) {
    const key = this.getAttribute('key') ?? '';
    const state = jsonAttr(this, 'state');
    const vary = jsonAttr(this, 'vary');
    const [prop, values] = Object.entries(vary)[0] ?? [];
    let value;
    if (prop) {
      const seen = values.map((v) => {
        setState(w, { ...state, [prop]: v }, { step: false });
        return readPath(w.readout, key);
      });
      value = seen.some((v) => !this.close(v, seen[0]));
    }
    setState(w, state);
    if (prop) return value;
    const v = readPath(w.readout, key);
    if (v === undefined) {
      const keys = Object.keys(w.readout ?? {}).slice(0, 8).join(', ');
      throw new Error(`the widget's readout has nothing at key "${key}" (its keys include ${keys})`);
    }
    return v;
  }

  /** Whether a number is within the tolerance of the value ("5%" relative, or an absolute amount; default 2 %). */
  close(guess, value) {
    if (typeof value !== 'number' || typeof guess !== 'number') return guess === value;
    const t = (this.getAttribute('tolerance') ?? '2%').trim();
    const tol = t.endsWith('%') ? (Math.abs(value) * parseFloat(t)) / 100 : parseFloat(t);
    return Math.abs(guess - value) <= (Number.isFinite(tol) ? tol : 0) + 1e-12;
  }

  /** How far a numeric prediction missed: by how much and in which direction, the percentage to a precision that
   * never rounds a miss to "0 %", and the tolerance it fell outside. */
  missWords(guess, answer, say) {
    const diff = guess - answer;
    const off = (Math.abs(diff) / Math.abs(answer)) * 100;
    const pctText = `${fmt(off, off >= 10 ? 0 : off >= 1 ? 1 : 2)} %`;
    const tol = (this.getAttribute('tolerance') ?? '2%').trim();
    const within = tol.endsWith('%') ? `${tol.slice(0, -1).trim()} %` : say(Number(tol));
    return `is ${say(Math.abs(diff))} ${diff < 0 ? 'low' : 'high'} (${pctText}), outside the tolerance of ${within}`;
  }

  /** Shows the verdict, fills the solution's numbers from the readout and brings the widget into view. */
  reveal(w, result) {
    const digits = Number(this.getAttribute('digits') ?? 3);
    // A degree sign sits on its number (36.870°); other units follow a space (0.35 m).
    const u = this.getAttribute('unit');
    const unit = !u ? '' : u === '°' ? '°' : ` ${u}`;
    const say = (v) => (typeof v === 'number' ? `${written(v, Number.isInteger(v) ? 0 : digits)}${unit}` : String(v));
    const { guess, answer, correct } = result;
    let text = `The widget's answer: ${say(answer)}.`;
    if (guess != null) {
      if (correct) text += ` Your prediction, ${say(guess)}, is right.`;
      else if (typeof guess === 'number' && typeof answer === 'number' && answer !== 0) {
        text += ` Your prediction, ${say(guess)}, ${this.missWords(guess, answer, say)}.`;
      } else text += ` Your prediction was ${say(guess)}.`;
    } else text += ' (Shown without a prediction.)';
    this.verdict.textContent = text;
    this.dataset.correct = String(correct);
    if (this.solution) {
      for (const o of this.solution.querySelectorAll('output[data-key]')) {
        const v = readPath(w.readout, o.dataset.key);
        o.textContent = typeof v === 'number' ? written(v, Number(o.dataset.digits ?? digits)) : String(v ?? '—');
      }
      this.solution.hidden = false;
    }
    this.hintBtn.hidden = true;
    this._result = result;
    this.unconceal();
    bringIntoViewWith(w, this.verdict);
    this.dispatchEvent(new CustomEvent('check', { detail: result }));
  }
}

installProperties(CspacePredict, 'cspace-predict');
