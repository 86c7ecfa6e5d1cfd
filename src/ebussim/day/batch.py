"""The one runner of many simulated days: :func:`run_many`.

A :class:`Job` is a name, a scenario folder and a :class:`~ebussim.day.config.DayConfig`; each job
runs :func:`ebussim.day.simulate_day` into its own run folder ``out_root/<name>``, and the batch
collects one row per job (the config fields that vary between the jobs, the ``summary.json``
headline numbers, the status, whether the run was reused, its wall time) into
``out_root/runs.parquet`` and ``runs.csv``. Sweeps, the optimiser's verification in traffic and
traffic-seed studies run their days through it.

Seeded and resumable. A job's result depends only on its scenario and config (the seeds are in
the config), so the same jobs give the same table on one process, a pool or a cluster. A job
whose folder already holds a ``complete`` run of the same scenario folder, the same
``DayConfig.to_dict()`` and the same chargers content is not simulated again (``reused`` in the
table and in the progress); a folder with a ``stopped``, ``failed`` or ``running`` (killed) run,
or another config, is run again with ``overwrite``. A killed batch therefore resumes by calling
``run_many`` with the same jobs.

Where the days run, and why so (each day starts its own libsumo child process, a
``multiprocessing`` spawn in :mod:`ebussim.simulation.session`; a daemonic process may not
have children):

* ``workers=1``: one after the other in this process.
* a local pool (default, ``workers`` processes, default the CPU count):
  ``concurrent.futures.ProcessPoolExecutor`` with a spawn context. Its workers are not daemonic
  (since Python 3.9; checked by ``tests/test_batch.py``), so ``simulate_day`` runs in the worker
  as it does in a script, its own child included.
* Dask (``scheduler``: an address or a ``distributed.Client``): Dask's workers are daemonic by
  default, and a cluster given by address may be configured either way. Each job's task therefore
  runs the day in a fresh Python process started with :mod:`subprocess` (not multiprocessing,
  so the daemon rule does not apply), which then starts the libsumo child as usual. Chosen over
  the two alternatives: ``distributed.worker.daemon: False`` only helps on clusters we start
  ourselves, and running libsumo in the worker's own process would make a worker's second job a
  second libsumo start in one process, which libsumo does not support (it silently replaces the
  first; :func:`~ebussim.simulation.session.start_libsumo` refuses it). The cost is one
  interpreter start with its imports per job: eight one-bus days of ``israel_2126_shapes`` took
  19 s on two Dask workers against 11 s on a two-process pool (about 2 s more per job, on two
  shared cores), small next to a city's day in traffic.

Stopping: SIGINT or SIGTERM during :func:`run_many` (under
:func:`ebussim.runfolder.stop_signals`) cancels the jobs not yet started, asks the running ones
to stop (SIGTERM to each pool worker, or a Dask ``Event`` the tasks watch, which SIGTERM their
job process), so each running day flushes and marks its folder ``stopped``; finished runs stay
``complete``. Then :class:`~ebussim.errors.RunStopped` says how many jobs are done, and the same
call resumes.

A job that fails (bad input, or a bug: the folder's ``error.log``) is a ``failed`` row with its
message; the other jobs go on, and a warning names the failed ones.
"""

from __future__ import annotations

import json
import math
import os
import pickle
import re
import subprocess
import sys
import tempfile
import time
import uuid
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from ebussim.day.config import DayConfig, charger_record
from ebussim.day.folder import read_run
from ebussim.errors import EbussimError, InternalError, ParameterError, RunStopped

#: The batch's table, beside the run folders.
TABLE = "runs.parquet"
#: summary.json values copied into the table (kWh/km needed by the complete revenue trips, lowest
#: SOC, buses at the reserve, energy the batteries could not give, charged energy, delay).
HEADLINE = ("revenue_kwh_per_km", "soc_min", "stranded", "day_unmet_kwh", "buses_with_unmet", "opportunity_kwh",
            "overnight_kwh", "mean_delay_s", "trips", "trips_complete", "teleports")
#: Columns that measure time, not the result (left out when two tables are compared).
TIME_COLUMNS = ("wall_s", "start_utc", "end_utc")
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._=+-]*$")


@dataclass(frozen=True)
class Job:
    """One day to run: ``name`` (its run folder under the batch's ``out_root``: letters, digits,
    ``. _ = + -``), the ``scenario`` folder (or its sumocfg) and the ``config``."""

    name: str
    scenario: str
    config: DayConfig = field(default_factory=DayConfig)

    def __post_init__(self):
        if not (isinstance(self.name, str) and _NAME.match(self.name)):
            raise ParameterError(f"job name {self.name!r}: give a folder name of letters, digits and . _ = + - "
                                 "(not starting with . or -), e.g. 'ambient_-10'")
        if not isinstance(self.scenario, (str, os.PathLike)):
            raise ParameterError(f"job {self.name}: scenario {self.scenario!r}: give a scenario folder (path)")
        object.__setattr__(self, "scenario", str(Path(self.scenario)))
        if not isinstance(self.config, DayConfig):
            raise ParameterError(f"job {self.name}: config: give a DayConfig, not {type(self.config).__name__}")


@dataclass
class BatchResult:
    """What :func:`run_many` did: the table (one row per job, in the jobs' order), the names of
    the jobs simulated now, reused from earlier runs and failed, and the batch's wall time."""

    out_root: Path
    table: pd.DataFrame
    simulated: list
    reused: list
    failed: list
    wall_s: float


# --- reuse ------------------------------------------------------------------------------------


def _json(v):
    """``v`` as JSON would give it back (tuples as lists, keys as strings)."""
    from ebussim.runfolder import plain

    return json.loads(json.dumps(plain(v)))


def _chargers_content(chargers):
    """What a run record keeps as the chargers' content (``record.copy_inputs``), or a marker
    that never equals a record when a chargers file cannot be read."""
    if chargers is None:
        return None
    if isinstance(chargers, tuple):
        return _json({"chargers": [charger_record(c) for c in chargers]})
    try:
        return json.loads(Path(chargers).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {"unreadable": str(chargers)}


def _scenario_folder(scenario) -> str:
    p = Path(scenario).resolve()
    return str(p.parent if p.is_file() else p)


def reusable(job: Job, folder) -> bool:
    """True if ``folder`` holds a ``complete`` run of ``job``: its ``run.json`` names the same
    scenario folder, the same config (``DayConfig.to_dict()``, chargers compared by content) and
    its ``summary.json`` is there."""
    from ebussim.day.record import CHARGERS_COPY

    try:
        run = read_run(folder)  # the one reader of a run folder: refuses anything but a complete simulate run
    except EbussimError:
        return False
    rec = run.record
    want = _json(job.config.to_dict())
    if job.config.chargers is not None:
        want["chargers"] = CHARGERS_COPY
    got_chargers = run.chargers_content
    source = (rec.get("scenario") or {}).get("source")
    return (rec.get("config") == want and got_chargers == _chargers_content(job.config.chargers)
            and source is not None and _scenario_folder(source) == _scenario_folder(job.scenario))


# --- one job ------------------------------------------------------------------------------------


def _run_job(job: Job, out: str) -> dict:
    """Run one job's day into ``out`` (in whatever process this is); the outcome as a dict
    (``status`` complete/stopped/failed, ``message``, ``wall_s``, the warnings it raised)."""
    from ebussim.day.run import simulate_day

    t0 = time.perf_counter()
    status, message = "complete", ""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            simulate_day(job.scenario, out, job.config, overwrite=True, progress=False)
        except RunStopped as e:
            status, message = "stopped", str(e)
        except (EbussimError, InternalError) as e:
            status, message = "failed", str(e)
        except Exception as e:  # a bug outside simulate_day's own handling: the row says so, the batch goes on
            status, message = "failed", f"{type(e).__name__}: {e}"
    return {"name": job.name, "status": status, "message": message, "wall_s": time.perf_counter() - t0,
            "warnings": [str(w.message) for w in caught]}


def _cancelled(job: Job) -> dict:
    return {"name": job.name, "status": "cancelled", "message": "the batch was stopped before this job's run began",
            "wall_s": math.nan, "warnings": []}


#: Set in a pool worker once a signal stopped one of its jobs: the jobs the pool had already
#: queued for it are then not started (the pool cannot take back what it queued).
_WORKER_STOPPED = False


def _pool_job(job: Job, out: str) -> dict:
    """A pool worker's job: :func:`_run_job`, unless an earlier job of this worker was stopped."""
    global _WORKER_STOPPED
    if _WORKER_STOPPED:
        return _cancelled(job)
    outcome = _run_job(job, out)
    if outcome["status"] == "stopped":
        _WORKER_STOPPED = True
    return outcome


def _job_process_main():
    """Entry of a job's own process (Dask): reads ``(job, out, result_path)`` pickled on stdin,
    runs the job, writes its outcome pickled to ``result_path``."""
    from ebussim.runfolder import die_with_parent

    die_with_parent()  # the Dask worker's task thread went away: stop (SIGTERM: the run is marked stopped)
    job, out, result_path = pickle.loads(sys.stdin.buffer.read())
    outcome = _run_job(job, out)
    Path(result_path).write_bytes(pickle.dumps(outcome))


def _dask_job(job: Job, out: str, stop_event: str, poll_s: float = 0.5) -> dict:
    """A Dask task: the job in a fresh Python process (see the module docs), SIGTERMed when the
    batch's stop event is set."""
    import signal

    from distributed import Event

    stop = Event(stop_event)
    if stop.is_set():  # the batch stopped before this task started
        return _cancelled(job)
    fd, result_path = tempfile.mkstemp(prefix="ebussim-job-", suffix=".pickle")
    os.close(fd)
    try:
        import ebussim

        here = str(Path(ebussim.__file__).resolve().parents[1])  # the process imports the ebussim this worker has
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (here, os.environ.get("PYTHONPATH")) if p)}
        proc = subprocess.Popen([sys.executable, "-c", "from ebussim.day.batch import _job_process_main as m; m()"],
                                stdin=subprocess.PIPE, env=env)
        proc.stdin.write(pickle.dumps((job, out, result_path)))
        proc.stdin.close()
        asked = False
        while proc.poll() is None:
            try:
                proc.wait(timeout=poll_s)
            except subprocess.TimeoutExpired:
                if not asked and stop.is_set():
                    proc.send_signal(signal.SIGTERM)  # the day flushes and marks its folder stopped
                    asked = True
        data = Path(result_path).read_bytes()
        if not data and asked:  # stopped before its run began (or before it could answer)
            return _cancelled(job)
        if not data:
            return {"name": job.name, "status": "failed", "wall_s": math.nan, "warnings": [],
                    "message": f"the job's process ended (exit code {proc.returncode}) without a result"}
        return pickle.loads(data)
    finally:
        Path(result_path).unlink(missing_ok=True)


def _outcome(future, job: Job) -> dict:
    """A finished future's outcome; a future that raised (its worker died: the pool broke, the
    cluster lost it) is a ``failed`` row naming what happened."""
    try:
        return future.result()
    except Exception as e:
        return {"name": job.name, "status": "failed", "wall_s": math.nan, "warnings": [],
                "message": f"the job's worker failed: {type(e).__name__}: {e}"}


# --- where the jobs run --------------------------------------------------------------------------


def _pool(jobs, out_root: Path, workers: int):
    """Outcomes as the jobs finish on a local spawn pool. When the caller is interrupted the
    queued jobs are cancelled, the workers get SIGTERM (a running day stops and marks its
    folder ``stopped``) and are joined before the interrupt goes on."""
    import multiprocessing as mp

    from ebussim.runfolder import on_pool

    # spawned workers take over the signals themselves and do not re-run a caller's script that lacks
    # the __main__ guard; a stopping day gets the session's grace (20 s) to flush
    yield from on_pool(_pool_job, [(j, str(out_root / j.name)) for j in jobs], lambda i, f: _outcome(f, jobs[i]),
                       workers=workers, mp_context=mp.get_context("spawn"), join_s=30.0, guard_main=True)


def _dask(jobs, out_root: Path, scheduler):
    """Outcomes as the jobs finish on a Dask cluster; interrupted, the stop event is set: tasks
    not begun return at once, running jobs get up to 60 s to mark their folders ``stopped``, then
    whatever is left is cancelled."""
    from dask.distributed import Client, Event, as_completed, wait

    if isinstance(scheduler, Client):
        client = scheduler
    else:
        try:
            client = Client(scheduler)
        except (OSError, TimeoutError, ValueError) as e:
            raise ParameterError(f"scheduler {scheduler!r}: cannot connect ({e}); give the address of a running Dask "
                                 "scheduler (tcp://host:8786) or a distributed.Client") from None
    stop = Event(f"ebussim-batch-stop-{uuid.uuid4().hex}", client=client)
    futs = []
    try:
        futs = {client.submit(_dask_job, j, str(out_root / j.name), stop.name, pure=False,
                              key=f"ebussim-job-{j.name}-{uuid.uuid4().hex[:8]}"): j for j in jobs}
        for f in as_completed(list(futs)):
            yield _outcome(f, futs[f])
    except BaseException:
        try:
            stop.set()  # queued tasks return at once (cancelled), running ones SIGTERM their day
            left = [f for f in futs if not f.done()]
            wait(left, timeout=60)
            client.cancel([f for f in left if not f.done()])
        except Exception:  # the cluster is gone: nothing left to stop there
            pass
        raise
    finally:
        if not isinstance(scheduler, Client):
            client.close()


# --- the batch ------------------------------------------------------------------------------------


def _check_jobs(jobs) -> list:
    jobs = list(jobs)
    if not jobs:
        raise ParameterError("jobs: give at least one Job")
    bad = [j for j in jobs if not isinstance(j, Job)]
    if bad:
        raise ParameterError(f"jobs: {bad[0]!r} is not a Job; give Job(name, scenario, DayConfig(...))")
    seen = {}
    for j in jobs:
        if j.name.lower() in seen:
            raise ParameterError(f"jobs: the name {j.name!r} is given twice (each job has its own run folder); "
                                 "give every job another name")
        seen[j.name.lower()] = j
    return jobs


def _check_root(out_root) -> Path:
    from ebussim.runfolder import is_scenario_folder, read_status

    out = Path(out_root)
    if out.exists() and not out.is_dir():
        raise ParameterError(f"out_root {out}: is a file; give a folder for the batch's run folders")
    if is_scenario_folder(out):
        raise ParameterError(f"out_root {out}: is a scenario folder; give another folder for the batch's run folders")
    if read_status(out) is not None:
        raise ParameterError(f"out_root {out}: is itself a run folder; give the folder that holds the batch's runs")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ParameterError(f"out_root {out}: cannot create the folder ({e.strerror}); give a writable folder") from None
    return out


def varying_fields(jobs) -> list:
    """The DayConfig fields whose values differ between the jobs (in the dataclass's order)."""
    dicts = [_json(j.config.to_dict()) for j in jobs]
    keys = list(dicts[0])
    return [k for k in keys if len({json.dumps(d[k], sort_keys=True) for d in dicts}) > 1]


def _cell(v):
    """A config value for the table: numbers and strings as they are, anything else as JSON."""
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    return json.dumps(v, sort_keys=True)


def batch_table(jobs, out_root, reused=(), outcomes=None) -> pd.DataFrame:
    """One row per job (in order) from its run folder: name, the varying config fields, status,
    reused, the headline numbers of ``summary.json`` (NaN where the run is not complete), the
    run's message, start and end time (UTC) and wall time (the outcome's, where this batch ran
    the job, else from the marker's times). A job refused before it made a run folder (a
    missing scenario) has its outcome's status and message."""
    from ebussim.runfolder import read_status

    jobs = list(jobs)
    out_root = Path(out_root)
    fields = varying_fields(jobs)
    outcomes = outcomes or {}
    rows = []
    for j in jobs:
        folder = out_root / j.name
        cfg = _json(j.config.to_dict())
        o = outcomes.get(j.name, {})
        st = read_status(folder) or {"status": o.get("status", "missing"), "message": o.get("message", "")}
        row = {"name": j.name, **{k: _cell(cfg[k]) for k in fields}, "status": st.get("status", "?"),
               "reused": j.name in reused}
        summary = {}
        if row["status"] == "complete":
            try:
                summary = read_run(folder).summary
            except EbussimError:
                row["status"] = "incomplete"
        for k in HEADLINE:
            v = summary.get(k, math.nan)
            row[k] = math.nan if v is None else float(v)
        row["message"] = st.get("message", "") or ""
        row["start_utc"] = st.get("start_utc")
        row["end_utc"] = st.get("end_utc")
        w = o.get("wall_s")
        if w is None and row["start_utc"] and row["end_utc"]:
            w = (pd.Timestamp(row["end_utc"]) - pd.Timestamp(row["start_utc"])).total_seconds()
        row["wall_s"] = math.nan if w is None else float(w)
        rows.append(row)
    t = pd.DataFrame(rows)
    for k in fields:  # a field given as a number in one job and a word in another (traffic): all as text
        kinds = {type(v) for v in t[k] if v is not None and v == v}
        if len(kinds - {int, float}) and len(kinds) > 1:
            t[k] = [None if v is None else str(v) for v in t[k]]
    for k in ("stranded", "buses_with_unmet", "trips", "trips_complete", "teleports"):
        t[k] = t[k].astype("Int64") if t[k].isna().any() else t[k].astype("int64")
    return t


def run_many(jobs, out_root, *, workers: int | None = None, scheduler=None, progress: bool = True) -> BatchResult:
    """Run every :class:`Job`'s day into ``out_root/<name>`` and tabulate them (module docs).

    workers : processes of the local pool (default: the machine's CPUs, at most one per job to
        run; 1: one after the other in this process).
    scheduler : a Dask scheduler address (``"tcp://host:8786"``) or a ``distributed.Client``;
        then the jobs run on that cluster (``out_root`` must be a folder its workers share).
    progress : one progress line (``ebussim: batch | done/total | ...``) on stderr.

    Writes ``out_root/runs.parquet`` and ``runs.csv`` (also after a stop, with the runs so far)
    and returns a :class:`BatchResult`. Raises :class:`~ebussim.errors.RunStopped` on SIGINT or
    SIGTERM (finished runs stay complete; the same call resumes).
    """
    from ebussim.progress import Progress
    from ebussim.runfolder import stop_signals

    jobs = _check_jobs(jobs)
    out_root = _check_root(out_root)
    if workers is not None and not (isinstance(workers, int) and not isinstance(workers, bool) and workers >= 1):
        raise ParameterError(f"workers = {workers!r}: give a whole number of processes >= 1")
    t0 = time.perf_counter()
    reused = [j.name for j in jobs if reusable(j, out_root / j.name)]
    todo = [j for j in jobs if j.name not in reused]
    ran, simulated, failed = {}, [], []  # ran: the outcome of each job run now
    n_workers = min(workers or os.cpu_count() or 1, max(len(todo), 1))
    where = ("Dask" if scheduler is not None else "this process" if n_workers == 1 else f"{n_workers} processes")
    bar = Progress("batch", total=len(jobs), note=f"{len(reused)} reused, {len(todo)} to run" + (f" on {where}" if todo else ""),
                   quiet=not progress)
    bar.start()
    done = len(reused)
    bar.update(done)
    try:
        with stop_signals():
            if not todo:
                outcomes = iter(())
            elif scheduler is not None:
                outcomes = _dask(todo, out_root, scheduler)
            elif n_workers == 1:
                outcomes = (_run_job(j, str(out_root / j.name)) for j in todo)
            else:
                outcomes = _pool(todo, out_root, n_workers)
            try:
                for o in outcomes:
                    ran[o["name"]] = o
                    for w in o.get("warnings", ()):
                        warnings.warn(f"job {o['name']}: {w}", stacklevel=2)
                    if o["status"] == "complete":
                        simulated.append(o["name"])
                    elif o["status"] in ("stopped", "cancelled"):  # a signal reached a job (not through us): stop
                        raise KeyboardInterrupt("a job was stopped")
                    else:
                        failed.append(o["name"])
                    done += 1
                    bar.update(done, note=f"{len(reused)} reused, {len(simulated)} simulated, {len(failed)} failed")
            finally:
                close = getattr(outcomes, "close", None)
                if close is not None:
                    close()  # an interrupt between two jobs stops the pool here, not at garbage collection
    except KeyboardInterrupt:
        bar.close(None)
        table = batch_table(jobs, out_root, reused, ran)
        _write_table(table, out_root)
        n_complete = int((table["status"] == "complete").sum())
        raise RunStopped(f"batch stopped: {n_complete} of {len(jobs)} runs complete in {out_root} "
                         f"(the table so far: {out_root / TABLE}); run the same jobs again to finish the rest; "
                         "status: stopped") from None
    except BaseException:
        bar.close(None)
        raise
    bar.close()
    table = batch_table(jobs, out_root, reused, ran)
    _write_table(table, out_root)
    order = {j.name: i for i, j in enumerate(jobs)}
    simulated.sort(key=order.get)
    failed.sort(key=order.get)
    if failed:
        warnings.warn(f"{len(failed)} of {len(jobs)} jobs failed ({', '.join(failed[:5])}"
                      f"{', ...' if len(failed) > 5 else ''}): see the message column of {out_root / TABLE}",
                      stacklevel=2)
    return BatchResult(out_root, table, simulated, reused, failed, time.perf_counter() - t0)


def _write_table(table: pd.DataFrame, out_root: Path) -> None:
    tmp = out_root / (TABLE + ".part")
    table.to_parquet(tmp, index=False)
    os.replace(tmp, out_root / TABLE)
    table.to_csv(out_root / "runs.csv", index=False)


__all__ = ["Job", "BatchResult", "run_many", "batch_table", "reusable", "varying_fields", "HEADLINE", "TABLE",
           "TIME_COLUMNS"]
