"""The exact optimum of the block-based charging model, as MILPs (HiGHS via :func:`scipy.optimize.milp`).

The model is :mod:`ebussim.optimise.block_walk`'s, priced by :mod:`ebussim.optimise.block_cost`.
An outer loop runs over the discrete combinations (battery per vehicle type, pole power, DoD);
their batteries and electricity are a constant of each, so inside one combination only the
stations are decided. Variables:

* ``z[s, k]`` binary: station ``s`` is built with ``k`` charge points (``sum_k z[s, k] <= 1``,
  at least one station: plans without any are depot charging, the same for every power, walked and
  priced apart); the objective is ``sum z[s, k] station_cost[k, s]`` (+ the combination's constant);
* per block ``b`` and opportunity ``j`` (a dwell at a candidate station): ``Lb`` the charge on
  arrival, after the drain since the last opportunity and the auxiliaries before the current
  flows, and ``M`` the charge when the current stops [kWh].

Rows, exactly the walk's (``pre``/``post``/``tau`` per number of points, ``k = 0``: not built):

* continuity: ``Lb[j] = M[j-1] - post(z)[j-1] - drain[j] - pre(z)[j]`` with
  ``pre(z) = pre_0 + sum_k z_k (pre_k - pre_0)``, ``post(z) = sum_k z_k post_k``
  (``M[-1]`` = the start charge);
* ``Lb >= need`` (reserve, margin, DoD), ``M <= top``, after the last opportunity
  ``M - post(z) - tail >= need``;
* charging: ``0 <= M - Lb <= sum_k z_k r tau_k`` (constant current, ``r`` the battery's
  acceptance of the pole's power) and the CV taper's lines (:data:`~ebussim.optimise.block_walk.TAPER_LINES`)
  ``M - s Lb <= top (1 - s) + s (1 - u) r tau_k + top (1 - z_k)``, ``s = exp(-kappa u tau_k)``
  (relaxed by ``top`` when ``z_k = 0``).

Greedy charging is optimal for feasibility (energy costs the same wherever it is charged), so the
MILP's feasible set is the walk's and its optimum the cheapest layout the walk passes. Every answer
is re-evaluated with the walk and the cost tables: a cost differing from the objective by more
than 1e-7 relative, or an answer the walk does not pass, is reported as a disagreement, never
raised. A combination is skipped as infeasible when even every candidate at its most points
fails (more stations and points never charge less), and as ``"bounded"`` when its constant or its
LP relaxation is not below the best cost found (the Monte-Carlo's best included), or when its MILP
with the row ``cost <= best`` has no solution. Each program gets an equal share of the time left
(at least :data:`MIN_PROGRAM_S`); one stopped by the limit keeps its incumbent and bound.
"""

from __future__ import annotations

import itertools
import math
import time
import warnings
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse
from scipy.optimize import Bounds, LinearConstraint, milp

from ebussim.optimise.block_walk import TAPER_LINES, taper_rate_per_h, taper_slope
from ebussim.progress import Progress

#: Relative tolerance of the re-evaluated cost against the program's objective.
AGREEMENT_REL_TOL = 1e-7
#: Least time a program gets while time is left [s] (an equal share of 60 s over ~100 Cairns programs
#: is too short for any; the programs come cheapest bound first, so the first ones matter most).
MIN_PROGRAM_S = 10.0
#: Share of the time limit the LP bounds may take (the rest is for the MILPs).
LP_SHARE = 0.4
#: HiGHS's relative gap on the station cost (its default 1e-4 accepts answers 0.01 % above the optimum).
MIP_REL_GAP = 1e-6


@dataclass
class ExactPlan:
    key: tuple | None  # (battery indices per type, power index, DoD index, points per station)
    cost_eur_per_year: float
    info: dict = field(default_factory=dict)


def combinations(ctx):
    """Every (battery indices per type, power index, DoD index) of the option grid."""
    t_n = len(ctx.tables.types)
    i_n = ctx.cost.battery_kwh.shape[1]
    return [(tuple(b), p, d) for b in itertools.product(range(i_n), repeat=t_n)
            for p in range(ctx.cost.power_kw.size) for d in range(ctx.cost.dod.size)]


def _program(ctx, bat, p: int, d: int):
    """(c, constraints, bounds, integrality, n_z, const) of one combination, or None when a block
    without any charging opportunity fails (the rows of the module docs, built with numpy;
    :func:`_program_loop` is the same program row by row, kept as the test's oracle)."""
    t = ctx.tables
    s_n, k_n = t.n_stations, t.max_points
    n_z = s_n * k_n
    cap = ctx.caps(np.array([bat]))[0]  # (B,)
    need = ctx.required_soc([d])[0] * cap
    top = t.soc_max * cap
    real = t.opp_seq >= 0
    n_per = real.sum(axis=1)
    empty = n_per == 0
    if np.any(ctx.soc_start * cap[empty] - t.tail_kwh[empty] < need[empty] - 1e-9):
        return None
    ob, oj = np.nonzero(real)  # the opportunities, block by block, in order
    n_o = ob.size
    o = np.arange(n_o)
    lb_col, m_col = n_z + 2 * o, n_z + 2 * o + 1
    first, last = oj == 0, oj == n_per[ob] - 1
    zcol = t.opp_station[ob, oj][:, None] * k_n + np.arange(k_n)[None, :]  # (O, K): z[s_o, k]
    pre0 = t.pre_kwh[0, ob, oj]
    dpre = (t.pre_kwh[1:, ob, oj] - pre0[None, :]).T  # (O, K)
    post = t.post_kwh[1:, ob, oj].T
    tau = t.tau_h[1:, ob, oj].T
    cap_o, top_o, need_o = cap[ob], top[ob], need[ob]
    net = np.maximum(np.minimum(float(ctx.cost.power_kw[p]) - t.aux_kw[ob, oj], t.c_max[ob] * cap_o), 0.0)
    rate = net * (1.0 - t.loss_at_1c[ob] * net / cap_o)
    kappa = taper_rate_per_h(t)[ob]
    rows, cols, vals, lo, hi = [], [], [], [], []
    n_rows = 0

    def block(n, r_of, c, v, low, high):
        """n rows; entries at rows r_of (0..n-1), columns c, values v."""
        nonlocal n_rows
        rows.append(n_rows + np.asarray(r_of, np.intp))
        cols.append(np.asarray(c, np.intp))
        vals.append(np.asarray(v, float))
        lo.append(np.broadcast_to(np.asarray(low, float), (n,)))
        hi.append(np.broadcast_to(np.asarray(high, float), (n,)))
        n_rows += n

    def per_k(r_of, zc, v):  # the nonzero z entries of rows r_of (O', ) x K
        keep = v != 0
        return np.broadcast_to(np.asarray(r_of)[:, None], v.shape)[keep], zc[keep], v[keep]

    block(s_n, np.repeat(np.arange(s_n), k_n), np.arange(n_z), np.ones(n_z), -np.inf, 1.0)  # one k per station
    block(1, np.zeros(n_z, np.intp), np.arange(n_z), np.ones(n_z), 1.0, np.inf)  # at least one station
    # continuity: Lb[o] + sum z (pre_k - pre_0) - M[o-1] + sum z' post_k[o-1] = -drain - pre_0 (+ start)
    prev = o[~first] - 1
    pr, pc, pv = per_k(o, zcol, dpre)
    qr, qc, qv = per_k(o[~first], zcol[prev], post[prev])
    rhs = -t.drain_kwh[ob, oj] - pre0 + np.where(first, ctx.soc_start * cap_o, 0.0)
    block(n_o, np.concatenate([o, pr, o[~first], qr]), np.concatenate([lb_col, pc, m_col[prev], qc]),
          np.concatenate([np.ones(n_o), pv, -np.ones(prev.size), qv]), rhs, rhs)
    block(n_o, np.repeat(o, 2), np.column_stack([m_col, lb_col]).ravel(), np.tile([1.0, -1.0], n_o), 0.0, np.inf)
    cr, cc, cv = per_k(o, zcol, -(rate[:, None] * tau))  # M - Lb - sum z r tau_k <= 0
    block(n_o, np.concatenate([np.repeat(o, 2), cr]), np.concatenate([np.column_stack([m_col, lb_col]).ravel(), cc]),
          np.concatenate([np.tile([1.0, -1.0], n_o), cv]), -np.inf, 0.0)
    oo, kk = np.nonzero(tau > 0)
    for u in TAPER_LINES[1:]:  # M - e Lb + top z <= top (1 - e) + e (1 - u) r tau + top
        e = taper_slope(kappa[oo], u, tau[oo, kk])
        n = oo.size
        block(n, np.tile(np.arange(n), 3), np.concatenate([m_col[oo], lb_col[oo], zcol[oo, kk]]),
              np.concatenate([np.ones(n), -e, top_o[oo]]), -np.inf,
              top_o[oo] * (1.0 - e) + e * (1.0 - u) * rate[oo] * tau[oo, kk] + top_o[oo])
    ol = o[last]  # after the last opportunity: M - sum z post_k - tail >= need
    fr, fc, fv = per_k(np.arange(ol.size), zcol[ol], -post[ol])
    block(ol.size, np.concatenate([np.arange(ol.size), fr]), np.concatenate([m_col[ol], fc]),
          np.concatenate([np.ones(ol.size), fv]), need_o[ol] + t.tail_kwh[ob[ol]], np.inf)
    n_vars = n_z + 2 * n_o
    a = sparse.csr_array((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n_rows, n_vars))
    lower, upper = np.zeros(n_vars), np.ones(n_vars)
    upper[:n_z] = (np.arange(k_n)[None, :] < t.useful_points[:, None]).ravel()  # more points than useful only cost
    lower[lb_col] = lower[m_col] = need_o
    upper[lb_col] = upper[m_col] = np.maximum(top_o, need_o)
    c = np.zeros(n_vars)
    c[:n_z] = ctx.cost.station_eur_per_year[p, 1:, :].T.ravel()
    integrality = np.zeros(n_vars)
    integrality[:n_z] = 1
    const = float(ctx.cost.fleet_eur_per_year(np.array([bat]), [p], [d])[0])
    return c, LinearConstraint(a, np.concatenate(lo), np.concatenate(hi)), Bounds(lower, upper), integrality, n_z, const


def _program_loop(ctx, bat, p: int, d: int):
    """:func:`_program` row by row (the test's oracle)."""
    t = ctx.tables
    s_n, k_n = t.n_stations, t.max_points
    n_z = s_n * k_n
    cap = ctx.caps(np.array([bat]))[0]  # (B,)
    need = ctx.required_soc([d])[0] * cap
    top = t.soc_max * cap
    power = float(ctx.cost.power_kw[p])
    kappa = taper_rate_per_h(t)
    real = t.opp_seq >= 0
    var = -np.ones(t.opp_seq.shape, np.intp)
    var[real] = np.arange(int(real.sum()))
    n_o = int(real.sum())
    lb_col = n_z + 2 * var  # Lb[b, j]
    m_col = lb_col + 1  # M[b, j]
    n_vars = n_z + 2 * n_o
    rows, cols, vals, lo, hi = [], [], [], [], []
    r = 0

    def row(cs, vs, low, high):
        nonlocal r
        rows.extend([r] * len(cs))
        cols.extend(cs)
        vals.extend(vs)
        lo.append(low)
        hi.append(high)
        r += 1

    def zc(s, k):
        return s * k_n + (k - 1)

    for s in range(s_n):
        row([zc(s, k) for k in range(1, k_n + 1)], [1.0] * k_n, -np.inf, 1.0)
    row(list(range(n_z)), [1.0] * n_z, 1.0, np.inf)  # at least one station (no station: priced apart, depot only)
    lower = np.full(n_vars, 0.0)
    upper = np.full(n_vars, 1.0)
    for s in range(s_n):  # more points than useful only cost (the same plug windows)
        upper[[zc(s, k) for k in range(t.useful_points[s] + 1, k_n + 1)]] = 0.0
    for b in range(t.n_blocks):
        js = np.flatnonzero(real[b])
        start = ctx.soc_start * cap[b]
        if js.size == 0:
            if start - t.tail_kwh[b] < need[b] - 1e-9:
                return None
            continue
        for j in js:
            s = int(t.opp_station[b, j])
            cs, vs = [lb_col[b, j]], [1.0]
            for k in range(1, k_n + 1):
                dpre = t.pre_kwh[k, b, j] - t.pre_kwh[0, b, j]
                if dpre:
                    cs.append(zc(s, k))
                    vs.append(dpre)
            rhs = -t.drain_kwh[b, j] - t.pre_kwh[0, b, j]
            if j == js[0]:
                rhs += start
            else:
                sp = int(t.opp_station[b, j - 1])
                cs.append(m_col[b, j - 1])
                vs.append(-1.0)
                for k in range(1, k_n + 1):
                    if t.post_kwh[k, b, j - 1]:
                        cs.append(zc(sp, k))
                        vs.append(t.post_kwh[k, b, j - 1])
            row(cs, vs, rhs, rhs)
            lower[lb_col[b, j]], upper[lb_col[b, j]] = need[b], max(top[b], need[b])
            lower[m_col[b, j]], upper[m_col[b, j]] = need[b], max(top[b], need[b])
            net = max(min(power - t.aux_kw[b, j], t.c_max[b] * cap[b]), 0.0)
            rate = net * (1.0 - t.loss_at_1c[b] * net / cap[b])
            row([m_col[b, j], lb_col[b, j]], [1.0, -1.0], 0.0, np.inf)
            cs, vs = [m_col[b, j], lb_col[b, j]], [1.0, -1.0]
            for k in range(1, k_n + 1):
                q = rate * t.tau_h[k, b, j]
                if q:
                    cs.append(zc(s, k))
                    vs.append(-q)
            row(cs, vs, -np.inf, 0.0)
            for k in range(1, k_n + 1):
                tau = t.tau_h[k, b, j]
                if tau <= 0:
                    continue
                for u in TAPER_LINES[1:]:  # the CV taper's lines, relaxed by top where k points are not built
                    e = float(taper_slope(kappa[b], u, tau))
                    row([m_col[b, j], lb_col[b, j], zc(s, k)], [1.0, -e, top[b]], -np.inf,
                        top[b] * (1.0 - e) + e * (1.0 - u) * rate * tau + top[b])
        jl = js[-1]
        sl = int(t.opp_station[b, jl])
        cs, vs = [m_col[b, jl]], [1.0]
        for k in range(1, k_n + 1):
            if t.post_kwh[k, b, jl]:
                cs.append(zc(sl, k))
                vs.append(-t.post_kwh[k, b, jl])
        row(cs, vs, need[b] + t.tail_kwh[b], np.inf)
    a = sparse.csr_array((np.array(vals, float), (np.array(rows), np.array(cols))), shape=(r, n_vars))
    c = np.zeros(n_vars)
    for s in range(s_n):
        for k in range(1, k_n + 1):
            c[zc(s, k)] = ctx.cost.station_eur_per_year[p, k, s]
    integrality = np.zeros(n_vars)
    integrality[:n_z] = 1
    const = float(ctx.cost.fleet_eur_per_year(np.array([bat]), [p], [d])[0])
    return c, LinearConstraint(a, np.array(lo), np.array(hi)), Bounds(lower, upper), integrality, n_z, const


def solve_exact(ctx, *, time_limit_s: float = 60.0, incumbent=None, progress: bool = True,
                mip_rel_gap: float = MIP_REL_GAP) -> ExactPlan:
    """The cheapest plan of the block model (see the module docs); ``info``: status, objective, bound,
    gap, wall_s, programs (solved, infeasible, bounded, time limit), disagreements.

    ``incumbent``: ``(key, cost_eur_per_year)`` of a plan the walk passes (the Monte-Carlo's best):
    combinations whose constant is not below it are not solved, and when none of the solved ones is
    cheaper it is the answer (``info["incumbent_optimal"]``)."""
    t0 = time.perf_counter()
    t = ctx.tables
    combos = combinations(ctx)
    s_n, k_max = t.n_stations, t.max_points
    bat = np.array([c[0] for c in combos], np.intp).reshape(len(combos), -1)
    p_idx = np.array([c[1] for c in combos], np.intp)
    d_idx = np.array([c[2] for c in combos], np.intp)
    full = np.full((len(combos), s_n), k_max)
    possible, _, _, _ = ctx.evaluate(bat, p_idx, d_idx, full)
    none_ok, _, _, _ = ctx.evaluate(bat, p_idx, d_idx, np.zeros_like(full))
    fleet = ctx.cost.fleet_eur_per_year(bat, p_idx, d_idx)
    cheapest_station = ctx.cost.station_eur_per_year[:, 1:, :].min(axis=(1, 2))  # (P,)
    bound = fleet + cheapest_station[p_idx]  # the programs build at least one station
    status = np.array(["infeasible"] * len(combos), dtype=object)
    status[possible] = "not solved"
    best_cost, best_key = math.inf, None
    # Plans without stations (depot charging only, the same for every power) are walked directly.
    depot = ctx.cost.fleet_eur_per_year(bat, np.full(len(combos), ctx.cost.depot_only), d_idx)
    for i in np.flatnonzero(none_ok):
        if depot[i] < best_cost:
            best_cost, best_key = float(depot[i]), (tuple(combos[i][0]), 0, int(d_idx[i]), (0,) * s_n)
    inc_key, incumbent = (None, math.inf) if incumbent is None else (incumbent[0], float(incumbent[1]))
    disagreements, messages = [], []
    proven = np.where(possible, bound, math.inf)  # lower bound per combination
    order = [i for i in np.argsort(bound, kind="stable") if possible[i]]
    programs = {}

    def cutoff():
        return min(best_cost, incumbent) * (1 - 1e-12)

    # A smaller DoD only raises the SOC a block must keep, so with the same batteries and power its
    # layouts are a subset: a lower bound on the station cost at one DoD holds at every smaller one.
    group = {}
    for i in order:
        group.setdefault((combos[i][0], combos[i][1]), []).append(i)

    def station_bound(i, station_lb):
        for j in group[(combos[i][0], combos[i][1])]:
            if ctx.cost.dod[d_idx[j]] <= ctx.cost.dod[d_idx[i]]:
                proven[j] = max(proven[j], fleet[j] + station_lb)

    # Phase 1: the LP relaxation at the deepest DoD of each (batteries, power) (~0.2 s on Cairns)
    # bounds the whole group far tighter than its constant, and orders phase 2.
    heads = sorted(((max(g, key=lambda i: (ctx.cost.dod[d_idx[i]], -i)), g) for g in group.values()),
                   key=lambda hg: min(bound[i] for i in hg[1]))
    with Progress("block plan: exact, LP bounds", total=len(heads), unit="programs", quiet=not progress) as bar:
        for n_done, (i, g) in enumerate(heads):
            bar.update(n_done + 1)
            if min(proven[j] for j in g) >= cutoff() or time.perf_counter() - t0 > LP_SHARE * time_limit_s:
                continue  # (a group left without its LP keeps its constants as bounds)
            prog = _program(ctx, combos[i][0], int(p_idx[i]), int(d_idx[i]))
            if prog is None:  # a block cannot pass even without charging needs: infeasible at every DoD <= this
                station_bound(i, math.inf)
                continue
            c, cons, bnds, integ, n_z, const = prog
            try:
                lp = milp(c, constraints=cons, bounds=bnds, options={"disp": False})
            except Exception as exc:  # a solver failure is a result, never the run's end
                messages.append(f"combination {i}: HiGHS failed on the LP: {exc}")
                lp = None
            if lp is not None and lp.status == 2:
                station_bound(i, math.inf)
            elif lp is not None and lp.status == 0:
                station_bound(i, float(lp.fun))
                programs[i] = prog
    for i in order:
        if not math.isfinite(proven[i]):
            status[i] = "infeasible"
        elif i not in programs:
            programs[i] = None  # built when its turn comes
    # Phase 2: the MILPs, cheapest LP bound first; each gets an equal share of the time left, at
    # least MIN_PROGRAM_S while time is left.
    order2 = sorted(programs, key=lambda i: (proven[i], i))
    with Progress("block plan: exact (MILP)", total=len(order2), unit="programs", quiet=not progress) as bar:
        for n_done, i in enumerate(order2):
            if proven[i] >= cutoff():
                status[i] = "bounded"
                bar.update(n_done + 1)
                continue
            left = time_limit_s - (time.perf_counter() - t0)
            if left <= 0:
                break
            todo = sum(1 for j in order2[n_done:] if proven[j] < cutoff())
            if programs[i] is None:  # no LP yet (a shallower DoD's bounds it): its own LP first, ~4x cheaper
                programs[i] = _program(ctx, combos[i][0], int(p_idx[i]), int(d_idx[i]))
                if programs[i] is None:
                    status[i], proven[i] = "infeasible", math.inf
                    bar.update(n_done + 1)
                    continue
                c, cons, bnds, integ, n_z, const = programs[i]
                try:
                    lp = milp(c, constraints=cons, bounds=bnds, options={"disp": False})
                except Exception as exc:
                    messages.append(f"combination {i}: HiGHS failed on the LP: {exc}")
                    lp = None
                if lp is not None and lp.status == 2:
                    status[i], proven[i] = "infeasible", math.inf
                    bar.update(n_done + 1)
                    continue
                if lp is not None and lp.status == 0:
                    station_bound(i, float(lp.fun))
                if proven[i] >= cutoff():
                    status[i] = "bounded"
                    bar.update(n_done + 1)
                    continue
            c, cons, bnds, integ, n_z, const = programs[i]
            target = min(best_cost, incumbent)
            rows = [cons]
            if math.isfinite(target):  # only a cheaper plan is wanted: HiGHS prunes by it (Cairns: 2-5 s, not 20-30 s)
                rows.append(LinearConstraint(sparse.csr_array(c[None, :]), -np.inf, target * (1 - 1e-9) - const))
            try:
                res = milp(c, constraints=rows, bounds=bnds, integrality=integ,
                           options={"time_limit": min(left, max(left / max(todo, 1), MIN_PROGRAM_S)),
                                    "mip_rel_gap": mip_rel_gap, "disp": False})
            except Exception as exc:  # a solver failure is a result, never the run's end
                status[i] = "failed"
                messages.append(f"combination {i}: HiGHS failed: {exc}")
                bar.update(n_done + 1)
                continue
            dual = getattr(res, "mip_dual_bound", None)
            if res.status == 2:  # nothing below the target: bounded by it
                if math.isfinite(target):
                    status[i] = "bounded"
                    station_bound(i, target - const)
                else:
                    status[i], proven[i] = "infeasible", math.inf
            elif res.x is None:
                status[i] = "time limit" if res.status == 1 else "failed"
                messages.append(f"combination {i}: {res.message}")
                if dual is not None and np.isfinite(dual):  # (with the cutoff row: a bound below the target)
                    station_bound(i, min(float(dual), target - const))
            else:
                z = np.round(res.x[:n_z]).reshape(s_n, k_max)
                points = (z * np.arange(1, k_max + 1)[None, :]).sum(axis=1).astype(np.intp)
                objective = float(res.fun) + const
                ok, cost, _, _ = ctx.evaluate(np.array([combos[i][0]]), [p_idx[i]], [d_idx[i]], points[None])
                cost = float(cost[0])
                where = (f"battery {[float(ctx.cost.battery_kwh[ti, bi]) for ti, bi in enumerate(combos[i][0])]} kWh, "
                         f"{ctx.cost.power_kw[p_idx[i]]:g} kW, DoD {ctx.cost.dod[d_idx[i]]:g}")
                if not math.isclose(cost, objective, rel_tol=AGREEMENT_REL_TOL, abs_tol=1e-6):
                    disagreements.append(f"{where}: the MILP's objective {objective:,.4f} EUR/year differs from the cost "
                                         f"of its stations {cost:,.4f} by {(objective - cost) / cost:.2e} relative; "
                                         "the cost of the stations is kept")
                if not ok[0]:
                    disagreements.append(f"{where}: the MILP's layout fails the linear walk (solver tolerance); not kept")
                elif cost < best_cost:
                    best_cost, best_key = cost, (tuple(combos[i][0]), int(p_idx[i]), int(d_idx[i]), tuple(points))
                status[i] = "optimal" if res.status == 0 else "time limit"
                if dual is not None and np.isfinite(dual):  # (with the cutoff row: a bound below the target)
                    station_bound(i, min(float(dual), target - const))
            bar.update(n_done + 1, note=f"best {min(best_cost, incumbent):,.0f} EUR/year")
    late = (status == "not solved") & (proven >= min(best_cost, incumbent) * (1 - 1e-12))
    status[late] = "bounded"  # their LP bound already rules them out
    # combinations left unsolved keep their constant as bound; bounded ones cannot beat the best
    open_ = np.isin(status.astype(str), ["not solved", "time limit", "failed"])
    incumbent_optimal = inc_key is not None and incumbent <= best_cost
    if incumbent_optimal:  # nothing solved beats the incumbent: it is the answer
        best_key, best_cost = inc_key, incumbent
    lower = min([best_cost] + [float(x) for x in proven[open_]])
    optimal = not open_.any() and not disagreements
    gap = (best_cost - lower) / best_cost if math.isfinite(best_cost) and best_cost > 0 else (0.0 if optimal else math.inf)
    counts = {s: int((status == s).sum()) for s in ("optimal", "infeasible", "bounded", "time limit", "not solved", "failed")}
    if optimal:
        state = "optimal" if math.isfinite(best_cost) else "infeasible"  # (infeasible: proven, nothing passes)
    else:
        state = "disagreement" if disagreements else "time limit" if math.isfinite(best_cost) else "no solution"
    info = {"status": state, "objective_eur_per_year": best_cost, "bound_eur_per_year": lower, "gap": max(gap, 0.0),
            "programs": counts, "wall_s": time.perf_counter() - t0, "disagreements": tuple(disagreements),
            "messages": tuple(messages), "solver": "HiGHS (scipy.optimize.milp)", "incumbent_optimal": incumbent_optimal}
    if disagreements:
        warnings.warn("block plan exact: " + "; ".join(disagreements), RuntimeWarning, stacklevel=2)
    return ExactPlan(best_key, best_cost, info)


def brute_force(ctx, max_layouts: int = 200_000):
    """The cheapest plan by walking every layout of every combination (tests; tiny instances only).
    Returns (key, cost) like :func:`solve_exact`."""
    s_n, k_max = ctx.tables.n_stations, ctx.tables.max_points
    layouts = np.array(list(itertools.product(range(k_max + 1), repeat=s_n)), np.intp).reshape(-1, s_n)
    combos = combinations(ctx)
    if len(layouts) * len(combos) > max_layouts:
        raise ValueError(f"brute_force: {len(layouts) * len(combos)} layouts, above {max_layouts}")
    best = (None, math.inf)
    for bat, p, d in combos:
        n = len(layouts)
        ok, cost, _, _ = ctx.evaluate(np.tile(bat, (n, 1)), np.full(n, p), np.full(n, d), layouts)
        cost = np.where(ok, cost, math.inf)
        i = int(np.argmin(cost))
        if cost[i] < best[1]:
            best = ((tuple(bat), p, d, tuple(layouts[i])), float(cost[i]))
    return best
