"""A libsumo session: one SUMO simulation in its own OS process, and the one step loop.

libsumo runs one simulation per process, and a second ``libsumo.start()`` silently replaces
the running one (SUMO-NOTES). So every run here gets a child process, and starting a second
session inside a process that already runs one is a :class:`SumoError`, not a silent restart.
``import libsumo`` also points ``SUMO_HOME`` at a data-only folder, so the real home is set
before the import.

:func:`run_session` is the one way ebussim runs SUMO step by step: a :class:`SessionSpec` goes to
the child, which steps until every bus is home (or, without buses, no vehicle is left), or
``end_s``; calls the energy plugin (:mod:`ebussim.simulation.plugin`) after every step if the
spec has one; watches for gridlock (:mod:`ebussim.simulation.jam`); stops on SIGTERM or when its
parent dies; and answers with a :class:`SessionResult`. :func:`run_day` (a plain run) and
:func:`ebussim.simulation.coupled.run_coupled` (with the plugin) both use it.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import sys
import threading
import time
from dataclasses import dataclass, field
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


#: glibc's malloc on transparent huge pages in the simulation child (``glibc.malloc.hugetlb=1``, glibc >= 2.35,
#: with THP in ``madvise`` or ``always`` mode; older glibc ignores it). SUMO's network and vehicles live in
#: malloc's heap, scattered over ~100 MB on a city: with 2 MB pages its step on Bologna's first 20 min ran
#: 4-15 % faster (CPU, 6 of 6 alternated process pairs, with and without the plugin's modules imported;
#: minor page faults in the steps 2,789 -> 7; peak RSS +3 MB). A GLIBC_TUNABLES that already sets
#: ``glibc.malloc.hugetlb`` (e.g. ``=0``) is kept as it is.
SUMO_MALLOC_TUNABLE = "glibc.malloc.hugetlb=1"
_ENV_LOCK = threading.Lock()  # the parent's environment is changed while a child starts: one start at a time


def child_tunables(current: str | None) -> str:
    """GLIBC_TUNABLES for a simulation child: ``current`` with :data:`SUMO_MALLOC_TUNABLE` added,
    unless it already sets ``glibc.malloc.hugetlb``."""
    items = [x for x in (current or "").split(":") if x]
    if any(x.split("=", 1)[0] == "glibc.malloc.hugetlb" for x in items):
        return ":".join(items)
    return ":".join([*items, SUMO_MALLOC_TUNABLE])


def start_child(ctx, target, args):
    """Start a (daemonic) child process with SIGINT/SIGTERM held until it has installed its own
    handlers (:func:`child_start`), so a Ctrl-C cannot hit it half-way through its start; its
    malloc on huge pages (:data:`SUMO_MALLOC_TUNABLE`: glibc reads it only when a process starts,
    so it is in the environment the child is started with, and only there)."""
    from ebussim.runfolder import main_not_rerun, signals_blocked

    proc = ctx.Process(target=target, args=args, daemon=True)
    with _ENV_LOCK:
        saved = os.environ.get("GLIBC_TUNABLES")
        os.environ["GLIBC_TUNABLES"] = child_tunables(saved)
        try:
            with signals_blocked(), main_not_rerun():  # a caller's script without a __main__ guard is not re-run in it
                proc.start()
        finally:
            if saved is None:
                os.environ.pop("GLIBC_TUNABLES", None)
            else:
                os.environ["GLIBC_TUNABLES"] = saved
    return proc


@dataclass(frozen=True)
class SessionSpec:
    """One simulation for the child process (pickled into it).

    sumocfg : the configuration; sumo_args : SUMO's command line after ``sumo`` (``-c`` included).
    sumo_log : a file that takes SUMO's own messages (its stdout), else they pass through.
    end_s : stop at this simulation time (None: until every bus is home / no vehicle is left).
    buses : SUMO vehicle -> bus name of every bus; when given, the run ends once all have arrived.
    jam_watch : the gridlock watch's bounds (:class:`~ebussim.simulation.jam.JamWatch`), None: no watch.
    plugin : the energy plugin's :class:`~ebussim.simulation.plugin.PluginConfig` (None: SUMO alone);
        its series go to ``out_dir``.
    progress : a progress line on stderr (:class:`ebussim.progress.Progress`, phase ``simulating``:
        simulated time, buses on the road, lowest SOC, stranded); progress_end_s : the time it counts towards.
    parent_pid : the parent (the child stops when it dies).
    measure_from_s : the step loop's times (and the counts they are divided by) start at this
        simulation time; the steps before it run but are not timed (a benchmark's warm-up: the
        morning's traffic built up without the hours before it counting). None: every step.
    """

    sumocfg: str
    sumo_args: tuple
    parent_pid: int
    out_dir: str | None = None
    sumo_log: str | None = None
    end_s: float | None = None
    buses: dict = field(default_factory=dict)
    jam_watch: dict | None = None
    plugin: object = None
    progress: bool = False
    progress_end_s: float | None = None
    measure_from_s: float | None = None


@dataclass
class SessionResult:
    """What a session's child sends back on success.

    Times: ``begin_s``/``end_s`` simulated; ``wall_s`` the step loop's wall time, of which
    ``sumo_s`` inside ``simulationStep`` and ``plugin_s`` in the plugin (kernel + bookkeeping);
    ``start_s`` the wall time of starting SUMO (loading the scenario). ``teleports``: SUMO's,
    all vehicles. With the plugin: ``buses``, ``events``, ``stranded`` (:meth:`EnergyPlugin.result`),
    ``chargers`` (the charger bank's table) and ``series`` (chunk paths); without: None / empty.
    """

    begin_s: float
    end_s: float
    steps: int
    dt_s: float
    teleports: int
    wall_s: float
    start_s: float
    sumo_s: float
    plugin_s: float = 0.0
    buses: object = None
    events: object = None
    chargers: object = None
    stranded: object = None
    series: list = field(default_factory=list)
    sessions: object = None  # every charger session (ChargerBank.session_table)
    sumo_cpu_s: float = 0.0  # CPU time of the step loop's thread inside simulationStep
    plugin_cpu_s: float = 0.0  # CPU time of the step loop's thread in the plugin
    vehicles_mean: float = 0.0  # vehicles on the road, mean over every 10th step (SUMO's count after the step)
    writer_s: float = 0.0  # wall time writing the series chunks (part of plugin_s)
    writer_cpu_s: float = 0.0  # CPU time of that (part of plugin_cpu_s)
    bus_steps: int = 0  # steps booked, summed over the buses on the road (the plugin's count)
    peak_rss_mb: float = 0.0  # the child's peak resident memory [MB] (getrusage)
    # The steps and bus-steps the times above are of: all of them, or those from SessionSpec.measure_from_s on.
    timed_steps: int = 0
    timed_bus_steps: int = 0


def peak_rss_mb() -> float:
    """This process's peak resident set size [MB] (``getrusage``: kB on Linux, bytes on macOS)."""
    import resource

    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return rss / (1024.0 * 1024.0) if sys.platform == "darwin" else rss / 1024.0


def _note(ls, plugin, teleports: int) -> str:
    """The progress line's note: with the plugin, the buses on the road, the lowest SOC and the
    stranded buses; without, SUMO's vehicles and teleports."""
    if plugin is None:
        return f"{ls.vehicle.getIDCount()} vehicles, {teleports} teleports"
    return (f"{len(plugin.on_road)} buses on the road, min SOC {100 * plugin.lowest_soc():.1f} %, "
            f"{len(plugin.stranded)} stranded")


def _session_child(spec: SessionSpec, queue):
    from ebussim.progress import Progress

    stop = child_start(spec.parent_pid)  # SIGINT ignored, SIGTERM sets the flag read every step
    plugin = None
    bar = None
    try:
        t_start = time.perf_counter()
        if spec.out_dir is not None:
            Path(spec.out_dir).mkdir(parents=True, exist_ok=True)
        if spec.sumo_log is not None:
            # SUMO's own messages (loading, statistics) go to the log; stderr keeps the progress line.
            log = os.open(spec.sumo_log, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
            sys.stdout.flush()
            os.dup2(log, 1)
        ls = start_libsumo(list(spec.sumo_args))
        dt_s = ls.simulation.getDeltaT()
        begin = ls.simulation.getTime()
        if spec.plugin is not None:
            from ebussim.simulation.plugin import EnergyPlugin

            plugin = EnergyPlugin(ls, spec.plugin, spec.out_dir, dt_s)
        watch = None
        if spec.jam_watch is not None:
            from ebussim.simulation.jam import JamWatch

            watch = JamWatch(ls, dict(spec.buses), **spec.jam_watch)
        start_s = time.perf_counter() - t_start
        bus_vehicles = set(spec.buses)
        left = len(bus_vehicles) if bus_vehicles else None  # None: until no vehicle is left
        end_s = spec.end_s
        teleports = steps = 0
        plugin_s = sumo_s = plugin_cpu_s = sumo_cpu_s = 0.0
        vehicle_steps = vehicle_samples = 0
        timing = spec.measure_from_s is None  # else the sums start at measure_from_s (a benchmark's warm-up)
        timed_from = bus_steps_from = 0  # the step count and the plugin's bus-step count when timing started
        writer_from = (0.0, 0.0)
        cpu = time.thread_time  # this thread's CPU time: what the step and the plugin cost, less the machine's load
        count = ls.vehicle.getIDCount
        last_print = 0.0
        t = begin
        # Simulated time against the scenario's end (or the run's own, if earlier).
        total = min(x for x in (spec.progress_end_s, end_s, float("inf")) if x is not None)
        bar = Progress("simulating", total=None if total == float("inf") else total, unit="s",
                       quiet=not spec.progress)
        bar.start()
        t0 = time.perf_counter()
        while (left is None or left > 0) and ls.simulation.getMinExpectedNumber() > 0 and (end_s is None or t < end_s):
            if not timing and t >= spec.measure_from_s:  # the warm-up is over: the sums start here
                timing = True
                plugin_s = sumo_s = plugin_cpu_s = sumo_cpu_s = 0.0
                vehicle_steps = vehicle_samples = 0
                timed_from = steps
                if plugin is not None:
                    bus_steps_from = plugin.bus_steps
                    writer_from = (plugin.series.write_s, plugin.series.write_cpu_s)
                t0 = time.perf_counter()
            c0 = cpu()
            s0 = time.perf_counter()
            ls.simulationStep()
            sumo_s += time.perf_counter() - s0
            sumo_cpu_s += cpu() - c0
            if steps % 10 == 0:  # getIDCount costs ~3 us (Cairns): a sample every 10 steps
                vehicle_steps += count()
                vehicle_samples += 1
            steps += 1
            t = ls.simulation.getTime()
            arrived = ls.simulation.getArrivedIDList() if left is not None else ()
            if arrived:
                left -= sum(1 for v in arrived if v in bus_vehicles)
            if stop.set or (steps % 50 == 0 and stop.check_parent()):
                break
            teleports += ls.simulation.getStartingTeleportNumber()
            if watch is not None and t >= watch.next_s:
                w = watch.check(t, teleports)
                if w:
                    queue.put(("warning", w))
            k0 = time.perf_counter()
            if plugin is not None:
                c0 = cpu()
                plugin.step(t, arrived)
                if steps % plugin.chunk_steps == 0:
                    plugin.flush()
                if plugin.notices:
                    for w in plugin.notices:
                        queue.put(("warning", w))
                    plugin.notices.clear()
                plugin_cpu_s += cpu() - c0
            if spec.progress and k0 - last_print > 0.1:
                last_print = k0
                bar.update(t, note=_note(ls, plugin, teleports))
            if plugin is not None:
                plugin_s += time.perf_counter() - k0
        wall = time.perf_counter() - t0
        if stop.set:  # asked to stop (or the parent died): keep what is computed, then say where it stopped
            if plugin is not None:
                plugin.flush()
            ls.close()
            bar.close(None)  # the stop message is the line the user reads
            if stop.parent_gone:
                queue.cancel_join_thread()  # nobody reads any more: exit now
                return
            queue.put(("stopped", {"time_s": t, "chunks": len(plugin.series_files) if plugin else 0}))
            return
        bar.update(t, note=_note(ls, plugin, teleports))
        ls.close()
        result = SessionResult(begin, t, steps, dt_s, teleports, wall, start_s, sumo_s, plugin_s)
        result.sumo_cpu_s, result.plugin_cpu_s = sumo_cpu_s, plugin_cpu_s
        result.vehicles_mean = vehicle_steps / vehicle_samples if vehicle_samples else 0.0
        if not timing:  # the run ended before measure_from_s: nothing timed
            result.wall_s = result.sumo_s = result.plugin_s = result.sumo_cpu_s = result.plugin_cpu_s = 0.0
            timed_from = steps
        result.timed_steps = steps - timed_from
        if plugin is not None:
            if timing:  # the chunks written within the timed steps (the last one, written after them, is not)
                result.writer_s = plugin.series.write_s - writer_from[0]
                result.writer_cpu_s = plugin.series.write_cpu_s - writer_from[1]
            result.buses, result.events, result.stranded, result.chargers, result.sessions = plugin.finish(t, begin)
            result.series = list(plugin.series_files)
            result.bus_steps = plugin.bus_steps
            result.timed_bus_steps = plugin.bus_steps - bus_steps_from if timing else 0
            for w in plugin.notices:
                queue.put(("warning", w))
        result.peak_rss_mb = peak_rss_mb()
        bar.close()
        queue.put(("ok", result))
    except Exception as e:  # handed to the parent: the same input error, or an InternalError with the traceback
        if isinstance(e, SumoError) and plugin is not None:  # the jam watch gave up: keep what is computed
            try:
                plugin.flush()
            except Exception:
                pass
        if bar is not None:
            bar.close(None)  # no final line: the error is the one line
        queue.put(child_failure(e))


def run_session(spec: SessionSpec, *, timeout_s: float, log_dir, on_lost=None) -> tuple:
    """Run ``spec`` in a fresh child process; returns ``(status, payload)``: ``("ok", SessionResult)``
    or ``("stopped", {"time_s": ..., "chunks": ...})`` (a signal stopped it: the caller words the
    RunStopped). A failure inside the child is raised here: its input error, or an InternalError
    whose log (``log_dir/error.log``) keeps the child's traceback. A child that dies without a
    result or exceeds ``timeout_s`` is a SumoError (``on_lost(error)`` may replace it)."""
    ctx = mp.get_context("spawn")  # a fresh interpreter: no libsumo state inherited
    q = ctx.Queue()
    proc = start_child(ctx, _session_child, (spec, q))
    try:
        status, payload = wait_for_child(q, proc, timeout_s, spec.sumocfg)
    except SumoError as e:
        if on_lost is None:
            raise
        raise on_lost(e) from None
    proc.join(timeout=30)
    if status not in ("ok", "stopped"):
        raise_child_failure(payload, spec.sumocfg, log_dir)
    return status, payload


def run_day(sumocfg, *, end_s=None, progress: bool = False, timeout_s: float = 3600.0) -> DayRun:
    """Run a scenario in libsumo in a child process until every vehicle has arrived (or ``end_s``)."""
    from ebussim.errors import RunStopped

    cfg = Path(sumocfg).resolve()
    if not cfg.is_file():
        raise SumoError(f"{cfg}: no such SUMO configuration")
    spec = SessionSpec(sumocfg=str(cfg), sumo_args=("-c", str(cfg), "--no-warnings", "true"), parent_pid=os.getpid(),
                       end_s=end_s, progress=bool(progress))
    status, r = run_session(spec, timeout_s=timeout_s, log_dir=cfg.parent)
    if status == "stopped":
        raise RunStopped(f"simulation of {cfg.name} stopped at {clock(r.get('time_s'))} simulated")
    return DayRun(cfg, r.begin_s, r.end_s, r.steps, r.teleports, r.start_s + r.wall_s)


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
