"""A libsumo session: one SUMO simulation in its own OS process.

libsumo runs one simulation per process, and a second ``libsumo.start()`` silently replaces
the running one (SUMO-NOTES). So every run here gets a child process, and starting a second
session inside a process that already runs one is a :class:`SumoError`, not a silent restart.
``import libsumo`` also points ``SUMO_HOME`` at a data-only folder, so the real home is set
before the import.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from ebussim.errors import SumoError

_RUNNING = False


@dataclass
class DayRun:
    """What a whole-day run gave: simulated span, steps, teleports, wall time, and SUMO's messages."""

    sumocfg: Path
    begin_s: float
    end_s: float
    steps: int
    teleports: int
    wall_s: float


#: The start of what ``import libsumo`` prints when the installed pyarrow's version differs from
#: the libarrow libsumo was built against (libsumo only uses Arrow for its own Parquet outputs,
#: which ebussim does not use; ebussim writes Parquet with pyarrow itself).
PYARROW_NOTICE = ("Warning! pyarrow is installed with version", " Try to uninstall pyarrow or install a matching pyarrow")


def import_libsumo():
    """``import libsumo`` without its pyarrow-version notice (a ``print`` on every import, not a
    warning, so it is filtered by its text here; anything else it prints is passed on)."""
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        import libsumo
    for line in buf.getvalue().splitlines(keepends=True):
        if not line.startswith(PYARROW_NOTICE):
            sys.stdout.write(line)
    return libsumo


def start_libsumo(args):
    """Start libsumo with SUMO command-line ``args`` in this (child) process; returns the module.

    The one place ebussim starts libsumo: SUMO_HOME is set to the real home first, and a
    second start in the same process is a SumoError instead of silently replacing the first.
    """
    global _RUNNING
    from ebussim.sumo import sumo_home

    os.environ["SUMO_HOME"] = str(sumo_home())
    libsumo = import_libsumo()

    if _RUNNING:
        raise SumoError("a libsumo simulation already runs in this process; libsumo allows one per process")
    _RUNNING = True
    libsumo.start(["sumo", *args])
    return libsumo


class StopFlag:
    """Set by SIGTERM (the parent's request to stop) in a simulation child; read every step."""

    def __init__(self, parent_pid: int):
        self.set = False
        self.parent_pid = parent_pid
        self.parent_gone = False

    def __call__(self):
        self.set = True

    def check_parent(self) -> bool:
        """True (and the flag set) once the parent has died: the child was re-parented."""
        if os.getppid() != self.parent_pid:
            self.parent_gone = self.set = True
        return self.parent_gone


def child_start(parent_pid: int) -> StopFlag:
    """First thing in a simulation child: SIGINT ignored (the parent decides), SIGTERM sets the
    returned flag the step loop reads (it flushes and stops)."""
    from ebussim.runfolder import child_signals

    flag = StopFlag(parent_pid)
    child_signals(on_term=flag)
    return flag


def child_failure(e: BaseException) -> tuple:
    """What a child sends when it fails: an input error (EbussimError) travels as itself, so the
    parent raises the same type and message; anything else is a bug and travels with its traceback."""
    import pickle
    import traceback

    from ebussim.errors import EbussimError

    info = {"type": type(e).__name__, "message": str(e), "traceback": traceback.format_exc(),
            "input": isinstance(e, EbussimError), "exc": None}
    if info["input"]:
        try:
            pickle.loads(pickle.dumps(e))
            info["exc"] = e
        except Exception:  # an unpicklable error keeps its message
            pass
    return ("error", info)


def raise_child_failure(info: dict, cfg, log_dir, what: str = "simulation"):
    """Raise what a child's :func:`child_failure` sent: the input error itself, or an
    :class:`~ebussim.errors.InternalError` naming the log file that keeps the child's traceback."""
    from ebussim.errors import InternalError

    if info["input"]:
        raise info["exc"] if info["exc"] is not None else SumoError(f"{Path(cfg).name}: {info['message']}")
    log = Path(log_dir) / "error.log"
    try:
        log.parent.mkdir(parents=True, exist_ok=True)
        log.write_text(f"the {what} process of {cfg} failed:\n{info['traceback']}")
    except OSError:
        log = None
    where = f"the traceback is in {log}" if log else f"traceback:\n{info['traceback']}"
    raise InternalError(f"{Path(cfg).name}: the {what} failed inside its process with {info['type']}: {info['message']} "
                        f"(a bug in ebussim, not in the input; {where})", log_path=log)


def start_child(ctx, target, args):
    """Start a (daemonic) child process with SIGINT/SIGTERM held until it has installed its own
    handlers (:func:`child_start`), so a Ctrl-C cannot hit it half-way through its start."""
    from ebussim.runfolder import signals_blocked

    proc = ctx.Process(target=target, args=args, daemon=True)
    with signals_blocked():
        proc.start()
    return proc


def _child(cfg: str, end_s, progress: bool, queue, parent_pid: int):
    stop = child_start(parent_pid)
    try:
        t0 = time.perf_counter()
        libsumo = start_libsumo(["-c", cfg, "--no-warnings", "true"])
        begin = libsumo.simulation.getTime()
        steps = 0
        teleports = 0
        last_print = 0.0
        while libsumo.simulation.getMinExpectedNumber() > 0:
            if end_s is not None and libsumo.simulation.getTime() >= end_s:
                break
            if stop.set or (steps % 100 == 0 and stop.check_parent()):
                break
            libsumo.simulationStep()
            steps += 1
            teleports += libsumo.simulation.getStartingTeleportNumber()
            if progress and time.perf_counter() - last_print > 0.5:
                last_print = time.perf_counter()
                t = libsumo.simulation.getTime()
                sys.stderr.write(f"\rsimulating {int(t // 3600):02d}:{int(t % 3600 // 60):02d} "
                                 f"({libsumo.vehicle.getIDCount()} vehicles, {teleports} teleports)")
                sys.stderr.flush()
        end = libsumo.simulation.getTime()
        libsumo.close()
        if progress:
            sys.stderr.write("\n")
        if stop.parent_gone:
            queue.cancel_join_thread()  # nobody reads: exit now
            return
        if stop.set:
            queue.put(("stopped", {"time_s": end, "chunks": 0}))
            return
        queue.put(("ok", (begin, end, steps, teleports, time.perf_counter() - t0)))
    except Exception as e:  # handed to the parent, which raises it as the same input error or an InternalError
        queue.put(child_failure(e))


def run_day(sumocfg, *, end_s=None, progress: bool = False, timeout_s: float = 3600.0) -> DayRun:
    """Run a scenario in libsumo in a child process until every vehicle has arrived (or ``end_s``)."""
    from ebussim.errors import RunStopped

    cfg = Path(sumocfg).resolve()
    if not cfg.is_file():
        raise SumoError(f"{cfg}: no such SUMO configuration")
    ctx = mp.get_context("spawn")  # a fresh interpreter: no libsumo state inherited
    q = ctx.Queue()
    p = start_child(ctx, _child, (str(cfg), end_s, progress, q, os.getpid()))
    status, payload = wait_for_child(q, p, timeout_s, cfg)
    p.join(timeout=30)
    if status == "stopped":
        raise RunStopped(f"simulation of {cfg.name} stopped at {clock(payload.get('time_s'))} simulated")
    if status != "ok":
        raise_child_failure(payload, cfg, cfg.parent)
    begin, end, steps, teleports, wall = payload
    return DayRun(cfg, begin, end, steps, teleports, wall)


def clock(t_s) -> str:
    """A simulation time as HH:MM (``?`` if unknown)."""
    if t_s is None or not (t_s == t_s):
        return "?"
    return f"{int(t_s // 3600):02d}:{int(t_s % 3600 // 60):02d}"


def wait_for_child(q, proc, timeout_s: float, cfg, *, grace_s: float = 20.0):
    """The child's final (status, payload): ``ok``, ``error`` (:func:`child_failure`) or ``stopped``.

    Messages ``("warning", text)`` on the way are raised as warnings here in the parent. A
    SumoError comes as soon as the child dies without a result (a killed or crashed simulation)
    instead of waiting out the timeout. A signal in the parent (KeyboardInterrupt, or
    :class:`ebussim.runfolder.Interrupted` for SIGTERM) asks the child to stop (SIGTERM: it
    flushes what it has and answers ``stopped``), waits ``grace_s`` for that, then kills it;
    the answer is returned as ``("stopped", payload)``. The child is never left running."""
    import queue
    import warnings

    deadline = time.perf_counter() + timeout_s
    try:
        while True:
            try:
                msg = q.get(timeout=0.5)
            except queue.Empty:
                if not proc.is_alive():
                    raise SumoError(f"{cfg}: the simulation process ended (exit code {proc.exitcode}) without a result; "
                                    "results flushed so far stay on disk") from None
                if time.perf_counter() > deadline:
                    raise SumoError(f"{cfg}: the simulation process gave no result within {timeout_s:g} s") from None
                continue
            if msg[0] == "warning":
                warnings.warn(msg[1], stacklevel=2)
                continue
            return msg
    except KeyboardInterrupt:
        return _stop_child(q, proc, grace_s)
    finally:
        if proc.is_alive() and proc.exitcode is None:
            proc.join(timeout=5)  # a child that sent its answer ends by itself
        if proc.is_alive():
            proc.kill()
            proc.join(timeout=5)


def _stop_child(q, proc, grace_s: float):
    import queue

    if proc.is_alive():
        proc.terminate()  # SIGTERM: the child's flag; it flushes and answers
    deadline = time.perf_counter() + grace_s
    while time.perf_counter() < deadline:
        try:
            msg = q.get(timeout=0.2)
        except queue.Empty:
            if not proc.is_alive():
                break
            continue
        except KeyboardInterrupt:  # a second Ctrl-C without our handlers: stop waiting
            break
        if msg[0] == "stopped":
            return msg
        if msg[0] in ("ok", "error"):  # it had just finished: what it sent is still what it computed
            return ("stopped", {"finished": msg})
    if proc.is_alive():
        proc.kill()
    return ("stopped", {})
