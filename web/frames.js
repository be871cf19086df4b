// One animation loop for the page: every running animation (a Play, a roll of the torus, a star step's tween, the
// deferred work a drag left, an exercise's slide) is a step function called once a frame with the seconds since its
// last call; it returns true to go on. One requestAnimationFrame serves them all, so a page with several widgets
// playing schedules one frame callback and does their steps in it together.

const running = new Map();
let raf = 0;

function frame(now) {
  raf = 0;
  for (const [key, a] of [...running]) {
    const dt = Math.max(0, (now - a.last) / 1000);
    a.last = now;
    let on = false;
    try {
      on = a.step(dt, now) === true;
    } catch (e) {
      // One animation's error ends it, not the others (and still reaches the console).
      queueMicrotask(() => { throw e; });
    }
    if (!on && running.get(key) === a) running.delete(key);
  }
  if (running.size && !raf) raf = requestAnimationFrame(frame);
}

/** Runs `step(dt, now)` once a frame from the next one until it returns anything but true, or `stop(key)`; a second
 * `animate` with the same key replaces the first. */
export function animate(key, step) {
  running.set(key, { step, last: performance.now() });
  if (!raf) raf = requestAnimationFrame(frame);
}

/** Ends the animation `key` (nothing if none runs). */
export function stop(key) {
  running.delete(key);
  if (!running.size && raf) {
    cancelAnimationFrame(raf);
    raf = 0;
  }
}

/** Whether the animation `key` runs. */
export const isRunning = (key) => running.has(key);

/** How many animations run on the page (tests read it). */
export const runningCount = () => running.size;

let ids = 0;

/** An element's animations by name (`this.animate('play', step)`), ended together by `stopAnimations()` on destroy.
 * Installed on CspaceElement by base.js. */
export class AnimationMethods {
  animationKey(name) {
    this._animationId ??= ++ids;
    return `${this._animationId}:${name}`;
  }

  animate(name, step) {
    (this._animations ??= new Set()).add(name);
    animate(this.animationKey(name), step);
  }

  stopAnimation(name) {
    stop(this.animationKey(name));
  }

  isAnimating(name) {
    return isRunning(this.animationKey(name));
  }

  stopAnimations() {
    for (const name of this._animations ?? []) this.stopAnimation(name);
  }

  /** Play on or off through the handle's `play` action; while the readout says it plays, one quiet `step` a frame.
   * The model ends it (at a goal, a toggle, a block) or the reader does, by Stop or by taking hold of something. */
  setPlaying(on) {
    this.act((m) => m.act('play', [on ? 1 : 0]));
    if (!this._readout?.playing || this.isAnimating('play')) return;
    this.animate('play', (dt) => {
      if (!this._handle || !this._readout?.playing) return false;
      this.quietly(() => this.act((m) => m.act('step', [dt])));
      return !!this._readout?.playing;
    });
  }
}
