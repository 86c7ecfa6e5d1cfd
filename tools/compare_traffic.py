"""The same day with and without background traffic: what traffic does to the buses.

Runs a shipped scenario (default: Terre Haute from shapes, 2017-06-07) with ``ebussim
simulate``'s machinery at each traffic level (regenerated with one seed) and prints, per level,
the revenue trips' kWh/km (what they needed, also where a battery ran empty), trip time, halts
per km, delay at the last stop and regen share, and
the change against no traffic on the trips that completed at every level.

Run: ``python tools/compare_traffic.py [--scenario DIR] [--levels none light heavy] [--seed 7] [--end-s S]``
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import warnings
from pathlib import Path

import pandas as pd

from ebussim.day import simulate_day

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default=str(ROOT / "sumo_networks" / "terre_haute_shapes"))
    ap.add_argument("--levels", nargs="+", default=["none", "light", "heavy"])
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--end-s", type=float, default=None)
    ap.add_argument("--chargers", help="chargers JSON for the run (default: none)")
    args = ap.parse_args(argv)
    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        for level in args.levels:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                r = simulate_day(args.scenario, Path(tmp) / level, traffic=level, seed=args.seed, end_s=args.end_s,
                                 chargers=args.chargers, closure=False)
            runs[level] = r
            print(f"{level:>6}: {r.summary.get('vehicles', 0) if level != 'none' else 0} cars, "
                  f"{r.summary['steps']:,} steps in {r.summary['wall_s']:.1f} s, {r.summary['teleports']} bus teleports",
                  file=sys.stderr)
    done = None
    for r in runs.values():
        ids = set(r.trips.loc[r.trips["complete"], "trip_id"])
        done = ids if done is None else done & ids
    rows = []
    for level, r in runs.items():
        t = r.trips[r.trips["trip_id"].isin(done)]
        km = t["distance_km"].sum()
        # what the trips needed: delivered + what an empty battery could not deliver
        rows.append({"traffic": level, "cars": r.summary.get("vehicles", 0) if level != "none" else 0, "trips": len(t),
                     "kwh_per_km": t["needed_kwh"].sum() / km, "trip_time_min": t["trip_time_s"].mean() / 60.0,
                     "halts_per_km": t["halts"].sum() / km, "delay_s": t["delay_s"].mean(),
                     "late_trips": int((t["delay_s"] > 60).sum()), "regen_share": t["regen_kwh"].sum() / t["braking_kwh"].sum()})
    table = pd.DataFrame(rows)
    base = table.iloc[0]
    for c in ("kwh_per_km", "trip_time_min", "halts_per_km"):
        table[f"{c}_change_%"] = 100.0 * (table[c] / base[c] - 1.0)
    pd.set_option("display.width", 200)
    print(f"{Path(args.scenario).name}, seed {args.seed}: {len(done)} trips complete at every level")
    print(table.to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
