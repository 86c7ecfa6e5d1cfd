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
* Dask (``scheduler``: an address, a ``distributed.Client``, or ``"local:N"``: a
  ``distributed.LocalCluster`` of N worker processes started for the batch and closed after,
  with ``__main__`` hidden while it lives, so a script needs no guard): Dask's workers are daemonic by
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
message; the other jobs go on, and a warning names the failed ones. It is not run again.

Lost workers: a worker that dies (killed, crashed) does not lose its jobs. On the pool it breaks
the pool (``BrokenProcessPool``; the pool SIGTERMs its other workers, whose days stop in order):
the jobs not finished run again on a fresh pool, at most :data:`MAX_RETRIES` times each. On Dask
the scheduler runs the task again elsewhere, up to its ``allowed-failures``. The progress line
and a warning say so; the table's ``retries`` counts the times (on Dask the scheduler's
``suspicious`` count, which also counts a task only queued on the lost worker). A retry never
races the lost run: a Dask job's process dies with its worker (``PR_SET_PDEATHSIG``, SIGTERM:
its day stops in order and marks its folder ``stopped``) while holding the job's lock
(``out_root/.locks/<name>.lock``); every job takes that lock first and, when its folder still
says ``running``, waits until no process of this machine writes into it (:func:`writers`: the
SUMO child of a killed pool worker, which notices within 50 steps and ends), at most
:data:`WAIT_FOR_LOST_S`, then fails saying which process holds it.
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
#: Columns that say where a job ran and how often it was run again after its worker was lost, not
#: its result (left out with :data:`TIME_COLUMNS` when the tables of a pool and a cluster are compared).
PLACE_COLUMNS = ("host", "retries")
#: How many times a job whose worker was lost (killed, crashed, its machine gone) is run again on the
#: process pool. Chosen: Dask's own bound, ``distributed.scheduler.allowed-failures`` (default 3),
#: so a job gets the same number of tries on a pool and on a cluster.
MAX_RETRIES = 3
#: How long a job waits for an earlier, lost run of its folder to end (the lock of a Dask job process
#: that stops in order, the SUMO child of a killed pool worker, which notices within 50 steps and
#: flushes one chunk). Chosen: far beyond both (seconds), short enough to report a stuck process.
WAIT_FOR_LOST_S = 120.0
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


def writers(folder) -> list:
    """The other processes of this machine that hold a file under ``folder`` open for writing
    (their pids; Linux's ``/proc``, elsewhere none are found). A reader (``tail -f sumo.log``) is
    not one."""
    root = os.path.realpath(folder)
    me = os.getpid()
    try:
        procs = [d for d in os.listdir("/proc") if d.isdigit() and int(d) != me]
    except OSError:
        return []
    found = []
    for d in procs:
        try:
            fds = os.listdir(f"/proc/{d}/fd")
        except OSError:  # gone, or another user's
            continue
        for fd in fds:
            try:
                target = os.readlink(f"/proc/{d}/fd/{fd}")
                if not (target == root or target.startswith(root + os.sep)):
                    continue
                with open(f"/proc/{d}/fdinfo/{fd}") as info:
                    flags = next(int(line.split()[1], 8) for line in info if line.startswith("flags:"))
            except (OSError, StopIteration, ValueError):
                continue
            if flags & (os.O_WRONLY | os.O_RDWR):
                found.append(int(d))
                break
    return found


def running_jobs(out_root) -> dict:
    """The jobs of a batch under ``out_root`` whose day is running now, with the pid of the process
    that runs it (a pool worker, or a Dask job's process, whose parent is its Dask worker): the
    ``running`` markers that name a pid, once SUMO's own process has started (``sumo.log``)."""
    from ebussim.runfolder import read_status

    out = {}
    for folder in sorted(Path(out_root).iterdir()) if Path(out_root).is_dir() else ():
        st = read_status(folder) if folder.is_dir() else None
        if st and st.get("status") == "running" and isinstance(st.get("pid"), int) and (folder / "sumo.log").exists():
            out[folder.name] = st["pid"]
    return out


class _FolderLock:
    """An exclusive ``flock`` on ``out_root/.locks/<name>.lock`` for as long as a job's process runs
    its day: a lost run's process that is still stopping (a Dask job process whose worker died
    gets SIGTERM, flushes and marks its folder ``stopped``) holds it, so the job's retry waits for
    it instead of racing it. Released when the holder ends, however it ends. On a shared folder
    of several machines it needs a file system with working locks (NFSv4 and most cluster file
    systems have them)."""

    def __init__(self, out: Path):
        self.path = out.parent / ".locks" / f"{out.name}.lock"
        self.fd = None

    def acquire(self, timeout_s: float) -> bool:
        import fcntl

        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        deadline = time.monotonic() + timeout_s
        while True:
            try:
                fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                return True
            except BlockingIOError:
                if time.monotonic() > deadline:
                    return False
                time.sleep(0.1)  # chosen: a lost run stops in seconds; ten looks a second cost nothing

    def release(self) -> None:
        if self.fd is not None:
            os.close(self.fd)  # closing drops the flock
            self.fd = None


def _wait_for_lost_run(out: Path, lock: _FolderLock, timeout_s: float = WAIT_FOR_LOST_S) -> str:
    """Before a job claims its folder: take its lock, and when the folder still says ``running``
    (a run lost with its worker) wait until no process of this machine writes into it any more (the
    killed worker's SUMO child, re-parented, notices within 50 steps, flushes and ends). '' when
    the folder is free, else the reason it is not."""
    from ebussim.runfolder import read_status

    if not lock.acquire(timeout_s):
        return (f"another process of this job still holds its lock {lock.path} after {timeout_s:.0f} s; "
                "stop it (or wait for it) and run the batch again")
    if (read_status(out) or {}).get("status") != "running":
        return ""
    deadline = time.monotonic() + timeout_s
    while True:
        pids = writers(out)
        if not pids:
            return ""
        if time.monotonic() > deadline:
            return (f"its folder {out} is still written by process(es) {', '.join(map(str, pids))} of a lost run "
                    f"after {timeout_s:.0f} s; stop them and run the batch again")
        time.sleep(0.2)  # chosen: a scan of /proc takes milliseconds; five a second


def _run_job(job: Job, out: str) -> dict:
    """Run one job's day into ``out`` (in whatever process this is), holding the job's lock and
    after any lost run of its folder has ended (:func:`_wait_for_lost_run`); the outcome as a
    dict (``status`` complete/stopped/failed, ``message``, ``wall_s``, ``host``, the warnings it raised)."""
    import socket

    from ebussim.day.run import simulate_day

    t0 = time.perf_counter()
    status, message = "complete", ""
    lock = _FolderLock(Path(out))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            busy = _wait_for_lost_run(Path(out), lock)
            if busy:
                status, message = "failed", f"job {job.name}: {busy}"
            else:
                simulate_day(job.scenario, out, job.config, overwrite=True, progress=False)
        except RunStopped as e:
            status, message = "stopped", str(e)
        except (EbussimError, InternalError) as e:
            status, message = "failed", str(e)
        except Exception as e:  # a bug outside simulate_day's own handling: the row says so, the batch goes on
            status, message = "failed", f"{type(e).__name__}: {e}"
        finally:
            lock.release()
    return {"name": job.name, "status": status, "message": message, "wall_s": time.perf_counter() - t0,
            "host": socket.gethostname(), "warnings": [str(w.message) for w in caught]}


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

    # The Dask worker died (killed, crashed, its nanny restarted it): SIGTERM, so the day stops in
    # order and marks its folder stopped while this process still holds the job's lock; the
    # scheduler's retry on another worker waits for that lock (_run_job).
    die_with_parent()
    parent = int(os.environ.get("EBUSSIM_JOB_PARENT", "0"))
    if parent and os.getppid() != parent:  # the worker died before the line above took effect
        sys.exit(1)
    job, out, result_path = pickle.loads(sys.stdin.buffer.read())
    outcome = _run_job(job, out)
    if not parent or os.getppid() == parent:
        Path(result_path).write_bytes(pickle.dumps(outcome))
    else:  # the worker is gone: nobody reads it, and nobody else would delete the file its task made
        Path(result_path).unlink(missing_ok=True)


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
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (here, os.environ.get("PYTHONPATH")) if p),
               "EBUSSIM_JOB_PARENT": str(os.getpid())}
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


def _began_since(folder: Path, since_utc: str) -> bool:
    """True if the run in ``folder`` began at or after ``since_utc`` (its marker's ``start_utc``)."""
    from ebussim.runfolder import read_status

    start = (read_status(folder) or {}).get("start_utc")
    try:
        return start is not None and pd.Timestamp(start) >= pd.Timestamp(since_utc)
    except ValueError:
        return False


def _pool(jobs, out_root: Path, workers: int, retries: dict, say, max_retries: int = MAX_RETRIES):
    """Outcomes as the jobs finish on a local spawn pool. When the caller is interrupted the
    queued jobs are cancelled, the workers get SIGTERM (a running day stops and marks its
    folder ``stopped``) and are joined before the interrupt goes on.

    A worker that dies (killed, crashed) breaks the pool: every job it had not finished raises
    ``BrokenProcessPool`` (the pool SIGTERMs its other workers, whose days stop in order). Those
    jobs run again on a fresh pool, after the broken one is joined; a job whose run had begun
    counts a retry in ``retries`` (name -> count), and one lost more than ``max_retries`` times
    is a ``failed`` outcome. A job's retry waits for its lost run to end (:func:`_run_job`).
    ``say(text)``: what the progress line tells about it."""
    import concurrent.futures as cf
    import multiprocessing as mp

    from ebussim.runfolder import on_pool

    todo = list(jobs)
    while todo:
        begun = pd.Timestamp.now(tz="UTC").floor("s").isoformat()  # the markers' resolution is 1 s
        lost = []

        def collect(i, f, todo=todo):
            try:
                return f.result()
            except cf.process.BrokenProcessPool as e:
                return {"name": todo[i].name, "status": "lost", "message": str(e)}
            except Exception as e:
                return _outcome(f, todo[i])

        # spawned workers take over the signals themselves and do not re-run a caller's script that lacks
        # the __main__ guard; a stopping day gets the session's grace (20 s) to flush
        for o in on_pool(_pool_job, [(j, str(out_root / j.name)) for j in todo], collect,
                         workers=min(workers, len(todo)), mp_context=mp.get_context("spawn"), join_s=30.0,
                         guard_main=True):
            if o["status"] == "lost":
                lost.append(o["name"])
            else:
                yield o
        if not lost:
            return
        by_name = {j.name: j for j in todo}
        ran = [n for n in lost if _began_since(out_root / n, begun)]
        for n in ran or lost:  # none had begun (a worker died at its start): all count, so the loop ends
            retries[n] = retries.get(n, 0) + 1
        todo = []
        for n in lost:
            if retries.get(n, 0) > max_retries:
                yield {"name": n, "status": "failed", "wall_s": math.nan, "warnings": [],
                       "message": f"its worker was lost {retries[n]} times (killed or crashed while running it); "
                                  f"not run again (at most {max_retries} retries): see its folder's sumo.log"}
            else:
                todo.append(by_name[n])
        if todo:
            say(f"a worker was lost: {len(todo)} unfinished job(s) run again on a fresh pool "
                f"({', '.join(n for n in ran if retries.get(n, 0) <= max_retries) or 'none had begun'} retried)")


def local_workers(scheduler, workers: int | None = None) -> int | None:
    """The number of workers of a LocalCluster asked for by ``scheduler`` (``"local"``: ``workers``
    or the machine's CPUs; ``"local:N"``: N), or None when ``scheduler`` asks for none."""
    if not isinstance(scheduler, str) or not (scheduler == "local" or scheduler.startswith("local:")):
        return None
    if scheduler == "local":
        return workers or os.cpu_count() or 1
    n = scheduler[len("local:"):]
    if not n.isdigit() or not 1 <= int(n) <= 256:
        raise ParameterError(f"scheduler {scheduler!r}: give local:N with N workers from 1 to 256 (e.g. local:2), "
                             "'local' for one per CPU, or a Dask scheduler address (tcp://host:8786)")
    return int(n)


def _retried(client, key) -> int:
    """How many times the scheduler ran ``key`` again because the worker running it was lost (its
    task's ``suspicious`` count, which ``allowed-failures`` bounds); 0 if the scheduler does not say."""

    def count(dask_scheduler, key=key):  # a nested function: pickled by value, the scheduler need not have ebussim
        ts = dask_scheduler.tasks.get(key)
        return 0 if ts is None else int(ts.suspicious)

    try:
        return int(client.run_on_scheduler(count))
    except Exception:  # an older scheduler, or it is gone: unknown, said as none
        return 0


def _dask(jobs, out_root: Path, scheduler, retries: dict, say, n_local: int | None = None):
    """Outcomes as the jobs finish on a Dask cluster: the one at ``scheduler`` (an address or a
    ``Client``), or, with ``n_local``, a ``distributed.LocalCluster`` of that many worker processes
    (one thread each) started here and closed after. A worker lost while it ran a job (killed,
    crashed) makes the scheduler run the job again elsewhere, up to its ``allowed-failures``; the
    job's process dies with its worker and its retry waits for it (:func:`_job_process_main`);
    ``retries`` gets each job's count. Interrupted, the stop event is set: tasks not begun return
    at once, running jobs get up to 60 s to mark their folders ``stopped``, then whatever is left is
    cancelled."""
    import contextlib

    from dask.distributed import Client

    with contextlib.ExitStack() as stack:  # closed last: the client, then the cluster, then __main__ back
        if n_local is not None:
            import logging

            from distributed import LocalCluster

            from ebussim.runfolder import main_not_rerun

            # spawned worker processes (also the nanny's restart of a lost one) must not re-run a caller's
            # script that lacks the __main__ guard: __main__ stays hidden while the cluster lives
            stack.enter_context(main_not_rerun())
            cluster = stack.enter_context(LocalCluster(
                n_workers=n_local, threads_per_worker=1, processes=True, dashboard_address=None,
                silence_logs=logging.CRITICAL))  # its lost-worker logs: said by the batch instead
            client = stack.enter_context(Client(cluster))
            say(f"started a Dask LocalCluster of {n_local} worker processes ({cluster.scheduler_address}); "
                "it is closed after the batch")
        elif isinstance(scheduler, Client):
            client = scheduler
        else:
            try:
                client = stack.enter_context(Client(scheduler))
            except (OSError, TimeoutError, ValueError) as e:
                raise ParameterError(f"scheduler {scheduler!r}: cannot connect ({e}); give the address of a running "
                                     "Dask scheduler (tcp://host:8786), local:N for a LocalCluster of N workers, or "
                                     "a distributed.Client") from None
        yield from _on_client(client, jobs, out_root, retries, say)


def _on_client(client, jobs, out_root: Path, retries: dict, say):
    """:func:`_dask`'s outcomes on a connected client."""
    from dask.distributed import Event, as_completed, wait

    stop = Event(f"ebussim-batch-stop-{uuid.uuid4().hex}", client=client)
    futs = []
    try:
        futs = {client.submit(_dask_job, j, str(out_root / j.name), stop.name, pure=False,
                              key=f"ebussim-job-{j.name}-{uuid.uuid4().hex[:8]}"): j for j in jobs}
        for f in as_completed(list(futs)):
            n = _retried(client, f.key)
            if n:
                retries[futs[f].name] = n
                say(f"job {futs[f].name} ran again after its worker was lost ({n} time(s))")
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


def batch_table(jobs, out_root, reused=(), outcomes=None, retries=None) -> pd.DataFrame:
    """One row per job (in order) from its run folder: name, the varying config fields, status,
    reused, the headline numbers of ``summary.json`` (NaN where the run is not complete), the
    run's message, start and end time (UTC), wall time (the outcome's, where this batch ran
    the job, else from the marker's times), the host that ran it (this batch's runs) and its
    ``retries`` (times it was run again after its worker was lost). A job refused before it made
    a run folder (a missing scenario) has its outcome's status and message."""
    from ebussim.runfolder import read_status

    jobs = list(jobs)
    out_root = Path(out_root)
    fields = varying_fields(jobs)
    outcomes = outcomes or {}
    retries = retries or {}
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
        row["host"] = o.get("host")
        row["retries"] = int(retries.get(j.name, 0))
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
        ``"local:N"``: a Dask ``LocalCluster`` of N worker processes started for the batch and
        closed after (``"local"``: ``workers`` or one per CPU).

    A job whose worker is lost (killed, crashed) is run again: on a pool, on a fresh pool, at most
    :data:`MAX_RETRIES` times; on Dask, by the scheduler, at most its ``allowed-failures``. The
    progress line and a warning say so, and the table's ``retries`` column counts it. A job that
    fails by itself (bad input) is a ``failed`` row and is not run again.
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
    n_local = local_workers(scheduler, workers)
    t0 = time.perf_counter()
    reused = [j.name for j in jobs if reusable(j, out_root / j.name)]
    todo = [j for j in jobs if j.name not in reused]
    ran, simulated, failed = {}, [], []  # ran: the outcome of each job run now
    retries: dict = {}  # name -> times run again after its worker was lost
    n_workers = min(workers or os.cpu_count() or 1, max(len(todo), 1))
    where = (f"a Dask LocalCluster of {n_local}" if n_local is not None else "Dask" if scheduler is not None
             else "this process" if n_workers == 1 else f"{n_workers} processes")
    bar = Progress("batch", total=len(jobs), note=f"{len(reused)} reused, {len(todo)} to run" + (f" on {where}" if todo else ""),
                   quiet=not progress)
    bar.start()
    done = len(reused)
    bar.update(done)

    def say(text):  # a lost worker, a started cluster: on the progress line (the retries: a warning at the end)
        bar.update(done, note=text)
    try:
        with stop_signals():
            if not todo:
                outcomes = iter(())
            elif scheduler is not None:
                outcomes = _dask(todo, out_root, scheduler, retries, say, n_local)
            elif n_workers == 1:
                outcomes = (_run_job(j, str(out_root / j.name)) for j in todo)
            else:
                outcomes = _pool(todo, out_root, n_workers, retries, say)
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
                    again = f", {len(retries)} retried after a lost worker" if retries else ""
                    bar.update(done, note=f"{len(reused)} reused, {len(simulated)} simulated, {len(failed)} failed{again}")
            finally:
                close = getattr(outcomes, "close", None)
                if close is not None:
                    close()  # an interrupt between two jobs stops the pool here, not at garbage collection
    except KeyboardInterrupt:
        bar.close(None)
        table = batch_table(jobs, out_root, reused, ran, retries)
        _write_table(table, out_root)
        n_complete = int((table["status"] == "complete").sum())
        raise RunStopped(f"batch stopped: {n_complete} of {len(jobs)} runs complete in {out_root} "
                         f"(the table so far: {out_root / TABLE}); run the same jobs again to finish the rest; "
                         "status: stopped") from None
    except BaseException:
        bar.close(None)
        raise
    bar.close()
    table = batch_table(jobs, out_root, reused, ran, retries)
    _write_table(table, out_root)
    order = {j.name: i for i, j in enumerate(jobs)}
    if retries:
        warnings.warn(f"{len(retries)} of {len(jobs)} jobs were run again after their worker was lost "
                      f"({', '.join(f'{n} {k}x' for n, k in sorted(retries.items(), key=lambda x: order[x[0]]))}); "
                      f"their rows are the retries' results (the retries column of {out_root / TABLE})",
                      stacklevel=2)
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


__all__ = ["Job", "BatchResult", "run_many", "batch_table", "reusable", "varying_fields", "local_workers", "writers",
           "running_jobs",
           "HEADLINE", "TABLE", "TIME_COLUMNS", "PLACE_COLUMNS", "MAX_RETRIES"]
