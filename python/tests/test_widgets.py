"""The Python side of the notebook widgets (run by tests/notebook/run.mjs in the package's virtual environment):
attributes checked by the element's own handle, the message of a refusal equal to the `cspace` command's, the
classes' attributes equal to the elements', and the example notebook executed headless by nbclient."""

import json
import os
import subprocess
import tempfile
import unittest
from pathlib import Path

import nbformat
from nbclient import NotebookClient

import cspace_widgets
from cspace_widgets import WIDGETS, Doorway, FourBar, HeadingPlanner, Lens, Morph, Studio, TorusSlices, WidgetError
import cspace_widgets._check as check
from cspace_widgets._check import STATIC
from cspace_widgets._elements import _EVERY_ATTRIBUTE

ROOT = Path(__file__).resolve().parents[2]
CLI = Path(os.environ.get("CSPACE_CLI", ROOT / "target/debug/cspace")).resolve()
CLASSES = [Morph, Studio, Doorway, Lens, TorusSlices, HeadingPlanner, FourBar]
BAD_SCENES = [
    {"arm": {"lengths": [1.0, -1.0]}, "obstacles": []},
    {"arm": {"lengths": [1.0, 1.0]}, "obstacles": [{"rect": [1, 0, 0, 1]}]},
    {"arm": {"lengths": [1.0, 1.0]}, "obstacles": [{"polygon": [[0, 0], [0, 1], [1, 0]]}]},
    {"arm": {"lengths": [1.0, 1.0]}, "obstacles": [], "raster": {"n1": 4, "n2": 360}},
    {"arm": {"lengths": [1.0, 1.0]}, "obstacles": [], "colour": "red"},
]


def cli_refusal(scene):
    """What `cspace raster` says about a scene file (stderr, exit status 2), after its "cspace: FILE: " prefix."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(scene, f)
    run = subprocess.run([str(CLI), "raster", f.name], capture_output=True, text=True)
    os.unlink(f.name)
    assert run.returncode == 2, (run.returncode, run.stdout, run.stderr)
    prefix = f"cspace: {f.name}: "
    assert run.stderr.startswith(prefix), run.stderr
    return run.stderr[len(prefix):].strip()


class Attributes(unittest.TestCase):
    def test_each_class_has_its_elements_attributes_in_their_order(self):
        elements = json.loads((STATIC / "elements.json").read_text())
        for cls in CLASSES:
            tag = cls._tag.default_value
            self.assertEqual(list(cls._names), [a["name"] for a in elements[tag]["attributes"]], tag)
            for name in cls._names:
                self.assertIn(name, cls.class_trait_names(), f"{tag}.{name}")
        self.assertEqual(set(_EVERY_ATTRIBUTE), {n for cls in CLASSES for n in cls._names})
        widgets = [t for t, e in elements.items() if e["events"] == elements["cspace-morph"]["events"]]
        self.assertEqual([cls._tag.default_value for cls in WIDGETS.values()], widgets, "a class for every widget")
        self.assertEqual(Morph.__doc__, elements["cspace-morph"]["summary"])
        self.assertIn("0.03", Morph.class_traits()["thickness"].help, "the help states the default")

    def test_values_become_the_attribute_text_the_element_reads(self):
        scene = {"arm": {"lengths": [1.0, 1.0]}, "obstacles": [{"name": "b", "rect": [1.4, -0.1, 1.6, 0.1]}]}
        w = Morph(preset="micro", resolution=2, scene=scene)
        self.assertEqual(w.attributes, {"preset": "micro", "resolution": "2", "scene": json.dumps(scene)})
        lens = Lens(theta2=0, transpose=True, lengths=[1, 0.5])
        self.assertEqual(lens.attributes, {"theta2": "0", "transpose": "true", "lengths": "[1, 0.5]"})
        w.resolution = None
        self.assertNotIn("resolution", w.attributes, "None removes the attribute (the element's default)")

    def test_the_wasm_travels_with_the_model(self):
        w = Doorway()
        self.assertEqual(w._wasm[:4], b"\0asm")
        self.assertTrue(w._esm and "cspace-morph" in Path(STATIC / "cspace_anywidget.js").read_text())


class Refusals(unittest.TestCase):
    def test_a_bad_scene_raises_the_commands_message_and_the_widget_keeps_its_scene(self):
        w = Morph(preset="lab")
        good = {"arm": {"lengths": [1.0, 1.0]}, "obstacles": [{"name": "b", "rect": [1.4, -0.1, 1.6, 0.1]}]}
        w.scene = good
        before = dict(w.attributes)
        for bad in BAD_SCENES:
            with self.assertRaises(WidgetError) as caught:
                w.scene = bad
            self.assertEqual(str(caught.exception), cli_refusal(bad), bad)
            self.assertIsInstance(caught.exception, ValueError)
            self.assertEqual(w.scene, good)
            self.assertEqual(w.attributes, before)

    def test_other_attributes_are_refused_with_what_is_accepted(self):
        cases = [
            (Morph, "resolution", 3, "resolution"),
            (Morph, "preset", "kitchen", "lab"),
            (Doorway, "radius", 0.9, "0.5"),
            (Lens, "lengths", [1, -1], "positive"),
            (TorusSlices, "slices", 9, "6"),
            (Studio, "mode", "orbit", "gjk"),
            (HeadingPlanner, "theta", "north", "theta"),
            (FourBar, "lengths", [1, 0.1, 0.1, 5], "no one of them longer than the other three"),
        ]
        for cls, name, value, hint in cases:
            w = cls()
            with self.assertRaises(WidgetError, msg=f"{cls.__name__}.{name} = {value!r}") as caught:
                setattr(w, name, value)
            self.assertIn(hint, str(caught.exception), f"{cls.__name__}.{name}: {caught.exception}")
            self.assertNotIn(name, w.attributes)

    def test_the_current_attributes_count_and_a_python_object_is_refused_plainly(self):
        s = Studio(preset="contacts_f7")
        s.at = "qa"
        self.assertEqual(s.attributes["at"], "qa")
        with self.assertRaises(WidgetError) as caught:
            Doorway(radius=object())
        self.assertIn("not an attribute value", str(caught.exception))


class WithoutARuntime(unittest.TestCase):
    """Where no WebAssembly runtime can be had, nothing is checked in Python, and the widget says so once."""

    def setUp(self):
        check._runtime.cache_clear()
        self.wasm = check.WASM
        check.WASM = Path("/nonexistent/cspace_wasm_bg.wasm")

    def tearDown(self):
        check.WASM = self.wasm
        check._runtime.cache_clear()

    def test_the_reason_is_given_a_widget_warns_and_the_value_goes_to_the_browser(self):
        self.assertIn("wasm is missing", check.checking())
        with self.assertWarns(UserWarning) as warned:
            w = Morph(preset="lab")
        self.assertIn("still refuses a bad value in the browser", str(warned.warning))
        w.resolution = 3
        self.assertEqual(w.attributes, {"preset": "lab", "resolution": "3"})

    def test_a_runtime_that_cannot_start_is_a_reason_not_an_error(self):
        class Refusing:
            def __init__(self, wasm):
                raise RuntimeError("WebAssembly.Module(): compiling a module over 8 MB is disallowed on the main thread")

        check.WASM = self.wasm
        kinds = check._Wasmtime, check._Browser
        check._Wasmtime = check._Browser = Refusing
        try:
            self.assertIn("could not load the widgets' wasm (RuntimeError: WebAssembly.Module()", check.checking())
            self.assertIsNone(check.refusal("cspace-morph", [], "resolution", "3"), "the browser checks it instead")
            with self.assertWarns(UserWarning):
                w = Morph(preset="lab")
            w.resolution = 3
            self.assertEqual(w.attributes, {"preset": "lab", "resolution": "3"})
        finally:
            check._Wasmtime, check._Browser = kinds

    def test_a_runtime_that_traps_answers_in_words_and_starts_afresh(self):
        class Trapping:
            def ask(self, question):
                raise RuntimeError("wasm trap: unreachable")

        cached = check._runtime
        check._runtime = _Fixed(Trapping())
        try:
            self.assertIn("the check failed inside the widget", check.refusal("cspace-morph", [], "resolution", "1"))
            self.assertTrue(check._runtime.cleared, "the next check makes a new runtime")
        finally:
            check._runtime = cached


class _Fixed:
    """A stand-in for the cached `_runtime`: gives `runtime` and records `cache_clear()`."""

    def __init__(self, runtime):
        self.runtime, self.cleared = runtime, False

    def __call__(self):
        return self.runtime

    def cache_clear(self):
        self.cleared = True


class Notebook(unittest.TestCase):
    def test_the_example_notebook_runs_headless(self):
        nb = nbformat.read(ROOT / "examples/jupyter/lab.ipynb", as_version=4)
        NotebookClient(nb, timeout=120, kernel_name="python3").execute()
        code = [c for c in nb.cells if c.cell_type == "code"]
        for c in code:
            self.assertFalse([o for o in c.outputs if o.output_type == "error"], c.source)
        view = code[0].outputs[0]["data"]
        self.assertIn("application/vnd.jupyter.widget-view+json", view)
        refused = code[2].outputs[0]["text"].strip()
        self.assertEqual(refused, "refused: " + cli_refusal({"arm": {"lengths": [1.0, -1.0]}, "obstacles": []}))
        self.assertEqual(code[3].outputs[0]["text"].strip(), "no readout: no browser has drawn the widget yet")
        self.assertEqual(cspace_widgets.__version__, "0.5.0")


if __name__ == "__main__":
    unittest.main()
