"""Scenario files and run folders side by side: :func:`compare`.

``ebussim compare A B ...`` takes run folders (``run.json``) and scenario files (``.toml``). A
scenario file is run first (:func:`ebussim.spec.run`) into ``out/<its stem>/``, or that folder's
run is reused when it is complete and its ``run.toml`` is the same resolved scenario; then the
folders go to :func:`ebussim.report.compare.compare_runs` (inputs that differ, results side by
side, CSV, figures, HTML). Where this version has no ``compare_runs``, the comparison is the
inputs that differ (from each ``run.toml``) and the headline numbers of ``summary.json``.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from ebussim.errors import ParameterError
from ebussim.spec.file import RunSpec

#: summary.json values shown side by side where the report layer's comparison is missing.
HEADLINE = ("revenue_kwh_per_km", "revenue_traction_kwh", "revenue_auxiliary_kwh", "revenue_regen_kwh", "soc_min",
            "stranded", "day_unmet_kwh", "opportunity_kwh", "overnight_kwh", "mean_delay_s")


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


def compare(items, out=None, *, build_cache=None, progress: bool = True, notify=None):
    """Compare runs (run folders, scenario files or RunSpecs; see the module docs).

    Returns the report layer's comparison results (a DataFrame, one column per run) where this
    version has :func:`ebussim.report.compare.compare_runs`, else the fallback table (the inputs
    that differ, then the headline results), also written to ``out/comparison.csv``.
    """
    folders = resolve_runs(items, out, build_cache=build_cache, progress=progress, notify=notify)
    try:
        from ebussim.report.compare import compare_runs
    except ImportError:
        compare_runs = None
    if compare_runs is not None:
        c = compare_runs(folders, out)
        return c.results if hasattr(c, "results") else c
    table = fallback_table(folders)
    if out is not None:
        Path(out).mkdir(parents=True, exist_ok=True)
        table.to_csv(Path(out) / "comparison.csv")
    return table


def flat_inputs(folder) -> dict:
    """A run's resolved inputs as ``key path -> value`` (from run.toml, else run.json's config)."""
    from ebussim.spec.runner import read_run_toml

    spec = read_run_toml(folder)
    if spec is not None:
        d = spec.to_dict(sweep=False)
    else:
        d = {"config": json.loads((Path(folder) / "run.json").read_text()).get("config", {})}
    flat = {}

    def walk(prefix, v):
        if isinstance(v, dict):
            for k, x in v.items():
                walk(f"{prefix}.{k}" if prefix else str(k), x)
        else:
            flat[prefix] = json.dumps(v, sort_keys=True) if isinstance(v, (list, tuple)) else v
    walk("", d)
    return flat


def fallback_table(folders) -> pd.DataFrame:
    """Inputs that differ (``input: <key path>`` rows), then the headline results, one column per run."""
    names = [Path(f).name for f in folders]
    inputs = [flat_inputs(f) for f in folders]
    keys = list(dict.fromkeys(k for d in inputs for k in d))
    rows = {}
    for k in keys:
        vals = [d.get(k) for d in inputs]
        if len({json.dumps(v, sort_keys=True, default=str) for v in vals}) > 1:
            rows[f"input: {k}"] = vals
    for k in HEADLINE:
        vals = [json.loads((Path(f) / "summary.json").read_text()).get(k) for f in folders]
        rows[k] = vals
    return pd.DataFrame.from_dict(rows, orient="index", columns=names)


__all__ = ["compare", "resolve_runs", "flat_inputs", "fallback_table"]
