"""The block-based charging model's search on simulated days: wall time, Monte-Carlo vs exact, the best plans.

    python tools/block_plan_search.py RUN [RUN ...] [--exact-time-limit-s 60] [--variants 20000] [--seed 0]

RUN: run folders of ``ebussim simulate`` of one scenario (``ebussim simulate sumo_networks/cairns_shapes
--out cairns_day/``). Prints the time to read the days (``DayDemand.from_runs``), the wall time of
``plan_charging`` and its ``search`` record (Monte-Carlo, descent and exact: status, bound, gap, the
MC-vs-exact gap), then the five cheapest plans with their cost, feasibility in ``block_soc`` and the
fast model's error against ``block_soc`` (per-bus minimum SOC), and the best plan's cost per item.
The numbers the closing note of issue 13 quotes for Terre Haute and Cairns came from this script.
"""

from __future__ import annotations

import argparse
import json
import time
import warnings

from ebussim.optimise.block_plan import BlockPlanSettings, plan_charging
from ebussim.optimise.day_input import DayDemand


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--exact-time-limit-s", type=float, default=60.0)
    ap.add_argument("--variants", type=int, default=BlockPlanSettings.variants)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--candidates", default="terminals", help="terminals or all")
    args = ap.parse_args(argv)
    t = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        demand = DayDemand.from_runs(args.runs)
    read_s = time.perf_counter() - t
    settings = BlockPlanSettings(exact_time_limit_s=args.exact_time_limit_s, variants=args.variants, seed=args.seed,
                                 candidates=args.candidates)
    t = time.perf_counter()
    result = plan_charging(demand, settings, progress=True)
    wall_s = time.perf_counter() - t
    print(json.dumps({"read_s": read_s, "plan_charging_wall_s": wall_s, "search": result.search}, indent=1, default=str))
    for p in result.plans[:5]:
        pr = p.predicted
        err = pr["model_soc_min"] - pr["soc_min"]
        print(f"{p.source:12s} {p.cost_eur_per_year:14,.0f} EUR/yr {p.investment_eur:14,.0f} EUR  feasible={p.feasible}  "
              f"battery={p.battery_kwh} power={p.power_kw} dod={p.dod} points={dict(p.points)}  "
              f"fast model - block_soc: max {100 * err.abs().max():.2f} pp, mean {100 * err.mean():+.2f} pp; "
              f"lowest SOC {pr['soc_min'].min():.3f}")
    if result.best is not None:
        print(result.best.cost_items.groupby("item")[["investment_eur", "cost_eur_per_year"]].sum().round(0))
    elif result.failing is not None:
        print(result.failing.to_string())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
