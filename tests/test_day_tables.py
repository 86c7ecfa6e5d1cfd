"""The trip table's energy columns on hand-made series: needed = delivered + unmet, what an
empty battery holds at a trip's end, and a trip that truly regenerates more than it uses."""

import numpy as np
import pandas as pd
import pytest

from ebussim.day.tables import SeriesIndex, energy_split, trip_table
from ebussim.simulation.coupled import SERIES


def test_energy_split_keeps_needed_equal_delivered_plus_unmet():
    needed = np.array([8.0, 8.0, 8.0, -2.0, -2.0])
    refused = np.array([0.0, 3.0, 8.3, 0.0, 1.0])  # the steps' unmet power summed
    e = energy_split(needed, refused)
    assert e["delivered_kwh"] == pytest.approx([8.0, 5.0, 0.0, -2.0, -2.0])
    assert e["unmet_kwh"] == pytest.approx([0.0, 3.0, 8.0, 0.0, 0.0])
    assert e["regen_held_kwh"] == pytest.approx([0.0, 0.0, 0.3, 0.0, 1.0])
    assert needed == pytest.approx(e["delivered_kwh"] + e["unmet_kwh"])
    assert refused == pytest.approx(e["unmet_kwh"] + e["regen_held_kwh"])


def _series(rows) -> pd.DataFrame:
    """One bus, one row a second; ``rows``: (traction, auxiliary, regen, charger, unmet) [W].
    The terminal power follows from the battery's books (load - regen - charger - unmet)."""
    a = np.array(rows, dtype=float)
    n = len(a)
    d = {c: np.zeros(n) for c in SERIES[2:]}
    d.update(speed_start_mps=np.full(n, 10.0), speed_mps=np.full(n, 10.0), soc=np.full(n, 0.5), traction_power_w=a[:, 0],
             auxiliary_power_w=a[:, 1], regen_power_w=a[:, 2], charger_power_w=a[:, 3], unmet_power_w=a[:, 4],
             terminal_power_w=a[:, 0] + a[:, 1] - a[:, 2] - a[:, 3] - a[:, 4])
    return pd.DataFrame({"time_s": np.arange(1.0, n + 1), "bus": "B1", **d})


def _trip(series, t1):
    events = pd.DataFrame({"bus": "B1", "trip_id": "T", "bus_stop": ["a", "b"], "arrive_s": [0.0, t1],
                           "depart_s": [0.0, t1 + 10], "extended_s": 0.0})
    trips = pd.DataFrame({"trip_id": ["T"], "bus": ["B1"], "block": ["B1"], "route_id": ["r"], "start_s": [0.0],
                          "end_s": [t1], "stops": [2]})
    return trip_table(events, trips, SeriesIndex(series, 1.0)).iloc[0]


def test_an_empty_battery_that_ends_a_trip_holding_regen_shows_no_negative_energy():
    # 100 s driving on an empty battery (all refused), then 20 s braking into the last stop
    s = _series([(60e3, 5e3, 0.0, 0.0, 65e3)] * 100 + [(0.0, 5e3, 40e3, 0.0, 0.0)] * 20)
    t = _trip(s, 120.0)
    terminal = s["terminal_power_w"].sum() / 3.6e6
    assert terminal < 0  # what the battery gave at its terminals: less than nothing
    assert t["needed_kwh"] == pytest.approx((100 * 65e3 + 20 * 5e3 - 20 * 40e3) / 3.6e6)
    assert t["delivered_kwh"] == 0.0 and t["unmet_kwh"] == pytest.approx(t["needed_kwh"])
    assert t["regen_held_kwh"] == pytest.approx(-terminal) and not t["regenerates_net"]


def test_a_trip_that_truly_regenerates_more_than_it_uses_says_so():
    s = _series([(0.0, 5e3, 30e3, 0.0, 0.0)] * 100)  # downhill, regenerating all the way
    with pytest.warns(UserWarning, match="1 trip\\(s\\) regenerate more than they use"):
        t = _trip(s, 100.0)
    assert t["needed_kwh"] == pytest.approx(-100 * 25e3 / 3.6e6) and t["regenerates_net"]
    assert t["delivered_kwh"] == pytest.approx(t["needed_kwh"]) and t["unmet_kwh"] == 0.0


def test_charging_during_a_trip_is_apart_from_its_energy():
    # 50 s driving, 60 s at a 150 kW charger (auxiliaries 5 kW), 50 s driving
    drive = [(60e3, 5e3, 0.0, 0.0, 0.0)] * 50
    s = _series(drive + [(0.0, 5e3, 0.0, 150e3, 0.0)] * 60 + drive)
    t = _trip(s, 160.0)
    assert s["terminal_power_w"].sum() < 0  # the battery took in more than it gave
    assert t["charged_kwh"] == pytest.approx(60 * 150e3 / 3.6e6)
    assert t["needed_kwh"] == pytest.approx((100 * 65e3 + 60 * 5e3) / 3.6e6) == t["delivered_kwh"]
