"""One anywidget class per element; the attributes are the element's (web/interface.js), in its order."""

import json
import warnings

import anywidget
import traitlets

from ._check import STATIC, checking, refusal


class WidgetError(traitlets.TraitError, ValueError):
    """A value the widget refuses: the message says what is wrong and what is accepted (the error box's text)."""


def _text(value):
    """An attribute's text for a Python value: None removes the attribute, a dict or list is JSON."""
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float, dict, list, tuple)):
        return json.dumps(value)
    raise WidgetError(f"{type(value).__name__} is not an attribute value; use a str, a number, a bool, a dict or a list")


def _attribute(default=None, help=""):
    """An element attribute as a trait: None (the attribute absent, the element's default) until set."""
    return traitlets.Any(default, allow_none=True, help=help)


#: The elements' interface (web/interface.js, written into the package as static/elements.json): each widget's
#: tag, Python class name, summary and attributes. The classes below are made from it, so they cannot drift.
_INTERFACE = json.loads((STATIC / "elements.json").read_text())
_WIDGET_TAGS = [tag for tag, e in _INTERFACE.items() if e.get("python")]

#: Every attribute of every widget (a class checks and sends the ones it has).
_EVERY_ATTRIBUTE = tuple(dict.fromkeys(a["name"] for t in _WIDGET_TAGS for a in _INTERFACE[t]["attributes"]))


class _Element(anywidget.AnyWidget):
    """The element `_tag` in a notebook cell; `readout` is its numbers, synced after every change."""

    _esm = STATIC / "cspace_anywidget.js"
    _css = STATIC / "cspace-widgets.css"
    _wasm = traitlets.Bytes(b"").tag(sync=True)
    _tag = traitlets.Unicode("").tag(sync=True)
    #: Attribute name → text, as the element holds them (each accepted by the element's handle first, run in the
    #: widgets' wasm: see _check.py).
    attributes = traitlets.Dict().tag(sync=True)
    #: The widget's numbers (camelCase keys, as on the page), or None before the front end has drawn it.
    readout = traitlets.Dict(default_value=None, allow_none=True, read_only=True).tag(sync=True)
    #: The last message the front end reported ("" for none).
    error = traitlets.Unicode("", read_only=True).tag(sync=True)
    _names = ()

    def __init__(self, **kwargs):
        reason = checking()
        if reason:
            warnings.warn(f"cspace_widgets: {reason}. The widget still refuses a bad value in the browser, "
                          "with its error box, and reports it in `error`.", stacklevel=2)
        super().__init__(_wasm=_wasm_bytes(), **kwargs)

    def _current(self, without):
        return [[n, self.attributes[n]] for n in self._names if n in self.attributes and n != without]

    @traitlets.validate(*_EVERY_ATTRIBUTE)
    def _check_attribute(self, proposal):
        name, value = proposal["trait"].name, proposal["value"]
        message = refusal(self._tag, self._current(name), name, _text(value))
        if message:
            raise WidgetError(message)
        return value

    @traitlets.observe(*_EVERY_ATTRIBUTE)
    def _apply_attribute(self, change):
        text = _text(change["new"])
        attributes = {n: t for n, t in self.attributes.items() if n != change["name"]}
        if text is not None:
            attributes[change["name"]] = text
        self.attributes = attributes


_WASM = None


def _wasm_bytes():
    global _WASM
    if _WASM is None:
        _WASM = (STATIC / "cspace_wasm_bg.wasm").read_bytes()
    return _WASM


def _widget_class(tag):
    """The class of the widget element `tag`: its attributes as traits, in the element's order."""
    e = _INTERFACE[tag]
    body = {
        "__doc__": e["summary"],
        "__module__": "cspace_widgets",
        "_tag": traitlets.Unicode(tag).tag(sync=True),
        "_names": tuple(a["name"] for a in e["attributes"]),
    }
    for a in e["attributes"]:
        default = a["default"]
        body[a["name"]] = _attribute(help=a["description"] + (f" (default: {default})" if default else ""))
    return type(e["python"], (_Element,), body)


#: Every widget class by its name (Morph, Studio, …), in the chapter's order.
WIDGETS = {cls.__name__: cls for cls in map(_widget_class, _WIDGET_TAGS)}
globals().update(WIDGETS)
