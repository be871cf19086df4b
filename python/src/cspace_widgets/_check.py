"""The widgets' attribute check: the native library built from crates/cspace-py, through ctypes."""

import ctypes
import json
from functools import lru_cache
from pathlib import Path

STATIC = Path(__file__).parent / "static"


@lru_cache(maxsize=1)
def _library():
    found = sorted(STATIC.glob("*cspace_py.*"))
    if not found:
        raise ImportError(f"the widgets' native check is missing from {STATIC} (build the package with scripts/python.sh)")
    lib = ctypes.CDLL(str(found[0]))
    lib.cspace_check.argtypes = [ctypes.c_char_p] * 4 + [ctypes.c_char_p, ctypes.c_size_t]
    lib.cspace_check.restype = ctypes.c_size_t
    return lib


def refusal(tag, current, name, text):
    """The message the element `tag` shows when attribute `name` is set to `text` (None: removed) while it holds
    `current` (a list of (name, text) pairs in the element's order), or None when it accepts it."""
    args = [s.encode() for s in (tag, json.dumps(current), name)] + [None if text is None else text.encode()]
    cap = 1024
    while True:
        out = ctypes.create_string_buffer(cap)
        n = _library().cspace_check(*args, out, cap)
        if n == 0:
            return None
        if n < cap:
            return out.value.decode("utf-8", errors="replace")
        cap = n + 1
