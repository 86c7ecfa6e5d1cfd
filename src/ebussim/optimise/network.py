"""Bus networks for the charging optimiser: stops, and lines running round trips over them.

A line runs its stops from terminal A to terminal B and back; a bus passes every
intermediate stop twice per round trip (once each way) and each terminal once. Stops shared
by several lines can host a charging station that all of them use. Distances are kilometres
along the road between consecutive stops (from coordinates when not given).

Networks come from a seeded virtual generator like the reference's Figure 13
(:func:`virtual_network`), from a GTFS feed (:func:`network_from_gtfs`), from a SUMO scenario
built from one (:func:`network_from_scenario`), or from a JSON file
(:meth:`Network.to_json`, :func:`read_network`).
"""

from __future__ import annotations

import dataclasses
import json
import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ebussim.errors import NetworkError
from ebussim.userfile import read_text


@dataclass(frozen=True)
class Stop:
    """A stop; ``x_km``/``y_km`` are map coordinates (local, for distances and figures)."""

    stop_id: str
    x_km: float
    y_km: float
    name: str = ""


@dataclass(frozen=True)
class Line:
    """A bus line.

    stops : stop ids from terminal A to terminal B.
    headway_h : time between buses [h], > 0.
    tour_time_h : round trip A -> B -> A including layovers and charging [h], > 0.
    segment_km : length of each of the ``len(stops) - 1`` legs [km] (``len(stops)`` for a
        loop, the last leg closing it); default: straight-line distance between the stops.
    energy_kwh_per_km : consumption of this line's buses; default: the network's.
    loop : the line is a circle: A -> ... -> back to A, one pass per tour (A is its only
        terminal).
    """

    name: str
    stops: tuple
    headway_h: float
    tour_time_h: float
    segment_km: tuple | None = None
    energy_kwh_per_km: float | None = None
    loop: bool = False


@dataclass(frozen=True)
class Network:
    """Stops and lines, validated on construction (:class:`NetworkError` naming what is wrong).

    energy_kwh_per_km : default consumption of a bus [kWh/km] (e.g. from the energy core,
        :func:`ebussim.optimise.model.consumption_from_energy_core`).
    energy_kwh_per_km_per_kwh : how much the consumption rises per kWh of battery carried
        [kWh/km per kWh] (battery mass feedback; 0 switches it off).
    """

    stops: dict
    lines: tuple
    energy_kwh_per_km: float = 1.31
    energy_kwh_per_km_per_kwh: float = 0.0
    name: str = "network"
    notes: tuple = field(default_factory=tuple)
    candidates: dict | None = None  # line name -> stop ids that may host a charger (default: all, up to a limit)

    def __post_init__(self):
        if not self.lines:
            raise NetworkError(f"network {self.name!r}: it has no lines; give at least one line with two stops")
        if not math.isfinite(self.energy_kwh_per_km) or self.energy_kwh_per_km <= 0:
            raise NetworkError(f"network {self.name!r}: energy_kwh_per_km = {self.energy_kwh_per_km!r}; give a consumption > 0 kWh/km")
        if not math.isfinite(self.energy_kwh_per_km_per_kwh) or self.energy_kwh_per_km_per_kwh < 0:
            raise NetworkError(
                f"network {self.name!r}: energy_kwh_per_km_per_kwh = {self.energy_kwh_per_km_per_kwh!r}; give a value >= 0 (0 = no battery mass feedback)"
            )
        names = set()
        for line in self.lines:
            where = f"network {self.name!r}, line {line.name!r}"
            if line.name in names:
                raise NetworkError(f"{where}: the name is used twice; give every line its own name")
            names.add(line.name)
            if len(line.stops) < 2:
                raise NetworkError(f"{where}: {len(line.stops)} stop(s); a line needs at least its two terminals")
            unknown = [s for s in line.stops if s not in self.stops]
            if unknown:
                raise NetworkError(f"{where}: unknown stop id(s) {unknown[:5]}; add them to the network's stops")
            if len(set(line.stops)) != len(line.stops):
                raise NetworkError(f"{where}: a stop appears twice in {list(line.stops)}; give each stop once from terminal A to B")
            for attr in ("headway_h", "tour_time_h"):
                value = getattr(line, attr)
                if not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
                    raise NetworkError(f"{where}: {attr} = {value!r}; must be a number of hours > 0")
            if line.energy_kwh_per_km is not None and (not math.isfinite(line.energy_kwh_per_km) or line.energy_kwh_per_km <= 0):
                raise NetworkError(f"{where}: energy_kwh_per_km = {line.energy_kwh_per_km!r}; give a consumption > 0 kWh/km")
            seg = self.segments_km(line)
            bad = np.flatnonzero(~(np.isfinite(seg) & (seg > 0)))
            if bad.size:
                i = int(bad[0])
                raise NetworkError(
                    f"{where}: leg {i} ({line.stops[i]} -> {line.stops[i + 1]}) is {seg[i]!r} km; legs must be > 0 km "
                    "(two stops at the same place: merge them)"
                )

    # -- geometry -----------------------------------------------------------------------
    def segments_km(self, line: Line) -> np.ndarray:
        n_legs = len(line.stops) - (0 if line.loop else 1)
        if line.segment_km is not None:
            seg = np.asarray(line.segment_km, dtype=float)
            if seg.shape != (n_legs,):
                raise NetworkError(
                    f"network {self.name!r}, line {line.name!r}: {seg.size} segment lengths for {len(line.stops)} stops"
                    f"{' on a loop' if line.loop else ''}; give {n_legs}"
                )
            return seg
        ids = list(line.stops) + ([line.stops[0]] if line.loop else [])
        xy = np.array([[self.stops[s].x_km, self.stops[s].y_km] for s in ids])
        return np.hypot(*np.diff(xy, axis=0).T)

    def length_km(self, line: Line) -> float:
        """One way, A to B (a loop: once round)."""
        return float(self.segments_km(line).sum())

    def consumption_kwh_per_km(self, line: Line) -> float:
        return float(line.energy_kwh_per_km if line.energy_kwh_per_km is not None else self.energy_kwh_per_km)

    def round_trip(self, line: Line):
        """Visits of one round trip: (stop ids, position along the round trip [km], terminal?).

        A at 0, then every stop to B, then back; A is not repeated at the end (the trip is a
        cycle of length ``2 x length``).
        """
        seg = self.segments_km(line)
        pos_out = np.concatenate([[0.0], np.cumsum(seg)])
        if line.loop:
            return list(line.stops), pos_out[:-1], float(pos_out[-1])
        one_way = pos_out[-1]
        ids = list(line.stops) + list(line.stops[-2:0:-1])
        pos = np.concatenate([pos_out, 2 * one_way - pos_out[-2:0:-1]])
        return ids, pos, 2 * one_way

    @property
    def station_ids(self) -> list:
        """Stops served by at least one line, in a stable order (first appearance)."""
        seen = {}
        for line in self.lines:
            for s in line.stops:
                seen.setdefault(s, None)
        return list(seen)

    def lines_at(self, stop_id) -> list:
        return [line for line in self.lines if stop_id in line.stops]

    def is_terminal_for_all(self, stop_id) -> bool:
        """A station is built as a terminal (one pole, 10 m cable) only if every line that
        serves the stop ends there; if any line passes through, buses come from both sides."""
        return all(stop_id == line.stops[0] if line.loop else stop_id in (line.stops[0], line.stops[-1]) for line in self.lines_at(stop_id))

    def buses(self, line: Line) -> int:
        """Buses in circulation: ceil(tour time / headway)."""
        return int(math.ceil(line.tour_time_h / line.headway_h - 1e-9))

    # -- files --------------------------------------------------------------------------
    def to_dict(self) -> dict:
        return {
            "name": self.name,
            "energy_kwh_per_km": self.energy_kwh_per_km,
            "energy_kwh_per_km_per_kwh": self.energy_kwh_per_km_per_kwh,
            "stops": [{"stop_id": s.stop_id, "x_km": s.x_km, "y_km": s.y_km, "name": s.name} for s in self.stops.values()],
            "lines": [
                {
                    "name": ln.name, "stops": list(ln.stops), "headway_h": ln.headway_h, "tour_time_h": ln.tour_time_h,
                    **({"segment_km": list(ln.segment_km)} if ln.segment_km is not None else {}),
                    **({"energy_kwh_per_km": ln.energy_kwh_per_km} if ln.energy_kwh_per_km is not None else {}),
                    **({"loop": True} if ln.loop else {}),
                }
                for ln in self.lines
            ],
            "notes": list(self.notes),
            **({"candidates": {k: list(v) for k, v in self.candidates.items()}} if self.candidates else {}),
        }

    def to_json(self, path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.to_dict(), indent=1, ensure_ascii=False))
        return path


def network_from_dict(d: dict, source: str = "network") -> Network:
    try:
        stops = {}
        for i, s in enumerate(d["stops"]):
            sid = str(s["stop_id"])
            stops[sid] = Stop(sid, float(s["x_km"]), float(s["y_km"]), str(s.get("name", "")))
        lines = []
        for i, ln in enumerate(d["lines"]):
            seg = ln.get("segment_km")
            lines.append(
                Line(
                    str(ln["name"]), tuple(str(x) for x in ln["stops"]), float(ln["headway_h"]), float(ln["tour_time_h"]),
                    tuple(float(x) for x in seg) if seg is not None else None,
                    float(ln["energy_kwh_per_km"]) if ln.get("energy_kwh_per_km") is not None else None,
                    bool(ln.get("loop", False)),
                )
            )
    except KeyError as e:
        raise NetworkError(f"{source}: missing field {e.args[0]!r}; stops need stop_id, x_km, y_km; lines need name, stops, headway_h, tour_time_h") from None
    except (TypeError, ValueError) as e:
        raise NetworkError(f"{source}: {e}; check the numbers in the file") from None
    return Network(
        stops, tuple(lines), float(d.get("energy_kwh_per_km", 1.31)), float(d.get("energy_kwh_per_km_per_kwh", 0.0)),
        str(d.get("name", source)), tuple(d.get("notes", ())),
        {str(k): tuple(str(x) for x in v) for k, v in d["candidates"].items()} if d.get("candidates") else None,
    )


def read_network(path) -> Network:
    path = Path(path)
    if not path.is_file():
        raise NetworkError(f"{path}: network file not found")
    try:
        d = json.loads(read_text(path, "network file", NetworkError, encoding="utf-8"))
    except json.JSONDecodeError as e:
        raise NetworkError(f"{path}: not valid JSON ({e}); write it with Network.to_json (every `ebussim optimise` run writes its network.json)") from None
    return network_from_dict(d, str(path))


def virtual_network(
    seed: int = 0,
    n_lines: int = 6,
    stops_per_line: int = 8,
    spacing_km: float = 0.5,
    size_km: float = 6.0,
    headways_h=(1 / 6, 1 / 4, 1 / 3),
    speed_kmh: float = 18.0,
    layover_h: float = 5 / 60,
    energy_kwh_per_km: float = 1.31,
    energy_kwh_per_km_per_kwh: float = 0.0,
) -> Network:
    """A seeded virtual network like the reference's Figure 13.

    Stops sit on a square grid (``spacing_km``) of side ``size_km``. Every line starts at a
    common terminal hub in the centre or at a random edge stop, and walks the grid on a
    monotone random path, so that lines cross and share stretches and stops. Headways are drawn
    from ``headways_h``; the tour time is the round trip at ``speed_kmh`` plus a layover at
    each terminal.
    """
    rng = np.random.default_rng(seed)
    n = int(round(size_km / spacing_km)) + 1
    if n_lines < 1 or stops_per_line < 2 or n < 3:
        raise NetworkError(f"virtual_network: n_lines={n_lines}, stops_per_line={stops_per_line}, size {size_km} km: need >= 1 line, >= 2 stops, >= 3 grid points")
    centre = (n // 2, n // 2)
    stops = {}

    def stop(ij):
        sid = f"S{ij[0]:02d}{ij[1]:02d}"
        if sid not in stops:
            stops[sid] = Stop(sid, ij[0] * spacing_km, ij[1] * spacing_km, f"stop {ij[0]},{ij[1]}")
        return sid

    lines = []
    stride = max(1, int(rng.integers(1, 3)))
    for k in range(n_lines):
        # Half the lines start at the central hub (a shared terminal), the rest at an edge.
        if k % 2 == 0:
            start = centre
        else:
            side = rng.integers(4)
            t = int(rng.integers(n))
            start = [(0, t), (n - 1, t), (t, 0), (t, n - 1)][side]
        di = 1 if start[0] < n // 2 else -1
        dj = 1 if start[1] < n // 2 else -1
        if start == centre:
            di, dj = rng.choice([-1, 1]), rng.choice([-1, 1])
        path = [start]
        i, j = start
        while len(path) < stops_per_line:
            moves = []
            if 0 <= i + di * stride < n:
                moves.append((i + di * stride, j))
            if 0 <= j + dj * stride < n:
                moves.append((i, j + dj * stride))
            if not moves:
                break
            i, j = moves[int(rng.integers(len(moves)))]
            path.append((i, j))
        ids = tuple(stop(p) for p in path)
        one_way = sum(math.hypot(path[m + 1][0] - path[m][0], path[m + 1][1] - path[m][1]) for m in range(len(path) - 1)) * spacing_km
        tour = 2 * one_way / speed_kmh + 2 * layover_h
        headway = float(headways_h[int(rng.integers(len(headways_h)))])
        lines.append(Line(f"L{k + 1}", ids, headway, round(tour, 6)))
    return Network(
        stops, tuple(lines), energy_kwh_per_km, energy_kwh_per_km_per_kwh, name=f"virtual(seed={seed})",
        notes=(f"virtual grid network: {n_lines} lines x {stops_per_line} stops, {spacing_km} km spacing, seed {seed}",),
    )


def network_from_gtfs(
    feed,
    route_ids=None,
    *,
    service_id=None,
    max_candidates_per_line: int = 10,
    layover_h: float = 5 / 60,
    energy_kwh_per_km: float = 1.31,
    energy_kwh_per_km_per_kwh: float = 0.0,
) -> Network:
    """Lines of a GTFS feed: per route, the stops of its most common trip pattern.

    Headway: the service day's span of departures of that pattern over their number minus
    one (for the service id with the most trips unless ``service_id`` is given). Tour time:
    twice the median trip duration plus a layover at each end; a pattern that returns to its
    first stop is a loop (one trip per tour, one layover). Distances along the shape
    (:meth:`Feed.trip_stops`). Candidate charging stops per line are limited to
    ``max_candidates_per_line``: the terminals, then the stops shared with most other lines,
    then evenly spread ones; the others stay on the line (their distances count) but cannot
    host a charger.
    """
    from ebussim.gtfs.feed import haversine_m

    trips = feed.trips
    st = feed.stop_times
    if route_ids is not None:
        route_ids = [str(r) for r in route_ids]
        unknown = sorted(set(route_ids) - set(trips["route_id"].astype(str)))
        if unknown:
            raise NetworkError(f"{feed}: unknown route_id(s) {unknown[:5]}")
        trips = trips[trips["route_id"].astype(str).isin(route_ids)]
    if service_id is None:
        service_id = trips["service_id"].value_counts().idxmax()
    day = trips[trips["service_id"] == service_id]
    if day.empty:
        raise NetworkError(f"{feed}: no trips for service_id {service_id!r}")
    seq = st[st["trip_id"].isin(day["trip_id"])].sort_values(["trip_id", "stop_sequence"])
    patterns = seq.groupby("trip_id")["stop_id"].agg(tuple)
    times = seq.groupby("trip_id").agg(first=("departure_s", "first"), last=("arrival_s", "last"))
    lines_raw = []
    for route_id, group in day.groupby("route_id"):
        pats = patterns.reindex(group["trip_id"]).dropna()
        if pats.empty:
            continue
        best = pats.value_counts().idxmax()
        tids = pats[pats.apply(lambda p: p == best)].index
        dep = np.sort(times.loc[tids, "first"].to_numpy(float))
        dur = np.median((times.loc[tids, "last"] - times.loc[tids, "first"]).to_numpy(float))
        stops_df = feed.trip_stops(tids[0])
        headway = (dep[-1] - dep[0]) / (len(dep) - 1) / 3600 if len(dep) > 1 else 1.0
        loop = len(best) > 2 and best[0] == best[-1]  # a circular route: one trip is the whole tour
        tour = (dur / 3600 + layover_h) if loop else (2 * dur / 3600 + 2 * layover_h)
        lines_raw.append((str(route_id), stops_df, max(headway, 1 / 60), tour, loop))
    if not lines_raw:
        raise NetworkError(f"{feed}: no route with stop times for service {service_id!r}")
    lat0 = float(np.mean([raw[1]["lat_deg"].mean() for raw in lines_raw]))
    lon0 = float(np.mean([raw[1]["lon_deg"].mean() for raw in lines_raw]))
    stops = {}
    lines = []
    use_count = {}
    for raw in lines_raw:
        for sid in set(raw[1]["stop_id"].astype(str)):
            use_count[sid] = use_count.get(sid, 0) + 1
    notes = []
    for name, df, headway, tour, loop in lines_raw:
        total_km = float(df["distance_m"].iloc[-1]) / 1000.0
        df = df.drop_duplicates("stop_id")  # a loop's return to its first stop closes it
        ids = [str(s) for s in df["stop_id"]]
        dist = df["distance_m"].to_numpy(float) / 1000.0
        keep = np.r_[True, np.diff(dist) > 1e-3]  # merge stops at the same place
        ids = [s for s, k in zip(ids, keep) if k]
        dist = dist[keep]
        for sid, lat, lon in zip(df["stop_id"].astype(str), df["lat_deg"], df["lon_deg"]):
            x = float(haversine_m(lat0, lon0, lat0, lon)) / 1000 * (1 if lon >= lon0 else -1)
            y = float(haversine_m(lat0, lon0, lat, lon0)) / 1000 * (1 if lat >= lat0 else -1)
            stops.setdefault(sid, Stop(sid, x, y))
        if len(ids) < 2:
            continue
        legs = np.diff(np.append(dist, total_km)) if loop else np.diff(dist)
        if loop and legs[-1] <= 1e-3:
            legs[-1] = 1e-3  # the loop ends where the last listed stop stands
        lines.append(Line(name, tuple(ids), float(round(headway, 6)), float(round(tour, 6)), tuple(float(x) for x in legs), loop=loop))
        if len(ids) > max_candidates_per_line:
            notes.append(f"line {name}: {len(ids)} stops, {max_candidates_per_line} are charging candidates")
    net = Network(
        stops, tuple(lines), energy_kwh_per_km, energy_kwh_per_km_per_kwh, name=f"gtfs:{feed}",
        notes=tuple(notes) + (f"service {service_id}; headways from the day's departures; tour = 2 x median trip + {2 * layover_h * 60:.0f} min",),
    )
    net = dataclasses.replace(net, candidates=_gtfs_candidates(net, max_candidates_per_line, use_count))
    if notes:
        warnings.warn(f"{net.name}: " + "; ".join(notes))
    return net


def _gtfs_candidates(net: Network, k: int, use_count: dict) -> dict:
    out = {}
    for line in net.lines:
        ids = list(line.stops)
        if len(ids) <= k:
            out[line.name] = tuple(ids)
            continue
        chosen = [ids[0], ids[-1]]
        shared = sorted((s for s in ids[1:-1] if use_count.get(s, 1) > 1), key=lambda s: -use_count[s])
        for s in shared:
            if len(chosen) >= k:
                break
            chosen.append(s)
        rest = [s for s in ids if s not in chosen]
        need = k - len(chosen)
        if need > 0 and rest:
            idx = np.linspace(0, len(rest) - 1, need + 2)[1:-1].round().astype(int)
            chosen.extend(rest[i] for i in dict.fromkeys(idx))
        out[line.name] = tuple(s for s in ids if s in set(chosen))
    return out


def charging_candidates(net: Network, max_per_line: int = 12) -> dict:
    """Stops of each line that may host a charger: all of them up to ``max_per_line`` (the
    exact optimum enumerates 2^k patterns per line), else terminals, shared stops and evenly
    spread ones. A GTFS network brings its own choice."""
    if net.candidates is not None:
        missing = [ln.name for ln in net.lines if ln.name not in net.candidates]
        bad = {k: [s for s in v if s not in k_stops] for k, v in net.candidates.items()
               for k_stops in [next((ln.stops for ln in net.lines if ln.name == k), ())]}
        bad = {k: v for k, v in bad.items() if v}
        if missing or bad:
            raise NetworkError(
                f"network {net.name!r}: candidates name lines without a list ({missing[:5]}) or stops not on the line ({dict(list(bad.items())[:3])}); "
                "list, for every line, stops of that line"
            )
        return {k: tuple(v) for k, v in net.candidates.items()}
    use_count = {s: len(net.lines_at(s)) for s in net.station_ids}
    return _gtfs_candidates(net, max_per_line, use_count)


def resolve_network(spec: str, routes=None, **gtfs_kwargs) -> Network:
    """A network from a command-line argument: ``virtual`` or ``virtual:SEED``, a JSON network
    file, a SUMO scenario folder of ``ebussim gtfs build`` (or its .sumocfg), or a GTFS feed (folder or .zip;
    ``routes`` limits it to some route ids)."""
    if spec == "virtual" or spec.startswith("virtual:"):
        seed = spec.partition(":")[2] or "0"
        if not seed.isdigit():
            raise NetworkError(f"{spec!r}: give virtual or virtual:SEED with a whole-number seed")
        return virtual_network(int(seed))
    from ebussim.schedule.folder import is_scenario, read_scenario

    path = Path(spec)
    if path.suffix.lower() == ".json":
        return read_network(path)
    if is_scenario(path):
        return network_from_scenario(read_scenario(path))
    if path.is_dir() or path.suffix.lower() == ".zip":
        from ebussim.gtfs import read_feed

        return network_from_gtfs(read_feed(path), routes, **gtfs_kwargs)
    raise NetworkError(f"{spec!r}: not a network; give virtual[:SEED], a .json network file or a GTFS feed (.zip or folder)")


def network_from_scenario(scenario, *, layover_h: float = 5 / 60, energy_kwh_per_km: float = 1.31,
                          energy_kwh_per_km_per_kwh: float = 0.0) -> Network:
    """Lines of a SUMO scenario written by ``ebussim gtfs build`` (the buses' routes on the net).

    scenario : a :class:`~ebussim.schedule.folder.Scenario`, or its folder (or sumocfg), read
        with :func:`~ebussim.schedule.folder.read_scenario`.

    Per GTFS route, the most common stop pattern of its trips, with distances along the roads
    the buses really drive in SUMO (the route edges up to each busStop), coordinates from the
    net, headway from the day's departures and tour time from the trips' durations (twice
    plus a layover per end; loops once).
    """
    import sumolib

    import pandas as pd

    from ebussim.schedule.folder import Scenario, read_scenario

    scen = scenario if isinstance(scenario, Scenario) else read_scenario(scenario)
    folder = scen.folder
    calls = scen.stop_calls
    bus_stop_rows = scen.bus_stops
    if "trips" in scen.absent_tables or calls.empty or bus_stop_rows.empty:
        raise NetworkError(f"{folder}: not a scenario folder of `ebussim gtfs build` (needs trips.csv, buses with "
                           "stops in the route files and busStops in the additional files)")
    net = scen.read_net(with_internal=True)
    trips = scen.trips
    bus_stops = {b: (s, lane, pos) for b, s, lane, pos in zip(
        bus_stop_rows["bus_stop"], bus_stop_rows["stop_id"], bus_stop_rows["lane_id"], bus_stop_rows["end_pos_m"])}
    xmin, ymin = net.getBBoxXY()[0]
    stops = {}
    visits = {}  # trip_id -> [(stop_id, distance_m)]
    for vehicle, vcalls in calls.groupby("vehicle", sort=False):
        edges = scen.routes[vehicle]
        # Edge lengths plus the junction passages between them (internal lanes).
        lengths = []
        for i, e in enumerate(edges):
            length = net.getEdge(e).getLength()
            if i + 1 < len(edges):
                cons = net.getEdge(e).getConnections(net.getEdge(edges[i + 1]))
                via = cons[0].getViaLaneID() if cons else ""
                if via:
                    length += net.getLane(via).getLength()
            lengths.append(length)
        cum = np.concatenate([[0.0], np.cumsum(lengths)])
        k = 0
        for bus_stop, trip_id in zip(vcalls["bus_stop"], vcalls["trip_id"]):
            if bus_stop not in bus_stops:
                raise NetworkError(f"{folder}: vehicle {vehicle} stops at busStop {bus_stop!r}, which no additional file defines")
            stop_id, lane_id, pos = bus_stops[bus_stop]
            edge = lane_id.rsplit("_", 1)[0]
            while k < len(edges) and edges[k] != edge:
                k += 1
            if k == len(edges):
                raise NetworkError(f"{folder}: vehicle {vehicle} stops at {bus_stop} off its route")
            visits.setdefault(trip_id, []).append((stop_id, cum[k] + pos))
            if stop_id not in stops:
                x, y = sumolib.geomhelper.positionAtShapeOffset(net.getLane(lane_id).getShape(), pos)
                stops[stop_id] = Stop(stop_id, (x - xmin) / 1000.0, (y - ymin) / 1000.0)
    lines = []
    for route_id, g in trips.groupby("route_id"):
        pats = {t: tuple(s for s, _ in visits[t]) for t in g["trip_id"] if t in visits}
        if not pats:
            continue
        best = pd.Series(list(pats.values())).value_counts().index[0]
        tids = [t for t, p in pats.items() if p == best]
        dist = np.median([[d for _, d in visits[t]] for t in tids], axis=0)
        loop = len(best) > 2 and best[0] == best[-1]
        ids = best[:-1] if loop else best
        legs = np.diff(dist)
        if len(set(ids)) != len(ids) or len(ids) < 2 or np.any(legs <= 0):
            continue  # a pattern visiting a stop twice (other than a loop's close) is not a line here
        dep = np.sort(g.set_index("trip_id").loc[tids, "start_s"].to_numpy(float))
        dur = float(np.median((g.set_index("trip_id").loc[tids, "end_s"] - g.set_index("trip_id").loc[tids, "start_s"]).to_numpy(float)))
        headway = (dep[-1] - dep[0]) / (len(dep) - 1) / 3600 if len(dep) > 1 else 1.0
        tour = (dur / 3600 + layover_h) if loop else (2 * dur / 3600 + 2 * layover_h)
        lines.append(Line(str(route_id), tuple(ids), float(round(max(headway, 1 / 60), 6)), float(round(tour, 6)),
                          tuple(float(x) / 1000.0 for x in legs), loop=loop))
    if not lines:
        raise NetworkError(f"{folder}: no route with a usable stop pattern")
    return Network(stops, tuple(lines), energy_kwh_per_km, energy_kwh_per_km_per_kwh, name=f"scenario:{folder.name}",
                   notes=(f"from the SUMO scenario {folder}: distances along the buses' routes on the network",))
