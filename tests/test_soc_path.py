"""The one-bus SOC path solved in verified chunks (battery._soc_path_one_bus) against stepping it.

The chunks are kept only where a guessed path reproduces itself bit for bit, so the path must be
the stepped one exactly, not to a tolerance: on a flat and on sloped OCV curves, from a full
battery (regeneration refused, the CC-CV taper), to an empty one (held at zero), with chargers,
the temperature's resistance factor and uneven step lengths.
"""

import numpy as np
import pytest

from ebussim.energy import battery as battery_module
from ebussim.energy.kernel import _derived, _resistance_factor, demand
from ebussim.energy import KernelOptions
from ebussim.vehicle import bus_parameters, get_vehicle


def request_of(vehicle_id, rng, n_steps, ambient_c, charger_w=0.0, uneven=False):
    """(request (T, 1), capacity / dt, dt / capacity, battery constants, resistance factor) of a
    random day of ``vehicle_id``, as :func:`ebussim.energy.run_trace` hands them to the SOC path."""
    params = bus_parameters([get_vehicle(vehicle_id)], [None])
    v = np.clip(np.cumsum(rng.normal(0, 0.9, (n_steps + 1, 1)), axis=0), 0, 22)
    v[rng.uniform(size=v.shape) < 0.05] = 0.0
    dt = rng.choice([0.5, 1.0, 2.0], (n_steps, 1)) if uneven else np.ones((n_steps, 1))
    slope = np.arctan(rng.uniform(-0.06, 0.06, (n_steps, 1)))
    options = KernelOptions()
    dem = demand(params, v[:-1], v[1:], dt, slope, 0.0, ambient_c, options)
    d = _derived(params, options)
    request = dem["traction_electric_w"] + dem["auxiliary_power_w"] - dem["regen_electric_w"] - charger_w
    request = np.array(np.broadcast_to(request, (n_steps, 1)))
    factor = _resistance_factor(params, d, ambient_c)
    factor = None if factor is None else np.broadcast_to(np.asarray(factor, dtype=float), (n_steps, 1))
    capacity = np.broadcast_to(d.battery.capacity_as, (n_steps, 1))
    return request, capacity / dt, dt / capacity, d.battery, factor


def stepped(soc_start, request, cpd, dpc, c, factor):
    """The path :func:`~ebussim.energy.battery._limited_step` steps, in numpy, one step at a time
    (the fleet's loop), with the SOC at the end."""
    soc = np.array([soc_start])
    out = [soc_start]
    for t in range(request.shape[0]):
        soc = battery_module._limited_step(soc, request[t], c, cpd[t], dpc[t], None if factor is None else factor[t])[3]
        out.append(float(soc[0]))
    return np.array(out)


CASES = [
    # vehicle, ambient, start SOC, charger [W], uneven steps
    ("solaris_urbino12_platon", 20.0, 0.9, 0.0, False),  # flat OCV, the reference's bus
    ("solaris_urbino12_platon", 35.0, 0.6, 0.0, True),  # resistance factor, uneven steps
    ("byd_k9", -10.0, 1.0, 0.0, False),  # LFP, full: regeneration refused, the taper
    ("byd_k9", 20.0, 0.85, 150e3, False),  # charging into the taper
    ("volvo_7900_electric", 20.0, 0.3, 0.0, False),  # a small battery: empty, held at zero
    ("man_lions_city_12e", 30.0, 0.5, 0.0, True),
]


@pytest.mark.parametrize("vehicle_id, ambient_c, soc_start, charger_w, uneven", CASES)
def test_the_chunked_path_is_the_stepped_path_bit_for_bit(vehicle_id, ambient_c, soc_start, charger_w, uneven):
    rng = np.random.default_rng(11)
    args = request_of(vehicle_id, rng, 20_000, ambient_c, charger_w, uneven)
    ref = stepped(soc_start, *args)
    stats = {}
    path, end = battery_module._soc_path_one_bus(np.array([soc_start]), *args, stats=stats)
    assert path.shape == (20_000, 1) and end.shape == (1,)
    np.testing.assert_array_equal(path[:, 0], ref[:-1])
    assert end[0] == ref[-1]
    assert stats["solved"] + stats["stepped"] == 20_000
    assert stats["solved"] > 0, "no chunk settled: the test compares stepping with itself"
    # the stepper alone (what the chunks fall back to, its hold of an empty battery included)
    alone = battery_module._stepper(*args)(soc_start, 0, 20_000)
    np.testing.assert_array_equal(np.array(alone), ref[1:])


def test_a_flat_ocv_far_from_the_limits_is_solved_in_chunks_and_an_emptied_battery_is_held_and_stepped():
    rng = np.random.default_rng(5)
    args = request_of("solaris_urbino12_platon", rng, 6_000, 20.0)
    stats = {}
    battery_module._soc_path_one_bus(np.array([0.7]), *args, stats=stats)  # below the taper, ends at 0.22
    assert stats == {"solved": 6_000, "stepped": 0}
    args = request_of("volvo_7900_electric", rng, 20_000, 20.0)
    path, _ = battery_module._soc_path_one_bus(np.array([0.05]), *args, stats=stats)
    assert stats["stepped"] > 0 and path[:, 0].min() == 0.0  # emptied: where stepping takes over


def test_the_fleet_loop_gives_the_same_bits_as_the_one_bus_path():
    """battery_soc_path on two copies of a bus (the fleet's numpy loop) against one bus."""
    rng = np.random.default_rng(2)
    request, _, _, c, factor = request_of("byd_k9", rng, 3_000, -5.0, 50e3)
    params = bus_parameters([get_vehicle("byd_k9")] * 2, [None, None])
    d2 = _derived(params, KernelOptions())
    dt = np.ones((3_000, 1))
    one, end = battery_module.battery_soc_path(np.array([0.95]), request, dt, c, factor)
    two, end2 = battery_module.battery_soc_path(np.array([0.95, 0.95]), np.hstack([request, request]), dt, d2.battery,
                                                None if factor is None else np.hstack([factor, factor]))
    np.testing.assert_array_equal(two[:, 0], one[:, 0])
    np.testing.assert_array_equal(two[:, 1], one[:, 0])
    assert end2[0] == end[0]


def test_a_short_path_is_stepped_and_the_same():
    rng = np.random.default_rng(8)
    args = request_of("byd_k9", rng, 200, 20.0)
    stats = {}
    path, end = battery_module._soc_path_one_bus(np.array([0.6]), *args, stats=stats)
    ref = stepped(0.6, *args)
    np.testing.assert_array_equal(path[:, 0], ref[:-1])
    assert end[0] == ref[-1] and stats == {"solved": 0, "stepped": 200}
