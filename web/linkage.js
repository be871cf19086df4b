// <four-bar-linkage>: a closed chain (problem 3.7). The four-bar in its workspace, its C-space as a curve on the
// (θ2, θ4) chart, and that chart glued into the torus: one closed curve or two by Grashof's rule, the crank's
// toggles, and the arcs a block cuts away. Every number and every drawn point comes from the wasm handle
// (cspace::linkage); this file only wires events and words.
import { CspaceElement, h, setText, update } from './base.js';
import { installProperties } from './properties.js';
import { fmt, plural } from './format.js';

const PRESETS = [
  ['crank-rocker', '1, 0.5, 1.2, 0.8 (the 2026 report)'],
  ['non-grashof', '1, 0.9, 0.9, 0.85'],
  ['double-crank', '0.5, 1, 1.2, 0.8'],
  ['double-rocker', '1, 0.8, 0.5, 1.2'],
  ['change-point', '1, 0.5, 1.2, 0.7'],
];
const LINKS = ['ground r1', 'crank r2', 'coupler r3', 'rocker r4'];
const deg = (x, d = 1) => `${fmt(x, d)}°`;
const range = (r) => (r ? `${deg(r[0])} to ${deg(r[1])}` : null);

export class FourBarLinkage extends CspaceElement {
  static tag = 'four-bar-linkage';

  build() {
    const id = `cs-bar-${Math.random().toString(36).slice(2, 8)}`;
    this.classList.add('cs-linkage');
    this.ws = h('canvas', { class: 'cs-canvas cs-ws', tabindex: 0,
      'data-how': 'The four-bar from above: ground pivots O2 and O4, the crank O2A, the coupler AB and the rocker O4B; dashed, the other assembly at the same crank angle. Drag A to turn the crank, B or the coupler\'s midpoint to pull the chain along, O4 to change the ground length, or the block. Focus here: the arrow keys move the linkage along its circuit, Page Up and Page Down a twelfth of the way round, and n switches the arrows to moving the block.' });
    this.chart = h('canvas', { class: 'cs-canvas cs-chart', tabindex: 0,
      'data-how': 'The C-space on the torus chart: crank angle θ2 across, rocker angle θ4 up, from −180° to 180°. Each closed curve is one circuit of configurations; diamonds mark the crank\'s limits. Drag q along its curve, or use the arrow keys.' });
    this.torus = h('canvas', { class: 'cs-canvas cs-torus', tabindex: 0,
      'data-how': 'The chart glued into a torus: θ2 around the axis, θ4 around the tube. Drag or use the arrow keys to turn it.' });
    this.presetSelect = h('select', { id: `${id}-preset`, class: 'cs-bar-preset' },
      ...PRESETS.map(([v, t]) => h('option', { value: v, text: t })), h('option', { value: 'custom', text: 'your lengths', disabled: true }));
    this.lengthInputs = LINKS.map((name, k) => h('input', { type: 'number', min: 0.01, max: 100, step: 0.01, id: `${id}-r${k + 1}`,
      class: 'cs-bar-r', inputmode: 'decimal', 'aria-label': `${name} in metres` }));
    this.playBtn = h('button', { type: 'button', class: 'cs-play', 'aria-pressed': 'false', text: 'Drive the crank',
      title: 'Turns the crank at 60° a second; it stops at a toggle or at the block.' });
    this.blockBtn = h('button', { type: 'button', class: 'cs-bar-block', 'aria-pressed': 'false', text: 'Add a block' });
    this.savePngBtn = h('button', { type: 'button', class: 'cs-save', text: 'Save PNG' });
    this.notice = h('p', { class: 'cs-notice', 'aria-live': 'polite' });
    this.gruebler = h('table', { class: 'cs-gruebler' });
    this.readoutBox = h('div', { class: 'cs-readout' });
    this.errorBox = h('div', { class: 'cs-error', role: 'alert', hidden: true });
    const lengths = h('fieldset', { class: 'cs-bar-lengths' }, h('legend', { text: 'Lengths (m)' }),
      ...this.lengthInputs.flatMap((input, k) => [h('label', { for: input.id, text: `${LINKS[k]} ` }), input]));
    this.append(
      h('div', { class: 'cs-figs' },
        h('figure', { class: 'cs-fig cs-bar-wsfig' }, this.ws,
          h('figcaption', { text: 'The linkage: drag A, B, the coupler\'s midpoint, O4 or the block' })),
        h('figure', { class: 'cs-fig cs-bar-chartfig' }, this.chart,
          h('figcaption', { text: 'Its C-space on the (θ2, θ4) chart' })),
        h('figure', { class: 'cs-fig cs-bar-torusfig' }, this.torus,
          h('figcaption', { text: 'The chart glued into the torus' }))),
      h('div', { class: 'cs-controls' },
        h('label', { for: this.presetSelect.id, text: 'Lengths r1, r2, r3, r4: ' }), this.presetSelect,
        lengths, this.playBtn, this.blockBtn, this.savePngBtn),
      this.notice, this.readoutBox, this.gruebler, this.errorBox);
  }

  /** A handle in its default state (the attributes are applied after). */
  createHandle(wasm) {
    return new wasm.Linkage();
  }

  get canvasNames() {
    return ['workspace', 'chart', 'torus'];
  }

  get canvases() {
    return [this.ws, this.chart, this.torus];
  }

  wire() {
    this.wireCanvases();
    this.listen(this.presetSelect, 'change', () => { this.clearError(); this.act((m) => m.set('preset', this.presetSelect.value)); });
    for (const input of this.lengthInputs) {
      this.listen(input, 'change', () => {
        const r = this.lengthInputs.map((i) => i.valueAsNumber);
        if (r.some(Number.isNaN)) return;
        this.clearError();
        this.act((m) => m.set('lengths', JSON.stringify(r)));
      });
    }
    this.listen(this.playBtn, 'click', () => this.setPlaying(!this._readout?.playing));
    this.listen(this.blockBtn, 'click', () => {
      const r = this._readout;
      const at = r?.block ? 'none' : JSON.stringify([Math.round(r.lengths[0] * 50) / 100, Math.round(Math.max(r.lengths[1], r.lengths[3]) * 90) / 100]);
      this.act((m) => m.set('block', at));
    });
    this.listen(this.savePngBtn, 'click', () => this.savePng());
  }

  /** A predict box asking how many pieces the C-space has hides the curve's count until it is answered. */
  concealChanged(keys) {
    this._handle?.act('conceal', [keys.has('components') ? 1 : 0]);
    this.repaint();
  }

  renderReadout(r) {
    update(this.presetSelect, { value: r.preset });
    r.lengths.forEach((x, k) => { if (document.activeElement !== this.lengthInputs[k]) update(this.lengthInputs[k], { value: String(x) }); });
    setText(this.playBtn, r.playing ? 'Stop' : 'Drive the crank');
    this.playBtn.setAttribute('aria-pressed', String(r.playing));
    setText(this.blockBtn, r.block ? 'Remove the block' : 'Add a block');
    this.blockBtn.setAttribute('aria-pressed', String(!!r.block));
    setText(this.notice, r.notice ?? '');
    this.ws.style.cursor = r.dragging ? 'grabbing' : r.hovered ? 'grab' : '';
    this.renderGruebler(r);
    this.writeSentences(() => FourBarLinkage.sentences(r).map(([t, states]) => h('p', { text: t, 'data-states': states })));
  }

  /** Grübler's count, M = 3(n − 1 − j) + Σ f, for the mechanism on screen and the chapter's two others. */
  renderGruebler(r) {
    const rows = r.gruebler.map((g) => h('tr', {}, h('th', { scope: 'row', text: g.name }), h('td', { text: String(g.links) }),
      h('td', { text: String(g.joints) }), h('td', { text: `3(${g.links} − 1 − ${g.joints}) + ${g.joints} = ${g.m}` })));
    this.gruebler.replaceChildren(h('caption', { text: 'Grübler\'s formula, every joint revolute (one freedom each)' }),
      h('tr', {}, ...['mechanism', 'links n', 'joints j', 'M'].map((t) => h('th', { scope: 'col', text: t }))), ...rows);
  }

  canvasTexts(r) {
    const hidden = this._concealed?.has('components');
    return [
      `Workspace: crank at θ2 = ${deg(r.theta2)}, rocker at θ4 = ${deg(r.theta4)}${r.collision ? '; a link meets the block' : ''}.`,
      hidden ? 'C-space chart: hidden until you have made your prediction.' : `C-space chart: ${plural(r.components, 'closed curve')}; q on circuit ${r.circuit}.`,
      hidden ? 'Torus: hidden until you have made your prediction.' : `Torus: the ${r.components === 1 ? 'curve' : 'curves'} drawn on the glued chart.`,
    ];
  }

  /** The readout in words: [sentence, the readout keys it states]. */
  static sentences(r) {
    const [r1, r2, r3, r4] = r.lengths.map((x) => fmt(x, 3));
    const sign = r.class === 'change point' ? 'zero: a change point' : r.excess < 0 ? 'negative: Grashof, some link turns fully' : 'positive: no link turns fully relative to another';
    const lines = [
      [`Ground r1 = ${r1}, crank r2 = ${r2}, coupler r3 = ${r3}, rocker r4 = ${r4} m: a ${r.class}. Grashof's excess s + l − (p + q) = ${fmt(r.excess, 3)} m, ${sign}; the shortest link is the ${r.shortest}.`, 'class excess components'],
      [FourBarLinkage.pieces(r), 'components circuits'],
      [r.limits.length ? `The crank's limits (toggles, where the coupler and the rocker fall in line): θ2 = ${r.limits.map((l) => deg(l, 3)).join(', ')}.` : 'The crank has no limits: it turns all the way round.', 'limits components'],
      [`Now θ2 = ${deg(r.theta2)}, θ3 = ${deg(r.theta3)}, θ4 = ${deg(r.theta4)}: circuit ${r.circuit} of ${r.components}; ${Math.abs(r.closureError) < 1e-9 ? 'the loop closes to within 10⁻⁹ m' : `the loop misses by ${fmt(Math.abs(r.closureError), 9)} m`}; transmission angle ${deg(r.transmission)}${r.atToggle ? ' (a toggle)' : ''}.`, 'components circuit'],
    ];
    if (r.block) {
      const each = r.circuits.map((c, k) => (c.freeArcs === 0 ? `all of circuit ${k + 1}` : c.blockedArcs === 0 ? `nothing of circuit ${k + 1} (it stays one closed curve)` : `${plural(c.blockedArcs, 'arc')} of circuit ${k + 1}, leaving it ${plural(c.freeArcs, 'free arc')}`));
      lines.push([`The block at (${fmt(r.block[0], 2)}, ${fmt(r.block[1], 2)}) cuts ${each.join('; ')}; a link ${r.collision ? 'meets it now' : 'is clear of it now'}.`, 'components freeArcs blockedArcs']);
    }
    lines.push([`M = 1 for every four-bar, whatever its lengths: the dimension counts how many numbers a configuration needs; the curves' count and their winding are the C-space's shape.`, null]);
    return lines;
  }

  /** Each circuit: its crank range and rocker range, and how it winds on the torus. */
  static pieces(r) {
    const one = (c, k) => {
      const crank = c.theta2 ? `the crank swings ${range(c.theta2)}` : 'the crank turns fully';
      const rocker = c.theta4 ? `the rocker swings ${range(c.theta4)}` : 'the rocker turns fully';
      const wind = c.wraps[0] && c.wraps[1] ? 'round both circles of the torus' : c.wraps[0] ? 'round θ2, not round the tube' : c.wraps[1] ? 'round the tube (θ4) only' : 'round neither: it could shrink to a point on the torus';
      return `circuit ${k + 1}: ${crank}, ${rocker}; it winds ${wind}`;
    };
    return `The C-space is ${plural(r.components, 'closed curve')} on the torus (${r.class === 'change point' ? 'two circuits touching at one singular configuration' : 'one per circuit'}): ${r.circuits.map(one).join('; ')}.`;
  }
}

installProperties(FourBarLinkage, 'four-bar-linkage', {});
