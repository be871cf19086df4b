// Defines every element once (a second call, or a page that loads two copies, keeps the first definitions).
// cspace-widgets.js calls it after linking the stylesheet; the notebook module (anywidget.js) brings its own.
import { CspaceMorph } from './morph.js';
import { MinkowskiStudio } from './studio.js';
import { DiscDoorway } from './doorway.js';
import { JacobianLens } from './lens.js';
import { CspaceLink } from './link.js';
import { CspacePredict } from './predict.js';
import { TorusSlices } from './slices.js';
import { HeadingPlanner } from './planner.js';
import { installTermHighlighting } from './base.js';

const CLASSES = {
  'cspace-morph': CspaceMorph,
  'minkowski-studio': MinkowskiStudio,
  'disc-doorway': DiscDoorway,
  'jacobian-lens': JacobianLens,
  'cspace-link': CspaceLink,
  'cspace-predict': CspacePredict,
  'torus-slices': TorusSlices,
  'heading-planner': HeadingPlanner,
};

export function defineElements() {
  for (const [name, cls] of Object.entries(CLASSES)) if (!customElements.get(name)) customElements.define(name, cls);
  installTermHighlighting();
}
