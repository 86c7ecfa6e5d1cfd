"""A parameter set cannot go stale: its arrays are read-only once built, and a new set
(``dataclasses.replace``, ``select``, unpickling) starts with fresh cached constants."""

import dataclasses
import pickle
from dataclasses import fields

import numpy as np
import pytest

from ebussim.energy import EfficiencyMap, step

# A 4 % climb at constant 10 m/s: traction power grows with the mass (grade and rolling).
STEP = dict(soc=np.array([0.9]), speed_start_mps=np.array([10.0]), speed_end_mps=np.array([10.0]), dt_s=1.0,
            slope_rad=0.04)


def traction_w(p) -> float:
    return float(step(p, **STEP)["traction_power_w"][0])


def test_an_in_place_edit_after_a_step_is_refused_and_the_power_stays_right(table2):
    p = table2.bus_parameters()
    before = traction_w(p)  # fills the cached constants
    with pytest.raises(ValueError, match="read-only"):
        p.mass_kg[0] *= 2
    for f in fields(p):
        if f.name != "efficiency_map":
            with pytest.raises(ValueError, match="read-only"):
                getattr(p, f.name)[...] = 1.0
    assert traction_w(p) == before
    assert p.mass_kg[0] == table2.bus_parameters().mass_kg[0]


def test_replace_gives_a_fresh_set_that_step_sees(table2):
    p = table2.bus_parameters()
    before = traction_w(p)
    heavy = dataclasses.replace(p, mass_kg=p.mass_kg * 2)
    assert traction_w(heavy) > 1.5 * before
    assert traction_w(p) == before  # the original keeps its own constants
    assert not heavy.mass_kg.flags.writeable


def test_the_set_owns_its_arrays_so_the_callers_array_cannot_change_it(table2):
    mass = np.array([15_000.0])
    p = dataclasses.replace(table2.bus_parameters(), mass_kg=mass)
    before = traction_w(p)
    mass[0] *= 2  # the caller's array, not the set's
    assert p.mass_kg[0] == 15_000.0 and traction_w(p) == before
    assert mass.flags.writeable  # and the caller's own array is left as it was


def test_select_and_pickle_give_read_only_sets_with_their_own_constants(table2):
    from ebussim.vehicle import bus_parameters, get_vehicle

    p = bus_parameters([table2, get_vehicle("byd_k9")])
    step(p, soc=np.full(2, 0.9), speed_start_mps=np.full(2, 10.0), speed_end_mps=np.full(2, 10.0), dt_s=1.0)
    for q in (p.select(np.array([1])), pickle.loads(pickle.dumps(p))):
        assert all(not getattr(q, f.name).flags.writeable for f in fields(q) if f.name != "efficiency_map")
    assert "_derived_cache" not in pickle.loads(pickle.dumps(p)).__dict__  # a pickled set derives its own
    # a selection takes its buses' rows of the constants derived already (tests/test_kernel_subset.py: the same numbers)
    (d,) = p.select(np.array([1])).__dict__["_derived_cache"].values()
    (fleet,) = p.__dict__["_derived_cache"].values()
    assert d is not fleet and d.road.inertial_mass_kg.tolist() == fleet.road.inertial_mass_kg[[1]].tolist()
    q = pickle.loads(pickle.dumps(p))
    assert np.array_equal(q.mass_kg, p.mass_kg) and np.array_equal(q.ocv_table_v, p.ocv_table_v)


def test_an_efficiency_map_is_read_only_too():
    t, w, e = np.array([0.0, 100.0]), np.array([0.0, 50.0]), np.full((2, 2), 0.9)
    m = EfficiencyMap(t, w, e)
    with pytest.raises(ValueError, match="read-only"):
        m.efficiency[0, 0] = 0.5
    e[0, 0] = 0.5  # the caller's array
    assert m.efficiency[0, 0] == 0.9
