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


def start_libsumo(args):
    """Start libsumo with SUMO command-line ``args`` in this (child) process; returns the module.

    The one place ebussim starts libsumo: SUMO_HOME is set to the real home first, and a
    second start in the same process is a SumoError instead of silently replacing the first.
    """
    global _RUNNING
    from ebussim.sumo import sumo_home

    os.environ["SUMO_HOME"] = str(sumo_home())
    import libsumo

    if _RUNNING:
        raise SumoError("a libsumo simulation already runs in this process; libsumo allows one per process")
    _RUNNING = True
    libsumo.start(["sumo", *args])
    return libsumo


def _child(cfg: str, end_s, progress: bool, queue):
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
        queue.put(("ok", (begin, end, steps, teleports, time.perf_counter() - t0)))
    except Exception as e:  # handed to the parent, which raises it as a typed error
        queue.put(("error", f"{type(e).__name__}: {e}"))


def run_day(sumocfg, *, end_s=None, progress: bool = False, timeout_s: float = 3600.0) -> DayRun:
    """Run a scenario in libsumo in a child process until every vehicle has arrived (or ``end_s``)."""
    cfg = Path(sumocfg).resolve()
    if not cfg.is_file():
        raise SumoError(f"{cfg}: no such SUMO configuration")
    ctx = mp.get_context("spawn")  # a fresh interpreter: no libsumo state inherited
    q = ctx.Queue()
    p = ctx.Process(target=_child, args=(str(cfg), end_s, progress, q), daemon=True)
    p.start()
    status, payload = wait_for_child(q, p, timeout_s, cfg)
    p.join(timeout=30)
    if status != "ok":
        raise SumoError(f"{cfg}: the simulation failed: {payload}")
    begin, end, steps, teleports, wall = payload
    return DayRun(cfg, begin, end, steps, teleports, wall)


def wait_for_child(q, proc, timeout_s: float, cfg):
    """The child's (status, payload), or a SumoError as soon as it dies without one (a killed
    or crashed simulation), instead of waiting out the timeout."""
    import queue

    deadline = time.perf_counter() + timeout_s
    while True:
        try:
            return q.get(timeout=1.0)
        except queue.Empty:
            if not proc.is_alive():
                raise SumoError(f"{cfg}: the simulation process ended (exit code {proc.exitcode}) without a result; "
                                "results flushed so far stay on disk") from None
            if time.perf_counter() > deadline:
                proc.kill()
                raise SumoError(f"{cfg}: the simulation process gave no result within {timeout_s:g} s") from None
