// The Worker a widget's long job runs in (web/jobs.js, issue 34.2): the page's compiled wasm instantiated again
// here, one job run, its bytes sent back (transferred, not copied). A message of its own for each step: `started`
// once the wasm is up, `progress` as the job goes, then `bytes` or `error`.
import { loadWasm } from './wasm.js';

self.onmessage = async ({ data: { module, kind, input } }) => {
  try {
    const wasm = await loadWasm({ module });
    self.postMessage({ started: true });
    const bytes = wasm.runJob(kind, input, (done, total) => self.postMessage({ progress: [done, total] }));
    self.postMessage({ bytes }, [bytes.buffer]);
  } catch (e) {
    self.postMessage({ error: String(e?.message ?? e) });
  }
};
