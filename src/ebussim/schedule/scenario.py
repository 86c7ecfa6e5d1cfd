"""A SUMO scenario from a built network and a day's timetable: busStops, buses, depot trips, traffic.

One SUMO vehicle per **block** (one bus; a bus whose deadhead has no road on the network
continues as a second vehicle, ``B.1``, with the same ``bus`` parameter and an
``unroaded_deadhead_m`` parameter, the deadhead's estimated distance, which the energy plugin
books on the bus's battery when that vehicle departs): it pulls out of the depot, drives its trips in
order with a ``<stop busStop=... until=...>`` at every timetabled stop (the bus waits for the
timetable's departure, so SUMO delays show as delays, not as early departures), drives empty
between trips when they do not start where the last one ended, and pulls in to the depot. One
vehicle per bus, not per trip, so that the battery state carries from trip to trip. The trip
table says which stops of a vehicle belong to which GTFS trip.

Files written to the scenario folder: ``<name>.net.xml`` (copied from the network build),
``stops.add.xml``, ``buses.rou.xml``, ``traffic.rou.xml`` (optional), ``<name>.sumocfg``
(opens in ``sumo`` and ``sumo-gui`` as is) and ``trips.csv``, ``blocks.csv``, ``stops.csv``.
"""

from __future__ import annotations

import copy
import shutil
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
from lxml import etree

from ebussim.errors import ParameterError, ScenarioError
from ebussim.schedule.folder import Scenario, read_scenario

__all__ = ["Scenario", "read_scenario", "stops_reached", "write_scenario"]

BUS_STOP_LENGTH_M = 20.0
#: Driving distance over straight-line distance of a deadhead the network has no road for
#: (booked as ``unroaded_deadhead_m`` on the bus's next vehicle). Source: S. Wang, H. M. Bette,
#: M. Schreckenberg, T. Guhr, "How much longer do you have to drive than the crow has to fly?",
#: arXiv:2406.06490 (2024), abstract: "typically ... 1.3 +- 0.1 times longer than the crow
#: flies" (measured on motorway networks; applied here to short urban deadheads, for want of a
#: figure for those).
DETOUR_FACTOR = 1.3
#: Room for buses standing off the lane at a stop (SUMO's busStop parkingLength), at least.
PARKING_LENGTH_M = 150.0
#: Buses that :data:`PARKING_LENGTH_M` holds on a 20 m stop: measured on Cairns' terminus
#: (SUMO 1.28, 12 m buses): five parked and a sixth waited on the lane before the stop until it
#: teleported. Stops where the timetable keeps this many or more at once get
#: :func:`parking_length_m`.
PARKING_BUSES = 5
#: SUMO's default minGap [m] (the buses' vType sets none).
MIN_GAP_M = 2.5


def parking_length_m(n_buses: int, stop_length_m: float, bus_length_m: float):
    """parkingLength that lets ``n_buses`` stand off the lane at once at a stop of ``stop_length_m``
    (:data:`PARKING_LENGTH_M` below :data:`PARKING_BUSES`), or None when no parkingLength does.

    SUMO 1.28 (``MSStoppingPlace::enter``, ``getLastFreePos``) parks the k-th bus at ``endPos - k
    s`` with ``s = minGap + (length + minGap) f``, ``f = stop length / parkingLength``, and takes
    a bus while its position is still inside the stop; so n buses need ``(n - 1) s`` to fit in
    the stop's length (0.5 m spare), and no parkingLength seats more than about one per minGap
    of stop length."""
    if n_buses < PARKING_BUSES:
        return PARKING_LENGTH_M
    room = stop_length_m - 0.5 - (n_buses - 1) * MIN_GAP_M
    if room <= 0:
        return None
    return max(PARKING_LENGTH_M, (bus_length_m + MIN_GAP_M) * stop_length_m * (n_buses - 1) / room)


def layover_peaks(stop_calls) -> dict:
    """busStop -> the most buses standing at it at once for a departure (a vehicle's first stop
    from its departure, each later trip's first stop from the previous trip's last stop).

    ``stop_calls``: per vehicle, its depart time and its ``(busStop, until, trip_id)`` in order."""
    spans = []
    for depart_s, calls in stop_calls:
        prev_until, prev_trip = depart_s, None
        for bus_stop, until, trip in calls:
            if trip != prev_trip:
                spans.append((bus_stop, prev_until, until))
            prev_until, prev_trip = until, trip
    by_stop = {}
    for bus_stop, t0, t1 in spans:
        by_stop.setdefault(bus_stop, []).append((t0, t1))
    peaks = {}
    for bus_stop, iv in by_stop.items():
        t = np.array([x for x, _ in iv] + [y for _, y in iv])
        d = np.array([1] * len(iv) + [-1] * len(iv))
        order = np.lexsort((d, t))  # a bus leaving at t frees its place for one arriving at t
        peaks[bus_stop] = int(np.max(np.cumsum(d[order])))
    return peaks


def _bus_stops(stops: pd.DataFrame, net, feed_stops: pd.DataFrame | None = None) -> pd.DataFrame:
    """One busStop per (GTFS stop, lane): a stop served in both directions gets one on each side.

    ``feed_stops`` (the feed's stops: stop_id, stop_name, lat_deg, lon_deg) gives each busStop its
    stop's name (the stop id where the feed has none) and the feed's position of the stop
    (``gtfs_lat_deg``, ``gtfs_lon_deg``: what a planner finds the stop by; the busStop's own
    position on the lane is :attr:`Scenario.bus_stops`' ``lat_deg``/``lon_deg``)."""
    info = {}
    if feed_stops is not None and len(feed_stops):
        f = feed_stops.drop_duplicates("stop_id").set_index(feed_stops["stop_id"].drop_duplicates().astype(str))
        info = {sid: (str(r.get("stop_name", "") or ""), float(r.get("lat_deg", np.nan)), float(r.get("lon_deg", np.nan)))
                for sid, r in f.iterrows()}
    rows = []
    for (stop_id, lane_id), g in stops.groupby(["stop_id", "lane_id"], sort=False):
        lane_len = net.getLane(lane_id).getLength()
        pos = float(np.median(g["pos_m"]))
        length = min(BUS_STOP_LENGTH_M, lane_len)
        end = min(max(pos, length), lane_len)
        name, lat, lon = info.get(str(stop_id), ("", np.nan, np.nan))
        row = {"bus_stop": f"{stop_id}@{lane_id}", "stop_id": stop_id, "lane_id": lane_id,
               "start_pos_m": end - length, "end_pos_m": end, "name": name.strip() or stop_id}
        if info:
            row.update(gtfs_lat_deg=lat, gtfs_lon_deg=lon)
        rows.append(row)
    return pd.DataFrame(rows)


def _split_unroutable(blocks: pd.DataFrame, route_edges: dict, net):
    """Split a block into SUMO vehicles where the network has no road from one trip's end to the
    next trip's start (networks from shapes only have the roads buses drive in service; the
    chaining allowed the deadhead as the crow flies). The bus (``bus``) stays the block: its
    SUMO vehicles (``block`` = ``B``, ``B.1``, ...) run one after the other, so the energy of the
    day can be carried across them. ``unroaded_deadhead_m`` of a trip that starts a new vehicle is
    the deadhead's estimated driving distance: the straight line from the previous trip's last
    edge's end to this trip's first edge's start, times :data:`DETOUR_FACTOR` (0 elsewhere)."""
    blocks = blocks.sort_values(["block", "start_s"]).copy()
    blocks["bus"] = blocks["block"]
    names = blocks["block"].to_numpy().copy()
    unroaded_m = np.zeros(len(blocks))
    trips = blocks["trip_id"].to_numpy()
    notes = []
    cache = {}
    part = {}
    for i in range(1, len(blocks)):
        if blocks["block"].iat[i] != blocks["block"].iat[i - 1]:
            continue
        a, b = route_edges[trips[i - 1]][-1], route_edges[trips[i]][0]
        if (a, b) not in cache:
            cache[(a, b)] = _path(net, a, b) is not None
        orig = blocks["block"].iat[i]
        if not cache[(a, b)]:
            part[orig] = part.get(orig, 0) + 1
            (xa, ya), (xb, yb) = net.getEdge(a).getToNode().getCoord(), net.getEdge(b).getFromNode().getCoord()
            unroaded_m[i] = DETOUR_FACTOR * float(np.hypot(xb - xa, yb - ya))
            notes.append(f"bus {orig}: no road from trip {trips[i - 1]} to {trips[i]}")
        if part.get(orig):
            names[i] = f"{orig}.{part[orig]}"
    blocks["block"] = names
    blocks["unroaded_deadhead_m"] = unroaded_m
    if notes:
        notes = [f"{len(notes)} deadheads have no road on the network; those buses continue as a new SUMO vehicle, the "
                 f"deadhead booked on its battery over {DETOUR_FACTOR:g} x the straight line ({notes[0]}, ...)"]
    return blocks.sort_values(["block", "start_s"]).reset_index(drop=True), notes


def _path(net, a, b):
    """Edges from edge a to edge b (both included), or None."""
    if a == b:
        return [a]
    path, _ = net.getShortestPath(net.getEdge(a), net.getEdge(b), vClass="bus")
    return [e.getID() for e in path] if path else None


def _shortest(net, paths, *, skip_last: bool):
    """The shortest of the paths that exist (None if none): a pull-out's length leaves out its
    last edge (the first trip's), a pull-in's its first (the last trip's)."""
    def length(p):
        return sum(net.getEdge(e).getLength() for e in (p[:-1] if skip_last else p[1:]))

    paths = [p for p in paths if p is not None]
    return min(paths, key=length) if paths else None


def write_scenario(
    net_build,
    feed_trips: pd.DataFrame,
    feed_stop_times: pd.DataFrame,
    blocks: pd.DataFrame,
    out_dir,
    *,
    name: str = "scenario",
    depot_xy=None,
    vtype_id: str = "ebus",
    vtype=None,
    bus_length_m: float = 12.0,
    traffic_file=None,
    dwell_default_s: float = 20.0,
    pull_out_buffer_s: float = 300.0,
    time_to_teleport_s: float = 300.0,
    feed_stops: pd.DataFrame | None = None,
) -> Scenario:
    """Write the scenario files.

    net_build : a network build with ``net_file``, ``route_edges`` (trip_id -> edges) and
        ``stops`` (trip_id, stop_sequence, stop_id, edge_id, lane_id, pos_m).
    feed_trips : the day's trips (trip_id, route_id, ...); feed_stop_times : their stop times
        (trip_id, stop_sequence, stop_id, arrival_s, departure_s).
    blocks : :func:`ebussim.schedule.blocks.chain_trips` output (trip_id, block, start_s, end_s).
    depot_xy : (x, y) in network coordinates; default: the first stop of each block's first
        trip (pull-out and pull-in then have no length). The depot is put on the nearest bus
        edge within 500 m; where the road is two-way, pull-out starts on whichever of its two
        directions gives the shorter way to the first trip and pull-in ends on whichever is
        reached sooner after the last.
    vtype : an lxml ``<vType>`` element for the buses (e.g. a catalogue bus mapped onto SUMO's
        Energy model); default: a plain bus type ``vtype_id``.
    feed_stops : the feed's stops (stop_id, stop_name, lat_deg, lon_deg): stops.csv then names each
        stop as the feed does and gives its position (``gtfs_lat_deg``, ``gtfs_lon_deg``).
    traffic_file : background traffic routes copied in as ``traffic.rou.xml``; or a callable
        ``traffic_file(buses_file, stops_file)`` called once the buses and their stops are written
        (so a level's jam check runs with them), returning the routes file or None (no traffic).
    """
    import sumolib

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    net_file = out / f"{name}.net.xml"
    if Path(net_build.net_file).resolve() != net_file.resolve():
        shutil.copyfile(net_build.net_file, net_file)
    net = sumolib.net.readNet(str(net_file))
    notes = []
    st = net_build.stops
    known = set(net_build.route_edges)
    missing = sorted(set(blocks["trip_id"]) - known)
    if missing:
        notes.append(f"{len(missing)} trips have no route on the network and are left out: {missing[:5]}")
        blocks = blocks[~blocks["trip_id"].isin(missing)]
    if blocks.empty:
        raise ParameterError("write_scenario: no trip of the day has a route on the network")
    blocks, split_notes = _split_unroutable(blocks, net_build.route_edges, net)
    notes.extend(split_notes)
    bus_stops = _bus_stops(st[st["trip_id"].isin(blocks["trip_id"])], net, feed_stops)
    stop_key = {(r.stop_id, r.lane_id): r.bus_stop for r in bus_stops.itertuples()}

    depot_edges = None
    if depot_xy is not None:
        cands = net.getNeighboringEdges(depot_xy[0], depot_xy[1], r=500.0)
        cands = [(e, d) for e, d in cands if e.allows("bus")]
        if not cands:
            raise ParameterError(f"depot at {depot_xy}: no bus edge within 500 m; give a depot location on the network")
        near = min(cands, key=lambda c: c[1])[0]
        # On a two-way road both directions pass the depot: a bus leaves on the one that leads
        # to its first trip and comes back on the other, instead of driving to the end of the
        # wrong one and back (a depot at a dead end would double the depot trip otherwise).
        depot_edges = [near.getID()] + [e.getID() for e, _ in cands if e.getFromNode() == near.getToNode()
                                        and e.getToNode() == near.getFromNode()]

    root = etree.Element("routes")
    # Buses drive within the SORT comfort limits (1 m/s^2 both ways); SUMO's bus defaults brake
    # at 4 m/s^2 into every stop, which no passenger would accept and which sends most braking
    # energy to the friction brakes, past the motor's regen power.
    comfort = {"accel": "1.0", "decel": "1.0", "emergencyDecel": "4.0"}
    if vtype is not None:
        vt = copy.deepcopy(vtype)
        vtype_id = vt.get("id")
        vt.set("vClass", "bus")
        vt.set("length", f"{bus_length_m:g}")
        vt.set("guiShape", "bus")
        for k, v in comfort.items():
            vt.set(k, v)
        root.append(vt)
    else:
        etree.SubElement(root, "vType", id=vtype_id, vClass="bus", length=f"{bus_length_m:g}", guiShape="bus",
                         personCapacity="75", **comfort)
    # Plain dicts: a pandas .loc per stop costs a millisecond, and a day has tens of thousands.
    times = {
        (t, q): (a, d) for t, q, a, d in zip(
            feed_stop_times["trip_id"].astype(str), feed_stop_times["stop_sequence"], feed_stop_times["arrival_s"],
            feed_stop_times["departure_s"],
        )
    }
    stops_of = {t: g.sort_values("stop_sequence") for t, g in st.groupby("trip_id")}
    vehicles = []
    trip_rows = []
    block_rows = []
    last_segment = blocks.groupby("bus")["block"].last().to_dict()
    for block, g in blocks.sort_values(["block", "start_s"]).groupby("block", sort=True):
        bus = g["bus"].iloc[0]
        first_segment = block == bus
        edges = []
        stop_elems = []
        first_trip = g.iloc[0]["trip_id"]
        start_edge = net_build.route_edges[first_trip][0]
        pull_out = ([start_edge] if depot_edges is None or not first_segment
                    else _shortest(net, [_path(net, d, start_edge) for d in depot_edges], skip_last=True))
        if pull_out is None:
            notes.append(f"block {block}: no path from the depot to its first trip; it starts at the trip instead")
            pull_out = [start_edge]
        edges.extend(pull_out)
        pull_out_m = sum(net.getEdge(e).getLength() for e in pull_out[:-1])
        ok_trips = []
        for trip in g.itertuples():
            route = list(net_build.route_edges[trip.trip_id])
            if edges[-1] != route[0]:
                link = _path(net, edges[-1], route[0])
                if link is None:
                    notes.append(f"block {block}: no path to trip {trip.trip_id}; the trip is left out")
                    continue
                edges.extend(link[1:])
            edges.extend(route[1:])
            ok_trips.append(trip.trip_id)
            tstops = stops_of[trip.trip_id]
            for s in tstops.itertuples():
                arr, dep = times[(str(trip.trip_id), s.stop_sequence)]
                until = max(dep, arr + dwell_default_s) if dep == arr else dep
                stop_elems.append((stop_key[(s.stop_id, s.lane_id)], float(until), trip.trip_id))
            trip_rows.append({"trip_id": trip.trip_id, "block": block, "bus": bus, "route_id": getattr(trip, "route_id", ""),
                              "start_s": trip.start_s, "end_s": trip.end_s, "stops": len(tstops)})
        if not ok_trips:
            continue
        pull_in = ([edges[-1]] if depot_edges is None or last_segment[bus] != block
                   else _shortest(net, [_path(net, edges[-1], d) for d in depot_edges], skip_last=False))
        if pull_in is None:
            notes.append(f"block {block}: no path back to the depot; it ends at its last stop")
            pull_in = [edges[-1]]
        edges.extend(pull_in[1:])
        pull_in_m = sum(net.getEdge(e).getLength() for e in pull_in[1:])
        # Drop immediate repeats (a trip ending on the edge the next one starts on).
        edges = [e for i, e in enumerate(edges) if i == 0 or e != edges[i - 1]]
        depart = max(0.0, float(g["start_s"].min()) - pull_out_buffer_s - pull_out_m / 8.0)
        unroaded_m = float(g["unroaded_deadhead_m"].iloc[0])
        vehicles.append((depart, block, edges, stop_elems, bus, unroaded_m))
        block_rows.append({"block": block, "bus": bus, "trips": len(ok_trips), "depart_s": depart, "first_departure_s": float(g["start_s"].min()),
                           "last_arrival_s": float(g["end_s"].max()), "pull_out_m": pull_out_m, "pull_in_m": pull_in_m,
                           "route_edges": len(edges), "unroaded_deadhead_m": unroaded_m})
    for depart, block, edges, stop_elems, bus, unroaded_m in sorted(vehicles, key=lambda v: v[0]):
        veh = etree.SubElement(root, "vehicle", id=f"bus_{block}", type=vtype_id, depart=f"{depart:.0f}", line=str(bus),
                               departPos="0", departSpeed="0")
        etree.SubElement(veh, "param", key="bus", value=str(bus))
        if unroaded_m > 0:  # the energy plugin books this deadhead on the bus's battery when the vehicle departs
            etree.SubElement(veh, "param", key="unroaded_deadhead_m", value=f"{unroaded_m:.1f}")
        etree.SubElement(veh, "route", edges=" ".join(edges))
        for bus_stop, until, trip_id in stop_elems:
            # parking: a bus waiting for its departure pulls off the lane, so the next bus
            # (of this or another line) can pass and stop behind it, as at a real bay.
            etree.SubElement(veh, "stop", busStop=bus_stop, until=f"{until:.0f}", duration="0", tripId=str(trip_id),
                             parking="true")
    etree.ElementTree(root).write(str(out / "buses.rou.xml"), pretty_print=True, xml_declaration=True, encoding="UTF-8")

    # A bus now lays over at the terminus as one vehicle (networks with terminal links), so as many
    # buses as the timetable keeps there at once must fit off the lane.
    peaks = layover_peaks((depart, [(b, u, t) for b, u, t in stop_elems]) for depart, _, _, stop_elems, _, _ in vehicles)
    add = etree.Element("additional")
    for r in bus_stops.itertuples():
        peak = peaks.get(r.bus_stop, 0)
        stop_m = r.end_pos_m - r.start_pos_m
        parking_m = parking_length_m(peak, stop_m, bus_length_m)
        if parking_m is None:
            fit = int((stop_m - 0.5) // MIN_GAP_M) + 1
            notes.append(f"busStop {r.bus_stop}: {peak} buses lay over at once, but a {stop_m:.1f} m stop holds {fit} off the lane; "
                         "the others wait on the lane")
            parking_m = parking_length_m(fit, stop_m, bus_length_m)
        etree.SubElement(add, "busStop", id=r.bus_stop, lane=r.lane_id, startPos=f"{r.start_pos_m:.2f}", endPos=f"{r.end_pos_m:.2f}",
                         name=str(r.name), parkingLength=f"{parking_m:g}")
    etree.ElementTree(add).write(str(out / "stops.add.xml"), pretty_print=True, xml_declaration=True, encoding="UTF-8")

    trips_df = pd.DataFrame(trip_rows)
    blocks_df = pd.DataFrame(block_rows)
    begin = float(blocks_df["depart_s"].min())
    end = float(blocks_df["last_arrival_s"].max()) + 3600.0
    routes = ["buses.rou.xml"]
    if callable(traffic_file):
        traffic_file = traffic_file(out / "buses.rou.xml", out / "stops.add.xml")
    if traffic_file is not None:
        shutil.copyfile(traffic_file, out / "traffic.rou.xml")
        routes.append("traffic.rou.xml")
    cfg = etree.Element("configuration")
    inp = etree.SubElement(cfg, "input")
    etree.SubElement(inp, "net-file", value=net_file.name)
    etree.SubElement(inp, "route-files", value=",".join(routes))
    etree.SubElement(inp, "additional-files", value="stops.add.xml")
    tm = etree.SubElement(cfg, "time")
    etree.SubElement(tm, "begin", value=f"{begin:.0f}")
    etree.SubElement(tm, "end", value=f"{end:.0f}")
    pr = etree.SubElement(cfg, "processing")
    etree.SubElement(pr, "time-to-teleport", value=f"{time_to_teleport_s:g}")
    etree.SubElement(pr, "ignore-route-errors", value="true")
    outp = etree.SubElement(cfg, "output")
    etree.SubElement(outp, "stop-output", value="stops.out.xml")
    etree.SubElement(outp, "tripinfo-output", value="tripinfo.out.xml")
    rep = etree.SubElement(cfg, "report")
    etree.SubElement(rep, "duration-log.statistics", value="true")
    etree.SubElement(rep, "no-step-log", value="true")
    sumocfg = out / f"{name}.sumocfg"
    etree.ElementTree(cfg).write(str(sumocfg), pretty_print=True, xml_declaration=True, encoding="UTF-8")

    from ebussim.schedule.blocks import fleet_report

    by_bus = blocks.assign(block=blocks["bus"])  # the fleet counts buses, not SUMO vehicles
    fleet = fleet_report(by_bus.merge(feed_trips[["trip_id", "route_id"]], on="trip_id", how="left")
                         if "route_id" not in by_bus.columns else by_bus)
    trips_df.to_csv(out / "trips.csv", index=False)
    blocks_df.to_csv(out / "blocks.csv", index=False)
    bus_stops.to_csv(out / "stops.csv", index=False)
    fleet.to_csv(out / "fleet.csv", index=False)
    for n in notes:
        warnings.warn(n)
    # What was written, as every later reader sees it (ids as strings, the sumocfg's times).
    return read_scenario(sumocfg, notes=notes)


def stops_reached(scenario) -> pd.DataFrame:
    """Per GTFS trip (the scenario's trips table): stops scheduled vs reached in a finished run,
    from the sumocfg's ``stop-output`` (``stops.out.xml``; no file: none reached).

    scenario : a :class:`Scenario` or its folder (or sumocfg).
    """
    scen = scenario if isinstance(scenario, Scenario) else read_scenario(scenario)
    scen.require("trips", purpose="counting the stops reached")
    reached = {}
    out = scen.outputs.get("stop-output", scen.folder / "stops.out.xml")
    if out.is_file():
        try:
            for _, el in etree.iterparse(str(out), tag="stopinfo"):
                tid = el.get("tripId") or ""
                reached[tid] = reached.get(tid, 0) + 1
                el.clear()
        except etree.XMLSyntaxError as e:
            raise ScenarioError(f"{out}: not a readable SUMO stop output ({e}); run the scenario again") from None
    trips = scen.trips
    trips["stops_reached"] = trips["trip_id"].map(reached).fillna(0).astype(int)
    return trips
