"""Build hook: the example scenarios ship inside the package (everything else is in pyproject.toml).

The repository keeps one copy of the examples, the top-level ``sumo_networks/`` (rebuilt by
``tools/build_sumo_networks.py``). A wheel carries them as ``ebussim/data/sumo_networks/``,
copied here when the package is built (``pip install .``, ``pip wheel .``, a wheel built from the
sdist, which holds ``sumo_networks/`` through MANIFEST.in). An editable install copies nothing:
``ebussim.examples`` finds the checkout's folder itself. Neither a symlink under ``src/`` (not
portable, and how far setuptools follows one into a wheel depends on its version) nor
``data-files`` (installed outside the package, under the prefix, where the code cannot find it
reliably) gives both.
"""

from __future__ import annotations

import fnmatch
import os
import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

EXAMPLES = Path(__file__).resolve().parent / "sumo_networks"
#: Where the examples go inside the package (ebussim.examples.INSTALLED reads them there).
PACKAGE_DIR = ("ebussim", "data", "sumo_networks")
#: Never shipped: SUMO's outputs of local runs (gitignored; Bologna's own run.sumocfg writes tripinfos.xml and
#: sumo_log.txt) and editor or Python litter.
EXCLUDE = ("*.out.xml", "tripinfos.xml", "sumo_log.txt", ".*", "__pycache__", "*.pyc")


def example_files() -> list[Path]:
    """The files of ``sumo_networks/`` to ship, relative to it, sorted."""
    if not (EXAMPLES / "README.md").is_file():
        raise FileNotFoundError(f"{EXAMPLES}: the example scenarios are missing; build from a checkout or "
                                "an sdist that holds sumo_networks/ (MANIFEST.in grafts it)")
    found = []
    for folder, dirs, files in os.walk(EXAMPLES):
        dirs[:] = sorted(d for d in dirs if not any(fnmatch.fnmatch(d, p) for p in EXCLUDE))
        for name in files:
            if not any(fnmatch.fnmatch(name, p) for p in EXCLUDE):
                found.append((Path(folder) / name).relative_to(EXAMPLES))
    return sorted(found)


class build_py_with_examples(build_py):
    """``build_py`` that also copies ``sumo_networks/`` into the built package."""

    def run(self):
        super().run()
        if self.editable_mode:
            return  # the checkout's sumo_networks/ is found in place
        target = Path(self.build_lib, *PACKAGE_DIR)
        # A build folder left from an earlier build must not ship examples removed since.
        if target.exists():
            shutil.rmtree(target)
        for rel in example_files():
            self.mkpath(str((target / rel).parent))
            self.copy_file(str(EXAMPLES / rel), str(target / rel))

    def get_outputs(self, include_bytecode=1):
        outputs = super().get_outputs(include_bytecode)
        if self.editable_mode:
            return outputs
        return outputs + [str(Path(self.build_lib, *PACKAGE_DIR, rel)) for rel in example_files()]


setup(cmdclass={"build_py": build_py_with_examples})
