"""Benchmark: the energy plugin's overhead on a libsumo run, on any scenario (ratios in one run).

The same scenario stepped in libsumo three ways, each in its own process, alternated ``--repeat``
times (this 2-core machine is shared and its timings wander; every figure is the median of its
runs with the spread, min-max, beside it):

* **bare**: no plugin (:func:`ebussim.simulation.coupled.run_coupled` with ``plugin=False``),
  SUMO drives at the limit;
* **reading only**: the plugin reads what it reads from SUMO and handles the stop events (and,
  under the ``schedule`` driver, paces the buses) but computes no energy (``plugin="read"``):
  the floor of any plugin on this network;
* **full**: the energy plugin on every bus every step.

Round ``k`` starts with kind ``k`` (a rotating order: no kind always runs first after the round
before), and the paired figures pair the kinds' runs of one round. Printed per run kind: the wall time of the step loop, SUMO's own step time (inside
``simulationStep``) and the plugin's own time per step and per bus-step, as wall time and as
the step loop's CPU time (``time.thread_time``: less sensitive to the other jobs on the
machine), the time writing the series chunks (part of the plugin's), the vehicles and buses on the
road (mean over the steps) and the peak RSS of the run's process (``getrusage``). Then one
whole-overhead percentage per scenario: median full wall / median bare wall - 1, with the
min-max of the paired runs' ratios, and the plugin's own time as a share of bare SUMO's step.

``--driver limit`` makes the plugin runs drive as the bare one does (SUMO at the limit), so
SUMO's step with and without the plugin is the same simulation; ``schedule`` (the default, as
``ebussim simulate``) paces the buses, so their steps differ a little too; ``both`` adds a full
run under the limit driver and prints the schedule driver's cost per step against it.

Scenarios: an ebussim scenario folder (its ``*.sumocfg``, not ``run.sumocfg``), or a ``.sumocfg``
file. A SUMO scenario ebussim did not build (no vehicle has a ``bus`` parameter) is imported first
with :func:`ebussim.schedule.foreign.import_scenario` (its buses chosen by ``--buses``, default
``vclass=bus``) into a temporary folder, and that folder is what the runs step.

``--measure-from-s T`` times only the steps from simulation time ``T`` on (each run still simulates
the steps before it, untimed): the honest way to measure a busy window, e.g. MoST's morning with its
traffic built up, without the hours before it counting (``--begin-s`` instead drops the vehicles that
departed earlier, so the window starts near empty).

Run: ``python tools/bench_coupled.py [--scenario DIR|FILE ...] [--repeat 3] [--end-s 32400] [--driver limit]
[--measure-from-s T]``
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

from ebussim.schedule.folder import read_scenario
from ebussim.simulation.coupled import run_coupled

ROOT = Path(__file__).resolve().parents[1]


def scenario_config(arg: str) -> Path:
    """The scenario's configuration: a ``.sumocfg`` as given, or the one in a scenario folder."""
    p = Path(arg)
    if p.is_file():
        return p
    every = sorted(p.glob("*.sumocfg"))
    found = [c for c in every if c.name != "run.sumocfg"] or every  # run.sumocfg: a run folder's, or a foreign scenario's own
    if not found:
        raise SystemExit(f"{p}: no .sumocfg in it (give a scenario folder or a .sumocfg file)")
    return found[0]


def runnable(cfg: Path, tmp: Path, buses: str, line_pattern: str | None) -> tuple:
    """(``cfg`` itself, False) if it has ebussim buses, else (the scenario the importer makes of it, True)."""
    if not read_scenario(cfg).buses.empty:
        return cfg, False
    try:
        from ebussim.schedule.foreign import import_scenario
    except ImportError:
        raise SystemExit(f"{cfg}: no vehicle has a 'bus' parameter and this ebussim has no importer "
                         "(ebussim.schedule.foreign); give a scenario built by ebussim") from None
    scen = import_scenario(cfg, tmp / "imported", buses=buses, line_pattern=line_pattern)
    for note in getattr(scen, "notes", ()) or ():
        print(f"  import: {note}", file=sys.stderr)
    print(f"  imported {cfg} into {scen.sumocfg} (buses: {buses}, line_pattern: {line_pattern})", file=sys.stderr)
    return Path(scen.sumocfg), True


def spread(xs) -> str:
    """median [min-max] of a few numbers."""
    return f"{statistics.median(xs):.2f} [{min(xs):.2f}-{max(xs):.2f}]"


def _row(name: str, runs: list) -> str:
    steps = runs[0].timed_steps
    us = lambda xs: [x / steps * 1e6 for x in xs]  # noqa: E731
    wall = [r.wall_s for r in runs]
    out = (f"  {name:<13} wall {spread(wall)} s; SUMO's step {spread(us([r.sumo_s for r in runs]))} us "
           f"(CPU {spread(us([r.sumo_cpu_s for r in runs]))})")
    if runs[0].timed_bus_steps:
        per_bus = lambda xs: [x / r.timed_bus_steps * 1e6 for x, r in zip(xs, runs)]  # noqa: E731
        out += (f"; plugin {spread(us([r.kernel_s for r in runs]))} us a step, "
                f"{spread(per_bus([r.kernel_s for r in runs]))} us a bus-step "
                f"(CPU {spread(per_bus([r.plugin_cpu_s for r in runs]))})")
        if any(r.writer_s for r in runs):
            out += f"; of it writing the series {spread([r.writer_s for r in runs])} s (CPU {spread([r.writer_cpu_s for r in runs])})"
    out += f"; peak RSS {spread([r.peak_rss_mb for r in runs])} MB"
    return out


#: The catalogue bus a foreign scenario's buses run as unless --vehicle names one (chosen: the reference
#: document's Table 2 bus, as the shipped city examples use).
DEFAULT_FOREIGN_VEHICLE = "solaris_urbino12_platon"


def bench(source: Path, *, repeat: int, batch_steps: int, end_s, driver: str, buses: str = "vclass=bus",
          line_pattern: str | None = None, vehicle: str | None = None, begin_s: float | None = None,
          measure_from_s: float | None = None) -> dict:
    """Alternated bare / reading-only / full runs of ``source``; prints the table and returns the medians."""
    plugin_driver = "schedule" if driver == "both" else driver
    kinds = {"bare": [], "reading only": [], f"full ({plugin_driver})": []}
    if driver == "both":
        kinds["full (limit)"] = []
    with tempfile.TemporaryDirectory() as tmp:
        cfg, imported = runnable(source, Path(tmp), buses, line_pattern)
        if imported and vehicle is None:
            vehicle = DEFAULT_FOREIGN_VEHICLE
        n_buses = read_scenario(cfg).buses["bus"].nunique()
        names = list(kinds)
        for k in range(repeat):
            # the kinds in a rotating order (round k starts with kind k), so no kind always runs first after the
            # previous round's last process (its exit, the page cache, the machine's other jobs at that moment)
            for name in names[k % len(names):] + names[:k % len(names)]:
                runs = kinds[name]
                kw = dict(end_s=end_s, batch_steps=batch_steps, vehicle_id=vehicle, measure_from_s=measure_from_s,
                          sumo_options=None if begin_s is None else {"begin": f"{begin_s:g}"})
                if name == "bare":
                    kw["plugin"] = False
                elif name == "reading only":
                    kw.update(plugin="read", driver=plugin_driver)
                else:
                    kw["driver"] = "limit" if name == "full (limit)" else plugin_driver
                runs.append(run_coupled(cfg, Path(tmp) / f"{name.split()[0]}{k}", **kw))
            print(f"  run {k + 1}/{repeat}: " + ", ".join(f"{n} {r[-1].wall_s:.2f} s" for n, r in kinds.items()),
                  file=sys.stderr, flush=True)
    bare, read, full = kinds["bare"], kinds["reading only"], kinds[f"full ({plugin_driver})"]
    steps = full[0].timed_steps
    if not steps:
        raise SystemExit(f"{source}: no step was timed (the run ended at {full[0].end_s:.0f} s, before --measure-from-s)")
    timed = (f"{steps:,} steps timed from {measure_from_s:.0f} s (after {full[0].steps - steps:,} untimed)"
             if measure_from_s is not None else f"{steps:,} steps")
    print(f"{source.parent.name}/{source.name}: {n_buses} buses; {timed} to {full[0].end_s:.0f} s; "
          f"on the road (mean) {full[0].vehicles_mean:.0f} vehicles, {full[0].timed_bus_steps / steps:.1f} buses; "
          f"{repeat} alternated runs of each, median [min-max]; batch_steps {batch_steps}"
          + (f"; buses as {vehicle}" if vehicle else ""))
    for name, runs in kinds.items():
        print(_row(name, runs))
    ratio = [f.wall_s / b.wall_s - 1 for f, b in zip(full, bare)]
    ratio_read = [r.wall_s / b.wall_s - 1 for r, b in zip(read, bare)]
    b_med = statistics.median(r.wall_s for r in bare)
    overhead = statistics.median(r.wall_s for r in full) / b_med - 1
    loop_cpu = lambda r: r.sumo_cpu_s + r.plugin_cpu_s  # noqa: E731  (the step loop's thread: SUMO's step and the plugin)
    for name, runs in kinds.items():
        if name.startswith("full"):
            d = [(f.sumo_cpu_s - b.sumo_cpu_s) / steps * 1e6 for f, b in zip(runs, bare)]
            cpu = [loop_cpu(f) / b.sumo_cpu_s - 1 for f, b in zip(runs, bare)]
            print(f"  {name}: SUMO's own step with the plugin - without (CPU, paired runs) {spread(d)} us a step"
                  + ("" if "limit" in name else " (paced buses: not quite the same simulation)")
                  + f"; overhead in CPU of the step loop {100 * statistics.median(cpu):+.1f} % "
                  f"[{100 * min(cpu):+.1f} to {100 * max(cpu):+.1f}]")
    print(f"  reading only: {100 * (statistics.median(r.wall_s for r in read) / b_med - 1):+.1f} % "
          f"(paired {100 * min(ratio_read):+.1f} to {100 * max(ratio_read):+.1f} %)")
    plugin_us = statistics.median(r.kernel_s / r.timed_bus_steps * 1e6 for r in full)
    plugin_cpu_us = statistics.median(r.plugin_cpu_s / r.timed_bus_steps * 1e6 for r in full)
    # The plugin's own time against bare SUMO's step: the part of the overhead that the machine's noise
    # between whole runs (which moves bare SUMO's step by 10-30 % here) does not hide.
    own = statistics.median(r.kernel_s for r in full) / statistics.median(r.sumo_s for r in bare)
    print(f"WHOLE OVERHEAD {source.parent.name}: {100 * overhead:+.1f} % (paired runs {100 * min(ratio):+.1f} to "
          f"{100 * max(ratio):+.1f} %); the plugin's own time {plugin_us:.2f} us a bus-step (CPU {plugin_cpu_us:.2f}), "
          f"{100 * own:.1f} % of bare SUMO's step")
    return {"overhead": overhead, "plugin_us_per_bus_step": plugin_us, "plugin_cpu_us_per_bus_step": plugin_cpu_us,
            "plugin_share_of_sumo_step": own}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", nargs="+", default=[str(ROOT / "sumo_networks" / "cairns_shapes")],
                    help="scenario folders or .sumocfg files (default: the shipped cairns_shapes)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--batch-steps", type=int, default=60)
    ap.add_argument("--end-s", type=float, default=None, help="stop at this simulation time (default: all buses home)")
    ap.add_argument("--begin-s", type=float, default=None,
                    help="start SUMO at this time (its --begin: vehicles departing earlier are not loaded; a window "
                         "of a long day, e.g. MoST's morning traffic, without simulating the hours before)")
    ap.add_argument("--measure-from-s", type=float, default=None,
                    help="time only the steps from this simulation time on; the steps before run untimed (a warm-up: "
                         "e.g. MoST's morning with its traffic built up, without the hours before it counting)")
    ap.add_argument("--driver", choices=("schedule", "limit", "both"), default="schedule",
                    help="how the buses drive in the plugin runs (default schedule, the simulation's default)")
    ap.add_argument("--buses", default="vclass=bus",
                    help="which vehicles are buses when a foreign SUMO scenario is imported (the importer's selector)")
    ap.add_argument("--line-pattern", default=None, help="the importer's line_pattern (a foreign scenario)")
    ap.add_argument("--vehicle", default=None,
                    help=f"catalogue bus for every bus (default: its vType; a foreign scenario: {DEFAULT_FOREIGN_VEHICLE})")
    args = ap.parse_args(argv)
    if args.repeat < 1:
        ap.error("--repeat: give at least 1")
    for s in args.scenario:
        bench(scenario_config(s), repeat=args.repeat, batch_steps=args.batch_steps, end_s=args.end_s, driver=args.driver,
              buses=args.buses, line_pattern=args.line_pattern, vehicle=args.vehicle, begin_s=args.begin_s,
              measure_from_s=args.measure_from_s)
    return 0


if __name__ == "__main__":
    sys.exit(main())
