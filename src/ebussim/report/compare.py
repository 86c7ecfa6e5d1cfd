"""Runs side by side: what differs in their inputs and what they gave (``ebussim compare``).

:func:`compare_runs` reads complete run folders (:func:`ebussim.day.folder.read_run`; a folder that
holds one simulate run folder, e.g. of ``ebussim run``, is read through it) into a :class:`Comparison`:

``inputs``
    One row per input key path (``config.ambient_c``, ``chargers.0.power_kw``, ...) whose value differs
    between the runs, one column per run. The inputs are the run's resolved scenario file
    (``run.toml``) when it has one, else what its ``run.json`` says it was given: the DayConfig, the
    scenario's source and the SHA-256 of its copied files, the chargers file's content (the SHA-256 of
    its canonical JSON, and each charger's fields), the vehicles and their bus counts, the vehicle
    files' hashes and the software versions. A key a run lacks shows as empty. ``all_inputs`` holds
    every key.
``resolved``
    The values those inputs resolved to where they differ: each vehicle's parameters as used (after
    ``battery_kwh``) and its load; one input can move several of them (a battery size moves the
    capacity and the mass), so they are kept apart from ``inputs``.
``results``
    One row per result (units in the names), one column per run: kWh/km needed and its split into
    traction, auxiliaries and regeneration (complete revenue trips, at the battery terminals: needed =
    traction + auxiliaries - regeneration), min SOC, stranded buses, unmet energy, charger sessions and
    waiting, energy from the grid and peak grid kW per charging site (the depot included:
    :mod:`ebussim.report.charging_sites`), mean delay, and the optimiser's costs when the run folder
    holds an ``optimise`` result (its ``summary.json``; ``cost.*`` rows, absent otherwise).

With ``out``, :func:`compare_runs` writes ``comparison.csv`` (results), ``inputs.csv`` (the differing
inputs), ``resolved.csv`` (the differing resolved values), ``figures/compare_*.png`` and ``comparison.html`` (:func:`ebussim.report.html.write_comparison_report`).
"""

from __future__ import annotations

import hashlib
import json
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.day.folder import RunRecord, read_run
from ebussim.errors import ParameterError
from ebussim.progress import Progress
from ebussim.runfolder import read_status

RUN_TOML = "run.toml"
OPTIMISE_SUMMARY = "summary.json"
#: run.json keys that are not inputs of the day (when it ran, the file's own layout and paths).
_NOT_INPUTS = {"format", "created_utc", "status_file", "command", "inputs"}


@dataclass(frozen=True)
class Comparison:
    """Runs side by side (see the module docs); ``names`` label the columns, ``folders`` the run folders read."""

    names: tuple
    folders: tuple
    inputs: pd.DataFrame
    results: pd.DataFrame
    all_inputs: pd.DataFrame
    resolved: pd.DataFrame = field(default_factory=pd.DataFrame)
    fleet_soc: pd.DataFrame = field(default_factory=pd.DataFrame)  # run, time_s, soc_min (fleet's lowest per 5 min)
    sites: dict = field(default_factory=dict)  # run name -> ChargingSites
    out: Path | None = None


def day_folder(path) -> Path:
    """The simulate run folder ``path`` is, or the one simulate run folder directly inside it."""
    p = Path(path)
    status = read_status(p) if p.is_dir() else None
    if status is not None and status.get("command") in (None, "simulate"):
        return p
    if p.is_dir():
        inner = [d for d in sorted(p.iterdir()) if d.is_dir() and (s := read_status(d)) is not None
                 and s.get("command") in (None, "simulate")]
        if len(inner) == 1:
            return inner[0]
    return p  # read_run says what is wrong with it


def flatten(value, prefix: str = "") -> dict:
    """Nested dicts as ``{"a.b.c": leaf}``; lists of plain values as one JSON text, lists of dicts by index.

    >>> flatten({"a": {"b": 1, "c": [1, 2]}, "d": [{"e": None}]})
    {'a.b': 1, 'a.c': '[1, 2]', 'd.0.e': None}
    """
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            out.update(flatten(v, f"{prefix}.{k}" if prefix else str(k)))
        return out
    if isinstance(value, (list, tuple)) and any(isinstance(v, dict) for v in value):
        out = {}
        for i, v in enumerate(value):
            out.update(flatten(v, f"{prefix}.{i}"))
        return out
    if isinstance(value, (list, tuple)):
        return {prefix: json.dumps(list(value))}
    return {prefix: value}


def _sha256_json(obj) -> str:
    return hashlib.sha256(json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def run_inputs(run: RunRecord, toml_path: Path | None = None) -> dict:
    """A run's inputs as flat key paths (see the module docs): ``run.toml`` if given, else ``run.json``."""
    if toml_path is not None and toml_path.is_file():
        try:
            import tomllib
        except ModuleNotFoundError:  # Python 3.10
            import tomli as tomllib
        try:
            return flatten(tomllib.loads(toml_path.read_text(encoding="utf-8")))
        except (OSError, ValueError) as e:
            raise ParameterError(f"{toml_path}: not a readable scenario file ({e}); run it again") from None
    rec = run.record
    out = {}
    scen = rec.get("scenario") or {}
    out["scenario.source"] = scen.get("source")
    hashes = {k: v for k, v in (rec.get("inputs") or {}).items() if k.startswith(str(scen.get("copy", "inputs/scenario")))}
    out["scenario.sha256"] = _sha256_json(hashes) if hashes else None
    out.update(flatten(run.config, "config"))
    ch = rec.get("chargers") or {}
    content = ch.get("content") if ch else None
    out["chargers.sha256"] = _sha256_json(content) if content else None
    if content:
        out.update(flatten(content.get("chargers", content) if isinstance(content, dict) else content, "chargers"))
    # the vehicles as the scenario's vTypes or --vehicle chose them (their values as used: run_resolved)
    out.update({f"vehicles.{vid}.buses": v.get("buses") for vid, v in run.vehicles.items()})
    out.update(flatten({k: v for k, v in rec.items()
                        if k not in _NOT_INPUTS | {"scenario", "config", "chargers", "vehicles"}}))
    return out


def run_resolved(run: RunRecord) -> dict:
    """The values a run's inputs resolved to (``run.json``'s vehicles as used: parameters after
    ``battery_kwh``, the load), as flat key paths: they follow from the inputs, so a change of one input
    can move several of them."""
    return flatten({vid: {k: v for k, v in d.items() if k != "buses"} for vid, d in run.vehicles.items()}, "vehicles")


def optimise_folder(folder) -> Path | None:
    """The optimiser result a run folder holds: its ``optimise/`` subfolder, or a subfolder that is a run
    of ``ebussim optimise``, with a ``summary.json``; None when it holds none."""
    folder = Path(folder)
    for d in [folder / "optimise"] + [d for d in sorted(folder.iterdir()) if d.is_dir() and d.name != "optimise"]:
        if not (d / OPTIMISE_SUMMARY).is_file():
            continue
        st = read_status(d)
        if d.name == "optimise" or (st is not None and st.get("command") == "optimise"):
            return d
    return None


def optimise_summary(folder) -> dict | None:
    """The ``summary.json`` of :func:`optimise_folder` (None: no result, or an unreadable one, with a warning)."""
    d = optimise_folder(folder)
    if d is None:
        return None
    try:
        return json.loads((d / OPTIMISE_SUMMARY).read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        warnings.warn(f"{d / OPTIMISE_SUMMARY}: unreadable ({e}); the run's cost is left out")
        return None


def is_number(v) -> bool:
    """A plain number (not a bool): what a results table can hold."""
    return isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool)


def run_results(run: RunRecord, sites) -> dict:
    """One run's results as {name: value} (see the module docs); ``sites`` its ChargingSites."""
    s = run.summary
    t = run.trips
    done = t[t["complete"].astype(bool)] if "complete" in t else t
    km = float(done["distance_km"].sum()) if len(done) else 0.0

    def per_km(col):
        return float(done[col].sum()) / km if km > 0 and col in done else math.nan

    st = sites.table
    stop = st[st["kind"] == "stop"]
    out = {
        "revenue_kwh_per_km": s.get("revenue_kwh_per_km", per_km("needed_kwh")),
        "traction_kwh_per_km": per_km("traction_kwh"),
        "auxiliary_kwh_per_km": per_km("auxiliary_kwh"),
        "regen_kwh_per_km": per_km("regen_kwh"),
        "delivered_kwh_per_km": s.get("revenue_delivered_kwh_per_km", per_km("delivered_kwh")),
        "revenue_km": km,
        "trips_complete": int(len(done)), "trips": int(len(t)),
        "soc_min": s.get("soc_min", math.nan),
        "stranded_buses": s.get("stranded", math.nan),
        "unmet_kwh": s.get("day_unmet_kwh", math.nan),
        "buses_with_unmet": s.get("buses_with_unmet", math.nan),
        "stop_charger_sessions": int(stop["sessions"].sum()),
        "stop_charger_waits": int(stop["buses_waited"].sum()),
        "stop_charger_wait_h": float(stop["wait_h"].sum()),
        "opportunity_kwh": s.get("opportunity_kwh", math.nan),
        "overnight_kwh": s.get("overnight_kwh", math.nan),
        "mean_delay_s": s.get("mean_delay_s", math.nan),
    }
    for r in st.itertuples(index=False):
        for k in ("sessions", "buses_waited", "wait_h", "energy_grid_kwh", "peak_grid_kw"):
            out[f"site.{r.site}.{k}"] = getattr(r, k)
    cost = optimise_summary(run.folder)
    if cost:
        for k, v in cost.items():
            if is_number(v) and ("eur" in k or k in ("feasible", "variants")):
                out[f"cost.{k}"] = v
    return out


def run_names(folders) -> list[str]:
    """Column names: each folder's name, its parents' names added until they are unique."""
    paths = [Path(f).resolve() for f in folders]
    distinct = list(dict.fromkeys(paths))
    depth = 1
    while len({"/".join(p.parts[-depth:]) for p in distinct}) < len(distinct) and depth < max(len(p.parts) for p in paths):
        depth += 1
    names = ["/".join(p.parts[-depth:]) for p in paths]
    seen = {}
    out = []
    for n in names:  # the same folder given twice
        seen[n] = seen.get(n, 0) + 1
        out.append(n if seen[n] == 1 else f"{n} ({seen[n]})")
    return out


def _value_key(v) -> str:
    """A value as text to compare: numbers by value (20 == 20.0), missing (None, NaN) alike."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "null"
    if is_number(v):
        return repr(float(v))
    return json.dumps(v, sort_keys=True, default=str)


def _differing(table: pd.DataFrame) -> pd.DataFrame:
    """The rows whose values are not all the same."""
    keep = [len({_value_key(v) for v in row}) > 1 for row in table.itertuples(index=False)]
    return table[keep]


def _table(per_run: dict, names, index_name: str) -> pd.DataFrame:
    keys = list(dict.fromkeys(k for d in per_run.values() for k in d))
    return pd.DataFrame({n: [per_run[n].get(k) for k in keys] for n in names}, index=pd.Index(keys, name=index_name),
                        dtype=object)


def _read_one(name, given: Path, inputs, resolved, results, env, sites) -> None:
    """One run's inputs, resolved values, charging sites, results and fleet SOC envelope, into the dicts."""
    from ebussim.report.charging_sites import charging_sites
    from ebussim.report.run_figures import soc_grid
    from ebussim.simulation.series import series_chunks

    day = day_folder(given)
    run = read_run(day)
    toml = next((p for p in (given / RUN_TOML, day / RUN_TOML) if p.is_file()), None)
    inputs[name] = run_inputs(run, toml)
    resolved[name] = run_resolved(run)
    cs = sites[name] = charging_sites(run)
    results[name] = run_results(run, cs)
    series = pd.concat([pd.read_parquet(f, columns=["time_s", "bus", "soc"]) for f in series_chunks(day)],
                       ignore_index=True)
    _, t0, grid = soc_grid(series)
    env.append(pd.DataFrame({"run": name, "time_s": t0, "soc_min": np.nanmin(grid, axis=0)}))


def compare_runs(folders, out=None) -> Comparison:
    """Read the run folders and put them side by side (see the module docs); with ``out`` write the
    CSV tables, figures and ``comparison.html`` there."""
    folders = [Path(f) for f in folders]
    if len(folders) < 2:
        raise ParameterError(f"compare: give at least two run folders to compare (got {len(folders)})")
    if out is not None:
        out = Path(out)
        if out.exists() and not out.is_dir():
            raise ParameterError(f"{out}: is a file; give a folder for the comparison (--out DIR)")
        if any(out.resolve() == f.resolve() for f in folders):
            raise ParameterError(f"{out}: is one of the run folders compared; give another folder for the comparison "
                                 "(--out DIR), so that the run folder keeps only its run")
    names = run_names(folders)
    inputs, resolved, results, env, sites = {}, {}, {}, [], {}
    with Progress("comparing", total=len(folders), unit="runs") as bar:
        for k, (name, given) in enumerate(zip(names, folders)):
            bar.update(k, note=name)
            _read_one(name, given, inputs, resolved, results, env, sites)
        bar.update(len(folders))
    all_inputs = _table(inputs, names, "input")
    rkeys = list(dict.fromkeys(k for d in results.values() for k in d))
    res = pd.DataFrame({n: [results[n].get(k, np.nan) for k in rkeys] for n in names}, index=pd.Index(rkeys, name="result"))
    cmp = Comparison(tuple(names), tuple(folders), _differing(all_inputs), res, all_inputs,
                     _differing(_table(resolved, names, "resolved")), pd.concat(env, ignore_index=True), sites, out)
    if out is not None:
        write_comparison(cmp, out)
    return cmp


def write_comparison(cmp: Comparison, out) -> list[Path]:
    """``comparison.csv``, ``inputs.csv``, the figures and ``comparison.html`` into ``out``."""
    from ebussim.report.html import write_comparison_report

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    cmp.results.to_csv(out / "comparison.csv")
    cmp.inputs.to_csv(out / "inputs.csv")
    cmp.resolved.to_csv(out / "resolved.csv")
    html = write_comparison_report(cmp, out, figures_dir=out / "figures")
    return [out / "comparison.csv", out / "inputs.csv", out / "resolved.csv", html]
