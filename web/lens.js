// <jacobian-lens>: the Jacobian Lens. Reach at q with its velocity ellipse (the unit circle of joint speeds pushed
// through J), the columns of J at the tip, the force map τ = Jᵀ f, and a torus chart with the singular lines.
// Every number and every drawn point comes from the wasm handle (cspace::jacobian); this file only wires events.
import { CspaceElement, h } from './base.js';
import { installProperties } from './properties.js';
import { elbowWords, fmt } from './format.js';

/** A number for the readout; values that round to zero print without a minus sign. */
const num = (x, d) => (x == null || Number.isNaN(x) ? '—' : fmt(Math.abs(x) < 0.5 * 10 ** -d ? 0 : x, d));
const deg = (x) => `${num(x, 1)}°`;
const pair = (v, d) => `(${num(v[0], d)}, ${num(v[1], d)})`;

export class JacobianLens extends CspaceElement {
  static tag = 'jacobian-lens';

  build() {
    const id = `cs-lens-${Math.random().toString(36).slice(2, 8)}`;
    this.classList.add('cs-lens');
    this.ws = h('canvas', { class: 'cs-canvas cs-ws', tabindex: 0,
      'data-how': 'Workspace: the arm Reach, its velocity ellipse at the tip and the two columns of the Jacobian. Drag the tip (inverse kinematics), the elbow (turns the shoulder) or the second link (turns the elbow); with Jᵀ on, drag the head of the force arrow. Focus here and use the arrow keys: left and right change θ1, up and down change θ2, by 1° (10° with Shift).' });
    this.chart = h('canvas', { class: 'cs-canvas cs-chart', tabindex: 0,
      'data-how': 'Torus chart of the joint angles, θ1 across and θ2 up, from −180° to 180°. Red lines mark the singular configurations θ2 = 0 (straight) and θ2 = ±180° (folded); the dot is the arm. Click or drag to set the arm; arrow keys move it.' });
    this.transposeBtn = h('button', { type: 'button', class: 'cs-lens-transpose', 'aria-pressed': 'false', text: 'Jᵀ: tip force → torques' });
    this.elbow = h('button', { type: 'button', class: 'cs-elbow', text: 'Flip elbow' });
    this.qd1 = h('input', { type: 'number', step: 0.1, id: `${id}-qd1`, class: 'cs-lens-qd', inputmode: 'decimal' });
    this.qd2 = h('input', { type: 'number', step: 0.1, id: `${id}-qd2`, class: 'cs-lens-qd', inputmode: 'decimal' });
    this.savePngBtn = h('button', { type: 'button', class: 'cs-save', text: 'Save PNG' });
    this.readoutBox = h('div', { class: 'cs-readout' });
    this.errorBox = h('div', { class: 'cs-error', role: 'alert', hidden: true });
    this.append(
      h('div', { class: 'cs-figs' },
        h('figure', { class: 'cs-fig cs-lens-wsfig' }, this.ws,
          h('figcaption', { text: 'Workspace: drag the tip, the elbow or link 2; the dashed circle is the reach' })),
        h('div', { class: 'cs-lens-side' },
          h('figure', { class: 'cs-fig cs-lens-chartfig' }, this.chart,
            h('figcaption', { text: 'Torus T²: red lines are where J loses rank; click or drag to set q' })),
          h('div', { class: 'cs-controls' },
            this.buildAngleSliders(),
            this.transposeBtn, this.elbow,
            h('fieldset', { class: 'cs-lens-qdot' }, h('legend', { text: 'Joint speed q̇ (rad/s)' }),
              h('label', { for: `${id}-qd1`, text: 'q̇1 ' }), this.qd1,
              h('label', { for: `${id}-qd2`, text: 'q̇2 ' }), this.qd2),
            this.savePngBtn))),
      this.readoutBox, this.errorBox);
  }

  /** A handle in its default state (the attributes are applied after). */
  createHandle(wasm) {
    return new wasm.Lens();
  }

  get transpose() {
    return Boolean(this._readout?.transpose);
  }
  set transpose(on) {
    if (on) this.setAttribute('transpose', '');
    else this.removeAttribute('transpose');
  }

  /** Where the head of the force arrow is on the workspace canvas (CSS pixels). */
  forceHeadScreen() {
    const p = this._readout?.forceHead;
    return p ? this.worldToScreen(p[0], p[1]) : null;
  }

  toggleElbow() {
    this.act((m) => m.act('toggle-elbow', []));
  }

  /** What the keyboard help calls each canvas. */
  get canvasNames() {
    return ['workspace', 'chart'];
  }

  get canvases() {
    return [this.ws, this.chart];
  }

  wire() {
    this.wireCanvases();
    this.listen(this.transposeBtn, 'click', () => { this.transpose = !this.transpose; });
    this.listen(this.elbow, 'click', () => this.toggleElbow());
    this.wireAngleSliders((a, b) => this.act((m) => m.set('q', `[${a}, ${b}]`)));
    for (const input of [this.qd1, this.qd2]) {
      this.listen(input, 'input', () => {
        const a = this.qd1.valueAsNumber;
        const b = this.qd2.valueAsNumber;
        if (Number.isNaN(a) || Number.isNaN(b)) return; // still typing
        this.clearError();
        this.act((m) => m.act('qdot', [a, b]));
      });
    }
    this.listen(this.savePngBtn, 'click', () => this.savePng());
  }

  /** What each canvas shows now, for screen readers. */
  canvasTexts(r) {
    const status = r.singular ? `singular (${r.singularKind})` : r.nearSingular ? 'nearly singular' : 'not singular';
    return [
      `Workspace: arm at θ1 = ${deg(r.q[0])}, θ2 = ${deg(r.q[1])}, ${status}; velocity ellipse σ1 = ${num(r.sigma1, 3)}, σ2 = ${num(r.sigma2, 3)}${r.transpose ? `; tip force at ${deg(r.forceAngleDeg)}, torques ${pair(r.torques, 3)}` : ''}.`,
      `Torus chart: q at (${deg(r.q[0])}, ${deg(r.q[1])}); the singular lines are θ2 = 0 and θ2 = ±180°.`,
    ];
  }

  renderReadout(r) {
    this.syncAngles(r.q, r.singular ? 'singular' : r.nearSingular ? 'nearly singular' : 'not singular');
    this.ws.style.cursor = this._drag ? 'grabbing' : r.hover !== 'none' ? 'grab' : '';
    this.transposeBtn.setAttribute('aria-pressed', String(r.transpose));
    for (const [input, v] of [[this.qd1, r.qdot[0]], [this.qd2, r.qdot[1]]]) {
      if (document.activeElement !== input) input.value = String(v);
    }
    const matrix = h('table', { class: 'cs-lens-matrix', 'aria-label': 'the Jacobian J, two rows of two' },
      ...r.j.map((row) => h('tr', {}, ...row.map((x) => h('td', { text: num(x, 4) })))));
    const ratio = r.singular || r.ratio == null ? '∞' : num(r.ratio, 1);
    const state = r.singular ? 'singular' : r.nearSingular ? 'near' : 'regular';
    const tau = `τ = Jᵀf = ${pair(r.torques, 3)} N·m`;
    const force = r.transpose
      ? `Unit tip force f = ${pair(r.force, 3)} N, pointing at ${deg(r.forceAngleDeg)}: the joints must supply ${tau}. Power agrees: τ·q̇ = ${num(r.power[0], 3)} W = f·(J q̇) = ${num(r.power[1], 3)} W. The dashed force ellipse is longest (1/σ2 = ${r.forceEllipse.long == null ? '∞' : num(r.forceEllipse.long, 2)} N per N·m) where the velocity ellipse is thinnest.`
      : `For the chosen unit force f = ${pair(r.force, 3)} N: ${tau}. Press Jᵀ to draw the force and drag its direction.`;
    this.writeSentences(() => [
      h('p', { text: `Arm at θ1 = ${deg(r.q[0])}, θ2 = ${deg(r.q[1])} (${elbowWords(r.q[1], r.elbowUp)}), lengths L1 = ${num(r.lengths[0], 2)} m, L2 = ${num(r.lengths[1], 2)} m; tip at ${pair(r.tip, 3)} m.` }),
      h('div', { class: 'cs-lens-jline' },
        h('span', { text: 'J(q) =' }), matrix,
        h('span', { text: `det J = ${num(r.det, 4)}, and L1 L2 sin θ2 = ${num(r.l1l2SinTheta2, 4)}.` })),
      h('p', { text: `Velocity ellipse: σ1 = ${num(r.sigma1, 3)}, σ2 = ${num(r.sigma2, 3)}, σ1/σ2 = ${ratio}; manipulability |det J| = σ1σ2 = ${num(r.manipulability, 4)}.` }),
      h('p', { text: `Tip velocity for q̇ = ${pair(r.qdot, 2)} rad/s: J q̇ = ${pair(r.tipVelocity, 3)} m/s.` }),
      h('p', { text: force }),
      h('p', { class: 'cs-lens-status', 'data-state': state, text: r.status.charAt(0).toUpperCase() + r.status.slice(1) + '.' })]);
  }
}
installProperties(JacobianLens, 'jacobian-lens', { theta1: (r) => r.q[0], theta2: (r) => r.q[1], lengths: (r) => r.lengths, qdot: (r) => r.qdot });
