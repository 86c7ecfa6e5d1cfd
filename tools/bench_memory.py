"""Peak memory of a simulated day as the period grows: a part of the Cairns day, the whole day, two days.

Each case runs ``simulate_day`` on the shipped Cairns example (``sumo_networks/cairns_shapes``) in
a fresh child process (peak RSS only grows within a process), with ``DayConfig.end_s`` set to the
period's end (None: the scenario's end, the whole day). The case ``2days`` runs a two-day copy of
the scenario (:func:`two_day_copy`: every bus's vehicle, trip and block again 86,400 s later,
the same buses, so each battery carries on into the second day with no overnight charge, and the
background traffic again) to its end. The child reports

* its own peak RSS (``resource.getrusage(RUSAGE_SELF).ru_maxrss``): the parent of the
  simulation, where the tables are computed from the series;
* the simulation child's (``RUSAGE_CHILDREN``, after it was joined): SUMO and the energy plugin;

and the series it left (rows, chunks, bytes on disk). Then, on each run folder, the table stage
alone in two more children, each from a fresh interpreter: the day's tables from the series read
chunk by chunk (``StreamedSeriesIndex``, what ``simulate_day`` does) and from the whole series
read at once (``read_series`` + ``SeriesIndex`` + ``energy_closure``, what it did before), with a
child that only imports the same modules as the floor. Peak RSS in MB (ru_maxrss is in KiB on
Linux). One simulation at a time.

Run: ``python tools/bench_memory.py [--ends 30000,54000,none,2days] [--keep DIR]``
"""

from __future__ import annotations

import argparse
import copy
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
DAY_S = 86400.0


def two_day_copy(src: Path, dest: Path) -> Path:
    """A copy of the scenario folder ``src`` in ``dest`` whose timetable runs twice, the second day
    86,400 s after the first: each vehicle of the route files again (id + ``_d2``, departure and stop
    ``until`` + 1 day, ``tripId`` + ``_d2``; a bus's ``bus`` parameter kept, so it is the same
    battery), the trips and blocks tables likewise, the configuration's end + 1 day. Returns the
    copy's sumocfg. The second day's vehicles follow the first day's in each route file, so the files
    stay sorted by departure (every first-day departure is before the second day's first)."""
    from lxml import etree

    from ebussim.schedule.folder import read_scenario

    shutil.copytree(src, dest)
    scenario = read_scenario(dest)  # the one reader of a scenario folder: its sumocfg and route files
    cfg = scenario.sumocfg
    root = etree.parse(str(cfg))
    end = root.find("time/end")
    if end is not None:
        end.set("value", f"{float(end.get('value')) + DAY_S:g}")
    root.write(str(cfg), xml_declaration=True, encoding="UTF-8")
    shift = lambda v: f"{float(v) + DAY_S:g}"  # noqa: E731
    for path in scenario.route_files:
        tree = etree.parse(str(path))
        top = tree.getroot()
        for veh in [el for el in top if el.tag in ("vehicle", "trip")]:
            again = copy.deepcopy(veh)
            again.set("id", veh.get("id") + "_d2")
            again.set("depart", shift(veh.get("depart")))
            for st in again.iter("stop"):
                if st.get("until") is not None:
                    st.set("until", shift(st.get("until")))
                if st.get("tripId"):
                    st.set("tripId", st.get("tripId") + "_d2")
            top.append(again)
        tree.write(str(path), xml_declaration=True, encoding="UTF-8")
    import pandas as pd

    for table, keys, times in (("trips.csv", ("trip_id", "block"), ("start_s", "end_s")),
                               ("blocks.csv", ("block",), ("depart_s", "first_departure_s", "last_arrival_s"))):
        path = dest / table
        if not path.is_file():
            continue
        df = pd.read_csv(path, dtype=str, keep_default_na=False)
        again = df.copy()
        for k in keys:
            again[k] = again[k] + "_d2"
        for t in times:
            again[t] = (pd.to_numeric(again[t]) + DAY_S).map(repr)
        pd.concat([df, again], ignore_index=True).to_csv(path, index=False)
    return cfg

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
    ap.add_argument("--ends", default="30000,54000,none,2days",
                    help="comma-separated end_s of the cases, 'none' = the scenario's end, '2days' = the end of a two-day "
                         "copy of the scenario (default: 8:20, 15:00, the whole day, two days)")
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
            scenario = args.scenario
            if end == "2days":
                scenario = two_day_copy(Path(args.scenario), work / "two_days")
            sim = child(_SIM, scenario, out, "none" if end == "2days" else end, env=env)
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
