"""The closed loop's README table: plan on a simulated day, verify in traffic, feed back (issue 13, "What it must show").

For each network (default: the shipped Terre Haute and Cairns examples) this

1. simulates its day (depot charging only, the scenario's defaults) into ``OUT/<net>/base`` through
   :func:`ebussim.day.batch.run_many` (a complete run there is reused);
2. runs the closed loop on it, :func:`ebussim.optimise.closed_loop.optimise_day` (what
   ``ebussim optimise OUT/<net>/base/base --verify K --rounds R`` runs), timing it;
3. simulates a naive baseline (a charger at every candidate terminal, as many points as buses stood
   there at once (at most the model's max_points), the largest pole power and the largest battery) and,
   unless the loop already simulated a cheaper plan that failed, a cheaper plan (the answer's stations
   with the next smaller battery, then the one below, until one fails), each priced by the same cost
   model (:func:`ebussim.optimise.block_plan.price_plan`);
4. where no network needed a second round, runs the loop again on the first one with ``quantile="median"``
   (a model that plans with typical segment energies instead of their P95), to show rounds of feedback;
5. runs the loop once more on the first network with ``scheduler=`` a Dask ``LocalCluster`` (2 workers)
   and checks it gives the same answer as the pool.

Then it prints the tables (markdown) and the commands. Run:
``python tools/closed_loop_table.py [--out /tmp/closed_loop] [--networks terre_haute_shapes cairns_shapes]``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
import warnings
from pathlib import Path


ROOT = Path(__file__).resolve().parents[1]


def base_run(net: str, out: Path, workers: int) -> Path:
    from ebussim.day import DayConfig
    from ebussim.day.batch import Job, run_many

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # depot charging only: buses run empty, which is the point
        b = run_many([Job("base", str(ROOT / "sumo_networks" / net), DayConfig())], out / net / "base", workers=workers)
    if b.failed:
        raise SystemExit(f"{net}: the base day failed: {b.table['message'].iloc[0]}")
    return out / net / "base" / "base"


def price(demand, settings, stop_points: dict, power_kw: float, battery_kwh: float, source: str):
    """A hand-made plan priced and walked by the block model (its cheapest DoD option the walk passes)."""
    from ebussim.optimise.block_plan import price_plan

    return price_plan(demand, settings, stop_points, power_kw, battery_kwh, source)


def one_network(net: str, out: Path, args) -> dict:
    from ebussim.optimise.block_plan import candidate_table
    from ebussim.optimise.closed_loop import ClosedLoopSettings, optimise_day
    from ebussim.optimise.day_input import DayDemand
    from ebussim.optimise.verify import verify_plans

    base = base_run(net, out, args.workers)
    seeds = args.seeds_of(net)
    settings = ClosedLoopSettings(verify=args.verify, rounds=args.rounds, seeds=seeds, workers=args.workers,
                                  progress=not args.quiet)
    t0 = time.perf_counter()
    loop = optimise_day([base], settings, out / net / "loop", overwrite=True, on_round=lambda r: print(f"{net}: {r}"))
    wall = time.perf_counter() - t0
    demand = DayDemand.from_runs(base)
    ps = settings.plan_settings()
    cands = candidate_table(demand, ps.candidates, ps.max_candidates)
    power = max(ps.power_kw_options)
    battery = max(ps.battery_grid(demand.fleet["battery_kwh"].to_numpy(float)))
    naive = price(demand, ps, {r.stop_id: min(max(r.max_concurrent, 1), ps.max_points) for r in cands.itertuples()},
                  power, battery, "naive: every terminal, largest battery")
    extra = [("naive", naive)]
    cheaper_failing = None
    if len(loop.plans):
        fails = loop.plans[~loop.plans["passes"].astype(bool)]
        if loop.answer_row is not None:
            fails = fails[fails["cost_eur_per_year"] < loop.answer_row["cost_eur_per_year"]]
        if len(fails):
            cheaper_failing = fails.sort_values("cost_eur_per_year").iloc[0].to_dict()
    tries = []
    if cheaper_failing is None and loop.answer is not None:
        a = loop.answer
        grid = sorted(ps.battery_grid(demand.fleet["battery_kwh"].to_numpy(float)))
        b0 = max(a.battery_kwh.values())
        smaller = [b for b in grid if b < b0][::-1][:3]
        pts = {s.id: s.points for s in a.layout.stations}
        tries = [(f"cheaper_{b:g}", price(demand, ps, pts, a.power_kw, b, f"the answer's stations, {b:g} kWh")) for b in smaller]
    for name, plan in extra + tries:
        v = verify_plans(base, [plan], out / net / "extra", names=[name], seeds=seeds, workers=args.workers,
                         progress=not args.quiet)
        row = v.plans.iloc[0].to_dict()
        row["plan"] = name
        if name == "naive":
            naive_row = row
        elif cheaper_failing is None and not row["passes"]:
            cheaper_failing = row
            break
        else:
            row["note"] = "passes in traffic although the model finds it infeasible"
            print(f"{net}: {name} passes in traffic")
    return {"net": net, "base": str(base), "loop": loop, "wall_s": wall, "naive": naive_row,
            "cheaper_failing": cheaper_failing, "demand_runs": 1}


def fmt_eur(x) -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f"{x:,.0f}"


def plan_line(net, label, r) -> str:
    return (f"| {net} | {label} | {r.get('n_stations', '-')} ({r.get('points', '-')} points, {r.get('power_kw', '-')} kW) | "
            f"{r.get('battery_kwh', float('nan')):g} | {fmt_eur(r.get('investment_eur'))} | {fmt_eur(r.get('cost_eur_per_year'))} | "
            f"{r.get('buses_below_reserve', '-')} | {100 * r.get('soc_min', float('nan')):.1f} % | {r.get('share_text', '-')} | "
            f"{r.get('block_energy_p95_kwh', float('nan')):.0f} |")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default="/tmp/closed_loop", help="folder for the days and loops (default /tmp/closed_loop)")
    p.add_argument("--networks", nargs="+", default=["terre_haute_shapes", "cairns_shapes"])
    p.add_argument("--verify", type=int, default=3)
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--seeds", nargs="+", default=["terre_haute_shapes=3", "cairns_shapes=1"],
                   help="seeds per network as NET=N (default terre_haute_shapes=3 cairns_shapes=1; others 1)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--no-dask", action="store_true", help="skip the Dask LocalCluster comparison")
    p.add_argument("--quiet", action="store_true")
    args = p.parse_args(argv)
    per = dict(x.split("=", 1) for x in args.seeds)
    args.seeds_of = lambda net: int(per.get(net, 1))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    from ebussim.optimise.closed_loop import ClosedLoopSettings, optimise_day

    results = [one_network(n, out, args) for n in args.networks]
    first = results[0]
    # rounds of feedback: a network whose first round failed, else the first with the median model
    fb = next((r for r in results if len(r["loop"].rounds) > 1), None)
    fb_how = "as above"
    if fb is None:
        s = ClosedLoopSettings(verify=1, rounds=args.rounds, seeds=1, workers=args.workers, quantile="median",
                               progress=not args.quiet)
        t0 = time.perf_counter()
        loop = optimise_day([first["base"]], s, out / first["net"] / "loop_median", overwrite=True)
        fb = {"net": first["net"], "loop": loop, "wall_s": time.perf_counter() - t0}
        fb_how = "--quantile median --verify 1"
    dask = None
    if not args.no_dask:
        from dask.distributed import LocalCluster

        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
            s = ClosedLoopSettings(verify=args.verify, rounds=args.rounds, seeds=args.seeds_of(first["net"]),
                                   workers=args.workers, scheduler=cluster.scheduler_address, progress=not args.quiet)
            t0 = time.perf_counter()
            loop = optimise_day([first["base"]], s, out / first["net"] / "loop_dask", overwrite=True)
            dask = {"loop": loop, "wall_s": time.perf_counter() - t0}
        a, b = first["loop"], dask["loop"]
        cols = ["plan", "stations", "battery_kwh", "cost_eur_per_year", "passes", "buses_below_reserve", "soc_min"]
        dask["same"] = bool(a.plans[cols].equals(b.plans[cols]))

    print("\n## The closed loop (measured by `python tools/closed_loop_table.py`)\n")
    print("| network | plan | stations | battery kWh | investment EUR | EUR/year | buses below reserve in traffic | "
          "min SOC in traffic | runs with a bus below the reserve | P95 block energy kWh |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in results:
        loop, net = r["loop"], r["net"]
        print(plan_line(net, "naive baseline (every terminal, largest battery)", r["naive"]))
        if r["cheaper_failing"] is not None:
            print(plan_line(net, "cheaper plan", r["cheaper_failing"]))
        fr = loop.plans[loop.plans["plan"] == "r1_p1"]
        if len(fr) and (loop.answer_row is None or loop.answer_row["plan"] != "r1_p1"):
            print(plan_line(net, "first-round model answer", fr.iloc[0].to_dict()))
        if loop.answer_row is not None:
            print(plan_line(net, f"**verified answer** ({loop.answer_row['plan']})", loop.answer_row))
        else:
            print(f"| {net} | no plan passes | | | | | | | | |")
    print("\n| network | stations of the answer (stop id: name) | loop wall time | rounds | first-round vs verified |")
    print("|---|---|---|---|---|")
    for r in results:
        loop = r["loop"]
        st = loop.stations
        names = "; ".join(f"{x.stop_id}: {x.name} ({x.power_kw:g} kW x {x.points})" for x in st.itertuples()) if st is not None else "-"
        s = loop.summary
        gap = s.get("first_round_cost_gap_eur_per_year")
        print(f"| {r['net']} | {names} | {s['wall_s']:.0f} s ({s['plan_wall_s']:.0f} s planning, "
              f"{s['simulation_wall_s']:.0f} s simulating) | {s['rounds']} | "
              f"{'same plan' if gap == 0 else (fmt_eur(gap) + ' EUR/year apart' if gap is not None else '-')} |")
    print(f"\nFeedback rounds ({fb['net']}, {fb_how}):\n")
    print("| round | model's cheapest plan | EUR/year | buses below reserve | shortfall kWh | model error mean abs pp | most optimistic pp | note |")
    print("|---|---|---|---|---|---|---|---|")
    for x in fb["loop"].rounds.to_dict("records"):
        print(f"| {x['round']} | {x.get('cheapest_stations', '-')}, {x.get('cheapest_battery_kwh', float('nan')):g} kWh | "
              f"{fmt_eur(x.get('cheapest_cost_eur_per_year'))} | {x.get('cheapest_buses_below_reserve', '-')} | "
              f"{x.get('cheapest_shortfall_kwh', float('nan')):.1f} | {x.get('cheapest_model_error_pp_mean_abs', float('nan')):.2f} | "
              f"{x.get('cheapest_model_error_pp_max', float('nan')):+.2f} | {x.get('note', '')} |")
    if dask is not None:
        print(f"\nDask LocalCluster (2 workers) on {first['net']}: same plans and verification as the pool: {dask['same']}; "
              f"{dask['wall_s']:.0f} s against {first['wall_s']:.0f} s on the pool")
    print("\nCommands (what the tool runs):")
    for r in results:
        print(f"  ebussim simulate sumo_networks/{r['net']} --out {r['base']}")
        print(f"  ebussim optimise {r['base']} --out {out / r['net'] / 'loop'} --verify {args.verify} --rounds {args.rounds} "
              f"--seeds {args.seeds_of(r['net'])} --workers {args.workers}")
    summary = {r["net"]: {"answer": r["loop"].summary.get("answer"), "rounds": r["loop"].summary["rounds"],
                          "wall_s": r["wall_s"], "naive": {k: r["naive"].get(k) for k in ("cost_eur_per_year", "buses_below_reserve")},
                          "cheaper_failing": None if r["cheaper_failing"] is None else
                          {k: r["cheaper_failing"].get(k) for k in ("plan", "cost_eur_per_year", "buses_below_reserve")}}
               for r in results}
    (out / "closed_loop_table.json").write_text(json.dumps(summary, indent=1, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())
