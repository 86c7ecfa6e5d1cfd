"""The closed loop: simulated days -> block-based plan -> verification in traffic -> feedback (:func:`optimise_day`).

What ``ebussim optimise RUN [RUN ...] --verify K`` runs (issue 13, items 3, 4 and 6):

1. The base runs (complete ``simulate`` folders of one scenario; the first is *the* base run). With
   ``seeds`` N > 1 the first is simulated again with seeds 1 .. N-1 (:func:`~ebussim.optimise.verify.seed_configs`,
   through :func:`ebussim.day.batch.run_many`) and those days join the model's input, so the segment
   energies' P95 spans traffic seeds.
2. Round r: :func:`ebussim.optimise.block_plan.plan_charging` on the
   :class:`~ebussim.optimise.day_input.DayDemand` of those runs, with a per-bus ``reserve_margin``
   (none in round 1); the K cheapest distinct plans the model finds feasible are simulated over the
   same N seeds (:func:`~ebussim.optimise.verify.verify_plans`). The answer is the cheapest that
   passes: no bus below the reserve in any run.
3. If none passes, feedback: the round's verification runs join the DayDemand (their real dwells with
   the chargers present, their real energies with the plan's battery), and every bus that fell below
   the reserve gets a reserve margin equal to the model's observed error on it, the predicted minus
   the simulated minimum SOC (the largest over the round's plans in which it failed; never less than
   its margin before): the model then asks that bus to keep as much more charge as it overestimated.
   Then plan again, for at most ``rounds`` rounds; every round is a row of ``rounds.csv`` and printed.

The output folder (a :class:`~ebussim.runfolder.RunFolder` of the CLI) gets ``summary.json``,
``plans.csv`` (every verified plan of every round), ``verification.csv`` (per plan and run),
``verification_blocks.csv`` (per plan and bus: predicted vs simulated minimum SOC), ``rounds.csv``,
and for the answer ``chargers.json`` (``simulate --chargers``), ``stations.csv`` (names, coordinates,
power, points, cost), ``battery.csv`` (per vehicle type) and ``cost_items.csv``; ``failing.csv`` when
no plan passes (the blocks that fail, where and by how much: the model's table when the model finds
nothing feasible, else the last round's cheapest plan in simulation). The simulated days are under
``runs/`` (one :func:`~ebussim.day.batch.run_many` batch, ``runs/runs.csv``).
"""

from __future__ import annotations

import json
import math
import time
import warnings
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from ebussim.errors import ParameterError

#: The files :func:`optimise_day` writes (``failing.csv`` only when no plan passes).
RESULT_FILES = ("summary.json", "plans.csv", "verification.csv", "verification_blocks.csv", "rounds.csv",
                "chargers.json", "stations.csv", "battery.csv", "cost_items.csv")


@dataclass(frozen=True)
class ClosedLoopSettings:
    """``ebussim optimise RUN``'s options as data.

    verify : K, the cheapest distinct model-feasible plans simulated per round (>= 1).
    rounds : at most this many rounds of planning and verification (>= 1).
    seeds : N, the traffic seeds every plan (and the base run) is simulated over (>= 1).
    battery_kwh_options, power_kw_options, prices, variants, seed, exact, exact_time_limit_s, quantile,
    max_battery_kwh :
        passed to :class:`~ebussim.optimise.block_plan.BlockPlanSettings` (None: its defaults).
    workers, scheduler : where the days run (:func:`ebussim.day.batch.run_many`).
    progress : progress lines on stderr.
    """

    verify: int = 3
    rounds: int = 3
    seeds: int = 1
    battery_kwh_options: tuple | None = None
    power_kw_options: tuple | None = None
    prices: str | None = None
    variants: int | None = None
    seed: int = 0
    exact: bool | None = None
    exact_time_limit_s: float | None = None
    quantile: str | None = None
    max_battery_kwh: float | None = None
    workers: int | None = None
    scheduler: str | None = None
    progress: bool = True

    def __post_init__(self):
        for name in ("verify", "rounds", "seeds"):
            v = getattr(self, name)
            if not (isinstance(v, (int, np.integer)) and not isinstance(v, bool) and 1 <= v <= 1000):
                raise ParameterError(f"{name} = {v!r}: give a whole number in [1, 1000]")
        for name in ("battery_kwh_options", "power_kw_options"):
            v = getattr(self, name)
            if v is None:
                continue
            try:
                vals = tuple(float(x) for x in v)
            except (TypeError, ValueError):
                raise ParameterError(f"{name} = {v!r}: give a list of numbers") from None
            if not vals or not all(math.isfinite(x) and x > 0 for x in vals):
                raise ParameterError(f"{name} = {v!r}: give one or more numbers > 0")
            object.__setattr__(self, name, tuple(sorted(set(vals))))
        if self.battery_kwh_options and max(self.battery_kwh_options) > 2000:
            raise ParameterError(f"battery_kwh_options = {self.battery_kwh_options}: `simulate` takes batteries up to "
                                 "2000 kWh; give sizes in (0, 2000]")
        if self.quantile is not None and self.quantile not in ("observed", "median", "high"):
            raise ParameterError(f"quantile = {self.quantile!r}: give observed, median or high (the segment energy the "
                                 "model plans with)")
        if self.prices is not None:
            p = Path(self.prices)
            if not p.is_file():
                raise ParameterError(f"prices {self.prices}: no such file; give a TOML or JSON file of CostAssumptions "
                                     "fields")
            object.__setattr__(self, "prices", str(p))

    def plan_settings(self, reserve_margin: dict | None = None, keep: int | None = None):
        """The :class:`~ebussim.optimise.block_plan.BlockPlanSettings` of one round."""
        from ebussim.optimise.block_plan import BlockPlanSettings

        given = {"battery_kwh_options": self.battery_kwh_options, "power_kw_options": self.power_kw_options,
                 "prices": self.prices, "variants": self.variants, "exact": self.exact,
                 "exact_time_limit_s": self.exact_time_limit_s, "quantile": self.quantile,
                 "max_battery_kwh": self.max_battery_kwh, "workers": self.workers}
        kw = {k: v for k, v in given.items() if v is not None}
        return BlockPlanSettings(**kw, seed=self.seed, reserve_margin=dict(reserve_margin or {}) or None,
                                 keep=max(keep or 0, 4 * self.verify, 10))


@dataclass
class ClosedLoopResult:
    """What :func:`optimise_day` found; ``summary`` is ``summary.json``."""

    out: Path
    answer: object | None  # the ChargingPlan that passed in traffic, or None
    answer_row: dict | None  # its row of plans.csv
    rounds: pd.DataFrame
    plans: pd.DataFrame
    verification: pd.DataFrame
    blocks: pd.DataFrame
    stations: pd.DataFrame | None
    failing: pd.DataFrame | None
    summary: dict
    results: list = field(default_factory=list)  # the BlockPlanResult of every round


def optimise_day(runs, settings: ClosedLoopSettings = ClosedLoopSettings(), out=None, *, overwrite: bool = False,
                 planner: Callable | None = None, on_round: Callable | None = None) -> ClosedLoopResult:
    """The closed loop on simulated days (module docs), into the run folder ``out``.

    runs : one or more complete ``simulate`` run folders of one scenario (the first is the base run);
        checked before ``out`` is claimed (:class:`~ebussim.runfolder.RunFolder`, command ``optimise``:
        new or empty, or an earlier run's with ``overwrite``; ``run_status.json`` says complete, stopped
        or failed at the end; a signal stops the days and the loop: :class:`~ebussim.errors.RunStopped`).
    planner : ``planner(demand, BlockPlanSettings) -> BlockPlanResult`` (default
        :func:`ebussim.optimise.block_plan.plan_charging`).
    on_round : called with each round's row (a dict) as the round ends (the CLI prints it).
    """
    from ebussim.day.folder import read_run
    from ebussim.runfolder import RunFolder

    if out is None:
        raise ParameterError("optimise_day: give the output folder (out)")
    if not isinstance(settings, ClosedLoopSettings):
        raise ParameterError(f"settings: give a ClosedLoopSettings, not {type(settings).__name__}")
    runs = [runs] if isinstance(runs, (str, Path)) else list(runs)
    if not runs:
        raise ParameterError("optimise_day: no run folders given; give at least one `ebussim simulate` --out folder")
    records = [read_run(r) for r in runs]
    rf = RunFolder.claim(out, "optimise", overwrite=overwrite, protect=tuple(r.folder for r in records))
    with rf.running():
        rf.write_record({"runs": [str(r.folder) for r in records], "settings": asdict(settings)})
        return _loop(records, settings, rf.path, planner, on_round)


def _loop(records, settings, out: Path, planner, on_round) -> ClosedLoopResult:
    from ebussim.day.batch import Job, run_many
    from ebussim.optimise.day_input import DayDemand
    from ebussim.optimise.verify import base_config, base_scenario, seed_configs, verify_plans

    t0 = time.perf_counter()
    base = records[0]
    if planner is None:
        progress = settings.progress

        def planner(demand, s):
            from ebussim.optimise.block_plan import plan_charging

            return plan_charging(demand, s, progress=progress)

    runs_root = out / "runs"
    base_runs = [r.folder for r in records]
    sim_wall = 0.0
    if settings.seeds > 1:
        cfgs = seed_configs(base_config(base), settings.seeds)[1:]
        jobs = [Job(f"base_s{j + 1}", base_scenario(base), c) for j, c in enumerate(cfgs)]
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", message=r"job .*: \d+ bus\(es\) reached the .* SOC reserve")
            batch = run_many(jobs, runs_root, workers=settings.workers, scheduler=settings.scheduler,
                             progress=settings.progress)
        sim_wall += batch.wall_s
        bad = batch.table[batch.table["status"] != "complete"]
        if len(bad):
            raise ParameterError(f"the base run simulated again with seed {bad['name'].iloc[0]} did not complete "
                                 f"({bad['message'].iloc[0]}); see {runs_root / 'runs.csv'}")
        base_runs += [runs_root / j.name for j in jobs]
    demand_runs = list(base_runs)
    demand = DayDemand.from_runs(demand_runs)
    reserve = float(demand.config.get("reserve_soc", 0.2))
    margins: dict = {}
    round_rows, plan_tables, run_tables, block_tables, results = [], [], [], [], []
    answer = answer_row = failing = None
    plan_wall = 0.0
    plans_by_name = {}
    for rnd in range(1, settings.rounds + 1):
        tp = time.perf_counter()
        result = planner(demand, settings.plan_settings(margins))
        plan_wall += time.perf_counter() - tp
        results.append(result)
        feasible = _distinct_in_traffic([p for p in result.plans if p.feasible], settings.verify)
        row = {"round": rnd, "demand_runs": len(demand_runs), "buses_with_margin": len(margins),
               "margin_max": max(margins.values()) if margins else 0.0,
               "model_plans": len(result.plans), "model_feasible": len(feasible)}
        if not feasible:
            failing = _model_failing(result)
            row.update(verified=0, passing=0, note="the model finds no feasible plan within the limits")
            round_rows.append(row)
            if on_round:
                on_round(row)
            break
        names = [f"r{rnd}_p{k + 1}" for k in range(len(feasible))]
        plans_by_name.update(zip(names, feasible))
        v = verify_plans(base, feasible, runs_root, names=names, seeds=settings.seeds, workers=settings.workers,
                         scheduler=settings.scheduler, progress=settings.progress)
        sim_wall += v.wall_s
        vp = v.plans.assign(round=rnd)
        plan_tables.append(vp)
        run_tables.append(v.runs.assign(round=rnd))
        block_tables.append(v.blocks.assign(round=rnd))
        first = vp.iloc[0]
        fb = v.blocks[v.blocks["plan"] == names[0]]
        err = fb.loc[~fb["sim_empty"].astype(bool), "error_pp"].dropna()
        below = fb[fb["runs_below_reserve"] > 0]
        row.update(verified=len(feasible), passing=int(vp["passes"].sum()),
                   cheapest=names[0], cheapest_stations=first["stations"], cheapest_battery_kwh=first["battery_kwh"],
                   cheapest_investment_eur=first["investment_eur"],
                   cheapest_cost_eur_per_year=first["cost_eur_per_year"],
                   cheapest_buses_below_reserve=first["buses_below_reserve"],
                   cheapest_shortfall_kwh=float(((reserve - below["sim_soc_min"]).clip(lower=0)
                                                 * (first["battery_kwh"] or np.nan)).sum()) if len(below) else 0.0,
                   cheapest_model_error_pp_mean_abs=float(err.abs().mean()) if len(err) else np.nan,
                   cheapest_model_error_pp_max=float(err.max()) if len(err) else np.nan)
        passing = vp[vp["passes"]]
        if len(passing):
            best = passing.sort_values(["cost_eur_per_year", "plan"], kind="stable").iloc[0]
            answer, answer_row = plans_by_name[best["plan"]], best.to_dict()
            row.update(answer=best["plan"], answer_cost_eur_per_year=best["cost_eur_per_year"],
                       note="a plan passes in traffic")
            round_rows.append(row)
            if on_round:
                on_round(row)
            break
        # feedback (module docs): margins from the model's error on the buses that failed, and the
        # round's days join the model's input
        new = {}
        for b in v.blocks.itertuples(index=False):
            if b.runs_below_reserve > 0 and np.isfinite(b.error_pp):
                new[b.bus] = max(new.get(b.bus, 0.0), b.error_pp / 100.0)
        top = float(demand.config.get("soc_start", 1.0)) - reserve - 0.01  # the model takes margins below soc_start
        for bus, e in new.items():
            margins[bus] = min(max(margins.get(bus, 0.0), e), top)
        done = v.runs.loc[v.runs["status"] == "complete", "run"]
        demand_runs += [runs_root / n for n in done]
        row.update(note=f"no plan passes: {len(new)} buses get a reserve margin (up to {100 * max(new.values(), default=0):.1f} pp)"
                        f"; {len(done)} verification days join the model's input")
        round_rows.append(row)
        if on_round:
            on_round(row)
        if rnd < settings.rounds:
            demand = DayDemand.from_runs(demand_runs)
        else:
            failing = _sim_failing(v, names[0], plans_by_name[names[0]], reserve)
    rounds = pd.DataFrame(round_rows)
    plans = pd.concat(plan_tables, ignore_index=True) if plan_tables else pd.DataFrame()
    verification = pd.concat(run_tables, ignore_index=True) if run_tables else pd.DataFrame()
    blocks = pd.concat(block_tables, ignore_index=True) if block_tables else pd.DataFrame()
    stations = None
    wall = time.perf_counter() - t0
    summary = {"base_run": str(base.folder), "runs": [str(r) for r in base_runs], "settings": _plain(asdict(settings)),
               "reserve_soc": reserve, "rounds": len(round_rows), "passes": answer is not None,
               "wall_s": wall, "plan_wall_s": plan_wall, "simulation_wall_s": sim_wall}
    if len(round_rows):
        r1 = round_rows[0]
        summary["first_round"] = {k: _plain(r1.get(k)) for k in ("cheapest", "cheapest_stations", "cheapest_battery_kwh",
                                                                  "cheapest_investment_eur", "cheapest_cost_eur_per_year",
                                                                  "cheapest_buses_below_reserve")}
    if answer is not None:
        stations = _write_answer(answer, base, out)
        summary["answer"] = {k: _plain(answer_row.get(k)) for k in (
            "plan", "round", "stations", "n_stations", "points", "power_kw", "battery_kwh", "investment_eur",
            "cost_eur_per_year", "buses_below_reserve", "soc_min", "margin", "unmet_kwh", "share_text",
            "share_upper_95", "block_energy_p95_kwh", "occupancy_max", "buses_waited", "left_uncharged")}
        fr = summary.get("first_round", {})
        if fr.get("cheapest_cost_eur_per_year") is not None:
            summary["first_round_cost_gap_eur_per_year"] = (fr["cheapest_cost_eur_per_year"]
                                                            - answer_row["cost_eur_per_year"])
    if failing is not None:
        failing.to_csv(out / "failing.csv", index=False)
        summary["failing_blocks"] = int(len(failing))
    rounds.to_csv(out / "rounds.csv", index=False)
    plans.to_csv(out / "plans.csv", index=False)
    verification.to_csv(out / "verification.csv", index=False)
    blocks.to_csv(out / "verification_blocks.csv", index=False)
    (out / "summary.json").write_text(json.dumps(_plain(summary), indent=1), encoding="utf-8")
    return ClosedLoopResult(out, answer, answer_row, rounds, plans, verification, blocks, stations, failing, summary,
                            results)


def _distinct_in_traffic(plans, k: int) -> list:
    """The first ``k`` plans that differ in what a simulation sees: stations and batteries (two plans that
    differ only in their depth-of-discharge limit, a cost assumption, run the same day)."""
    from ebussim.optimise.verify import plan_battery_kwh

    seen, out = set(), []
    for p in plans:
        key = (p.layout, plan_battery_kwh(p))
        if key in seen:
            continue
        seen.add(key)
        out.append(p)
        if len(out) == k:
            break
    return out


def _write_answer(plan, base, out: Path) -> pd.DataFrame:
    from ebussim.optimise.chargers_file import base_depot, station_table, write_chargers

    scen = base.scenario()
    write_chargers(plan.layout, out / "chargers.json", scen.stops, base_depot(base.chargers_content))
    items = getattr(plan, "cost_items", None)
    st = station_table(plan.layout, scen, items)
    st.to_csv(out / "stations.csv", index=False)
    b = plan.battery_kwh if isinstance(plan.battery_kwh, dict) else {"(every bus)": plan.battery_kwh}
    pd.DataFrame({"vehicle_id": list(b), "battery_kwh": [float(x) for x in b.values()]}).to_csv(out / "battery.csv",
                                                                                              index=False)
    if items is not None:
        items.to_csv(out / "cost_items.csv", index=False)
    return st


def _model_failing(result) -> pd.DataFrame:
    f = getattr(result, "failing", None)
    if f is not None and len(f):
        return f.assign(found_by="model")
    return pd.DataFrame({"note": ["the model found no feasible plan and gave no failing table"], "found_by": ["model"]})


def _sim_failing(v, name: str, plan, reserve: float) -> pd.DataFrame:
    """The blocks of the last round's cheapest plan that fell below the reserve in traffic: where (the
    first time and trip it reached the reserve, from blocks.csv) and by how much."""
    from ebussim.optimise.verify import plan_battery_kwh

    b = v.blocks[(v.blocks["plan"] == name) & (v.blocks["runs_below_reserve"] > 0)].copy()
    cap = plan_battery_kwh(plan)
    b["shortfall_kwh"] = (reserve - b["sim_soc_min"]).clip(lower=0) * (cap if cap else np.nan)
    b["hint"] = "needs more charge than any plan verified gives: a depot visit, another bus, or a larger battery"
    return b.assign(found_by="simulation")


def _plain(v):
    from ebussim.runfolder import plain

    return json.loads(json.dumps(plain(v), default=lambda x: None if isinstance(x, float) and not math.isfinite(x)
                                 else str(x)))


__all__ = ["ClosedLoopSettings", "ClosedLoopResult", "RESULT_FILES", "optimise_day"]
