// <cspace-morph>: the C-Space Morph. A workspace with Reach and its obstacles beside the torus chart of joint
// angles; drag an obstacle and its C-obstacle changes on every pointer move. All geometry runs in wasm.
import { syncPicker } from './dom.js';
import { CspaceElement, h, setText } from './base.js';
import { installProperties, sceneProperty } from './properties.js';
import { count, deg, elbowWords, fmt, pair, pct, plural } from './format.js';
import { TorusGl } from './torus-gl.js';

export class CspaceMorph extends CspaceElement {
  static tag = 'cspace-morph';

  build() {
    const id = `cs-morph-${Math.random().toString(36).slice(2, 8)}`;
    this.ws = h('canvas', { class: 'cs-canvas cs-ws', tabindex: 0,
      'data-how': 'Workspace: the arm Reach and the obstacles. Drag an obstacle, or focus here and move the selected obstacle with the arrow keys; drag the arm tip to move it by inverse kinematics.' });
    this.chart = h('canvas', { class: 'cs-canvas cs-chart', tabindex: 0,
      'data-how': 'Torus chart of the joint angles, theta 1 across and theta 2 up, both from −180° to 180°; the C-obstacle in amber. Click to set the arm, or drag the start or goal marker; focus here and use the arrow keys to move the configuration, and n to move the start or the goal instead.' });
    this.buildTorusFigure(id);
    this.thick = h('input', { type: 'range', min: 0, max: 0.1, step: 0.005, id: `${id}-thick`, class: 'cs-thick' });
    this.thickOut = h('output', { for: `${id}-thick` });
    this.res1 = h('input', { type: 'radio', name: `${id}-res`, value: 1, id: `${id}-r1` });
    this.res2 = h('input', { type: 'radio', name: `${id}-res`, value: 2, id: `${id}-r2` });
    this.play = h('button', { type: 'button', class: 'cs-play', 'aria-pressed': 'false', text: 'Play',
      title: 'Play slides the first block around a loop while the arm turns; Stop puts both back where they were.' });
    this.playPath = h('button', { type: 'button', class: 'cs-play-path', 'aria-pressed': 'false', text: 'Play path', disabled: true,
      title: 'Play path walks the arm along the shortest path over free cells from the start to the goal.' });
    this.elbow = h('button', { type: 'button', class: 'cs-elbow', text: 'Flip elbow' });
    this.picker = h('select', { id: `${id}-pick`, class: 'cs-pick' });
    // The Certify control (§3.2.2): the sampled raster, its cells decided whole, or those refined 1 to 4 levels.
    this.cellsPick = h('select', { id: `${id}-cells`, class: 'cs-cells',
      title: 'Sampled: one test at each cell centre. Certified: every cell decided whole (free, mixed or occupied). Refined: mixed cells split into four, again and again.' },
      ...CspaceMorph.cellViews.map(([value, text]) => h('option', { value, text })));
    this.buildPlannerRow(id);
    this.pocketBtn = h('button', { type: 'button', class: 'cs-refine-pocket', text: 'Refine the pocket', hidden: true,
      title: 'Certify the cells and refine mixed ones three levels (0.125° cells on a 1° raster): is the pocket really apart?' });
    this.savePngBtn = h('button', { type: 'button', class: 'cs-save', text: 'Save PNG' });
    this.readoutBox = h('div', { class: 'cs-readout' });
    this.errorBox = h('div', { class: 'cs-error', role: 'alert', hidden: true });
    this.append(
      h('div', { class: 'cs-figs' },
        h('figure', { class: 'cs-fig' }, this.ws, h('figcaption', { text: 'Workspace (grey obstacles, blue arm)' })),
        h('figure', { class: 'cs-fig' }, this.chart, h('figcaption', { text: 'Torus T² chart: θ1 across, θ2 up; arrows mark the glued edges' })),
        this.torusFig),
      h('div', { class: 'cs-controls' },
        h('label', { for: `${id}-thick`, text: 'Link radius ' }), this.thick, this.thickOut,
        h('fieldset', { class: 'cs-res' }, h('legend', { text: 'Raster' }),
          this.res1, h('label', { for: `${id}-r1`, text: '1°' }), this.res2, h('label', { for: `${id}-r2`, text: '2°' })),
        h('span', { class: 'cs-group' }, h('label', { for: `${id}-pick`, text: 'Arrow keys move ' }), this.picker),
        h('span', { class: 'cs-group' }, h('label', { for: `${id}-cells`, text: 'Cells ' }), this.cellsPick, this.pocketBtn),
        h('span', { class: 'cs-group' }, h('label', { for: `${id}-planner`, text: 'Planner ' }), this.plannerPick),
        this.buildAngleSliders(),
        this.play, this.playPath, this.elbow, this.savePngBtn),
      this.planRow,
      h('p', { class: 'cs-note', text: 'A raster tests cell centres only: a free cell is a sample, not a proof. Cells ▸ certified decides whole cells instead.' }),
      this.readoutBox, this.errorBox);
  }

  /** The third panel: the chart glued into a torus, its WebGL2 picture under the canvas, and the roll controls. */
  buildTorusFigure(id) {
    this.torusCanvas = h('canvas', { class: 'cs-canvas cs-torus', tabindex: 0,
      'data-how': 'The same raster glued into a torus: theta 1 goes around the axis of the ring, theta 2 around the tube. Drag to turn it, or focus here and use the arrow keys; hover or tap a point to see the arm there.' });
    // The WebGL2 picture of the surface, handed here as an ImageBitmap by the page's one WebGL2 context (web/torus-gl.js).
    this.torusGlCanvas = h('canvas', { class: 'cs-torus-gl', 'aria-hidden': 'true', role: 'presentation' });
    this.rollBtn = h('button', { type: 'button', class: 'cs-roll', text: 'Unroll',
      title: 'Roll the square chart into a cylinder (gluing θ2’s edges) and then into the torus (gluing θ1’s), or back.' });
    this.glue = h('input', { type: 'range', min: 0, max: 2, step: 0.05, id: `${id}-glue`, class: 'cs-glue' });
    this.torusFig = h('figure', { class: 'cs-fig cs-torus-fig' },
      h('div', { class: 'cs-torus-stack' }, this.torusGlCanvas, this.torusCanvas),
      // One line: the canvas names the axes and the glued edges itself, and the note below says what a cell is.
      h('figcaption', { text: 'The chart glued into a torus' }),
      h('div', { class: 'cs-controls cs-local' },
        this.rollBtn, h('label', { for: `${id}-glue`, text: 'Glue ' }), this.glue));
  }

  /** The planner panel (issue 30): the planner's choice, and its recorded run stepped, played and scrubbed. */
  buildPlannerRow(id) {
    this.plannerPick = h('select', { id: `${id}-planner`, class: 'cs-planner' },
      ...CspaceMorph.planners.map(([value, text]) => h('option', { value, text })));
    this.planSteps = [-100, -10, -1, 1, 10, 100].map((d) => h('button', { type: 'button', class: 'cs-plan-step', 'data-d': d,
      text: d > 0 ? `+${d}` : `−${-d}`, 'aria-label': `${d > 0 ? 'forward' : 'back'} ${Math.abs(d)} step${Math.abs(d) > 1 ? 's' : ''}` }));
    this.planEnd = h('button', { type: 'button', class: 'cs-plan-end', text: 'To the end' });
    this.planPlay = h('button', { type: 'button', class: 'cs-plan-play', 'aria-pressed': 'false', text: 'Play run' });
    this.planScrub = h('input', { type: 'range', min: 0, max: 0, step: 1, id: `${id}-scrub`, class: 'cs-plan-scrub', 'aria-label': 'Step of the run' });
    this.planRow = h('div', { class: 'cs-controls cs-plan-row', hidden: true },
      ...this.planSteps, this.planEnd, this.planPlay, this.planScrub);
  }

  /** What a bad `preset` or `scene` attribute leaves on screen. */
  get fallbackNote() {
    const p = this.getAttribute('preset');
    return `the ${this.wasm?.scenePresets().includes(p) ? p : 'lab'} preset`;
  }

  /** A handle in its default state (the attributes are applied after). */
  createHandle(wasm) {
    // The lab until the attributes say otherwise: a bad preset or scene shows its message over a working widget.
    return new wasm.Morph('lab');
  }

  afterMount() {
    // The WebGL2 layer is made when the torus first shows (a context costs a 360 px phone about 20 ms of the
    // start); a fresh handle after Reset takes the one made before.
    this._glTried = false;
    if (this.gl || this.hasAttribute('torus')) this.startGl();
    const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
    if (this.hasAttribute('autoplay') && !reduced) this.setPlaying(true);
  }

  /** `autoplay` set or removed after start: play starts (not under prefers-reduced-motion) or stops. */
  flagChanged(name, on) {
    if (name !== 'autoplay') return super.flagChanged(name, on);
    const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
    this.setPlaying(on && !reduced);
  }

  /** A new preset keeps the resolution and thickness the attributes ask for. */
  afterAttr(name) {
    if (name === 'preset') this.applyAttrs(['resolution', 'thickness', 'torus', 'certify', 'refine', 'planner', 'plan-step']);
  }

  /** What the keyboard help calls each canvas. */
  get canvasNames() {
    return ['workspace', 'chart', 'torus'];
  }

  get canvases() {
    return [this.ws, this.chart, this.torusCanvas];
  }

  /** The figure's panels: the glued torus only when it shows (it is the last canvas). */
  get figureCanvases() {
    return this._readout?.torus.shown ? this.canvases : [this.ws, this.chart];
  }

  /** The torus panel in a saved figure: its WebGL2 layer, then the canvas over it. */
  drawPanel(ctx, c, x) {
    if (c === this.torusCanvas && this.gl) ctx.drawImage(this.torusGlCanvas, x, 0, c.width, c.height);
    ctx.drawImage(c, x, 0);
  }

  /** Where a configuration (degrees) is on the glued torus (the third canvas), in CSS pixels relative to it. */
  torusToScreen(d1, d2) {
    return this._handle ? Array.from(this._handle.toScreen(2, d1, d2)) : null;
  }

  /** The 2-D canvases now, and the WebGL2 layer under the torus at the next animation frame (once a frame however
   * many changes came before it), when the browser has one and the panel shows. */
  repaint() {
    super.repaint();
    if (!this._readout?.torus.shown) return;
    if (!this._glTried) this.startGl();
    // During a drag a torus scrolled out of view waits, as its canvas does (on a phone the block's drag drew it
    // every frame off screen: a long frame at CPU ×4); it is drawn when it comes back or the drag ends.
    if (this._drag && this._away?.has(2)) this._glStale = true;
    else this.drawGlSoon();
  }

  /** The WebGL2 layer drawn at the next animation frame, once however many changes came before it. */
  drawGlSoon() {
    this._glStale = false;
    if (this.gl && !this._glFrame) this._glFrame = requestAnimationFrame(() => this.drawGl());
  }

  /** The torus came back into view during a drag: its WebGL2 layer too. */
  updateArrived() {
    super.updateArrived();
    if (this._glStale && !this._away?.has(2)) this.drawGlSoon();
  }

  /** Makes the WebGL2 layer under the torus once, and tells the handle whether it paints the surface itself. */
  startGl() {
    this._glTried = true;
    this.gl ??= TorusGl.on(this.torusGlCanvas);
    if (this.gl) this.act((m) => m.act('torus-renderer', [1]));
  }

  drawGl() {
    this._glFrame = 0;
    const r = this._readout;
    if (!this.gl || !this._handle || !r?.torus.shown) return;
    if (this.guard(() => this.gl.draw(this._handle, r, this.torusCanvas)) === false) {
      // The page's WebGL2 context is gone: the canvas paints the surface from now on.
      this.gl = null;
      this.act((m) => m.act('torus-renderer', [0]));
    }
  }

  destroy() {
    if (this._glFrame) cancelAnimationFrame(this._glFrame);
    this._glFrame = 0;
    super.destroy();
    this.gl?.destroy();
    this.gl = null;
  }

  wire() {
    this.wireCanvases();
    this.listen(this.picker, 'change', () => this.act((m) => m.act('pick', [Number(this.picker.value)])));
    this.listen(this.thick, 'input', () => {
      this.clearError();
      this.act((m) => this.setOrWait(m, 'thickness', this.thick.value));
    });
    for (const r of [this.res1, this.res2]) {
      this.listen(r, 'change', () => r.checked && this.act((m) => this.setOrWait(m, 'resolution', r.value)));
    }
    this.listen(this.elbow, 'click', () => this.act((m) => m.act('toggle-elbow', [])));
    this.listen(this.cellsPick, 'change', () => {
      const [certify, refine] = this.cellsPick.value.split(':');
      this.act((m) => {
        m.set('certify', certify);
        m.set('refine', refine);
      });
    });
    this.listen(this.pocketBtn, 'click', () => this.act((m) => m.act('refine-pocket', [])));
    this.listen(this.plannerPick, 'change', () => this.act((m) => m.set('planner', this.plannerPick.value)));
    for (const b of this.planSteps) this.listen(b, 'click', () => this.act((m) => m.act('plan-step', [Number(b.dataset.d)])));
    this.listen(this.planEnd, 'click', () => this.act((m) => m.act('plan-end', [])));
    this.listen(this.planScrub, 'input', () => this.act((m) => m.set('plan-step', this.planScrub.value)));
    this.listen(this.planPlay, 'click', () => {
      this.act((m) => m.act('plan-play', [this._readout?.plan.playing ? 0 : 1]));
      this.syncLoop();
    });
    this.wireAngleSliders((a, b) => this.act((m) => m.set('q', `[${a}, ${b}]`)));
    this.listen(this.play, 'click', () => this.setPlaying(!this._readout?.playing));
    this.listen(this.playPath, 'click', () => this.setPathPlaying(!this._readout?.playingPath));
    this.listen(this.savePngBtn, 'click', () => this.savePng());
    this.listen(this.rollBtn, 'click', () => this.roll());
    this.listen(this.glue, 'input', () => this.act((m) => m.act('set-roll', [Number(this.glue.value)])));
  }

  /** Roll the square into the torus (or back), animated unless the reader prefers reduced motion: then it jumps. */
  roll() {
    const reduced = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches;
    if (reduced) {
      this.act((m) => m.act('set-roll', [this._readout?.torus.roll === 2 ? 0 : 2]));
      return;
    }
    this.act((m) => m.act('roll', []));
    this.syncLoop();
  }

  /** Play slides the first block around a loop while the arm turns; Stop puts both back. */
  setPlaying(on) {
    this._playing = on;
    this.act((m) => m.act('play', [on ? 1 : 0]));
    this.syncLoop();
  }

  /** Play path walks the arm from the start to the goal along the shortest path (§3.2.2); it stops at the goal. */
  setPathPlaying(on) {
    this._playing = on;
    this.act((m) => m.act('play-path', [on ? 1 : 0]));
    this.syncLoop();
  }

  /** One step a frame while the model plays (the block's loop or the path); the loop ends when the model stops,
   * whether at the goal, by Stop, or because the reader took hold of something. */
  syncLoop() {
    const playing = () => !!(this._readout?.playing || this._readout?.playingPath || this._readout?.torus.rolling || this._readout?.plan.playing);
    this._playing = playing();
    if (!this._playing || this.isAnimating('play')) return;
    this.animate('play', (dt) => {
      if (!this._playing || !this._handle) return false;
      this.act((m) => m.act('step', [dt]));
      return (this._playing = playing());
    });
  }

  stopLoop() {
    this._playing = false;
    this.stopAnimation('play');
  }

  /** The Certify control's choices: value "certify:refine", and the words. */
  static cellViews = [
    ['off:0', 'sampled'],
    ['on:0', 'certified'],
    ...[1, 2, 3, 4].map((d) => [`on:${d}`, `refined ${d} level${d > 1 ? 's' : ''}`]),
  ];

  /** The planner panel's choices: the `planner` property's value, and the words. */
  static planners = [['off', 'none'], ['bfs', 'breadth-first'], ['dijkstra', 'Dijkstra'], ['astar', 'A*'],
    ['field', 'potential field'], ['prm', 'PRM'], ['rrt', 'RRT']];

  /** The planner panel's controls from the readout. */
  renderPlan(p) {
    this.plannerPick.value = p.planner;
    this.planRow.hidden = p.planner === 'off';
    this.planScrub.max = String(p.steps);
    if (!this.planScrub.matches(':active')) this.planScrub.value = String(p.step);
    this.planScrub.setAttribute('aria-valuetext', `step ${p.step} of ${p.steps}`);
    setText(this.planPlay, p.playing ? 'Stop' : 'Play run');
    this.planPlay.setAttribute('aria-pressed', String(p.playing));
  }

  /** Deferred work, one step per animation frame after an edit (base.js refineLater): the certificate, a budget at a
   * time, and the buried preset's edge-test comparison, left by a drag step. */
  refinePending(r) {
    return !!(r?.certify.pending || r?.edgeTestPending);
  }

  renderReadout(r) {
    syncPicker(this.picker, r.obstacles.map((o) => o.name), r.pick);
    this.cellsPick.value = r.certify.on ? `on:${r.certify.depth}` : 'off:0';
    this.renderPlan(r.plan);
    this.pocketBtn.hidden = !r.pockets.some((p) => p.verdict !== 'joined' && p.verdict !== 'apart');
    setText(this.play, r.playing ? 'Stop' : 'Play');
    this.play.setAttribute('aria-pressed', String(r.playing));
    setText(this.playPath, r.playingPath ? 'Stop path' : 'Play path');
    this.playPath.setAttribute('aria-pressed', String(r.playingPath));
    this.playPath.disabled = !r.path;
    this.playPath.hidden = !r.start;
    this.ws.style.cursor = r.hoveredObstacle ? 'grab' : '';
    // While a raster waits for a Worker the controls keep what the reader asked for; the numbers are the state before.
    if (!r.computing) {
      this.thick.value = String(r.thickness);
      setText(this.thickOut, `${fmt(r.thickness * 100, 1)} cm`);
      this.res1.checked = r.resolutionDeg === 1;
      this.res2.checked = r.resolutionDeg === 2;
    } else {
      setText(this.thickOut, `${fmt(Number(this.thick.value) * 100, 1)} cm`);
    }
    this.torusFig.hidden = !r.torus.shown;
    setText(this.rollBtn, r.torus.rolling ? 'Stop' : r.torus.roll === 2 ? 'Unroll to the square' : 'Roll into a torus');
    this.rollBtn.setAttribute('aria-pressed', String(r.torus.rolling));
    if (!this.glue.matches(':active')) this.glue.value = String(r.torus.roll);
    this.glue.setAttribute('aria-valuetext', CspaceMorph.stageWords(r.torus));
    const lines = CspaceMorph.sentences(r);
    this.writeSentences(() => lines.map(([t, cls, quiet, states]) => h('p', { text: t, class: cls, 'data-quiet': quiet, 'data-states': states })));
    this.syncAngles(r.q, r.collides ? `collides: ${r.contacts.map((c) => `link ${c.link} meets ${c.obstacle}`).join(', ')}` : 'free');
  }

  /** The roll in words. */
  static stageWords(t) {
    return { square: 'the flat square', cylinder: 'a cylinder, θ2’s edges glued', torus: 'the torus, both pairs of edges glued' }[t.stage]
      ?? `rolling, ${fmt(t.roll * 50, 0)} % of the way to the torus`;
  }

  /** What each canvas shows now, for screen readers. */
  canvasTexts(r) {
    const blocks = r.obstacles.map((o) => `${o.name} at (${fmt(o.centre[0], 2)}, ${fmt(o.centre[1], 2)})`).join(', ');
    const arm = `arm at (${deg(r.q[0])}, ${deg(r.q[1])}), ${r.collides ? 'in collision' : 'free'}`;
    const path = r.path ? `, joined by a shortest path of ${plural(r.path.moves, 'move')}` : '';
    const query = r.start && r.goal ? `; start and goal ${r.sameComponent ? 'in the same' : 'in different'} free components${path}` : '';
    return [
      `Workspace: ${arm}; ${blocks}; the arrow keys move the ${r.obstacles[r.pick]?.name ?? 'block'}.`,
      `Torus chart: C-obstacle in ${plural(r.qoComponents, 'piece')} covering ${pct(r.percent, 1)}; free space in ${plural(r.freeComponents, 'component')}${query}; q at (${deg(r.q[0])}, ${deg(r.q[1])}).`,
      `Glued torus: the chart's raster shown as ${CspaceMorph.stageWords(r.torus)}, θ1 around the axis and θ2 around the tube, turned to ${deg(r.torus.yawDeg)} and tilted ${deg(r.torus.pitchDeg)}; free space in ${plural(r.freeComponents, 'component')}.`,
    ];
  }

  /** The full vertical bands in words: where link 1 alone collides, on the raster and (thin links) exactly. */
  static bandSentence(r) {
    const bands = r.fullRowBandsDeg.map(([a, b], k) => `${deg(a)} to ${deg(b)} (${deg(r.fullRowBandWidthsDeg[k])} of columns)`);
    const exact = r.link1Bands.map((b) => `${deg(b.widthDeg, 2)} for the ${b.obstacle}`);
    const then = exact.length ? `; exactly, the thin first link meets it over ${exact.join(', ')}` : '';
    return `Full vertical bands, where link 1 collides whatever θ2 is: θ1 from ${bands.join(' and ')}${then}.`;
  }

  /** The path in words: its length in moves and where it crosses the glued edges. */
  static pathSentence({ moves, wraps }) {
    const times = (n) => (n === 1 ? 'once' : n === 2 ? 'twice' : `${n} times`);
    const seams = [[wraps[0], 'θ1'], [wraps[1], 'θ2']].filter(([n]) => n > 0).map(([n, t]) => `crosses the ${t} glued edge ${times(n)}`);
    const how = seams.length ? `; it ${seams.join(' and ')}` : '; it crosses no glued edge';
    return `Shortest path over free cells: ${plural(moves, 'move')} from cell to neighbouring cell (the breadth-first distance)${how}.`;
  }

  /** What a naive edge-crossing test gets wrong on this scene (the buried preset). */
  static edgeSentence(r) {
    const here = r.swallowed.length
      ? ` Here ${r.swallowed.map((s) => `the ${s.obstacle} lies wholly inside link ${s.link}`).join(' and ')}: a collision no edge crossing shows.`
      : '';
    const redo = r.edgeTestPending ? ' (as before the last move: being redone)' : '';
    return `Edge-crossing test${redo}: it calls ${plural(r.edgeTestMisses, 'cell')} of the C-obstacle free (drawn in ink on the chart), where a block lies wholly inside a thick link and no edge crosses another; the capsule test counts them as collisions.${here}`;
  }

  /** "0.125° cells": a raster's cells refined `depth` levels. */
  static fineCells(resolution, depth) {
    return `${Number((resolution / 2 ** depth).toFixed(4))}° cells`;
  }

  /** The pockets, and with a certificate what it proves of each (§3.2.2: a raster can seal a real channel). */
  static pocketSentences(r) {
    const fine = CspaceMorph.fineCells(r.resolutionDeg, r.certify.depth);
    return r.pockets.map((p) => {
      const where = `Pocket: ${plural(p.cells, 'free cell')} at (${deg(p.at[0])}, ${deg(p.at[1])}), apart from the rest of the free space on this raster`;
      if (p.verdict === 'joined') {
        return [`${where}. Refined to ${fine}, ${plural(p.joinedCells, 'fine cell')} inside it ${p.joinedCells === 1 ? 'is' : 'are'} certified free and in the largest certified-free piece: the pocket is joined to the rest, proved. The raster sealed a real channel.`, 'cs-proved'];
      }
      if (p.verdict === 'apart') return [`${where}. No cell that may be free joins it to the largest piece: it is apart, proved.`, 'cs-proved'];
      if (p.verdict === 'undecided') return [`${where}. At ${fine} it is still undecided: refine further.`];
      return [`${where}. A raster tests cell centres only: is the pocket sealed off, or did the raster seal a channel? Refine the pocket to decide.`];
    });
  }

  /** The Certify control in words: the slack, the counts, the two-sided component bounds and the verdict. */
  static certifySentences(r) {
    const c = r.certify;
    const lines = CspaceMorph.pocketSentences(r);
    if (r.sampledPathCollision) {
      const x = r.sampledPathCollision;
      lines.push([`The sampled path is not safe: between two free cell centres it passes through (${deg(x.q[0], 2)}, ${deg(x.q[1], 2)}), where link ${x.link} meets the ${x.obstacle} (the cross on the chart, the dashed arm in the workspace).`, 'cs-collision']);
    }
    if (!c.on) return lines;
    if (c.refused) return [...lines, [`No certificate for this scene: ${c.refused}.`, 'cs-collision']];
    if (c.pending && !c.eps.length) return [...lines, ['Certifying the cells…', null, true]];
    if (c.pending) lines.push(['Certifying again after the change; until then the numbers below are for the scene before it.', null, true]);
    const eps = c.eps.map((e, k) => `ε${k + 1} = ${fmt(e, 4)} m`).join(', ');
    lines.push([`Certified at ${deg(r.resolutionDeg)} (each link grown by the most a point of it moves inside a cell: ${eps}): ${plural(c.certifiedFree, 'cell')} certified free, ${plural(c.certifiedOccupied, 'cell')} certified occupied, ${plural(c.mixed, 'cell')} mixed.`]);
    if (c.depth > 0) {
      const fine = CspaceMorph.fineCells(r.resolutionDeg, c.depth);
      lines.push([`Refined ${plural(c.depth, 'level')} to ${fine}: ${plural(c.refinedFree, 'fine cell')} certified free, ${plural(c.refinedMixed, 'fine cell')} still mixed, ${plural(c.refinedOccupied, 'fine cell')} certified occupied (${plural(c.classified, 'cell test')}).`]);
    }
    const [free, possible] = c.depth > 0 ? [c.refinedFreeComponents, c.refinedPossiblyFreeComponents] : [c.certifiedFreeComponents, c.possiblyFreeComponents];
    lines.push([`Certified-free cells: ${plural(free, 'component')}, each surely connected; cells that may be free: ${plural(possible, 'component')}, and no path leaves one. So the free space has at least ${plural(c.separateAtLeast, 'separate piece')}.`]);
    if (free > r.freeComponents) {
      lines.push([`The price of a proof: the sampled raster has ${plural(r.freeComponents, 'free component')} but the certified-free cells ${free}, since a passage narrower than a cell holds no whole certified-free cell. Refining splits the mixed cells along it.`]);
    }
    if (r.start && r.goal) lines.push(CspaceMorph.verdictSentence(c));
    return lines;
  }

  /** The planner panel in words: what the run has done so far, and at its end what it concluded and why. */
  static planSentence(r) {
    const p = r.plan;
    const name = CspaceMorph.planners.find(([v]) => v === p.planner)?.[1] ?? p.planner;
    if (!r.start) return [`Planner ${name}: the scene has no start and goal to plan between.`];
    if (p.pending) return [`Planner ${name}: it runs again when the drag ends (it samples thousands of edges, too many for every move).`, null, true, 'plan'];
    if (!p.steps && p.verdict === '') return [`Planner ${name}: the start or the goal is in collision, so it cannot start.`, 'cs-collision'];
    const progress = { bfs: 'cells expanded', dijkstra: 'cells expanded', astar: 'cells expanded', field: 'cells walked', prm: 'nodes', rrt: 'nodes' }[p.planner];
    const open = ['bfs', 'dijkstra', 'astar'].includes(p.planner) ? `, ${plural(p.frontier, 'cell')} on the frontier` : '';
    const head = `Planner ${name}, step ${count(p.step)} of ${count(p.steps)}: ${count(p.done)} ${progress}${open}`;
    if (p.verdict === 'running') return [`${head}.`, null, p.playing, 'plan'];
    const path = p.pathMoves != null ? ` (${plural(p.pathMoves, 'move')})` : '';
    const words = { path: 'a path', 'no path': 'no path', 'local minimum': 'stuck in a local minimum', 'not joined': 'start and goal not joined' }[p.verdict];
    return [`${head}. It concludes: ${words}${path}; ${p.why}.`, p.verdict === 'path' ? 'cs-proved' : null, false, 'plan'];
  }

  /** What the certificate proves about the query. */
  static verdictSentence(c) {
    if (c.path === true) {
      const drawn = c.certifiedPathMoves !== null
        ? ` The dashed path runs through certified-free cells (${plural(c.certifiedPathMoves, 'move')}): every configuration on it is free.`
        : ` (A path is drawn only on grids of at most ${count(c.pathCellsMax)} fine cells.)`;
      return [`Start and goal lie in one certified-free component: a path exists, proved.${drawn}`, 'cs-proved'];
    }
    if (c.path === false) return ['Start and goal lie in different components of the cells that may be free: no path exists, proved.', 'cs-proved'];
    return ['Undecided: start and goal are joined only through mixed cells. Refine further to decide.'];
  }

  /** The readout in words, each with an optional class (a collision is marked, not only coloured). */
  static sentences(r) {
    const lines = [];
    const seam = r.touchesSeam
      ? 'it reaches an edge of the chart, so on the torus it continues across the glued edge'
      : 'it touches no edge of the chart';
    lines.push([`C-obstacle: ${plural(r.occupied, 'cell')} of ${plural(r.cells, 'cell')} (${pct(r.percent, 2)}) in ${plural(r.qoComponents, 'piece')}; ${seam}.`]);
    lines.push([`Free space: ${plural(r.freeComponents, 'component')} on the torus.`]);
    if (r.fullRowBandsDeg.length) lines.push([CspaceMorph.bandSentence(r)]);
    const where = `Arm at (${deg(r.q[0])}, ${deg(r.q[1])}), ${elbowWords(r.q[1], r.elbowUp)}`;
    if (r.collides) {
      const contact = r.contacts.map((c) => `link ${c.link} meets ${c.obstacle}`).join(', ');
      lines.push([`${where}: collision (${contact}).`, 'cs-collision']);
    } else {
      lines.push([`${where}: free.`]);
    }
    // Where each block is: the exercises name their places ("drag it to (0.95, 0)").
    const blocks = r.obstacles.map((o) => `${o.name} centre ${pair(o.centre)}`).join(', ');
    lines.push([`${r.obstacles.length === 1 ? 'Block' : 'Blocks'}: ${blocks} m.`]);
    if (r.hover) {
      lines.push([`Cursor at (${deg(r.hover.q[0])}, ${deg(r.hover.q[1])}): ${r.hover.collides ? 'in the C-obstacle' : 'free'}; its θ1 column holds ${plural(r.hover.rowCount, 'occupied cell')}.`, null, true]);
    }
    if (r.start && r.goal) {
      const say = (e) => (e.free ? `free, component ${e.component + 1}` : 'in collision');
      const apart = r.start.free && r.goal.free
        ? 'not connected (the chart tints the two components apart), so no planner can join them'
        : 'not connected, so no planner can join them';
      lines.push([`Start (${deg(r.start.q[0])}, ${deg(r.start.q[1])}) ${say(r.start)}; goal (${deg(r.goal.q[0])}, ${deg(r.goal.q[1])}) ${say(r.goal)}: ${r.sameComponent ? 'one component, so a path exists on the raster' : apart}.`]);
    }
    if (r.path) lines.push([CspaceMorph.pathSentence(r.path)]);
    if (r.edgeTestMisses !== null) lines.push([CspaceMorph.edgeSentence(r)]);
    lines.push(...CspaceMorph.certifySentences(r));
    if (r.plan.planner !== 'off') lines.push(CspaceMorph.planSentence(r));
    if (r.playingPath) lines.push(['Playing the path: the arm walks it one cell at a time and stops at the goal.', null, true]);
    if (r.playing) lines.push(['Playing: the first block slides around a loop while the arm turns. Stop puts both back.', null, true]);
    return lines;
  }
}
installProperties(CspaceMorph, 'cspace-morph', {
  thickness: (r) => r.thickness,
  resolution: (r) => r.resolutionDeg,
  torus: (r) => (r.torus.shown ? 'on' : 'off'),
  certify: (r) => (r.certify.on ? 'on' : 'off'),
  refine: (r) => r.certify.depth,
  planner: (r) => r.plan.planner,
});
sceneProperty(CspaceMorph);
