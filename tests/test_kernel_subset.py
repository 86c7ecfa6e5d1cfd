"""A subset of a fleet (``BusParameters.select``) takes the fleet's derived per-bus constants instead
of deriving its own (the energy plugin selects the buses on the road at every change): every output
of ``run_trace`` must be bit for bit what the subset's own derivation gives, on both kernels, for a
fleet whose buses differ in everything the derivation looks at across buses (flat and sloped OCV
curves, regeneration limits equal to the motor's or not, a zero and a non-zero SOC floor,
resistance that follows the temperature or not)."""

from dataclasses import fields, replace

import numpy as np
import pytest

from ebussim.energy import run_trace
from ebussim.energy.kernel import BusParameters, KernelOptions
from ebussim.vehicle import bus_parameters, get_vehicle

N = 8


def _fleet() -> BusParameters:
    p = bus_parameters([get_vehicle("solaris_urbino12_platon")] * N)
    rng = np.random.default_rng(3)
    ocv = np.array(p.ocv_table_v)
    sloped = np.linspace(0.9, 1.1, ocv.shape[1])
    for b in (1, 4, 6):  # some curves sloped, the rest flat (the reference's fixed voltage)
        ocv[b] = ocv[b] * sloped
    regen_w = np.array(p.regen_max_power_w)
    regen_w[[2, 5]] *= 0.6  # some buses regenerate less than they drive
    soc_min = np.zeros(N)
    soc_min[[3, 6]] = 0.1
    activation = np.zeros(N)
    activation[[0, 5, 7]] = [30_000.0, 20_000.0, 40_000.0]  # resistance follows the pack temperature on some buses
    managed_min_c = np.full(N, 20.0)
    managed_min_c[[0, 5]] = -40.0  # packs with no heating: at -5 degC their resistance rises
    spread = lambda name: np.array(getattr(p, name)) * rng.uniform(0.7, 1.3, N)  # noqa: E731  (every bus its own value)
    return replace(p, ocv_table_v=ocv, regen_max_power_w=regen_w, soc_min=soc_min,
                   battery_resistance_activation_j_per_mol=activation, battery_managed_min_c=managed_min_c,
                   **{k: spread(k) for k in ("mass_kg", "auxiliary_power_w", "hvac_ua_w_per_k", "battery_capacity_as",
                                             "internal_resistance_ohm", "drag_coefficient", "max_charge_power_w")})


def _inputs(m: int, seed: int):
    rng = np.random.default_rng(seed)
    steps = 90
    speed = np.abs(np.cumsum(rng.normal(0.0, 0.8, (steps + 1, m)), axis=0))
    slope = rng.normal(0.0, 0.03, (steps, m))
    charger = np.where(rng.random(m) < 0.4, 300e3, 0.0)  # some buses at a charger, some full already
    soc = rng.uniform(0.12, 1.0, m)
    return speed, slope, charger, soc


def _fresh(sub: BusParameters) -> BusParameters:
    """The same parameters with nothing derived (a new instance starts with no cached constants)."""
    return BusParameters(**{f.name: getattr(sub, f.name) for f in fields(sub)})


@pytest.mark.parametrize("kernel", ["numpy", "compiled"])
@pytest.mark.parametrize("ambient_c", [20.0, -5.0])
def test_a_selection_of_a_fleet_gives_the_numbers_its_own_derivation_gives(monkeypatch, kernel, ambient_c):
    monkeypatch.setenv("EBUSSIM_KERNEL", kernel)
    fleet = _fleet()
    opt = KernelOptions()
    kw = dict(dt_s=1.0, ambient_c=ambient_c, options=opt)
    # the fleet derives its constants (and, on the compiled kernel, its block) once
    run_trace(fleet, np.zeros((2, N)), slope_rad=np.zeros((1, N)), charger_power_w=np.zeros(N), soc_start=np.full(N, 0.5),
              **kw)
    rng = np.random.default_rng(11)
    picks = [np.array([1]), np.array([0, 2, 5]), np.array([3, 4, 6, 7]), np.arange(N), np.array([6, 1]),
             np.sort(rng.choice(N, 5, replace=False)), np.array([True, False] * (N // 2))]
    for k, rows in enumerate(picks):
        sub = fleet.select(rows)
        assert sub.__dict__.get("_derived_cache"), "the selection carries the fleet's constants"
        speed, slope, charger, soc = _inputs(sub.n_buses, seed=k)
        got = run_trace(sub, speed, slope_rad=slope, charger_power_w=charger, soc_start=soc, **kw)
        want = run_trace(_fresh(sub), speed, slope_rad=slope, charger_power_w=charger, soc_start=soc, **kw)
        assert got.keys() == want.keys()
        for name in want:
            assert np.array_equal(got[name], want[name]), (kernel, ambient_c, rows, name)
        # a selection of a selection takes its constants too
        sub2 = sub.select(np.arange(sub.n_buses)[::-1])
        got2 = run_trace(sub2, speed[:, ::-1], slope_rad=slope[:, ::-1], charger_power_w=charger[::-1],
                         soc_start=soc[::-1], **kw)
        for name in want:
            assert np.array_equal(got2[name], want[name][:, ::-1]), (kernel, ambient_c, rows, "reversed", name)


def test_the_fleet_under_test_spans_what_the_shared_flags_depend_on():
    """Both values of every flag a subset's own derivation takes over all its buses occur among the
    selections above (so the parity test meets every case where a taken flag could differ)."""
    from ebussim.energy.kernel import _derived

    fleet = _fleet()
    seen = {}
    for rows in ([1], [0, 2, 5], [3, 4, 6, 7], [6, 1], [0, 3]):
        d = _derived(_fresh(fleet.select(np.array(rows))), KernelOptions())
        for flag, value in (("shared", d.drive.shared_limits), ("flat", d.battery.half_ocv_v is not None),
                            ("zero floor", d.battery.soc_min_is_zero), ("r(T)", d.r_follows_t)):
            seen.setdefault(flag, set()).add(value)
    assert all(v == {True, False} for v in seen.values()), seen
