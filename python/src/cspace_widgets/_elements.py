"""One anywidget class per element; the attributes are the element's (web/interface.js), in its order."""

import json

import anywidget
import traitlets

from ._check import STATIC, refusal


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


#: Every attribute of every element below (a class checks and sends the ones it has).
_EVERY_ATTRIBUTE = (
    "preset", "scene", "resolution", "thickness", "torus", "robot", "obstacle", "theta", "at", "mode", "radius",
    "disc", "lengths", "theta1", "theta2", "transpose", "qdot", "l3", "slices", "q", "yaw", "pick",
)


class _Element(anywidget.AnyWidget):
    """The element `_tag` in a notebook cell; `readout` is its numbers, synced after every change."""

    _esm = STATIC / "cspace_anywidget.js"
    _css = STATIC / "cspace-widgets.css"
    _wasm = traitlets.Bytes(b"").tag(sync=True)
    _tag = traitlets.Unicode("").tag(sync=True)
    #: Attribute name → text, as the element holds them (each accepted by the element's handle first).
    attributes = traitlets.Dict().tag(sync=True)
    #: The widget's numbers (camelCase keys, as on the page), or None before the front end has drawn it.
    readout = traitlets.Dict(default_value=None, allow_none=True, read_only=True).tag(sync=True)
    #: The last message the front end reported ("" for none).
    error = traitlets.Unicode("", read_only=True).tag(sync=True)
    _names = ()

    def __init__(self, **kwargs):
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


class Morph(_Element):
    """The C-Space Morph (§3.2.2): a two-link arm among blocks beside its torus of joint angles."""

    _tag = traitlets.Unicode("cspace-morph").tag(sync=True)
    _names = ("preset", "scene", "resolution", "thickness", "torus")
    preset = _attribute(help="micro, workbench, lab or buried")
    scene = _attribute(help="a Workbench scene (a dict in the scene format); wins over preset")
    resolution = _attribute(help="degrees per cell: 1 or 2")
    thickness = _attribute(help="the link radius in metres, 0 to 0.1")
    torus = _attribute(help="the glued torus panel: on or off")


class Studio(_Element):
    """The Minkowski Studio (App. F): the star algorithm, the SE(2) stack of slices and GJK."""

    _tag = traitlets.Unicode("minkowski-studio").tag(sync=True)
    _names = ("preset", "robot", "obstacle", "theta", "at", "mode")
    preset = _attribute(help="star or contacts_f7")
    robot = _attribute(help="a convex counterclockwise vertex list [[x, y], ...]")
    obstacle = _attribute(help="a vertex list, as robot")
    theta = _attribute(help="the robot's heading in degrees")
    at = _attribute(help="with contacts_f7: qa or qb")
    mode = _attribute(help="star, stack or gjk")


class Doorway(_Element):
    """The disc doorway (§3.2.1): a room, a doorway, a crate and three discs; the grown map and the path."""

    _tag = traitlets.Unicode("disc-doorway").tag(sync=True)
    _names = ("radius", "disc")
    radius = _attribute(help="your disc's radius in metres, 0 to 0.5")
    disc = _attribute(help="point, rusty or custom")


class Lens(_Element):
    """The Jacobian Lens (§3.8): the velocity ellipse, the force map and the singular configurations."""

    _tag = traitlets.Unicode("jacobian-lens").tag(sync=True)
    _names = ("lengths", "theta1", "theta2", "transpose", "qdot")
    lengths = _attribute(help="a pair of positive link lengths")
    theta1 = _attribute(help="joint angle θ1 in degrees")
    theta2 = _attribute(help="joint angle θ2 in degrees")
    transpose = _attribute(help="show the force map Jᵀ")
    qdot = _attribute(help="a pair of joint speeds in rad/s")


class TorusSlices(_Element):
    """A three-link arm on T³ (Exercise 5): θ3-slices side by side and a stacked view."""

    _tag = traitlets.Unicode("torus-slices").tag(sync=True)
    _names = ("preset", "scene", "l3", "resolution", "slices", "q", "yaw")
    preset = _attribute(help="workbench3, micro, workbench or lab")
    scene = _attribute(help="a Workbench scene; the third link is l3")
    l3 = _attribute(help="the third link's length, 0 to 0.8 m")
    resolution = _attribute(help="degrees per cell: 1, 2 or 3")
    slices = _attribute(help="how many θ3-slices side by side, 1 to 6")
    q = _attribute(help="[θ1, θ2, θ3] in degrees")
    yaw = _attribute(help="the stacked view's turn in degrees")


class HeadingPlanner(_Element):
    """A convex robot translating at a fixed heading (Exercise 6): QO(θ), a path, the headings with a path."""

    _tag = traitlets.Unicode("heading-planner").tag(sync=True)
    _names = ("preset", "scene", "theta", "pick")
    preset = _attribute(help="rod")
    scene = _attribute(help="a translation scene (a dict)")
    theta = _attribute(help="the heading in degrees")
    pick = _attribute(help="what the arrow keys move: an obstacle's name, start or goal")
