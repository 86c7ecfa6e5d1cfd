"""Background traffic for a scenario: seeded random trips sized to the network's capacity.

SUMO's ``randomTrips.py`` draws origin-destination pairs on the network (fringe edges
favoured, so cars cross the area) and routes them with ``duarouter``; the period between
departures sets the demand.

**Levels.** ``light`` and ``heavy`` are loads, not counts: a level is a target
volume-to-capacity ratio (v/c) of the network's most loaded edge, so the same word means
the same load on a network of bus roads only and on a whole city. The demand is found by
iteration (:func:`capacity_traffic`): route the random trips, count each edge's hourly flow
from the routes (the trips depart uniformly over the window, so a flow is the edge's uses
over the window's hours), divide by the edge's capacity (:func:`edge_capacities`), take the
statistic (:data:`VC_STATISTIC`, the maximum over the edges cars use) and scale the demand
by target / statistic (thinning the routed cars when there are too many, routing again when
too few); stop within :data:`VC_TOLERANCE` or after :data:`MAX_ITERATIONS` routings. The sizing routes one sample hour (:data:`SAMPLE_S`) and the day repeats it, so each
hour loads the network as measured. Seeded: the same seed gives the same routes.

**Capacity** of an edge: its lanes open to cars times the base saturation flow
(:data:`SATURATION_FLOW_VPH_PER_LANE`, 1,900 passenger cars per hour of green per lane,
HCM 2010 ch. 18) times the share of the time its movements may go: at a traffic
light the share of the cycle its links show green (``G``; a permissive ``g``, which yields,
counts half), read from the network's own signal programmes; at an unsignalised junction a
major link (``M``) counts 1, a minor or right-before-left link (``m``, ``=``) counts
:data:`MINOR_LINK_SHARE`, a stop or all-way stop link (``s``, ``w``) :data:`STOP_LINK_SHARE`;
a movement's share is the mean over its links; the edge's combines its movements as the HCM
combines a shared lane's (:func:`edge_capacities`); a dead end counts 1.

**The jam check** (:func:`jam_check`). A per-edge v/c cannot see every bottleneck: on a
network of bus roads only SUMO congested far below the edges' nominal capacity (Terre Haute's
shapes network at v/c 0.3, 1,067 cars/h: a bus 60 min late by 08:10; the cars' median time loss
155 s), at junctions metres apart, turns that block a lane, and signals in counter-phase. So after
the sizing the kept sample hour is run :data:`CHECK_REPEATS` times in a row through the ``sumo``
binary, with the scenario's buses and stops when given (``bus_routes``), and judged
(:func:`judge_check`): teleports, cars not arrived by the end, the cars' delay against their
free-flow time, a delay that grows from the first hour to the last (a queue that does not clear),
vehicles standing still for over 3 min at one look as the day's gridlock watch counts them
(:data:`JAM_STUCK_VEHICLES`), bus stops later than without cars (the 95th percentile over the
stops, :data:`JAM_BUS_DELAY_S`) and bus stops not made. With buses the cars run in the busiest
bus window (:func:`bus_window`), not from the first departure. A jam thins the sample (the same
nested subsets as the sizing) and checks again, at most :data:`MAX_CHECKS` runs. The highest
sample that passed is then **confirmed over the whole service day**, the sample repeated as the
day runs it (``confirm``); if that jams, the next lower sample that passed is confirmed (then a
halved one), at most :data:`MAX_CONFIRMS` runs. Why: on the case study at 1,587 cars/h a bus U-turning at terminal 1
must merge into the car stream that has priority; about 1 U-turn in 20 stood 3-5 min on the
junction with the single lane behind it full (the day's watch warned at 08:13: 44 vehicles stuck),
and two hours hold too few U-turns to see one (both two-hour checks at 1,587 passed with none
standing 3 min, the one over the day found 17 at once). The summary says ``limited_by`` (``"v/c
target"`` or ``"jam check"``) and each check's numbers (``over_the_day`` on the confirmations).
Seeded and deterministic.

**A number** (``--traffic 450``) stays vehicles per hour: no scaling, but the run's v/c is
measured and a warning says when the most loaded edge is over capacity; it keeps the density
guard of :func:`background_traffic` (``max_vehicles_per_lane_km_h``). A run's teleports are
counted by :func:`teleports_from_log`.
"""

from __future__ import annotations

import math
import re
import warnings
from collections import Counter
from pathlib import Path

import numpy as np

from ebussim.errors import ParameterError
from ebussim.progress import Progress

#: Target v/c of :data:`VC_STATISTIC` per level of the CLI's --traffic. Chosen (not from a source):
#: 0.3 leaves even the bottleneck mostly empty ("light"); 0.7 is a busy but stable bottleneck whose
#: queues clear, short of the 0.85-1.0 at which delay grows steeply toward capacity ("heavy").
LEVELS = {"none": 0.0, "light": 0.3, "heavy": 0.7}
# The levels have no density cap any more (the old fixed 2 and 8 veh/h per lane-km were one): a cap of
# density meant a different load on every network (it bound on the case study, heavy = v/c 0.04, but
# not on Cairns, light = v/c 0.31). The simulated :func:`jam_check` replaced it.
#: The jam check runs the sized sample hour this many times in a row, so a queue that does not
#: clear within an hour shows as a growing delay in the second. Chosen: 2 (each hour more costs a
#: sumo run's hour of cars).
CHECK_REPEATS = 2
#: After the last departure the check runs on this long [s] so cars under way can arrive. Chosen:
#: 15 min, longer than any free-flow crossing of the shipped networks (Terre Haute OSM's longest
#: random trip is about 10 min).
CHECK_DRAIN_S = 900.0
#: SUMO's --time-to-teleport for the check [s]: SUMO's default (300 s), as the day runs.
CHECK_TIME_TO_TELEPORT_S = 300.0
#: A car the check cannot insert within this long [s] is dropped (and counted as not arrived). Chosen:
#: a jam's insertion backlog made SUMO retry thousands of cars each step (a 4 x 4 grid at v/c 1.4:
#: 78 s for 2 h); a car waiting 10 min to enter is a jam whatever comes after.
CHECK_MAX_DEPART_DELAY_S = 600.0
#: With the scenario's buses in the check (``bus_routes``): the 95th percentile over the bus stops
#: ended in the check's window of each stop's delay behind its ``until`` less the same stop's delay
#: in the buses' own run without cars [s] above this, or buses that finish fewer than
#: (1 - :data:`JAM_BUS_STOPS_SHARE`) of the stops they finish without cars, is a jam.
#: Chosen: 2 min. Measured on the case study: a cars-only check passed 2,202 cars/h on its
#: single-lane road and the day then stopped at 08:19 (bus B2 stood 60 min on e0): its buses stop
#: off the lane (parking) and need a gap to pull out. With the buses, 2,202 cars/h jammed the check
#: (a stop 2,811 s late); 1,886 passed a 5 min bound on the largest stop delay (291 s, 1.1 % of cars
#: not arrived) and the day still warned of a jam at 06:32 (11 teleports, 178 of 180 trips).
#: The 95th percentile, not the largest stop's delay (the rule before): one stop is noisy, the
#: largest turned Cairns' 1,365 cars/h down for one stop 123 s late. The percentile still rejects the
#: case study's jams (``python tools/jam_check_table.py sumo_networks/platon_case_study
#: --cars-per-h 1120 1323 1450 1587 1886 2202``, the busiest two hours): 25-34 s at 1,120-1,461
#: cars/h, 48 s at 1,600, 652 s at 1,871 and 2,704 s at 2,187 (the largest stop: 104-109, 151,
#: 1,284, 4,487 s).
JAM_BUS_DELAY_S = 120.0
JAM_BUS_STOPS_SHARE = 0.05
#: Where :func:`bus_window` gives no load time (the confirmation over the day, buses without timed
#: stops) the check loads buses departing up to this long before its window [s] (pull-outs). Chosen: 1 h.
CHECK_BUS_LEAD_S = 3600.0
#: At most this many runs of the confirmation over the whole service day (:func:`capacity_traffic`),
#: each a lower sample than the last (the next lower that passed its window, then halved). Chosen.
MAX_CONFIRMS = 3
#: At most this many sumo runs per sizing. Chosen: the first, a halving or two and one
#: bisection step between the last jam and the first pass.
MAX_CHECKS = 4
#: A failed check thins the sample to this share of the cars before a pass was seen, then bisects
#: (geometric mean of the highest pass and the lowest jam). Chosen.
CHECK_THIN = 0.5
#: A check jams when any of these is exceeded (all chosen, see :func:`judge_check`):
#: teleports per car (SUMO teleports a car only after it stood 300 s: a few odd ones on a big city
#: are lane-change deadlocks, a share is a jam),
JAM_TELEPORT_SHARE = 0.005
#: cars not arrived (never inserted, or inserted before the last repeat and still on the road at the end),
JAM_UNFINISHED_SHARE = 0.01
#: the cars' total delay (time loss + insertion delay) over their total free-flow time (delay 1 =
#: trips take twice their free-flow time on the whole, a congested city's peak; a "heavy" that is
#: still stable stays below it),
JAM_DELAY_RATIO = 1.0
#: and the mean delay of the cars of the last repeated hour over the first's (a queue that grows
#: hour over hour), when it also grew by more than :data:`JAM_GROWTH_MIN_S`.
JAM_GROWTH_RATIO = 1.5
JAM_GROWTH_MIN_S = 30.0
#: The day's gridlock watch (:mod:`ebussim.simulation.jam`) warns when 25 vehicles have stood still
#: for over 180 s at one of its looks every 60 s; the check looks the same way (SUMO's waiting time
#: in an FCD output every :data:`CHECK_LOOK_S`) and counts the most at one look (``stuck_max``).
#: The same values as the watch's ``EVERY_S`` and ``STUCK_S`` (a test keeps them equal; this
#: module cannot import the simulation's).
CHECK_LOOK_S = 60.0
CHECK_STUCK_S = 180.0
#: A check with this many vehicles standing still for over :data:`CHECK_STUCK_S` at one look, or this
#: many teleports in all, is a jam: the watch warns at 25 of either (``min_stuck``, ``min_teleports``).
#: Chosen: 10, 40 % of the watch's, a margin for what the check does not run as the day does (the
#: ``sumo`` binary without the ``schedule`` driver's pacing). Measured on Terre Haute's shapes
#: network, heavy at 1,664 cars/h: the check over the day counted 20 teleports (0.07 % of the cars,
#: under :data:`JAM_TELEPORT_SHARE`) and the day warned at 19:44 with 25.
JAM_STUCK_VEHICLES = 10
JAM_TELEPORTS = 10
#: The statistic that meets the target: the maximum of edge v/c over the edges cars use, because a
#: jam starts at the network's bottleneck and spills back (a percentile would let 5 % of edges jam).
VC_STATISTIC = "max"
#: Base saturation flow [passenger cars per hour of green per lane]: the Highway Capacity Manual's
#: (HCM 2010, TRB, chapter 18, signalised intersections) base saturation flow rate.
SATURATION_FLOW_VPH_PER_LANE = 1900.0
#: Share of the saturation flow a yielding (minor or right-before-left) link gets. Chosen: a minor
#: stream waits for gaps in the major one; half the saturation flow at moderate conflicting flow.
MINOR_LINK_SHARE = 0.5
#: Share for a stop or all-way-stop link. Chosen: each car stops fully, about a third of the
#: saturation flow.
STOP_LINK_SHARE = 0.35
#: A permissive green (``g``: the movement may go but yields) counts this much of a protected ``G``. Chosen.
PERMISSIVE_GREEN_SHARE = 0.5
#: The iteration stops when the statistic is within this relative error of the target, or after
#: :data:`MAX_ITERATIONS` routings. Chosen.
VC_TOLERANCE = 0.10
MAX_ITERATIONS = 4
#: First guess of the demand [veh/h per lane-km] before the first routing (the old fixed "light"). Chosen.
FIRST_GUESS_VPH_PER_LANE_KM = 2.0
#: The routed sample of traffic the demand is sized on and the day repeats [s]. Chosen: an hour
#: holds thousands of trips on a city, enough for a stable maximum, and routes in seconds.
SAMPLE_S = 3600.0


def traffic_level(traffic):
    """A ``--traffic`` value as a level of :data:`LEVELS` or a number of vehicles per hour
    (numbers given as text too); ParameterError for anything else."""
    if isinstance(traffic, str) and traffic not in LEVELS:
        try:
            return float(traffic)
        except ValueError:
            raise ParameterError(f"traffic = {traffic!r}: give none, light, heavy or a number of vehicles per hour") from None
    return traffic if isinstance(traffic, str) else float(traffic)


def day_traffic(net_file, out_file, traffic, *, first_departure_s: float, last_arrival_s: float, seed: int = 0,
                bus_routes=(), additional_files=(), run_end_s: float | None = None):
    """Background traffic for a service day, from 10 minutes before the first departure to the
    last arrival: a level of :data:`LEVELS` (a target v/c, :func:`capacity_traffic`, thinned
    where :func:`jam_check` finds that the network cannot carry it) or
    vehicles per hour (:func:`background_traffic`, its v/c measured and warned about over 1).
    ``bus_routes`` / ``additional_files``: the scenario's bus route files and the files their
    stops are in, run in the jam check with the cars (without them the check runs cars alone).
    ``run_end_s``: the day is simulated only up to then (``DayConfig.end_s``), so the jam check's
    confirmation runs up to then, not to ``last_arrival_s``. Returns the summary (vehicles, period, v/c statistic, bottleneck edge...), or None for no traffic."""
    level = traffic_level(traffic)
    begin_s, end_s = max(float(first_departure_s) - 600.0, 0.0), float(last_arrival_s)
    if isinstance(level, str):
        if LEVELS[level] == 0:
            return None
        return _cached_level(net_file, out_file, level, begin_s=begin_s, end_s=end_s, seed=seed, bus_routes=bus_routes,
                             additional_files=additional_files, confirm_end_s=run_end_s)
    if level == 0:
        return None
    s = background_traffic(net_file, out_file, vehicles_per_hour=level, begin_s=begin_s, end_s=end_s, seed=seed)
    vc = route_load(net_file, out_file, hours=(end_s - begin_s) / 3600.0)
    s.update(vc)
    if vc["vc_max"] > 1.0:
        warnings.warn(f"traffic {level:g} veh/h loads edge {vc['bottleneck_edge']!r} to {vc['vc_max']:.2f} of its capacity "
                      f"(v/c > 1: expect queues and teleports); `--traffic heavy` sizes the demand to v/c {LEVELS['heavy']:g}")
    return s


def _sha256(path) -> str:
    import hashlib

    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _cached_level(net_file, out_file, level: str, *, begin_s: float, end_s: float, seed: int, bus_routes=(),
                  additional_files=(), confirm_end_s: float | None = None) -> dict:
    """:func:`capacity_traffic` with the jam check for a level, kept in the build cache
    (``cache_root()/traffic/<key>``, :mod:`ebussim.schedule.cache`): the key is the level, window,
    seed, the sizing's and the check's constants, this module's source (a changed check is not a
    reuse) and the contents of the net, bus route and additional files, so the same inputs reuse the routes (``"traffic_cache": "reused"``)."""
    import json
    import hashlib
    import os
    import shutil

    from ebussim.schedule.cache import cache_root

    inputs = {"format": 1, "code": _sha256(__file__), "level": level, "target_vc": LEVELS[level], "begin_s": begin_s, "end_s": end_s, "seed": int(seed),
              "confirm_end_s": None if confirm_end_s is None else float(confirm_end_s),
              "net": _sha256(net_file), "buses": [_sha256(r) for r in bus_routes],
              "additional": [_sha256(a) for a in additional_files],
              "constants": [SATURATION_FLOW_VPH_PER_LANE, MINOR_LINK_SHARE, STOP_LINK_SHARE, PERMISSIVE_GREEN_SHARE,
                            VC_TOLERANCE, MAX_ITERATIONS, FIRST_GUESS_VPH_PER_LANE_KM, SAMPLE_S, CHECK_REPEATS,
                            CHECK_DRAIN_S, CHECK_TIME_TO_TELEPORT_S, CHECK_MAX_DEPART_DELAY_S, JAM_BUS_DELAY_S,
                            JAM_BUS_STOPS_SHARE, CHECK_BUS_LEAD_S, MAX_CHECKS, CHECK_THIN, JAM_TELEPORT_SHARE,
                            JAM_UNFINISHED_SHARE, JAM_DELAY_RATIO, JAM_GROWTH_RATIO, JAM_GROWTH_MIN_S, CHECK_LOOK_S,
                            CHECK_STUCK_S, JAM_STUCK_VEHICLES, JAM_TELEPORTS, MAX_CONFIRMS]}
    key = hashlib.sha256(json.dumps(inputs, sort_keys=True).encode()).hexdigest()[:24]
    entry = cache_root() / "traffic" / key
    out_file = Path(out_file)
    out_file.parent.mkdir(parents=True, exist_ok=True)
    if (entry / "summary.json").is_file() and (entry / "traffic.rou.xml").is_file():
        with Progress("traffic", note=f"{level}: reused from the build cache ({entry})"):
            shutil.copyfile(entry / "traffic.rou.xml", out_file)
            s = json.loads((entry / "summary.json").read_text())
        s["traffic_cache"] = "reused"
        return s
    s = capacity_traffic(net_file, out_file, target_vc=LEVELS[level], begin_s=begin_s, end_s=end_s, seed=seed, check=True,
                         bus_routes=bus_routes, additional_files=additional_files, confirm_end_s=confirm_end_s)
    tmp = entry.with_name(f"{key}.tmp{os.getpid()}")
    try:
        tmp.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(out_file, tmp / "traffic.rou.xml")
        (tmp / "summary.json").write_text(json.dumps(s, default=float, indent=1))
        tmp.rename(entry)  # whole or not at all; a concurrent twin's entry wins
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
    s["traffic_cache"] = "made"
    return s


def lane_km(net_file) -> float:
    """Total lane length of the network's normal (non-internal) edges [km]."""
    import sumolib

    net = sumolib.net.readNet(str(net_file))
    return sum(lane.getLength() for e in net.getEdges() for lane in e.getLanes()) / 1000.0


def _link_share(conn, phases) -> float:
    """Share of the time one link (a sumolib Connection) may go, see the module docstring."""
    tls = conn.getTLSID()
    if tls and tls in phases:
        cycle, ph = phases[tls]
        i = conn.getTLLinkIndex()
        if cycle <= 0 or i < 0:
            return 1.0
        green = sum(d * (1.0 if s[i] == "G" else PERMISSIVE_GREEN_SHARE if s[i] == "g" else 0.0)
                    for d, s in ph if i < len(s))
        return green / cycle
    state = conn.getState()
    if state in ("m", "="):
        return MINOR_LINK_SHARE
    if state in ("s", "w"):
        return STOP_LINK_SHARE
    return 1.0


def movement_shares(net, *, vclass: str = "passenger") -> dict:
    """Per edge open to ``vclass``: its number of such lanes and, per next edge, the share of the
    time that movement may go (the mean over the links making it; see the module docstring).
    ``net``: a sumolib net read with ``withPrograms=True``, or a net file."""
    import sumolib

    if not hasattr(net, "getEdges"):
        net = sumolib.net.readNet(str(net), withPrograms=True)
    phases = {}
    for t in net.getTrafficLights():
        progs = t.getPrograms()
        if not progs:
            continue
        p = progs[sorted(progs)[0]]  # the first programme by id ("0" as netconvert writes it)
        ph = [(float(x.duration), x.state) for x in p.getPhases()]
        phases[t.getID()] = (sum(d for d, _ in ph), ph)
    out = {}
    for e in net.getEdges():
        if e.getFunction() == "internal":
            continue
        lanes = [lane for lane in e.getLanes() if lane.allows(vclass)]
        if not lanes:
            continue
        shares = {}
        for lane in lanes:
            for c in lane.getOutgoing():
                if c.allows(vclass):
                    shares.setdefault(c.getTo().getID(), []).append(_link_share(c, phases))
        out[e.getID()] = (len(lanes), {t: float(np.mean(v)) for t, v in shares.items()})
    return out


def edge_capacities(net, turns: dict | None = None, *, vclass: str = "passenger",
                    saturation_flow_vph: float = SATURATION_FLOW_VPH_PER_LANE) -> dict:
    """Hourly capacity of every edge open to ``vclass`` [veh/h]: lanes x saturation flow x the
    edge's share of green.

    The share combines the movements the way the HCM combines the movements of a shared lane
    (c_SH = sum(v) / sum(v / c_m)): a car waiting for its turn holds up the ones behind it, so
    the edge serves at the harmonic mean of its movements' shares weighted by their flows
    ``turns[(edge, next_edge)]`` (routes that end on the edge count with share 1). Without
    flows the movements weigh the same. ``net``: a sumolib net (``withPrograms=True``), a net
    file, or :func:`movement_shares`' result.
    """
    ms = net if isinstance(net, dict) else movement_shares(net, vclass=vclass)
    turns = turns or {}
    cap = {}
    for e, (n_lanes, shares) in ms.items():
        if e in turns.get("_by_edge", {}):
            flows = turns["_by_edge"][e]
            num = sum(flows.values())
            den = sum(v / max(shares.get(t, 1.0), 1e-3) if t is not None else v for t, v in flows.items())
            share = num / den if den > 0 else 1.0
        elif shares:
            share = len(shares) / sum(1.0 / max(v, 1e-3) for v in shares.values())
        else:
            share = 1.0  # a dead end
        cap[e] = n_lanes * saturation_flow_vph * share
    return cap


def edge_flows(route_file, *, hours: float) -> Counter:
    """Each edge's hourly flow [veh/h] from a routes file (every vehicle's route edges, counted
    once per use, over ``hours``)."""
    return route_flows(route_file, hours=hours)[0]


def route_flows(route_file, *, hours: float) -> tuple[Counter, dict]:
    """Hourly flows [veh/h] from a routes file over ``hours``: per edge, and per edge and next
    edge (``{"_by_edge": {edge: {next_edge or None: flow}}}``, None where routes end)."""
    from lxml import etree

    if not hours > 0:
        raise ParameterError(f"hours = {hours!r}: give the routes' time window in hours (> 0)")
    uses = Counter()
    by_edge: dict = {}
    for _, el in etree.iterparse(str(route_file), tag="vehicle"):
        r = el.find("route")
        if r is None:
            r = el.find("routeDistribution/route")
        if r is not None and r.get("edges"):
            edges = r.get("edges").split()
            uses.update(edges)
            for a, b in zip(edges, edges[1:] + [None]):
                d = by_edge.setdefault(a, {})
                d[b] = d.get(b, 0.0) + 1.0 / hours
        el.clear()
    return Counter({e: n / hours for e, n in uses.items()}), {"_by_edge": by_edge}


def volume_to_capacity(flows: dict, capacities: dict) -> dict:
    """The v/c of the edges with flow: max, 95th percentile and median, and the bottleneck edge.
    Flow on an edge without capacity for the class (not open to it) is ignored."""
    vc = {e: f / capacities[e] for e, f in flows.items() if e in capacities and f > 0}
    if not vc:
        return {"vc_max": 0.0, "vc_p95": 0.0, "vc_median": 0.0, "bottleneck_edge": None, "loaded_edges": 0}
    v = np.fromiter(vc.values(), float)
    worst = max(vc, key=vc.get)
    return {"vc_max": float(v.max()), "vc_p95": float(np.percentile(v, 95)), "vc_median": float(np.median(v)),
            "bottleneck_edge": worst, "bottleneck_flow_vph": float(flows[worst]),
            "bottleneck_capacity_vph": float(capacities[worst]), "loaded_edges": len(vc)}


def route_load(net_file, route_file, *, hours: float, shares: dict | None = None) -> dict:
    """:func:`volume_to_capacity` of a routes file on its network."""
    flows, turns = route_flows(route_file, hours=hours)
    return volume_to_capacity(flows, edge_capacities(net_file if shares is None else shares, turns))


def background_traffic(
    net_file,
    out_file,
    *,
    vehicles_per_hour: float,
    begin_s: float,
    end_s: float,
    seed: int = 0,
    max_vehicles_per_lane_km_h: float = 120.0,
    vclass: str = "passenger",
    extra_args=(),
    net_lane_km: float | None = None,
) -> dict:
    """Write seeded random car routes (``.rou.xml``) for ``[begin_s, end_s)``.

    Returns a summary (vehicles, period, lane km, intensity per lane km). Raises
    ParameterError when the intensity would exceed ``max_vehicles_per_lane_km_h`` (the
    gridlock guard; raise it knowingly) and SumoError when randomTrips fails.
    """
    from ebussim.sumo import run_tool

    if not (vehicles_per_hour >= 0):
        raise ParameterError(f"vehicles_per_hour = {vehicles_per_hour!r}: give a number >= 0")
    if not (end_s > begin_s):
        raise ParameterError(f"background traffic: end_s {end_s} must be after begin_s {begin_s}")
    out_file = Path(out_file)
    out_file.parent.mkdir(parents=True, exist_ok=True)
    km = lane_km(net_file) if net_lane_km is None else float(net_lane_km)  # given: a caller that read the net already
    density = vehicles_per_hour / km if km > 0 else float("inf")
    if density > max_vehicles_per_lane_km_h:
        raise ParameterError(
            f"background traffic of {vehicles_per_hour:g} veh/h on {km:.1f} lane-km is {density:.1f} veh/h per lane-km, above "
            f"the gridlock guard of {max_vehicles_per_lane_km_h:g}; lower the intensity or raise max_vehicles_per_lane_km_h"
        )
    if vehicles_per_hour == 0:
        out_file.write_text('<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"/>\n')
        return {"vehicles": 0, "period_s": None, "lane_km": km, "vehicles_per_lane_km_h": 0.0}
    period = 3600.0 / vehicles_per_hour
    trips = out_file.with_suffix(".trips.xml")
    args = [
        "-n", str(net_file), "-o", str(trips), "-r", str(out_file),
        "-b", f"{begin_s:g}", "-e", f"{end_s:g}", "-p", f"{period:.6g}", "--seed", str(int(seed)),
        "--validate", "--remove-loops", "--fringe-factor", "5", "--min-distance", "300",
        "--vehicle-class", vclass, "--prefix", "car", *extra_args,
    ]
    hours = (end_s - begin_s) / 3600.0
    with Progress("traffic", note=f"randomTrips + duarouter, {vehicles_per_hour:,.0f} veh/h over {hours:.1f} h"):
        run_tool("randomTrips.py", args, timeout_s=None, what=str(net_file))  # it calls duarouter by name
    n = len(re.findall(r"<vehicle ", out_file.read_text()))
    return {"vehicles": n, "period_s": period, "lane_km": km, "vehicles_per_lane_km_h": density}


def teleports_from_log(text: str) -> int:
    """Teleports a SUMO run reported (its 'Teleports: N' statistic or the per-teleport warnings)."""
    m = re.search(r"Teleports:\s*(\d+)", text)
    if m:
        return int(m.group(1))
    return len(re.findall(r"Teleporting vehicle", text))


def capacity_traffic(net_file, out_file, *, target_vc: float, begin_s: float, end_s: float, seed: int = 0,
                     tolerance: float = VC_TOLERANCE, max_iterations: int = MAX_ITERATIONS,
                     sample_s: float = SAMPLE_S, max_vehicles_per_lane_km_h: float = math.inf, check: bool = False,
                     max_checks: int = MAX_CHECKS, bus_routes=(), additional_files=(), confirm: bool = True,
                     confirm_end_s: float | None = None, **kw) -> dict:
    """Random car routes for ``[begin_s, end_s)`` whose most loaded edge has v/c ``target_vc``,
    at most ``max_vehicles_per_lane_km_h`` (thinned to it; ``capped`` in the summary says so).

    One sample of ``sample_s`` (the whole window if shorter) is routed at a demand starting from
    :data:`FIRST_GUESS_VPH_PER_LANE_KM`. Too much: the routed cars are thinned (each car keeps a
    seeded uniform draw and stays when it is below a fraction, so a smaller fraction keeps a
    subset of a larger one) and the fraction scaled by target / statistic until within
    ``tolerance`` (thinning needs no routing; the subsets are nested, so the statistic only
    grows with the fraction). Too little: routed again at the demand scaled by
    1.2 x target / statistic (the 20 % so that the next step thins; chosen), at most
    ``max_iterations`` routings. The day repeats the kept sample (new ids, departures shifted
    by ``sample_s``), so every sample-long stretch loads the network as measured: routing
    Terre Haute's whole day once (71,000 trips) took over 9 minutes, a sampled hour about 2.
    ``check``: then run the kept sample through :func:`jam_check` and thin it while it jams (at
    most ``max_checks`` runs, see the module docstring); ``limited_by`` says which decided. With
    ``bus_routes`` (the scenario's bus route files, and the ``additional_files`` with their stops)
    the check runs the buses too and judges their delays against a run of the buses alone.
    ``confirm``: the highest passing sample is then checked over the whole window (up to
    ``confirm_end_s`` when given: the end of the simulated day), see the module docstring.
    Returns :func:`background_traffic`'s summary for the day with the v/c statistics, the
    target, the routings and each step's (veh/h, v/c), and with ``check`` each check's numbers
    (``checks``, and ``jam_checks`` as one line of text). ``kw`` goes to
    :func:`background_traffic` (``vclass``, ``extra_args``); its density guard is off unless
    given, the v/c sizing replaces it.
    """
    if not (0.0 < target_vc <= 1.5):
        raise ParameterError(f"target_vc = {target_vc!r}: give a volume-to-capacity ratio in (0, 1.5]")
    if int(max_iterations) < 1:
        raise ParameterError(f"max_iterations = {max_iterations!r}: give 1 or more")
    if not (sample_s >= 60.0):
        raise ParameterError(f"sample_s = {sample_s!r}: give at least 60 s of routed traffic to measure")
    import sumolib
    from lxml import etree

    net = sumolib.net.readNet(str(net_file), withPrograms=True)
    shares = movement_shares(net, vclass=kw.get("vclass", "passenger"))
    if not shares:
        raise ParameterError(f"{net_file}: no edge open to {kw.get('vclass', 'passenger')!r} cars; background traffic needs "
                             "roads cars may use (build with `--osm` for a road network, or give --traffic none)")
    km = sum(lane.getLength() for e in net.getEdges() for lane in e.getLanes()) / 1000.0
    out_file = Path(out_file)
    window_s = min(float(sample_s), end_s - begin_s)
    hours = window_s / 3600.0
    sample = out_file.with_name(out_file.name.replace(".rou.xml", "") + ".sample.rou.xml")
    vph = min(FIRST_GUESS_VPH_PER_LANE_KM, max_vehicles_per_lane_km_h) * km
    rounds = []
    routings = 0

    def load(cars):
        uses, turns = Counter(), {}
        for _, edges in cars:
            uses.update(edges)
            for a, b in zip(edges, edges[1:] + [None]):
                d = turns.setdefault(a, {})
                d[b] = d.get(b, 0.0) + 1.0 / hours
        flows = Counter({e: n / hours for e, n in uses.items()})
        return volume_to_capacity(flows, edge_capacities(shares, {"_by_edge": turns}))

    def subset(f):
        # the cars whose draw is below f: nested, so a smaller share keeps a subset of a larger one
        return [c for c, u in zip(cars, draw) if u < f]

    while True:
        s = background_traffic(net_file, sample, vehicles_per_hour=vph, begin_s=begin_s, end_s=begin_s + window_s,
                               seed=seed, net_lane_km=km, max_vehicles_per_lane_km_h=math.inf, **kw)
        routings += 1
        root = etree.parse(str(sample)).getroot()
        cars = [(v, v.find("route").get("edges").split()) for v in root.iter("vehicle") if v.find("route") is not None]
        draw = np.random.default_rng(seed).random(len(cars))
        keep = cars
        vc = load(keep)
        stat = vc[f"vc_{VC_STATISTIC}"]
        rounds.append((round(len(keep) / hours, 1), round(stat, 3)))
        if stat <= 0:
            raise ParameterError(f"{net_file}: the random trips at {vph:.0f} veh/h load no edge; is the network connected for cars?")
        fraction = 1.0
        for _ in range(12):  # thinning: cheap, bounded (chosen)
            if stat <= target_vc * (1.0 + tolerance):
                break
            fraction *= target_vc / stat
            keep = subset(fraction)
            vc = load(keep)
            stat = vc[f"vc_{VC_STATISTIC}"]
            rounds.append((round(len(keep) / hours, 1), round(stat, 3)))
        cap_vph = max_vehicles_per_lane_km_h * km
        if stat >= target_vc * (1.0 - tolerance) or routings >= int(max_iterations) or vph >= cap_vph * (1 - 1e-9):
            break
        vph = min((len(keep) / hours) * 1.2 * target_vc / max(stat, 1e-9), cap_vph)
    capped = len(keep) / hours > max_vehicles_per_lane_km_h * km
    if capped:
        fraction *= max_vehicles_per_lane_km_h * km / (len(keep) / hours)
        keep = subset(fraction)
        vc = load(keep)
        stat = vc[f"vc_{VC_STATISTIC}"]
        rounds.append((round(len(keep) / hours, 1), round(stat, 3)))
    others = [c for c in root if c.tag != "vehicle" and isinstance(c.tag, str)]
    sized_vph, sized_stat = len(keep) / hours, stat
    checks = []
    limited_by = "density cap" if capped else "v/c target"
    if check:
        if int(max_checks) < 1:
            raise ParameterError(f"max_checks = {max_checks!r}: give 1 or more")
        passed, jammed = None, None  # (fraction, keep, vc) of the highest passing and the lowest jamming check
        passes = []  # every passing (fraction, keep, vc), for the confirmation over the service day
        f_try = fraction
        work = out_file.with_name(out_file.name + ".check")
        opts = dict(begin_s=begin_s, window_s=window_s, seed=seed, bus_routes=tuple(bus_routes),
                    additional_files=tuple(additional_files))
        # the simulated day: the whole window, or up to the run's end
        day_end_s = end_s if confirm_end_s is None else min(end_s, float(confirm_end_s))
        if bus_routes:  # the cars where the buses are busiest (module docstring)
            w = bus_window(bus_routes, earliest_s=begin_s, latest_s=day_end_s, length_s=CHECK_REPEATS * window_s)
            opts.update(start_s=w["start_s"], load_s=w["load_s"])
        base = jam_check(net_file, [], others, work, label="jam check, the buses alone", **opts) if bus_routes else None

        def run_check(sample, sample_vc, label, bus_base, check_opts, **extra):
            """Check the cars ``sample`` (their v/c ``sample_vc``) and record it in ``checks``."""
            c = jam_check(net_file, [v for v, _ in sample], others, work, label=label, bus_base=bus_base, **check_opts)
            c.pop("_stop_delays", None), c.pop("_legs", None)  # each stop's delay: the base's are the reference, a check's only its numbers
            c.update({"cars_per_h": round(len(sample) / hours, 1), "vc_max": round(sample_vc["vc_max"], 3), **extra})
            checks.append(c)
            return c

        while True:
            c = run_check(keep, vc, f"jam check {len(checks) + 1}", base, opts)
            if c["jam"]:
                jammed = (f_try, keep, vc)
            else:
                passed = (f_try, keep, vc)
                passes.append(passed)
            if passed is not None and (jammed is None or len(checks) >= int(max_checks)):
                break
            if len(checks) >= int(max_checks):
                break
            f_try = jammed[0] * CHECK_THIN if passed is None else math.sqrt(passed[0] * jammed[0])
            keep = subset(f_try)
            if not keep:
                break
            vc = load(keep)
        day_repeats = math.ceil((day_end_s - begin_s) / window_s - 1e-9)
        if passed is not None and confirm and day_repeats > CHECK_REPEATS:
            # The confirmation (module docstring): the kept sample over the whole service day, as the day runs it.
            day_opts = dict(opts, start_s=begin_s, load_s=None, repeats=day_repeats)
            day_base = (jam_check(net_file, [], others, work, label="jam check over the day, the buses alone", **day_opts)
                        if bus_routes else None)
            lower = sorted((p for p in passes if p[0] < passed[0]), key=lambda p: -p[0])
            tried = passed
            for k in range(MAX_CONFIRMS):
                c = run_check(tried[1], tried[2], f"jam check over the day {k + 1}", day_base, day_opts, over_the_day=True)
                if not c["jam"]:
                    passed = tried
                    break
                jammed, passed = tried, None
                if lower:  # the next lower sample that passed its window
                    tried = lower.pop(0)
                else:
                    f_next = tried[0] * CHECK_THIN
                    nxt = subset(f_next)
                    if not nxt:
                        break
                    tried = (f_next, nxt, load(nxt))
            if passed is None:
                f_try, keep, vc = tried
        best = passed if passed is not None else (f_try, keep, vc)
        fraction, keep, vc = best
        stat = vc[f"vc_{VC_STATISTIC}"]
        if jammed is not None:
            limited_by = "jam check"
        if passed is None:
            warnings.warn(f"background traffic: every one of {len(checks)} jam checks jammed, down to "
                          f"{len(keep) / hours:,.0f} cars/h (v/c max {stat:.2f}): {_checks_text(checks)}; the day keeps "
                          "the last; give fewer cars (--traffic NUMBER) or --traffic none")
    n = _repeat_routes([c for c, _ in keep], others, out_file, begin_s=begin_s, end_s=end_s, every_s=window_s)
    for f in (sample, sample.with_suffix(".trips.xml")):
        f.unlink(missing_ok=True)
    kept_vph = len(keep) / hours
    s.update(vc)
    s.update({"limited_by": limited_by, "sized_vehicles_per_hour": sized_vph, "sized_vc": sized_stat})
    if check:
        s.update({"checks": checks, "jam_checks": _checks_text(checks), "checks_run": len(checks)})
    s.update({"vehicles": n, "period_s": 3600.0 / kept_vph if kept_vph > 0 else None, "vehicles_per_hour": kept_vph,
              "vehicles_per_lane_km_h": kept_vph / km if km > 0 else float("inf"), "target_vc": target_vc,
              "vc_statistic": VC_STATISTIC, "routings": routings, "sample_s": window_s, "rounds": rounds,
              "capped": capped})
    if abs(sized_stat / target_vc - 1.0) > tolerance and not capped:
        warnings.warn(f"background traffic: after {routings} routings the {VC_STATISTIC} v/c is {sized_stat:.2f}, not within "
                      f"{tolerance:.0%} of the target {target_vc:g} (cars/h and v/c per step: {rounds})")
    return s


def _repeat_routes(vehicles, others, out_file, *, begin_s: float, end_s: float, every_s: float,
                   shift_s: float = 0.0) -> int:
    """Write ``vehicles`` (lxml elements, sorted by departure, from ``begin_s``) again every
    ``every_s`` up to ``end_s`` (ids suffixed ``.k`` for the k-th repeat), after ``others``
    (vTypes, routes), every departure moved by ``shift_s`` (the jam check's window); returns the
    vehicles written."""
    from lxml import etree

    out = etree.Element("routes")
    for o in others:
        out.append(o)
    n = 0
    k = 0
    while begin_s + shift_s + k * every_s < end_s:
        for v in vehicles:
            t = float(v.get("depart")) + shift_s + k * every_s
            if t >= end_s:
                break
            c = etree.fromstring(etree.tostring(v))
            c.set("depart", f"{t:.2f}")
            if k:
                c.set("id", f"{v.get('id')}.{k}")
            out.append(c)
            n += 1
        k += 1
    etree.ElementTree(out).write(str(out_file), pretty_print=True, xml_declaration=True, encoding="UTF-8")
    return n


def _checks_text(checks) -> str:
    return "; ".join(f"{c['cars_per_h']:,.0f} cars/h (v/c {c['vc_max']:.2f}): {'JAM' if c['jam'] else 'ok'}, "
                     f"{c['teleports']} teleports, {c['unfinished']} of {c['cars']} not arrived, delay ratio "
                     f"{c['delay_ratio']:.2f}, mean delay {c['delay_first_s']:.0f} -> {c['delay_last_s']:.0f} s, "
                     f"{c.get('stuck_max', 0)} stuck at once"
                     + (f", buses {c['bus_stops']} stops, stop delay over alone P95 {c['bus_delay_p95_s']:.0f} s, max "
                        f"{c['bus_delay_increase_max_s']:.0f} s (alone {c['bus_base']['bus_stops']} stops)"
                        if c.get("bus_base") else "")
                     + (f" [{', '.join(c['reasons'])}]" if c["reasons"] else "") for c in checks)


def judge_check(c: dict) -> list[str]:
    """The reasons a check's numbers (:func:`jam_check`) count as a jam, empty when none: see
    :data:`JAM_TELEPORT_SHARE`, :data:`JAM_UNFINISHED_SHARE`, :data:`JAM_DELAY_RATIO`,
    :data:`JAM_GROWTH_RATIO` / :data:`JAM_GROWTH_MIN_S`."""
    n = max(int(c["cars"]), 1)
    why = []
    if c["teleports"] > JAM_TELEPORT_SHARE * n:
        why.append(f"teleports {c['teleports']} > {JAM_TELEPORT_SHARE:.1%} of {n}")
    elif c["teleports"] >= JAM_TELEPORTS:
        why.append(f"teleports {c['teleports']} >= {JAM_TELEPORTS}")
    if c["unfinished"] > JAM_UNFINISHED_SHARE * n:
        why.append(f"not arrived {c['unfinished']} > {JAM_UNFINISHED_SHARE:.0%} of {n}")
    if c["delay_ratio"] > JAM_DELAY_RATIO:
        why.append(f"delay ratio {c['delay_ratio']:.2f} > {JAM_DELAY_RATIO:g}")
    first, last = c["delay_first_s"], c["delay_last_s"]
    if last > JAM_GROWTH_RATIO * first and last - first > JAM_GROWTH_MIN_S:
        why.append(f"delay grows {first:.0f} -> {last:.0f} s")
    if c.get("stuck_max", 0) >= JAM_STUCK_VEHICLES:
        why.append(f"{c['stuck_max']} vehicles stood still over {CHECK_STUCK_S:g} s at once (edge {c.get('stuck_edge')})")
    base = c.get("bus_base")
    if base:
        late = c["bus_delay_p95_s"]
        if late > JAM_BUS_DELAY_S:
            why.append(f"bus stops {late:.0f} s later than without cars (95th percentile)")
        if c["bus_stops"] < (1.0 - JAM_BUS_STOPS_SHARE) * base["bus_stops"]:
            why.append(f"buses made {c['bus_stops']} of their {base['bus_stops']} stops")
    return why


def _over_alone(with_cars: dict, alone: dict) -> np.ndarray:
    """Per key in both (a bus stop, or a leg to it): the time with cars less the time in the buses' own run [s]."""
    return np.array([d - alone[k] for k, d in with_cars.items() if k in alone], dtype=float)


def _quantile_s(x: np.ndarray, q: float) -> float:
    """The ``q``-th percentile of ``x`` (100: the maximum) to 0.1 s; 0 when empty."""
    return round(float(np.percentile(x, q)), 1) if x.size else 0.0


def bus_window(bus_routes, *, earliest_s: float, latest_s: float, length_s: float, step_s: float = 60.0) -> dict:
    """Where the jam check puts its cars: the ``length_s`` window in ``[earliest_s, latest_s]``
    (its start on a ``step_s`` grid, the earliest of equals) with the most bus-trip time on the
    road, a trip running from its first to its last stop's ``until`` (stops grouped by
    ``tripId``, vehicle by vehicle, in the bus route files). Returns ``start_s`` and
    ``load_s``: the earliest departure of a bus still on the road at ``start_s`` (the check loads
    the buses from there, so each is where its timetable has it when the cars come), and
    ``trip_s`` (the trip time inside the window). Without timed stops: ``earliest_s`` and no
    ``load_s`` (None)."""
    from lxml import etree

    spans, buses = [], []  # (first, last until) per trip; (departure, last until) per bus vehicle
    for f in bus_routes:
        for _, v in etree.iterparse(str(f), tag="vehicle"):
            try:
                depart = float(v.get("depart"))
            except (TypeError, ValueError):  # "triggered", "now", ...: no time to place it
                v.clear()
                continue
            trips: dict = {}
            for st in v.iter("stop"):
                try:
                    until = float(st.get("until"))
                except (TypeError, ValueError):
                    continue
                lo, hi = trips.get(st.get("tripId"), (until, until))
                trips[st.get("tripId")] = (min(lo, until), max(hi, until))
            if trips:
                spans += trips.values()
                buses.append((depart, max(hi for _, hi in trips.values())))
            v.clear()
    if not spans:
        return {"start_s": float(earliest_s), "load_s": None, "trip_s": 0.0}
    lo_s, hi_s = np.array(spans, dtype=float).T
    starts = np.arange(float(earliest_s), max(float(latest_s) - length_s, float(earliest_s)) + 1e-9, step_s)
    inside = np.clip(np.minimum(hi_s[None, :], starts[:, None] + length_s) - np.maximum(lo_s[None, :], starts[:, None]),
                     0.0, None).sum(axis=1)
    k = int(np.argmax(inside))
    start = float(starts[k])
    on_road = [d for d, last in buses if last >= start]
    return {"start_s": start, "load_s": min(min(on_road, default=start), start), "trip_s": float(inside[k])}


def jam_check(net_file, vehicles, others, work_dir, *, begin_s: float, window_s: float, seed: int = 0,
              repeats: int | None = None, drain_s: float = CHECK_DRAIN_S, label: str = "jam check",
              bus_routes=(), additional_files=(), bus_base: dict | None = None, start_s: float | None = None,
              load_s: float | None = None) -> dict:
    """Run the sample ``vehicles`` (lxml elements, departures in ``[begin_s, begin_s + window_s)``)
    ``repeats`` times in a row through the ``sumo`` binary from ``start_s`` (None: ``begin_s``;
    :func:`bus_window` gives the busiest bus window), ``drain_s`` more after the last departure,
    and measure: ``cars`` loaded, ``teleports``, ``unfinished`` (not arrived),
    ``delay_ratio`` (sum of time loss + insertion delay over sum of free-flow time, arrived cars),
    ``delay_first_s`` / ``delay_last_s`` (mean delay of the first and last repeat's cars, unarrived
    cars counted with their delay until the end), ``stuck_max`` (the most vehicles, buses too,
    standing still for over :data:`CHECK_STUCK_S` at one look every :data:`CHECK_LOOK_S`, as the
    day's gridlock watch counts them; ``stuck_at_s`` and ``stuck_edge`` where), ``jam`` and its
    ``reasons`` (:func:`judge_check`), ``cpu_s`` (the sumo process's CPU time). With
    ``bus_routes`` (and the ``additional_files`` their stops need) the buses run too, loaded from
    ``load_s`` (None: :data:`CHECK_BUS_LEAD_S` before ``start_s``): ``bus_stops`` ended from
    ``start_s`` on, ``bus_delay_max_s`` (their largest delay behind ``until``) and, against
    ``bus_base`` (the same run without cars), ``bus_delay_p95_s`` / ``bus_delay_increase_max_s``:
    the 95th percentile and the maximum over those stops of each stop's delay less its delay
    without cars. ``work_dir`` is made and removed."""
    import os
    import shutil

    from lxml import etree

    from ebussim.sumo import run_tool

    repeats = CHECK_REPEATS if repeats is None else int(repeats)
    work = Path(work_dir)
    work.mkdir(parents=True, exist_ok=True)
    routes, tripinfo, stats = work / "check.rou.xml", work / "tripinfo.xml", work / "stats.xml"
    fcd = work / "fcd.xml"
    start = float(begin_s if start_s is None else start_s)
    end_s = start + repeats * window_s
    n = _repeat_routes(vehicles, others, routes, begin_s=begin_s, end_s=end_s, every_s=window_s, shift_s=start - begin_s)
    stopinfo = work / "stops.xml"
    route_arg = ",".join([str(routes), *(str(Path(r).resolve()) for r in bus_routes)])
    if bus_routes:
        # Each bus from its departure (the case study's pull out 775 s before the first trip; a
        # busiest window later in the day has buses on the road since the morning): before
        # ``start`` the buses run alone (steps without cars cost little).
        load = max(start - CHECK_BUS_LEAD_S, 0.0) if load_s is None else max(min(float(load_s), start), 0.0)
    else:
        load = start
    args = ["-n", str(net_file), "-r", route_arg, "-b", f"{load:g}", "-e", f"{end_s + drain_s:g}",
            "--seed", str(int(seed)), "--time-to-teleport", f"{CHECK_TIME_TO_TELEPORT_S:g}",
            "--tripinfo-output", str(tripinfo), "--tripinfo-output.write-unfinished", "true",
            "--statistic-output", str(stats), "--no-step-log", "true", "--no-warnings", "true",
            "--ignore-route-errors", "true", "--duration-log.statistics", "true",
            "--max-depart-delay", f"{CHECK_MAX_DEPART_DELAY_S:g}",
            # SUMO's own waiting time (below 0.1 m/s since last moving, a planned stop not counted:
            # what the watch reads with vehicle.getWaitingTime), every CHECK_LOOK_S from the window on
            "--fcd-output", str(fcd), "--fcd-output.attributes", "id,lane,waiting",
            "--device.fcd.period", f"{CHECK_LOOK_S:g}", "--device.fcd.begin", f"{start:g}"]
    if additional_files:
        args += ["-a", ",".join(str(Path(a).resolve()) for a in additional_files)]
    if bus_routes:
        args += ["--stop-output", str(stopinfo)]
    t0 = os.times()
    with Progress("traffic", note=f"{label}: {n:,} cars over {repeats * window_s / 60:.0f} min in sumo, "
                                   f"{'with the buses' if bus_routes else 'no buses'}"):
        run_tool("sumo", args, timeout_s=None, what=str(net_file))
    t1 = os.times()
    teleports = 0
    st = etree.parse(str(stats)).getroot().find("teleports")
    if st is not None:
        teleports = int(st.get("total", 0))
    planned = {v.get("id"): float(v.get("depart")) for v in etree.parse(str(routes)).getroot().iter("vehicle")}
    stop_s = end_s + drain_s
    rows = {}  # id -> (planned departure, delay so far, free-flow time, arrived)
    for _, el in etree.iterparse(str(tripinfo), tag="tripinfo"):
        if el.get("id") not in planned:  # a bus
            el.clear()
            continue
        arrived = float(el.get("arrival", -1)) >= 0
        loss, dur = float(el.get("timeLoss", 0.0)), float(el.get("duration", 0.0))
        inserted = float(el.get("depart", -1)) >= 0
        rows[el.get("id")] = (planned.get(el.get("id"), math.nan), float(el.get("departDelay", 0.0)) + loss,
                              max(dur - loss, 0.0), arrived, inserted)
        el.clear()
    for vid, t in planned.items():  # never inserted (or dropped after --max-depart-delay): waited to the end
        if vid not in rows:
            rows[vid] = (t, stop_s - t, 0.0, False, False)
    rows = list(rows.values())
    arrived_rows = [r for r in rows if r[3]]
    # Not arrived: never inserted, or inserted in any but the last repeat and still on the road at the
    # end (an hour + the drain later). The last repeat's cars on the road at the end are not counted:
    # a long random trip (Cairns': over 15 min) is still under way without a jam (measured: 11-12 % of
    # Cairns' cars at 364 and 734 cars/h, with the mean delay flat, 270-330 s).
    last_s = start + (repeats - 1) * window_s
    unfinished = sum(1 for r in rows if not r[3] and (not r[4] or r[0] < last_s))
    free = sum(r[2] for r in arrived_rows)
    ratio = sum(r[1] for r in arrived_rows) / free if free > 0 else (math.inf if n else 0.0)

    def mean_delay(k):
        lo, hi = start + k * window_s, start + (k + 1) * window_s
        d = [r[1] for r in rows if lo <= r[0] < hi]
        return float(np.mean(d)) if d else 0.0

    first = mean_delay(0)
    last = mean_delay(repeats - 1)
    stuck_max, stuck_at, stuck_edge, wait_max = 0, None, None, 0.0
    for _, el in etree.iterparse(str(fcd), tag="timestep"):
        waits = [(float(v.get("waiting", 0.0)), v.get("lane", "")) for v in el.iter("vehicle")]
        wait_max = max([wait_max] + [w for w, _ in waits])
        held = [lane for w, lane in waits if w > CHECK_STUCK_S]
        if len(held) > stuck_max:
            stuck_max, stuck_at = len(held), float(el.get("time"))
            stuck_edge = Counter(lane.rsplit("_", 1)[0] for lane in held).most_common(1)[0][0]
        el.clear()
    c = {"cars": n, "teleports": teleports, "unfinished": int(unfinished),
         "delay_ratio": round(float(ratio), 3), "delay_first_s": round(first, 1), "delay_last_s": round(last, 1),
         "stuck_max": stuck_max, "stuck_at_s": stuck_at, "stuck_edge": stuck_edge, "wait_max_s": wait_max,
         "window_start_s": start,
         "cpu_s": round((t1.children_user + t1.children_system) - (t0.children_user + t0.children_system), 1)}
    if bus_routes:
        delays = {}  # (bus vehicle, busStop, tripId, n-th such) -> delay behind until [s], stops ended from start on
        legs = {}  # the same key -> the time from the bus's previous stop's end to this stop's start [s]
        seen = Counter()
        left = {}
        if stopinfo.is_file():
            for _, el in etree.iterparse(str(stopinfo), tag="stopinfo"):
                key = (el.get("id"), el.get("busStop") or el.get("lane"), el.get("tripId"))
                seen[key] += 1
                if float(el.get("ended", -1.0)) >= start:
                    delays[key + (seen[key],)] = float(el.get("delay", 0.0))
                    if key[0] in left and float(el.get("started")) >= start:
                        legs[key + (seen[key],)] = float(el.get("started")) - left[key[0]]
                left[key[0]] = float(el.get("ended", -1.0))
                el.clear()
        c.update({"bus_stops": len(delays), "bus_delay_max_s": round(max(delays.values(), default=0.0), 1),
                  "_stop_delays": delays, "_legs": legs})
        if bus_base is not None:
            c["bus_base"] = {k: bus_base[k] for k in ("bus_stops", "bus_delay_max_s")}
            more = _over_alone(delays, bus_base.get("_stop_delays", {}))
            longer = _over_alone(legs, bus_base.get("_legs", {}))
            c["bus_delay_p95_s"], c["bus_delay_increase_max_s"] = _quantile_s(more, 95), _quantile_s(more, 100)
            c["bus_leg_p95_s"], c["bus_leg_p99_s"] = _quantile_s(longer, 95), _quantile_s(longer, 99)
            c["bus_leg_max_s"] = _quantile_s(longer, 100)
    c["reasons"] = judge_check(c)
    c["jam"] = bool(c["reasons"])
    shutil.rmtree(work, ignore_errors=True)
    return c
