"""The gridlock watch of a coupled run: vehicles stuck, teleports, late buses, and buses that cannot go on.

A network given more traffic than it can carry locks up: cars stand still for minutes,
SUMO teleports them out of the jam (``time-to-teleport``), buses fall behind their timetable
and the day's energy stops meaning anything. :class:`JamWatch` looks every ``every_s``
simulated seconds (not every step: a check reads every vehicle once) and

* counts the vehicles standing still (SUMO's waiting time: below 0.1 m/s since they last
  moved, not counting a planned stop) for more than ``stuck_s``, and the edge with most of them;
* takes the teleports so far (counted every step by the caller, one integer);
* counts the buses more than ``late_s`` behind the timetabled departure of their next stop;
* counts the buses standing still off their stops for more than ``bus_stuck_s`` (a bus held
  that long is the jam's first sign on a bus network, before it spreads to many cars);

and returns a warning when one of these escalates (first at ``min_stuck`` stuck vehicles,
``min_teleports`` teleports, ``min_late`` late buses or one stuck bus, then each time a count doubles): one
warning per escalation, not one per check (one late bus alone is a timetable tight for the
network, as on Terre Haute's shapes network; the trip table shows its delay). A bus standing still for ``abort_s`` or that far behind its
timetable cannot finish its block: :meth:`check` then raises a :class:`~ebussim.errors.SumoError`.
"""

from __future__ import annotations

import math
from collections import Counter

from ebussim.errors import SumoError

#: Defaults: check every 60 simulated s; stuck = standing > 180 s (longer than any signal
#: cycle; SUMO's default teleport after 300 s ends most jams sooner); late = 10 min behind the
#: timetable; a bus standing 10 min off its stops is warned about on its own; a bus 1 h stuck or
#: behind cannot serve its block. (All chosen, not sourced.)
EVERY_S = 60.0
STUCK_S = 180.0
LATE_S = 600.0
BUS_STUCK_S = 600.0
ABORT_S = 3600.0


def _clock(t: float) -> str:
    return f"{int(t // 3600):02d}:{int(t % 3600 // 60):02d}"


def _n(n: int, one: str, many: str | None = None) -> str:
    return f"{n:,} {one if n == 1 else (many or one + 's')}"


def _span(s: float) -> str:
    return f"{s / 60:g} min" if s >= 60 and s % 60 == 0 else f"{s:g} s"


def _level(n: int, first: int) -> int:
    """0 below ``first``, then 1, 2, 3... each time ``n`` doubles."""
    return 0 if n < first else 1 + int(math.floor(math.log2(n / first)))


class JamWatch:
    """Watches one libsumo run (``ls``); ``buses`` maps SUMO vehicle ids to bus names."""

    def __init__(self, ls, buses: dict, *, every_s: float = EVERY_S, stuck_s: float = STUCK_S, late_s: float = LATE_S,
                 abort_s: float = ABORT_S, bus_stuck_s: float = BUS_STUCK_S, min_stuck: int = 25,
                 min_teleports: int = 25, min_late: int = 3):
        self.ls = ls
        self.buses = buses
        self.every_s = float(every_s)
        self.stuck_s = float(stuck_s)
        self.late_s = float(late_s)
        self.abort_s = float(abort_s)
        self.bus_stuck_s = float(bus_stuck_s)
        self.min_stuck = int(min_stuck)
        self.min_teleports = int(min_teleports)
        self.min_late = int(min_late)
        self.next_s = -math.inf
        self.levels = (0, 0, 0, 0)  # stuck vehicles, teleports, late buses, stuck buses: the highest warned
        self.worst_stuck = 0
        self.checks = 0

    def due(self, t: float) -> bool:
        return t >= self.next_s

    def check(self, t: float, teleports: int) -> str | None:
        """Look at the network at simulation time ``t``; a warning text when things escalated."""
        self.checks += 1
        self.next_s = t + self.every_s
        veh = self.ls.vehicle
        wait = veh.getWaitingTime
        stuck = [v for v in veh.getIDList() if wait(v) > self.stuck_s]
        self.worst_stuck = max(self.worst_stuck, len(stuck))
        edges = Counter(veh.getRoadID(v) for v in stuck)
        late = []
        stuck_buses = []
        for v in (x for x in stuck if x in self.buses):
            w = wait(v)
            if w > self.bus_stuck_s:
                stuck_buses.append((w, v))
            if w > self.abort_s:
                raise SumoError(f"the simulation stopped at {_clock(t)}: bus {self.buses[v]} (SUMO vehicle {v}) has stood "
                                f"still for {w / 60:.0f} min on edge {veh.getRoadID(v)} and cannot finish its block; "
                                f"{len(stuck):,} vehicles stuck, {teleports:,} teleports: the network cannot carry this "
                                "traffic (give less, e.g. --traffic none or a number of vehicles per hour)")
        for v in self._buses_on_road():
            behind = self._behind(v, t)
            if behind > self.late_s:
                late.append((behind, v))
        if late:
            behind, v = max(late)
            if behind > self.abort_s:
                raise SumoError(f"the simulation stopped at {_clock(t)}: bus {self.buses[v]} (SUMO vehicle {v}) is "
                                f"{behind / 60:.0f} min behind its timetable and cannot finish its block; "
                                f"{len(stuck):,} vehicles stuck, {teleports:,} teleports: the network cannot carry this "
                                "traffic (give less, e.g. --traffic none or a number of vehicles per hour)")
        levels = (_level(len(stuck), self.min_stuck), _level(teleports, self.min_teleports), _level(len(late), self.min_late),
                  _level(len(stuck_buses), 1))
        if not any(a > b for a, b in zip(levels, self.levels)):
            return None
        self.levels = tuple(max(a, b) for a, b in zip(levels, self.levels))
        jam = levels[0] > 0 or levels[1] > 0 or levels[3] > 0
        where = ""
        if edges:
            edge, n = edges.most_common(1)[0]
            where = f" (worst edge {edge}, {_n(n, 'vehicle')})"
        head = f"traffic jam at {_clock(t)}" if jam else f"buses behind their timetable at {_clock(t)}"
        text = (f"{head}: {_n(len(stuck), 'vehicle')} stuck for over {_span(self.stuck_s)}{where}; "
                f"{teleports:,} teleports so far; {_n(len(late), 'bus', 'buses')} over {_span(self.late_s)} late")
        if late:
            behind, v = max(late)
            text += f" (worst {self.buses[v]}, {behind / 60:.0f} min)"
        if stuck_buses:
            w, v = max(stuck_buses)
            text += (f"; {_n(len(stuck_buses), 'bus', 'buses')} standing still for over {_span(self.bus_stuck_s)} "
                     f"(longest {self.buses[v]}, {w / 60:.0f} min on edge {veh.getRoadID(v)})")
        return text

    def _buses_on_road(self):
        ids = self.ls.vehicle.getIDList()
        if len(ids) > 4 * len(self.buses):
            on = set(ids)
            return [v for v in self.buses if v in on]
        return [v for v in ids if v in self.buses]

    def _behind(self, v: str, t: float) -> float:
        """How far bus ``v`` is behind the timetabled departure of its next stop [s] (0 if on time)."""
        stops = self.ls.vehicle.getStops(v, 1)
        if not stops:
            return 0.0
        until = stops[0].until
        if until < 0 or stops[0].arrival >= 0:  # no timetable, or standing at the stop already
            return 0.0
        return max(t - until, 0.0)
