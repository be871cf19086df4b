// <heading-planner>: Exercise 6 live. A convex robot translating at a fixed heading among convex obstacles; the
// C-obstacles QO(θ) of the star algorithm, the start's free component, a path, and the strip of every heading at
// which a path exists. Every shape and number comes from the wasm core; this file only wires events and words.
import { syncPicker } from './dom.js';
import { CspaceElement, h, setText } from './base.js';
import { installProperties, sceneProperty } from './properties.js';
import { count, deg, fmt, metres, plural } from './format.js';

/** Where the verdict changes, in words (to `d` decimals), or that it never does. */
const changes = (headings, d) => (headings.length
  ? `the verdict changes at ${headings.map((b) => deg(b, d)).join(', ')}`
  : 'every heading has the same verdict');

export class HeadingPlanner extends CspaceElement {
  static tag = 'heading-planner';

  build() {
    const id = `cs-hp-${Math.random().toString(36).slice(2, 8)}`;
    this.classList.add('cs-planner');
    this.plane = h('canvas', { class: 'cs-canvas cs-plane', tabindex: 0,
      'data-how': 'The plane seen from above: the obstacles, in amber where the robot\'s reference point would make it touch one at this heading, the robot at its start and goal, and the path when there is one. Drag an obstacle, the start or the goal; or focus here, press n to pick one and move it with the arrow keys.' });
    this.stripCanvas = h('canvas', { class: 'cs-canvas cs-strip', tabindex: 0,
      'data-how': 'The heading strip from −180° to 180°: the headings at which a path exists are filled. Click or drag to set the heading; focus here and use the arrow keys to turn it one degree (Shift: ten).' });
    this.thetaInput = h('input', { type: 'range', min: -180, max: 180, step: 0.5, id: `${id}-theta`, class: 'cs-theta' });
    this.thetaOut = h('output', { for: `${id}-theta` });
    this.play = h('button', { type: 'button', class: 'cs-play', 'aria-pressed': 'false', text: 'Play', disabled: true,
      title: 'Play moves the robot along the path at the fixed heading.' });
    this.picker = h('select', { id: `${id}-pick`, class: 'cs-pick' });
    this.savePngBtn = h('button', { type: 'button', class: 'cs-save', text: 'Save PNG' });
    this.readoutBox = h('div', { class: 'cs-readout' });
    this.errorBox = h('div', { class: 'cs-error', role: 'alert', hidden: true });
    // The controls and the readout beside the plane on a wide page (it used to leave the right half empty), under it
    // on a phone; the strip spans the width below both.
    this.append(
      h('div', { class: 'cs-figs' },
        h('figure', { class: 'cs-fig cs-plane-fig' }, this.plane, h('figcaption', { text: 'The plane: obstacles in grey, their QO(θ) in amber, the robot at start and goal' })),
        h('div', { class: 'cs-side' },
          h('div', { class: 'cs-controls' },
            h('label', { for: `${id}-theta`, text: 'Heading ' }), this.thetaInput, this.thetaOut,
            h('span', { class: 'cs-group' }, h('label', { for: `${id}-pick`, text: 'Arrow keys move ' }), this.picker),
            this.play, this.savePngBtn),
          this.readoutBox, this.errorBox),
        h('figure', { class: 'cs-fig cs-fig-wide' }, this.stripCanvas,
          h('figcaption', { text: 'Headings from −180° to 180°: filled where a path exists' }))));
  }

  createHandle(wasm) {
    return new wasm.HeadingPlanner('rod');
  }

  /** A new preset keeps the heading the attribute asks for. */
  afterAttr(name) {
    if (name === 'preset') this.applyAttrs(['theta']);
  }

  get canvasNames() {
    return ['plane', 'heading strip'];
  }

  get canvases() {
    return [this.plane, this.stripCanvas];
  }

  wire() {
    this.wireCanvases();
    this.listen(this.thetaInput, 'input', () => this.act((m) => m.set('theta', this.thetaInput.value)));
    this.listen(this.picker, 'change', () => this.act((m) => m.act('pick', [Number(this.picker.value)])));
    this.listen(this.play, 'click', () => this.setPlaying(!this._readout?.playing));
    this.listen(this.savePngBtn, 'click', () => this.savePng());
  }

  /** After a drag step the strip is redone a chunk per animation frame until it holds (base.js refineLater). */
  refinePending(r) {
    return r?.stripPending;
  }

  renderReadout(r) {
    const names = [...r.obstacles.filter((o) => o.movable).map((o) => o.name), 'start', 'goal'];
    syncPicker(this.picker, names, Math.max(0, names.indexOf(r.pick)));
    if (document.activeElement !== this.thetaInput) this.thetaInput.value = String(r.theta);
    setText(this.thetaOut, deg(r.theta, 1));
    this.thetaInput.setAttribute('aria-valuetext', `heading ${deg(r.theta, 1)}, ${r.pathExists ? 'a path exists' : 'no path'}`);
    setText(this.play, r.playing ? 'Stop' : 'Play');
    this.play.setAttribute('aria-pressed', String(r.playing));
    this.play.disabled = !r.pathExists;
    this.plane.style.cursor = r.dragging === 'item' ? 'grabbing' : r.hovered ? 'grab' : '';
    this.writeSentences(() => HeadingPlanner.sentences(r).map(([t, cls, quiet, states]) => h('p', { text: t, class: cls, 'data-quiet': quiet, 'data-states': states })));
  }

  /** A predict box asking for the boundary headings hides the strip's numbers too (the handle paints it blank). */
  concealChanged(keys) {
    this._handle?.act('conceal-strip', [keys.has('boundaryHeadings') ? 1 : 0]);
  }

  canvasTexts(r) {
    return [
      `Plane at heading ${deg(r.theta, 1)}: free space in ${plural(r.freeComponents, 'component')}; ${r.pathExists ? `a path of ${metres(r.pathLength, 2)}` : 'no path'}; the arrow keys move the ${r.pick}.`,
      `Heading strip: ${plural(r.headingsWithPath, 'whole-degree heading')} of 360 have a path; ${changes(r.boundaryHeadings, 2)}.`,
    ];
  }

  static sentences(r) {
    const lines = [];
    const ends = [!r.startFree && 'the start', !r.goalFree && 'the goal'].filter(Boolean);
    lines.push([`Heading ${deg(r.theta, 1)}: the free space of the reference point is ${plural(r.freeComponents, 'component')}.`]);
    if (ends.length) {
      lines.push([`Collision: at this heading the robot cannot stand at ${ends.join(' or ')}.`, 'cs-collision']);
    } else if (r.pathExists) {
      lines.push([`Start and goal share a component: a path exists (drawn in ink, ${metres(r.pathLength, 2)} long as drawn, through the free trapezoids).`]);
    } else {
      lines.push(['Start and goal lie in different components: no translation at this heading joins them.']);
    }
    const runs = r.headingIntervals.map(([a, b]) => (a === b ? deg(a) : `${deg(a)} to ${deg(b)}`)).join(', ');
    const redoing = r.stripPending ? ' (as before the last move: the strip is being redone)' : '';
    lines.push([`Of the 360 whole-degree headings, ${count(r.headingsWithPath)} have a path${runs ? ` (${runs})` : ''}; exactly, ${changes(r.boundaryHeadings, 3)}${redoing}.`, null, false, 'boundaryHeadings headingsWithPath']);
    if (r.ghost) lines.push([`Pointer at (${fmt(r.ghost[0], 2)}, ${fmt(r.ghost[1], 2)}): the robot there is ${r.ghostFree ? 'free' : 'in collision'}.`, null, true]);
    if (r.playing) lines.push(['Playing: the robot translates along the path at this heading.', null, true]);
    return lines;
  }
}

installProperties(HeadingPlanner, 'heading-planner', { theta: (r) => r.theta });
sceneProperty(HeadingPlanner);
