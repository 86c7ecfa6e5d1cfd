"""How SUMO's buses drive: to the speed limit (``limit``) or to the timetable (``schedule``).

``limit`` is SUMO as it is: every leg at the speed limit (and the traffic), then the bus waits
at the stop for its ``until``. ``schedule`` paces every leg to the timetable, as a driver who
sees the clock: when a bus leaves a stop (or the depot) the :class:`Pacer` reads the distance
to its next stop once (along the vehicle's route to the stop's lane and end position) and
gives the bus the cruise speed that brings it there at the stop's ``until`` less the dwell
(:func:`leg_speed_mps`, the solve of :mod:`ebussim.profile`: accelerate at ``a``, cruise at
``v``, brake at ``b``, ``d = v T - v^2 / 2 (1/a + 1/b)``) as its maximum speed
(``vehicle.setMaxSpeed``). SUMO still bounds it by the lane's limit and by car-following, so
limits and traffic win; a bus that cannot make its time (late) drives at its vType's maximum
speed, i.e. the limit. A cruise speed is never below ``min_cruise_mps``: slack becomes standing
time at the stop (a bus does not crawl). A bus that halts between stops (a signal, a queue) is
paced again when it moves off (looked for every 5 s), so it makes up the lost time on the rest of
the leg; a late bus stays at the limit until its next stop. The distance to the stop is the
vehicle's route read once at departure (edge lengths and the internal lanes between consecutive
edges, cached per edge and per edge pair, summed as SUMO's ``MSRoute::getDistanceBetween`` sums
them) from its route index and lane position, not ``getDrivingDistance`` (9.6 us CPU a call on
Cairns against ~1 us for the three plain getters; on a junction lane, or off its route, the pacer
asks ``getDrivingDistance``); the next stop is the plugin's :class:`~ebussim.simulation.stops.StopPlan`'s (the vehicle's stops
read once at departure), so a leg costs one ``setMaxSpeed`` and three getters, none per step:
the halts are found in the speeds the plugin reads anyway.

``setMaxSpeed``, not ``setSpeedFactor``: the solve gives an absolute cruise speed, and a speed
factor multiplies each lane's limit, so the bus would cruise faster or slower on every lane of
the leg than solved. Krauss driver imperfection takes ``sigma * accel * dt * U(0, 1)`` off the
speed every step (SUMO's ``MSCFModel_Krauss::dawdle2``), so a bus cruising at its maximum
averages ``sigma * accel * dt / 2`` below it: the maximum is set that much above the solved
cruise. Measured on the case study's first 50 min with no minimum cruise (the pace exact):
without that the buses reached their stops 10 s later than aimed (some late), with it within
4 s of the aim and never late (``tests/test_pacing.py``).

Under ``schedule`` the bus vTypes also get the driving parameters of measured buses at run time
(``vehicletype.setAccel / setDecel / setImperfection`` when the first bus of a vType departs),
so scenario files and the shipped examples stay as built. Sources of :class:`PacingConfig`:

- ``accel_mps2 = 1.605``: calibrated on measured bus driving, not on the reference's answer
  (``python tools/accel_calibration.py``, ``tools/accel_calibration.md``). The vType ``accel`` cannot
  be observed in a measured cycle, but the realised 95th percentile of positive acceleration can: on
  the calibration network (``sumo_networks/platon_case_study``, the whole day, 180 trips) ``accel``
  1.605 m/s^2 makes the median over the trips of the realised P95 (``ebussim.dutycycle.trace_statistics``)
  equal the measured Manhattan bus cycle's 1.24 m/s^2, the middle of the three measured bus cycles of
  ``../shared/data/cycles`` (NREL ADVISOR library: Manhattan bus 1.24, New York bus 2.24, Orange County
  bus 1.20); SUMO seeds 42 / 43 / 44 gave 1.605 / 1.606 / 1.594. Held out on three other networks
  (Israel 2126, Terre Haute shapes, Bologna), 1.605 realises 1.40-1.54, inside the measured band
  1.20-2.24 on all of them, where the earlier 1.25 left three of the four networks below it
  (case study 1.03, Terre Haute 1.12, Israel 1.18).
  Why a vType value above the measured P95 is needed: the earlier default, 1.25, was the median of
  the measured cycles' P95s themselves (1.25, 2.24, 1.21 m/s^2 over the 1 Hz samples with
  |a| > 0.05 m/s^2, ``python tools/bus_cycle_stats.py``), on the reasoning that Krauss accelerates at
  ``accel`` until its desired speed. With Krauss dawdling (``sigma`` 0.5) that is not what a bus
  realises: with ``sigma`` 0 the realised P95 equals ``accel`` exactly, with 0.5 the cruise noise
  (46-62 % of the positive 1 s accelerations below 0.3 m/s^2 on the case study, against 18-47 % in
  the measured cycles) dilutes it to 0.77-0.96 x ``accel``, depending on the network.
- ``decel_mps2 = 1.70``: the median over the same three measured bus cycles of each cycle's 95th
  percentile of braking (1.61, 1.70, 1.71 m/s^2, same samples and tool). A P95, not the mean: SUMO's
  Krauss model brakes for a stop at ``decel``, so this is the rate a bus actually uses, not the
  average over partial pedal. (The catalogue vTypes carry 1.0 / 1.0, the SORT comfort limits used
  for the reference's own driver.)
- ``min_cruise_mps = 6.3``: the lowest cruise a paced leg gets. The 25th percentile of the
  per-movement peak speed (stop to stop) in the Manhattan bus cycle, the slowest measured bus
  cycle (6.3 m/s; New York bus 5.3, Orange County 8.6; same tool). Chosen: the Manhattan one,
  a dense-city bus at its slow quartile, not the New York bus's 600 s fragment.
- ``sigma = 0.5``: Krauss driver imperfection, SUMO's default for every vClass (SUMO docs,
  "Definition of Vehicles, Vehicle Types, and Routes", vType attribute ``sigma``); no measured
  bus value was found, so the default is kept and written out (chosen).
- ``dwell_s = 20``: the time a driver allows for boarding before the stop's ``until`` when the
  stop itself gives no ``duration`` (the shipped scenarios write ``duration="0"`` and the
  departure as ``until``): the reference's 20 s dwell at each intermediate stop (PLATON D4.2,
  section 5.7) and ``ebussim.profile``'s ``default_dwell_s``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ebussim.errors import ParameterError

_HALT_MPS = 0.1  # slower than this a bus stands: SUMO's halting speed (SUMO_const_haltingSpeed, its waiting-time threshold)
_CHECK_S = 5.0  # how often halted buses are looked for (chosen: a red light or a queue lasts longer)
_INVALID_M = -1073741824.0  # SUMO's INVALID_DOUBLE_VALUE, what getDrivingDistance gives for a place not on the route ahead

#: The drivers a day can run with (``DayConfig.driver``, ``simulate --driver``).
DRIVERS = ("schedule", "limit")
DEFAULT_DRIVER = "schedule"


def check_driver(driver) -> str:
    """``driver`` as one of :data:`DRIVERS`, else a ParameterError naming the choices."""
    if isinstance(driver, str) and driver.strip().lower() in DRIVERS:
        return driver.strip().lower()
    raise ParameterError(f"driver = {driver!r}: give one of {', '.join(DRIVERS)} (schedule: every leg paced to the "
                         "timetable; limit: at the speed limit, then wait at the stop)")


@dataclass(frozen=True)
class PacingConfig:
    """The ``schedule`` driver's parameters (sources in the module docstring)."""

    accel_mps2: float = 1.605  # calibrated on the measured bus cycles' realised P95 (module docstring)
    decel_mps2: float = 1.70
    sigma: float = 0.5
    min_cruise_mps: float = 6.3
    dwell_s: float = 20.0

    def __post_init__(self):
        for name in ("accel_mps2", "decel_mps2", "min_cruise_mps"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ParameterError(f"PacingConfig.{name} = {v!r}: give a finite value > 0")
        if not (isinstance(self.sigma, (int, float)) and 0 <= self.sigma <= 1):
            raise ParameterError(f"PacingConfig.sigma = {self.sigma!r}: give Krauss's imperfection in [0, 1]")
        if not (isinstance(self.dwell_s, (int, float)) and math.isfinite(self.dwell_s) and self.dwell_s >= 0):
            raise ParameterError(f"PacingConfig.dwell_s = {self.dwell_s!r}: give a time >= 0 s")


def leg_speed_mps(distance_m: float, time_s: float, accel_mps2: float, decel_mps2: float,
                  min_cruise_mps: float, max_speed_mps: float) -> float | None:
    """The cruise speed that drives ``distance_m`` from and to standstill in ``time_s``.

    The smallest root of ``d = v T - c v^2`` (``c = (1/a + 1/b) / 2``), raised to
    ``min_cruise_mps`` (slack becomes standing time); a leg too short to reach ``min_cruise_mps``
    is a triangle and gets it too (SUMO caps the peak itself). ``None``: late, the leg cannot
    be driven in ``time_s`` below ``max_speed_mps`` (drive at the limit).
    """
    c = 0.5 * (1.0 / accel_mps2 + 1.0 / decel_mps2)
    if distance_m <= 0:
        return min_cruise_mps
    if time_s <= 0:
        return None
    disc = time_s * time_s - 4.0 * c * distance_m
    if disc < 0:  # even a triangle at any peak is too slow
        return None
    v = (time_s - math.sqrt(disc)) / (2.0 * c)
    if v > max_speed_mps:
        return None
    return max(v, min_cruise_mps)


class Pacer:
    """The ``schedule`` driver inside the simulation child (the energy plugin calls it).

    :meth:`depart` when a bus enters the network, :meth:`leave` when it ends a stop: both pace
    the leg to the next stop; :meth:`arrive` when it leaves the network. ``legs``, ``late_legs``
    count what it did.
    """

    def __init__(self, ls, config: PacingConfig, stops):
        self.ls = ls
        self.cfg = config
        self.stops = stops  # the plugin's StopPlan (ebussim.simulation.stops): each vehicle's next stop
        self.types_set: set = set()  # the bus vTypes that have the driving parameters
        # vehicle -> its maxSpeed at departure (the limit a late bus gets back). Per vehicle, read
        # before the first setMaxSpeed: that gives the vehicle its own copy of the vType (a new id).
        self.max_mps: dict = {}
        self.paced_s: dict = {}  # vehicle -> when its leg was last paced
        self.leg: dict = {}  # vehicle -> the leg it is paced on (edge, position, lane, arrival aimed at), None: at the limit
        self.next_check_s = -math.inf  # the next look for buses moving off after a halt
        self.halted: set = set()  # the buses read (not at a stop) that stood at the last look
        self.key = None  # the set on the road at the last look (the plugin's road_bus array)
        # The leg's distance along the route (what getDrivingDistance sums, from the route read once):
        self.route: dict = {}  # vehicle -> (its route's edges, their lengths [m], the internal lanes' length to the next edge [m])
        self.edge_m: dict = {}  # edge -> its length [m] (its first lane's, as MSEdge::getLength)
        self.internal_m: dict = {}  # (edge, next edge) -> the internal lanes' length between them [m]
        self.fallbacks = 0  # legs measured by getDrivingDistance (a bus on a junction lane, or off its route)
        raw = getattr(ls, "_libsumo", None)  # libsumo's C functions where the module has them (a stand-in gives its getters)
        veh = ls.vehicle
        self.get_road = getattr(raw, "vehicle_getRoadID", None) or veh.getRoadID
        self.get_route_index = getattr(raw, "vehicle_getRouteIndex", None) or veh.getRouteIndex
        self.get_lane_pos = getattr(raw, "vehicle_getLanePosition", None) or veh.getLanePosition
        # Krauss dawdling takes sigma * accel * dt * U(0, 1) off the speed every step, on average half of
        # sigma * accel * dt below the maximum speed at cruise: the maximum is set that much higher, so the
        # bus's mean cruise is the solved one (SUMO's MSCFModel_Krauss::dawdle2).
        self.dawdle_mps = 0.5 * config.sigma * config.accel_mps2 * ls.simulation.getDeltaT()
        self.legs = 0
        self.late_legs = 0

    def depart(self, v: str, t: float) -> None:
        """Bus vehicle ``v`` entered the network: its vType gets the driving parameters (once
        per vType), then its first leg is paced."""
        vt = self.ls.vehicle.getTypeID(v)
        if vt not in self.types_set:
            types = self.ls.vehicletype
            types.setAccel(vt, self.cfg.accel_mps2)
            types.setDecel(vt, self.cfg.decel_mps2)
            types.setImperfection(vt, self.cfg.sigma)
            self.types_set.add(vt)
        self.max_mps[v] = self.ls.vehicle.getMaxSpeed(v)
        self.route[v] = self._route_table(self.ls.vehicle.getRoute(v))
        self.leave(v, t)

    def arrive(self, v: str) -> None:
        """Bus vehicle ``v`` left the network."""
        self.max_mps.pop(v, None)
        self.paced_s.pop(v, None)
        self.leg.pop(v, None)
        self.route.pop(v, None)
        self.halted.discard(v)

    def starts(self, speeds_mps: list, vehicles: list, t: float, key=None) -> None:
        """Every ``_CHECK_S`` seconds: re-pace the buses that moved off after a halt between stops
        (a signal, a queue) since the last check, so the time it cost is made up on the rest of
        the leg. ``speeds_mps``: the speeds now of ``vehicles`` (the buses read this step: on the
        road, not standing at a stop), plain lists as the plugin reads them; ``key`` changes whenever
        the set on the road does (the plugin's ``road_bus`` array): a look right after a change only
        records who stands, as before. A check, not every step, in plain Python over the ~40 buses
        (the numpy row and pass it replaced cost ~20 us a check)."""
        if t < self.next_check_s:
            return
        self.next_check_s = t + _CHECK_S
        was = self.halted if key is self.key else ()
        self.key = key
        halted = set()
        moved = []
        for v, s in zip(vehicles, speeds_mps):
            if s < _HALT_MPS:  # standing (SUMO's invalid value of a teleporting bus too)
                halted.add(v)
            elif v in was:
                moved.append(v)
        self.halted = halted
        for v in moved:
            leg = self.leg.get(v)  # None: late (at the limit) or no timed stop ahead; nothing to re-pace
            if leg is not None and t - self.paced_s.get(v, -math.inf) > _CHECK_S + 1.0:  # else it left its stop since
                self._pace(v, t, self.max_mps[v], leg)

    def leave(self, v: str, t: float) -> None:
        """Bus vehicle ``v`` leaves a stop (or the depot) at ``t``: its maximum speed for the leg to its next stop."""
        vmax = self.max_mps.get(v)
        if vmax is None:  # a vehicle whose departure the pacer did not see
            return self.depart(v, t)
        sd = self.stops.upcoming(v)
        leg = None
        if sd is not None and sd.until_s > -1e9:  # a stop with only a duration has no time to pace to: the limit
            edge, lane_index = sd.lane.rsplit("_", 1)
            leg = (edge, sd.end_pos_m, int(lane_index), sd.until_s - max(sd.duration_s, self.cfg.dwell_s))
        self._pace(v, t, vmax, leg)

    def _pace(self, v: str, t: float, vmax: float, leg) -> None:
        """Set ``v``'s maximum speed for the ``leg`` (next stop's edge, position, lane, arrival aimed at)
        from where it is at ``t``; a late bus (or no leg) gets ``vmax`` and is not paced again before its next stop."""
        ls = self.ls
        self.paced_s[v] = t
        speed = None
        if leg is not None:
            dist_m = self.distance_m(v, leg[0], leg[1], leg[2])
            if 0 <= dist_m < 1e7:  # else SUMO's invalid distance (the stop is not on the route ahead): the limit
                # Bounded by the bus's own maximum: a pace above a lane's limit is the limit there (SUMO
                # caps it), as for a late bus. (getAllowedSpeed is no bound: it includes the last pace.)
                speed = leg_speed_mps(dist_m, leg[3] - t, self.cfg.accel_mps2, self.cfg.decel_mps2,
                                      self.cfg.min_cruise_mps, vmax)
                self.legs += 1
                self.late_legs += speed is None
        self.leg[v] = None if speed is None else leg
        ls.vehicle.setMaxSpeed(v, vmax if speed is None else min(speed + self.dawdle_mps, vmax))

    # -- the leg's distance along the route --
    def distance_m(self, v: str, edge: str, pos_m: float, lane_index: int) -> float:
        """The driving distance [m] from where ``v`` is to ``pos_m`` on ``edge``, as SUMO's
        ``vehicle.getDrivingDistance(v, edge, pos_m, lane_index)`` gives it (``MSRoute::getDistanceBetween``:
        the first ``edge`` on the route from the vehicle's route index on, the edges' lengths and the
        internal lanes' between them), from the route read at departure. A vehicle on a junction lane
        (its route index still names the edge before it), or whose road is not its route's edge at its
        index (rerouted), gets ``getDrivingDistance`` itself. Beyond the route: SUMO's invalid value."""
        table = self.route.get(v)
        road = self.get_road(v)
        i = self.get_route_index(v)
        if table is None or road[:1] == ":" or not (0 <= i < len(table[0])) or table[0][i] != road:
            self.fallbacks += 1
            return self.ls.vehicle.getDrivingDistance(v, edge, pos_m, lane_index)
        edges, length_m, internal_m = table
        from_m = self.get_lane_pos(v)
        if edge == road and from_m <= pos_m:
            return pos_m - from_m
        try:
            k = edges.index(edge, i + 1)
        except ValueError:
            return _INVALID_M
        d = -from_m
        for j in range(i, k):  # summed in SUMO's order (MSRoute::getDistanceBetween), so the very same double
            d += length_m[j]
            d += internal_m[j]
        return d + pos_m

    def _route_table(self, edges) -> tuple:
        """(edges, each edge's length [m], the internal lanes' length from each edge to the next [m])."""
        edges = tuple(edges)
        length_m = [self._edge_m(e) for e in edges]
        internal_m = [self._internal_m(e, f) for e, f in zip(edges, edges[1:])] + [0.0]
        return edges, length_m, internal_m

    def _edge_m(self, edge: str) -> float:
        m = self.edge_m.get(edge)
        if m is None:
            m = self.edge_m[edge] = self.ls.lane.getLength(f"{edge}_0")
        return m

    def _internal_m(self, edge: str, follower: str) -> float:
        """The internal lanes' length from ``edge`` to ``follower`` (``MSEdge::getInternalFollowingLengthTo``:
        the via lane of the first of ``edge``'s lanes' links that reaches ``follower``, then that internal
        edge's own link on, each internal edge counted by its first lane's length); 0 without internal links."""
        key = (edge, follower)
        m = self.internal_m.get(key)
        if m is not None:
            return m
        m = 0.0
        cur = self._via_edge(edge, follower)
        seen = set()
        while cur is not None and cur[:1] == ":" and cur not in seen:
            seen.add(cur)
            m += self._edge_m(cur)
            cur = self._via_edge(cur, follower)
        self.internal_m[key] = m
        return m

    def _via_edge(self, edge: str, follower: str):
        """The internal edge of the first link from ``edge``'s lanes to ``follower`` (None: a link without one, or none)."""
        ls = self.ls
        for j in range(ls.edge.getLaneNumber(edge)):
            for link in ls.lane.getLinks(f"{edge}_{j}"):
                if link[0].rsplit("_", 1)[0] == follower:
                    return link[4].rsplit("_", 1)[0] if link[4] else None
        return None


__all__ = ["DEFAULT_DRIVER", "DRIVERS", "Pacer", "PacingConfig", "check_driver", "leg_speed_mps"]
