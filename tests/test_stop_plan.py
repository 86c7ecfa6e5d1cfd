"""The stop plan read at departure: the stop a bus reached is the next planned one, checked against SUMO."""

from types import SimpleNamespace

from ebussim.simulation.stops import StopPlan


def _sd(bus_stop, until_s, trip="t1"):
    return SimpleNamespace(stoppingPlaceID=bus_stop, tripId=trip, until=until_s, lane=f"{bus_stop}e_0", endPos=50.0,
                           duration=0.0)


class _Sumo:
    """A stand-in for libsumo: ``stops`` the vehicle's stops now (SUMO drops a stop when it ends), ``at`` the
    busStop it stands at (what getStopParameter(v, 0, "busStop") gives)."""

    def __init__(self, stops):
        self.stops = list(stops)
        self.at = None
        self.reads = 0
        self.vehicle = SimpleNamespace(getStops=self._get_stops, getStopParameter=lambda v, i, key: self.at)

    def _get_stops(self, v, limit):
        self.reads += 1
        return self.stops if limit == 0 else self.stops[:limit]


def test_stops_come_from_the_plan_read_once_and_follow_the_bus():
    sumo = _Sumo([_sd("A", 100.0), _sd("B", 200.0), _sd("C", 300.0, "t2")])
    plan = StopPlan(sumo)
    plan.depart("bus_1")
    assert plan.upcoming("bus_1").bus_stop == "A"
    for name, until_s, trip in (("A", 100.0, "t1"), ("B", 200.0, "t1"), ("C", 300.0, "t2")):
        sumo.at = name
        got = plan.reached("bus_1")
        assert (got.bus_stop, got.until_s, got.trip_id) == (name, until_s, trip)
    assert plan.upcoming("bus_1") is None
    assert sumo.reads == 1 and plan.skipped == 0 and plan.rereads == 0


def test_a_skipped_stop_moves_the_plan_on_and_an_unknown_one_rereads_it():
    sumo = _Sumo([_sd("A", 100.0), _sd("B", 200.0), _sd("C", 300.0)])
    plan = StopPlan(sumo)
    plan.depart("bus_1")
    sumo.at = "B"  # A passed (a teleport past it): B is the stop reached, C the next
    assert plan.reached("bus_1").bus_stop == "B"
    assert plan.skipped == 1 and plan.upcoming("bus_1").bus_stop == "C"
    sumo.stops = [_sd("X", 250.0), _sd("C", 300.0)]  # a stop another client inserted
    sumo.at = "X"
    got = plan.reached("bus_1")
    assert (got.bus_stop, got.until_s) == ("X", 250.0)
    assert plan.rereads == 1 and plan.upcoming("bus_1").bus_stop == "C"
