// The registry of elements, one list: each class carries its tag (`static tag`), and its attributes, flags and
// events are the interface table's (web/interface.js). Defines every element once (a second call, or a page that
// loads two copies, keeps the first definitions). cspace-widgets.js calls it after linking the stylesheet; the
// notebook module (anywidget.js) brings its own.
import { CspaceMorph } from './morph.js';
import { MinkowskiStudio } from './studio.js';
import { DiscDoorway } from './doorway.js';
import { JacobianLens } from './lens.js';
import { CspaceLink } from './link.js';
import { CspacePredict } from './predict.js';
import { TorusSlices } from './slices.js';
import { HeadingPlanner } from './planner.js';
import { FourBarLinkage } from './linkage.js';
import { installTermHighlighting } from './terms.js';
import { ELEMENTS } from './interface.js';

/** Every element class, widgets first, in the interface table's order. */
export const CLASSES = [CspaceMorph, MinkowskiStudio, DiscDoorway, JacobianLens, TorusSlices, HeadingPlanner, FourBarLinkage, CspacePredict, CspaceLink];

export function defineElements() {
  for (const cls of CLASSES) if (!customElements.get(cls.tag)) customElements.define(cls.tag, cls);
  installTermHighlighting();
}

// The list and the table name the same elements.
const missing = Object.keys(ELEMENTS).filter((t) => !CLASSES.some((c) => c.tag === t));
if (missing.length) throw new Error(`elements.js does not register ${missing.join(', ')}`);
