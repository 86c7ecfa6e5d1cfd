"""The exact optimum of the charging-variant model, as a mixed-integer linear program.

The Monte-Carlo search (:mod:`ebussim.optimise.montecarlo`) samples variants; this module
proves which one is cheapest. For each (DoD, charging time) of the search space the model of
:mod:`ebussim.optimise.model` is written as a binary program and solved with HiGHS through
:func:`scipy.optimize.milp`; the overall optimum is the cheapest of them. With the DoD and the
charging time fixed, every cost is a table look-up except a station's infrastructure, which
depends on the *largest* power of the lines charging there; that maximum is linearised over
the few distinct power levels a station can see. Variables (all binary):

* ``y[l, c]``: line ``l`` uses its charging pattern ``c`` (only feasible patterns that avoid
  overloaded poles get a variable), exactly one per line;
* ``x[s]``: station ``s`` is built; a line charges at a station iff it is built
  (``sum_{c with bit j} y[l, c] = x[s]`` for ``s = candidates[j]``), and an overloaded pole
  forces ``x[s] = 0``;
* ``w[s, k]``: station ``s`` is built for its ``k``-th power level ``L_s[k]`` *or higher*
  (the sorted distinct powers of the patterns through it): ``w[s, 0] = x[s]``,
  ``w[s, k + 1] <= w[s, k]``. A line whose pattern draws ``L_s[k]`` needs that level
  (``sum_{c: P_c = L_s[k]} y[l, c] <= w[s, k]``, one row per line and level), and the level
  reached must be drawn by some line (``w[s, k] - w[s, k + 1] <= sum_{l, c: P_c = L_s[k]}
  y[l, c]``): together they pin it to the maximum, whatever the shape of the cost. The level's
  cost is the sum of its steps, ``sum_k w[s, k] (cost(L_s[k]) - cost(L_s[k - 1]))``. (The
  first formulation had a row per line and threshold over every pattern above it, 1.8 M
  nonzeros for one Terre Haute program against 143 k now, and no "drawn" rows for a cost
  rising with power.)

The objective is the lines' costs plus each built level's infrastructure and queueing cost,
exactly the sum :meth:`Model.evaluate` computes, at *every* feasible point (not only at the
optimum), so an incumbent a time limit leaves is priced right too; every solution is
re-evaluated with it, and a difference above 1e-7 is reported as a disagreement (a warning and
:attr:`ExactResult.disagreements`), never raised.

The combinations are solved in the order of their lower bound (the lines' cheapest patterns,
a constant of each program, plus any negative cost); one whose bound is not below the best
cost found so far (or the ``incumbent_eur_per_year`` given, e.g. the Monte-Carlo best) cannot
hold the optimum and is not solved (status ``"bounded"``). Each program gets an equal share of the time left.
:func:`brute_force_optimum` enumerates all ``2^S`` station sets of a small network to check
the program.
"""

from __future__ import annotations

import math
import numbers
import time
import warnings
from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.optimize import Bounds, LinearConstraint, milp

from ebussim.errors import ParameterError
from ebussim.optimise import cost as C
from ebussim.optimise.model import REASONS, Model

#: Status of one (DoD, charging time) combination in :attr:`ExactResult.status`.
STATUSES = ("optimal", "infeasible", "bounded", "time limit", "not solved", "failed")

#: Relative tolerance of the re-evaluated cost against the program's objective.
AGREEMENT_REL_TOL = 1e-7


@dataclass(frozen=True)
class ExactResult:
    """The cheapest variant of a model, with the proof HiGHS gives for it.

    Attributes
    ----------
    cost_eur_per_year : float
        Total yearly cost of the best variant found, from :meth:`Model.evaluate`; ``inf`` when
        no (DoD, charging time) has a feasible variant.
    built : ndarray of bool, (S,)
        Stations built by it (columns of ``Model.stations``); all False when infeasible.
    dod_index, time_index : int
        Its indices into ``SearchSpace.dod_options`` / ``charge_time_s_options``; -1 when
        infeasible.
    dod, charge_time_s : float
        The same as values (nan when infeasible).
    station_ids : tuple
        Ids of the built stations.
    cost_by_combination_eur_per_year : ndarray, (n_dod, n_time)
        Best cost per (DoD, charging time): ``inf`` where it has no feasible variant, ``nan``
        where none was found (a time limit, or ``"bounded"``: its lower bound is not below the best).
    bound_by_combination_eur_per_year : ndarray, (n_dod, n_time)
        Proven lower bound per combination (equal to its cost when optimal; ``-inf`` when
        nothing is known).
    status : ndarray of str, (n_dod, n_time)
        One of :data:`STATUSES` per combination.
    messages : tuple of str
        The solver's message per combination and why infeasible ones are.
    lower_bound_eur_per_year : float
        Proven lower bound of the overall optimum.
    mip_gap : float
        ``(cost - lower bound) / cost`` of the overall optimum: ~0 when proven (up to the
        solver's tolerance), larger when a time limit stopped it.
    optimal : bool
        True when every combination was solved to optimality (or shown infeasible).
    wall_time_s : float
        Time taken [s], building the programs included.
    solver : str
        ``"HiGHS (scipy.optimize.milp)"`` or ``"brute force"``.
    disagreements : tuple of str
        Combinations whose re-evaluated cost differed from the program's objective by more than
        :data:`AGREEMENT_REL_TOL` (empty when they agree); the cost kept is the re-evaluated one.
    """

    cost_eur_per_year: float
    built: np.ndarray
    dod_index: int
    time_index: int
    dod: float
    charge_time_s: float
    station_ids: tuple
    cost_by_combination_eur_per_year: np.ndarray
    bound_by_combination_eur_per_year: np.ndarray
    status: np.ndarray
    messages: tuple
    lower_bound_eur_per_year: float
    mip_gap: float
    optimal: bool
    wall_time_s: float
    solver: str
    disagreements: tuple = ()

    @property
    def feasible(self) -> bool:
        """True when a feasible variant was found."""
        return bool(np.isfinite(self.cost_eur_per_year))


# --------------------------------------------------------------------------------------------
# The program for one (DoD, charging time)
# --------------------------------------------------------------------------------------------


@dataclass
class _Program:
    """The MILP of one (d, t), or why it has no feasible variant (``infeasible`` set)."""

    c: np.ndarray | None = None
    constraints: LinearConstraint | None = None
    n_y: int = 0
    n_stations: int = 0
    offset_eur_per_year: float = 0.0  # sum of each line's cheapest pattern, taken out of c
    infeasible: str = ""

    @property
    def lower_bound_eur_per_year(self) -> float:
        """No variant of the program costs less: the offset plus every negative cost taken."""
        return self.offset_eur_per_year + float(np.minimum(self.c, 0.0).sum())


class _Rows:
    """Sparse constraint rows collected as COO triplets."""

    def __init__(self):
        self.rows, self.cols, self.vals, self.lo, self.hi = [], [], [], [], []
        self.n = 0

    def add(self, cols, vals, lo, hi):
        cols = np.asarray(cols, np.intp)
        self.rows.append(np.full(cols.size, self.n, np.intp))
        self.cols.append(cols)
        self.vals.append(np.broadcast_to(np.asarray(vals, float), cols.shape))
        self.lo.append(lo)
        self.hi.append(hi)
        self.n += 1

    def constraint(self, n_vars):
        a = sparse.csr_array(
            (np.concatenate(self.vals), (np.concatenate(self.rows), np.concatenate(self.cols))), shape=(self.n, n_vars)
        )
        return LinearConstraint(a, np.array(self.lo, float), np.array(self.hi, float))


def _program(model: Model, d: int, t: int) -> _Program:
    n_st = model.n_stations
    overloaded = np.asarray(model.pole_overloaded[t], bool)
    # Feasible patterns of each line that avoid overloaded poles: the others never get a variable.
    patterns = []
    why = []
    for line in model.lines:
        codes = np.arange(line.reason.shape[2])
        ok = line.reason[d, t] == 0
        bad_mask = 0
        for j, s in enumerate(line.candidates):
            if overloaded[s]:
                bad_mask |= 1 << j
        usable = ok & ((codes & bad_mask) == 0)
        if not usable.any():
            if ok.any():
                why.append(f"line {line.name}: {REASONS[8]} at every station of its feasible charging patterns")
            else:
                bits = int(np.bitwise_or.reduce(line.reason[d, t, 1:])) if codes.size > 1 else 1
                why.append(f"line {line.name}: no feasible charging pattern ({'; '.join(REASONS[b] for b in REASONS if bits & b)})")
        patterns.append(codes[usable])
    if why:
        return _Program(infeasible="; ".join(why))

    # Variable layout: y (all lines' patterns), then x (S), then z (levels of every station).
    y_start = np.cumsum([0] + [p.size for p in patterns])
    n_y = int(y_start[-1])
    x0 = n_y
    cost = np.empty(n_y)
    power = np.empty(n_y)
    offset = 0.0
    for li, (line, codes) in enumerate(zip(model.lines, patterns)):
        sl = slice(y_start[li], y_start[li + 1])
        c_line = line.cost_eur_per_year[d, t, codes]
        # Each line picks exactly one pattern, so its cheapest cost is a constant: taking it out
        # keeps the objective small and HiGHS's relative gap meaningful for what is decided.
        offset += float(c_line.min())
        cost[sl] = c_line - c_line.min()
        power[sl] = line.power_kw[d, t, codes]

    rows = _Rows()
    for li, codes in enumerate(patterns):
        rows.add(np.arange(y_start[li], y_start[li + 1]), 1.0, 1.0, 1.0)

    z_cost = []
    n_z = 0
    level_rows = []  # (station, first w column, levels, pattern columns per line) for the linking rows
    for s in range(n_st):
        # Columns (and powers) of the patterns through s, per line.
        through = []
        for li, j in model.station_lines[s]:
            codes = patterns[li]
            has = ((codes >> j) & 1).astype(bool)
            through.append(y_start[li] + np.flatnonzero(has))
        for cols in through:  # consistency: a line charges at s iff s is built
            rows.add(np.append(cols, x0 + s), np.append(np.ones(cols.size), -1.0), 0.0, 0.0)
        all_cols = np.concatenate(through) if through else np.zeros(0, np.intp)
        levels = np.unique(power[all_cols])
        level_rows.append((s, n_z, levels, through))
        infra = np.zeros(levels.size)
        if levels.size:
            infra = C.infrastructure_tco_eur_per_year(
                levels, np.full(levels.size, model.use_hours[t, s]), np.full(levels.size, bool(model.terminal[s])),
                model.assumptions, validate=False,
            ).total_eur_per_year
        level_cost = np.asarray(infra, float) + model.wait_eur_per_year[t, s]
        # w[s, k] = "built for level k or higher": the cost of level K is the sum of the steps up to it
        z_cost.append(np.diff(level_cost, prepend=0.0))
        n_z += levels.size
    w0 = x0 + n_st
    n_vars = w0 + n_z
    for s, start, levels, through in level_rows:
        if levels.size == 0:
            continue
        wc = w0 + start + np.arange(levels.size)
        rows.add([wc[0], x0 + s], [1.0, -1.0], 0.0, 0.0)  # some level iff built
        for k in range(levels.size - 1):  # levels are cumulative: w[k + 1] <= w[k]
            rows.add([wc[k + 1], wc[k]], [1.0, -1.0], -np.inf, 0.0)
        # A line's pattern at level k needs the station built for level k or higher (one row per
        # line and level: a line takes one pattern, so the sum is at most one).
        all_cols = np.concatenate(through)
        for cols in through:
            k_of = np.searchsorted(levels, power[cols])
            order = np.argsort(k_of, kind="stable")
            ks, first = np.unique(k_of[order], return_index=True)
            for k, group in zip(ks, np.split(cols[order], first[1:])):
                if k > 0:
                    rows.add(np.append(group, wc[k]), np.append(np.ones(group.size), -1.0), -np.inf, 0.0)
        # The station's level must also be drawn by some line (w[k] - w[k + 1] <= the patterns
        # at level k). Without these rows the level is only bounded from below: the *optimum*
        # takes the maximum when the cost rises with power, but another feasible point may sit
        # on a higher level and cost more than its station set does (Model.evaluate). HiGHS
        # returns such points as incumbents when a time limit stops it (Terre Haute --exact
        # --vary: 0.04 % above evaluate, which raised). With them every feasible point's
        # objective is the cost of its stations, whatever the shape of the cost.
        if levels.size > 1:
            k_all = np.searchsorted(levels, power[all_cols])
            order = np.argsort(k_all, kind="stable")
            ks, first = np.unique(k_all[order], return_index=True)
            for k, at in zip(ks, np.split(all_cols[order], first[1:])):
                head = [wc[k], wc[k + 1]] if k + 1 < levels.size else [wc[k]]
                rows.add(np.append(head, at), np.concatenate([[1.0, -1.0][:len(head)], -np.ones(at.size)]), -np.inf, 0.0)

    c = np.concatenate([cost, np.zeros(n_st), *z_cost])
    return _Program(c, rows.constraint(n_vars), n_y, n_st, offset)


def _station_upper_bounds(model: Model, t: int, prog: _Program) -> np.ndarray:
    ub = np.ones(prog.c.size)
    ub[prog.n_y + np.flatnonzero(np.asarray(model.pole_overloaded[t], bool))] = 0.0
    return ub


# --------------------------------------------------------------------------------------------
# Public functions
# --------------------------------------------------------------------------------------------


def exact_optimum(model: Model, *, time_limit_s: float = 60.0, mip_rel_gap: float = 1e-9,
                  incumbent_eur_per_year: float = math.inf) -> ExactResult:
    """The cheapest variant of ``model``, proven by solving one MILP per (DoD, charging time).

    Parameters
    ----------
    model : Model
        From :func:`ebussim.optimise.model.build_model`.
    time_limit_s : float
        Wall-time budget for all the programs together [s], > 0. Each program gets what is
        left; one stopped by it reports its best solution and bound, later ones are not solved.
    mip_rel_gap : float
        HiGHS's relative optimality tolerance, in [0, 1), on the part of the cost the choice
        changes (the lines' cheapest patterns are a constant taken out first). HiGHS's default
        (1e-4) would accept solutions up to 0.01 % above the optimum.
    incumbent_eur_per_year : float
        The cost of a known feasible variant (e.g. the Monte-Carlo best; default none): a
        combination whose lower bound is not below it is not solved (status ``"bounded"``).

    Returns
    -------
    ExactResult
        An infeasible search space is not an error: the result has ``cost_eur_per_year = inf``,
        ``feasible`` False and says in ``messages`` which line cannot be served and why.

    Warns
    -----
    RuntimeWarning
        When the time limit stopped a program: the result is the best found, with
        ``optimal`` False and its ``mip_gap``; and when a re-evaluated cost disagrees with the
        program's objective (see ``disagreements``).

    Raises
    ------
    ParameterError
        For a time limit or gap out of range.
    """
    if not (_is_number(time_limit_s) and time_limit_s > 0):
        raise ParameterError(f"exact_optimum: time_limit_s = {time_limit_s!r}: give a wall-time budget > 0 s")
    if not (_is_number(mip_rel_gap) and 0 <= mip_rel_gap < 1):
        raise ParameterError(f"exact_optimum: mip_rel_gap = {mip_rel_gap!r}: give a relative tolerance in [0, 1), e.g. 1e-9")
    if not (isinstance(incumbent_eur_per_year, numbers.Real) and not math.isnan(incumbent_eur_per_year)):
        raise ParameterError(f"exact_optimum: incumbent_eur_per_year = {incumbent_eur_per_year!r}: give a cost in EUR/year, "
                             "or inf for none")
    start = time.perf_counter()
    space = model.space
    shape = (space.n_dod, space.n_time)
    costs = np.full(shape, np.nan)
    bounds = np.full(shape, -np.inf)
    status = np.full(shape, "not solved", dtype=object)
    solutions = {}
    messages = []
    disagreements = []
    programs = {}
    for d in range(space.n_dod):
        for t in range(space.n_time):
            prog = programs[d, t] = _program(model, d, t)
            if prog.infeasible:
                costs[d, t], bounds[d, t], status[d, t] = np.inf, np.inf, "infeasible"
            else:
                bounds[d, t] = prog.lower_bound_eur_per_year  # before any station: the lines' cheapest patterns
    best = float(incumbent_eur_per_year)
    order = sorted((k for k, p in programs.items() if not p.infeasible), key=lambda k: programs[k].lower_bound_eur_per_year)
    for i, (d, t) in enumerate(order):
        prog = programs[d, t]
        where = f"DoD {space.dod_options[d]:g}, charging time {space.charge_time_s_options[t]:g} s"
        if prog.lower_bound_eur_per_year >= best:
            status[d, t] = "bounded"
            messages.append(f"{where}: not solved, its lower bound {prog.lower_bound_eur_per_year:,.2f} EUR/year is not below "
                            f"the best found, {best:,.2f}")
            continue
        left_s = time_limit_s - (time.perf_counter() - start)
        if left_s <= 0:
            messages.append(f"{where}: not solved, the time limit of {time_limit_s:g} s was used up")
            continue
        share_s = left_s / sum(1 for k in order[i:] if programs[k].lower_bound_eur_per_year < best)
        res = milp(
            prog.c, integrality=np.ones(prog.c.size), bounds=Bounds(0.0, _station_upper_bounds(model, t, prog)),
            constraints=prog.constraints, options={"time_limit": share_s, "mip_rel_gap": mip_rel_gap},
        )
        messages.append(f"{where}: {res.message}")
        if res.x is not None:
            built = res.x[prog.n_y:prog.n_y + prog.n_stations] > 0.5
            solutions[d, t] = built
            costs[d, t] = model.evaluate(built[None, :], [d], [t])[0][0]
            objective = float(res.fun) + prog.offset_eur_per_year
            # The re-evaluated cost must be the program's objective at any feasible point; a
            # difference is a solver disagreement (tolerances, a bug), reported with the cost of
            # the stations found, not raised: the run keeps what it found.
            if not math.isclose(costs[d, t], objective, rel_tol=AGREEMENT_REL_TOL, abs_tol=1e-6):
                disagreements.append(
                    f"{where}: the MILP's objective {objective:,.4f} EUR/year differs from the cost of its stations, "
                    f"{costs[d, t]:,.4f} (Model.evaluate), by {(objective - costs[d, t]) / costs[d, t]:.2e} relative; "
                    "the cost of the stations is kept")
            if np.isfinite(costs[d, t]):
                best = min(best, float(costs[d, t]))
        bound = getattr(res, "mip_dual_bound", None)
        if res.status == 0:
            status[d, t] = "optimal"
            bounds[d, t] = costs[d, t] if bound is None or not np.isfinite(bound) else min(costs[d, t], float(bound) + prog.offset_eur_per_year)
        elif res.status == 1:
            status[d, t] = "time limit"
            if bound is not None and np.isfinite(bound):
                bounds[d, t] = max(bounds[d, t], float(bound) + prog.offset_eur_per_year)
        elif res.status == 2:
            status[d, t], costs[d, t], bounds[d, t] = "infeasible", np.inf, np.inf
        else:
            status[d, t] = "failed"
    for (d, t), prog in programs.items():
        if prog.infeasible:
            where = f"DoD {space.dod_options[d]:g}, charging time {space.charge_time_s_options[t]:g} s"
            messages.append(f"{where}: infeasible: {prog.infeasible}")
    # A bounded combination's bound is its lower bound, at least the best found: the overall
    # lower bound is the least bound of the combinations that could still hold a cheaper variant.
    wall_s = time.perf_counter() - start
    optimal = bool(np.all((status == "optimal") | (status == "infeasible") | (status == "bounded"))) and not disagreements
    result = _result(model, costs, bounds, status, solutions, tuple(messages), optimal, wall_s, "HiGHS (scipy.optimize.milp)",
                     tuple(disagreements))
    if disagreements:
        warnings.warn(f"exact_optimum: the solver disagrees with the cost model: {'; '.join(disagreements)}",
                      RuntimeWarning, stacklevel=2)
    unsolved = [f"({space.dod_options[d]:g}, {space.charge_time_s_options[t]:g} s): {status[d, t]}"
                for d, t in zip(*np.nonzero(~np.isin(status.astype(str), ("optimal", "infeasible", "bounded"))))]
    if unsolved:
        warnings.warn(
            f"exact_optimum: not proven optimal within {time_limit_s:g} s ({', '.join(unsolved)}); best found "
            f"{result.cost_eur_per_year:.2f} EUR/year, lower bound {result.lower_bound_eur_per_year:.2f}, "
            f"gap {result.mip_gap:.3g}; give a larger time_limit_s",
            RuntimeWarning, stacklevel=2,
        )
    return result


def brute_force_optimum(model: Model, max_stations: int = 16, chunk_variants: int = 1 << 15) -> ExactResult:
    """The cheapest variant by evaluating every station set for every (DoD, charging time).

    ``2^S x n_dod x n_time`` evaluations with :meth:`Model.evaluate`; meant for checking
    :func:`exact_optimum` on small networks.

    Parameters
    ----------
    model : Model
        From :func:`ebussim.optimise.model.build_model`.
    max_stations : int
        Largest number of candidate stations ``S`` to enumerate (``2^S`` sets per combination).
    chunk_variants : int
        Station sets per :meth:`Model.evaluate` call, bounding the memory.

    Returns
    -------
    ExactResult
        As from :func:`exact_optimum`, with ``solver = "brute force"``; ties keep the first set
        (lowest bit code).

    Raises
    ------
    ParameterError
        When the model has more than ``max_stations`` candidate stations.
    """
    n_st = model.n_stations
    if n_st > max_stations:
        raise ParameterError(
            f"brute_force_optimum: {n_st} candidate stations = 2^{n_st} station sets, above max_stations = {max_stations}; "
            "use exact_optimum, or a smaller network"
        )
    if not (isinstance(chunk_variants, int) and chunk_variants >= 1):
        raise ParameterError(f"brute_force_optimum: chunk_variants = {chunk_variants!r}: give a whole number >= 1")
    start = time.perf_counter()
    space = model.space
    shape = (space.n_dod, space.n_time)
    costs = np.full(shape, np.inf)
    solutions = {}
    bit = np.arange(n_st)
    for d in range(space.n_dod):
        for t in range(space.n_time):
            for lo in range(0, 1 << n_st, chunk_variants):
                codes = np.arange(lo, min(lo + chunk_variants, 1 << n_st))
                built = ((codes[:, None] >> bit[None, :]) & 1).astype(bool)
                total, _ = model.evaluate(built, np.full(codes.size, d), np.full(codes.size, t))
                i = int(np.argmin(total))
                if total[i] < costs[d, t]:
                    costs[d, t], solutions[d, t] = total[i], built[i]
    status = np.where(np.isfinite(costs), "optimal", "infeasible").astype(object)
    messages = tuple(
        f"DoD {space.dod_options[d]:g}, charging time {space.charge_time_s_options[t]:g} s: "
        + ("enumerated" if np.isfinite(costs[d, t]) else "infeasible: no station set gives a feasible variant")
        for d in range(space.n_dod) for t in range(space.n_time)
    )
    return _result(model, costs, costs.copy(), status, solutions, messages, True, time.perf_counter() - start, "brute force")


def _is_number(value) -> bool:
    return isinstance(value, numbers.Real) and not isinstance(value, bool) and not math.isnan(value)


def _result(model, costs, bounds, status, solutions, messages, optimal, wall_s, solver, disagreements=()) -> ExactResult:
    space = model.space
    found = np.where(np.isnan(costs), np.inf, costs)
    # a combination whose program had no solution yet (nan) is known only by its bound
    lower = float(np.min(np.where(np.isnan(bounds), -np.inf, bounds)))
    if np.isfinite(found).any():
        d, t = (int(i) for i in np.unravel_index(np.argmin(found), found.shape))
        best = float(found[d, t])
        built = np.asarray(solutions[d, t], bool).copy()
        gap = max(0.0, (best - lower) / abs(best)) if best != 0 else 0.0
        dod, time_s = float(space.dod_options[d]), float(space.charge_time_s_options[t])
    else:
        d = t = -1
        best, built, dod, time_s = math.inf, np.zeros(model.n_stations, bool), math.nan, math.nan
        gap = 0.0 if optimal else math.inf
        messages = (*messages, "no (DoD, charging time) of the search space has a feasible variant") if optimal else messages
    return ExactResult(
        cost_eur_per_year=best, built=built, dod_index=d, time_index=t, dod=dod, charge_time_s=time_s,
        station_ids=tuple(model.stations[s] for s in np.flatnonzero(built)),
        cost_by_combination_eur_per_year=costs, bound_by_combination_eur_per_year=bounds, status=status,
        messages=tuple(messages), lower_bound_eur_per_year=lower, mip_gap=float(gap), optimal=optimal,
        wall_time_s=wall_s, solver=solver, disagreements=tuple(disagreements),
    )
