"""Scenario files and run folders side by side: :func:`compare`.

``ebussim compare A B ...`` takes run folders (``run.json``) and scenario files (``.toml``). A
scenario file is run first (:func:`ebussim.spec.run`) into ``out/<its stem>/``, or that folder's
run is reused when it is complete and its ``run.toml`` is the same resolved scenario; then the
folders go to :func:`ebussim.report.compare.compare_runs` (inputs that differ, results side by
side, CSV, figures, HTML). Where this version has no ``compare_runs``, the comparison is the
inputs that differ (from each ``run.toml``) and the headline numbers of ``summary.json``.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ebussim.errors import ParameterError
from ebussim.spec.file import RunSpec

def _is_run(p: Path) -> bool:
    return p.is_dir() and (p / "run.json").is_file()


def resolve_runs(items, out, *, build_cache=None, progress: bool = True, notify=None) -> list:
    """Run folders for ``items`` (run folders, scenario files or RunSpecs), running the scenario
    files not yet run into ``out/<stem>/`` (see the module docs)."""
    from ebussim.runfolder import read_status
    from ebussim.spec.runner import read_run_toml, run

    items = list(items)
    if len(items) < 2:
        raise ParameterError(f"compare: {len(items)} run given; give at least two run folders or scenario files")
    folders, names = [], set()
    for k, item in enumerate(items):
        if isinstance(item, (str, Path)) and _is_run(Path(item)):
            folders.append(Path(item))
            continue
        if isinstance(item, (str, Path)) and Path(item).is_dir():
            raise ParameterError(f"compare: {item} is a folder without run.json; give run folders of `ebussim "
                                 "simulate`/`ebussim run`, or scenario files (.toml)")
        spec = item if isinstance(item, RunSpec) else RunSpec.from_toml(item)
        if spec.sweep:
            raise ParameterError(f"compare: {spec.source or 'scenario'} has a [sweep]; compare single runs (a sweep's "
                                 "table of all its runs is its runs.parquet)")
        if out is None:
            raise ParameterError("compare: scenario files are run first; give --out for their run folders")
        stem = Path(spec.source).stem if spec.source else f"run{k + 1}"
        if stem in ("figures", "comparison", "inputs"):  # names of the comparison's own outputs in out
            stem = f"run_{stem}"
        name = stem
        i = 2
        while name in names:
            name, i = f"{stem}_{i}", i + 1
        names.add(name)
        folder = Path(out) / name
        st = read_status(folder)
        if st is not None and st.get("status") == "complete":
            try:
                old = read_run_toml(folder)
            except ParameterError:
                old = None
            if old is not None and old.to_dict(sweep=False) == spec.to_dict(sweep=False):
                if notify:
                    notify(f"{spec.source or name}: run reused ({folder} holds the same resolved scenario)")
                folders.append(folder)
                continue
        r = run(spec, folder, overwrite=st is not None, progress=progress, build_cache=build_cache, notify=notify)
        folders.append(r.folder)
    return folders


def comparison(items, out=None, *, build_cache=None, progress: bool = True, notify=None):
    """The report layer's :class:`~ebussim.report.compare.Comparison` of ``items`` (run folders,
    scenario files or RunSpecs; scenario files are run first, see the module docs); ``out``:
    its CSV, figures and ``comparison.html`` there, the scenario files' runs in ``out/<stem>/``.
    Given only run folders it is ``compare_runs(folders, out)``, so ``ebussim compare`` can call
    it for run folders and scenario files alike."""
    from ebussim.report.compare import compare_runs

    folders = resolve_runs(items, out, build_cache=build_cache, progress=progress, notify=notify)
    return compare_runs(folders, out)


def compare(items, out=None, *, build_cache=None, progress: bool = True, notify=None) -> pd.DataFrame:
    """Runs side by side as one DataFrame, one column per run: first the inputs that differ
    (rows ``input: <key path>``, from each run's ``run.toml`` or ``run.json``), then the results
    (kWh/km split, min SOC, stranded, unmet, charging per site, delay, cost when optimised).
    ``items``: run folders, scenario files or RunSpecs (scenario files are run first into
    ``out/<stem>/``; see the module docs); ``out``: CSV, figures and comparison.html."""
    c = comparison(items, out, build_cache=build_cache, progress=progress, notify=notify)
    inputs = c.inputs.copy()
    inputs.index = [f"input: {k}" for k in inputs.index]
    return pd.concat([inputs.astype(object), c.results.astype(object)])


__all__ = ["compare", "comparison", "resolve_runs"]
