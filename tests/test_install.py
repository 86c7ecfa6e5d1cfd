"""Installed, not only checked out: the shipped examples in the built package, and where the code finds them.

The wheel test builds an sdist and a wheel from it (the path ``python -m build`` takes; ``pip install .``
builds the same wheel in place) from a copy of the build inputs, and reads the wheel's listing; like any
install, pip fetches the build requirements (setuptools, wheel) into its isolated build env. That a
fresh venv's non-editable install runs ``ebussim demo`` is checked by ``.ci/run`` (it installs every
dependency, too slow for a test).
"""

from __future__ import annotations

import hashlib
import shutil
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

from ebussim import examples
from ebussim.cli import main
from ebussim.day import reference
from ebussim.errors import InternalError, ParameterError

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "sumo_networks"


def _shippable(folder: Path) -> dict[str, str]:
    """Relative path -> sha256 of the files of an examples folder that must ship (all but SUMO outputs, litter)."""
    out = {}
    for p in sorted(folder.rglob("*")):
        rel = p.relative_to(folder)
        if p.is_file() and not any(part.startswith(".") or part == "__pycache__" for part in rel.parts) \
                and not p.name.endswith((".out.xml", ".pyc")):
            out[rel.as_posix()] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def _fake_examples(root: Path, names=("alpha", "beta")) -> Path:
    root.mkdir(parents=True)
    (root / "README.md").write_text("# Example SUMO scenarios\n", encoding="utf-8")
    for n in names:
        (root / n).mkdir()
        (root / n / "scenario.sumocfg").write_text("<configuration/>\n", encoding="utf-8")
        (root / n / "README.md").write_text(f"# {n}\n\nThe {n} network (a source, MIT); built by hand.\n", encoding="utf-8")
    (root / "not_a_scenario").mkdir()  # no sumocfg: not an example
    (root / "not_a_scenario" / "README.md").write_text("# notes\n", encoding="utf-8")
    return root


@pytest.fixture
def located(monkeypatch, tmp_path):
    """Point ebussim.examples at fake installed / checkout folders; returns (installed, checkout)."""
    installed, checkout = tmp_path / "site" / "sumo_networks", tmp_path / "checkout" / "sumo_networks"
    monkeypatch.setattr(examples, "INSTALLED", installed)
    monkeypatch.setattr(examples, "CHECKOUT", checkout)
    return installed, checkout


def test_the_checkout_examples_are_found_from_a_checkout():
    if ROOT / "src" not in Path(examples.__file__).resolve().parents:
        pytest.skip(f"ebussim is imported from an install ({examples.__file__}), not from this checkout's src/")
    # From the source tree (PYTHONPATH=src or an editable install) there is no second copy: the checkout's folder.
    assert not examples.INSTALLED.exists()
    assert examples.examples_root() == SOURCE
    expected = sorted({p.parent.name for p in SOURCE.glob("*/*.sumocfg")})
    assert examples.example_names() == expected and "platon_case_study" in expected
    assert "bologna" in expected  # published with its own run.sumocfg
    assert reference.case_study_folder() == SOURCE / "platon_case_study"
    assert reference.CASE_STUDY == SOURCE / "platon_case_study"


def test_the_installed_copy_comes_first_then_the_checkout_then_a_clear_error(located):
    installed, checkout = located
    with pytest.raises(InternalError) as e:
        examples.examples_root()
    assert str(installed) in str(e.value) and str(checkout) in str(e.value) and "reinstall" in str(e.value)
    with pytest.raises(InternalError):
        reference.case_study_folder()
    _fake_examples(checkout, names=("platon_case_study",))
    assert examples.examples_root() == checkout
    assert reference.case_study_folder() == checkout / "platon_case_study"
    _fake_examples(installed)
    assert examples.examples_root() == installed
    assert examples.example_names() == ["alpha", "beta"]
    (installed / "published").mkdir()  # a published scenario keeps its own config's name
    (installed / "published" / "run.sumocfg").write_text("<configuration/>\n", encoding="utf-8")
    assert examples.example_names() == ["alpha", "beta", "published"]
    shutil.rmtree(installed / "published")
    assert examples.example_path("beta") == installed / "beta"
    with pytest.raises(ParameterError, match="'gamma'.*shipped: alpha, beta"):
        examples.example_path("gamma")
    assert [(x.name, x.title) for x in examples.list_examples()] == [("alpha", "The alpha network"),
                                                                    ("beta", "The beta network")]


def test_copy_examples_copies_without_sumo_outputs_and_never_overwrites(located, tmp_path):
    installed, _ = located
    _fake_examples(installed)
    (installed / "alpha" / "tripinfo.out.xml").write_text("<tripinfos/>\n", encoding="utf-8")
    dest = tmp_path / "mine"
    folders = examples.copy_examples(dest)
    assert folders == [dest / "alpha", dest / "beta"]
    assert (dest / "README.md").is_file() and (dest / "beta" / "scenario.sumocfg").is_file()
    assert not (dest / "alpha" / "tripinfo.out.xml").exists()
    with pytest.raises(ParameterError, match="exists already.*nothing was copied"):
        examples.copy_examples(dest, ["beta"])
    other = tmp_path / "other"
    with pytest.raises(ParameterError, match="'gamma'"):
        examples.copy_examples(other, ["alpha", "gamma"])
    assert not other.exists()  # an unknown name fails before anything is copied
    assert examples.copy_examples(other, ["beta"]) == [other / "beta"]
    assert not (other / "alpha").exists() and not (other / "README.md").exists()


def test_cli_examples_lists_and_copies(capsys, tmp_path):
    assert main(["examples"]) == 0
    out = capsys.readouterr().out
    assert str(SOURCE) in out
    for name in examples.example_names():
        assert name in out
    assert main(["examples", "israel_2126_shapes", "--out", str(tmp_path / "sn")]) == 0
    assert (tmp_path / "sn" / "israel_2126_shapes" / "scenario.sumocfg").is_file()
    assert _shippable(tmp_path / "sn" / "israel_2126_shapes") == _shippable(SOURCE / "israel_2126_shapes")
    assert main(["examples", "israel_2126_shapes", "--out", str(tmp_path / "sn")]) == 2
    assert "exists already" in capsys.readouterr().err
    assert main(["examples", "israel_2126_shapes"]) == 2  # naming examples without --out
    assert "--out" in capsys.readouterr().err


def test_wheel_and_sdist_ship_the_examples(tmp_path):
    """sdist (must carry sumo_networks/) -> wheel (must carry it as package data, byte for byte, no SUMO outputs)."""
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "setup.py", "MANIFEST.in", "README.md"):
        shutil.copy2(ROOT / name, src / name)
    litter = shutil.ignore_patterns("__pycache__", "*.pyc", "*.egg-info")
    shutil.copytree(ROOT / "src", src / "src", ignore=litter)
    shutil.copytree(SOURCE, src / "sumo_networks", ignore=litter)
    # A SUMO output left by a local run must stay out of both.
    (src / "sumo_networks" / "platon_case_study" / "tripinfo.out.xml").write_text("<tripinfos/>\n", encoding="utf-8")
    dist = tmp_path / "dist"
    # The sdist through setuptools' PEP 517 hook (offline); the wheel through pip, from the sdist.
    run = subprocess.run([sys.executable, "-c", f"from setuptools.build_meta import build_sdist; print(build_sdist({str(dist)!r}))"],
                         cwd=src, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    sdist = dist / run.stdout.strip().splitlines()[-1]
    with tarfile.open(sdist) as tar:
        in_sdist = {n.split("/", 1)[1] for n in tar.getnames() if "/" in n}
    expected = _shippable(SOURCE)
    assert {f"sumo_networks/{rel}" for rel in expected} <= in_sdist
    assert not [n for n in in_sdist if n.endswith(".out.xml")]
    run = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", str(sdist), "-w", str(dist)],
                         cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    (wheel,) = dist.glob("ebussim-*.whl")
    # Where the wheel puts them is where ebussim.examples looks first.
    prefix = "ebussim/" + examples.INSTALLED.relative_to(Path(examples.__file__).resolve().parent).as_posix() + "/"
    with zipfile.ZipFile(wheel) as z:
        shipped = {n[len(prefix):]: hashlib.sha256(z.read(n)).hexdigest() for n in z.namelist() if n.startswith(prefix)}
        names = set(z.namelist())
    assert shipped == expected, (f"missing: {sorted(set(expected) - set(shipped))}; "
                                 f"not in the checkout: {sorted(set(shipped) - set(expected))}")
    assert "ebussim/examples.py" in names and "ebussim/data/vehicles.csv" in names
    assert not [n for n in names if n.endswith(".out.xml")]


def test_a_missing_case_study_fails_the_demo_instead_of_a_note(located, capsys):
    # It printed "not found" and exited 0, which a CI run of a broken install would take for success.
    from ebussim import cli

    with pytest.raises(InternalError, match="example scenarios are missing"):
        cli._demo_day(None)
    assert "180 of 180" not in capsys.readouterr().out
