// The notebook front end (anywidget's `render({ model, el })`), bundled into one module with the elements and the
// wasm glue for the Python package (scripts/python.sh). anywidget inlines this module, so nothing here may be found
// relative to import.meta.url: the wasm comes as bytes in the model (`_wasm`), the stylesheet as anywidget's `_css`.
// The model carries `_tag` (which element), `attributes` (name → text, each checked in Python by the widget's own
// handle) and `_wasm` (or `wasmUrl`), and receives `readout` and `error` from the element.
import { loadWasm } from './wasm.js';
import { defineElements } from './elements.js';
import { WIDGET_TAGS } from './interface.js';

/** The wasm bytes the kernel sent (a DataView, or an ArrayBuffer), as a Uint8Array. */
function wasmBytes(v) {
  if (v instanceof ArrayBuffer) return new Uint8Array(v);
  return new Uint8Array(v.buffer, v.byteOffset, v.byteLength);
}

/** Sets the element's attributes to the model's: present ones to their text, the others removed. Only the element's
 * own attribute names are applied, and only text (issue 35.6: a model could set `onclick`). */
function applyAttributes(widget, attributes, names) {
  for (const name of names) {
    const text = attributes[name];
    if (text === undefined || text === null) widget.removeAttribute(name);
    else if (typeof text === 'string' && widget.getAttribute(name) !== text) widget.setAttribute(name, text);
  }
}

/** The element a model names, if it is one of the widgets; any other tag (a `script`, an `iframe`) is refused. */
function widgetTag(tag) {
  if (WIDGET_TAGS.includes(tag)) return tag;
  throw new Error(`_tag ${JSON.stringify(String(tag)).slice(0, 60)} is not a widget; use one of ${WIDGET_TAGS.join(', ')}`);
}

/** JupyterLab's theme is `data-jp-theme-light` on <body>; the widgets follow `data-cs-theme`. */
function followNotebookTheme(el) {
  const follow = () => {
    const light = document.body.dataset.jpThemeLight;
    if (light === undefined) delete el.dataset.csTheme;
    else el.dataset.csTheme = light === 'false' ? 'dark' : 'light';
  };
  const observer = new MutationObserver(follow);
  observer.observe(document.body, { attributes: true, attributeFilter: ['data-jp-theme-light'] });
  follow();
  return () => observer.disconnect();
}

function render({ model, el }) {
  // A kernel sends the wasm's bytes; a host with a JSON model only (MyST's {anywidget}) says where it is.
  const bytes = model.get('_wasm');
  loadWasm(bytes?.byteLength ? { module: wasmBytes(bytes) } : { url: model.get('wasmUrl') });
  defineElements();
  const widget = document.createElement(widgetTag(model.get('_tag')));
  const attributes = () => model.get('attributes') ?? {};
  const names = () => widget.constructor.observedAttributes ?? [];
  const sync = () => applyAttributes(widget, attributes(), names());
  sync();
  model.on('change:attributes', sync);
  // A host without a kernel (MyST's renderer) may implement set but throw on save_changes: the readout still
  // reaches its model, and nothing is thrown into the element's event.
  const send = (key, value) => {
    model.set(key, value);
    try {
      model.save_changes?.();
    } catch {
      // Nothing to sync to.
    }
  };
  widget.addEventListener('readout', (e) => send('readout', e.detail));
  widget.addEventListener('error', (e) => send('error', e.detail.message));
  const unfollow = followNotebookTheme(el);
  el.classList.add('cspace-notebook');
  el.append(widget);
  // The cleanup always frees the widget, whatever the host's model lacks.
  return () => {
    try {
      model.off?.('change:attributes', sync);
    } finally {
      unfollow();
      widget.remove();
    }
  };
}

export default { render };
