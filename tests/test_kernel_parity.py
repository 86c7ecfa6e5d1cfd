"""The compiled energy kernel (numba, ebussim.energy.compiled) against its numpy twin.

Every output array of :func:`ebussim.energy.run_trace`, compared to 1e-9 (relative and absolute),
on shipped cycles and on random mixed fleets: slopes, headwinds, chargers, the battery's
charge and discharge limits, the CC-CV taper, SOC at both bounds, the temperature-dependent
resistance, hourly ambient profiles, per-step step lengths and every kernel option.
"""

import dataclasses
import warnings

import numpy as np
import pytest

from ebussim.energy import KernelOptions, run_trace
from ebussim.energy import kernel as kernel_module
from ebussim.errors import ParameterError
from ebussim.trace import load_cycle
from ebussim.vehicle import bus_parameters, get_vehicle, load_catalogue

pytest.importorskip("numba", reason="numba is not installed: the compiled kernel is not available (pip install numba)")


def both(monkeypatch, *args, **kw):
    """run_trace through the numpy twin and through the compiled kernel: (numpy, compiled)."""
    monkeypatch.setenv("EBUSSIM_KERNEL", "numpy")
    assert kernel_module.kernel_name() == "numpy"
    ref = run_trace(*args, **kw)
    monkeypatch.setenv("EBUSSIM_KERNEL", "compiled")
    assert kernel_module.kernel_name() == "compiled"
    fast = run_trace(*args, **kw)
    return ref, fast


def assert_same(ref, fast, what=""):
    assert set(ref) == set(fast), what
    for key in ref:
        a, b = np.asarray(ref[key]), np.asarray(fast[key])
        assert a.shape == b.shape, f"{what} {key}: shape {a.shape} vs {b.shape}"
        np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-9, err_msg=f"{what} {key}")


def random_fleet(rng, n):
    cat = load_catalogue()
    ids = list(cat.ids)
    vehicles = [cat.get(ids[int(i)]) for i in rng.integers(0, len(ids), n)]
    passengers = [None if k % 3 == 0 else ("full" if k % 3 == 1 else 0) for k in range(n)]
    return bus_parameters(vehicles, passengers)


def random_day(rng, n_steps, n):
    v = np.clip(np.cumsum(rng.normal(0, 0.9, (n_steps + 1, n)), axis=0), 0, 22)
    v[rng.uniform(size=v.shape) < 0.05] = 0.0  # stops
    slope = np.arctan(rng.uniform(-0.06, 0.06, (n_steps, n)))
    slope[rng.uniform(size=slope.shape) < 0.3] = 0.0
    charger = np.where(rng.uniform(size=(n_steps, n)) < 0.15, rng.choice([50e3, 150e3, 450e3], (n_steps, n)), 0.0)
    return v, slope, charger


@pytest.mark.parametrize("cycle", ["MANHATTAN", "VECTO_URBAN_13M", "SORT2"])
def test_cycles_give_the_same_numbers(monkeypatch, cycle):
    tr = load_cycle(cycle)
    for vid, soc0 in (("solaris_urbino12_platon", 0.9), ("volvo_7900_electric", 0.001)):  # the Volvo runs empty
        p = get_vehicle(vid).bus_parameters()
        ref, fast = both(monkeypatch, p, tr.speed_mps, tr.dt_s[:, None], soc_start=soc0)
        assert_same(ref, fast, f"{cycle} {vid}")
    assert ref["unmet_power_w"].sum() > 0  # the empty battery's limit was exercised


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_fleets_with_slopes_chargers_and_limits(monkeypatch, seed):
    rng = np.random.default_rng(seed)
    n = 17
    p = random_fleet(rng, n)
    v, slope, charger = random_day(rng, 1500, n)
    soc0 = rng.uniform(0.01, 1.0, n)
    soc0[:3] = (0.0, 1.0, 0.999)
    wind = rng.normal(0, 4, (1500, n))
    for amb in (20.0, -10.0, 35.0):
        ref, fast = both(monkeypatch, p, v, 1.0, slope_rad=slope, headwind_mps=wind, ambient_c=amb,
                         charger_power_w=charger, soc_start=soc0)
        assert_same(ref, fast, f"seed {seed} ambient {amb}")
    # the limits were reached: a (CC-CV: nearly) full and an empty battery, curtailed regeneration
    assert (ref["soc"] >= p.soc_max - 1e-4).any() and (ref["soc"] <= p.soc_min + 1e-9).any()
    assert ref["regen_curtailed_w"].max() > 0 and ref["unmet_power_w"].max() > 0 and ref["charger_used_w"].max() > 0


def test_every_option_and_input_shape(monkeypatch):
    rng = np.random.default_rng(5)
    n = 6
    p = random_fleet(rng, n)
    # distinct regeneration limits (not shared with motoring) and a soc window above 0
    p = dataclasses.replace(p, regen_max_power_w=p.motor_max_power_w * 0.4, soc_min=np.full(n, 0.1),
                            soc_max=np.full(n, 0.95))
    v, slope, charger = random_day(rng, 800, n)
    dt_steps = rng.uniform(0.2, 2.0, 800)
    ambient_profile = rng.uniform(-20, 40, (800, n))
    soc0 = np.linspace(0.05, 0.99, n)
    for opts in (KernelOptions(), KernelOptions(resistance_speed="end"), KernelOptions(speed_dependent_rolling=True),
                 KernelOptions(charging="linear"), KernelOptions(unlimited_powertrain=True),
                 KernelOptions(air_density_kg_per_m3=1.1, gravity_mps2=9.81)):
        for dt in (1.0, dt_steps, dt_steps[:, None] * np.ones(n)):
            ref, fast = both(monkeypatch, p, v, dt, slope_rad=slope, headwind_mps=3.0, ambient_c=ambient_profile,
                             charger_power_w=charger, soc_start=soc0, options=opts)
            assert_same(ref, fast, f"{opts} dt {np.shape(dt)}")
    # scalar inputs and one bus given as a 1-D trace
    one = get_vehicle("byd_k9").bus_parameters()
    ref, fast = both(monkeypatch, one, v[:, 0], 0.5, slope_rad=0.02, charger_power_w=100e3, soc_start=0.97)
    assert_same(ref, fast, "one bus, scalars")


def test_chunks_chain_the_soc_as_one_call(monkeypatch):
    """A day in chunks (as the plugin and the benchmark run it) equals the day in one call."""
    monkeypatch.setenv("EBUSSIM_KERNEL", "compiled")
    rng = np.random.default_rng(9)
    p = random_fleet(rng, 4)
    v, slope, charger = random_day(rng, 900, 4)
    whole = run_trace(p, v, 1.0, slope_rad=slope, charger_power_w=charger, soc_start=0.6)
    soc = np.full(4, 0.6)
    for a in range(0, 900, 250):
        b = min(a + 250, 900)
        r = run_trace(p, v[a:b + 1], 1.0, slope_rad=slope[a:b], charger_power_w=charger[a:b], soc_start=soc)
        for key in r:
            np.testing.assert_allclose(r[key], whole[key][a:b], rtol=1e-12, atol=1e-12, err_msg=key)
        soc = r["soc"][-1]


def test_efficiency_map_runs_the_compiled_soc_recursion(monkeypatch):
    """With an efficiency map the demand stays numpy and only the SOC loop is compiled: same numbers."""
    from ebussim.energy import EfficiencyMap

    emap = EfficiencyMap.from_loss_model(max_torque_nm=3000.0, max_speed_radps=700.0)
    p = get_vehicle("solaris_urbino12_platon").bus_parameters(efficiency_map=emap)
    tr = load_cycle("MANHATTAN")
    ref, fast = both(monkeypatch, p, tr.speed_mps, 1.0, charger_power_w=50e3, soc_start=0.95)
    assert_same(ref, fast, "efficiency map")


def test_kernel_choice(monkeypatch):
    monkeypatch.setenv("EBUSSIM_KERNEL", "fortran")
    with pytest.raises(ParameterError, match="EBUSSIM_KERNEL = 'fortran': use one of compiled, numpy"):
        kernel_module.kernel_name()
    monkeypatch.delenv("EBUSSIM_KERNEL")
    assert kernel_module.kernel_name() == "compiled"  # numba imports here (importorskip above)
    # without numba: silent when nobody asked, one warning when compiled was asked for
    monkeypatch.setattr(kernel_module, "_COMPILED", {"module": None, "reason": "ModuleNotFoundError: numba"})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert kernel_module.kernel_name() == "numpy"
    monkeypatch.setenv("EBUSSIM_KERNEL", "compiled")
    with pytest.warns(UserWarning, match="numba does not import .*running the numpy kernel"):
        assert kernel_module.kernel_name() == "numpy"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert kernel_module.kernel_name() == "numpy"  # once a process


def test_one_bus_numpy_loop_equals_the_fleet_loop(monkeypatch):
    """The numpy twin's one-bus SOC loop (Python floats) gives the fleet loop's numbers."""
    monkeypatch.setenv("EBUSSIM_KERNEL", "numpy")
    rng = np.random.default_rng(3)
    p2 = random_fleet(rng, 2)
    v, slope, charger = random_day(rng, 1200, 2)
    for amb, soc0 in ((20.0, 0.5), (-15.0, 0.02), (30.0, 0.995)):
        fleet = run_trace(p2, v, 1.0, slope_rad=slope, ambient_c=amb, charger_power_w=charger, soc_start=soc0)
        for b in range(2):
            one = run_trace(p2.select([b]), v[:, b], 1.0, slope_rad=slope[:, b:b + 1], ambient_c=amb,
                            charger_power_w=charger[:, b:b + 1], soc_start=soc0)
            for key in one:
                np.testing.assert_allclose(one[key][:, 0], fleet[key][:, b], rtol=1e-12, atol=1e-12, err_msg=f"{key} bus {b}")


def test_unset_kernel_runs_short_one_bus_traces_on_numpy(monkeypatch):
    monkeypatch.delenv("EBUSSIM_KERNEL", raising=False)
    monkeypatch.setattr(kernel_module, "_COMPILED", {})  # the compiled module not loaded yet in this process
    assert kernel_module.kernel_name(1000, 1) == "numpy"
    assert kernel_module.kernel_name(kernel_module.ONE_BUS_NUMPY_STEPS, 1) == "compiled"
    assert kernel_module.kernel_name(1000, 1) == "compiled"  # once loaded, it serves every call
    monkeypatch.setattr(kernel_module, "_COMPILED", {})
    assert kernel_module.kernel_name(1000, 2) == "compiled"
    monkeypatch.setattr(kernel_module, "_COMPILED", {})
    monkeypatch.setenv("EBUSSIM_KERNEL", "compiled")
    assert kernel_module.kernel_name(1000, 1) == "compiled"  # asked for: always
