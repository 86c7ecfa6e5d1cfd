"""The one reader of a day's run folder (what ``ebussim simulate`` wrote): :func:`read_run`.

A run folder is complete when ``run_status.json`` says ``complete``; only then are its tables the
whole day. :func:`read_run` refuses anything else with a :class:`~ebussim.errors.ParameterError`
naming the folder, what it found and what to do (a scenario folder, a folder of ``optimise``, a
run that is still running, was stopped or failed, a run of an earlier release without
``run.json``, a missing table).

:class:`RunRecord` holds the output tables as written (ids as strings: a trip ``007`` stays
``007``), ``run.json`` as a dict, ``summary.json``, the scenario copy under ``inputs/`` (read
with :func:`ebussim.schedule.folder.read_scenario`, the one reader of scenario files) and the
per-step series on first use (:meth:`RunRecord.series`; large: Cairns' day is millions of rows).

The run's own tables share two names with the scenario's tables (``trips.csv``, ``blocks.csv``):
they are outputs of the run, not the scenario's, which this module only reads through
``read_scenario(inputs/scenario)``.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from ebussim.errors import ParameterError
from ebussim.runfolder import MARKER, RECORD, read_status

#: The run's output tables (name -> file in the run folder) and the columns read as strings.
RUN_TABLES = {
    "trips": "trips.csv",
    "blocks": "blocks.csv",
    "stop_events": "stop_events.csv",
    "charger_sessions": "charger_sessions.csv",
}
#: Tables read when present (empty otherwise, e.g. in a run of an earlier release): the charger table,
#: where buses reached the reserve, the depot night and its SOC samples (the report draws them).
OPTIONAL_TABLES = {
    "chargers": "chargers.csv",
    "stranded": "stranded.csv",
    "overnight": "overnight.csv",
    "overnight_soc": "overnight_soc.csv",
}
_ID_COLUMNS = ("trip_id", "bus", "block", "route_id", "vehicle", "bus_stop", "charger", "stranded_trip")
SUMMARY = "summary.json"


@dataclass(frozen=True)
class RunRecord:
    """A complete simulate run folder, read (see the module docs)."""

    folder: Path
    status: dict
    record: dict  # run.json
    summary: dict  # summary.json
    trips: pd.DataFrame
    blocks: pd.DataFrame
    stop_events: pd.DataFrame
    charger_sessions: pd.DataFrame
    chargers: pd.DataFrame = field(default_factory=pd.DataFrame)
    stranded: pd.DataFrame = field(default_factory=pd.DataFrame)
    overnight: pd.DataFrame = field(default_factory=pd.DataFrame)
    overnight_soc: pd.DataFrame = field(default_factory=pd.DataFrame)
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    @property
    def config(self) -> dict:
        """The resolved DayConfig as recorded (``run.json`` ``config``)."""
        return dict(self.record.get("config") or {})

    @property
    def vehicles(self) -> dict:
        """Catalogue id -> {"buses": n, "parameters": {...}} (``run.json`` ``vehicles``)."""
        return dict(self.record.get("vehicles") or {})

    @property
    def chargers_content(self) -> dict | None:
        """The chargers file's content as given to the run (None: depot only, the default)."""
        ch = self.record.get("chargers")
        return None if not ch else ch.get("content")

    def scenario(self):
        """The scenario copy the run ran on (``inputs/scenario``), through the scenario reader."""
        if "scenario" not in self._cache:
            from ebussim.schedule.folder import read_scenario

            rel = (self.record.get("scenario") or {}).get("sumocfg")
            if not rel:
                raise ParameterError(f"{self.folder}: {RECORD} names no scenario copy (scenario.sumocfg); "
                                     "run `ebussim simulate` again with this release")
            self._cache["scenario"] = read_scenario(self.folder / rel)
        return self._cache["scenario"]

    def series(self) -> pd.DataFrame:
        """The per-step series (:func:`ebussim.simulation.series.read_series`), read once."""
        if "series" not in self._cache:
            from ebussim.simulation.series import read_series

            self._cache["series"] = read_series(self.folder)
        return self._cache["series"]

    def charger_table(self) -> pd.DataFrame:
        """``chargers.csv``: per charger (the depot last) sessions, energy, occupancy, buses that waited,
        waiting hours and buses that left uncharged; read once (empty where the run has none)."""
        if "chargers" not in self._cache:
            p = self.folder / "chargers.csv"
            try:
                t = pd.read_csv(p, dtype={"charger": str}) if p.is_file() else pd.DataFrame()
            except (pd.errors.EmptyDataError, pd.errors.ParserError, OSError, ValueError):
                t = pd.DataFrame()
            self._cache["chargers"] = t
        return self._cache["chargers"]

    @property
    def dt_s(self) -> float:
        """The simulation step [s]: the smallest positive time step of any bus in the series."""
        if "dt_s" not in self._cache:
            s = self.series()
            d = s.sort_values(["bus", "time_s"]).groupby("bus", observed=True)["time_s"].diff()
            d = d[d > 0]
            self._cache["dt_s"] = float(d.min()) if len(d) else 1.0
        return self._cache["dt_s"]


def read_run(folder) -> RunRecord:
    """The complete simulate run in ``folder`` (see the module docs for what is refused)."""
    run = Path(folder)
    if not run.is_dir():
        raise ParameterError(f"{run}: no such run folder; give the --out folder of `ebussim simulate`")
    status = read_status(run)
    if status is None:
        raise ParameterError(f"{run}: holds no {MARKER}, so it is not a run folder of `ebussim simulate` "
                             "(give the --out folder of a simulate run, not a scenario folder)")
    if status.get("command") not in (None, "simulate"):
        raise ParameterError(f"{run}: is a run of `ebussim {status.get('command')}`, not of `ebussim simulate`; "
                             "give a simulate run folder")
    if status.get("status") == "running":
        raise ParameterError(f"{run}: the run's status is 'running', not 'complete': wait until it has finished "
                             "(a run killed without a chance to say so stays 'running': run it again)")
    if status.get("status") != "complete":
        msg = status.get("message") or ""
        raise ParameterError(f"{run}: the run's status is {status.get('status')!r}, not 'complete'"
                             f"{f' ({msg})' if msg else ''}; only a complete day can be used: run it again "
                             f"(`ebussim rerun {run}` or `ebussim simulate ... --out {run} --overwrite`)")
    rec_path = run / RECORD
    if not rec_path.is_file():
        raise ParameterError(f"{run}: holds no {RECORD} (a run of an earlier release); run `ebussim simulate` again")
    try:
        record = json.loads(rec_path.read_text(encoding="utf-8"))
        summary = json.loads((run / SUMMARY).read_text(encoding="utf-8")) if (run / SUMMARY).is_file() else {}
    except (OSError, ValueError) as e:
        raise ParameterError(f"{run}: {RECORD} or {SUMMARY} is unreadable ({e}); run `ebussim simulate` again") from None
    tables = {}
    for name, file in {**RUN_TABLES, **OPTIONAL_TABLES}.items():
        p = run / file
        if not p.is_file() and name in OPTIONAL_TABLES:
            continue
        if not p.is_file():
            raise ParameterError(f"{run}: the run has no {file}, so it is incomplete or of an earlier release; "
                                 "run `ebussim simulate` again with this release")
        try:
            head = pd.read_csv(p, nrows=0)
            t = pd.read_csv(p, dtype={c: str for c in _ID_COLUMNS if c in head.columns}, keep_default_na=True)
        except pd.errors.EmptyDataError:
            t = pd.DataFrame()
        except (OSError, ValueError, pd.errors.ParserError) as e:
            raise ParameterError(f"{p}: not a readable CSV table ({str(e).splitlines()[0]}); "
                                 "run `ebussim simulate` again") from None
        tables[name] = t
    return RunRecord(run, status, record, summary, **tables)
