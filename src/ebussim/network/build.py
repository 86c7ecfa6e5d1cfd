"""What the network builders share: the result type, netconvert, route checks, stop placement.

Only this package runs ``netconvert`` (:func:`run_netconvert`); the rest of ebussim gets a
:class:`NetworkBuild` with the net file, each trip's edge route and its stops on lanes.
"""

from __future__ import annotations

import heapq
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.errors import SumoError
from ebussim.gtfs.feed import ordered_projection
from ebussim.network.geo import NetProjection
from ebussim.progress import Progress
from ebussim.sumo import run_tool

#: Vehicle class the routes must be open to.
BUS_VCLASS = "bus"
#: At most this many distinct build notes are also emitted as Python warnings (all are in ``warnings``).
MAX_EMITTED_WARNINGS = 8

STOP_COLUMNS = ["trip_id", "stop_sequence", "stop_id", "edge_id", "lane_id", "pos_m", "route_index", "distance_m", "offset_m"]
TRIP_COLUMNS = ["trip_id", "shape_id", "shape_length_m", "route_length_m", "matched_length_m", "length_ratio", "n_edges", "status"]


@dataclass
class NetworkBuild:
    """A SUMO network built for a GTFS feed, and its trips mapped onto it.

    Attributes
    ----------
    net_file : the ``.net.xml``.
    route_edges : trip_id -> edge ids in driving order; consecutive edges are connected in the net
        (checked with sumolib for vClass ``bus``). Trips that could not be mapped are absent (see
        ``trips.status``).
    stops : one row per stop of each mapped trip: ``trip_id``, ``stop_sequence``, ``stop_id``,
        ``edge_id``, ``lane_id``, ``pos_m`` (position along the lane, SUMO's lane length,
        0..length), ``route_index`` (index of the edge in the trip's route), ``distance_m``
        (along the route from the start of its first edge, internal junction lanes included;
        non-decreasing along the trip) and ``offset_m`` (stop to lane, 2-D).
    trips : one row per requested trip: ``shape_id``, ``shape_length_m`` (GTFS shape, haversine),
        ``route_length_m`` (the route's edges plus junction passages, SUMO lengths),
        ``matched_length_m`` (the part of it the trip drives: for routes from shapes the whole
        route, for OSM from the shape's start to its end projection), ``length_ratio``
        (matched / shape), ``n_edges``, ``status`` (``"ok"`` or why it is missing).
    n_nodes, n_edges : junctions and normal edges of the net (internal edges not counted).
    length_stats : ``total_m``, ``min_m``, ``median_m``, ``max_m`` of the normal edges' lengths.
    build_time_s, netconvert_s : wall time of the whole build and of the netconvert runs.
    elevation : description of the elevation source.
    warnings : every note of the build (also emitted as warnings, at most a few of them).
    """

    net_file: Path
    route_edges: dict
    stops: pd.DataFrame
    trips: pd.DataFrame
    n_nodes: int
    n_edges: int
    length_stats: dict
    build_time_s: float
    netconvert_s: float
    elevation: str
    warnings: list = field(default_factory=list)
    _net: object = field(default=None, repr=False, compare=False)

    def net(self):
        """The net loaded with sumolib (internal lanes included), cached."""
        if self._net is None:
            self._net = load_net(self.net_file)
        return self._net

    def summary(self) -> str:
        ok = self.trips[self.trips["status"] == "ok"]
        ratio = ok["length_ratio"]
        return (
            f"{self.net_file.name}: {self.n_nodes} nodes, {self.n_edges} edges, "
            f"{self.length_stats['total_m'] / 1000:.1f} km of edges; {len(ok)}/{len(self.trips)} trips mapped"
            + (f", route/shape length {ratio.min():.3f}..{ratio.max():.3f}" if len(ok) else "")
            + f"; built in {self.build_time_s:.1f} s (netconvert {self.netconvert_s:.1f} s)"
        )


class Notes:
    """Collects build notes; ``emit`` warns the first few distinct ones.

    Notes about single trips that repeat for other trips (a feed's non-timepoints...) are kept
    once, with the number of trips they concern.
    """

    def __init__(self):
        self._items: dict = {}

    def add(self, text: str, trip_id=None):
        key = text.replace(f"trip {trip_id!r}", "trip {}") if trip_id is not None else text
        if key in self._items:
            self._items[key][1] += 1
        else:
            self._items[key] = [text, 1]

    def extend(self, texts, trip_id=None):
        for t in texts:
            self.add(str(t), trip_id)

    @property
    def items(self) -> list:
        return [t if n == 1 else f"{t} (and alike for {n - 1} more trips)" for t, n in self._items.values()]

    def emit(self, stacklevel: int = 3):
        items = self.items
        for t in items[:MAX_EMITTED_WARNINGS]:
            warnings.warn(t, stacklevel=stacklevel)
        if len(items) > MAX_EMITTED_WARNINGS:
            warnings.warn(
                f"... and {len(items) - MAX_EMITTED_WARNINGS} more notes in NetworkBuild.warnings", stacklevel=stacklevel
            )


def run_netconvert(args, cwd, what: str = "") -> float:
    """Run netconvert (SumoError with its stderr tail on failure); return its wall time [s].

    ``what`` names the run in its progress line (``netconvert: <what>``); a big extract takes minutes.
    """
    t0 = time.perf_counter()
    with Progress(f"netconvert: {what}" if what else "netconvert"):
        run_tool("netconvert", args, cwd=cwd)
    return time.perf_counter() - t0


def load_net(path):
    import sumolib

    return sumolib.net.readNet(str(path), withInternal=True)


def trip_stops_quiet(feed, trip_id, notes: Notes) -> pd.DataFrame:
    """``feed.trip_stops`` with its warnings moved into ``notes``."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        st = feed.trip_stops(trip_id)
    notes.extend((str(w.message) for w in caught), trip_id=str(trip_id))
    return st


def select_trips(feed, trip_ids) -> list:
    """The requested trip ids (all of trips.txt when None), checked against the feed."""
    from ebussim.errors import GtfsError

    if trip_ids is None:
        return list(feed.trips["trip_id"])
    if isinstance(trip_ids, str):
        trip_ids = [trip_ids]
    trip_ids = [str(t) for t in trip_ids]
    if not trip_ids:
        raise GtfsError(f"{feed.path}: trip_ids is empty; give at least one trip (or None for all)")
    known = set(feed.trips["trip_id"])
    # "base#k" are the expanded runs of headway-based trips: the feed resolves them itself
    missing = [t for t in trip_ids if t not in known and "#" not in t]
    if missing:
        raise GtfsError(
            f"{feed.path}: trip_ids not in trips.txt: {missing[:5]}{' ...' if len(missing) > 5 else ''}; "
            "give trip_id values of trips.txt"
        )
    return list(dict.fromkeys(trip_ids))


def trip_polyline(feed, trip_id, notes: Notes):
    """``(key, lon, lat, shape_id, length_m)`` of a trip's path (:meth:`Feed.trip_shape`).

    ``key`` is ``("shape", shape_id)``, or ``("stops", points)`` when the path is derived from
    the stops; trips with equal keys share one polyline.
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        path = feed.trip_shape(trip_id)
    notes.extend((str(w.message) for w in caught), trip_id=str(trip_id))
    lon = path["lon_deg"].to_numpy(float)
    lat = path["lat_deg"].to_numpy(float)
    shape_id = path.attrs.get("shape_id", "")
    if path.attrs.get("derived"):
        key = ("stops", tuple(zip(np.round(lon, 7), np.round(lat, 7))))
    else:
        key = ("shape", shape_id)
    return key, lon, lat, shape_id, float(path["distance_m"].iloc[-1])



def trip_polylines(feed, trips, notes: Notes):
    """:func:`trip_polyline` of every trip, one polyline per distinct key.

    Returns ``(key_of, poly, shape_of, length_of)``: trip -> key, key -> (lon, lat) in the
    order keys first appear, trip -> shape id, trip -> path length [m].
    """
    key_of, poly, shape_of, length_of = {}, {}, {}, {}
    for tid in trips:
        key, lon, lat, shape_id, length_m = trip_polyline(feed, tid, notes)
        key_of[tid], shape_of[tid], length_of[tid] = key, shape_id, length_m
        poly.setdefault(key, (lon, lat))
    return key_of, poly, shape_of, length_of

def stop_signatures(feed, trips) -> dict:
    """trip_id -> (stop ids, stop sequences) from stop_times (trips not in it are absent)."""
    st = feed.stop_times
    st = st[st["trip_id"].isin(set(trips))]
    if st.empty:
        return {}
    g = st.groupby("trip_id", sort=False)
    ids = g["stop_id"].agg(tuple)
    seqs = g["stop_sequence"].agg(tuple)
    return {t: (ids[t], seqs[t]) for t in ids.index}


class StopPlacer:
    """Places each trip's stops on its route; trips with the same path and stops are placed once."""

    def __init__(self, feed, graph, proj, notes: Notes):
        self.feed, self.graph, self.proj, self.notes = feed, graph, proj, notes
        self._geoms = {}
        self._placed = {}
        self._sig = {}

    def prepare(self, trips):
        self._sig = stop_signatures(self.feed, trips)

    def place(self, trip_id, key, route) -> pd.DataFrame:
        sig = self._sig.get(trip_id)
        hit = self._placed.get((key, sig[0])) if sig is not None else None
        if hit is not None:
            out = hit.copy()
            out["trip_id"] = trip_id
            out["stop_sequence"] = np.asarray(sig[1])
            return out
        if key not in self._geoms:
            self._geoms[key] = route_geometry(self.graph, route)
        st = trip_stops_quiet(self.feed, trip_id, self.notes)
        out = place_stops(self.graph, self.proj, trip_id, route, st, self._geoms[key])
        if sig is not None:
            self._placed[(key, sig[0])] = out
        return out


# --- the net as a graph ------------------------------------------------------------------------


class EdgeGraph:
    """Normal edges of a sumolib net open to ``vclass`` and their connections (with via lengths)."""

    def __init__(self, net, vclass: str = BUS_VCLASS):
        self.net = net
        self.vclass = vclass
        self.edges = {}
        self.length = {}
        self.succ = {}
        for e in net.getEdges(withInternal=False):
            if e.getFunction() != "" and e.getFunction() != "normal":
                continue
            if not e.allows(vclass):
                continue
            eid = e.getID()
            self.edges[eid] = e
            self.length[eid] = e.getLength()
        for eid, e in self.edges.items():
            out = {}
            for to, conns in e.getAllowedOutgoing(vclass).items():
                tid = to.getID()
                if tid not in self.edges:
                    continue
                via = 0.0
                vias = [c.getViaLaneID() for c in conns if c.getViaLaneID()]
                if vias:
                    lens = []
                    for v in vias:
                        try:
                            lens.append(net.getLane(v).getLength())
                        except (KeyError, AttributeError):
                            pass
                    via = min(lens) if lens else 0.0
                turn = any(c.getDirection() == "t" for c in conns)
                out[tid] = (via, turn)
            self.succ[eid] = out

    def connected(self, a: str, b: str) -> bool:
        return b in self.succ.get(a, {})

    def broken_links(self, route):
        return [(a, b) for a, b in zip(route[:-1], route[1:]) if not self.connected(a, b)]

    def route_length(self, route) -> float:
        """SUMO driving length of a route: its edges plus the junction passages between them."""
        total = sum(self.length[e] for e in route)
        for a, b in zip(route[:-1], route[1:]):
            total += self.succ[a][b][0]
        return float(total)

    def search(self, start: str, max_cost: float, turn_penalty: float = 0.0):
        """Dijkstra from the END of ``start``: cost to the START of every edge within ``max_cost``.

        Returns ``(cost, pred)``; ``start`` itself appears only if reached again (a loop).
        """
        cost = {}
        pred = {}
        heap = []
        for to, (via, turn) in self.succ.get(start, {}).items():
            c = via + (turn_penalty if turn else 0.0)
            if c < cost.get(to, np.inf):
                cost[to] = c
                pred[to] = start
                heapq.heappush(heap, (c, to))
        done = set()
        while heap:
            c, e = heapq.heappop(heap)
            if e in done or c > cost.get(e, np.inf):
                continue
            done.add(e)
            c_end = c + self.length[e]
            if c_end > max_cost:
                continue
            for to, (via, turn) in self.succ.get(e, {}).items():
                nc = c_end + via + (turn_penalty if turn else 0.0)
                if nc < cost.get(to, np.inf) and nc <= max_cost:
                    cost[to] = nc
                    pred[to] = e
                    heapq.heappush(heap, (nc, to))
        return cost, pred

    def shortest_path(self, a: str, b: str, max_cost: float = np.inf):
        """Edges strictly between ``a`` and ``b`` on the shortest path (None when unreachable)."""
        cost, pred = self.search(a, max_cost)
        if b not in cost:
            return None
        path = []
        e = pred[b]
        while e != a:
            path.append(e)
            e = pred[e]
        return path[::-1]


def bus_lane(edge):
    """The rightmost lane of ``edge`` open to buses."""
    for lane in edge.getLanes():
        if lane.allows(BUS_VCLASS):
            return lane
    return edge.getLanes()[0]


# --- stops on a route --------------------------------------------------------------------------


def route_geometry(graph: EdgeGraph, route):
    """The route as one 2-D polyline over its bus lanes, with per-segment bookkeeping.

    Returns ``(x, y, seg_route_index, seg_lane_start_m, seg_len_m, scale, lane_ids, edge_start_m)``:
    for each segment the route index of its lane (-1 - i for the junction gap after edge i),
    the 2-D distance along the lane at its start and its 2-D length; ``scale[i]`` turns 2-D lane
    distance into SUMO lane position; ``edge_start_m[i]`` is the route distance where edge i starts.
    """
    xs, ys, seg_idx, seg_start, seg_len = [], [], [], [], []
    scale, lane_ids, edge_start = [], [], []
    d = 0.0
    for i, eid in enumerate(route):
        lane = bus_lane(graph.edges[eid])
        shp = np.asarray(lane.getShape(), dtype=float)[:, :2]
        ln = np.hypot(*np.diff(shp, axis=0).T)
        l2d = float(ln.sum())
        scale.append(lane.getLength() / l2d if l2d > 0 else 1.0)
        lane_ids.append(lane.getID())
        if i > 0:
            # junction gap from the previous lane's end to this lane's start
            gx, gy = xs[-1][-1], ys[-1][-1]
            seg_idx.append(-i)  # -i: gap before edge i (after edge i-1)
            seg_start.append(0.0)
            seg_len.append(float(np.hypot(shp[0, 0] - gx, shp[0, 1] - gy)))
            d += graph.succ[route[i - 1]][eid][0]
        edge_start.append(d)
        xs.append(shp[:, 0])
        ys.append(shp[:, 1])
        seg_idx.extend([i] * len(ln))
        seg_start.extend(np.r_[0.0, np.cumsum(ln)[:-1]].tolist())
        seg_len.extend(ln.tolist())
        d += lane.getLength()
    x = np.concatenate(xs)
    y = np.concatenate(ys)
    return x, y, np.array(seg_idx), np.array(seg_start), np.array(seg_len), np.array(scale), lane_ids, np.array(edge_start)


def place_stops(graph: EdgeGraph, proj: NetProjection, trip_id, route, stops: pd.DataFrame, geom=None):
    """Each stop on the bus lane of a route edge, in stop order, at its projection.

    ``stops`` is a :meth:`Feed.trip_stops` frame. Returns a frame with :data:`STOP_COLUMNS`.
    """
    if geom is None:
        geom = route_geometry(graph, route)
    x, y, seg_idx, seg_start, seg_len, scale, lane_ids, edge_start = geom
    qx, qy = proj.to_xy(stops["lon_deg"].to_numpy(float), stops["lat_deg"].to_numpy(float))
    j, t, dist = ordered_projection(x, y, np.asarray(qx), np.asarray(qy))
    ri = seg_idx[j]
    lengths = np.array([graph.length[e] for e in route])
    pos = np.empty(len(j))
    r_out = np.empty(len(j), dtype=np.int64)
    for k in range(len(j)):
        if ri[k] >= 0:
            r = int(ri[k])
            p = (seg_start[j[k]] + t[k] * seg_len[j[k]]) * scale[r]
        else:  # in a junction: the end of the edge before or the start of the edge after
            r = -int(ri[k])
            if t[k] < 0.5:
                r, p = r - 1, lengths[r - 1]
            else:
                p = 0.0
        r_out[k] = r
        pos[k] = min(max(p, 0.0), lengths[r])
    distance = edge_start[r_out] + pos
    # keep positions non-decreasing along the route (two stops on one spot may project in reverse)
    for k in range(1, len(j)):
        if distance[k] < distance[k - 1]:
            r_out[k], pos[k], distance[k] = r_out[k - 1], pos[k - 1], distance[k - 1]
    return pd.DataFrame({
        "trip_id": trip_id,
        "stop_sequence": stops["stop_sequence"].to_numpy(),
        "stop_id": stops["stop_id"].to_numpy(),
        "edge_id": [route[r] for r in r_out],
        "lane_id": [lane_ids[r] for r in r_out],
        "pos_m": pos,
        "route_index": r_out,
        "distance_m": distance,
        "offset_m": dist,
    }, columns=STOP_COLUMNS)


def net_stats(net):
    lengths = np.array([e.getLength() for e in net.getEdges(withInternal=False)])
    nodes = [n for n in net.getNodes() if n.getType() != "internal"]
    stats = {
        "total_m": float(lengths.sum()) if len(lengths) else 0.0,
        "min_m": float(lengths.min()) if len(lengths) else 0.0,
        "median_m": float(np.median(lengths)) if len(lengths) else 0.0,
        "max_m": float(lengths.max()) if len(lengths) else 0.0,
    }
    return len(nodes), len(lengths), stats


def check_loads(net_file) -> None:
    """Raise SumoError unless ``sumo -n net --end 1`` loads the net."""
    run_tool("sumo", ["-n", str(net_file), "--end", "1", "--no-step-log", "--no-warnings"], cwd=Path(net_file).parent)


def raise_broken(net_file, broken: dict, graph: EdgeGraph):
    lines = []
    for trip, pairs in list(broken.items())[:5]:
        a, b = pairs[0]
        node = graph.edges[a].getToNode().getID() if a in graph.edges else "?"
        lines.append(f"trip {trip!r}: edge {a!r} -> {b!r} not connected at junction {node!r} ({len(pairs)} such pair(s))")
    raise SumoError(
        f"{net_file}: {len(broken)} trip route(s) are not connected paths in the built net: " + "; ".join(lines)
        + ". netconvert dropped a connection (sharp turn or turnaround?); inspect the junction in netedit"
    )
