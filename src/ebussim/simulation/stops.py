"""A bus vehicle's stops as SUMO holds them, read once when it departs.

The energy plugin needs, when a bus reaches a stop, which stop it is (busStop, trip, ``until``), and
the ``schedule`` driver needs the next one (lane, position, ``until``, ``duration``). Asking SUMO at
every stop (``vehicle.getStops(v, 2)`` and the fields of the two ``TraCINextStopData`` it returns)
cost 25 us CPU a stop on Cairns in the run (13 us the call, 11 us three attribute reads: SWIG
property getters, each 0.4 us warm and several times that right after a SUMO step), a sixth of the
plugin's own time there. So the stops are read once when the vehicle departs (``getStops(v, 0)``:
after insertion, so SUMO's own view, flows' shifted ``until`` included) into plain tuples, and a
stop reached is the next planned one. Each is checked against SUMO with one cheap getter, the
stop's busStop id (``getStopParameter(v, 0, "busStop")``: 3.5 us cold); a stop SUMO skipped (a
teleport past it) moves the pointer to the first planned stop with that id, and a stop the plan does
not hold (added by another client) re-reads the plan from SUMO. ``rereads`` and ``skipped`` count them.
"""

from __future__ import annotations

from typing import NamedTuple


class PlannedStop(NamedTuple):
    """One stop of a vehicle as SUMO's ``TraCINextStopData`` gives it (plain values: cheap to read)."""

    bus_stop: str  # the stopping place's id ('' a stop on a lane)
    trip_id: str
    until_s: float  # SUMO's ``until``; SUMO's invalid value (-1073741824) when the stop has none
    lane: str
    end_pos_m: float
    duration_s: float


def planned(sd) -> PlannedStop:
    """A ``TraCINextStopData`` as a :class:`PlannedStop`."""
    return PlannedStop(sd.stoppingPlaceID, sd.tripId, sd.until, sd.lane, sd.endPos, sd.duration)


class StopPlan:
    """Per SUMO vehicle: its stops read at departure and the index of the next one."""

    def __init__(self, ls):
        self.ls = ls
        self.plan: dict = {}  # vehicle -> list of PlannedStop
        self.next: dict = {}  # vehicle -> index into its plan of the next stop
        raw = getattr(ls, "_libsumo", None)  # libsumo's C function where the module has it (a stand-in gives its getter)
        self.get_stop_parameter = getattr(raw, "vehicle_getStopParameter", None) or getattr(
            ls.vehicle, "getStopParameter", None)
        self.rereads = 0  # stops the plan did not hold (the plan was read again)
        self.skipped = 0  # planned stops SUMO passed without stopping

    def _read(self, v: str) -> list:
        plan = self.plan[v] = [planned(sd) for sd in self.ls.vehicle.getStops(v, 0)]
        self.next[v] = 0
        return plan

    def depart(self, v: str) -> None:
        """Vehicle ``v`` entered the network: read its stops."""
        self._read(v)

    def arrive(self, v: str) -> None:
        """Vehicle ``v`` left the network."""
        self.plan.pop(v, None)
        self.next.pop(v, None)

    def upcoming(self, v: str) -> PlannedStop | None:
        """The stop ``v`` drives to next (None: no further stop)."""
        plan = self.plan.get(v)
        if plan is None:  # a vehicle whose departure was not seen
            plan = self._read(v)
        k = self.next[v]
        return plan[k] if k < len(plan) else None

    def reached(self, v: str) -> PlannedStop | None:
        """``v`` started a stop (SUMO's stop-starting list): that stop, checked against SUMO's busStop
        id; the next stop is then :meth:`upcoming`. None: SUMO lists no stop for ``v``."""
        plan = self.plan.get(v)
        if plan is None:
            plan = self._read(v)
        k = self.next[v]
        sid = self.get_stop_parameter(v, 0, "busStop") if self.get_stop_parameter is not None else None
        if sid is not None and (k >= len(plan) or plan[k].bus_stop != sid):
            j = next((j for j in range(k, len(plan)) if plan[j].bus_stop == sid), None)
            if j is None:  # not in the plan: SUMO's stops now, the one it stands at first
                self.rereads += 1
                plan, k = self._read(v), 0
            else:
                self.skipped += j - k
                k = j
        if k >= len(plan):
            return None
        self.next[v] = k + 1
        return plan[k]


__all__ = ["PlannedStop", "StopPlan", "planned"]
