// <minkowski-studio>: the Minkowski Studio. A convex robot and a convex obstacle; the C-obstacle QO(θ) built by the
// star algorithm one merge step at a time, the exact SE(2) slices stacked along θ, and GJK on the Minkowski
// difference with its certificate; a live table of the Type A / Type B contacts. All geometry runs in wasm.
import { syncPicker } from './dom.js';
import { CspaceElement, h, setText, syncChildren, update } from './base.js';
import { installProperties } from './properties.js';
import { fmt, plural } from './format.js';

const MODES = [
  ['star', 'Star algorithm'],
  ['stack', 'SE(2) stack'],
  ['gjk', 'GJK distance'],
];
const CAPTIONS = {
  star: ['Plane: grey obstacle, blue robot at its pose, amber QO(θ) growing step by step',
    'The normal circle: negated robot normals (blue) and obstacle normals (grey), in merged order'],
  stack: ['Plane: the exact slice QO(θ) at the current heading',
    'SE(2): 24 exact slices stacked along a vertical θ axis; drag (or use the arrow keys) to rotate'],
  gjk: ['Plane: the robot at its pose, the obstacle, and the nearest pair GJK finds',
    'Z = robot ⊖ obstacle with the origin: GJK walks toward the origin one support point at a time'],
};
const NOTES = {
  star: 'Both normal lists are already sorted around the circle, so merging them is one pass: n_R + n_W steps build the whole C-obstacle. No pair of vertices is ever searched.',
  stack: 'Each slice is exact: the star algorithm run at that heading. The gaps between slices are untested. A motion that turns between two slices passes through headings that no slice checked, just as the arm\u2019s raster checks cell centres only.',
  gjk: 'GJK never builds Z. Each iteration asks each body for one support vertex, so a step costs n_A + n_B dot products. At the end, the line through x perpendicular to x has all of Z on its far side: that line is the proof. Z is the star mode\u2019s C-obstacle turned through the origin and moved to the robot: Z = p \u2212 QO(θ) for the robot at p, so the origin lies in Z exactly when p lies in QO(θ).',
};
const STEP_WORD = { star: 'Step', stack: 'Slice', gjk: 'Iteration' };

const num = (x, d = 2) => fmt(x, d);
const pt = (p, d = 2) => `(${num(p[0], d)}, ${num(p[1], d)})`;
const degs = (x) => `${num(x, Number.isInteger(Math.round(x * 1e9) / 1e9) ? 0 : 1)}°`;
const signed = (x, d = 3) => (x > 0 ? `+${num(x, d)}` : num(x, d));

export class MinkowskiStudio extends CspaceElement {
  static tag = 'minkowski-studio';

  build() {
    const id = `cs-studio-${Math.random().toString(36).slice(2, 8)}`;
    this.classList.add('cs-studio');
    this.modeButtons = MODES.map(([m, label]) =>
      h('button', { type: 'button', class: 'cs-studio-mode', 'data-mode': m, 'aria-pressed': 'false', text: label }));
    this.plane = h('canvas', { class: 'cs-canvas cs-studio-plane', tabindex: 0,
      'data-how': 'Plane: the obstacle, the robot at its pose and the C-obstacle. Drag a vertex to reshape a body, drag the robot to move it; or focus here, choose a handle in the picker and move it with the arrow keys (Shift for larger steps, N to pick the next handle).' });
    this.aux = h('canvas', { class: 'cs-canvas cs-studio-aux', tabindex: 0,
      'data-how': 'Second view: the normal circle, the SE(2) stack or the Minkowski difference, depending on the mode. In the stack, drag or use the arrow keys to rotate the view.' });
    this.planeCap = h('figcaption');
    this.auxCap = h('figcaption');
    this.prevBtn = h('button', { type: 'button', class: 'cs-prev', text: '◀ Previous' });
    this.nextBtn = h('button', { type: 'button', class: 'cs-next', text: 'Next ▶' });
    this.playBtn = h('button', { type: 'button', class: 'cs-play', 'aria-pressed': 'false', text: 'Play' });
    this.stepRange = h('input', { type: 'range', min: 0, max: 7, step: 1, id: `${id}-step`, class: 'cs-step' });
    this.stepLabel = h('label', { for: `${id}-step`, text: 'Step ' });
    this.stepOut = h('output', { for: `${id}-step` });
    this.thetaRange = h('input', { type: 'range', min: -180, max: 180, step: 1, id: `${id}-theta`, class: 'cs-theta' });
    this.thetaOut = h('output', { for: `${id}-theta` });
    this.bruteBtn = h('button', { type: 'button', class: 'cs-brute', 'aria-pressed': 'false', text: 'Brute-force hull' });
    this.yaw = h('input', { type: 'range', min: -180, max: 180, step: 1, id: `${id}-yaw`, class: 'cs-yaw' });
    this.yawWrap = h('span', { class: 'cs-studio-group' }, h('label', { for: `${id}-yaw`, text: 'Rotate view ' }), this.yaw);
    this.qaBtn = h('button', { type: 'button', class: 'cs-qa', 'aria-pressed': 'false', text: 'qa' });
    this.qbBtn = h('button', { type: 'button', class: 'cs-qb', 'aria-pressed': 'false', text: 'qb' });
    this.atWrap = h('span', { class: 'cs-studio-group', role: 'group', 'aria-label': 'Figure F.7 poses' },
      h('span', { text: 'F.7 pose ' }), this.qaBtn, this.qbBtn);
    this.picker = h('select', { id: `${id}-pick`, class: 'cs-pick' });
    this.saveBtn = h('button', { type: 'button', class: 'cs-save', text: 'Save PNG' });
    this.note = h('p', { class: 'cs-note' });
    this.merged = h('ol', { class: 'cs-studio-merged', 'aria-label': 'The merged normal list, one step per entry' });
    this.tableCap = h('caption');
    this.tbody = h('tbody');
    this.table = h('table', { class: 'cs-studio-contacts' }, this.tableCap,
      h('colgroup', {}, ...['22%', '12%', '24%', '42%'].map((w) => h('col', { class: `cs-w${parseInt(w, 10)}` }))),
      h('thead', {}, h('tr', {},
        h('th', { scope: 'col', text: 'contact' }), h('th', { scope: 'col', text: 'type' }),
        h('th', { scope: 'col', text: 'half-plane value f(q)' }), h('th', { scope: 'col', text: 'holds (f ≤ 0)?' }))),
      this.tbody);
    this.readoutBox = h('div', { class: 'cs-readout' });
    this.errorBox = h('div', { class: 'cs-error', role: 'alert', hidden: true });
    this.append(
      h('div', { class: 'cs-studio-modes', role: 'group', 'aria-label': 'Mode' }, ...this.modeButtons),
      h('div', { class: 'cs-figs' },
        h('figure', { class: 'cs-fig' }, this.plane, this.planeCap),
        h('figure', { class: 'cs-fig' }, this.aux, this.auxCap)),
      // The stepper has a row of its own: on a phone it stays at the foot of the screen while the plane is in view,
      // so a reader can step the merge and watch it (issue 33.4).
      h('div', { class: 'cs-controls cs-local cs-stepper', role: 'group', 'aria-label': 'Steps' },
        h('span', { class: 'cs-studio-group' }, this.prevBtn, this.nextBtn, this.playBtn),
        h('span', { class: 'cs-studio-group' }, this.stepLabel, this.stepRange, this.stepOut)),
      h('div', { class: 'cs-controls' },
        h('span', { class: 'cs-studio-group' }, h('label', { for: `${id}-theta`, text: 'Heading θ ' }), this.thetaRange, this.thetaOut),
        this.bruteBtn, this.yawWrap, this.atWrap,
        h('span', { class: 'cs-studio-group' }, h('label', { for: `${id}-pick`, text: 'Arrow keys move ' }), this.picker),
        this.saveBtn),
      this.note, this.readoutBox, this.errorBox, this.merged, this.table);
  }

  /** What a bad `preset` or `scene` attribute leaves on screen. */
  get fallbackNote() {
    return `the ${this._handle.readout().preset} preset`;
  }

  /** A handle in its default state (the attributes are applied after). */
  createHandle(wasm) {
    // The star preset until the attributes say otherwise: a bad preset shows its message over a working studio.
    return new wasm.Studio('star');
  }

  /** A new preset keeps the bodies, heading, pose and mode the other attributes ask for. */
  afterAttr(name) {
    if (name === 'preset') this.applyAttrs(['robot', 'obstacle', 'theta', 'at', 'mode']);
  }

  // Properties reflect the current state; setting one sets its attribute (which validates).
  /** The robot's reference point [x, y] in metres. */
  get pose() {
    return this._readout?.pose ?? null;
  }
  set pose(p) {
    this.act((m) => this.setProperty('pose', [Number(p[0]), Number(p[1])]));
  }

  /** Where vertex k of "robot" (at its pose) or "obstacle" is on the plane canvas, in CSS pixels. */
  vertexToScreen(body, k) {
    const r = this._readout;
    const p = r && (body === 'robot' ? r.placed : r.obstacle)[k];
    return p ? this.worldToScreen(p[0], p[1]) : null;
  }

  /** What the keyboard help calls each canvas. */
  get canvasNames() {
    return ['plane', 'second view'];
  }

  get canvases() {
    return [this.plane, this.aux];
  }

  wire() {
    this.wireCanvases();
    for (const b of this.modeButtons) this.listen(b, 'click', () => this.setAttribute('mode', b.dataset.mode));
    this.listen(this.picker, 'change', () => this.act((m) => m.act('pick', [Number(this.picker.value)])));
    // A row of the step list under the pointer lights its edge, vertex and arrow.
    this.listen(this.merged, 'pointerover', (e) => {
      const li = e.target.closest('li[data-step]');
      if (li) this.act((m) => m.act('hover-step', [Number(li.dataset.step)]));
    });
    this.listen(this.merged, 'pointerleave', () => this.act((m) => m.act('hover-step', [0])));
    // Steppers.
    this.listen(this.prevBtn, 'click', () => this.act((m) => m.act('prev', [])));
    this.listen(this.nextBtn, 'click', () => this.act((m) => m.act('next', [])));
    this.listen(this.stepRange, 'input', () => this.act((m) => m.act('step', [Number(this.stepRange.value)])));
    this.listen(this.playBtn, 'click', () => this.setPlaying(!this._playing));
    this.listen(this.thetaRange, 'input', () => {
      this.clearError();
      this.act((m) => m.set('theta', this.thetaRange.value));
    });
    this.listen(this.bruteBtn, 'click', () => this.act((m) => m.act('brute', [this._readout?.showBruteForce ? 0 : 1])));
    this.listen(this.yaw, 'input', () => this.act((m) => m.act('yaw', [Number(this.yaw.value)])));
    this.listen(this.qaBtn, 'click', () => this.setAttribute('at', 'qa'));
    this.listen(this.qbBtn, 'click', () => this.setAttribute('at', 'qb'));
    this.listen(this.saveBtn, 'click', () => this.savePng());
  }

  /** Saved figures are named by the mode shown: minkowski-star.png, minkowski-gjk.svg, … */
  get figureName() {
    return `minkowski-${this._readout?.mode ?? 'star'}`;
  }

  setPlaying(on) {
    this._playing = on;
    this.playBtn.textContent = on ? 'Pause' : 'Play';
    this.playBtn.setAttribute('aria-pressed', String(on));
    this.stopAnimation('play');
    if (!on) return;
    if (this._readout?.atEnd) this.act((m) => m.act('step', [this._readout.stepper[1]]));
    // One step every 0.7 s, on the page's animation loop.
    let waited = 0;
    this.animate('play', (dt) => {
      if (!this._playing || !this._handle) return false;
      if ((waited += dt) < 0.7) return true;
      waited = 0;
      let moved = false;
      this.act((m) => (moved = m.act('next', [])));
      if (moved && !this._readout?.atEnd) return true;
      this.setPlaying(false);
      return false;
    });
  }

  stopLoop() {
    this._playing = false;
    this.stopAnimation('play');
    this.stopAnimation('tween');
  }

  /** Plays a new star step as one scene: the robot copy slides along its edge while the scan hand on the normal
   * circle turns (the model draws both from `tween`); instant under prefers-reduced-motion. */
  animateStep(step) {
    if (step === this._shownStep) return;
    this._shownStep = step;
    this.stopAnimation('tween');
    const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
    if (reduced || !step) return;
    const t0 = performance.now();
    this.act((m) => m.act('tween', [0]));
    this.animate('tween', (dt, now) => {
      if (!this._handle) return false;
      const t = Math.min(1, (now - t0) / 450);
      this.act((m) => m.act('tween', [t]));
      return t < 1;
    });
  }

  /** What each canvas shows now, for screen readers. */
  canvasTexts(r) {
    const apart = r.collision ? 'the bodies overlap' : `apart: ${r.separating} separates them`;
    const plane = `Plane: robot at (${num(r.pose[0])}, ${num(r.pose[1])}), θ = ${degs(r.theta)}; QO(θ) has ${plural(r.vertexCount, 'vertex', 'vertices')}, area ${num(r.area, 3)} m²; ${apart}.`;
    const aux = {
      star: `Normal circle: step ${r.step} of ${r.steps}${r.current ? `, ${r.current.entry} at ${degs(r.current.angleDeg)}` : ''}.`,
      stack: `SE(2) stack of ${r.slices} exact slices, viewed from ${degs(r.yaw)}.`,
      gjk: `Minkowski difference Z with the origin: ${r.gjk.intersecting ? 'the origin is inside Z' : `distance ${num(r.gjk.distance, 3)} m`}, iteration ${r.gjk.shown} of ${r.gjk.iterations}.`,
    }[r.mode];
    return [plane, aux];
  }

  renderReadout(r) {
    if (r.mode === 'star') queueMicrotask(() => this.animateStep(r.step));
    this.syncControls(r);
    this.syncMerged(r);
    this.syncContacts(r);
    // Rewrite the live region only when its words change, so hovering does not make a screen reader repeat itself.
    const lines = MinkowskiStudio.sentences(r);
    const said = lines.join('\n');
    if (said !== this._said) {
      this._said = said;
      this.writeSentences(() => lines.map((t) => h('p', { text: t })));
    }
  }

  /** The mode's buttons, captions and steppers, and the controls each mode shows. */
  syncControls(r) {
    const mode = r.mode;
    for (const b of this.modeButtons) update(b, { 'aria-pressed': b.dataset.mode === mode });
    update(this, { 'data-mode': mode });
    const [cp, ca] = CAPTIONS[mode];
    setText(this.planeCap, cp);
    setText(this.auxCap, ca);
    setText(this.note, NOTES[mode]);
    const [v, lo, hi] = r.stepper;
    update(this.stepRange, { min: String(lo), max: String(hi), value: String(v) });
    setText(this.stepLabel, `${STEP_WORD[mode]} `);
    // In the stack the slices are headings: the heading slider (and Previous/Next) choose them, so the step
    // slider would only duplicate it.
    update(this.stepRange.parentElement, { hidden: mode === 'stack' });
    setText(this.stepOut, mode === 'stack' ? `${v + 1} of ${hi + 1}` : `${v} of ${hi}`);
    update(this.prevBtn, { disabled: mode !== 'stack' && v <= lo });
    update(this.nextBtn, { disabled: mode !== 'stack' && v >= hi });
    update(this.thetaRange, { value: String(Math.round(r.theta)) });
    setText(this.thetaOut, degs(r.theta));
    update(this.bruteBtn, { hidden: mode !== 'star', 'aria-pressed': r.showBruteForce });
    update(this.yawWrap, { hidden: mode !== 'stack' });
    update(this.yaw, { value: String(Math.round(r.yaw)) });
    update(this.atWrap, { hidden: r.preset !== 'contacts_f7' });
    update(this.qaBtn, { 'aria-pressed': r.at === 'qa' });
    update(this.qbBtn, { 'aria-pressed': r.at === 'qb' });
    update(this.merged, { hidden: mode !== 'star' });
    update(this.plane.style, { cursor: r.hover === 'vertex' ? 'grab' : r.hover === 'robot' ? 'move' : '' });
    update(this.aux.style, { cursor: mode === 'stack' ? 'grab' : '' });
    syncPicker(this.picker, r.picks, r.pick);
  }

  /** The star algorithm's merged list of edges, the current step marked. */
  syncMerged(r) {
    syncChildren(this.merged, r.merged.map((e, k) => {
      const s = r.scan[k];
      const li = h('li', { class: k < r.step ? 'cs-done' : '', 'data-step': k + 1 },
        `${e.label} at ${degs(e.angleDeg)} — Type ${s.kind} (${s.label}): ${s.slid}, to point ${s.point} ${pt(s.to)}`);
      if (k + 1 === r.step) li.setAttribute('aria-current', 'step');
      return li;
    }));
  }

  /** The contacts table, the separating contact's row marked. */
  syncContacts(r) {
    setText(this.tableCap, `Applicable contacts with the robot at (${num(r.pose[0])}, ${num(r.pose[1])}), θ = ${degs(r.theta)}: ${r.collision ? 'every half-plane holds, so the bodies overlap' : 'a row with f > 0 puts the bodies on opposite sides of its line: they are apart'}`);
    syncChildren(this.tbody, r.contacts.map((c) => {
      const sep = c.label === r.separating;
      return h('tr', { class: c.holds ? '' : sep ? 'cs-apart cs-separating' : 'cs-apart' },
        h('th', { scope: 'row', text: c.label }),
        h('td', { text: c.kind }),
        h('td', { text: signed(c.value) }),
        h('td', { text: c.holds ? 'yes' : sep ? 'no: apart, the separating line (drawn)' : 'no: apart along this line' }));
    }));
  }

  /** The readout in words: the mode's step, QO(θ) against the brute-force hull, and the contacts' verdict. */
  static sentences(r) {
    const sep = r.separating
      ? `${r.separating} has f = ${signed(r.contacts.find((c) => c.label === r.separating).value)} > 0, so its line separates the bodies: no collision, and that line proves it`
      : 'every f ≤ 0, every half-plane holds: the bodies overlap';
    return [
      MinkowskiStudio.modeSentence(r),
      `QO(${degs(r.theta)}) has ${r.vertexCount} vertices and area ${num(r.area, 3)} m²; the brute-force hull of all o_j − r_i ${r.bruteForceAgrees ? 'agrees: the same polygon' : 'does not agree'}.`,
      `Robot at (${num(r.pose[0])}, ${num(r.pose[1])}), θ = ${degs(r.theta)}: ${r.contacts.length} applicable contacts; ${sep}.`,
    ];
  }

  /** Where the mode is: the star's step, the stack's slice, or GJK's iteration. */
  static modeSentence(r) {
    if (r.mode === 'star') {
      const c = r.current;
      if (!c) return `Step 0 of ${r.steps}: the scan starts at point 0, the vertex pair extreme in +x, ${pt(r.emitted[0])}.`;
      const closes = c.point === 0 ? ', back where the scan began: QO(θ) is closed' : '';
      return `Step ${r.step} of ${r.steps}: ${c.entry} at ${degs(c.angleDeg)}. Type ${c.kind} (${c.label}): ${c.slid}, reaching point ${c.point} ${pt(c.to)}${closes}.`;
    }
    if (r.mode === 'stack') {
      return `${r.slices} exact slices, 15° apart. The heading ${degs(r.theta)} ${r.onSlice ? `is slice ${r.sliceIndex + 1} of ${r.slices}` : 'lies between two slices: its exact slice is drawn in place, but the stack itself never tested it'}.`;
    }
    const g = r.gjk;
    if (g.last) {
      return g.intersecting
        ? `GJK, ${plural(g.iterations, 'iteration')}: the origin lies inside Z, so the bodies overlap (distance 0, common point ${pt(g.witnessA)}).`
        : `GJK, ${plural(g.iterations, 'iteration')}: distance ${num(g.distance, 3)} m, from ${pt(g.witnessA, 3)} on the robot to ${pt(g.witnessB, 3)} on the obstacle. The line through x perpendicular to x is the certificate.`;
    }
    const xn = Math.hypot(g.nearest[0], g.nearest[1]);
    return `GJK iteration ${g.shown} of ${g.iterations}: simplex of ${plural(g.simplex.length, 'point')}, nearest point x = ${pt(g.nearest, 3)} at ${num(xn, 3)} m, support point z = ${pt(g.support, 3)}.`;
  }
}
installProperties(MinkowskiStudio, 'minkowski-studio', { robot: (r) => r.robot, obstacle: (r) => r.obstacle, theta: (r) => r.theta, mode: (r) => r.mode, preset: (r) => r.preset, at: (r) => r.at ?? null });
