"""The block-based charging plan: where to build chargers, how big the batteries (:func:`plan_charging`).

Issue 13, item 2. Input: a :class:`~ebussim.optimise.day_input.DayDemand` (one or more simulated
days). A plan chooses

* one usable battery [kWh] per vehicle type (``battery_kwh_options``),
* one pole DC power [kW] for every station (``power_kw_options``; the defaults 150, 300 and 450 kW
  are the ratings pantograph opportunity chargers are sold in, multiples of 150 kW modules),
* a depth-of-discharge limit (``dod_options``: the SOC never falls more than DoD below the start
  SOC; a shallower cycle lasts more cycles, :func:`ebussim.optimise.cost.cycle_life`),
* 0 to ``max_points`` charge points at every candidate stop (``candidates``: by default the first
  and last stops of trips, where buses lay over),

and is **feasible** when every block (a bus in one run) stays at or above
``max(reserve_soc + reserve_margin[bus], soc_start - DoD)`` along its real sequence of drives and
dwells, charging only at built stations and only while it really stood there (plus a stated
``timetable_extension_s``), from one simulation step + ``connect_s`` after arrival, first come
first served at the station's points. Its cost is the reference's model
(:mod:`ebussim.optimise.block_cost`): investment and annualised cost per item, prices from a
file (:mod:`ebussim.optimise.prices`).

Search: a seeded Monte-Carlo over the choices, each variant walked with the fast linear model
(:mod:`ebussim.optimise.block_walk`, all variants of a chunk at once), and the exact MILP of the
same model (:mod:`ebussim.optimise.block_milp`, HiGHS); the two are compared (gap in %). The final
word on every returned plan is :func:`ebussim.optimise.blocks.block_soc`, the detailed walk (CC-CV
taper in 2 s steps, FCFS queueing): ``ChargingPlan.feasible`` and ``.predicted`` are its result.
When no plan within the limits passes, :attr:`BlockPlanResult.failing` names the blocks that fail
even with the largest battery and every candidate at the largest power and points, where, and by
how much.

    demand = DayDemand.from_runs(["day/"])
    result = plan_charging(demand, BlockPlanSettings(variants=20_000, seed=1))
    result.best.layout, result.best.battery_kwh, result.best.cost_items
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.errors import ParameterError
from ebussim.optimise import cost as C
from ebussim.optimise.block_cost import BlockCost
from ebussim.optimise.block_walk import BlockTables, build_tables, extended, walk
from ebussim.optimise.blocks import QUANTILES, Layout, Station, block_soc
from ebussim.progress import Progress

#: Variants per chunk of the Monte-Carlo (memory: ~ chunk x blocks x 8 bytes per array).
CHUNK = 2_000
#: Candidate plans re-checked with block_soc per plan returned (a plan the linear walk passes may fail it).
CHECKS_PER_PLAN = 3
#: Monte-Carlo plans a local descent starts from (the MC's cheapest distinct ones).
DESCENT_STARTS = 5


@dataclass(frozen=True)
class BlockPlanSettings:
    """The choices and limits of :func:`plan_charging` (see the module docs)."""

    battery_kwh_options: tuple | None = None  # None: 100 kWh to max_battery_kwh in 50 kWh steps
    max_battery_kwh: float = 500.0  # the largest battery a 12 m bus carries (as the per-line model's)
    power_kw_options: tuple = (150.0, 300.0, 450.0)
    max_points: int = 4
    candidates: str | tuple = "terminals"
    max_candidates: int = 40
    reserve_soc: float | None = None  # None: the runs' DayConfig value
    soc_start: float | None = None
    quantile: str = "high"
    dod_options: tuple = (0.3, 0.4, 0.5, 0.6, 0.7, 0.8)  # 0.1 steps up to 1 - the default reserve 0.2
    timetable_extension_s: float = 0.0
    connect_s: float = 0.0  # from stopping to current flowing (the chargers file's default)
    variants: int = 20_000
    seed: int = 0
    workers: int | None = None  # Monte-Carlo chunks on a forked pool of this many processes (None, 1: here)
    exact: bool = True
    exact_time_limit_s: float = 60.0
    prices: str | Path | None = None
    reserve_margin: Mapping | None = None
    keep: int = 10

    def __post_init__(self):
        problems = []

        def positive(name, v, whole=False):
            ok = isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool) and math.isfinite(v) and v > 0
            if ok and whole and int(v) != v:
                ok = False
            if not ok:
                problems.append(f"{name} = {v!r}: give a {'whole number >= 1' if whole else 'number > 0'}")

        positive("max_battery_kwh", self.max_battery_kwh)
        for name in ("max_points", "max_candidates", "variants", "keep"):
            positive(name, getattr(self, name), whole=True)
        if self.battery_kwh_options is not None:
            opts = tuple(self.battery_kwh_options)
            if not opts or any(not (isinstance(x, (int, float)) and math.isfinite(x) and 0 < x <= self.max_battery_kwh) for x in opts):
                problems.append(f"battery_kwh_options = {self.battery_kwh_options!r}: give capacities in (0, "
                                f"max_battery_kwh = {self.max_battery_kwh:g}] kWh")
        if not self.power_kw_options or any(not (isinstance(x, (int, float)) and math.isfinite(x) and x > 0)
                                            for x in self.power_kw_options):
            problems.append(f"power_kw_options = {self.power_kw_options!r}: give pole powers > 0 kW, e.g. (150, 300)")
        if not self.dod_options or any(not (isinstance(x, (int, float)) and 0 < x <= 1) for x in self.dod_options):
            problems.append(f"dod_options = {self.dod_options!r}: give depths of discharge in (0, 1], e.g. (0.5, 0.8)")
        if not (isinstance(self.candidates, str) and self.candidates in ("terminals", "all")) and not (
                isinstance(self.candidates, (tuple, list)) and self.candidates):
            problems.append(f"candidates = {self.candidates!r}: give 'terminals', 'all' or a tuple of GTFS stop ids")
        for name in ("reserve_soc", "soc_start"):
            v = getattr(self, name)
            if v is not None and not (isinstance(v, (int, float)) and 0 <= v <= 1):
                problems.append(f"{name} = {v!r}: give a fraction in [0, 1] (or None: the runs' value)")
        if self.quantile not in QUANTILES:
            problems.append(f"quantile = {self.quantile!r}: give one of {', '.join(QUANTILES)}")
        for name in ("timetable_extension_s", "connect_s"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                problems.append(f"{name} = {v!r}: give a duration >= 0 s")
        if not (isinstance(self.exact_time_limit_s, (int, float)) and self.exact_time_limit_s > 0):
            problems.append(f"exact_time_limit_s = {self.exact_time_limit_s!r}: give a time > 0 s")
        if not isinstance(self.seed, (int, np.integer)) or isinstance(self.seed, bool) or self.seed < 0:
            problems.append(f"seed = {self.seed!r}: give a whole number >= 0")
        if self.workers is not None and not (isinstance(self.workers, int) and self.workers >= 1):
            problems.append(f"workers = {self.workers!r}: give a whole number >= 1 or None")
        if self.reserve_margin is not None:
            if not isinstance(self.reserve_margin, Mapping):
                problems.append("reserve_margin: give a mapping bus -> extra SOC above the reserve")
            else:
                bad = {k: v for k, v in self.reserve_margin.items() if not (isinstance(v, (int, float)) and 0 <= v < 1)}
                if bad:
                    problems.append(f"reserve_margin {bad!r}: give extra SOC in [0, 1) per bus")
        if problems:
            n = len(problems)
            raise ParameterError(f"BlockPlanSettings: {n} problem{'s' if n > 1 else ''}: " + "; ".join(problems))

    def battery_grid(self, fleet_kwh=()) -> tuple:
        """The battery options: the given ones, or 100 kWh to max_battery_kwh in 50 kWh steps (with the
        fleet's own capacities within the limit)."""
        if self.battery_kwh_options is not None:
            return tuple(sorted(set(float(x) for x in self.battery_kwh_options)))
        grid = set(np.arange(100.0, self.max_battery_kwh + 1e-9, 50.0).tolist()) | {float(self.max_battery_kwh)}
        grid |= {float(x) for x in fleet_kwh if np.isfinite(x) and 0 < x <= self.max_battery_kwh}
        return tuple(sorted(grid))


@dataclass(frozen=True)
class ChargingPlan:
    """One plan: stations, batteries, cost, and block_soc's verdict (see the module docs)."""

    layout: Layout
    battery_kwh: dict  # vehicle_id -> usable kWh
    dod: float
    power_kw: float
    investment_eur: float
    cost_eur_per_year: float
    cost_items: pd.DataFrame
    predicted: pd.DataFrame  # per bus: block_soc's worst run, required_soc, feasible, shortfall_kwh, model_soc_min
    feasible: bool
    source: str  # "monte-carlo" or "exact"
    points: dict = field(default_factory=dict)  # station id -> charge points

    @property
    def stations(self) -> tuple:
        return tuple(s.id for s in self.layout.stations)


@dataclass
class BlockPlanResult:
    plans: list
    best: ChargingPlan | None
    search: dict
    failing: pd.DataFrame | None
    candidates: pd.DataFrame


# --------------------------------------------------------------------------------------------
# Candidates
# --------------------------------------------------------------------------------------------


def candidate_table(demand, candidates="terminals", max_candidates: int = 40) -> pd.DataFrame:
    """Candidate stops with their dwell statistics: stop_id, name, bus_stops, terminal, buses, dwells,
    dwell_h (total), median_dwell_s, max_concurrent (buses at once), ranked by dwell_h; at most
    ``max_candidates`` ("terminals": first/last stops of trips; "all": every stop buses dwell at)."""
    dw = demand.dwells
    dw = dw[dw["stop_id"].astype(str) != ""]
    stops = demand.stops.assign(stop_id=demand.stops["stop_id"].astype(str))
    terminal_ids = set(dw.loc[dw["role"].isin(["first", "last"]), "stop_id"].astype(str))
    if isinstance(candidates, str):
        ids = terminal_ids if candidates == "terminals" else set(dw["stop_id"].astype(str))
    else:
        ids = [str(s) for s in candidates]
        known = set(stops["stop_id"])
        bad = [s for s in ids if s not in known]
        if bad:
            raise ParameterError(f"candidates: stop id(s) {', '.join(map(repr, bad[:5]))} are not stops of this scenario "
                                 f"(e.g. {', '.join(sorted(known)[:6])})")
        ids = set(ids)
    at = dw[dw["stop_id"].astype(str).isin(ids)]
    rows = []
    names = stops.drop_duplicates("stop_id").set_index("stop_id")["name"].to_dict()
    bus_stops = stops.groupby("stop_id")["bus_stop"].apply(lambda s: tuple(sorted(s))).to_dict()
    for sid in ids:
        g = at[at["stop_id"].astype(str) == sid]
        rows.append({"stop_id": sid, "name": names.get(sid, ""), "bus_stops": bus_stops.get(sid, ()),
                     "terminal": sid in terminal_ids, "buses": int(g["bus"].nunique()), "dwells": len(g),
                     "dwell_h": float(g["dwell_s"].sum() / 3600.0 / max(demand.legs["run"].nunique(), 1)),
                     "median_dwell_s": float(g["dwell_s"].median()) if len(g) else 0.0,
                     "max_concurrent": _max_concurrent(g)})
    out = pd.DataFrame(rows, columns=["stop_id", "name", "bus_stops", "terminal", "buses", "dwells", "dwell_h",
                                      "median_dwell_s", "max_concurrent"])
    out = out.sort_values(["dwell_h", "stop_id"], ascending=[False, True], kind="stable")
    if isinstance(candidates, str):
        out = out[out["dwell_h"] > 0].head(max_candidates)
    return out.reset_index(drop=True)


def _max_concurrent(g: pd.DataFrame) -> int:
    best = 0
    for _, r in g.groupby("run"):
        t = np.concatenate([r["arrive_s"].to_numpy(), r["depart_s"].to_numpy()])
        d = np.concatenate([np.ones(len(r)), -np.ones(len(r))])
        order = np.lexsort((d, t))  # a departure before an arrival at the same second
        best = max(best, int(np.cumsum(d[order]).max()) if len(r) else 0)
    return best


# --------------------------------------------------------------------------------------------
# The search context
# --------------------------------------------------------------------------------------------


@dataclass
class _Context:
    demand: object
    settings: BlockPlanSettings
    tables: BlockTables
    cost: BlockCost
    soc_start: float
    reserve: float
    margin_b: np.ndarray  # (B,) extra SOC per block
    candidates: pd.DataFrame

    def required_soc(self, d_idx):
        """(V, B): the lowest SOC each block may reach under the plans' DoD."""
        dod = self.cost.dod[np.asarray(d_idx, np.intp)][:, None]
        return np.maximum(self.reserve + self.margin_b[None, :], self.soc_start - dod)

    def caps(self, bat_idx):
        """(V, B) usable capacity of each block's bus."""
        bat_idx = np.asarray(bat_idx, np.intp)
        t = self.tables.block_type
        return self.cost.battery_kwh[t[None, :], bat_idx[:, t]]

    def evaluate(self, bat_idx, p_idx, d_idx, points):
        """(feasible (V,), cost (V,), shortfall_kwh (V, B), lowest SOC (V, B)) by the linear walk."""
        cap = self.caps(bat_idx)
        lowest, _ = walk(self.tables, cap, self.cost.power_kw[np.asarray(p_idx, np.intp)], points, self.soc_start)
        need = self.required_soc(d_idx) * cap
        short = np.maximum(need - lowest, 0.0)
        feasible = (short <= 1e-9 * cap).all(axis=1)
        return feasible, self.cost.total(bat_idx, p_idx, d_idx, points), short, lowest / cap


def _context(demand, settings: BlockPlanSettings) -> _Context:
    from ebussim.optimise.prices import read_prices

    a = read_prices(settings.prices) if settings.prices is not None else C.DEFAULT_ASSUMPTIONS
    soc_start = float(demand.config.get("soc_start", 1.0) if settings.soc_start is None else settings.soc_start)
    reserve = float(demand.config.get("reserve_soc", 0.0) if settings.reserve_soc is None else settings.reserve_soc)
    if not (0 < soc_start <= 1 and 0 <= reserve < soc_start):
        raise ParameterError(f"plan_charging: soc_start = {soc_start}, reserve_soc = {reserve}; give 0 <= reserve < "
                             "soc_start <= 1")
    cands = candidate_table(demand, settings.candidates, settings.max_candidates)
    if cands.empty:
        raise ParameterError("plan_charging: no candidate stop where buses dwell; give candidates='all' or stop ids "
                             "of stops the buses stand at")
    tables = build_tables(demand, cands["stop_id"].tolist(), int(settings.max_points), quantile=settings.quantile,
                          connect_s=settings.connect_s, extension_s=settings.timetable_extension_s)
    margins = dict(settings.reserve_margin or {})
    unknown = sorted(set(map(str, margins)) - set(tables.blocks["bus"].astype(str)))
    if unknown:
        raise ParameterError(f"reserve_margin: bus(es) {', '.join(unknown[:5])} are not buses of these runs "
                             f"(e.g. {', '.join(sorted(tables.blocks['bus'].astype(str).unique())[:5])})")
    margin_b = tables.blocks["bus"].astype(str).map(lambda b: float(margins.get(b, 0.0))).to_numpy(float)
    if np.any(reserve + margin_b >= soc_start):
        raise ParameterError(f"reserve_margin: reserve {reserve} + a margin up to {margin_b.max():g} reaches soc_start "
                             f"{soc_start}; give smaller margins")
    fleet_kwh = demand.fleet["battery_kwh"].to_numpy(float) if "battery_kwh" in demand.fleet else ()
    bat = settings.battery_grid(fleet_kwh)
    cost = BlockCost.build(tables, bat, settings.power_kw_options, settings.dod_options,
                           cands["terminal"].to_numpy(bool), a)
    return _Context(demand, settings, tables, cost, soc_start, reserve, margin_b, cands)


# --------------------------------------------------------------------------------------------
# Monte-Carlo
# --------------------------------------------------------------------------------------------


def _draw(ctx: _Context, rng, n: int):
    t_n = len(ctx.tables.types)
    s_n = ctx.tables.n_stations
    bat = rng.integers(0, ctx.cost.battery_kwh.shape[1], size=(n, t_n))
    p = rng.integers(0, ctx.cost.power_kw.size, size=n)
    d = rng.integers(0, ctx.cost.dod.size, size=n)
    density = rng.uniform(0.0, 1.0, size=(n, 1))  # a variant's own density: sparse and dense layouts both tried
    built = rng.random((n, s_n)) < density
    useful = ctx.tables.useful_points[None, :]  # (more points would only cost: their windows are the same)
    points = np.where(built, 1 + np.floor(rng.random((n, s_n)) * useful).astype(np.intp), 0)
    return bat, p, d, points


def _chunk(ctx: _Context, seed, size: int, keep_n: int):
    """One chunk of variants: the ``keep_n`` cheapest the walk passes [(key, cost)] and the feasible count."""
    rng = np.random.default_rng(seed)
    bat, p, d, points = _draw(ctx, rng, size)
    feasible, cost, _, _ = ctx.evaluate(bat, p, d, points)
    best = []
    for i in np.flatnonzero(feasible)[np.argsort(cost[feasible], kind="stable")][:keep_n]:
        best.append((_key(bat[i], p[i], d[i], points[i]), float(cost[i])))
    return best, int(feasible.sum())


def _key(bat, p, d, points) -> tuple:
    """A plan as a hashable key; without stations the power is moot (power index 0)."""
    points = tuple(int(x) for x in points)
    return (tuple(int(x) for x in bat), int(p) if any(points) else 0, int(d), points)


_POOL_CTX = None  # the context a forked pool worker evaluates (set before the fork)


def _pool_chunk(seed, size, keep_n):
    return _chunk(_POOL_CTX, seed, size, keep_n)


def _chunk_results(ctx: _Context, seeds, sizes, keep_n: int, workers: int):
    """(index, result) of every chunk: in this process, or on a forked pool of ``workers``."""
    if workers <= 1 or len(sizes) == 1:
        for i, (seed, size) in enumerate(zip(seeds, sizes)):
            yield i, _chunk(ctx, seed, size, keep_n)
        return
    import multiprocessing as mp

    from ebussim.runfolder import on_pool

    global _POOL_CTX
    _POOL_CTX = ctx  # the forked workers inherit it: the context is not pickled per chunk
    try:
        yield from on_pool(_pool_chunk, [(seed, size, keep_n) for seed, size in zip(seeds, sizes)],
                           lambda i, f: (i, f.result()), workers=min(workers, len(sizes)),
                           mp_context=mp.get_context("fork"), join_s=2.0)
    finally:
        _POOL_CTX = None


def _monte_carlo(ctx: _Context, progress: bool):
    """Seeded chunks of random variants, chunk ``i`` from ``SeedSequence(seed).spawn(n)[i]`` and merged in
    chunk order: the result depends on the seed and the number of variants, not on ``workers``."""
    import multiprocessing as mp

    from ebussim.errors import RunStopped

    s = ctx.settings
    n = int(s.variants)
    sizes = [min(CHUNK, n - a) for a in range(0, n, CHUNK)]
    seeds = np.random.SeedSequence(int(s.seed)).spawn(len(sizes))
    keep_n = int(s.keep) * CHECKS_PER_PLAN * 4
    workers = int(s.workers or 1) if "fork" in mp.get_all_start_methods() else 1
    results = [None] * len(sizes)
    t0 = time.perf_counter()
    done, best = 0, math.inf
    with Progress("block plan: Monte-Carlo", total=n, unit="variants", quiet=not progress) as bar:
        chunks = _chunk_results(ctx, seeds, sizes, keep_n, workers)
        try:
            for i, r in chunks:
                results[i] = r
                done += sizes[i]
                best = min([best] + [c for _, c in r[0][:1]])
                bar.update(done, note=f"best {best:,.0f} EUR/year" if math.isfinite(best) else "no feasible plan yet")
        except KeyboardInterrupt:
            raise RunStopped(f"block plan: Monte-Carlo stopped after {done:,} of {n:,} variants; no result") from None
        finally:
            chunks.close()
    found = {}
    for r in results:  # chunk order, then cost order: ties keep the first drawn
        for key, c in r[0]:
            found.setdefault(key, c)
    plans = sorted(found.items(), key=lambda kv: kv[1])[:keep_n]
    n_feasible = sum(r[1] for r in results)
    info = {"variants": n, "feasible": n_feasible, "feasible_share": n_feasible / n,
            "best_cost_eur_per_year": plans[0][1] if plans else math.inf, "wall_s": time.perf_counter() - t0,
            "seed": int(s.seed), "workers": workers}
    return plans, info


def _neighbours(ctx: _Context, key):
    """Plans one step from ``key``: a station with one point fewer or more, gone, or moved to another
    candidate; another battery, power or DoD (one step), alone or together with a station gone."""
    bat, p, d, points = np.array(key[0]), key[1], key[2], np.array(key[3])
    k_max, i_n = ctx.tables.max_points, ctx.cost.battery_kwh.shape[1]
    base = [(bat, p, d)]
    for t in range(bat.size):
        for step in (-1, 1):
            if 0 <= bat[t] + step < i_n:
                b2 = bat.copy()
                b2[t] += step
                base.append((b2, p, d))
    for step in (-1, 1):
        if 0 <= p + step < ctx.cost.power_kw.size:
            base.append((bat, p + step, d))
        if 0 <= d + step < ctx.cost.dod.size:
            base.append((bat, p, d + step))
    out = []
    for b2, p2, d2 in base:
        if (b2 is not bat) or p2 != p or d2 != d:
            out.append((b2, p2, d2, points))
        for s in np.flatnonzero(points > 0):
            gone = points.copy()
            gone[s] = 0
            out.append((b2, p2, d2, gone))
    useful = ctx.tables.useful_points
    for s in range(points.size):
        for step in (-1, 1):
            if 0 < points[s] + step <= min(k_max, useful[s]) and (step > 0 or points[s] > 1):
                q = points.copy()
                q[s] += step
                out.append((bat, p, d, q))
    for s in np.flatnonzero(points > 0):  # a station moved to another candidate stop (one point there)
        for s2 in np.flatnonzero(points == 0):
            q = points.copy()
            q[s], q[s2] = 0, 1
            out.append((bat, p, d, q))
    return out


def _descend(ctx: _Context, starts, max_rounds: int = 500):
    """Local descent from each start: move to the cheapest neighbour the walk passes while one is
    cheaper. Returns the plans reached [(key, cost)], cheapest first, and the rounds taken."""
    reached, rounds = {}, 0
    for key, cost in starts:
        for _ in range(max_rounds):
            nb = _neighbours(ctx, key)
            if not nb:
                break
            bat = np.array([n[0] for n in nb])
            ok, c, _, _ = ctx.evaluate(bat, [n[1] for n in nb], [n[2] for n in nb], np.array([n[3] for n in nb]))
            c = np.where(ok, c, math.inf)
            i = int(np.argmin(c))
            rounds += 1
            if not c[i] < cost * (1 - 1e-12):
                break
            key = _key(*nb[i])
            cost = float(c[i])
        reached[key] = cost
    return sorted(reached.items(), key=lambda kv: kv[1]), rounds


# --------------------------------------------------------------------------------------------
# A plan, checked with block_soc
# --------------------------------------------------------------------------------------------


def _layout(ctx: _Context, p_idx: int, points) -> Layout:
    power = float(ctx.cost.power_kw[p_idx])
    return Layout(tuple(Station(ctx.tables.stations[s], tuple(ctx.tables.bus_stops[s]), power, int(points[s]),
                                float(ctx.settings.connect_s))
                        for s in np.flatnonzero(np.asarray(points) > 0)))


def check_plan(ctx: _Context, bat_idx, p_idx: int, d_idx: int, points, source: str) -> ChargingPlan:
    """The plan priced and walked with block_soc (the detailed check)."""
    bat_idx = np.asarray(bat_idx, np.intp)
    points = np.asarray(points, np.intp)
    layout = _layout(ctx, p_idx, points)
    built_stops = [bs for st in layout.stations for bs in st.bus_stops]
    demand = extended(ctx.demand, built_stops, ctx.settings.timetable_extension_s)
    t = ctx.tables
    battery = {vid: float(ctx.cost.battery_kwh[i, bat_idx[i]]) for i, vid in enumerate(t.types)}
    per_type = []
    for vid, kwh in sorted(battery.items()):
        b = block_soc(demand, layout, kwh, soc_start=ctx.soc_start, reserve_soc=ctx.reserve, quantile=ctx.settings.quantile)
        buses = set(t.blocks.loc[t.blocks["vehicle_id"] == vid, "bus"])
        per_type.append(b.blocks[b.blocks["bus"].isin(buses)])
    blocks = pd.concat(per_type, ignore_index=True)
    req = ctx.required_soc([d_idx])[0]
    key = pd.MultiIndex.from_frame(t.blocks[["run", "bus"]])
    req_of = pd.Series(req, index=key)
    blocks["required_soc"] = req_of.reindex(pd.MultiIndex.from_frame(blocks[["run", "bus"]])).to_numpy()
    blocks["feasible"] = blocks["soc_min"] >= blocks["required_soc"] - 1e-12
    blocks["shortfall_kwh"] = np.maximum(blocks["required_soc"] - blocks["soc_min"], 0.0) * blocks["battery_kwh"]
    _, _, _, model_low = ctx.evaluate(bat_idx[None], [p_idx], [d_idx], points[None])
    model = pd.Series(model_low[0], index=key)
    blocks["model_soc_min"] = model.reindex(pd.MultiIndex.from_frame(blocks[["run", "bus"]])).to_numpy()
    g = blocks.groupby("bus")
    worst = blocks.loc[g["soc_min"].idxmin()].set_index("bus")
    pred = worst[["run", "soc_min", "soc_min_stop", "soc_min_stop_id", "soc_min_time_s", "required_soc", "battery_kwh",
                  "model_soc_min"]].copy()
    pred["runs"], pred["runs_feasible"] = g.size(), g["feasible"].sum()
    pred["feasible"] = pred["runs_feasible"] == pred["runs"]
    pred["shortfall_kwh"] = g["shortfall_kwh"].max()
    pred = pred.reset_index()
    vid = dict(zip(t.blocks["bus"], t.blocks["vehicle_id"]))
    pred.insert(1, "vehicle_id", pred["bus"].map(vid))
    items = ctx.cost.items(t, bat_idx, int(p_idx), int(d_idx), points)
    total = float(ctx.cost.total(bat_idx[None], [p_idx], [d_idx], points[None])[0])
    power = float(ctx.cost.power_kw[p_idx]) if layout.stations else math.nan  # (no station: depot only)
    return ChargingPlan(layout, battery, float(ctx.cost.dod[d_idx]), power,
                        float(items["investment_eur"].sum()), total, items, pred, bool(pred["feasible"].all()), source,
                        {t.stations[s]: int(points[s]) for s in np.flatnonzero(points > 0)})


def _failing(ctx: _Context) -> pd.DataFrame:
    """What the largest battery with every candidate at the largest power and points leaves short."""
    t_n = len(ctx.tables.types)
    bat = np.full(t_n, ctx.cost.battery_kwh.shape[1] - 1)
    p = int(np.argmax(ctx.cost.power_kw))
    d = int(np.argmax(ctx.cost.dod))
    points = np.full(ctx.tables.n_stations, ctx.tables.max_points)
    plan = check_plan(ctx, bat, p, d, points, "limits")
    bad = plan.predicted[~plan.predicted["feasible"]].copy()
    names = ctx.demand.stops.assign(stop_id=ctx.demand.stops["stop_id"].astype(str)).drop_duplicates("stop_id")
    name = dict(zip(names["stop_id"], names["name"]))
    bad["stop_name"] = bad["soc_min_stop_id"].astype(str).map(name).fillna("")
    hint = (f"needs a depot visit or another bus: even {max(plan.battery_kwh.values()):g} kWh and all "
            f"{ctx.tables.n_stations} candidate stops at {plan.power_kw:g} kW x {ctx.tables.max_points} points leave it short")
    out = pd.DataFrame({"bus": bad["bus"], "vehicle_id": bad["vehicle_id"], "run": bad["run"], "soc_min": bad["soc_min"],
                        "required_soc": bad["required_soc"], "stop_id": bad["soc_min_stop_id"], "stop_name": bad["stop_name"],
                        "time_s": bad["soc_min_time_s"], "shortfall_kwh": bad["shortfall_kwh"], "hint": hint})
    return out.sort_values("shortfall_kwh", ascending=False, kind="stable").reset_index(drop=True)


# --------------------------------------------------------------------------------------------
# The public function
# --------------------------------------------------------------------------------------------


def price_plan(demand, settings: BlockPlanSettings, stop_points: dict, power_kw: float, battery_kwh: float,
               source: str = "given") -> ChargingPlan:
    """A plan given by hand (stop id -> charge points, one pole power, one battery for every vehicle
    type) priced and walked by the model as its own plans are: of the settings' DoD options, the
    cheapest that passes ``block_soc`` (or the cheapest, not feasible, when none does). The power and
    the battery must be among the settings' options (``power_kw_options``, the battery grid), the stops
    among the candidates; anything else is refused with the options it may be."""
    ctx = _context(demand, settings)
    stations = list(ctx.tables.stations)
    points = np.zeros(ctx.tables.n_stations, np.intp)
    for sid, k in stop_points.items():
        if str(sid) not in stations:
            raise ParameterError(f"price_plan: stop {sid!r} is not a candidate station (candidates: "
                                 f"{', '.join(stations[:12])}{' ...' if len(stations) > 12 else ''})")
        if not (isinstance(k, (int, np.integer)) and 1 <= k <= settings.max_points):
            raise ParameterError(f"price_plan: stop {sid!r} has {k!r} points; give a whole number in 1..{settings.max_points}")
        points[stations.index(str(sid))] = int(k)
    powers = np.asarray(ctx.cost.power_kw, float)
    if not np.isclose(powers, float(power_kw)).any():
        raise ParameterError(f"price_plan: power_kw = {power_kw}; give one of the options {', '.join(f'{p:g}' for p in powers)}")
    p_idx = int(np.flatnonzero(np.isclose(powers, float(power_kw)))[0])
    bat_idx = []
    for i, vid in enumerate(ctx.tables.types):
        sizes = np.asarray(ctx.cost.battery_kwh[i], float)
        hit = np.flatnonzero(np.isclose(sizes, float(battery_kwh)))
        if not hit.size:
            raise ParameterError(f"price_plan: battery_kwh = {battery_kwh} is not an option for {vid}; give one of "
                                 f"{', '.join(f'{b:g}' for b in sizes)}")
        bat_idx.append(int(hit[0]))
    plans = [check_plan(ctx, np.array(bat_idx), p_idx, d, points, source) for d in range(ctx.cost.dod.size)]
    ok = [p for p in plans if p.feasible]
    return min(ok or plans, key=lambda p: p.cost_eur_per_year)


def plan_charging(demand, settings: BlockPlanSettings = BlockPlanSettings(), *, progress: bool = True) -> BlockPlanResult:
    """The cheapest charging plans for the simulated days of ``demand`` (see the module docs).

    Returns a :class:`BlockPlanResult`: ``plans`` (distinct, feasible first, cheapest first, at most
    ``settings.keep``; feasibility from ``block_soc``), ``best`` (the cheapest feasible, or None),
    ``failing`` (when no plan passes: per failing bus its lowest SOC, stop, time and shortfall with
    the largest battery and every candidate at the largest power and points), ``candidates`` and
    ``search``:

    * ``candidates``, ``opportunities``, ``blocks``, ``combinations`` (battery x power x DoD), ``wall_s``;
    * ``monte_carlo``: ``variants``, ``feasible``, ``feasible_share``, ``best_cost_eur_per_year``,
      ``wall_s``, ``seed``, ``workers``;
    * ``descent`` (local descent from the Monte-Carlo's best five): ``best_cost_eur_per_year``, ``rounds``;
    * ``exact`` (with ``settings.exact``): ``status`` (``"optimal"``, ``"infeasible"`` (proven: no plan
      within the limits), ``"time limit"``, ``"disagreement"``, ``"no solution"``), ``block_soc_feasible`` (block_soc's word on the exact answer),
      ``objective_eur_per_year``, ``bound_eur_per_year``, ``gap`` (a fraction), ``programs`` (count
      per status), ``disagreements`` (solver vs cost model, never raised), ``incumbent_optimal``
      (nothing solved beat the Monte-Carlo + descent best), ``wall_s``;
    * ``mc_vs_exact_gap_pct``, ``descent_vs_exact_gap_pct``: how far above the exact answer [%];
    * ``check``: ``plans_checked`` with ``block_soc``, ``walk_feasible_block_soc_infeasible``, ``wall_s``.

    The Monte-Carlo and the descent are deterministic for a seed; the exact search under a time
    limit depends on the machine's speed (its status and gap say whether it finished).
    """
    from ebussim.optimise.day_input import DayDemand

    if not isinstance(demand, DayDemand):
        raise ParameterError(f"plan_charging: demand is a {type(demand).__name__}; give DayDemand.from_runs(run folders)")
    if not isinstance(settings, BlockPlanSettings):
        raise ParameterError(f"plan_charging: settings is a {type(settings).__name__}; give BlockPlanSettings(...)")
    t0 = time.perf_counter()
    ctx = _context(demand, settings)
    search = {"candidates": ctx.tables.n_stations, "opportunities": ctx.tables.opportunities(),
              "blocks": ctx.tables.n_blocks, "combinations": int(ctx.cost.battery_kwh.shape[1] ** len(ctx.tables.types)
                                                                  * ctx.cost.power_kw.size * ctx.cost.dod.size)}
    mc_plans, search["monte_carlo"] = _monte_carlo(ctx, progress)
    pool = [(key, c, "monte-carlo") for key, c in mc_plans]
    t_d = time.perf_counter()
    descended, rounds = _descend(ctx, mc_plans[:DESCENT_STARTS])
    search["descent"] = {"starts": min(len(mc_plans), DESCENT_STARTS), "rounds": rounds,
                         "best_cost_eur_per_year": descended[0][1] if descended else math.inf,
                         "wall_s": time.perf_counter() - t_d}
    known = {k for k, _, _ in pool}
    pool += [(k, c, "monte-carlo + descent") for k, c in descended if k not in known]
    incumbent = min(pool, key=lambda p: p[1])[:2] if pool else None
    if settings.exact:
        from ebussim.optimise.block_milp import solve_exact

        ex = solve_exact(ctx, time_limit_s=settings.exact_time_limit_s, incumbent=incumbent, progress=progress)
        search["exact"] = ex.info
        if ex.key is not None:
            if not ex.info["incumbent_optimal"]:
                pool = [(ex.key, ex.cost_eur_per_year, "exact")] + [p for p in pool if p[0] != ex.key]
            for name, part in (("mc", search["monte_carlo"]), ("descent", search["descent"])):
                c = part["best_cost_eur_per_year"]
                search[f"{name}_vs_exact_gap_pct"] = (100.0 * (c - ex.cost_eur_per_year) / ex.cost_eur_per_year
                                                      if math.isfinite(c) and ex.cost_eur_per_year > 0 else math.nan)
    pool.sort(key=lambda p: (p[1], p[2] != "exact"))
    plans, checked, disagree, by_key = [], 0, 0, {}
    t_check = time.perf_counter()
    limit = int(settings.keep) * CHECKS_PER_PLAN
    with Progress("block plan: block_soc check", total=min(limit, len(pool)), unit="plans", quiet=not progress) as bar:
        for key, c, source in pool[:limit]:
            bat, p, d, points = key
            plan = check_plan(ctx, np.array(bat), p, d, np.array(points), source)
            by_key[key] = plan
            checked += 1
            disagree += not plan.feasible
            plans.append(plan)
            bar.update(checked)
            if sum(pl.feasible for pl in plans) >= settings.keep:
                break
    plans.sort(key=lambda pl: (not pl.feasible, pl.cost_eur_per_year))
    plans = plans[:settings.keep]
    best = plans[0] if plans and plans[0].feasible else None
    search["check"] = {"plans_checked": checked, "walk_feasible_block_soc_infeasible": disagree,
                       "wall_s": time.perf_counter() - t_check}
    if "exact" in search:  # block_soc's word on the exact answer (a disagreement is reported, not raised)
        answer = by_key.get(ex.key) if ex.key is not None else None
        search["exact"]["block_soc_feasible"] = None if answer is None else answer.feasible
    failing = None if best is not None else _failing(ctx)
    if failing is not None and failing.empty:  # the limits pass block_soc, yet no plan the search checked did
        search["note"] = (f"the largest battery with every candidate at the largest power and points passes block_soc, "
                          f"but none of the {checked} plans checked did (the linear walk passed them); give more "
                          "variants or exact=True")
    search["wall_s"] = time.perf_counter() - t0
    return BlockPlanResult(plans, best, search, failing, ctx.candidates)
