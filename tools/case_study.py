"""The reference document's case study (section 5.5-5.7) in SUMO, next to the reference's figures.

Runs ``sumo_networks/platon_case_study`` (one 5.5 km route, 10 intermediate stops, 5 buses, 18
round trips each, 120 kW at terminal 1, 30 kW overnight; see its README) through the coupled
day and prints min SOC, kWh/km, SOC drop per one-way trip, regen share and overnight charging
time beside the reference's 67 %, 1.18 kWh/km, 2.7 %, ~55 % and 2.4 h. ``--figure`` keeps the
SOC-over-the-day figure of one block (the reference's Figure 6) as a PNG.

Run: ``python tools/case_study.py [--traffic none|light|heavy] [--figure soc.png] [--out DIR]``
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import pandas as pd

from ebussim.day import simulate_day

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "sumo_networks" / "platon_case_study"

#: The reference's results (platon-d4.2, section 5.7, Figures 5 and 6).
REFERENCE = {"min_soc_pct": 67.0, "kwh_per_km": 1.18, "soc_drop_per_one_way_pct": 2.7, "regen_share_pct": 55.0,
             "overnight_h": 2.4}


def case_study(out, traffic=None, seed: int = 42) -> tuple[pd.DataFrame, object]:
    r = simulate_day(SCENARIO, out, chargers=SCENARIO / "chargers.json", traffic=traffic, seed=seed)
    t = r.trips[r.trips["complete"]]
    ours = {
        "min_soc_pct": 100.0 * r.summary["soc_min"],
        "kwh_per_km": t["energy_kwh"].sum() / t["distance_km"].sum(),
        "soc_drop_per_one_way_pct": 100.0 * t["soc_drop"].mean(),  # charging is at the terminals, outside trips
        "regen_share_pct": 100.0 * t["regen_kwh"].sum() / t["braking_kwh"].sum(),
        "overnight_h": float(r.overnight["charge_h"].mean()),
    }
    table = pd.DataFrame({"reference": REFERENCE, "ebussim (SUMO)": ours})
    table["ratio"] = table["ebussim (SUMO)"] / table["reference"]
    return table, r


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--traffic", default=None, help="background traffic (default: as built, none)")
    ap.add_argument("--seed", type=int, default=42)
    ap.add_argument("--figure", help="write block B1's SOC-over-the-day figure (Figure 6) to this PNG")
    ap.add_argument("--out", help="keep the run's tables here (default: a temporary folder)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(args.out) if args.out else Path(tmp) / "case"
        table, r = case_study(out, args.traffic, args.seed)
        if args.figure:
            from ebussim.report.day_figure import plot_soc_day
            from ebussim.simulation.coupled import read_series

            plot_soc_day(read_series(out), bus="B1", trips=r.trips, overnight=r.overnight_soc, path=args.figure,
                         title="Reference case study in SUMO: block B1 over the day (cf. Figure 6)")
    s = r.summary
    print(f"case study: {s['buses']} buses, {s['trips_complete']} of {s['trips']} one-way trips, {s['revenue_km']:.0f} km, "
          f"{s['steps']:,} SUMO steps in {s['wall_s']:.1f} s; {s['stranded']} stranded")
    print(table.to_string(float_format=lambda x: f"{x:.3f}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
