// <disc-doorway>: Choset's figure 3.5 with numbers. A 4 × 5 m room with a 0.6 m doorway, one crate, three discs;
// the grown map (C-obstacle) for the selected disc, the shortest path when there is one, the free components when
// there is not. Every number and every shape comes from the wasm core; this file only wires events and words.
import { CspaceElement, h, update } from './base.js';
import { installProperties } from './properties.js';
import { fmt, metres as m, plural } from './format.js';

const DISCS = ['point', 'rusty', 'custom'];
const ITEMS = ['crate', 'start', 'goal'];

export class DiscDoorway extends CspaceElement {
  /** `radius` selects your disc; `disc` picks one: at mount an explicit `disc` wins (it is applied second); later
   * the attribute set last wins. */
  static tag = 'disc-doorway';

  /** Removing `radius` goes back to Rusty; a `disc` attribute still there wins again. */
  afterAttr(name) {
    if (name === 'radius' && !this.hasAttribute('radius') && this.hasAttribute('disc')) this.applyAttrs(['disc']);
  }

  build() {
    const id = `cs-door-${Math.random().toString(36).slice(2, 8)}`;
    this._id = id;
    this.classList.add('cs-doorway');
    this.canvas = h('canvas', { class: 'cs-canvas cs-room', tabindex: 0,
      'data-how': 'The 4 by 5 metre room seen from above, with a metre grid: the dividing wall with its doorway, the crate, and in amber the map grown by the selected disc\'s radius. Drag the crate, the start or the goal; or focus here, pick one below and move it with the arrow keys (Shift for 10 cm steps).' });
    this.radios = {};
    const discLabels = { point: 'Point (r = 0)', rusty: 'Rusty (r = 0.11 m)', custom: 'Yours' };
    const discs = h('fieldset', { class: 'cs-discs' }, h('legend', { text: 'Disc' }));
    for (const d of DISCS) {
      this.radios[d] = h('input', { type: 'radio', name: `${id}-disc`, value: d, id: `${id}-${d}` });
      discs.append(h('span', { class: 'cs-disc' }, this.radios[d], h('label', { for: `${id}-${d}`, text: discLabels[d] })));
    }
    this.slider = h('input', { type: 'range', min: 0, max: 0.5, step: 0.005, id: `${id}-r`, class: 'cs-radius',
      'aria-describedby': `${id}-rnote` });
    this.number = h('input', { type: 'number', min: 0, max: 0.5, step: 0.001, id: `${id}-rn`, class: 'cs-radius-n',
      inputmode: 'decimal' });
    this.picker = h('select', { id: `${id}-pick`, class: 'cs-pick' },
      ...ITEMS.map((it) => h('option', { value: it, text: it })));
    this.savePngBtn = h('button', { type: 'button', class: 'cs-save', text: 'Save PNG' });
    this.readoutBox = h('div', { class: 'cs-readout' });
    this.errorBox = h('div', { class: 'cs-error', role: 'alert', hidden: true });
    this.append(
      h('div', { class: 'cs-figs' },
        h('figure', { class: 'cs-fig cs-room-fig' }, this.canvas,
          h('figcaption', { text: 'The room from above, 1 m grid: drag the crate, the start or the goal.' })),
        h('div', { class: 'cs-side' },
          h('div', { class: 'cs-controls' },
            discs,
            h('span', { class: 'cs-rctl' },
              h('label', { for: `${id}-r`, text: 'Your radius ' }), this.slider,
              h('label', { for: `${id}-rn`, class: 'cs-vh', text: 'Your radius in metres' }), this.number,
              h('span', { 'aria-hidden': 'true', text: ' m' })),
            h('span', { class: 'cs-rctl' },
              h('label', { for: `${id}-pick`, text: 'Arrow keys move the ' }), this.picker),
            this.savePngBtn),
          h('p', { class: 'cs-note', id: `${id}-rnote`, text: 'Moving the slider selects your disc. The doorway is 0.6 m wide: watch the grown walls as the radius grows.' }),
          this.readoutBox, this.errorBox)));
  }

  /** A handle in its default state (the attributes are applied after). */
  createHandle(wasm) {
    return new wasm.Doorway();
  }


  /** Sets your radius from a control; out-of-range input shows the error and keeps the state. */
  setRadiusFromControl(value) {
    this.clearError();
    this.act((hd) => hd.set('radius', value));
  }

  /** What the keyboard help calls each canvas. */
  get canvasNames() {
    return ['room'];
  }

  get canvases() {
    return [this.canvas];
  }

  wire() {
    this.wireCanvases();
    this.listen(this.picker, 'change', () => this.act((hd) => hd.act('pick', [ITEMS.indexOf(this.picker.value)])));
    for (const d of DISCS) {
      this.listen(this.radios[d], 'change', () => {
        if (!this.radios[d].checked) return;
        this.clearError();
        this.act((hd) => hd.set('disc', d));
      });
    }
    this.listen(this.slider, 'input', () => this.setRadiusFromControl(this.slider.value));
    this.listen(this.number, 'change', () => this.setRadiusFromControl(this.number.value));
    this.listen(this.savePngBtn, 'click', () => this.savePng());
  }

  renderReadout(r) {
    for (const d of DISCS) update(this.radios[d], { checked: r.disc === d });
    // The radius controls show the selected disc's radius; moving them selects your disc.
    const shown = String(r.radius);
    update(this.slider, { value: shown });
    if (document.activeElement !== this.number) update(this.number, { value: shown });
    update(this.picker, { value: r.selected });
    update(this.canvas.style, { cursor: r.dragging ? 'grabbing' : r.hovered ? 'grab' : '' });
    this.writeSentences(() => DiscDoorway.sentences(r).map((t) => (Array.isArray(t) ? h('p', { text: t[0], 'data-states': t[1] }) : h('p', { text: t }))));
  }

  /** What the canvas shows now, for screen readers. */
  canvasTexts(r) {
    const name = { point: 'the point', rusty: 'Rusty', custom: 'your disc' }[r.disc];
    const path = r.pathExists ? `a path of ${m(r.pathLength, 2)}` : !r.startFree || !r.goalFree ? 'no path: an end is in collision' : 'no path';
    return [`Room: ${name}, r = ${m(r.radius, 3)}; free space in ${plural(r.freeComponents, 'component')}; ${path}; crate at (${fmt(r.crate[0], 2)}, ${fmt(r.crate[1], 2)}); the arrow keys move the ${r.selected}.`];
  }

  /** The readout in words. When the start or the goal is in collision only what still applies is said. */
  static sentences(r) {
    const name = { point: 'The point', rusty: 'Rusty', custom: 'Your disc' }[r.disc];
    const rr = fmt(r.radius, 3);
    const lines = [
      `${name}, r = ${m(r.radius, 3)}. Free area of its configuration space: ${fmt(r.freeArea, 4)} m² (exact, from the grown outlines).`,
      `The crate's C-obstacle: ${fmt(r.crateArea, 2)} + ${rr} × ${fmt(r.cratePerimeter, 2)} + π × ${rr}² = ${fmt(r.crateArea, 4)} + ${fmt(r.crateStripArea, 4)} + ${fmt(r.crateCornerArea, 4)} = ${fmt(r.crateCobstacleArea, 4)} m² (area + r · perimeter + π r²). A polygon of ${r.chordsPerTurn} chords per turn would cover ${fmt(r.crateChordArea, 5)} m², a little less.`,
    ];
    const blocked = [!r.startFree && 'the start', !r.goalFree && 'the goal'].filter(Boolean);
    if (blocked.length) {
      const who = blocked.join(' and ');
      const verb = blocked.length === 2 ? 'are' : 'is';
      lines.push(`Collision: ${who} ${verb} inside the grown map, so this disc cannot stand there. There is no path to look for; move ${blocked.length === 2 ? 'them' : 'it'} or pick a smaller disc.`);
      lines.push(`Free space: ${plural(r.freeComponents, 'component')}, counted on a ${m(r.latticeCell, 2)} lattice of cell centres.`);
      return lines;
    }
    const gap = `The narrowest gap between start and goal is ${m(r.doorwayGap, 3)} wide (the doorway, unless the crate makes a narrower one)`;
    if (r.doorwayLeft > 0) {
      lines.push(`${gap}; the grown walls leave ${m(r.doorwayLeft, 3)} of it for the disc's centre: ${m(r.clearancePerSide, 3)} to spare on each side.`);
    } else if (r.doorwayLeft === 0) {
      lines.push(`${gap}; the grown walls just touch: nothing to spare.`);
    } else {
      lines.push(`${gap}; the grown walls overlap there by ${m(-r.doorwayLeft, 3)} (${m(-r.clearancePerSide, 3)} on each side): the disc does not fit.`);
    }
    lines.push(`Free space: ${plural(r.freeComponents, 'component')}, counted on a ${m(r.latticeCell, 2)} lattice of cell centres (the areas above are exact; the count is a sampled check).`);
    const path = r.pathExists
      ? `Path from start to goal: yes, ${m(r.pathLength, 3)} long (purple).`
      : 'Path from start to goal: none. They lie in different components, so no search can join them.';
    lines.push(path);
    lines.push([`Start and goal separate at r = ${m(r.closingRadius, 3)}.`, 'closingRadius']);
    lines.push(`Crate centre (${fmt(r.crate[0], 2)}, ${fmt(r.crate[1], 2)}) m; start (${fmt(r.start[0], 2)}, ${fmt(r.start[1], 2)}); goal (${fmt(r.goal[0], 2)}, ${fmt(r.goal[1], 2)}).`);
    return lines;
  }
}
installProperties(DiscDoorway, 'disc-doorway', { radius: (r) => r.radius, disc: (r) => r.disc });
