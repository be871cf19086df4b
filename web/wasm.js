// Loads the wasm once per page, however many widgets it holds, and turns a trap into a page-wide crash state.
import init, * as bindings from './pkg/cspace_wasm.js';

let loading = null;
let exports = null;
let compiled = null;
let crashed = false;
const crashListeners = new Set();

/** Where the wasm is: `loadWasm({ url })`, else a `data-wasm-url` on any script tag of the page (relative to the
 * page), else next to this module. */
function wasmSource({ url, module } = {}) {
  if (module) return module;
  const tagged = globalThis.document?.querySelector('script[data-wasm-url]')?.dataset.wasmUrl;
  if (url ?? tagged) return new URL(url ?? tagged, globalThis.document?.baseURI ?? import.meta.url);
  return new URL('./pkg/cspace_wasm_bg.wasm', import.meta.url);
}

/** The wasm bindings, loaded once (the first call's options win). Options: `url` (where the .wasm is, for a host
 * that moves or renames files), or `module` (a WebAssembly.Module, or the bytes, for a bundler or a notebook that
 * inlines it). */
export function loadWasm(options) {
  loading ??= compile(wasmSource(options))
    .then((module) => {
      compiled = module;
      return init({ module_or_path: module });
    })
    .then((e) => {
      exports = e;
      return bindings;
    });
  return loading;
}

/** The compiled module once loaded (null before): a Worker instantiates the same one (web/jobs.js). */
export function wasmModule() {
  return compiled;
}

/** A WebAssembly.Module from a URL (streamed when the server says application/wasm), bytes or a module. */
async function compile(source) {
  if (source instanceof WebAssembly.Module) return source;
  if (!(source instanceof URL)) return WebAssembly.compile(source);
  const response = await fetch(source);
  if (!response.ok) throw new Error(`failed to fetch Wasm: ${response.status} ${response.statusText} fetching '${source}'`);
  if (response.headers.get('content-type')?.startsWith('application/wasm')) return WebAssembly.compileStreaming(response);
  return WebAssembly.compile(await response.arrayBuffer());
}

/** Bytes of the shared wasm linear memory (0 before loading): for memory checks. */
export function wasmMemoryBytes() {
  return exports ? exports.memory.buffer.byteLength : 0;
}

/** Whether the shared instance has trapped (a Rust panic aborts it). */
export function hasCrashed() {
  return crashed;
}

/** Called with no argument when the instance traps; returns an unsubscribe function. */
export function onCrash(fn) {
  crashListeners.add(fn);
  return () => crashListeners.delete(fn);
}

/** Marks the instance dead when `err` is a trap; returns true then. */
export function noteTrap(err) {
  if (err instanceof WebAssembly.RuntimeError) {
    if (!crashed) {
      crashed = true;
      for (const fn of [...crashListeners]) fn();
    }
    return true;
  }
  return false;
}
