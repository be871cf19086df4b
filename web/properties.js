// Every attribute of an element is a property of the same name (Lit's reactive properties, without Lit), made once
// from the interface table (web/interface.js) for every element:
//   reading it gives the widget's current value: the element's own reader when it has one (`readers`), else the
//   handle's state when that carries the name, else the attribute's value, else the default the table states;
//   writing it sets the attribute (strings as they are, anything else as JSON; `true` / `false` for a boolean), which
//   validates it; writing null or undefined removes the attribute, which restores the default.
// Nothing internal to an element is named like an attribute, so no property clashes with one (a test holds that).
import { ELEMENTS } from './interface.js';

/** An attribute's text as the value a property reads: JSON where it parses (numbers, lists, objects), else the
 * text. */
function parsed(text) {
  if (text == null) return null;
  try {
    return JSON.parse(text);
  } catch {
    return text;
  }
}

/** The default the interface states for attribute `a`, as a value ("on for the lab preset, off otherwise" reads as
 * null: it depends on another attribute, and the handle's state or the element's reader says it). */
function defaultValue(a) {
  if (a.default == null || /\s/.test(a.default.trim())) return null;
  return parsed(a.default);
}

/** Defines the property of a value attribute. */
function valueProperty(cls, a, read) {
  Object.defineProperty(cls.prototype, a.name, {
    configurable: true,
    enumerable: true,
    get() {
      if (read && this._readout) return read(this._readout, this);
      const state = this._handle ? this.state : null;
      if (state && a.name in state) return state[a.name];
      return this.hasAttribute(a.name) ? parsed(this.getAttribute(a.name)) : defaultValue(a);
    },
    set(v) {
      if (v == null) this.removeAttribute(a.name);
      else this.setAttribute(a.name, typeof v === 'string' ? v : JSON.stringify(v));
    },
  });
}

/** Defines the property of a boolean attribute (`permalink`, `autoplay`, `embed`). */
function flagProperty(cls, a) {
  Object.defineProperty(cls.prototype, a.name, {
    configurable: true,
    enumerable: true,
    get() {
      return this.hasAttribute(a.name);
    },
    set(v) {
      this.toggleAttribute(a.name, !!v && v !== 'false');
    },
  });
}

/** Gives element class `cls` (tag `tag`) a property for each of its attributes; a property the class defines itself
 * stays, and `readers` maps a name to `(readout, el) => value` where the value is not in the handle's state. */
export function installProperties(cls, tag, readers = {}) {
  const e = ELEMENTS[tag];
  for (const a of e.attributes) {
    if (Object.hasOwn(cls.prototype, a.name)) continue;
    if (a.type === 'boolean') flagProperty(cls, a);
    else valueProperty(cls, a, readers[a.name]);
  }
  for (const a of e.flags) if (!Object.hasOwn(cls.prototype, a.name)) flagProperty(cls, a);
}

/** A `scene` property for a widget with a Workbench scene: the scene as an object in the scene format; setting it
 * validates and replaces the scene without writing a (possibly long) attribute; a refused one shows in the error
 * box and leaves the pictures as they were. */
export function sceneProperty(cls) {
  Object.defineProperty(cls.prototype, 'scene', {
    configurable: true,
    enumerable: true,
    get() {
      return this._handle ? this.linkState().scene ?? null : null;
    },
    set(obj) {
      if (!this._handle) return;
      this.clearError();
      if (obj == null) this.removeAttribute('scene');
      // A refused scene changed nothing: the error box says why, and nothing is repainted.
      else if (!this.guard(() => (this.setProperty('scene', obj), true))) return;
      this.layoutAndPaint();
    },
  });
}
