// The one script an author includes: it loads the stylesheet and the wasm (once) and defines the elements.
//   <script type="module" src="cspace-widgets.js"></script>
//   <cspace-morph preset="lab"></cspace-morph>
import { CspaceMorph } from './morph.js';
import { MinkowskiStudio } from './studio.js';
import { DiscDoorway } from './doorway.js';
import { JacobianLens } from './lens.js';
import { CspaceLink } from './link.js';
import { CspacePredict } from './predict.js';
import { TorusSlices } from './slices.js';
import { HeadingPlanner } from './planner.js';
import { installTermHighlighting } from './base.js';

export { loadWasm } from './wasm.js';

// A page that links the stylesheet itself (with data-cspace-widgets) gets the reserved space before this script runs.
if (!document.querySelector('link[data-cspace-widgets]')) {
  const link = document.createElement('link');
  link.rel = 'stylesheet';
  link.href = new URL('./cspace-widgets.css', import.meta.url).href;
  link.dataset.cspaceWidgets = '';
  document.head.append(link);
}

const define = (name, cls) => customElements.get(name) || customElements.define(name, cls);
define('cspace-morph', CspaceMorph);
define('minkowski-studio', MinkowskiStudio);
define('disc-doorway', DiscDoorway);
define('jacobian-lens', JacobianLens);
define('cspace-link', CspaceLink);
define('cspace-predict', CspacePredict);
define('torus-slices', TorusSlices);
define('heading-planner', HeadingPlanner);
installTermHighlighting();
