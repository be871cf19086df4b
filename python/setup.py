# The front end and the wasm are built by scripts/python.sh into src/cspace_widgets/static/; a wheel built without
# them would install a package that cannot draw or check anything, so the build stops and says what to run.
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

STATIC = Path(__file__).resolve().parent / "src/cspace_widgets/static"
NEEDED = ["cspace_anywidget.js", "cspace-widgets.css", "cspace_wasm_bg.wasm", "elements.json"]


class BuildPy(build_py):
    def run(self):
        missing = [n for n in NEEDED if not (STATIC / n).is_file()]
        if missing:
            raise SystemExit(f"{STATIC} lacks {', '.join(missing)}: run `bash scripts/python.sh` in the repository first")
        super().run()


setup(cmdclass={"build_py": BuildPy})
