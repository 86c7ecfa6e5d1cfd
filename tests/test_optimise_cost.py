"""Cost model of the Monte-Carlo optimiser (reference ch. 6) against hand calculations.

Every expected value is written out from the reference's constants (Figure 12: pole 5,000 EUR/kW
x 400 kW, exponent 0.4, 20 years; transformer 1,600 EUR/kW x 100 kW, exponent 0.5, 25 years;
cable 3,200 EUR/m, 25 years; grid 70 / 15 EUR/kW/year around 2,500 h/year) and from the
documented choices of CostAssumptions (battery table, N = 3,000 DoD^-1.5, eta = 1 - 0.02 C,
0.15 EUR/kWh, 6,570 h/year).
"""

import dataclasses
import doctest

import numpy as np
import pytest

import ebussim.optimise.cost as cost_module
from ebussim.errors import ParameterError
from ebussim.optimise import (
    HOURS_PER_YEAR,
    CostAssumptions,
    battery_life_years,
    battery_size_kwh,
    battery_tco_eur_per_year,
    blast_cycle_life,
    buses_in_circulation,
    c_rate,
    charging_efficiency,
    charging_power_kw,
    cycle_life,
    fit_cycle_life_power_law,
    infrastructure_tco_eur_per_year,
    optimal_dod_curve,
    specific_battery_cost_eur_per_kwh,
    station_use_hours_per_year,
)


def test_docstring_examples():
    result = doctest.testmod(cost_module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0
    assert result.failed == 0


# ------------------------------------------------------------------------------------------
# Infrastructure (TCO_ChargingInfra)
# ------------------------------------------------------------------------------------------


def test_intermediate_stop_200_kw_by_hand():
    r = infrastructure_tco_eur_per_year(200.0, 2000.0, False)
    pole = 2 * 5000 * 400 * (200 / 400) ** 0.4 / 20
    transformer = 1600 * 100 * (200 / 100) ** 0.5 / 25
    cable = 3200 * 20 / 25
    grid = 15 * 200
    assert float(r.pole_eur_per_year) == pytest.approx(pole, rel=1e-12)
    assert float(r.transformer_eur_per_year) == pytest.approx(transformer, rel=1e-12)
    assert float(r.cable_eur_per_year) == pytest.approx(cable, rel=1e-12)
    assert float(r.grid_eur_per_year) == pytest.approx(grid, rel=1e-12)
    assert float(r.total_eur_per_year) == pytest.approx(pole + transformer + cable + grid, rel=1e-12)
    assert float(r.total_eur_per_year) == pytest.approx(166182.62, abs=0.01)


def test_terminal_stop_has_one_pole_and_10_m_of_cable():
    r = infrastructure_tco_eur_per_year(300.0, 3000.0, True)
    pole = 1 * 5000 * 400 * (300 / 400) ** 0.4 / 20
    transformer = 1600 * 100 * (300 / 100) ** 0.5 / 25
    cable = 3200 * 10 / 25
    grid = 70 * 300
    assert float(r.total_eur_per_year) == pytest.approx(pole + transformer + cable + grid, rel=1e-12)
    assert float(r.cable_eur_per_year) == 1280.0


def test_400_kw_pole_costs_two_million_eur_literally():
    # cost_ch = 5,000 EUR/kW x 400 kW, as the reference defines it: 100,000 EUR/year over 20 years.
    r = infrastructure_tco_eur_per_year(400.0, 0.0, True)
    assert float(r.pole_eur_per_year) == pytest.approx(2_000_000 / 20, rel=1e-12)
    assert CostAssumptions().pole_cost_at_reference_eur == 2_000_000.0


def test_n_poles_overrides_the_default():
    r = infrastructure_tco_eur_per_year(400.0, 0.0, True, n_poles=3)
    assert float(r.pole_eur_per_year) == pytest.approx(3 * 100_000.0, rel=1e-12)


@pytest.mark.parametrize(
    "use_h, fee",
    [(2499.0, 15.0), (2500.0, 15.0), (2500.001, 70.0), (2501.0, 70.0)],
)
def test_grid_fee_threshold_is_strictly_above_2500_h(use_h, fee):
    r = infrastructure_tco_eur_per_year(200.0, use_h, False)
    assert float(r.grid_eur_per_year) == pytest.approx(fee * 200.0)


def test_station_use_accumulates_across_lines_over_the_threshold():
    # 6 min charging every 20 min, 6,570 h/year: 1,971 h each (< 2,500), 3,942 h together (> 2,500).
    charge = np.array([0.1, 0.1])
    head = np.array([1 / 3, 1 / 3])
    each = station_use_hours_per_year(charge, head)
    assert each == pytest.approx([0.1 * 3 * 6570] * 2)
    assert np.all(each < 2500)
    both = station_use_hours_per_year(charge, head, axis=0)
    assert float(both) == pytest.approx(2 * 1971.0)
    alone = infrastructure_tco_eur_per_year(200.0, each[0], False)
    shared = infrastructure_tco_eur_per_year(200.0, both, False)
    assert float(alone.grid_eur_per_year) == pytest.approx(15 * 200)
    assert float(shared.grid_eur_per_year) == pytest.approx(70 * 200)


def test_station_use_over_a_calendar_year_reproduces_the_reference():
    # Reference: t_use = t_lade / t_head x Jahr.
    use = station_use_hours_per_year(0.05, 0.25, operating_hours_per_year=HOURS_PER_YEAR)
    assert float(use) == pytest.approx(0.2 * 8760)


def test_station_use_of_lines_that_do_not_charge_or_run_is_zero():
    use = station_use_hours_per_year([0.0, 0.1], [0.25, np.inf], axis=-1)
    assert float(use) == 0.0


def test_infrastructure_cost_increases_with_power():
    p = np.linspace(10.0, 1000.0, 200)
    for terminal in (True, False):
        total = infrastructure_tco_eur_per_year(p, 1000.0, terminal).total_eur_per_year
        assert np.all(np.diff(total) > 0)


def test_unused_stations_cost_nothing_and_their_power_is_not_checked():
    power = np.array([0.0, 200.0, np.nan, -1.0])
    used = np.array([False, True, False, False])
    r = infrastructure_tco_eur_per_year(power, 2000.0, False, used=used)
    ref = infrastructure_tco_eur_per_year(200.0, 2000.0, False)
    assert r.total_eur_per_year.tolist() == [0.0, float(ref.total_eur_per_year), 0.0, 0.0]
    assert np.all(r.cable_eur_per_year[~used] == 0.0)


def test_infrastructure_broadcasts_over_variants_and_stations_like_a_loop():
    rng = np.random.default_rng(1)
    n_var, n_st = 7, 5
    power = rng.uniform(50, 600, (n_var, n_st))
    use = rng.uniform(0, 5000, (n_var, n_st))
    terminal = np.array([True, False, False, True, False])  # per station, broadcast over variants
    used = rng.random((n_var, n_st)) < 0.6
    r = infrastructure_tco_eur_per_year(power, use, terminal, used=used)
    assert r.total_eur_per_year.shape == (n_var, n_st)
    for v in range(n_var):
        for s in range(n_st):
            one = infrastructure_tco_eur_per_year(float(power[v, s]), float(use[v, s]), bool(terminal[s]))
            expected = float(one.total_eur_per_year) if used[v, s] else 0.0
            assert r.total_eur_per_year[v, s] == pytest.approx(expected, rel=1e-12)


def test_station_use_sums_over_the_line_axis_like_a_loop():
    rng = np.random.default_rng(2)
    charge = rng.uniform(0, 0.2, (4, 3, 6))  # variants x stations x lines
    head = rng.uniform(0.1, 1.0, (6,))  # per line
    use = station_use_hours_per_year(charge, head, axis=-1)
    for v in range(4):
        for s in range(3):
            expected = sum(charge[v, s, k] / head[k] * 6570.0 for k in range(6))
            assert use[v, s] == pytest.approx(expected, rel=1e-12)


# ------------------------------------------------------------------------------------------
# Battery (TCO_Battery)
# ------------------------------------------------------------------------------------------


def test_battery_tco_worked_example_by_hand():
    # 20 kWh per trip, 4 min at the charger, DoD 0.4, 45 min tours, 6 buses.
    e_trip, t_charge, dod, t_tour, n = 20.0, 4 / 60, 0.4, 0.75, 6
    e_bat = 20 / 0.4  # 50 kWh
    power = 20 / (4 / 60)  # 300 kW
    c = 300 / 50  # 6 C
    cycles = 6570 / 0.75  # 8,760 per bus and year
    life = min(3000 * 0.4**-1.5 / cycles, 10.0)  # 11,859 cycles -> 1.3537 years
    spec = 470.0  # table point at 6 C
    battery = n * (spec + 50) * e_bat / life
    eta = 1 - 0.02 * 6  # 0.88
    electricity = n * 0.15 * 20 / eta * cycles
    r = battery_tco_eur_per_year(e_trip, t_charge, dod, t_tour, n)
    assert float(r.battery_kwh) == pytest.approx(e_bat)
    assert float(r.power_kw) == pytest.approx(power)
    assert float(r.c_rate) == pytest.approx(c)
    assert float(r.life_years) == pytest.approx(life)
    assert float(r.life_years) == pytest.approx(1.3538, abs=1e-4)
    assert float(r.battery_eur_per_year) == pytest.approx(battery, rel=1e-12)
    assert float(r.electricity_eur_per_year) == pytest.approx(electricity, rel=1e-12)
    assert float(r.total_eur_per_year) == pytest.approx(battery + electricity, rel=1e-12)
    assert float(r.total_eur_per_year) == pytest.approx(115238.46 + 179181.82, abs=0.01)


def test_battery_tco_of_n_buses_is_n_times_one_bus():
    one = battery_tco_eur_per_year(25.0, 0.1, 0.3, 1.0, 1)
    five = battery_tco_eur_per_year(25.0, 0.1, 0.3, 1.0, 5)
    assert float(five.total_eur_per_year) == pytest.approx(5 * float(one.total_eur_per_year), rel=1e-12)
    assert float(five.battery_kwh) == float(one.battery_kwh)  # per bus, not per fleet


def test_specific_cost_has_its_floor_at_half_c():
    c = np.array([0.0, 0.1, 0.3, 0.5])
    assert specific_battery_cost_eur_per_kwh(c).tolist() == [300.0] * 4
    assert float(specific_battery_cost_eur_per_kwh(0.75)) == pytest.approx(305.0)
    # The floor is max(spec(C), spec(0.5)) literally, also for a table that dips below 0.5 C.
    dip = CostAssumptions(
        battery_cost_c_rate_points=(0.1, 0.5, 1.0), battery_cost_eur_per_kwh_points=(200.0, 300.0, 400.0)
    )
    assert specific_battery_cost_eur_per_kwh([0.1, 0.3, 1.0], dip).tolist() == [300.0, 300.0, 400.0]


def test_specific_cost_rises_past_the_table():
    # Last segment 6 -> 10 C: 470 -> 620 EUR/kWh, slope 37.5 per C.
    assert float(specific_battery_cost_eur_per_kwh(14.0)) == pytest.approx(620.0 + 4 * 37.5)
    c = np.linspace(0.5, 30.0, 300)
    assert np.all(np.diff(specific_battery_cost_eur_per_kwh(c)) > 0)


def test_life_is_capped_at_ten_years():
    # 3,000 x 0.05^-1.5 = 268,328 cycles; 1,000 a year would last 268 years.
    assert float(battery_life_years(0.05, 1000.0)) == 10.0
    assert float(battery_life_years(1.0, 0.0)) == 10.0
    assert float(battery_life_years(1.0, 1000.0)) == pytest.approx(3.0)
    r = battery_tco_eur_per_year(5.0, 0.5, 0.05, 8.0)  # 821 cycles a year at 5 % DoD
    assert float(r.life_years) == 10.0


def test_cycle_life_decreases_with_dod():
    d = np.linspace(0.01, 1.0, 100)
    n = cycle_life(d)
    assert np.all(np.diff(n) < 0)
    assert float(cycle_life(0.1)) == pytest.approx(3000 * 0.1**-1.5)


def test_charging_efficiency_is_ohmic_with_a_floor():
    assert charging_efficiency([0.0, 1.0, 5.0, 15.0, 50.0]).tolist() == pytest.approx([1.0, 0.98, 0.9, 0.7, 0.7])


def test_elementary_battery_relations():
    assert float(charging_power_kw(10.0, 0.05)) == pytest.approx(200.0)
    assert float(battery_size_kwh(30.0, 0.25)) == 120.0
    assert float(c_rate(200.0, 100.0)) == 2.0
    assert buses_in_circulation([1.0, 1.01, 0.5], 1 / 6).tolist() == [6.0, 7.0, 3.0]


def test_battery_tco_broadcasts_over_variants_and_stations_like_a_loop():
    rng = np.random.default_rng(3)
    n_var, n_st = 6, 4
    e = rng.uniform(5, 40, (n_var, 1))  # per variant
    t = rng.uniform(0.01, 0.3, (n_var, n_st))
    dod = rng.uniform(0.05, 1.0, (1, n_st))  # per station
    tour = rng.uniform(0.3, 3.0, (n_var, n_st))
    n = np.array([1, 2, 3, 4])
    r = battery_tco_eur_per_year(e, t, dod, tour, n)
    assert r.total_eur_per_year.shape == (n_var, n_st)
    for v in range(n_var):
        for s in range(n_st):
            one = battery_tco_eur_per_year(
                float(e[v, 0]), float(t[v, s]), float(dod[0, s]), float(tour[v, s]), int(n[s])
            )
            for field in one._fields:
                assert getattr(r, field)[v, s] == pytest.approx(float(getattr(one, field)), rel=1e-12), field


# ------------------------------------------------------------------------------------------
# Optimal DoD (Figure 10)
# ------------------------------------------------------------------------------------------


def test_optimal_dod_curve_matches_pointwise_evaluation_and_its_minimum():
    dods = np.linspace(0.01, 1.0, 100)
    scenarios = [(10.0, 1 / 60, 0.5), (30.0, 0.1, 1.0)]  # fast intermediate, terminal charging
    c = optimal_dod_curve([10.0, 30.0], [1 / 60, 0.1], [0.5, 1.0], dods)
    assert c.total_eur_per_year.shape == (2, 100)
    for s, (e, t, tour) in enumerate(scenarios):
        loop = [float(battery_tco_eur_per_year(e, t, d, tour).total_eur_per_year) for d in dods]
        assert c.total_eur_per_year[s] == pytest.approx(loop, rel=1e-12)
        i = int(np.argmin(loop))
        assert c.optimal_dod[s] == dods[i]
        assert c.minimum_eur_per_year[s] == pytest.approx(loop[i], rel=1e-12)
        # The optimum is where the cycle life just lasts the 10-year calendar life:
        # 3,000 DoD^-1.5 = 10 x 6,570 / tour.
        crossover = (3000 / (10 * 6570 / tour)) ** (1 / 1.5)
        assert abs(c.optimal_dod[s] - crossover) <= 0.015


# ------------------------------------------------------------------------------------------
# Bad input
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "call, match",
    [
        (
            lambda: battery_tco_eur_per_year(20.0, 0.1, -0.2, 1.0),
            r"battery_tco_eur_per_year: dod = -0\.2: must be in \(0, 1\]; give the depth of discharge as a fraction",
        ),
        (lambda: battery_tco_eur_per_year(20.0, 0.1, 1.5, 1.0), r"dod = 1\.5: must be in \(0, 1\]"),
        (lambda: battery_size_kwh(20.0, [0.3, 30.0]), r"battery_size_kwh: dod\[1\] = 30\.0: .*\(0\.3 for 30 %\)"),
        (
            lambda: battery_tco_eur_per_year(20.0, 0.0, 0.3, 1.0),
            r"battery_tco_eur_per_year: charge_time_h = 0\.0: must be in \(0, inf\); give the time at the charger",
        ),
        (lambda: charging_power_kw(20.0, [0.1, 0.0, 0.0]), r"charge_time_h\[1\] = 0\.0 \(2 bad values\)"),
        (
            lambda: infrastructure_tco_eur_per_year(-50.0, 1000.0, True),
            r"power_kw = -50\.0: must be in \(0, inf\); give the charging power in kW \(mark stations that are not "
            r"built with used=False\)",
        ),
        (lambda: infrastructure_tco_eur_per_year(0.0, 1000.0, True), r"power_kw = 0\.0"),
        (lambda: infrastructure_tco_eur_per_year(100.0, -1.0, True), r"use_hours_per_year = -1\.0"),
        (lambda: infrastructure_tco_eur_per_year(100.0, 1.0, "yes"), r"terminal = 'yes': give True/False"),
        (lambda: station_use_hours_per_year(0.1, 0.0), r"headway_h = 0\.0"),
        (lambda: battery_tco_eur_per_year(np.nan, 0.1, 0.3, 1.0), r"trip_energy_kwh = nan"),
        (lambda: cycle_life(0.0), r"cycle_life: dod = 0\.0"),
    ],
)
def test_bad_input_names_the_value(call, match):
    with pytest.raises(ParameterError, match=match):
        call()


@pytest.mark.parametrize(
    "change, match",
    [
        ({"pole_reference_power_kw": 0.0}, r"pole_reference_power_kw = 0\.0: must be finite and in \(0, inf\)"),
        ({"battery_calendar_life_years": -10.0}, r"battery_calendar_life_years = -10\.0"),
        ({"electricity_eur_per_kwh": -0.1}, r"electricity_eur_per_kwh = -0\.1"),
        ({"charging_efficiency_min": 1.5}, r"charging_efficiency_min = 1\.5"),
        ({"intermediate_poles": 1.5}, r"intermediate_poles = 1\.5: give a whole number"),
        (
            {"battery_cost_c_rate_points": (1.0, 0.5)},
            r"battery_cost_c_rate_points has 2 values and battery_cost_eur_per_kwh_points 6",
        ),
        (
            {"battery_cost_c_rate_points": (1.0, 0.5), "battery_cost_eur_per_kwh_points": (300.0, 400.0)},
            r"battery_cost_c_rate_points = \(1\.0, 0\.5\): must be finite, >= 0 and strictly increasing",
        ),
        ({"operating_hours_per_year": 9000.0}, r"operating_hours_per_year = 9000\.0"),
    ],
)
def test_bad_assumptions_are_refused(change, match):
    with pytest.raises(ParameterError, match=match):
        CostAssumptions(**change)


def test_all_assumption_problems_are_reported_at_once():
    with pytest.raises(ParameterError, match=r"CostAssumptions: 2 problems: .*cable_cost_eur_per_m.*; .*grid_fee_low"):
        CostAssumptions(cable_cost_eur_per_m=-1.0, grid_fee_low_eur_per_kw_per_year=-1.0)


def test_assumptions_are_frozen_and_changed_by_replace():
    a = CostAssumptions()
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.electricity_eur_per_kwh = 0.2
    b = dataclasses.replace(a, electricity_eur_per_kwh=0.30)
    r_a = battery_tco_eur_per_year(20.0, 0.1, 0.3, 1.0, 1, a)
    r_b = battery_tco_eur_per_year(20.0, 0.1, 0.3, 1.0, 1, b)
    assert float(r_b.electricity_eur_per_year) == pytest.approx(2 * float(r_a.electricity_eur_per_year))


# ------------------------------------------------------------------------------------------
# Cycle-life calibration (optional BLAST-Lite)
# ------------------------------------------------------------------------------------------


def test_power_law_fit_recovers_its_parameters_and_drops_infinite_points():
    d = np.array([0.1, 0.3, 0.7, 1.0, 0.05])
    n = 2500.0 * d**-1.8
    n[-1] = np.inf  # a cell that never reached end of life
    n_100, k = fit_cycle_life_power_law(d, n)
    assert n_100 == pytest.approx(2500.0, rel=1e-9)
    assert k == pytest.approx(1.8, rel=1e-9)
    a = dataclasses.replace(CostAssumptions(), cycle_life_at_full_dod=n_100, cycle_life_dod_exponent=k)
    assert float(cycle_life(0.3, a)) == pytest.approx(2500.0 * 0.3**-1.8, rel=1e-9)


def test_power_law_fit_needs_two_depths():
    with pytest.raises(ParameterError, match=r"1 finite point\(s\) at 1 distinct DoD value\(s\)"):
        fit_cycle_life_power_law([0.5, 1.0], [4000.0, np.inf])


def test_blast_missing_gives_an_import_error_with_the_fix(monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "blast", None)  # import blast now fails as if not installed
    with pytest.raises(ImportError, match="pip install blast-lite"):
        blast_cycle_life([0.5, 1.0])


def _needs_blast():
    """BLAST-Lite is optional and CI does not install it. blast-lite 1.1.1 pins numpy<2 (a plain pip install
    downgraded numpy 2.4 -> 1.26 and dask) and its models call np.trapz, which NumPy 2.4 removed. Checked in a
    scratch venv: ``pip install --no-deps blast-lite h5pyd h5json geopy geographiclib requests-unixsocket pytz``
    plus ``h5py`` (``import blast`` reaches h5pyd and geopy through blast.utils; nrel-rex is not needed) imports;
    both tests pass with NumPy 2.3.5 and fail with 2.4.6 on np.trapz."""
    reason = ("blast-lite is not installed: it pins numpy<2 and calls np.trapz (removed in NumPy 2.4), so CI does not "
              "install it; to run this: a venv with numpy<2.4, pip install --no-deps blast-lite h5pyd h5json geopy "
              "geographiclib requests-unixsocket pytz, pip install h5py")
    pytest.importorskip("blast", reason=reason)
    if not hasattr(np, "trapz"):
        pytest.skip(f"blast-lite is installed but NumPy {np.__version__} has no np.trapz, which blast-lite calls "
                    "(removed in NumPy 2.4); run it in a venv with numpy<2.4")


def test_blast_cycle_life_falls_with_dod_for_an_nmc_cell():
    _needs_blast()
    d = np.array([0.2, 0.5, 1.0])
    n = blast_cycle_life(d, "Nmc622_Gr_DENSO50Ah_Battery")  # fitted on DoD 0.1-1: no warning
    assert n.shape == (3,)
    assert np.all(np.isfinite(n)) and np.all(np.diff(n) < 0)
    n_100, k = fit_cycle_life_power_law(d, n)
    assert 1.0 < k < 3.0
    assert n_100 == pytest.approx(n[-1], rel=0.15)


def test_blast_warns_outside_the_fitted_dod_range_and_refuses_unknown_cells():
    _needs_blast()
    with pytest.warns(UserWarning, match=r"fitted on DoD 0\.8-1"):
        blast_cycle_life([0.3], "Lfp_Gr_250AhPrismatic")
    with pytest.raises(ParameterError, match=r"cell = 'NoSuchCell' is not a BLAST-Lite model; use one of .*Lfp_Gr"):
        blast_cycle_life([0.3], "NoSuchCell")
