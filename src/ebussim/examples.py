"""The shipped example scenarios: where they are, and copying them out of the install.

The repository keeps them once, as the top-level ``sumo_networks/``; a built package (wheel,
``pip install .``) carries a copy as ``ebussim/data/sumo_networks/`` (setup.py's build step).
This module is the one place that locates them: the installed copy first, then the checkout's
folder (an editable install, or ``PYTHONPATH=src``), else an error that says what to do.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass
from pathlib import Path

from ebussim.errors import InternalError, ParameterError

_PACKAGE = Path(__file__).resolve().parent
#: The copy inside an installed (non-editable) package.
INSTALLED = _PACKAGE / "data" / "sumo_networks"
#: The repository's folder, seen from ``src/ebussim/`` of a checkout.
CHECKOUT = _PACKAGE.parents[1] / "sumo_networks"
#: Never copied out: SUMO's outputs of local runs (Bologna's published run.sumocfg writes tripinfos.xml
#: and sumo_log.txt) and litter (setup.py ships the same selection).
EXCLUDE = ("*.out.xml", "tripinfos.xml", "sumo_log.txt", ".*", "__pycache__", "*.pyc")


@dataclass(frozen=True)
class Example:
    """One shipped scenario folder (its sumocfg plus its files and README)."""

    name: str
    path: Path
    title: str


def examples_root() -> Path:
    """The folder that holds the examples: the installed package data, else the checkout's ``sumo_networks/``."""
    for root in (INSTALLED, CHECKOUT):
        if (root / "README.md").is_file():
            return root
    raise InternalError(
        f"the shipped example scenarios are missing: neither the package data {INSTALLED} nor a checkout's "
        f"{CHECKOUT} holds them; reinstall ebussim (`pip install .` from a checkout or an sdist, whose build "
        "copies sumo_networks/ into the package) or run from a source checkout"
    )


def example_names() -> list[str]:
    """Names of the shipped scenarios, sorted: the folders with a ``.sumocfg`` (``scenario.sumocfg``
    for those ebussim built; a published scenario keeps its own name, Bologna's ``run.sumocfg``,
    which :func:`ebussim.schedule.folder.find_sumocfg` takes as a folder's only sumocfg)."""
    root = examples_root()
    return sorted(p.name for p in root.iterdir() if p.is_dir() and any(p.glob("*.sumocfg")))


def example_path(name: str) -> Path:
    """The folder of the shipped scenario ``name`` (e.g. ``platon_case_study``)."""
    names = example_names()
    if name not in names:
        raise ParameterError(f"example {name!r}: no such shipped scenario; shipped: {', '.join(names)}")
    return examples_root() / name


def _title(readme: Path) -> str:
    """The first sentence-ish of a README's first paragraph (the line under its heading)."""
    para = []
    for line in readme.read_text(encoding="utf-8").splitlines():
        if line.startswith("#"):
            continue
        if not line.strip():
            if para:
                break
            continue
        para.append(line.strip())
    text = " ".join(para)
    for sep in ("; ", ": ", " ("):  # the subject, without the sources and licences that follow
        text = text.split(sep)[0]
    return text if len(text) <= 100 else text[:97] + "..."


def list_examples() -> list[Example]:
    """Every shipped scenario with its folder and a one-line title from its README."""
    root = examples_root()
    out = []
    for name in example_names():
        readme = root / name / "README.md"
        out.append(Example(name, root / name, _title(readme) if readme.is_file() else ""))
    return out


def copy_examples(dest, names=None) -> list[Path]:
    """Copy shipped scenarios (default: all, with the index README) into ``dest/<name>/``; returns the folders.

    Nothing is overwritten: when one of the target folders exists already, nothing is copied.
    """
    chosen = example_names() if not names else list(dict.fromkeys(names))
    folders = [example_path(n) for n in chosen]  # unknown names fail before anything is copied
    dest = Path(dest)
    if dest.exists() and not dest.is_dir():
        raise ParameterError(f"--out {dest}: is a file; give a folder to copy the examples into")
    taken = [str(dest / n) for n in chosen if (dest / n).exists()]
    if taken:
        raise ParameterError(f"--out {dest}: {', '.join(taken)} {'exists' if len(taken) == 1 else 'exist'} already; "
                             "remove it or give another folder (nothing was copied)")
    dest.mkdir(parents=True, exist_ok=True)
    out = []
    for name, src in zip(chosen, folders):
        out.append(Path(shutil.copytree(src, dest / name, ignore=shutil.ignore_patterns(*EXCLUDE))))
    index = examples_root() / "README.md"
    if not names and not (dest / "README.md").exists():
        shutil.copy2(index, dest / "README.md")
    return out
