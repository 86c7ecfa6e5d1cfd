"""Peak memory of a simulated day as the period grows: a part of the Cairns day, the whole day, two days.

Each case runs ``simulate_day`` on the shipped Cairns example (``sumo_networks/cairns_shapes``) in
a fresh child process (peak RSS only grows within a process), with ``DayConfig.end_s`` set to the
period's end (None: the scenario's end, the whole day). The child reports

* its own peak RSS (``resource.getrusage(RUSAGE_SELF).ru_maxrss``): the parent of the
  simulation, where the tables are computed from the series;
* the simulation child's (``RUSAGE_CHILDREN``, after it was joined): SUMO and the energy plugin;

and the series it left (rows, chunks, bytes on disk). Then, on each run folder, the table stage
alone in two more children, each from a fresh interpreter: the day's tables from the series read
chunk by chunk (``StreamedSeriesIndex``, what ``simulate_day`` does) and from the whole series
read at once (``read_series`` + ``SeriesIndex`` + ``energy_closure``, what it did before), with a
child that only imports the same modules as the floor. Peak RSS in MB (ru_maxrss is in KiB on
Linux). One simulation at a time.

Run: ``python tools/bench_memory.py [--ends 30000,54000,none,189787] [--keep DIR]``
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CAIRNS = ROOT / "sumo_networks" / "cairns_shapes"

_SIM = """
import json, resource, sys, time
from ebussim.day.run import simulate_day
t0 = time.perf_counter()
r = simulate_day(sys.argv[1], sys.argv[2], end_s=None if sys.argv[3] == "none" else float(sys.argv[3]), overwrite=True)
wall = time.perf_counter() - t0
print(json.dumps({"self_kb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss,
                  "child_kb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, "wall_s": wall}))
"""

_TABLES = """
import json, resource, sys
import pandas as pd
from ebussim.day.tables import (SeriesIndex, StreamedSeriesIndex, deadhead_table, energy_closure, record_queries,
                                stop_event_table, trip_table)
from ebussim.simulation.series import iter_series, read_series
from ebussim.vehicle import bus_parameters, get_vehicle
import pyarrow.parquet  # noqa: F401  (the floor holds the parquet reader too)
folder, how = sys.argv[1], sys.argv[2]
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
if how != "floor":
    events = pd.read_csv(f"{folder}/stop_events.csv", dtype={"bus": str, "trip_id": str, "bus_stop": str}, keep_default_na=False,
                         na_values={"arrive_s": [""], "depart_s": [""], "until_s": [""], "soc_arrive": [""], "soc_depart": [""]})
    events["trip_id"] = events["trip_id"].fillna("")
    trips = pd.read_csv(f"{folder}/trips.csv", dtype={"trip_id": str, "bus": str, "block": str})
    trips = trips.rename(columns={"scheduled_start_s": "start_s", "scheduled_end_s": "end_s"})
    blocks = pd.read_csv(f"{folder}/blocks.csv", dtype={"bus": str})
    names = list(blocks["bus"])
    soc_start = dict(zip(blocks["bus"], blocks["soc_start"]))
    params = bus_parameters([get_vehicle("solaris_urbino12_platon")] * len(names))  # closure: capacity and OCV only
    dt = 1.0
    if how == "streamed":
        index = StreamedSeriesIndex(iter_series(folder), dt, record_queries(events, trips), closure=(soc_start, params, names))
        closure = index.closure
    else:
        series = read_series(folder)
        closure = energy_closure(series, soc_start, params, names, dt)
        index = SeriesIndex(series, dt)
    tt = trip_table(events, trips, index)
    se = stop_event_table(events, index)
    dh = deadhead_table(events, index)
    out = {"trips_kwh": float(tt["needed_kwh"].sum()) if "needed_kwh" in tt else 0.0,
           "deadhead_kwh": float(dh["deadhead_kwh"].sum()),
           "closure_books_kwh": float(closure["battery_books_kwh"].sum())}
else:
    out = {}
print(json.dumps({"base_kb": base, "peak_kb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, **out}))
"""


def child(code, *args, env=None):
    r = subprocess.run([sys.executable, "-c", code, *map(str, args)], capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise SystemExit(f"child failed ({r.returncode}):\n{r.stderr[-3000:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ends", default="30000,54000,none,189787",
                    help="comma-separated end_s of the cases, 'none' = the scenario's end (default: 8:20, 15:00, the "
                         "whole day, two days = begin + 48 h; the run stops when every bus is home)")
    ap.add_argument("--scenario", default=str(CAIRNS), help="scenario folder (default the Cairns example)")
    ap.add_argument("--keep", help="keep the run folders under this folder (default: a temporary one)")
    args = ap.parse_args(argv)

    env = dict(os.environ)
    if env.get("PYTHONPATH"):
        env["PYTHONPATH"] = os.pathsep.join(str(Path(p).resolve()) for p in env["PYTHONPATH"].split(os.pathsep) if p)
    work = Path(args.keep) if args.keep else Path(tempfile.mkdtemp(prefix="bench_memory_"))
    work.mkdir(parents=True, exist_ok=True)
    mb = lambda kb: kb / 1024.0  # noqa: E731  (ru_maxrss: KiB on Linux)
    rows = []
    try:
        for end in [e.strip() for e in args.ends.split(",") if e.strip()]:
            out = work / f"run_{end}"
            t0 = time.perf_counter()
            sim = child(_SIM, args.scenario, out, end, env=env)
            files = sorted((out / "series").glob("part-*.parquet"))
            import pyarrow.parquet as pq

            n_rows = sum(pq.ParquetFile(f).metadata.num_rows for f in files)
            size_mb = sum(f.stat().st_size for f in files) / 2**20
            summary = json.loads((out / "summary.json").read_text())
            stage = {how: child(_TABLES, out, how, env=env) for how in ("floor", "streamed", "whole")}
            rows.append((end, summary.get("simulated_s"), n_rows, len(files), size_mb, sim, stage))
            print(f"end_s={end}: simulated {summary.get('simulated_s')} s, {n_rows:,} series rows in {len(files)} chunks "
                  f"({size_mb:.0f} MB on disk); run {sim['wall_s']:.0f} s; parent peak {mb(sim['self_kb']):.0f} MB, "
                  f"simulation child peak {mb(sim['child_kb']):.0f} MB; tables alone: floor {mb(stage['floor']['peak_kb']):.0f} MB, "
                  f"streamed {mb(stage['streamed']['peak_kb']):.0f} MB, whole series {mb(stage['whole']['peak_kb']):.0f} MB "
                  f"({time.perf_counter() - t0:.0f} s)", flush=True)
            same = all(abs(stage["streamed"][k] - stage["whole"][k]) <= 1e-9 * max(1.0, abs(stage["whole"][k]))
                       for k in ("trips_kwh", "deadhead_kwh", "closure_books_kwh"))
            print(f"  streamed vs whole: trips {stage['streamed']['trips_kwh']:.6f} / {stage['whole']['trips_kwh']:.6f} kWh, "
                  f"deadheads {stage['streamed']['deadhead_kwh']:.6f} / {stage['whole']['deadhead_kwh']:.6f} kWh, "
                  f"closure books {stage['streamed']['closure_books_kwh']:.6f} / {stage['whole']['closure_books_kwh']:.6f} kWh: "
                  f"{'equal to 1e-9' if same else 'DIFFERENT'}", flush=True)
        print()
        print("| end_s | simulated s | series rows | chunks | MB on disk | parent peak MB | simulation child peak MB | "
              "tables: floor / streamed / whole series MB |")
        print("|---|---|---|---|---|---|---|---|")
        for end, sim_s, n_rows, n_files, size_mb, sim, st in rows:
            print(f"| {end} | {sim_s} | {n_rows:,} | {n_files} | {size_mb:.0f} | {mb(sim['self_kb']):.0f} | "
                  f"{mb(sim['child_kb']):.0f} | {mb(st['floor']['peak_kb']):.0f} / {mb(st['streamed']['peak_kb']):.0f} / "
                  f"{mb(st['whole']['peak_kb']):.0f} |")
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
