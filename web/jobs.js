// Work too long for a frame (issue 34.2) leaves the main thread: a widget whose readout says it is `computing`
// has a job (`handle.job()`: its kind and input), which runs in a Worker on the same compiled wasm
// (web/worker.js) while the widget shows its state before and a status line with the progress and a Cancel
// button. The bytes that come back go to `handle.finishJob`; a newer job supersedes an older one, and a job asked
// for during a drag starts when the drag ends (each step would supersede it). Where no Worker can start (no
// compiled module to share, a bundle that did not copy worker.js, a policy that forbids workers), the widget is
// told at once (`setOffload(false)`) and does the work itself, as before.
import { wasmModule } from './wasm.js';
import { h, setText } from './dom.js';

/** False once a Worker failed to start on this page: every widget then does its work itself. */
let workersStart = typeof Worker === 'function';

/** A Worker for one job, or null where none can start. */
function startWorker() {
  if (!workersStart || !wasmModule()) return null;
  try {
    return new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
  } catch {
    workersStart = false;
    return null;
  }
}

/** Runs `job` in a Worker: `{ done, stop }`, where `done` resolves to the bytes (or to null when no Worker could
 * start: the caller does the work itself) and `stop()` ends the Worker. `onProgress(done, total)` as it goes. */
function runInWorker(job, onProgress) {
  const worker = startWorker();
  if (!worker) return { done: Promise.resolve(null), stop() {} };
  let started = false;
  let settle = null;
  const done = new Promise((resolve, reject) => {
    settle = { resolve, reject };
    worker.onmessage = ({ data }) => {
      if (data.started) started = true;
      else if (data.progress) onProgress(...data.progress);
      else if (data.bytes) resolve(data.bytes);
      else if (data.error) reject(new Error(data.error));
    };
    worker.onerror = (e) => {
      e.preventDefault?.();
      if (!started) workersStart = false;
      if (started) reject(new Error(e.message || 'the worker stopped'));
      else resolve(null);
    };
  }).finally(() => worker.terminate());
  worker.postMessage({ module: wasmModule(), kind: job.kind, input: job.input });
  return { done, stop: () => settle.resolve(undefined) };
}

export class JobMethods {
  /** Tells a fresh handle whether its long work may wait for a Worker. */
  offerWorkers() {
    this._handle.setOffload(workersStart && !!wasmModule());
  }

  /** Sets a property; when its raster is left for a Worker no picture changes yet, so only the readout (and with
   * it the status line) is written, not the canvases (a frame's worth of painting on a phone). For `act`: false
   * when nothing is to be repainted. */
  setOrWait(m, name, value) {
    m.set(name, value);
    if (!m.job()) return true;
    this.publish(m.readout());
    return false;
  }

  /** After a readout: starts the job it asks for (unless one for it runs, or a drag holds the widget), or stops a
   * job no longer asked for. */
  serveJob(readout) {
    if (!readout?.computing) return this.stopJob();
    const job = this._handle.job();
    if (!job || job.seq === this._job?.seq) return;
    this.stopJob();
    if (this._drag) return;
    const run = runInWorker(job, (n, total) => this.showJob(job, n, total));
    this._job = { seq: job.seq, stop: run.stop };
    this.showJob(job, 0, 0);
    run.done.then((bytes) => {
      if (this._job?.seq !== job.seq || !this._handle || bytes === undefined) return;
      this._job = null;
      if (bytes === null) {
        // No Worker could start: the work is done here, this once and from now on.
        this.guard(() => this._handle.setOffload(false));
        bytes = this.guard(() => this.wasm.runJob(job.kind, job.input, () => {}));
        if (!bytes) return;
      }
      // Taking the bytes back (about 10 ms at CPU ×1 for 1°) and the repaint in frames of their own: together
      // they made a frame of two vsyncs.
      const took = this.guard(() => this._handle.finishJob(job.seq, bytes));
      if (took === undefined) this.dropJob(job);
      if (!took) return;
      requestAnimationFrame(() => {
        if (!this._handle) return;
        this.repaint();
        this.emitChange();
      });
    }, (e) => {
      if (this._job?.seq !== job.seq) return;
      this._job = null;
      this.fail(e);
      this.dropJob(job);
    });
  }

  /** A job that failed (its Worker stopped, or its bytes were refused; the error box says so): the state on
   * screen stays, as after Cancel, rather than the same job starting again after every readout. */
  dropJob(job) {
    if (this._handle?.job()?.seq !== job.seq) return;
    this.stopJob();
    this.act((m) => m.cancelJob());
  }

  /** Ends the running job, if any (superseded, Reset, destroy); the status line goes. */
  stopJob() {
    this._job?.stop();
    this._job = null;
    if (this._jobBox) this._jobBox.hidden = true;
  }

  /** The status line: what the widget computes, how far it is, and Cancel (the state on screen stays). */
  showJob(job, n, total) {
    if (!this._jobBox) {
      this._jobText = h('span');
      const cancel = h('button', { type: 'button', class: 'cs-job-cancel', text: 'Cancel' });
      this._jobBox = h('p', { class: 'cs-job', role: 'status' }, this._jobText, cancel);
      cancel.addEventListener('click', () => {
        this.stopJob();
        this.act((m) => m.cancelJob());
      });
      this.readoutBox.before(this._jobBox);
    }
    this._jobBox.hidden = false;
    const far = total > 0 ? `: ${n} of ${total} obstacles` : '';
    setText(this._jobText, `Computing ${job.what} in the background${far}; the figures show the state before it until it is done. `);
  }
}
