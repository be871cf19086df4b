// <torus-slices>: Exercise 5 live. The Workbench arm with a third link; its configuration space is the 3-torus T³.
// K θ3-slices side by side as torus charts, and a stacked view of T³ that turns. Every number and every cell comes
// from the wasm core; this file only wires events and words.
import { syncPicker } from './dom.js';
import { CspaceElement, h, setText, update } from './base.js';
import { installProperties, sceneProperty } from './properties.js';
import { deg, fmt, pct, plural } from './format.js';

export class TorusSlices extends CspaceElement {
  static tag = 'torus-slices';

  build() {
    const id = `cs-t3-${Math.random().toString(36).slice(2, 8)}`;
    this.classList.add('cs-slices');
    this.ws = h('canvas', { class: 'cs-canvas cs-ws', tabindex: 0,
      'data-how': 'Workspace: the three-link arm and the blocks. Drag a block, or focus here and move the selected block with the arrow keys (n picks the next).' });
    this.sliceCanvas = h('canvas', { class: 'cs-canvas cs-slice-charts', tabindex: 0,
      'data-how': 'The theta 3 slices of the 3-torus, side by side: each a torus chart of theta 1 across and theta 2 up at one theta 3, the C-obstacle in amber. Click or drag on a slice to put the arm there; focus here and use the arrow keys to move it in theta 1 and theta 2, Page Up and Page Down in theta 3, n for the next slice.' });
    this.stack = h('canvas', { class: 'cs-canvas cs-stack', tabindex: 0,
      'data-how': 'The 3-torus as a stack of slices, theta 3 up. Drag sideways to turn it; focus here and use the left and right arrow keys to turn it, up and down to move the arm in theta 3.' });
    this.l3Input = h('input', { type: 'range', min: 0, max: 0.8, step: 0.01, id: `${id}-l3`, class: 'cs-l3' });
    this.l3Out = h('output', { for: `${id}-l3` });
    this.t3Input = h('input', { type: 'range', min: -180, max: 178, step: 2, id: `${id}-t3`, class: 'cs-theta3' });
    this.t3Out = h('output', { for: `${id}-t3` });
    this.yawInput = h('input', { type: 'range', min: -180, max: 180, step: 5, id: `${id}-yaw`, class: 'cs-yaw' });
    this.resInputs = [1, 2, 3].map((d) => h('input', { type: 'radio', name: `${id}-res`, value: d, id: `${id}-r${d}` }));
    this.picker = h('select', { id: `${id}-pick`, class: 'cs-pick' });
    this.savePngBtn = h('button', { type: 'button', class: 'cs-save', text: 'Save PNG' });
    this.readoutBox = h('div', { class: 'cs-readout' });
    this.errorBox = h('div', { class: 'cs-error', role: 'alert', hidden: true });
    const resBox = h('fieldset', { class: 'cs-res' }, h('legend', { text: 'Cells' }));
    this.resInputs.forEach((r, i) => resBox.append(r, h('label', { for: r.id, text: `${i + 1}°` })));
    this.append(
      h('div', { class: 'cs-figs' },
        h('figure', { class: 'cs-fig' }, this.ws, h('figcaption', { text: 'Workspace (grey blocks, blue arm with three links)' })),
        h('figure', { class: 'cs-fig' }, this.stack, h('figcaption', { text: 'T³ as a stack of θ3-slices; the arm\'s slice is framed in blue' })),
        h('figure', { class: 'cs-fig cs-fig-wide' }, this.sliceCanvas,
          h('figcaption', { text: 'θ3-slices of T³: each a torus chart, θ1 across and θ2 up, at one θ3' }))),
      h('div', { class: 'cs-controls' },
        h('label', { for: `${id}-l3`, text: 'Third link ' }), this.l3Input, this.l3Out,
        h('label', { for: `${id}-t3`, text: 'Arm θ3 ' }), this.t3Input, this.t3Out,
        h('label', { for: `${id}-yaw`, text: 'Turn the stack ' }), this.yawInput,
        resBox,
        h('span', { class: 'cs-group' }, h('label', { for: `${id}-pick`, text: 'Arrow keys move ' }), this.picker),
        this.savePngBtn),
      h('p', { class: 'cs-note', text: '2° cells are live while you drag (180³ = 5.8 million cells); 1° (360³ = 46.7 million) is computed in the background when you ask for it.' }),
      this.readoutBox, this.errorBox);
  }

  /** A handle in its default state (the attributes are applied after). */
  createHandle(wasm) {
    return new wasm.TorusSlices('workbench3');
  }

  /** A new preset keeps the third link, resolution and slice count the attributes ask for. */
  afterAttr(name) {
    if (name === 'preset') this.applyAttrs(['l3', 'resolution', 'slices', 'q']);
  }

  get canvasNames() {
    return ['workspace', 'slices', 'stack'];
  }

  get canvases() {
    return [this.ws, this.sliceCanvas, this.stack];
  }

  wire() {
    this.wireCanvases();
    this.listen(this.picker, 'change', () => this.act((m) => m.act('pick', [Number(this.picker.value)])));
    this.listen(this.l3Input, 'input', () => {
      this.clearError();
      this.act((m) => this.setOrWait(m, 'l3', this.l3Input.value));
    });
    this.listen(this.t3Input, 'input', () => this.act((m) => m.act('theta3', [Number(this.t3Input.value)])));
    this.listen(this.yawInput, 'input', () => this.act((m) => m.set('yaw', this.yawInput.value)));
    for (const r of this.resInputs) {
      this.listen(r, 'change', () => r.checked && this.act((m) => this.setOrWait(m, 'resolution', r.value)));
    }
    this.listen(this.savePngBtn, 'click', () => this.savePng());
  }

  /** After a drag step the T³ component counts come on the next animation frame (base.js refineLater). */
  refinePending(r) {
    return r?.componentsPending;
  }

  renderReadout(r) {
    syncPicker(this.picker, r.obstacles.map((o) => o.name), r.pick);
    // While a raster waits for a Worker the controls keep what the reader asked for; the numbers are the state before.
    const asked = !!r.computing;
    if (document.activeElement !== this.l3Input && !asked) update(this.l3Input, { value: String(r.l3) });
    setText(this.l3Out, `${fmt(r.l3, 2)} m`);
    update(this.t3Input, { step: String(r.resolutionDeg), max: String(180 - r.resolutionDeg), value: String(r.q[2]), 'aria-valuetext': `θ3 ${deg(r.q[2])}` });
    setText(this.t3Out, deg(r.q[2]));
    update(this.yawInput, { value: String(r.yawDeg) });
    if (!asked) this.resInputs.forEach((b, i) => update(b, { checked: r.resolutionDeg === i + 1 }));
    update(this.ws.style, { cursor: r.dragging === 'obstacle' ? 'grabbing' : r.hoveredObstacle ? 'grab' : '' });
    update(this.stack.style, { cursor: r.dragging === 'stack' ? 'grabbing' : 'ew-resize' });
    // The slice canvas is as tall as its rows of charts (the handle says how many fit side by side).
    const rows = Math.ceil(r.slices.length / Math.max(1, r.sliceColumns));
    const ratio = `${r.sliceColumns} / ${rows}`;
    if (this.sliceCanvas.style.aspectRatio !== ratio) this.sliceCanvas.style.aspectRatio = ratio;
    this.writeSentences(() => TorusSlices.sentences(r).map(([t, cls, quiet, states]) => h('p', { text: t, class: cls, 'data-quiet': quiet, 'data-states': states })));
  }

  /** What each canvas shows now, for screen readers. */
  canvasTexts(r) {
    const blocks = r.obstacles.map((o) => `${o.name} at (${fmt(o.centre[0], 2)}, ${fmt(o.centre[1], 2)})`).join(', ');
    const arm = `arm at (${r.q.map((x) => deg(x)).join(', ')}), ${r.collides ? 'in collision' : 'free'}`;
    const slices = r.slices.map((s) => `θ3 = ${deg(s.theta3Deg)}: ${plural(s.occupied, 'occupied cell')}`).join('; ');
    return [
      `Workspace: ${arm}; ${blocks}; the arrow keys move the ${r.obstacles[r.pick]?.name ?? 'block'}.`,
      `Slices: ${slices}; the arm is ${r.onSlice === null ? 'between the slices drawn' : `on the θ3 = ${deg(r.slices[r.onSlice].theta3Deg)} slice`}.`,
      `Stack of θ3-slices turned ${deg(r.yawDeg)}; the arm's slice θ3 = ${deg(r.q[2])} holds ${plural(r.armSlice.occupied, 'occupied cell')}.`,
    ];
  }

  /** The readout in words, each with an optional class. */
  static sentences(r) {
    const lines = [];
    lines.push([`T³ at ${deg(r.resolutionDeg)} per cell, ${plural(r.cells, 'cell')}: C-obstacle ${plural(r.occupied, 'cell')} (${pct(r.percent, 2)}) in ${plural(r.qoComponents, 'piece')}; free space in ${plural(r.freeComponents, 'component')}${r.componentsPending ? ' (as before the last move: being recounted)' : ''} (cells that share a face are neighbours; all three angles wrap).`]);
    if (r.freeComponents > 1) {
      lines.push([`That count is a sampled one: each cell was tested at its centre, so a passage narrower than a ${deg(r.resolutionDeg)} cell can be sealed and split a piece in two, and a finer raster may count fewer pieces. Only whole cells decided, as the Morph's Cells control does on T², would make it a proof.`]);
    }
    const per = r.slices.map((s) => `θ3 = ${deg(s.theta3Deg)}: ${plural(s.occupied, 'cell')}, free space in ${plural(s.freeComponents, 'component')}`);
    lines.push([`Slices drawn (${r.slices.length} of ${r.n}): ${per.join('; ')}.`, null, false, 'slices']);
    const where = `Arm at (${r.q.map((x) => deg(x)).join(', ')}), third link ${fmt(r.l3, 2)} m`;
    if (r.collides) {
      const contact = r.contacts.map((c) => `link ${c.link} meets ${c.obstacle}`).join(', ');
      lines.push([`${where}: collision (${contact}).`, 'cs-collision']);
    } else {
      lines.push([`${where}: free.`]);
    }
    lines.push([`Its θ3-slice (θ3 = ${deg(r.armSlice.theta3Deg)}): ${plural(r.armSlice.occupied, 'occupied cell')} of ${plural(r.n * r.n, 'cell')}, free space in ${plural(r.armSlice.freeComponents, 'component')}.`]);
    if (r.hover) {
      lines.push([`Cursor at (${r.hover.map((x) => deg(x)).join(', ')}): ${r.hoverCollides ? 'in the C-obstacle' : 'free'}.`, null, true]);
    }
    return lines;
  }
}
installProperties(TorusSlices, 'torus-slices', { l3: (r) => r.l3, resolution: (r) => r.resolutionDeg, slices: (r) => r.slices.length });
sceneProperty(TorusSlices);
