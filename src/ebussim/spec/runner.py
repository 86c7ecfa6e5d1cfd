"""A scenario file run end to end: :func:`run` -> :class:`RunResult`.

One run (no ``[sweep]``): the network is built (or a build reused, :mod:`ebussim.spec.build_cache`)
or the scenario folder taken as it is; the day is simulated into ``out``
(:func:`ebussim.day.simulate_day`: its tables, series and ``run.json``); the SOC figures are
drawn; ``run.toml`` (the resolved scenario, every default) is written beside ``run.json``;
``[optimise]`` hands the run to the day-based optimiser's closed loop (into ``out/optimise/``);
and the HTML report (``report.html``) is written.

A sweep: every combination of the grid is a :class:`~ebussim.day.batch.Job` for
:func:`ebussim.day.batch.run_many` (a process pool or a Dask cluster; a killed sweep rerun
simulates exactly the runs not complete), each run folder ``out/<name>/`` gets its ``run.toml`` and ``report.html``,
``out/sweep.toml`` is the resolved sweep, ``out/runs.parquet`` and ``runs.csv`` the table, and
``out/batch_<key>.png`` its figures.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from ebussim.errors import ParameterError
from ebussim.spec.file import RunSpec

RUN_TOML = "run.toml"
SWEEP_TOML = "sweep.toml"


@dataclass
class RunResult:
    """What :func:`run` gave.

    summary : one row per run (a single run's ``summary.json``; a sweep's table of
        :func:`~ebussim.day.batch.run_many`: the values that vary, the headline numbers, status).
    trips, blocks, chargers : the runs' tables (a sweep's with a ``run`` column naming the run).
    builds : the scenario builds used (:class:`~ebussim.spec.build_cache.BuildInfo`; empty when
        the network is a scenario folder). report : the HTML report (None when not asked for; a sweep's are in its run folders).
    """

    folder: Path
    spec: RunSpec
    summary: pd.DataFrame
    trips: pd.DataFrame
    blocks: pd.DataFrame
    chargers: pd.DataFrame
    builds: list = field(default_factory=list)
    figures: list = field(default_factory=list)
    report: Path | None = None
    notes: list = field(default_factory=list)
    batch: object = None  # the sweep's BatchResult
    optimised: object = None
    day: object = None  # a single run's DayResult (ebussim.day.run)

    @property
    def sweep(self) -> bool:
        return self.batch is not None

    @property
    def runs(self) -> list:
        """The run folders (one, or one per sweep run)."""
        if self.batch is None:
            return [self.folder]
        return [self.folder / n for n in self.summary["name"]]


def _spec(spec) -> RunSpec:
    if isinstance(spec, RunSpec):
        return spec
    if isinstance(spec, (str, Path)):
        return RunSpec.from_toml(spec)
    raise ParameterError(f"spec: give a RunSpec or the path of a scenario file (.toml), not {type(spec).__name__}")


def scenario_folder(spec: RunSpec, *, build_cache=None, builds: dict | None = None, notify=None):
    """The scenario folder a (single) run uses, and its BuildInfo (None for a given folder)."""
    from ebussim.spec.build_cache import build_key, cached_build

    if spec.network.scenario is not None:
        from ebussim.schedule.folder import read_scenario

        scen = read_scenario(spec.network.scenario)
        if "trips" not in scen.absent_tables:
            return Path(spec.network.scenario), None
        # a SUMO scenario ebussim did not build: imported once (cached like a build), then run as a scenario folder
        from ebussim.schedule.foreign import cached_import

        info = cached_import(scen.sumocfg, spec.network.import_config(), root=build_cache)
        if notify is not None:
            notify(f"{spec.source or 'scenario'}: {info.describe()}")
        return info.folder, None
    key = build_key(spec.network.feed, spec.network.build)
    if builds is not None and key in builds:
        return builds[key].folder, builds[key]
    info = cached_build(spec.network.feed, spec.network.build, root=build_cache)
    if notify is not None:
        notify(f"{spec.source or 'scenario'}: {info.describe()}")
    if builds is not None:
        builds[key] = info
    return info.folder, info


def run(spec, out, *, overwrite: bool = False, workers: int | None = None, scheduler=None, progress: bool = True,
        build_cache=None, figures: bool = True, report: bool = True, notify=None) -> RunResult:
    """Run a scenario file (a path or a :class:`RunSpec`) into ``out`` (see the module docs).

    overwrite : a single run's ``out`` may hold an earlier run (cleared first). A sweep's ``out``
        holds its runs: an unchanged run is reused, a changed or unfinished one run again.
    workers, scheduler : a sweep's process pool size, or a Dask scheduler address / Client, or
        ``"local:N"`` for a LocalCluster of N workers started for the sweep
        (:func:`~ebussim.day.batch.run_many`; a lost worker's run is run again there).
    build_cache : where GTFS builds are kept (default :func:`~ebussim.spec.build_cache.cache_root`).
    notify : called with a line of text for what the caller should hear at once (a build made or
        reused, with its hash and build time); the command line prints it.
    """
    spec = _spec(spec)
    if spec.sweep:
        return _run_sweep(spec, Path(out), workers=workers, scheduler=scheduler, progress=progress,
                          build_cache=build_cache, figures=figures, report=report, notify=notify)
    return _run_one(spec, Path(out), overwrite=overwrite, progress=progress, build_cache=build_cache,
                    figures=figures, report=report, notify=notify)


def _run_one(spec, out, *, overwrite, progress, build_cache, figures, report, notify) -> RunResult:
    from ebussim.day import simulate_day
    from ebussim.schedule.folder import read_scenario

    _check_out(out, overwrite)
    folder, info = scenario_folder(spec, build_cache=build_cache, notify=notify)
    config = spec.day_config(stops=read_scenario(folder).stops if spec.chargers.charger else None)
    r = simulate_day(folder, out, config, overwrite=overwrite, progress=progress)
    write_run_toml(spec, out, info)
    notes = []
    figs = []
    if figures:
        from ebussim.report.day_figure import write_day_figures

        figs = write_day_figures(r, reserve_soc=r.summary["reserve_soc"])
    optimised = None
    if spec.optimise is not None:
        optimised, note = _optimise(spec, out, progress)
        notes.append(note)
    page = None
    if report:
        page, note = _report(out)
        if note:
            notes.append(note)
    summary = pd.DataFrame([{"name": out.name, **{k: v for k, v in r.summary.items() if not isinstance(v, (dict, list))}}])
    return RunResult(out, spec, summary, r.trips, r.blocks, r.chargers, [info] if info else [], figs, page, notes,
                     None, optimised, r)


def _check_out(out: Path, overwrite: bool) -> None:
    """Refuse an output that cannot become the run folder before anything is built or simulated."""
    from ebussim.runfolder import is_scenario_folder, read_status

    if out.exists() and not out.is_dir():
        raise ParameterError(f"--out {out}: is a file, not a folder; give a new or empty folder")
    if is_scenario_folder(out):
        raise ParameterError(f"--out {out}: is a scenario folder; give another --out")
    if out.is_dir() and any(out.iterdir()):
        st = read_status(out)
        if st is None:
            hint = (" (it looks like a sweep's folder: a scenario file with [sweep] runs into it again)"
                    if (out / SWEEP_TOML).exists() else "")
            raise ParameterError(f"--out {out}: is not empty and holds no ebussim run{hint}; give a new or empty --out")
        if not overwrite:
            raise ParameterError(f"--out {out}: holds another run ({st.get('command', '?')}, status "
                                 f"{st.get('status', '?')}); pass --overwrite to replace it, or give another --out")


def write_run_toml(spec: RunSpec, out: Path, info=None, *, name: str = RUN_TOML, sweep: bool = False) -> Path:
    """``out/run.toml``: the resolved scenario (reading it gives the same RunSpec)."""
    head = ("The resolved scenario of this run: every default written out, paths absolute"
            + (f" (from {spec.source})" if spec.source else "") + ".")
    if info is not None:
        head += f"\nNetwork built from the feed into {info.folder} (build hash {info.key[:16]})."
    head += f"\nRun it again with `ebussim run {name} --out DIR`."
    path = out / name
    tmp = out / (name + ".part")
    tmp.write_text(spec.to_toml(sweep=sweep, header=head), encoding="utf-8")
    tmp.replace(path)
    return path


def _optimise(spec: RunSpec, out: Path, progress: bool):
    """``[optimise]``: the day-based optimiser's closed loop on this run, into ``out/optimise/``
    (where the report finds it)."""
    from ebussim.optimise.closed_loop import optimise_day
    from ebussim.spec.file import settings_class

    cls = settings_class()

    settings = cls(**dict(spec.optimise), progress=progress)
    result = optimise_day([out], settings, out / "optimise")
    summary = result.summary if isinstance(getattr(result, "summary", None), dict) else {}
    return result, f"optimised into {out / 'optimise'}/: {_answer_text(summary.get('answer'))}"


def _answer_text(a) -> str:
    """The optimiser's answer in one line (its summary's ``answer``: the plan that passed in traffic)."""
    if not a:
        return "no layout passed in traffic (see failing.csv there)"
    if not isinstance(a, dict):
        return str(a)
    n = a.get("n_stations")
    where = f"{n} station(s) {a.get('stations')}" if n else "no stop charger"
    parts = [where]
    if a.get("battery_kwh") is not None:
        parts.append(f"battery {a['battery_kwh']} kWh")
    for k, unit in (("investment_eur", "EUR investment"), ("cost_eur_per_year", "EUR/year")):
        if a.get(k) is not None:
            parts.append(f"{a[k]:,.0f} {unit}")
    if a.get("buses_below_reserve") is not None:
        parts.append(f"{a['buses_below_reserve']} buses below the reserve in simulation")
    return ", ".join(parts)


def _report(out: Path):
    from ebussim.report.html import write_run_report

    return write_run_report(out), None


def _run_sweep(spec, out, *, workers, scheduler, progress, build_cache, figures, report, notify) -> RunResult:
    from ebussim.day.batch import Job, run_many
    from ebussim.schedule.folder import read_scenario

    runs = spec.runs()
    builds: dict = {}
    jobs, by_name = [], {}
    for name, one in runs:
        folder, _ = scenario_folder(one, build_cache=build_cache, builds=builds, notify=notify)
        stops = read_scenario(folder).stops if one.chargers.charger else None
        jobs.append(Job(name, str(folder), one.day_config(stops=stops)))
        by_name[name] = one
    batch = run_many(jobs, out, workers=workers, scheduler=scheduler, progress=progress)
    write_run_toml(spec, out, name=SWEEP_TOML, sweep=True)
    frames = {"trips": [], "blocks": [], "chargers": []}
    for name in batch.table.loc[batch.table["status"] == "complete", "name"]:
        write_run_toml(by_name[name], out / name)
        if report and not (out / name / "report.html").is_file():  # a reused run keeps the report it has
            _report(out / name)
        for k in frames:
            f = out / name / f"{k}.csv"
            if f.is_file():
                t = pd.read_csv(f, dtype={"trip_id": str, "bus": str})
                t.insert(0, "run", name)
                frames[k].append(t)
    figs = []
    if figures:
        from ebussim.report.batch_figures import write_batch_figures

        figs = write_batch_figures(batch.table, out)
    tables = {k: pd.concat(v, ignore_index=True) if v else pd.DataFrame() for k, v in frames.items()}
    return RunResult(out, spec, batch.table, tables["trips"], tables["blocks"], tables["chargers"], list(builds.values()),
                     figs, None, [], batch)


def read_run_toml(folder) -> RunSpec | None:
    """The RunSpec a run folder of :func:`run` was made with (its ``run.toml``), or None."""
    p = Path(folder) / RUN_TOML
    return RunSpec.from_toml(p) if p.is_file() else None


def summary_of(folder) -> dict:
    return json.loads((Path(folder) / "summary.json").read_text())


__all__ = ["run", "RunResult", "scenario_folder", "write_run_toml", "read_run_toml", "RUN_TOML", "SWEEP_TOML"]
