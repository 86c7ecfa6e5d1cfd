"""The jam check's numbers at several car flows on one scenario, to see where its bounds fall.

    PYTHONPATH=src python tools/jam_check_table.py sumo_networks/platon_case_study --cars-per-h 1300 1587 1886 2202

One hour of random trips is sized as ``--traffic heavy`` sizes it (``capacity_traffic`` at
``--target-vc``, no check), then thinned (the check's own nested, seeded subsets) to each
``--cars-per-h`` and run through :func:`ebussim.schedule.traffic.jam_check` with the scenario's
buses in the busiest bus window (:func:`~ebussim.schedule.traffic.bus_window`), after one run of
the buses alone. Printed per flow: the statistics the check judges (stuck vehicles at one look,
the 95th percentile and the maximum of the stop delays over the buses-alone run, the earlier
statistic: the largest stop delay less the largest alone, teleports, cars not arrived, delay
ratio and growth) and the reasons it would give. One sumo run at a time.
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import numpy as np


def main(argv=None):
    from lxml import etree

    from ebussim.schedule import traffic as t
    from ebussim.schedule.folder import read_scenario

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario")
    ap.add_argument("--cars-per-h", type=float, nargs="+", required=True)
    ap.add_argument("--target-vc", type=float, default=t.LEVELS["heavy"])
    ap.add_argument("--seed", type=int, default=42)
    ap.add_argument("--repeats", type=int, default=None, help="the hours the check runs (default CHECK_REPEATS)")
    ap.add_argument("--first-window", action="store_true", help="the cars from 10 min before the first departure "
                    "(the check before the busiest window), not the busiest bus window")
    a = ap.parse_args(argv)
    scen = read_scenario(a.scenario)
    trips = scen.trips
    begin_s, end_s = max(float(trips["start_s"].min()) - 600.0, 0.0), float(trips["end_s"].max())
    buses = [r for r in scen.route_files if not Path(r).name.startswith("traffic.rou")]
    with tempfile.TemporaryDirectory() as tmp:
        day = Path(tmp) / "day.rou.xml"
        t.capacity_traffic(scen.net_file, day, target_vc=a.target_vc, begin_s=begin_s, end_s=min(end_s, begin_s + t.SAMPLE_S),
                           seed=a.seed)
        root = etree.parse(str(day)).getroot()
        others = [c for c in root if c.tag != "vehicle" and isinstance(c.tag, str)]
        cars = [v for v in root.iter("vehicle") if float(v.get("depart")) < begin_s + t.SAMPLE_S]
        draw = np.random.default_rng(a.seed).random(len(cars))
        repeats = a.repeats or t.CHECK_REPEATS
        opts = dict(begin_s=begin_s, window_s=t.SAMPLE_S, seed=a.seed, bus_routes=tuple(buses), repeats=repeats,
                    additional_files=tuple(scen.additional_files))
        w = t.bus_window(buses, earliest_s=begin_s, latest_s=end_s, length_s=repeats * t.SAMPLE_S)
        if not a.first_window:
            opts.update(start_s=w["start_s"], load_s=w["load_s"])
        print(f"# {a.scenario}: sample {len(cars)} cars/h sized to v/c {a.target_vc}; check window from "
              f"{opts.get('start_s', begin_s):.0f} s ({'first' if a.first_window else 'busiest'}; busiest {w['start_s']:.0f} s, "
              f"buses loaded from {w['load_s']}), {repeats} repeats")
        base = t.jam_check(scen.net_file, [], others, Path(tmp) / "w", label="buses alone", **opts)
        print(f"# buses alone: {base['bus_stops']} stops, max delay {base['bus_delay_max_s']:.0f} s, stuck_max {base['stuck_max']}")
        print("cars/h | stuck max (at, edge) | longest standing s | leg P95/P99/max s | bus P95 s | bus incr max s | old: max - alone max s | teleports | "
              "not arrived | delay ratio | delay 1st -> last s | cpu s | reasons")
        for vph in a.cars_per_h:
            f = min(vph / len(cars), 1.0)
            keep = [v for v, u in zip(cars, draw) if u < f]
            c = t.jam_check(scen.net_file, keep, others, Path(tmp) / "w", label=f"{vph:g} cars/h", bus_base=base, **opts)
            at = c["stuck_at_s"]
            print(f"{len(keep):,} | {c['stuck_max']} ({'-' if at is None else f'{int(at // 3600):02d}:{int(at % 3600 // 60):02d}'}, "
                  f"{c['stuck_edge']}) | {c['wait_max_s']:.0f} | {c['bus_leg_p95_s']:.0f}/{c['bus_leg_p99_s']:.0f}/{c['bus_leg_max_s']:.0f} | {c['bus_delay_p95_s']:.0f} | {c['bus_delay_increase_max_s']:.0f} | "
                  f"{c['bus_delay_max_s'] - base['bus_delay_max_s']:.0f} | {c['teleports']} | {c['unfinished']} of {c['cars']} | "
                  f"{c['delay_ratio']:.2f} | {c['delay_first_s']:.0f} -> {c['delay_last_s']:.0f} | {c['cpu_s']:.1f} | "
                  f"{'; '.join(c['reasons']) or 'ok'}", flush=True)


if __name__ == "__main__":
    main()
