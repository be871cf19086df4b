// θ1 and θ2 as native range inputs (the slider role, a value in words), for the widgets with a two-link arm
// (the Morph and the Lens). Installed on CspaceElement by base.js.
import { h } from './dom.js';
import { fmt } from './format.js';

export class AngleMethods {
  /** Sliders for θ1 and θ2 (native range inputs: the slider role, a value in words): a keyboard, screen-reader and
   * touch way to set the configuration. Returns the group to place among the controls. */
  buildAngleSliders() {
    const uid = Math.random().toString(36).slice(2, 8);
    this._angles = [1, 2].map((i) => h('input', { type: 'range', min: -180, max: 180, step: 1, id: `cs-th${i}-${uid}`, class: 'cs-angle' }));
    return h('span', { class: 'cs-angles', role: 'group', 'aria-label': 'Joint angles' },
      ...this._angles.flatMap((inp, i) => [h('label', { for: inp.id, text: `θ${i + 1} ` }), inp]));
  }

  /** Wires the angle sliders: `set(θ1, θ2)` in degrees. */
  wireAngleSliders(set) {
    for (const inp of this._angles ?? []) {
      this.listen(inp, 'input', () => set(Number(this._angles[0].value), Number(this._angles[1].value)));
    }
  }

  /** Shows q on the angle sliders, with a value in words such as "θ1 45°, collides: link 2 meets block". */
  syncAngles(q, state) {
    (this._angles ?? []).forEach((inp, i) => {
      const v = String(Math.round(q[i]));
      if (inp.value !== v) inp.value = v;
      inp.setAttribute('aria-valuetext', `θ${i + 1} ${fmt(q[i], 0)}°, ${state}`);
    });
  }
}
