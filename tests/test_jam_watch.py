"""The gridlock watch: stuck vehicles, teleports, late buses; warnings once per escalation; a
bus that cannot go on stops the run; and the warnings of the simulation child reach the caller.

The unit tests drive :class:`ebussim.simulation.jam.JamWatch` with a stand-in for libsumo (a
jam is whatever the stand-in says); the last test runs the Cairns shapes network with light
traffic through the real child process.
"""

import warnings
from pathlib import Path
from types import SimpleNamespace

import pytest

from ebussim.errors import SumoError
from ebussim.simulation.jam import JamWatch

EXAMPLES = Path(__file__).resolve().parents[1] / "sumo_networks"
CAIRNS = EXAMPLES / "cairns_shapes"


class FakeSumo:
    """Just the getters JamWatch reads: vehicles with a waiting time, an edge and next stops."""

    def __init__(self):
        self.wait = {}
        self.edge = {}
        self.stops = {}  # vehicle -> (until_s, arrival_s) of its next stop
        self.vehicle = SimpleNamespace(
            getIDList=lambda: list(self.wait), getWaitingTime=lambda v: self.wait[v], getRoadID=lambda v: self.edge[v],
            getStops=lambda v, n: [SimpleNamespace(until=u, arrival=a) for u, a in [self.stops[v]]] if v in self.stops else [])

    def cars(self, n, wait_s, edge, prefix="car"):
        for i in range(n):
            v = f"{prefix}{edge}_{i}"
            self.wait[v] = wait_s
            self.edge[v] = edge


def test_a_jam_warns_with_its_numbers_and_the_worst_edge():
    ls = FakeSumo()
    ls.cars(30, 400.0, "E7")
    ls.cars(12, 250.0, "E3")
    ls.cars(500, 5.0, "E1")  # queued at a light: not stuck
    w = JamWatch(ls, {}).check(6 * 3600 + 14 * 60, teleports=45)
    assert w.startswith("traffic jam at 06:14: 42 vehicles stuck for over 3 min (worst edge E7, 30 vehicles)")
    assert "45 teleports so far" in w


def test_it_warns_once_per_escalation_not_at_every_check():
    ls = FakeSumo()
    watch = JamWatch(ls, {}, min_stuck=25)
    got = []
    for k, stuck in enumerate([0, 10, 30, 35, 40, 45, 70, 80, 130, 20]):
        ls.wait.clear()
        ls.cars(stuck, 600.0, "E9", prefix=f"k{k}_")
        got.append(watch.check(3600.0 + 60 * k, teleports=0))
    warned = [k for k, w in enumerate(got) if w]
    assert warned == [2, 6, 8]  # 30 (>= 25), 70 (>= 50), 130 (>= 100); a jam easing off is not news


def test_teleports_alone_escalate_too():
    watch = JamWatch(FakeSumo(), {}, min_teleports=10)
    assert watch.check(100.0, teleports=9) is None
    assert "10 teleports so far" in watch.check(160.0, teleports=10)
    assert watch.check(220.0, teleports=19) is None
    assert "20 teleports" in watch.check(280.0, teleports=20)


def test_late_buses_are_counted_against_their_next_stops_timetable():
    ls = FakeSumo()
    buses = {f"bus_{i}": f"C{i:03d}" for i in range(4)}
    for i, v in enumerate(buses):
        ls.wait[v] = 0.0
        ls.edge[v] = "E1"
    t = 10_000.0
    ls.stops = {"bus_0": (t - 900, -1), "bus_1": (t - 500, -1), "bus_2": (t - 1200, -1),  # 15, 8.3, 20 min behind
                "bus_3": (t - 900, t - 950)}  # standing at that stop already: not late
    watch = JamWatch(ls, buses, late_s=600, min_late=3)
    assert watch.check(t, 0) is None  # one or two late buses alone: a tight timetable, no warning
    ls.stops["bus_3"] = (t - 660, -1)
    w = watch.check(t + 60, 0)
    assert w.startswith("buses behind their timetable at 02:47: 0 vehicles stuck")  # late, but no jam
    assert "3 buses over 10 min late (worst C002, 21 min)" in w


def test_a_bus_that_cannot_finish_its_block_stops_the_run():
    ls = FakeSumo()
    ls.cars(100, 1000.0, "E5")
    ls.wait["bus_a"] = 3700.0
    ls.edge["bus_a"] = "E5"
    with pytest.raises(SumoError, match=r"bus C001 \(SUMO vehicle bus_a\) has stood still for 62 min on edge E5"):
        JamWatch(ls, {"bus_a": "C001"}, abort_s=3600).check(8 * 3600, teleports=3)
    ls.wait["bus_a"] = 0.0
    ls.stops["bus_a"] = (8 * 3600 - 4000.0, -1)
    with pytest.raises(SumoError, match="67 min behind its timetable"):
        JamWatch(ls, {"bus_a": "C001"}, abort_s=3600).check(8 * 3600, teleports=3)


@pytest.mark.sumo
def test_the_childs_jam_warnings_reach_the_caller_on_cairns_with_light_traffic(tmp_path):
    """Cairns' shapes network (bus roads only) with --traffic light: queues build up from the
    first departure (05:34). Light traffic does not gridlock it within 15 minutes here (the
    first vehicle standing 3 min comes after about 1.5 h), so the watch's bounds are lowered to
    see the queues: the warnings come from the child during the run and name the worst edge."""
    from ebussim.day import simulate_day

    first_departure_s = 20040.0
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        simulate_day(CAIRNS, tmp_path / "out", traffic="light", end_s=first_departure_s + 900, closure=False,
                     jam_watch={"stuck_s": 30, "min_stuck": 3})
    jams = [str(w.message) for w in caught if str(w.message).startswith("traffic jam at ")]
    assert jams, [str(w.message) for w in caught]
    assert all("worst edge e" in j and "stuck for over 30 s" in j for j in jams)
    hhmm = [int(j[15:17]) * 3600 + int(j[18:20]) * 60 for j in jams]
    assert hhmm[0] <= first_departure_s + 900 and hhmm == sorted(hhmm)


def test_one_bus_standing_still_off_its_stops_for_ten_minutes_is_a_jam_of_its_own():
    """On a bus network the jam shows first as one bus held on an edge (Cairns, light traffic:
    bus C007 from 07:04 on edge e285, warned at 07:15); cars alone would stay below min_stuck."""
    ls = FakeSumo()
    ls.cars(2, 400.0, "E5")  # two cars: far below min_stuck
    ls.wait["bus_7"], ls.edge["bus_7"] = 550.0, "E5"
    watch = JamWatch(ls, {"bus_7": "C007"})
    assert watch.check(7 * 3600, teleports=0) is None  # 9 min 10 s: a long red light or a blocked lane, not yet news
    ls.wait["bus_7"] = 660.0
    w = watch.check(7 * 3600 + 60, teleports=0)
    assert w.startswith("traffic jam at 07:01: 3 vehicles stuck for over 3 min (worst edge E5, 3 vehicles)")
    assert w.endswith("1 bus standing still for over 10 min (longest C007, 11 min on edge E5)")
    ls.wait["bus_7"] = 720.0
    assert watch.check(7 * 3600 + 120, teleports=0) is None  # the same bus still there: said already
