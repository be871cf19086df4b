// <disc-doorway>: Choset's figure 3.5 with numbers. A 4 × 5 m room with a 0.6 m doorway, one crate, three discs;
// the grown map (C-obstacle) for the selected disc, the shortest path when there is one, the free components when
// there is not. Every number and every shape comes from the wasm core; this file only wires events and words.
import { CspaceElement, h, fmt } from './base.js';

const DISCS = ['point', 'rusty', 'custom'];
const ITEMS = ['crate', 'start', 'goal'];
const m = (x, d = 2) => `${fmt(x, d)} m`;
const plural = (n, one, many) => `${n} ${n === 1 ? one : many}`;

export class DiscDoorway extends CspaceElement {
  static get observedAttributes() {
    return ['radius', 'disc'];
  }

  build() {
    const id = `cs-door-${Math.random().toString(36).slice(2, 8)}`;
    this._id = id;
    this.classList.add('cs-doorway');
    this.canvas = h('canvas', { class: 'cs-canvas cs-room', tabindex: 0, role: 'img',
      'aria-label': 'The 4 by 5 metre room seen from above, with a metre grid: the dividing wall with its doorway, the crate, and in amber the map grown by the selected disc\'s radius. Drag the crate, the start or the goal; or focus here, pick one below and move it with the arrow keys (Shift for 10 cm steps).' });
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
    this.pick = h('select', { id: `${id}-pick`, class: 'cs-pick' },
      ...ITEMS.map((it) => h('option', { value: it, text: it })));
    this.resetBtn = h('button', { type: 'button', class: 'cs-reset', text: 'Reset room' });
    this.savePngBtn = h('button', { type: 'button', class: 'cs-save', text: 'Save PNG' });
    this.readoutBox = h('div', { class: 'cs-readout', 'aria-live': 'polite', 'aria-atomic': 'true' });
    this.legend = h('p', { class: 'cs-legend' });
    this.errorBox = h('div', { class: 'cs-error', role: 'alert', hidden: true });
    this.append(
      h('div', { class: 'cs-figs' },
        h('figure', { class: 'cs-fig cs-room-fig' }, this.canvas,
          h('figcaption', { text: 'Slate: walls and crate. Amber: the grown map, where the disc\'s centre may not go. Blue: the disc at start and goal. Purple: the shortest path.' })),
        h('div', { class: 'cs-side' },
          h('div', { class: 'cs-controls' },
            discs,
            h('span', { class: 'cs-rctl' },
              h('label', { for: `${id}-r`, text: 'Your radius ' }), this.slider,
              h('label', { for: `${id}-rn`, class: 'cs-vh', text: 'Your radius in metres' }), this.number,
              h('span', { 'aria-hidden': 'true', text: ' m' })),
            h('span', { class: 'cs-rctl' },
              h('label', { for: `${id}-pick`, text: 'Arrow keys move the ' }), this.pick),
            this.resetBtn, this.savePngBtn),
          h('p', { class: 'cs-note', id: `${id}-rnote`, text: 'Moving the slider selects your disc. The doorway is 0.6 m wide: watch what happens near 0.30 m.' }),
          this.readoutBox, this.legend, this.errorBox)));
  }

  mount(wasm) {
    this._handle = new wasm.Doorway();
    this.applyAttrs();
    this.wire();
  }

  /** Applies `radius` (which selects your disc) then `disc`, so at mount an explicit `disc` wins and later the
   * attribute set last wins. A bad value fails with a message naming what is accepted and keeps the previous state. */
  applyAttrs(only = null) {
    const r = this.getAttribute('radius');
    const d = this.getAttribute('disc');
    if (r != null && (!only || only === 'radius')) {
      this.guard(() => {
        this._handle.setRadius(r.trim() === '' ? NaN : Number(r));
        this._handle.setDisc('custom');
      });
    }
    if (d != null && (!only || only === 'disc')) this.guard(() => this._handle.setDisc(d));
  }

  attributeChangedCallback(name, old, value) {
    if (!this._handle || old === value || value == null) return;
    this.clearError();
    this.applyAttrs(name);
    this.repaint();
  }

  get radius() {
    return this._readout?.radius;
  }
  set radius(v) {
    this.setAttribute('radius', String(v));
  }
  get disc() {
    return this._readout?.disc;
  }
  set disc(v) {
    this.setAttribute('disc', String(v));
  }

  /** Where a room point (metres) is on the canvas, in CSS pixels relative to the canvas. */
  worldToScreen(x, y) {
    return this._handle ? Array.from(this._handle.worldToScreen(x, y)) : null;
  }

  setFocusRole(role) {
    this.guard(() => {
      this._handle?.setFocus(role);
      this.repaint();
    });
  }

  /** Sets your radius from a control; out-of-range input shows the error and keeps the state. */
  setRadiusFromControl(value) {
    this.clearError();
    this.act((hd) => {
      hd.setRadius(value.trim() === '' ? NaN : Number(value));
      hd.setDisc('custom');
    });
  }

  /** The state a permalink carries: the disc, the custom radius, and where the crate, start and goal are. */
  linkState() {
    const r = this._readout;
    return { disc: r.disc, radius: r.customRadius, crate: r.crate, start: r.start, goal: r.goal };
  }

  applyLinkState(state) {
    const hd = this._handle;
    const pair = (v) => Array.isArray(v) && v.length === 2 && v.every(Number.isFinite);
    if (Number.isFinite(state.radius)) hd.setRadius(state.radius);
    if (typeof state.disc === 'string') hd.setDisc(state.disc);
    if (pair(state.crate)) hd.moveCrate(state.crate[0], state.crate[1]);
    if (pair(state.start)) hd.moveStart(state.start[0], state.start[1]);
    if (pair(state.goal)) hd.moveGoal(state.goal[0], state.goal[1]);
  }

  get canvases() {
    return [this.canvas];
  }

  wire() {
    const at = (e) => CspaceElement.pointerAt(e, this.canvas);
    this.listen(this.canvas, 'pointerdown', (e) => {
      const [x, y] = at(e);
      const grabbed = this.guard(() => this._handle.pointerDown(x, y));
      if (grabbed && grabbed !== 'none') {
        e.preventDefault();
        this.canvas.focus({ preventScroll: true });
        this.pick.value = grabbed;
        this._dragging = true;
        this.canvas.style.cursor = 'grabbing';
      }
      this.repaint();
    });
    this.listen(this.canvas, 'pointermove', (e) => {
      if (this._dragging) return;
      const [x, y] = at(e);
      this.act((hd) => {
        const changed = hd.pointerMove(x, y);
        this.canvas.style.cursor = hd.itemAt(x, y) === 'none' ? '' : 'grab';
        return changed;
      });
    });
    this.listen(this.canvas, 'pointerleave', () => !this._dragging && this.act((hd) => hd.pointerLeave()));
    // Drags listen on the document, so they survive leaving the canvas.
    this.listen(document, 'pointermove', (e) => {
      if (!this._dragging) return;
      const [x, y] = at(e);
      this.act((hd) => hd.pointerMove(x, y));
    });
    const up = () => {
      if (!this._dragging) return;
      this._dragging = false;
      this.canvas.style.cursor = '';
      this.act((hd) => hd.release());
    };
    this.listen(document, 'pointerup', up);
    this.listen(document, 'pointercancel', up);
    // Keyboard: the picker chooses, arrows move it (2 cm, Shift 10 cm); n cycles the picker.
    const dirs = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    this.listen(this.canvas, 'keydown', (e) => {
      const d = dirs[e.key];
      if (d) {
        e.preventDefault();
        const s = e.shiftKey ? 0.1 : 0.02;
        this.act((hd) => {
          hd.select(this.pick.value);
          return hd.nudge(d[0] * s, d[1] * s);
        });
      } else if (e.key === 'n' || e.key === 'N') {
        const k = ITEMS.indexOf(this.pick.value);
        this.pick.value = ITEMS[(k + (e.key === 'n' ? 1 : ITEMS.length - 1)) % ITEMS.length];
        this.act((hd) => hd.select(this.pick.value));
      }
    });
    this.listen(this.canvas, 'focus', () => this.act((hd) => {
      hd.select(this.pick.value);
      hd.setKeyboardFocus(true);
    }));
    this.listen(this.canvas, 'blur', () => this.act((hd) => hd.setKeyboardFocus(false)));
    this.listen(this.pick, 'change', () => this.act((hd) => hd.select(this.pick.value)));
    // Disc and radius.
    for (const d of DISCS) {
      this.listen(this.radios[d], 'change', () => {
        if (!this.radios[d].checked) return;
        this.clearError();
        this.act((hd) => hd.setDisc(d));
      });
    }
    this.listen(this.slider, 'input', () => this.setRadiusFromControl(this.slider.value));
    this.listen(this.number, 'change', () => this.setRadiusFromControl(this.number.value));
    this.listen(this.resetBtn, 'click', () => this.act((hd) => hd.resetRoom()));
    this.listen(this.savePngBtn, 'click', () => CspaceElement.savePng(this.canvas, 'doorway.png'));
  }

  renderReadout(r) {
    for (const d of DISCS) this.radios[d].checked = r.disc === d;
    const custom = String(r.customRadius);
    if (this.slider.value !== custom) this.slider.value = custom;
    if (document.activeElement !== this.number) this.number.value = custom;
    if (this.pick.value !== r.selected && !this._dragging) this.pick.value = r.selected;
    const name = { point: 'The point', rusty: 'Rusty', custom: 'Your disc' }[r.disc];
    const rr = fmt(r.radius, 3);
    const lines = [];
    lines.push(`${name}, r = ${rr} m. Free area of its configuration space: ${fmt(r.freeArea, 4)} m² (exact).`);
    lines.push(`The crate's C-obstacle: ${fmt(r.crateArea, 2)} + ${rr} × ${fmt(r.cratePerimeter, 2)} + π × ${rr}² = ${fmt(r.crateArea, 4)} + ${fmt(r.crateStripArea, 4)} + ${fmt(r.crateCornerArea, 4)} = ${fmt(r.crateCobstacleArea, 4)} m² (closed form: area + r·perimeter + πr²). The polygon drawn, ${r.chordsPerTurn} chords per turn, has ${fmt(r.crateChordArea, 5)} m².`);
    const gap = `The narrowest gap between start and goal is ${m(r.doorwayGap, 3)} wide (the doorway, unless the crate makes a narrower one)`;
    if (r.doorwayLeft > 0) {
      lines.push(`${gap}; the grown walls leave ${m(r.doorwayLeft, 3)} of it for the disc's centre: ${m(r.clearancePerSide, 3)} to spare on each side.`);
    } else if (r.doorwayLeft === 0) {
      lines.push(`${gap}; the grown walls just touch: nothing to spare.`);
    } else {
      lines.push(`${gap}; the grown walls overlap there by ${m(-r.doorwayLeft, 3)} (${m(-r.clearancePerSide, 3)} on each side): the disc does not fit.`);
    }
    lines.push(`Free space: ${plural(r.freeComponents, 'component', 'components')} (on a ${fmt(r.latticeCell, 2)} m lattice).`);
    let path;
    if (r.pathExists) {
      path = `Path from start to goal: yes, ${m(r.pathLength, 3)} long (purple).`;
    } else if (!r.startFree || !r.goalFree) {
      const which = !r.startFree && !r.goalFree ? 'start and goal are' : !r.startFree ? 'the start is' : 'the goal is';
      path = `Path from start to goal: none — ${which} in collision for this disc.`;
    } else {
      path = 'Path from start to goal: none — they lie in different components; no search can join them.';
    }
    lines.push(`${path} Start and goal separate at r = ${m(r.closingRadius, 3)}.`);
    lines.push(`Crate centre (${fmt(r.crate[0], 2)}, ${fmt(r.crate[1], 2)}) m; start (${fmt(r.start[0], 2)}, ${fmt(r.start[1], 2)}); goal (${fmt(r.goal[0], 2)}, ${fmt(r.goal[1], 2)}).`);
    this.readoutBox.replaceChildren(...lines.map((t) => h('p', { text: t })));
    this.legend.replaceChildren();
    if (r.freeComponents >= 2) {
      this.legend.append(
        h('span', { class: 'cs-swatch cs-tint-start', 'aria-hidden': 'true' }), h('span', { text: ' the start\'s component  ' }),
        h('span', { class: 'cs-swatch cs-tint-goal', 'aria-hidden': 'true' }), h('span', { text: ' the goal\'s component' }));
      if (r.freeComponents > 2 || r.startComponent === r.goalComponent) {
        this.legend.append(h('span', { class: 'cs-swatch cs-tint-other', 'aria-hidden': 'true' }), h('span', { text: ' any other' }));
      }
    }
    this.legend.hidden = r.freeComponents < 2;
  }
}
