// What <cspace-link> and <cspace-predict> share: finding the widget a sentence is about, setting it to a state
// (the permalink's format: property → value, each accepted by the widget's `set`), and reading its readout.

import { startSoon } from './starts.js';

/** The widget with this id, once it is ready; throws a sentence when there is none or it failed to start. With
 * `soon` (a reader's click waits for it), a widget that has not started yet starts next. */
export async function widgetFor(id, { soon = false } = {}) {
  const w = id && document.getElementById(id);
  if (!w || typeof w.applyLinkState !== 'function') throw new Error(`there is no cspace widget with id "${id}" on this page`);
  if (soon && !w.readout) startSoon(w);
  try {
    await w.ready;
  } catch {
    throw new Error(`the widget "${id}" could not start`);
  }
  return w;
}

/** The JSON object in attribute `name` of `el` (an empty object when absent); throws a sentence when it is not one. */
export function jsonAttr(el, name) {
  const text = el.getAttribute(name);
  if (text == null || text.trim() === '') return {};
  let v;
  try {
    v = JSON.parse(text);
  } catch {
    throw new Error(`${el.localName} ${name}="${text}" is not JSON; write an object such as {"theta2": 10}`);
  }
  if (!v || typeof v !== 'object' || Array.isArray(v)) throw new Error(`${el.localName} ${name} must be a JSON object`);
  return v;
}

/** Sets `state` on widget `w` and repaints, one step for its Undo (`step: false` for the frames of an animation,
 * whose end is the step); a refused property shows in the widget's error box and throws. */
export function setState(w, state, { step = true } = {}) {
  let failed = null;
  w._readerActed = true;
  w.guard(() => {
    try {
      w.applyLinkState(state);
    } catch (e) {
      failed = e;
      throw e;
    }
  });
  w.layoutAndPaint();
  if (step) w.recordStep?.();
  if (failed) throw failed;
}

/** The value at a dotted path of a readout: "ratio", "gjk.distance", "rowCounts.180", "fullRowBandsDeg.length". */
export function readPath(obj, path) {
  // Own data only: a path such as "constructor" or "__proto__" reads nothing, not a function's source.
  return path.split('.').reduce((v, k) => (v != null && typeof v === 'object' && Object.hasOwn(v, k) ? v[k] : undefined), obj);
}

/** The decimals a number is written with (0.015 → 3). */
const decimals = (x) => (String(x).split('.')[1] ?? '').length;

/** Whether a readout value agrees with a value as the prose writes it: numbers to half a unit in the last written
 * decimal (28.6 holds 28.636), everything else exactly. */
export function agrees(value, written) {
  if (typeof written === 'number' && typeof value === 'number') return Math.abs(value - written) <= 0.5 * 10 ** -decimals(written) + 1e-12;
  if (Array.isArray(written)) return Array.isArray(value) && value.length === written.length && written.every((w, i) => agrees(value[i], w));
  if (written && typeof written === 'object') return !!value && Object.entries(written).every(([k, w]) => agrees(readPath(value, k), w));
  return value === written;
}

/** Entries of `expect` whose readout value disagrees, in words (empty when the claim holds). */
export function disagreements(readout, expect) {
  return Object.entries(expect)
    .filter(([k, w]) => !agrees(readPath(readout, k), w))
    .map(([k, w]) => `${k} is ${JSON.stringify(readPath(readout, k))}, the sentence says ${JSON.stringify(w)}`);
}

/** Scrolls an element into view unless it is already wholly visible (smoothly, unless motion is reduced). */
/** Scrolls so that the widget and the verdict about it are both on screen (issue 33.10: Exercise 3's verdict landed
 * 380 px below the fold once the page brought the widget into view); when both do not fit, the verdict wins, with
 * as much of the widget above it as fits. */
export function bringIntoViewWith(el, verdict) {
  const a = el.getBoundingClientRect();
  const b = verdict.getBoundingClientRect();
  const top = Math.min(a.top, b.top);
  const bottom = Math.max(a.bottom, b.bottom);
  if (top >= 0 && bottom <= window.innerHeight) return;
  const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
  const room = window.innerHeight;
  const by = bottom - top <= room ? top - (room - (bottom - top)) / 2 : b.bottom - room + 16;
  window.scrollBy({ top: by, behavior: reduced ? 'auto' : 'smooth' });
}

export function bringIntoView(el) {
  const b = el.getBoundingClientRect();
  if (b.top >= 0 && b.bottom <= window.innerHeight) return;
  const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
  el.scrollIntoView({ block: b.height > window.innerHeight ? 'start' : 'center', behavior: reduced ? 'auto' : 'smooth' });
}
