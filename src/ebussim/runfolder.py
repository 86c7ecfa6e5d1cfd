"""Run folders: one folder holds one run, and says in ``run_status.json`` how that run ended.

``simulate`` and ``optimise`` write into an output folder. :class:`RunFolder` claims it:

* a new or empty folder is fine;
* a folder with the marker of an earlier run is refused unless ``overwrite``, which clears it
  first (it holds nothing but that run's files);
* a folder that is not empty and has no marker is never written into, with or without
  ``overwrite`` (it may be a scenario, or anyone's files); a scenario folder (a ``.sumocfg``
  or ``trips.csv`` of ``ebussim gtfs build``) never is, marker or not.

While the run lasts the marker says ``running``; it ends as ``complete``, ``stopped`` (SIGINT,
SIGTERM: :class:`ebussim.errors.RunStopped`) or ``failed`` (an error, with its message). The
marker is a JSON object so later work can record more about a run in it (:meth:`RunFolder.update`).

Beside the marker, :meth:`RunFolder.write_record` keeps ``run.json``, what the run was: its
command's config, the software versions (:func:`software_versions`) and whatever the command
adds (``simulate``: its inputs and their SHA-256, :mod:`ebussim.day.record`). The status is not
repeated there: ``run.json`` names the marker (``status_file``), the one place it is kept.

:func:`stop_signals` turns SIGINT and SIGTERM into :class:`Interrupted` (a ``KeyboardInterrupt``)
for the duration of a run, so the code that supervises child processes stops them and flushes
what is computed instead of dying with a traceback or leaving them orphaned.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import hashlib
import json
import math
import os
import platform
import shutil
import signal
import threading
from pathlib import Path

from ebussim.errors import ParameterError, RunStopped

MARKER = "run_status.json"
STATUSES = ("running", "complete", "stopped", "failed")
#: A run's record (see the module docs); ``RECORD_FORMAT`` is bumped when an older reader would misread it.
RECORD = "run.json"
RECORD_FORMAT = 1


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM arrived during a run (``signum`` says which)."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def _now() -> str:
    return dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds").replace("+00:00", "Z")


def read_status(folder) -> dict | None:
    """The run marker of ``folder`` (a dict with at least ``status``), or None if it has none."""
    p = Path(folder) / MARKER
    if not p.is_file():
        return None
    try:
        d = json.loads(p.read_text())
    except (OSError, ValueError):
        return {"status": "unreadable"}
    return d if isinstance(d, dict) else {"status": "unreadable"}


def file_sha256(path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while chunk := f.read(1 << 20):
            h.update(chunk)
    return h.hexdigest()


def software_versions() -> dict:
    """ebussim, SUMO (the eclipse-sumo and libsumo packages, read without importing libsumo, which
    would point SUMO_HOME elsewhere in this process), numpy, pandas, pyarrow, lxml and Python."""
    from importlib import metadata

    import ebussim

    out = {"ebussim": ebussim.__version__}
    for dist in ("eclipse-sumo", "libsumo", "numpy", "pandas", "pyarrow", "lxml"):
        try:
            out[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            out[dist] = None
    out["python"] = platform.python_version()
    return out


def plain(v):
    """``v`` in plain JSON types (numpy scalars and arrays, tuples, paths as strings); a non-finite
    float as its string (``"inf"``), since JSON has none."""
    if isinstance(v, dict):
        return {str(k): plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    if hasattr(v, "tolist") and hasattr(v, "dtype"):  # numpy arrays and scalars, without importing numpy here
        return plain(v.tolist())
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    return str(v)


def is_scenario_folder(folder) -> bool:
    """A folder of ``ebussim gtfs build`` (or any SUMO scenario): a ``.sumocfg`` other than a run's
    ``run.sumocfg``, or a timetable ``trips.csv`` next to a ``.sumocfg``/``.net.xml``."""
    f = Path(folder)
    if not f.is_dir():
        return False
    cfgs = [p for p in f.glob("*.sumocfg") if p.name != "run.sumocfg"]
    return bool(cfgs) or ((f / "trips.csv").is_file() and read_status(f) is None
                          and any(f.glob("*.net.xml*")))


def _alive(pid) -> bool:
    if not isinstance(pid, int) or pid <= 0 or pid == os.getpid():
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class RunFolder:
    """An output folder claimed for one run; see the module docs. Use :meth:`claim`."""

    def __init__(self, path: Path, command: str):
        self.path = path
        self.command = command
        self.status: dict = {}

    @classmethod
    def claim(cls, out, command: str, *, overwrite: bool = False, protect=()) -> "RunFolder":
        """Check ``out`` for ``command`` (refusing with an :class:`EbussimError` that says why and
        what to do), clear it if ``overwrite`` and it carries a run marker, create it, and mark it
        ``running``. ``protect``: folders (e.g. the scenario being run) ``out`` must not be."""
        out = Path(out)
        flag = "--overwrite"
        if out.exists() and not out.is_dir():
            raise ParameterError(f"--out {out}: is a file, not a folder; give a new or empty folder")
        try:
            res = out.resolve()
        except OSError as e:
            raise ParameterError(f"--out {out}: cannot be used ({e.strerror}); give a new or empty folder") from None
        for p in protect:
            p = Path(p).resolve()
            if res == p or res in p.parents:
                raise ParameterError(f"--out {out}: is the scenario folder {p} (or holds it); a run would overwrite "
                                     "the scenario's files; give another --out")
        if is_scenario_folder(out):
            raise ParameterError(f"--out {out}: is a scenario folder (it has a .sumocfg or trips.csv); a run would "
                                 "overwrite its files; give another --out")
        if out.is_dir() and any(out.iterdir()):
            st = read_status(out)
            if st is None:
                raise ParameterError(f"--out {out}: is not empty and holds no ebussim run ({MARKER} is missing); "
                                     f"{flag} clears only a run folder: give a new or empty --out")
            if not overwrite:
                raise ParameterError(f"--out {out}: holds another run ({st.get('command', '?')}, status "
                                     f"{st.get('status', '?')}); pass {flag} to replace it, or give another --out")
            if st.get("status") == "running" and _alive(st.get("pid")):
                raise ParameterError(f"--out {out}: a run (pid {st['pid']}) is still writing it; stop it first, "
                                     "or give another --out")
            _clear(out)
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise ParameterError(f"--out {out}: cannot create the folder ({e.strerror}); give a writable folder") from None
        rf = cls(out, command)
        rf.status = {"status": "running", "command": command, "start_utc": _now(), "end_utc": None, "message": "",
                     "pid": os.getpid()}
        try:
            rf._write()
        except OSError as e:
            raise ParameterError(f"--out {out}: cannot write into the folder ({e.strerror}); give a writable folder") from None
        return rf

    def update(self, **fields) -> None:
        """Record more about the run in the marker (kept on every later status change)."""
        self.status.update(fields)
        self._write()

    def write_record(self, record: dict) -> dict:
        """Write ``run.json``: ``record`` (plain JSON types, :func:`plain`) with the command, the
        record's format, its time, the software versions and the name of the status marker."""
        rec = {"format": RECORD_FORMAT, "command": self.command, "created_utc": _now(), "status_file": MARKER,
               **plain(record), "software": software_versions()}
        tmp = self.path / (RECORD + ".part")
        tmp.write_text(json.dumps(rec, indent=1))
        os.replace(tmp, self.path / RECORD)  # never a half-written record
        return rec

    def finish(self, status: str, message: str = "") -> None:
        if status not in STATUSES:
            raise ValueError(f"status {status!r}: one of {STATUSES}")
        self.status.update(status=status, end_utc=_now(), message=message)
        self.status.pop("pid", None)
        try:
            self._write()
        except OSError:  # the folder went away: the error that ends the run matters more
            if status == "complete":
                raise

    def _write(self) -> None:
        tmp = self.path / (MARKER + ".part")
        tmp.write_text(json.dumps(self.status, indent=1, default=str))
        os.replace(tmp, self.path / MARKER)  # never a half-written marker

    @contextlib.contextmanager
    def running(self):
        """The run's body: signals stop it (status ``stopped``, :class:`RunStopped`), an error
        marks it ``failed`` and propagates, a normal end marks it ``complete``."""
        try:
            with stop_signals():
                yield self
        except RunStopped as e:
            msg = str(e) if "status: stopped" in str(e) else f"{e}; status: stopped"
            self.finish("stopped", msg)
            raise RunStopped(msg) from None
        except KeyboardInterrupt as e:
            name = e.args[0] if isinstance(e, Interrupted) else "SIGINT"
            msg = f"{self.command} stopped by {name}; what was written is in {self.path}; status: stopped"
            self.finish("stopped", msg)
            raise RunStopped(msg) from None
        except BaseException as e:
            self.finish("failed", f"{type(e).__name__}: {e}")
            raise
        else:
            self.finish("complete")


def _clear(out: Path) -> None:
    """Empty a run folder (only called on one that carries a run marker)."""
    for p in out.iterdir():
        if p.is_dir() and not p.is_symlink():
            shutil.rmtree(p)
        else:
            p.unlink()


@contextlib.contextmanager
def stop_signals():
    """For the body: SIGINT and SIGTERM raise :class:`Interrupted` (once; a second signal while
    stopping is ignored); the old handlers come back after. Outside the main thread (where
    Python cannot install handlers) it does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    state = {"fired": False}

    def handler(signum, frame):
        if state["fired"]:
            return  # already stopping: let the cleanup finish
        state["fired"] = True
        raise Interrupted(signum)

    old = {s: signal.signal(s, handler) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


@contextlib.contextmanager
def signals_blocked():
    """Hold SIGINT and SIGTERM while child processes start: they inherit the mask and take over
    the signals themselves (a child ignores SIGINT: the parent stops it), so a Ctrl-C in the
    terminal cannot hit a child half-way through its start. Pending signals arrive after."""
    sigs = {signal.SIGINT, signal.SIGTERM}
    old = signal.pthread_sigmask(signal.SIG_BLOCK, sigs)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


@contextlib.contextmanager
def main_not_rerun():
    """Start spawned child processes without re-running the caller's script in them.

    A ``spawn`` child imports the parent's ``__main__`` again (as ``__mp_main__``) before it runs
    its target, found through ``__main__.__spec__`` or ``__file__``. For a script without an
    ``if __name__ == "__main__":`` guard that re-runs the whole script in the child, which there
    tries to start a process itself and dies at once ("An attempt has been made to start a new
    process before the current process has finished its bootstrapping phase"): the issue's
    "simulation process ended (exit code 1)". ebussim's children run ebussim functions with
    ebussim objects only and need nothing of ``__main__``, so while they start, ``__main__``
    shows neither: the child then leaves it alone (multiprocessing's documented behaviour for an
    interactive ``__main__``). Restored at once after the start.
    """
    import sys

    main = sys.modules.get("__main__")
    if main is None:
        yield
        return
    saved = {k: main.__dict__[k] for k in ("__file__", "__spec__") if k in main.__dict__}
    main.__dict__.pop("__file__", None)
    main.__spec__ = None
    try:
        yield
    finally:
        main.__dict__.pop("__spec__", None)
        main.__dict__.update(saved)
        if "__spec__" not in saved:
            main.__spec__ = None


def child_signals(on_term=None) -> None:
    """First thing in a child process: SIGINT ignored (the terminal's Ctrl-C reaches the whole
    process group; the parent decides), SIGTERM calls ``on_term`` (or ends the process), then the
    signals the parent blocked while starting it are let through."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, (lambda s, f: on_term()) if on_term else signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT, signal.SIGTERM})


def die_with_parent(sig: int = signal.SIGTERM) -> None:
    """Ask Linux to send ``sig`` to this process when its parent dies (best effort; elsewhere a no-op)."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, int(sig), 0, 0, 0)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def pool_worker_start() -> None:
    """A pool worker's start (the ``initializer`` of :func:`on_pool`): SIGINT ignored (a Ctrl-C reaches
    the whole process group; the parent stops the pool), SIGTERM ends it (during a simulated day,
    ``simulate_day``'s own handler turns it into a ``stopped`` run), and so does its parent's death."""
    child_signals()
    die_with_parent()


def on_pool(call, arg_list, collect, *, workers: int, mp_context, join_s: float, guard_main: bool = False):
    """``collect(i, future)`` of every ``call(*arg_list[i])`` as it completes on a process pool of
    ``workers`` started with :func:`pool_worker_start`. The submits run with the signals blocked
    (the workers take them over themselves) and, with ``guard_main`` (spawned workers), under
    :func:`main_not_rerun`. An interrupt or an error, in the pool or in ``collect``, stops the pool
    (:func:`stop_pool` with ``join_s``) before it goes on: no worker outlives the call."""
    import concurrent.futures as cf
    from contextlib import nullcontext

    pool = cf.ProcessPoolExecutor(max_workers=workers, mp_context=mp_context, initializer=pool_worker_start)
    try:
        with signals_blocked(), (main_not_rerun() if guard_main else nullcontext()):
            futs = {pool.submit(call, *args): i for i, args in enumerate(arg_list)}
        for f in cf.as_completed(futs):
            yield collect(futs[f], f)
    except BaseException:
        stop_pool(pool, join_s=join_s)
        raise
    else:
        pool.shutdown(wait=True)


def stop_pool(pool, *, join_s: float) -> None:
    """Stop a ``concurrent.futures.ProcessPoolExecutor`` at once (an interrupt, an error): cancel what
    is queued, SIGTERM the workers, give each ``join_s`` to end (a stopping day flushes its series),
    kill what is left, then join the pool's manager thread, so the interpreter's exit hook has nothing
    left to race (it once printed 'Bad file descriptor' from the closed pipes)."""
    procs = list((getattr(pool, "_processes", None) or {}).values())  # no public handle on the workers
    call_queue = getattr(pool, "_call_queue", None)  # shutdown() drops the pool's references to both
    manager = getattr(pool, "_executor_manager_thread", None)
    pool.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        p.terminate()
    for p in procs:
        p.join(timeout=join_s)
        if p.is_alive():
            p.kill()
            p.join(timeout=5)
    # With the workers gone nothing reads the call queue's pipe. A call the queue's feeder thread was
    # writing into a full pipe then blocks it for ever, and with it the manager thread, which joins the
    # feeder on shutdown, and the interpreter's exit, which joins the manager (a SIGTERMed `optimise`
    # once never exited). Closing the read end here makes that write fail instead: CPython does the same
    # when a pool breaks (gh-94777), not when it is shut down.
    if call_queue is not None:
        with contextlib.suppress(OSError):
            call_queue._reader.close()
    if manager is not None:  # (shutdown(wait=True) would not: the first shutdown dropped the pool's handle on it)
        manager.join(timeout=join_s + 5)


__all__ = ["stop_pool", "on_pool", "pool_worker_start", "MARKER", "STATUSES", "RECORD", "RECORD_FORMAT", "file_sha256", "software_versions", "plain", "Interrupted", "RunFolder", "read_status", "is_scenario_folder", "stop_signals",
           "signals_blocked", "child_signals", "die_with_parent", "main_not_rerun"]
