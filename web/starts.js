// Widgets start one per task (issue 34.3: ten figures starting in one task made a 700 ms task while the page
// loaded), nearest the reader first: a widget the address names (`#id`, or a permalink's key), or one a link is
// waiting for (`startSoon`), then those within a screen of the viewport, then the rest, each group in page order.
import { readFragment } from './permalink.js';

/** The widgets waiting for their turn: `{ el, go }`. */
const waiting = [];
/** Waiting widgets within a screen of the viewport (an IntersectionObserver keeps it). */
const near = new Set();
/** Widgets a link waits for. */
const soon = new WeakSet();
let observer = null;
let located = false;
let scheduled = false;

/** Resolves when it is `el`'s turn to start. */
export function takeTurn(el) {
  return new Promise((go) => {
    waiting.push({ el, go });
    watch(el);
    schedule();
  });
}

/** A link waits for `el`: it starts next. */
export function startSoon(el) {
  soon.add(el);
}

function watch(el) {
  if (typeof IntersectionObserver !== 'function') {
    located = true;
    return;
  }
  observer ??= new IntersectionObserver((entries) => {
    for (const e of entries) (e.isIntersecting ? near.add(e.target) : near.delete(e.target));
    located = true;
    schedule();
  }, { rootMargin: '100% 0px' });
  observer.observe(el);
  // Where the page is not rendered (a background tab), the observer may not report: start in page order.
  setTimeout(() => {
    located = true;
    schedule();
  }, 200);
}

function schedule() {
  if (scheduled || !waiting.length) return;
  scheduled = true;
  setTimeout(next, 0);
}

/** Starts the waiting widget that is nearest the reader. */
function next() {
  scheduled = false;
  if (!waiting.length || !located) return;
  const named = readFragment();
  const wanted = decodeURIComponentSafe(location.hash.slice(1));
  const rank = ({ el }) => (soon.has(el) || (el.id && (named.has(el.id) || el.id === wanted)) ? 0 : near.has(el) ? 1 : 2);
  // Earlier in the page wins a tie (widgets connect in the order their tags were defined, not the page's).
  const before = (a, b) => !!(a.el.compareDocumentPosition(b.el) & Node.DOCUMENT_POSITION_FOLLOWING);
  let best = 0;
  for (let i = 1; i < waiting.length; i++) {
    const [r, s] = [rank(waiting[i]), rank(waiting[best])];
    if (r < s || (r === s && before(waiting[i], waiting[best]))) best = i;
  }
  const [{ el, go }] = waiting.splice(best, 1);
  observer?.unobserve(el);
  near.delete(el);
  go();
  schedule();
}

function decodeURIComponentSafe(s) {
  try {
    return decodeURIComponent(s);
  } catch {
    return s;
  }
}
