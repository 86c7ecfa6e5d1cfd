"""Benchmark of the vectorised energy kernel over a full bus-day.

A bus-day is ``--steps`` one-second steps (default 65,149 s, about 18 h of service). The
day-long speed trace repeats a shipped cycle (default MANHATTAN) with a layover of
``--dwell`` seconds after each lap, during which a charger offers ``--charger-kw``. Every
bus gets the same day shifted by a different number of seconds, so buses are at different
points of the cycle in every step.

Measured, for each fleet size N in ``--buses``:

* per-step path: a Python loop calling :func:`ebussim.energy.step` once per time step for
  all N buses at once (numpy; skipped with ``--no-per-step``);
* whole-trace path: :func:`ebussim.energy.run_trace`, run in time chunks of about 1e5 bus-steps
  that chain the SOC (chunking does not change the numbers), once with each kernel
  (``EBUSSIM_KERNEL=numpy``: demand for the whole trace at once, only the SOC recursion looped
  in Python; ``compiled``: numba's fused kernel, :mod:`ebussim.energy.compiled`), alternated
  ``--repeats`` times, medians; the ratio numpy / compiled is measured in the same run, and
  every output array of the two is compared on the whole day (parity to 1e-9);
* baseline: the per-step model run for one bus at a time, extrapolated from
  ``--baseline-buses`` single-bus days (its ratio to the per-step path is the gain of
  vectorisation).

Figures are per bus-day: wall time of the whole fleet's day divided by N. Targets (issue 17):
one bus-day's compute <= 0.1 s, 100 buses <= 5 ms per bus-day, for the compiled kernel. The
compiled kernel's start cost is measured in child processes: importing ebussim.energy and the
first one-bus run_trace with numba's cache cold (a new NUMBA_CACHE_DIR: the compile a new
machine pays once) and warm (every later run).

Run: ``python tools/bench_energy.py [--steps 65149] [--buses 1,100] [--quick] [--no-per-step]``
"""

from __future__ import annotations

import argparse
import contextlib
import os
import platform
import statistics
import sys
import time

import numpy as np

import ebussim
from ebussim.energy import run_trace, step
from ebussim.trace import load_cycle
from ebussim.vehicle import bus_parameters, get_vehicle, load_catalogue

REFERENCE_S_PER_BUS_DAY = 45.0  # reference document, Octave model, CPU per bus-day
TARGET_MS_PER_BUS_DAY = 5.0  # issue 17: 100 buses together, per bus-day
TARGET_ONE_BUS_S = 0.1  # issue 17: one bus-day's compute
TARGET_BUSES = 100
DT_S = 1.0


def day_traces(n_steps, n_buses, cycle, dwell_s, charger_w):
    """Speeds (n_steps+1, N) and charger offers (n_steps, N), one shifted day per bus."""
    cyc = load_cycle(cycle)
    if not np.allclose(cyc.dt_s, DT_S):
        cyc = cyc.resample(DT_S)
    v = cyc.speed_mps
    # One lap = the cycle (it starts and ends at standstill) + the layover at the terminus.
    if v[-1] == 0:
        v = v[:-1]  # the layover's first second is the cycle's final standstill
    lap_v = np.concatenate([v, np.zeros(dwell_s)])
    lap_dwell = np.zeros(len(lap_v), bool)
    lap_dwell[len(lap_v) - dwell_s:] = True
    lap = len(lap_v)
    reps = (n_steps + 1 + lap) // lap + 1
    base_v = np.tile(lap_v, reps)
    base_dwell = np.tile(lap_dwell, reps)
    # Charger offered in steps that start and end in the layover.
    base_charger = np.where(base_dwell[:-1] & base_dwell[1:], charger_w, 0.0)
    # Shift of bus i: golden-ratio spacing spreads any number of buses over the lap.
    offsets = (np.arange(n_buses) * 0.6180339887 * lap).astype(int) % lap
    speed = np.empty((n_steps + 1, n_buses))
    charger = np.empty((n_steps, n_buses))
    for i, off in enumerate(offsets):
        speed[:, i] = base_v[off:off + n_steps + 1]
        charger[:, i] = base_charger[off:off + n_steps]
    info = dict(cycle=cyc.name, lap_s=lap, laps=n_steps / lap, km=float(np.sum(0.5 * (speed[1:, 0] + speed[:-1, 0])) * DT_S / 1000))
    return speed, charger, info


def per_step_run(params, speed, charger, n_steps, soc0):
    """The traffic-simulation loop: one kernel call per step for all buses. Returns (seconds, soc)."""
    soc = soc0.copy()
    t0 = time.perf_counter()
    for t in range(n_steps):
        r = step(params, soc, speed[t], speed[t + 1], DT_S, charger_power_w=charger[t])
        soc = r["soc"]
    return time.perf_counter() - t0, soc


def whole_trace_run(params, speed, charger, n_steps, soc0, chunk_steps, probe_step=None):
    """run_trace over the day in chunks that chain the SOC. Returns (seconds, final soc, soc after probe_step)."""
    soc = soc0.copy()
    probe = None
    t0 = time.perf_counter()
    for a in range(0, n_steps, chunk_steps):
        b = min(a + chunk_steps, n_steps)
        r = run_trace(params, speed[a:b + 1], DT_S, charger_power_w=charger[a:b], soc_start=soc)
        soc = r["soc"][-1]
        if probe_step is not None and a < probe_step <= b:
            probe = r["soc"][probe_step - a - 1].copy()
    return time.perf_counter() - t0, soc, probe


def timed(fn, repeats, long_s):
    """Median of ``repeats`` runs of fn() -> (seconds, *rest); a single run if the first takes > long_s."""
    first = fn()
    times = [first[0]]
    if first[0] < long_s:
        times += [fn()[0] for _ in range(repeats - 1)]
    return statistics.median(times), len(times), first


def row(label, n, timed_steps, n_steps, seconds, runs, baseline_ms=None, note=""):
    ms_day = seconds * (n_steps / timed_steps) / n * 1000.0
    cols = [
        f"{label:<10}", f"{n:>5}", f"{timed_steps:>7,}", f"{runs:>2}", f"{seconds:>8.3f}",
        f"{n * timed_steps / seconds:>12,.0f}", f"{ms_day:>10.2f}", f"{REFERENCE_S_PER_BUS_DAY * 1000 / ms_day:>9,.0f}x",
    ]
    cols.append(f"{baseline_ms:>10.2f}" if baseline_ms else f"{'':>10}")
    cols.append(f"{baseline_ms / ms_day:>8.1f}x" if baseline_ms else f"{'':>9}")
    print("  ".join(cols) + (f"  {note}" if note else ""), flush=True)
    return ms_day


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--steps", type=int, default=65149, help="one-second steps in a bus-day (default 65149)")
    ap.add_argument("--buses", default="1,100", help="comma-separated fleet sizes (default 1,100)")
    ap.add_argument("--quick", action="store_true", help="time 1/10 of the day, one repeat, one baseline bus (smoke test)")
    ap.add_argument("--repeats", type=int, default=3, help="repeats for the median where a run is short (default 3)")
    ap.add_argument("--long", type=float, default=8.0, help="runs longer than this [s] are not repeated (default 8)")
    ap.add_argument("--per-step-budget", type=float, default=2.2e7,
                    help="bus-steps timed per per-step run; larger fleets time a fraction of the day and extrapolate (default 2.2e7)")
    ap.add_argument("--baseline-buses", type=int, default=3, help="single-bus days timed for the one-bus-at-a-time baseline (default 3)")
    ap.add_argument("--cycle", default="MANHATTAN", help="shipped cycle repeated over the day (default MANHATTAN)")
    ap.add_argument("--dwell", type=int, default=300, help="layover after each lap [s] (default 300)")
    ap.add_argument("--charger-kw", type=float, default=50.0, help="charger power offered during layovers [kW] (default 50)")
    ap.add_argument("--vehicle", default="solaris_urbino12_platon", help="catalogue vehicle of every bus")
    ap.add_argument("--no-mixed", action="store_true", help="skip the extra mixed-catalogue fleet row")
    ap.add_argument("--no-per-step", action="store_true", help="skip the per-step path (numpy step() once per step)")
    ap.add_argument("--no-start-cost", action="store_true", help="skip the start-cost child processes")
    args = ap.parse_args(argv)

    n_steps = args.steps
    fleet = sorted({int(x) for x in args.buses.split(",") if x.strip()})
    repeats = 1 if args.quick else max(1, args.repeats)
    n_baseline = 1 if args.quick else max(1, args.baseline_buses)
    quick_steps = max(1, n_steps // 10) if args.quick else n_steps  # --quick times a tenth of the day

    n_max = max(fleet)
    speed_all, charger_all, info = day_traces(n_steps, n_max, args.cycle, args.dwell, args.charger_kw * 1000.0)
    veh = get_vehicle(args.vehicle)

    print(f"ebussim {ebussim.__version__ if hasattr(ebussim, '__version__') else ''} energy kernel benchmark")
    print(f"python {platform.python_version()}, numpy {np.__version__}, {os.cpu_count()} cpu(s), {platform.machine()}, "
          f"OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE', '(unset)')}")
    print(f"bus-day: {n_steps:,} steps of {DT_S:g} s = {info['cycle']} ({info['lap_s'] - args.dwell} s) + {args.dwell} s layover, "
          f"{info['laps']:.1f} laps, {info['km']:.0f} km; charger {args.charger_kw:g} kW at layovers; vehicle {args.vehicle}; "
          f"each bus shifted along the lap")
    print(f"reference: {REFERENCE_S_PER_BUS_DAY:g} s CPU per bus-day (Octave model); "
          f"targets: one bus-day <= {TARGET_ONE_BUS_S:g} s, <= {TARGET_MS_PER_BUS_DAY:g} ms per bus-day with {TARGET_BUSES} buses together")
    if args.quick:
        print("--quick: per-step and baseline runs time a fraction of the day and extrapolate; one repeat")
    print()

    baseline_ms = None
    if not args.no_per_step:
        # Baseline: one bus at a time, the same per-step model. Buses spread over the largest fleet.
        picks = np.unique(np.linspace(0, n_max - 1, n_baseline).astype(int))
        base_times = []
        for i in picks:
            p1 = veh.bus_parameters()
            sp = np.ascontiguousarray(speed_all[:, i:i + 1])
            ch = np.ascontiguousarray(charger_all[:, i:i + 1])
            per_step_run(p1, sp, ch, min(200, n_steps), np.ones(1))  # warm-up
            sec, _, _ = timed(lambda: per_step_run(p1, sp, ch, quick_steps, np.ones(1)), 1, 0.0)
            base_times.append(sec * n_steps / quick_steps)
        baseline_ms = statistics.median(base_times) * 1000.0  # per bus-day, one bus at a time
        print(f"baseline (one bus at a time, per-step path): {baseline_ms:.1f} ms per bus-day, median of "
              f"{len(picks)} single-bus day(s) (bus {', '.join(str(int(i)) for i in picks)})"
              + (f", each timed over {quick_steps:,} steps and extrapolated" if quick_steps < n_steps else ""))
        print("  speedup = this / ms per bus-day of the vectorised run (N buses in one call per step)")
        print()

    print("path: per-step = step() once per step (numpy); numpy / compiled = run_trace with EBUSSIM_KERNEL=numpy / compiled")
    header = ["path      ", "    N", "  steps", " R", "  wall s", " bus-steps/s", " ms/bus-day", "  vs 45 s", "baseline ms", " speedup"]
    print("  ".join(header))
    print("  ".join("-" * len(h) for h in header))

    results = {}
    checks = []
    fleets = [(n, False) for n in fleet]
    if not args.no_mixed and TARGET_BUSES in fleet:
        fleets.append((TARGET_BUSES, True))
    for n, mixed in fleets:
        if mixed:
            cat = load_catalogue()
            ids = list(cat.ids)
            params = bus_parameters([cat.get(ids[i % len(ids)]) for i in range(n)])
            tag = "mixed"
        else:
            params = bus_parameters([veh] * n)
            tag = ""
        speed = np.ascontiguousarray(speed_all[:, :n])
        charger = np.ascontiguousarray(charger_all[:, :n])
        soc0 = np.ones(n)
        star = "*" if mixed else ""

        timed_steps = int(min(quick_steps, max(1000, args.per_step_budget // n)))
        if not args.no_per_step:
            per_step_run(params, speed, charger, min(200, n_steps), soc0)  # warm-up
            sec, runs, _ = timed(lambda: per_step_run(params, speed, charger, timed_steps, soc0), repeats, args.long)
            note = f"timed {timed_steps:,} of {n_steps:,} steps, extrapolated" if timed_steps < n_steps else ""
            if mixed:
                note = f"* mixed fleet of the {len(ids)} catalogue vehicles" + ("; " + note if note else "")
            results[("per-step", n, tag)] = row("per-step" + star, n, timed_steps, n_steps, sec, runs,
                                                None if mixed else baseline_ms, note)

        # Chunks of about 1e5 bus-steps keep each (T, N) array in cache (800 kB).
        chunk = max(100, 100_000 // n)
        times = {k: [] for k in KERNELS}
        for k in KERNELS:  # warm-up (and, for compiled, the cache load)
            with kernel(k):
                whole_trace_run(params, speed, charger, min(2 * chunk, n_steps), soc0, chunk)
        for _ in range(repeats):  # alternated: numpy, compiled, numpy, compiled, ...
            for k in KERNELS:
                with kernel(k):
                    times[k].append(whole_trace_run(params, speed, charger, quick_steps, soc0, chunk)[0])
        note = f"in chunks of {chunk:,} steps" if chunk < quick_steps else ""
        if quick_steps < n_steps:
            note = f"timed {quick_steps:,} of {n_steps:,} steps, extrapolated" + ("; " + note if note else "")
        for k in KERNELS:
            ms = row(f"{k}{star}", n, quick_steps, n_steps, statistics.median(times[k]), repeats,
                     None if mixed else baseline_ms, note)
            results[(k, n, tag)] = ms
        ratios = [a / b for a, b in zip(times["numpy"], times["compiled"])]
        print(f"{'':<10}  numpy / compiled, same run: median {statistics.median(ratios):.1f}x "
              f"(runs {', '.join(f'{r:.1f}' for r in ratios)})", flush=True)
        checks.append((n, tag, parity(params, speed[:quick_steps + 1], charger[:quick_steps], soc0, chunk)))

    print()
    for n, tag, (worst_key, worst) in checks:
        print(f"parity N={n}{' ' + tag if tag else ''}: every run_trace output, compiled vs numpy, over the day: "
              f"max |diff| / max(1, |numpy|) = {worst:.1e} ({worst_key}) -> {'PASS' if worst <= 1e-9 else 'FAIL'} (<= 1e-9)")
    one = results.get(("compiled", 1, ""))
    if one is not None:
        print(f"target: one bus-day's compute, compiled: {one / 1000:.4f} s vs <= {TARGET_ONE_BUS_S:g} s: "
              f"{'PASS' if one / 1000 <= TARGET_ONE_BUS_S else 'MISS'} (numpy: {results[('numpy', 1, '')] / 1000:.3f} s)")
    fleet_ms = results.get(("compiled", TARGET_BUSES, ""))
    if fleet_ms is not None:
        print(f"target: {TARGET_BUSES} buses, compiled: {fleet_ms:.2f} ms per bus-day vs <= {TARGET_MS_PER_BUS_DAY:g} ms: "
              f"{'PASS' if fleet_ms <= TARGET_MS_PER_BUS_DAY else 'MISS'} (numpy: {results[('numpy', TARGET_BUSES, '')]:.2f} ms)")
    if not args.no_start_cost:
        print()
        start_cost(args.vehicle)
    return 0


KERNELS = ("numpy", "compiled")


@contextlib.contextmanager
def kernel(name):
    """EBUSSIM_KERNEL=name for the block (run_trace reads it on every call)."""
    old = os.environ.get("EBUSSIM_KERNEL")
    os.environ["EBUSSIM_KERNEL"] = name
    try:
        yield
    finally:
        if old is None:
            del os.environ["EBUSSIM_KERNEL"]
        else:
            os.environ["EBUSSIM_KERNEL"] = old


def parity(params, speed, charger, soc0, chunk):
    """Worst (key, max |compiled - numpy| / max(1, |numpy|)) over every output of the chunked day."""
    worst = ("", 0.0)
    soc = {k: soc0.copy() for k in KERNELS}
    n_steps = len(speed) - 1
    for a in range(0, n_steps, chunk):
        b = min(a + chunk, n_steps)
        out = {}
        for k in KERNELS:
            with kernel(k):
                out[k] = run_trace(params, speed[a:b + 1], DT_S, charger_power_w=charger[a:b], soc_start=soc[k])
            soc[k] = out[k]["soc"][-1]
        if set(out["numpy"]) != set(out["compiled"]):
            return ("keys differ", float("inf"))
        for key, ref in out["numpy"].items():
            d = float(np.max(np.abs(out["compiled"][key] - ref) / np.maximum(1.0, np.abs(ref))))
            if d > worst[1] or not worst[0]:
                worst = (key, max(d, worst[1]))
    return worst


_START_CODE = """
import time
t0 = time.perf_counter()
import numpy as np
from ebussim.energy import run_trace
from ebussim.energy.kernel import kernel_name
from ebussim.vehicle import get_vehicle
p = get_vehicle({vehicle!r}).bus_parameters()
t1 = time.perf_counter()
run_trace(p, np.linspace(0.0, 10.0, 101), 1.0)
t2 = time.perf_counter()
print(kernel_name(), t1 - t0, t2 - t1)
"""


def start_cost(vehicle, repeats=3):
    """The compiled kernel's start in child processes: cold cache (compile), warm cache, numpy."""
    import subprocess
    import tempfile

    code = _START_CODE.format(vehicle=vehicle)

    def child(env_extra):
        env = {**os.environ, **env_extra}
        r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
        name, imp, first = r.stdout.split()
        return name, float(imp), float(first)

    with tempfile.TemporaryDirectory() as cold_dir:
        cold = child({"EBUSSIM_KERNEL": "compiled", "NUMBA_CACHE_DIR": cold_dir})
        warm, plain = [], []
        for _ in range(repeats):  # alternated
            warm.append(child({"EBUSSIM_KERNEL": "compiled", "NUMBA_CACHE_DIR": cold_dir}))
            plain.append(child({"EBUSSIM_KERNEL": "numpy"}))
    med = lambda rows, i: statistics.median(r[i] for r in rows)  # noqa: E731
    print("start cost in a child process (import ebussim.energy + a catalogue bus, then the first 100-step run_trace):")
    print(f"  compiled, numba cache cold (the one-time compile): import {cold[1]:.3f} s, first run_trace {cold[2]:.3f} s")
    print(f"  compiled, cache warm (median of {repeats}): import {med(warm, 1):.3f} s, first run_trace {med(warm, 2):.3f} s "
          "(numba's import and the cache load)")
    print(f"  numpy (median of {repeats}): import {med(plain, 1):.3f} s, first run_trace {med(plain, 2):.3f} s")


if __name__ == "__main__":
    sys.exit(main())
