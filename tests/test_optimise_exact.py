"""The exact optimum (MILP, HiGHS) against brute force, random search and infeasible spaces."""

import numpy as np
import pytest

from ebussim.errors import ParameterError
from ebussim.optimise import cost as cost_module
from ebussim.optimise import exact as exact_module
from ebussim.optimise.exact import brute_force_optimum, exact_optimum
from ebussim.optimise.model import SearchSpace, build_model
from ebussim.optimise.network import virtual_network

SMALL_SPACE = SearchSpace(dod_options=(0.2, 0.3), charge_time_s_options=(180.0, 300.0))
DEFAULT_SPACE = SearchSpace(dod_options=(0.2, 0.3, 0.5), charge_time_s_options=(180.0, 300.0, 600.0))


def small_model(seed, space=SMALL_SPACE):
    # A 2 km grid makes the three lines share stations, so the power maximum and the
    # "every line charges at a built station" coupling are both exercised.
    m = build_model(virtual_network(seed, n_lines=3, stops_per_line=4, size_km=2.0), space)
    assert m.n_stations <= 14
    assert any(len(sl) > 1 for sl in m.station_lines)
    return m


def assert_reproduced(m, r):
    cost, reason = m.evaluate(r.built[None, :], [r.dod_index], [r.time_index])
    assert reason[0] == 0
    assert cost[0] == pytest.approx(r.cost_eur_per_year, rel=1e-12)


@pytest.fixture(scope="module")
def default_case():
    m = build_model(virtual_network(0), DEFAULT_SPACE)
    return m, exact_optimum(m)


@pytest.mark.parametrize("seed", [0, 3, 6])
def test_milp_equals_brute_force_on_small_networks(seed):
    m = small_model(seed)
    r = exact_optimum(m)
    b = brute_force_optimum(m)
    assert r.optimal and r.feasible and r.solver.startswith("HiGHS")
    assert r.cost_eur_per_year == pytest.approx(b.cost_eur_per_year, rel=1e-6)
    # Every (DoD, charging time) separately, not only the overall best.
    np.testing.assert_allclose(r.cost_by_combination_eur_per_year, b.cost_by_combination_eur_per_year, rtol=1e-6)
    assert_reproduced(m, r)
    assert r.mip_gap <= 1e-6


def test_milp_exact_when_station_cost_falls_with_power(monkeypatch):
    # With a cost that falls with power, the lowest admissible level is no longer the cheapest:
    # the program must pin the level to the real maximum (or the objective would undercut it).
    real = cost_module.infrastructure_tco_eur_per_year

    def falling(power_kw, use_hours, terminal, a, n_poles=None, *, used=None, validate=True):
        r = real(power_kw, use_hours, terminal, a, validate=False)
        return r._replace(total_eur_per_year=5000.0 - 20.0 * np.asarray(power_kw, float))

    m = small_model(3)
    # Lines that pay for their power want many stations, so most stations end up below the
    # highest level some pattern through them could draw (both sides read the same tables).
    for ln in m.lines:
        ln.cost_eur_per_year = np.where(ln.reason == 0, 1000.0 * ln.power_kw, np.inf)
    monkeypatch.setattr(cost_module, "infrastructure_tco_eur_per_year", falling)
    r = exact_optimum(m)
    b = brute_force_optimum(m)
    assert r.cost_eur_per_year == pytest.approx(b.cost_eur_per_year, rel=1e-6)
    np.testing.assert_allclose(r.cost_by_combination_eur_per_year, b.cost_by_combination_eur_per_year, rtol=1e-6)
    assert_reproduced(m, r)
    _, stations = m.breakdown(r.built, r.dod_index, r.time_index)
    assert len(stations) > 1


def test_milp_beats_random_search_on_default_network(default_case):
    m, r = default_case
    assert r.optimal and r.feasible
    assert_reproduced(m, r)
    rng = np.random.default_rng(0)
    n = 20_000
    density = rng.uniform(0.0, 0.4, size=(n, 1))
    built = rng.random((n, m.n_stations)) < density
    d = rng.integers(DEFAULT_SPACE.n_dod, size=n)
    t = rng.integers(DEFAULT_SPACE.n_time, size=n)
    cost, _ = m.evaluate(built, d, t)
    assert np.isfinite(cost).any()
    assert r.cost_eur_per_year <= cost.min() * (1 + 1e-9)
    # Per combination too: no random variant of a (d, t) beats its proven optimum.
    for di in range(DEFAULT_SPACE.n_dod):
        for ti in range(DEFAULT_SPACE.n_time):
            sel = (d == di) & (t == ti)
            assert r.cost_by_combination_eur_per_year[di, ti] <= cost[sel].min() * (1 + 1e-9)


def test_default_network_infeasible_combinations_are_reported(default_case):
    m, r = default_case
    # 600 s at a pole is more than the buses' arrival rate allows at some shared stations: the
    # whole column is infeasible (inf) and says why; the others are proven optimal.
    assert np.isinf(r.cost_by_combination_eur_per_year[:, 2]).all()
    assert (r.status[:, 2] == "infeasible").all() and (r.status[:, :2] == "optimal").all()
    assert any("infeasible" in msg and "100 %" in msg for msg in r.messages)


def test_infeasible_search_space_is_a_result_not_an_error():
    space = SearchSpace(dod_options=(0.2, 0.3), charge_time_s_options=(180.0, 300.0), max_battery_kwh=1.0)
    m = small_model(0, space)
    r = exact_optimum(m)
    assert not r.feasible and r.optimal
    assert r.cost_eur_per_year == np.inf and r.dod_index == -1 and r.time_index == -1
    assert not r.built.any() and np.isinf(r.cost_by_combination_eur_per_year).all()
    assert any("max_battery_kwh" in msg for msg in r.messages)
    assert "no (DoD, charging time)" in r.messages[-1]
    b = brute_force_optimum(m)
    assert not b.feasible


def test_partly_infeasible_search_space_takes_the_feasible_combination():
    # A battery limit between the needs of DoD 0.2 and 0.5 leaves only some combinations.
    m0 = small_model(6, SearchSpace(dod_options=(0.2, 0.5), charge_time_s_options=(180.0, 300.0)))
    need = min(np.nanmin(np.where(ln.reason[0] == 0, ln.battery_kwh[0], np.nan)) for ln in m0.lines)
    need_deep = max(np.nanmin(np.where(ln.reason[1] == 0, ln.battery_kwh[1], np.nan)) for ln in m0.lines)
    assert need_deep < need
    space = SearchSpace(dod_options=(0.2, 0.5), charge_time_s_options=(180.0, 300.0), max_battery_kwh=0.5 * (need + need_deep))
    m = small_model(6, space)
    r = exact_optimum(m)
    assert np.isinf(r.cost_by_combination_eur_per_year[0]).all()
    assert np.isfinite(r.cost_by_combination_eur_per_year[1]).any()
    assert r.dod_index == 1 and r.feasible
    assert r.cost_eur_per_year == pytest.approx(brute_force_optimum(m).cost_eur_per_year, rel=1e-6)


def test_used_up_time_budget_warns_and_does_not_claim_optimality():
    m = small_model(0)
    with pytest.warns(RuntimeWarning, match="not proven optimal"):
        r = exact_optimum(m, time_limit_s=1e-9)
    assert not r.optimal and not r.feasible
    assert (r.status == "not solved").all() and np.isnan(r.cost_by_combination_eur_per_year).all()
    assert r.mip_gap == np.inf


def test_highs_time_limit_reports_best_solution_and_gap(monkeypatch):
    # HiGHS solves these at the root, so a stop by its time limit with a solution in hand is
    # simulated: the real optimum, reported as status 1 with a bound 1,000 EUR/year below.
    m = small_model(3)
    proven = exact_optimum(m)
    real = exact_module.milp

    def stopped(*args, **kwargs):
        res = real(*args, **kwargs)
        res.status, res.message = 1, "Time limit reached. (simulated)"
        res.mip_dual_bound = res.fun - 1000.0
        return res

    monkeypatch.setattr(exact_module, "milp", stopped)
    with pytest.warns(RuntimeWarning, match="gap"):
        r = exact_optimum(m)
    assert not r.optimal and (r.status == "time limit").all()
    assert r.cost_eur_per_year == pytest.approx(proven.cost_eur_per_year, rel=1e-12)
    assert r.lower_bound_eur_per_year == pytest.approx(np.nanmin(proven.cost_by_combination_eur_per_year) - 1000.0, rel=1e-9)
    assert r.mip_gap == pytest.approx(1000.0 / r.cost_eur_per_year, rel=1e-6)
    assert_reproduced(m, r)


@pytest.mark.parametrize("kwargs", [{"time_limit_s": 0.0}, {"time_limit_s": float("nan")}, {"mip_rel_gap": 1.0}, {"mip_rel_gap": -1e-3}])
def test_bad_options_raise_parameter_error(kwargs):
    with pytest.raises(ParameterError):
        exact_optimum(small_model(0), **kwargs)


def test_brute_force_refuses_large_networks():
    m = build_model(virtual_network(0), SMALL_SPACE)
    with pytest.raises(ParameterError, match="max_stations"):
        brute_force_optimum(m)


def _fixed_station_extremes(m, built, d, t):
    """The program's least and largest objective with its stations fixed to ``built``."""
    from scipy.optimize import Bounds, milp

    prog = exact_module._program(m, d, t)
    lo, hi = np.zeros(prog.c.size), exact_module._station_upper_bounds(m, t, prog)
    xs = slice(prog.n_y, prog.n_y + prog.n_stations)
    lo[xs] = built
    hi[xs] = built
    out = []
    for sign in (1.0, -1.0):
        r = milp(sign * prog.c, integrality=np.ones(prog.c.size), bounds=Bounds(lo, hi), constraints=prog.constraints)
        assert r.x is not None, r.message
        out.append(float(prog.c @ np.round(r.x)) + prog.offset_eur_per_year)
    return out


@pytest.mark.parametrize("seed", [3, 6])
def test_every_feasible_point_of_the_program_costs_what_its_stations_cost(seed):
    # Not only the optimum: an incumbent a time limit leaves is any feasible point, and its
    # objective must be Model.evaluate's cost of its stations (Terre Haute --exact --vary once
    # stopped at a point 0.04 % above it: a station's power level was only bounded from below).
    m = small_model(seed)
    rng = np.random.default_rng(seed)
    checked = 0
    for _ in range(40):
        built = rng.random(m.n_stations) < 0.5
        d, t = int(rng.integers(SMALL_SPACE.n_dod)), int(rng.integers(SMALL_SPACE.n_time))
        cost = m.evaluate(built[None, :], [d], [t])[0][0]
        if not np.isfinite(cost) or exact_module._program(m, d, t).infeasible:
            continue
        least, largest = _fixed_station_extremes(m, built, d, t)
        assert least == pytest.approx(cost, rel=1e-9) and largest == pytest.approx(cost, rel=1e-9)
        checked += 1
    assert checked >= 5


def test_a_disagreement_is_a_warning_that_keeps_the_stations_cost(monkeypatch):
    m = small_model(0)
    real = type(m).evaluate
    monkeypatch.setattr(type(m), "evaluate", lambda self, *a, **k: (lambda c, r: (c * 1.0004, r))(*real(self, *a, **k)))
    with pytest.warns(RuntimeWarning, match="disagrees with the cost model"):
        r = exact_optimum(m)
    assert r.disagreements and "4.00e-04" in r.disagreements[0].replace("-4.00e-04", "4.00e-04")
    assert not r.optimal and r.feasible
    monkeypatch.undo()
    b = brute_force_optimum(m)
    assert r.cost_eur_per_year == pytest.approx(b.cost_eur_per_year * 1.0004, rel=1e-6)


def test_combinations_bounded_by_the_incumbent_are_skipped_and_the_optimum_stays():
    # a full-depth battery wears out so fast that its lines alone cost more than the optimum
    m = small_model(3, SearchSpace(dod_options=(0.3, 1.0), charge_time_s_options=(180.0, 300.0)))
    b = brute_force_optimum(m)
    r = exact_optimum(m, incumbent_eur_per_year=b.cost_eur_per_year * (1 + 1e-9))
    bounded = r.status == "bounded"
    assert bounded.any() and r.optimal
    # a bounded combination has nothing cheaper than the optimum, by brute force
    assert np.all(b.cost_by_combination_eur_per_year[bounded] >= r.bound_by_combination_eur_per_year[bounded] - 1e-6)
    assert np.all(r.bound_by_combination_eur_per_year[bounded] >= b.cost_eur_per_year * (1 + 1e-9) - 1e-6)
    assert r.cost_eur_per_year == pytest.approx(b.cost_eur_per_year, rel=1e-9)
    # an incumbent no combination can beat: nothing is solved, and that is not 'infeasible'
    r0 = exact_optimum(m, incumbent_eur_per_year=0.0)
    assert np.all(r0.status == "bounded") and not r0.feasible and r0.optimal


def _study(tmp_path, **kw):
    import json

    from ebussim.optimise.study import OptimiseSettings, optimise_network

    settings = OptimiseSettings(variants=5_000, seed=0, chunk=5_000, workers=1, exact=True, progress=False, **kw)
    r = optimise_network("virtual:2", settings, tmp_path)
    return r, json.loads((tmp_path / "summary.json").read_text())


def test_a_failing_exact_solve_keeps_the_monte_carlo_results(tmp_path, monkeypatch):
    def broken(*a, **k):
        raise RuntimeError("HiGHS fell over")

    monkeypatch.setattr(exact_module, "exact_optimum", broken)
    with pytest.warns(RuntimeWarning, match="HiGHS fell over"):
        r, s = _study(tmp_path)
    assert s["exact_status"] == "failed" and "HiGHS fell over" in s["exact_message"] and s["exact_eur_per_year"] is None
    assert s["mc_best_eur_per_year"] == r.mc.best_cost_eur_per_year
    for f in ("best_lines.csv", "best_stations.csv", "best_variants.parquet"):
        assert (tmp_path / f).is_file()


def test_a_timed_out_exact_solve_reports_its_best_bound_and_gap(tmp_path, monkeypatch):
    real = exact_module.milp
    calls = []

    def stopped(c, **kw):  # HiGHS says its time limit stopped the first program
        calls.append(1)
        res = real(c, **kw)
        if len(calls) == 1:
            res.status, res.success = 1, False
        return res

    monkeypatch.setattr(exact_module, "milp", stopped)
    with pytest.warns(RuntimeWarning, match="not proven optimal"):
        r, s = _study(tmp_path)
    assert s["exact_status"] == "not proven (time limit)" and not s["exact_proven_optimal"]
    assert s["exact_lower_bound_eur_per_year"] <= s["exact_eur_per_year"] <= s["mc_best_eur_per_year"]
    assert s["exact_mip_gap"] == pytest.approx(
        (s["exact_eur_per_year"] - s["exact_lower_bound_eur_per_year"]) / s["exact_eur_per_year"])
    assert s["exact_combinations"].get("time limit") == 1 and any("not proven" in w for w in s["exact_warnings"])
    assert not s["exact_disagreements"]


def test_a_proven_exact_solve_in_the_summary(tmp_path):
    r, s = _study(tmp_path)
    assert s["exact_status"] == "optimal" and s["exact_proven_optimal"] and s["exact_mip_gap"] <= 1e-6
    assert s["exact_eur_per_year"] <= s["mc_best_eur_per_year"] and s["mc_gap_to_exact"] >= 0
    cost = r.model.evaluate(np.isin(r.model.stations, s["exact_stations"])[None, :],
                            [r.space.dod_options.index(s["exact_dod"])],
                            [r.space.charge_time_s_options.index(s["exact_charge_time_s"])])[0][0]
    assert cost == pytest.approx(s["exact_eur_per_year"], rel=1e-9)
