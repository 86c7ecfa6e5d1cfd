"""Verification in traffic: charging plans simulated on the base run's scenario (:func:`verify_plans`).

A plan (a :class:`~ebussim.optimise.block_plan.ChargingPlan`, or anything with ``layout``,
``battery_kwh`` (vehicle id -> kWh, or one number), and optionally ``predicted``, ``investment_eur``,
``cost_eur_per_year``) becomes days in SUMO through :func:`ebussim.day.batch.run_many`, the one runner
of many days (a local pool, or Dask with ``scheduler``):

* the scenario is the base run's own copy (``inputs/scenario``), the config its recorded
  :class:`~ebussim.day.config.DayConfig` with two fields changed: ``chargers`` (the plan's stations
  written by :func:`~ebussim.optimise.chargers_file.write_chargers`, the base run's depot charger
  kept) and ``battery_kwh`` (the plan's; ``simulate`` gives one battery to every bus, so a plan
  with different sizes per vehicle type is refused here);
* over the same seeds: seed ``j`` of ``seeds`` is the base config with SUMO's ``seed`` + ``j`` (and
  ``traffic_seed`` + ``j`` where the run regenerated its traffic), so ``j = 0`` is the base run's
  own seed (:func:`seed_configs`); every plan meets the same traffic.

Per plan and run (``runs``): buses below the reserve (blocks.csv ``soc_min`` < ``reserve_soc``),
the lowest SOC and its margin over the reserve, unmet energy, and the stop chargers' occupancy,
buses that waited, waiting hours and buses that left uncharged (chargers.csv). Per plan and bus
(``blocks``): the model's predicted minimum SOC (``plan.predicted``) next to the simulated one
(the lowest over the seeds) and the error, and the P95 over seeds of the block's energy. Per plan
(``plans``): ``passes`` (no bus below the reserve in any run), and over the runs the share with
a bus below the reserve with its Clopper-Pearson interval (:func:`clopper_pearson`).

A run whose simulation failed counts as not passing (its ``status`` says why); the batch goes on.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.errors import ParameterError

#: The confidence of the share's interval (issue 13: "below 26 % at 95 %").
CONFIDENCE = 0.95
#: A simulated SOC at or below this is an empty battery: the simulation clips SOC at 0, the model does not,
#: so the model-vs-simulation error of such a block says how much energy was missing, not a model error.
EMPTY_SOC = 1e-3


def clopper_pearson(k: int, n: int, confidence: float = CONFIDENCE) -> tuple[float, float, float]:
    """The exact (Clopper-Pearson) interval of a share of ``k`` in ``n`` runs: ``(lower, upper)`` two-sided
    at ``confidence``, and ``upper_one_sided`` at ``confidence`` (the bound "below X % at 95 %").

    Notes: lower = B^-1(a/2; k, n - k + 1), upper = B^-1(1 - a/2; k + 1, n - k) with a = 1 - confidence
    and B^-1 the beta distribution's quantile; the one-sided upper bound uses 1 - a. Clopper, C. J. and
    Pearson, E. S. (1934), Biometrika 26(4), 404-413. For k = 0 the one-sided bound is 1 - a^(1/n):
    0 of 10 gives 0.2589.

    >>> round(clopper_pearson(0, 10)[2], 4)
    0.2589
    """
    from scipy.stats import beta

    if not (isinstance(n, (int, np.integer)) and n >= 1 and isinstance(k, (int, np.integer)) and 0 <= k <= n):
        raise ParameterError(f"clopper_pearson: k = {k!r} of n = {n!r}; give whole numbers 0 <= k <= n, n >= 1")
    if not 0 < confidence < 1:
        raise ParameterError(f"clopper_pearson: confidence = {confidence}; give a value in (0, 1), e.g. 0.95")
    a = 1.0 - confidence
    lower = 0.0 if k == 0 else float(beta.ppf(a / 2, k, n - k + 1))
    upper = 1.0 if k == n else float(beta.ppf(1 - a / 2, k + 1, n - k))
    one = 1.0 if k == n else float(beta.ppf(1 - a, k + 1, n - k))
    return lower, upper, one


def share_text(k: int, n: int, confidence: float = CONFIDENCE) -> str:
    """The share of runs with a bus below the reserve in words: ``"0 of 10 runs: below 26 % at 95 %"``
    (never "0 %"), ``"3 of 10 runs: 30 % (7-65 % at 95 %)"``."""
    lo, hi, one = clopper_pearson(k, n, confidence)
    c = f"{100 * confidence:.0f} %"
    if k == 0:
        return f"0 of {n} runs: below {100 * one:.0f} % at {c}"
    return f"{k} of {n} runs: {100 * k / n:.0f} % ({100 * lo:.0f}-{100 * hi:.0f} % at {c})"


def plan_battery_kwh(plan) -> float | None:
    """The one battery capacity ``simulate`` gives every bus for ``plan`` (None: the catalogue's)."""
    b = getattr(plan, "battery_kwh", None)
    if b is None or isinstance(b, (int, float, np.integer, np.floating)):
        return None if b is None else float(b)
    sizes = sorted({float(v) for v in dict(b).values()})
    if not sizes:
        return None
    if len(sizes) > 1:
        raise ParameterError(f"plan battery {dict(b)}: different sizes per vehicle type; `simulate --battery-kwh` gives "
                             "one battery to every bus, so this plan cannot be verified in traffic as it is (give "
                             "battery_kwh_options that make one size, or a fleet of one vehicle type)")
    return sizes[0]


def base_config(rec):
    """The DayConfig a run folder recorded, its chargers and vehicle files as the copies in the folder."""
    from ebussim.day.config import DayConfig

    cfg = dict(rec.config)
    if cfg.get("chargers") is not None and isinstance(cfg["chargers"], str):
        cfg["chargers"] = str(rec.folder / cfg["chargers"])
    if cfg.get("vehicle_files"):
        cfg["vehicle_files"] = [str(rec.folder / f) for f in cfg["vehicle_files"]]
    return DayConfig.from_dict(cfg)


def base_scenario(rec) -> str:
    """The scenario copy a run ran on (its sumocfg under ``inputs/``)."""
    rel = (rec.record.get("scenario") or {}).get("sumocfg")
    if not rel:
        raise ParameterError(f"{rec.folder}: run.json names no scenario copy; run `ebussim simulate` again")
    return str(rec.folder / rel)


def seed_configs(config, seeds: int) -> list:
    """``seeds`` configs: seed j is ``config`` with SUMO's seed + j (and traffic_seed + j where traffic is
    regenerated); j = 0 is ``config`` itself."""
    out = []
    for j in range(seeds):
        changes = {"seed": (config.seed + j) % (2**31 - 1)}
        if config.traffic is not None:
            base = config.seed if config.traffic_seed is None else config.traffic_seed
            changes["traffic_seed"] = (base + j) % (2**31 - 1)
        out.append(config.replace(**changes) if j else config)
    return out


@dataclass
class Verification:
    """What :func:`verify_plans` found (see the module docs): ``plans`` (one row per plan), ``runs``
    (per plan and seed), ``blocks`` (per plan and bus) and the run folders (``folders``: plan -> list)."""

    plans: pd.DataFrame
    runs: pd.DataFrame
    blocks: pd.DataFrame
    folders: dict
    wall_s: float


def verify_plans(base, plans, out_root, *, names=None, seeds: int = 1, workers=None, scheduler=None,
                 progress: bool = True) -> Verification:
    """Simulate every plan of ``plans`` over ``seeds`` seeds (module docs) into ``out_root/<name>_s<j>``.

    base : the base run folder (or its :class:`~ebussim.day.folder.RunRecord`);
    names : one job-name stem per plan (default ``p1``, ``p2``, ...); the chargers files go to
        ``out_root/chargers/<name>.json``.
    """
    from ebussim.day.batch import Job, run_many
    from ebussim.day.folder import read_run
    from ebussim.optimise.chargers_file import base_depot, write_chargers

    rec = read_run(base) if isinstance(base, (str, Path)) else base
    plans = list(plans)
    if not plans:
        raise ParameterError("verify_plans: no plans given; give at least one plan to simulate")
    if not (isinstance(seeds, (int, np.integer)) and seeds >= 1):
        raise ParameterError(f"verify_plans: seeds = {seeds!r}; give a whole number of seeds >= 1")
    names = list(names) if names is not None else [f"p{k + 1}" for k in range(len(plans))]
    out_root = Path(out_root)
    scen = base_scenario(rec)
    stops = rec.scenario().stops
    depot = base_depot(rec.chargers_content)
    configs = seed_configs(base_config(rec), int(seeds))
    jobs, owner = [], {}
    for name, plan in zip(names, plans):
        path = write_chargers(plan.layout, out_root / "chargers" / f"{name}.json", stops, depot)
        battery = plan_battery_kwh(plan)
        for j, cfg in enumerate(configs):
            job = Job(f"{name}_s{j}", scen, cfg.replace(chargers=str(path), battery_kwh=battery))
            jobs.append(job)
            owner[job.name] = (name, j)
    with warnings.catch_warnings():
        # a plan that fails strands buses: the tables say so per plan; every other warning goes on
        warnings.filterwarnings("ignore", message=r"job .*: \d+ bus\(es\) reached the .* SOC reserve")
        batch = run_many(jobs, out_root, workers=workers, scheduler=scheduler, progress=progress)
    status = dict(zip(batch.table["name"], batch.table["status"]))
    message = dict(zip(batch.table["name"], batch.table["message"]))
    reserve = float(configs[0].reserve_soc)
    run_rows, block_rows, folders = [], [], {n: [] for n in names}
    for job in jobs:
        name, j = owner[job.name]
        folder = out_root / job.name
        folders[name].append(folder)
        row = {"plan": name, "seed_index": j, "seed": job.config.seed, "run": job.name, "status": status[job.name],
               "message": message.get(job.name, "")}
        if status[job.name] != "complete":
            run_rows.append({**row, "buses_below_reserve": np.nan, "passes": False})
            continue
        r = read_run(folder)
        b = r.blocks
        below = b["soc_min"] < reserve
        ch = r.charger_table()
        stop_ch = ch[ch["bus_stops"].astype(str) != "(depot, overnight)"] if len(ch) else ch
        run_rows.append({**row, "buses_below_reserve": int(below.sum()), "passes": bool(not below.any()),
                         "soc_min": float(b["soc_min"].min()), "margin": float(b["soc_min"].min() - reserve),
                         "unmet_kwh": float(b["unmet_kwh"].sum()), "buses_with_unmet": int((b["unmet_kwh"] > 0).sum()),
                         "opportunity_kwh": float(b["charged_kwh"].sum()),
                         "occupancy_max": float(stop_ch["occupancy"].max()) if len(stop_ch) else 0.0,
                         "sessions": int(stop_ch["sessions"].sum()) if len(stop_ch) else 0,
                         "buses_waited": int(stop_ch["buses_waited"].sum()) if len(stop_ch) else 0,
                         "wait_h": float(stop_ch["wait_h"].sum()) if len(stop_ch) else 0.0,
                         "left_uncharged": int(stop_ch["left_uncharged"].sum()) if len(stop_ch) else 0})
        for x in b.itertuples(index=False):
            block_rows.append({"plan": name, "seed_index": j, "bus": str(x.bus), "sim_soc_min": float(x.soc_min),
                               "needed_kwh": float(x.needed_kwh), "unmet_kwh": float(x.unmet_kwh),
                               "stranded_at_s": float(getattr(x, "stranded_at_s", np.nan)),
                               "stranded_trip": getattr(x, "stranded_trip", None)})
    runs = pd.DataFrame(run_rows)
    blocks = _block_table(names, plans, pd.DataFrame(block_rows), reserve)
    table = _plan_table(names, plans, runs, blocks)
    return Verification(table, runs, blocks, folders, batch.wall_s)


def _predicted(plan) -> pd.Series:
    p = getattr(plan, "predicted", None)
    if p is None or not len(p) or "soc_min" not in p:
        return pd.Series(dtype=float)
    p = p.reset_index() if "bus" not in p.columns else p
    return p.groupby(p["bus"].astype(str))["soc_min"].min()


def _block_table(names, plans, rows: pd.DataFrame, reserve: float) -> pd.DataFrame:
    cols = ["plan", "bus", "runs", "runs_below_reserve", "predicted_soc_min", "sim_soc_min", "error_pp", "sim_empty",
            "block_energy_p95_kwh", "unmet_kwh_max", "stranded_at_s", "stranded_trip"]
    if not len(rows):
        return pd.DataFrame(columns=cols)
    out = []
    for name, plan in zip(names, plans):
        g = rows[rows["plan"] == name]
        if not len(g):
            continue
        pred = _predicted(plan)
        per = g.groupby("bus").agg(runs=("seed_index", "size"),
                                   runs_below_reserve=("sim_soc_min", lambda s: int((s < reserve).sum())),
                                   sim_soc_min=("sim_soc_min", "min"),
                                   block_energy_p95_kwh=("needed_kwh", lambda s: float(np.quantile(s, 0.95))),
                                   unmet_kwh_max=("unmet_kwh", "max"),
                                   stranded_at_s=("stranded_at_s", "min"),
                                   stranded_trip=("stranded_trip", "first")).reset_index()
        per.insert(0, "plan", name)
        per["predicted_soc_min"] = per["bus"].map(pred)
        per["error_pp"] = 100 * (per["predicted_soc_min"] - per["sim_soc_min"])
        per["sim_empty"] = per["sim_soc_min"] <= EMPTY_SOC
        out.append(per)
    return pd.concat(out, ignore_index=True).reindex(columns=cols)


def _plan_table(names, plans, runs: pd.DataFrame, blocks: pd.DataFrame) -> pd.DataFrame:
    rows = []
    for name, plan in zip(names, plans):
        r = runs[runs["plan"] == name]
        done = r[r["status"] == "complete"]
        n, k = len(r), int((~r["passes"].astype(bool)).sum())
        lo, hi, one = clopper_pearson(k, n)
        b = blocks[blocks["plan"] == name]
        err = b.loc[~b["sim_empty"].astype(bool), "error_pp"].dropna() if len(b) else pd.Series(dtype=float)
        layout = plan.layout
        rows.append({
            "plan": name, "source": getattr(plan, "source", ""),
            "stations": " ".join(s.id for s in layout.stations), "n_stations": len(layout.stations),
            "points": int(sum(s.points for s in layout.stations)),
            "power_kw": " ".join(f"{s.power_kw:g}" for s in layout.stations),
            "battery_kwh": plan_battery_kwh(plan),
            "investment_eur": float(getattr(plan, "investment_eur", np.nan)),
            "cost_eur_per_year": float(getattr(plan, "cost_eur_per_year", np.nan)),
            "model_feasible": bool(getattr(plan, "feasible", False)),
            "runs": n, "runs_failed": int((r["status"] != "complete").sum()), "runs_below_reserve": k,
            "passes": bool(n > 0 and k == 0),
            "buses_below_reserve": int(done["buses_below_reserve"].max()) if len(done) else np.nan,
            "soc_min": float(done["soc_min"].min()) if len(done) else np.nan,
            "margin": float(done["margin"].min()) if len(done) else np.nan,
            "unmet_kwh": float(done["unmet_kwh"].max()) if len(done) else np.nan,
            "occupancy_max": float(done["occupancy_max"].max()) if len(done) else np.nan,
            "buses_waited": int(done["buses_waited"].max()) if len(done) else np.nan,
            "left_uncharged": int(done["left_uncharged"].max()) if len(done) else np.nan,
            "share_below": k / n if n else np.nan, "share_lo_95": lo, "share_hi_95": hi, "share_upper_95": one,
            "share_text": share_text(k, n) if n else "",
            "block_energy_p95_kwh": float(b["block_energy_p95_kwh"].max()) if len(b) else np.nan,
            "model_error_pp_mean_abs": float(err.abs().mean()) if len(err) else np.nan,
            "model_error_pp_max_abs": float(err.abs().max()) if len(err) else np.nan,
        })
    return pd.DataFrame(rows)


__all__ = ["CONFIDENCE", "Verification", "base_config", "base_scenario", "clopper_pearson", "plan_battery_kwh",
           "seed_configs", "share_text", "verify_plans"]
