"""The configuration-space widgets of Chapter 4 in Jupyter (and any anywidget host: JupyterLab, Notebook 7,
VS Code, Colab, marimo).

    from cspace_widgets import Morph
    w = Morph(preset="lab")
    w                                   # the widget
    w.scene = {...}                     # a scene in the scene format: the widget recomputes
    w.readout["freeComponents"]         # its numbers, synced back after every change

Each widget is the page's custom element (the same wasm, the same readout); an attribute set from Python is
checked first by the element's own handle (the widgets' wasm, run in wasmtime, or in Pyodide by the browser's
WebAssembly), so a refused value raises `WidgetError` with the message the widget's error box would show, and the
widget keeps its state. The package is pure Python: one py3-none-any wheel for every platform.
"""

from ._elements import WIDGETS, WidgetError

globals().update(WIDGETS)
__all__ = [*WIDGETS, "WidgetError"]
__version__ = "0.5.0"
