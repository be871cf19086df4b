"""The widgets' attribute check: the element's own handle, run in the widgets' wasm (static/cspace_wasm_bg.wasm, the
file the front end loads) through its plain exports `cspace_check*` (crates/cspace-wasm/src/check.rs).

The runtime is `wasmtime` on CPython and the browser's `WebAssembly` in Pyodide (JupyterLite), so the package is
pure Python (one py3-none-any wheel). Where neither is found, nothing is checked in Python: `checking()` says why,
and the widget in the browser still refuses a bad value with its error box and reports it in `error`.
"""

import json
import sys
from functools import lru_cache
from pathlib import Path

STATIC = Path(__file__).parent / "static"
WASM = STATIC / "cspace_wasm_bg.wasm"


class _Trapped(RuntimeError):
    """The check called into JavaScript, which a runtime outside the browser does not have (a bug)."""


def _trap(*_args):
    raise _Trapped("the check called a JavaScript import")


class _Wasmtime:
    """The module in wasmtime (CPython): its wasm-bindgen imports defined as traps, compiled once per process
    (wasmtime's own cache keeps the machine code between processes where it may write one)."""

    def __init__(self, wasm):
        import wasmtime

        config = wasmtime.Config()
        try:
            config.cache = True
        except Exception:  # no writable cache folder: compile each time
            pass
        engine = wasmtime.Engine(config)
        module = wasmtime.Module(engine, wasm)
        self._store = wasmtime.Store(engine)
        imports = [wasmtime.Func(self._store, i.type, _trap) for i in module.imports]
        self._exports = wasmtime.Instance(self._store, module, imports).exports(self._store)
        self._memory = self._exports["memory"]

    def _call(self, name, *args):
        return self._exports[name](self._store, *args)

    def ask(self, question):
        # An error on the way drops this instance, its memory with it (refusal() starts afresh): nothing is freed
        # on a trapped instance, whose own error would hide the trap's.
        p = self._call("cspace_check_alloc", len(question))
        self._memory.write(self._store, question, p)
        n = self._call("cspace_check", p, len(question))
        self._call("cspace_check_free", p, len(question))
        if n == 0:
            return None
        at = self._call("cspace_check_message")
        return bytes(self._memory.read(self._store, at, at + n)).decode("utf-8", errors="replace")


class _Browser:
    """The module in Pyodide's host (`js.WebAssembly`, synchronous: JupyterLite's kernel runs in a Worker)."""

    def __init__(self, wasm):
        import js
        from pyodide.ffi import create_proxy, to_js

        module = js.WebAssembly.Module.new(to_js(wasm))
        imports = js.Object.new()
        self._proxy = create_proxy(_trap)
        for i in js.WebAssembly.Module.imports(module):
            if not hasattr(imports, i.module):
                setattr(imports, i.module, js.Object.new())
            setattr(getattr(imports, i.module), i.name, self._proxy)
        self._exports = js.WebAssembly.Instance.new(module, imports).exports
        self._js = js

    def _view(self, p, n):
        return self._js.Uint8Array.new(self._exports.memory.buffer, p, n)

    def ask(self, question):
        from pyodide.ffi import to_js

        p = self._exports.cspace_check_alloc(len(question))  # on an error, as in _Wasmtime.ask
        self._view(p, len(question)).set(to_js(question))
        n = self._exports.cspace_check(p, len(question))
        self._exports.cspace_check_free(p, len(question))
        if n == 0:
            return None
        return self._view(self._exports.cspace_check_message(), n).to_bytes().decode("utf-8", errors="replace")


@lru_cache(maxsize=1)
def _runtime():
    """The check's runtime, or the reason there is none (a str)."""
    if not WASM.exists():
        return f"the widgets' wasm is missing from {STATIC} (build the package with scripts/python.sh)"
    kind = _Browser if sys.platform == "emscripten" else _Wasmtime
    try:
        return kind(WASM.read_bytes())
    except ImportError as e:
        return f"no WebAssembly runtime to check attributes in Python ({e}; pip install wasmtime)"
    except Exception as e:  # e.g. Pyodide on a page's main thread, where the browser compiles no large module at once
        return f"the WebAssembly runtime could not load the widgets' wasm ({type(e).__name__}: {e})"


def checking():
    """None when attributes are checked in Python; otherwise why not (they are still checked by the widget)."""
    r = _runtime()
    return r if isinstance(r, str) else None


def refusal(tag, current, name, text):
    """The message the element `tag` shows when attribute `name` is set to `text` (None: removed) while it holds
    `current` (a list of (name, text) pairs in the element's order), or None when it accepts it (or when there is no
    runtime to ask: see `checking()`)."""
    runtime = _runtime()
    if isinstance(runtime, str):
        return None
    question = json.dumps({"tag": tag, "current": current, "name": name, "value": text}).encode()
    try:
        return runtime.ask(question)
    except Exception as e:  # a trap: the handle panicked or called JavaScript; the next check starts afresh
        _runtime.cache_clear()
        return f"the check failed inside the widget (a bug; please report it): {e}"
