// The one script an author includes: it loads the stylesheet and the wasm (once) and defines the elements.
//   <script type="module" src="cspace-widgets.js"></script>
//   <cspace-morph preset="lab"></cspace-morph>
import { CspaceMorph } from './morph.js';
import { installTermHighlighting } from './base.js';

export { loadWasm } from './wasm.js';

if (!document.querySelector('link[data-cspace-widgets]')) {
  const link = document.createElement('link');
  link.rel = 'stylesheet';
  link.href = new URL('./cspace-widgets.css', import.meta.url).href;
  link.dataset.cspaceWidgets = '';
  document.head.append(link);
}

const define = (name, cls) => customElements.get(name) || customElements.define(name, cls);
define('cspace-morph', CspaceMorph);
installTermHighlighting();
