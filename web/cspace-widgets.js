// The one script an author includes: it loads the stylesheet and the wasm (once) and defines the elements.
//   <script type="module" src="cspace-widgets.js"></script>
//   <cspace-morph preset="lab"></cspace-morph>
import { defineElements } from './elements.js';

export { loadWasm } from './wasm.js';
export { defineElements };

// A page that links the stylesheet itself (with data-cspace-widgets) gets the reserved space before this script runs.
if (!document.querySelector('link[data-cspace-widgets]')) {
  const link = document.createElement('link');
  link.rel = 'stylesheet';
  link.href = new URL('./cspace-widgets.css', import.meta.url).href;
  link.dataset.cspaceWidgets = '';
  document.head.append(link);
}

defineElements();
