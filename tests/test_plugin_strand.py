"""A bus stranded in the very step it leaves the network (seen verifying a Cairns plan: libsumo no
longer knows the vehicle when the plugin evaluates the step, and the whole day failed with a
TraCIException) is reported stranded without a position; a bus still on the road keeps its position."""

from types import SimpleNamespace

import numpy as np

from ebussim.simulation.plugin import EnergyPlugin


class _GoneVehicle(Exception):
    pass


def _libsumo(on_network):
    def where(v):
        if v not in on_network:
            raise _GoneVehicle(f"Vehicle '{v}' is not known")
        return on_network[v]

    vehicle = SimpleNamespace(getPosition=lambda v: where(v)[0], getRoadID=lambda v: where(v)[1],
                              getLanePosition=lambda v: where(v)[2])
    return SimpleNamespace(vehicle=vehicle, simulation=SimpleNamespace(convertGeo=lambda x, y: (x / 1e5, y / 1e5)))


def _plugin(ls):
    p = object.__new__(EnergyPlugin)  # only what _strand reads
    p.ls, p.reserve_soc = ls, 0.2
    p.on_road, p.road_bus = ["bus_a.1", "bus_b.1"], np.array([0, 1])
    p.bus_names, p.stranded_flag = ["a", "b"], np.zeros(2, bool)
    p.buf_time_s = np.array([100.0, 101.0])
    p.events = [{"vehicle": "bus_a.1", "arrive_s": 50.0, "trip_id": "t1", "bus_stop": "s1"}]
    p.stranded = []
    return p


def test_a_bus_that_left_the_network_in_the_step_is_stranded_without_a_position():
    p = _plugin(_libsumo({"bus_b.1": ((1000.0, 2000.0), "e7", 12.5)}))  # bus_a.1 has just arrived
    p._strand(np.array([[0.5, 0.5], [0.1, 0.15]]))  # both fall below the reserve in the second step
    rows = {r["bus"]: r for r in p.stranded}
    assert set(rows) == {"a", "b"} and p.stranded_flag.all()
    a, b = rows["a"], rows["b"]
    assert a["edge"] == "" and np.isnan(a["x_m"]) and np.isnan(a["lon"]) and np.isnan(a["lane_pos_m"])
    assert a["time_s"] == 101.0 and a["soc"] == 0.1 and a["trip_id"] == "t1" and a["last_stop"] == "s1"
    assert (b["edge"], b["x_m"], b["y_m"], b["lane_pos_m"]) == ("e7", 1000.0, 2000.0, 12.5)
    assert (b["lon"], b["lat"]) == (0.01, 0.02)
    p._strand(np.array([[0.05, 0.05]]))  # once stranded, not again
    assert len(p.stranded) == 2
