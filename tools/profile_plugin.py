"""Profile the energy plugin inside one libsumo run: its own time per bus-step, in a window too.

Unlike ``tools/bench_coupled.py`` (whole runs in child processes, alternated), this steps the
scenario in this process, as the session's loop does, and times every plugin step by wall clock
and by this thread's CPU time (``time.thread_time``: what the other jobs on a shared machine
disturb least). It prints, for the whole run and for the steps after ``--from-s`` (the issue's
7-9 h window on Cairns: ``--from-s 25200 --end-s 32400``), SUMO's step and the plugin's time per
step and per bus-step, and the CPU time spent writing the series (part of the plugin's; the releases
before this one wrote it in a thread beside the step loop).
``--cprofile`` adds cProfile's table of the plugin's calls (which slows them).
To compare two releases, run it alternately with each one's sources on ``PYTHONPATH``.

Run: ``python tools/profile_plugin.py [--scenario DIR|FILE] [--begin-s T] [--end-s 32400] [--from-s 25200] [--driver limit]
[--cprofile [--sort cumulative]]`` (a SUMO scenario ebussim did not build: import it first,
:func:`ebussim.schedule.foreign.import_scenario`, and give the folder's ``scenario.sumocfg``)
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default=str(ROOT / "sumo_networks" / "cairns_shapes"))
    ap.add_argument("--end-s", type=float, default=32400.0)
    ap.add_argument("--from-s", type=float, default=25200.0, help="the window's start (simulation time)")
    ap.add_argument("--driver", choices=("schedule", "limit"), default="schedule")
    ap.add_argument("--mode", choices=("full", "read"), default="full", help="read: the reading-only floor")
    ap.add_argument("--begin-s", type=float, default=None,
                    help="start SUMO at this time (its --begin), as bench_coupled.py's --begin-s")
    ap.add_argument("--cprofile", action="store_true")
    ap.add_argument("--sort", default="tottime", help="cProfile table order (tottime, cumulative)")
    ap.add_argument("--vehicle", default=None, help="catalogue bus for every bus (default: its vType)")
    args = ap.parse_args(argv)

    from ebussim.energy.kernel import KernelOptions
    from ebussim.schedule.folder import read_scenario
    from ebussim.simulation.coupled import catalogue_params
    from ebussim.simulation.pacing import PacingConfig
    from ebussim.simulation.plugin import EnergyPlugin, PluginConfig
    from ebussim.simulation.session import start_libsumo

    p = Path(args.scenario)
    cfg = p if p.is_file() else next(c for c in sorted(p.glob("*.sumocfg")) if c.name != "run.sumocfg")
    scen = read_scenario(cfg)
    veh = scen.buses
    first = veh.drop_duplicates("bus")
    names = list(first["bus"])
    index = {b: i for i, b in enumerate(names)}
    out = Path(tempfile.mkdtemp(prefix="profile_plugin_"))
    config = PluginConfig(
        bus_names=tuple(names), bus_of_vehicle={v: index[b] for v, b in zip(veh["vehicle"], veh["bus"])},
        params=catalogue_params(first, args.vehicle), options=KernelOptions(), elevation=scen.has_elevation,
        read_only=args.mode == "read", pacing=PacingConfig() if args.driver == "schedule" else None,
        unroaded_m={v: float(m) for v, m in zip(veh["vehicle"], veh["unroaded_deadhead_m"]) if m > 0})
    ls = start_libsumo(["-c", str(cfg), "--no-warnings", "true", "--no-step-log", "true", "--seed", "42",
                        "--stop-output", str(out / "stops.out.xml"), "--tripinfo-output", str(out / "tripinfo.out.xml")]
                       + ([] if args.begin_s is None else ["--begin", f"{args.begin_s:g}"]))
    plugin = EnergyPlugin(ls, config, out, ls.simulation.getDeltaT())
    import inspect

    # the releases with the writer thread have flush(wait=...) (wait=False: the loop goes on while it writes)
    flush = (lambda: plugin.flush(wait=False)) if "wait" in inspect.signature(plugin.flush).parameters else plugin.flush
    prof = None
    if args.cprofile:
        import cProfile

        prof = cProfile.Profile()
    tot = {"steps": 0, "bus_steps": 0, "sumo": 0.0, "wall": 0.0, "cpu": 0.0}
    win = dict(tot)
    cpu, wall = time.thread_time, time.perf_counter
    t = ls.simulation.getTime()
    while ls.simulation.getMinExpectedNumber() > 0 and t < args.end_s:
        s0 = wall()
        ls.simulationStep()
        s1 = wall()
        t = ls.simulation.getTime()
        arrived = ls.simulation.getArrivedIDList()
        c0, k0 = cpu(), wall()
        if prof is not None:
            prof.enable()
        plugin.step(t, arrived)
        if (tot["steps"] + 1) % plugin.chunk_steps == 0:
            flush()
        if prof is not None:
            prof.disable()
        dk, dc = wall() - k0, cpu() - c0
        for acc in (tot, win) if t > args.from_s else (tot,):
            acc["steps"] += 1
            acc["bus_steps"] += len(plugin.on_road)
            acc["sumo"] += s1 - s0
            acc["wall"] += dk
            acc["cpu"] += dc
    plugin.finish(t, 0.0)
    ls.close()
    for label, acc in (("whole run", tot), (f"after {args.from_s:.0f} s", win)):
        n, nb = max(acc["steps"], 1), max(acc["bus_steps"], 1)
        print(f"{label}: {acc['steps']:,} steps, {acc['bus_steps'] / n:.1f} buses on the road; SUMO's step "
              f"{acc['sumo'] / n * 1e6:.1f} us; plugin {acc['wall'] / n * 1e6:.1f} us a step, "
              f"{acc['wall'] / nb * 1e6:.2f} us a bus-step (CPU {acc['cpu'] / nb * 1e6:.2f})")
    print(f"series writing: {getattr(plugin.series, 'write_cpu_s', 0.0):.2f} s CPU ({args.mode}, {args.driver} driver, {cfg})")
    if prof is not None:
        import pstats

        pstats.Stats(prof).sort_stats(args.sort).print_stats(40)
    return 0


if __name__ == "__main__":
    sys.exit(main())
