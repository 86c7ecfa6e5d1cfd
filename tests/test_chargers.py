"""Chargers: the file format, its errors, and who gets a point when (pure Python, no SUMO)."""

import json
import math

import numpy as np
import pandas as pd
import pytest

from ebussim.day.overnight import overnight_charging
from ebussim.errors import ParameterError
from ebussim.simulation.chargers import Charger, ChargerBank, default_depot, read_chargers
from ebussim.vehicle import bus_parameters, get_vehicle

STOPS = pd.DataFrame({"stop_id": ["T1", "T1", "S2"], "bus_stop": ["T1@e0_0", "T1@-e0_0", "S2@e1_0"]})


def _write(tmp_path, doc):
    p = tmp_path / "chargers.json"
    p.write_text(json.dumps(doc) if not isinstance(doc, str) else doc)
    return p


def test_a_gtfs_stop_id_gets_a_charger_on_every_busstop_of_that_stop(tmp_path):
    p = _write(tmp_path, {"chargers": [{"id": "t1", "stop_ids": ["T1"], "power_kw": 120, "points": 1},
                                       {"id": "depot", "depot": True, "power_kw": 30, "points": 5}]})
    t1, depot = read_chargers(p, STOPS)
    assert t1.bus_stops == ("T1@e0_0", "T1@-e0_0") and t1.power_w == 120e3 and t1.efficiency == 0.95
    assert depot.depot and depot.points == 5 and depot.power_w == 30e3


@pytest.mark.parametrize("doc, match", [
    ("{not json", "not valid JSON"),
    ({"chargers": {"id": "x"}}, "at the top level"),
    ({"chargers": [{"id": "x", "stop_ids": ["T1"]}]}, "no power_kw"),
    ({"chargers": [{"id": "x", "stop_ids": ["NOPE"], "power_kw": 100}]}, "'NOPE' is not a stop of this scenario"),
    ({"chargers": [{"id": "x", "bus_stops": ["zz@e9_0"], "power_kw": 100}]}, "'zz@e9_0' is not in the scenario"),
    ({"chargers": [{"id": "x", "stop_ids": ["T1"], "power_kw": -5}]}, "power_kw = -5"),
    ({"chargers": [{"id": "x", "stop_ids": ["T1"], "power_kw": 100, "points": 0}]}, "points = 0"),
    ({"chargers": [{"id": "x", "stop_ids": ["T1"], "power_kw": 100, "efficiency": 95}]}, "efficiency = 95"),
    ({"chargers": [{"id": "x", "stop_ids": ["T1"], "power_kw": 100, "colour": "red"}]}, "unknown key"),
    ({"chargers": [{"id": "x", "power_kw": 100}]}, "stands nowhere"),
    ({"chargers": [{"id": "x", "stop_ids": ["T1"], "power_kw": 100, "target_soc": 90}]}, "target_soc = 90"),
    ({"chargers": [{"id": "x", "stop_ids": ["T1"], "power_kw": 100, "max_extension_s": -1}]}, "max_extension_s = -1"),
    ({"chargers": [{"id": "a", "stop_ids": ["T1"], "power_kw": 100}, {"id": "b", "bus_stops": ["T1@e0_0"], "power_kw": 50}]},
     "already has charger 'a'"),
    ({"chargers": [{"id": "d1", "depot": True, "power_kw": 30}, {"id": "d2", "depot": True, "power_kw": 30}]},
     "more than one depot"),
])
def test_bad_chargers_files_name_the_charger_the_value_and_the_fix(tmp_path, doc, match):
    with pytest.raises(ParameterError, match=match):
        read_chargers(_write(tmp_path, doc), STOPS)


def test_missing_chargers_file_is_a_clear_error(tmp_path):
    with pytest.raises(ParameterError, match="no such chargers file"):
        read_chargers(tmp_path / "nope.json", STOPS)


def test_a_single_point_charger_serves_one_bus_and_the_next_waits_or_leaves():
    bank = ChargerBank([Charger("t1", 100e3, points=1, bus_stops=("T1@e0_0",))])
    energy = {0: 0.0, 1: 0.0, 2: 0.0}
    assert bank.arrive(0, "T1@e0_0", 100.0, 0.0) == {0: 100e3}  # free point: plugged at once
    assert bank.arrive(1, "T1@e0_0", 110.0, 0.0) == {}  # busy: bus 1 waits
    assert bank.arrive(2, "T1@e0_0", 120.0, 0.0) == {}  # and bus 2 behind it
    energy[0] = 3.6e6 * 2  # bus 0 took 2 kWh
    # bus 0 leaves: its point goes to bus 1, still standing there
    assert bank.depart(0, 160.0, energy[0], energy.get) == {0: 0.0, 1: 100e3}
    assert bank.depart(2, 170.0, 0.0, energy.get) == {}  # bus 2 gave up: left uncharged
    assert bank.arrive(0, "S2@e1_0", 200.0, 0.0) == {}  # no charger at that stop
    bank.close(300.0, energy.get)
    row = bank.table(1000.0).iloc[0]
    assert row["sessions"] == 2 and row["buses_waited"] == 2 and row["left_uncharged"] == 1
    assert row["wait_h"] == pytest.approx((50.0 + 50.0) / 3600.0)  # bus 1 waited 110->160, bus 2 120->170
    assert row["energy_dc_kwh"] == pytest.approx(2.0)
    assert row["energy_grid_kwh"] == pytest.approx(2.0 / 0.95)
    assert row["plugged_h"] == pytest.approx((60.0 + 140.0) / 3600.0)


def test_two_points_charge_two_buses_at_once():
    bank = ChargerBank([Charger("t1", 50e3, points=2, bus_stops=("T1@e0_0",))])
    assert bank.arrive(0, "T1@e0_0", 0.0, 0.0) == {0: 50e3}
    assert bank.arrive(1, "T1@e0_0", 1.0, 0.0) == {1: 50e3}
    assert bank.arrive(2, "T1@e0_0", 2.0, 0.0) == {}


def test_session_limit_and_connection_delay():
    bank = ChargerBank([Charger("t1", 120e3, points=1, bus_stops=("T1@e0_0",), max_session_s=300.0, connect_s=10.0)])
    e = {0: 0.0, 1: 0.0}
    assert bank.arrive(0, "T1@e0_0", 0.0, 0.0) == {}  # pantograph still coming down
    assert bank.arrive(1, "T1@e0_0", 5.0, 0.0) == {}
    assert bank.tick(9.0, e.get) == {}
    assert bank.tick(10.0, e.get) == {0: 120e3}  # current flows after connect_s
    assert bank.tick(309.0, e.get) == {}
    changes = bank.tick(310.0, e.get)  # 300 s of current: unplug; the waiting bus gets the point
    assert changes[0] == 0.0 and 1 in changes or changes == {0: 0.0}
    assert bank.tick(320.0, e.get) == {1: 120e3}
    assert bank.depart(0, 400.0, 0.0, e.get) == {}  # bus 0 was already unplugged


def test_overnight_charging_queues_at_a_single_point_and_tapers_near_full():
    params = bus_parameters([get_vehicle("solaris_urbino12_platon")] * 2)
    buses = pd.DataFrame({"bus": ["A", "B"], "soc_end": [0.67, 0.67], "last_arrive_s": [80000.0, 80600.0],
                          "first_depart_s": [20000.0, 20000.0]})
    table, samples = overnight_charging(buses, params, Charger("depot", 30e3, points=1, depot=True))
    a, b = table.iloc[0], table.iloc[1]
    assert a["full"] and b["full"]
    cap_kwh = 240.0
    assert a["soc_to"] >= 0.99  # full: the CV phase tapered to the C/20 cut-off
    linear_h = (a["soc_to"] - 0.67) * cap_kwh / 30.0  # if the charger's 30 kW went in the whole time
    assert linear_h < a["charge_h"] < linear_h * 1.05  # the CC-CV taper adds a little at the top
    assert b["start_s"] == pytest.approx(a["end_s"])  # B waits for A's point
    assert b["waited_h"] == pytest.approx((a["end_s"] - 80600.0) / 3600.0)
    # constant 600 V OCV; the terminals also pay the internal resistance loss (a few per mille)
    assert 0 < a["energy_dc_kwh"] - (a["soc_to"] - 0.67) * cap_kwh < 0.01 * a["energy_dc_kwh"]
    assert a["energy_grid_kwh"] == pytest.approx(a["energy_dc_kwh"] / 0.95)
    assert samples.groupby("bus")["soc"].apply(lambda s: bool(np.all(np.diff(s.to_numpy()) >= 0))).all()
    two = overnight_charging(buses, params, default_depot(2, 30.0))[0]
    assert two.iloc[1]["waited_h"] == 0.0 and math.isclose(two.iloc[1]["charge_h"], a["charge_h"])


def test_overnight_charging_stops_when_the_bus_must_leave():
    params = bus_parameters([get_vehicle("solaris_urbino12_platon")])
    buses = pd.DataFrame({"bus": ["A"], "soc_end": [0.2], "last_arrive_s": [86000.0], "first_depart_s": [20000.0]})
    t = overnight_charging(buses, params, Charger("depot", 10e3, depot=True))[0].iloc[0]
    assert not t["full"] and t["note"] == "must leave"
    assert t["end_s"] == pytest.approx(20000.0 + 86400.0)
