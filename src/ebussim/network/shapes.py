"""A SUMO network from GTFS shapes alone (no map data).

The trips' shapes (or, for trips without one, the straight lines between their stops) are
projected to UTM and turned into one planar road graph, so that lines that share a road share
its edges and lines that cross share a junction:

1. *Snap points*: shape points closer than ``snap_m`` to an earlier point become one node
   (leader clustering, so dense shapes are thinned to about ``snap_m`` spacing and a line that
   comes back to a place reuses its node).
2. *Shared stretches*: a node within ``snap_m`` of another line's segment is inserted into that
   segment. Two shapes drawn along the same road with their points at different places thus
   get the same node sequence, hence the same edges (one per direction driven).
3. *Crossings*: segments that cross get a node at the crossing, inserted into both (netconvert's
   ``--junctions.join`` does not merge crossing lines that share no node). Step 2 is repeated
   for the new nodes.
4. Short spikes (a -> b -> a with ``|ab| < 2 snap_m``, snapping noise) are removed.
   Then junctions closer than ``join_m`` along the road are joined into one
   (:func:`join_close_junctions`), so that no road between two junctions is shorter than a car.
5. Every consecutive node pair driven by a shape is a directed link; a road is two-way where
   shapes drive it both ways. Chains of pass-through nodes are joined into one edge (the
   criterion of netconvert's ``--geometry.remove``: one in and one out, or two in and two out
   to the same two neighbours), done here rather than by netconvert so that edge ids are known
   and the trips' first and last points stay junctions (a trip starts and ends at a node).
6. *Terminal links* (:func:`terminal_links`): a line end that no link leaves (a dead end: the
   last stop of a one-way line whose next trip starts at another stop of the terminal) gets a
   short straight bus-only road to every line start within :data:`TERMINAL_LINK_M`, a line start
   no link reaches gets one from the nearest node a link reaches, and a dead end with nothing
   near is made two-way (netconvert builds the turnaround there), so that a bus can drive its
   whole block as one SUMO vehicle.
7. Plain XML nodes (``z`` from the elevation source) and edges (3-D shapes) in the net's UTM
   coordinates with a ``<location>`` (so sumolib/libsumo convert lon/lat), then netconvert.

Roads that no shape drives (a depot's access road) are passed as ``extra_roads`` polylines;
they enter step 1 like shapes, once in each direction, so they join the bus roads they meet.

Traffic lights: at ``tls_nodes`` (lon/lat positions or node ids), and with ``tls_guess`` at
every crossing, i.e. a junction with roads to four or more neighbours (not at T-junctions or
where one line merges into another). This is decided here, not by ``netconvert --tls.guess``:
its criterion is the summed speed of the incoming lanes (default 250 km/h, never met by
single-lane 50 km/h roads), and a network from shapes knows only the directions buses drive,
so a crossing of two roads that buses drive one way each has just two incoming lanes, as many
as a plain bend of a two-way road (measured on Terre Haute's shapes: no junction with four
incoming edges; 35 crossings get a signal, Cairns 34).

Known limits: roads are as wide as ``lanes`` says everywhere; parallel roads closer than
``snap_m`` are merged; a crossing of two shapes within ``snap_m`` of a shape point becomes a
shared point; turn restrictions are not known (every turn a shape drives is allowed, and so is
every other turn at its junctions); the routes run over the snapped geometry, whose length is
within about 1 % of the shapes'; a terminal link is a straight line, not the terminal's real
roads.
"""

from __future__ import annotations

import math
import time
from collections import defaultdict
from pathlib import Path

import numpy as np
import pandas as pd
from lxml import etree

from ebussim.errors import ParameterError, SumoError
from ebussim.network.build import (
    STOP_COLUMNS, TRIP_COLUMNS, EdgeGraph, NetworkBuild, Notes, StopPlacer, load_net, net_stats, raise_broken,
    run_netconvert, select_trips, trip_polylines,
)
from ebussim.network.elevation import ElevationSource, elevation_or_flat
from ebussim.network.geo import NetProjection, Utm
from ebussim.progress import Progress

#: A requested traffic light is put on the nearest junction within this distance [m].
TLS_SNAP_M = 30.0
#: Grid cell for the crossing search [m].
_CELL_M = 100.0
#: A line end with no way on (a dead end of the shapes) is linked to the line starts this close
#: [m]. Chosen: the stops and bays of one terminal, or its two sides of the street; on Cairns'
#: shapes the dead ends where a bus's next trip starts lie 10-90 m from that start (measured with
#: the blocks of ``tools/build_sumo_networks.py``; 319 of its 566 deadheads had no road).
TERMINAL_LINK_M = 150.0
#: Junctions closer than this along the road are one junction [m] (:func:`join_close_junctions`).
#: Chosen from SUMO's geometry: netconvert cuts a single-lane junction's shape about 5-8 m into
#: each road, so a road between two junctions under about 20 m keeps less than one car's 7.5 m
#: (SUMO's default passenger car, 5 m long with a 2.5 m minGap). Measured on Cairns' shapes
#: before the joining: 23 of 332 roads between two junctions were under 7.5 m long in the net
#: (0.1-4.9 m at node distances of 8.2-22.0 m), and ``light`` traffic queued without end at two
#: clusters of such junctions (n2217/n2123/n2215/n2216, n3286/n3232/n3288). Netconvert's own
#: ``--junctions.join-dist`` is 10 m, for OSM nodes drawn where the roads cross.
JUNCTION_JOIN_M = 20.0
#: A road between two junctions shorter than this in the built net holds no car: its junctions are
#: joined and the net built again [m]. SUMO's default passenger car: 5 m long + 2.5 m minGap.
MIN_ROAD_M = 7.5
#: A road between two traffic lights shorter than this in the built net makes them one junction [m].
#: Netconvert gives each signal its own programme, all with offset 0, and picks each one's first
#: phase from its own geometry, so neighbours can run in counter-phase; a road that holds fewer
#: than two cars then passes about one car a cycle. Measured on Cairns' shapes: n3286 -> n3232,
#: 13.4 m, green at one while red at the other (42 s of each in a 90 s cycle); under ``light``
#: traffic 155 cars/h used the road before it (-e318, 988 m), its queue grew to the whole road
#: by 07:30 and the buses on it fell an hour behind. Two cars: 2 x 7.5 m (chosen).
MIN_SIGNAL_ROAD_M = 15.0
#: Rebuilds after joining, at most (chosen; netconvert takes 0.2 s on Cairns, which needed 3).
JOIN_ROUNDS = 5
#: Speed limit of a terminal link [m/s]. Chosen: a bus manoeuvring in a terminal (20 km/h).
TERMINAL_LINK_SPEED_MPS = 20.0 / 3.6


# --- planar graph ------------------------------------------------------------------------------


class _Nodes:
    """Growing array of node coordinates with a grid index for 'nearest within r'."""

    def __init__(self, cell: float):
        self.x: list[float] = []
        self.y: list[float] = []
        self.cell = cell
        self.grid = defaultdict(list)

    def add(self, x, y) -> int:
        i = len(self.x)
        self.x.append(float(x))
        self.y.append(float(y))
        self.grid[(math.floor(x / self.cell), math.floor(y / self.cell))].append(i)
        return i

    def nearest_within(self, x, y, r):
        cx, cy = math.floor(x / self.cell), math.floor(y / self.cell)
        best, best_d = -1, r
        for gx in (cx - 1, cx, cx + 1):
            for gy in (cy - 1, cy, cy + 1):
                for i in self.grid.get((gx, gy), ()):
                    d = math.hypot(self.x[i] - x, self.y[i] - y)
                    if d <= best_d:
                        best, best_d = i, d
        return best

    def xy(self):
        return np.array(self.x), np.array(self.y)


def _dedupe(seq):
    out = [seq[0]]
    for n in seq[1:]:
        if n != out[-1]:
            out.append(n)
    return out


def _seg_key(a, b):
    return (a, b) if a < b else (b, a)


def _apply_inserts(lines, inserts):
    """Replace each traversed segment by its inserted nodes (ordered from the smaller node id)."""
    if not inserts:
        return lines
    out = []
    for seq in lines:
        new = [seq[0]]
        for a, b in zip(seq[:-1], seq[1:]):
            mids = inserts.get(_seg_key(a, b))
            if mids:
                new.extend(mids if a < b else mids[::-1])
            new.append(b)
        out.append(_dedupe(new))
    return out


def _snap_nodes_to_segments(lines, nodes: _Nodes, snap_m: float):
    """Insert every node lying within snap_m of a segment's interior into that segment."""
    from scipy.spatial import cKDTree

    nx, ny = nodes.xy()
    tree = cKDTree(np.column_stack([nx, ny]))
    segs = {_seg_key(a, b) for seq in lines for a, b in zip(seq[:-1], seq[1:])}
    inserts = {}
    for a, b in segs:
        ax, ay, bx, by = nx[a], ny[a], nx[b], ny[b]
        ux, uy = bx - ax, by - ay
        L = math.hypot(ux, uy)
        if L <= 1e-9:
            continue
        cand = tree.query_ball_point(((ax + bx) / 2, (ay + by) / 2), L / 2 + snap_m)
        hits = []
        for n in cand:
            if n == a or n == b:
                continue
            t = ((nx[n] - ax) * ux + (ny[n] - ay) * uy) / (L * L)
            if t <= 0.0 or t >= 1.0:
                continue
            d = abs((nx[n] - ax) * uy - (ny[n] - ay) * ux) / L
            if d < snap_m:
                hits.append((t, n))
        if hits:
            hits.sort()
            inserts[(a, b)] = [n for _, n in hits]
    return _apply_inserts(lines, inserts), len(inserts)


def _crossings(lines, nodes: _Nodes, snap_m: float):
    """Add a node at every proper crossing of two segments and insert it into both."""
    nx, ny = nodes.xy()
    segs = sorted({_seg_key(a, b) for seq in lines for a, b in zip(seq[:-1], seq[1:])})
    if len(segs) < 2:
        return lines, 0
    s = np.array(segs)
    x1, y1, x2, y2 = nx[s[:, 0]], ny[s[:, 0]], nx[s[:, 1]], ny[s[:, 1]]
    grid = defaultdict(list)
    c = _CELL_M
    for k in range(len(segs)):
        for gx in range(math.floor(min(x1[k], x2[k]) / c), math.floor(max(x1[k], x2[k]) / c) + 1):
            for gy in range(math.floor(min(y1[k], y2[k]) / c), math.floor(max(y1[k], y2[k]) / c) + 1):
                grid[(gx, gy)].append(k)
    pairs = set()
    for members in grid.values():
        m = len(members)
        if m < 2:
            continue
        for i in range(m):
            for j in range(i + 1, m):
                pairs.add((members[i], members[j]))
    if not pairs:
        return lines, 0
    p = np.array(sorted(pairs))
    i, j = p[:, 0], p[:, 1]
    share = (s[i, 0] == s[j, 0]) | (s[i, 0] == s[j, 1]) | (s[i, 1] == s[j, 0]) | (s[i, 1] == s[j, 1])
    i, j = i[~share], j[~share]
    rx, ry = x2[i] - x1[i], y2[i] - y1[i]
    sx, sy = x2[j] - x1[j], y2[j] - y1[j]
    den = rx * sy - ry * sx
    qpx, qpy = x1[j] - x1[i], y1[j] - y1[i]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (qpx * sy - qpy * sx) / den
        u = (qpx * ry - qpy * rx) / den
    ok = (np.abs(den) > 1e-9) & (t > 0) & (t < 1) & (u > 0) & (u < 1)
    hits = defaultdict(list)
    n_new = 0
    for k in np.flatnonzero(ok):
        a, b = segs[i[k]], segs[j[k]]
        px, py = x1[i[k]] + t[k] * rx[k], y1[i[k]] + t[k] * ry[k]
        # an endpoint right at the crossing is the crossing (step 2 missed it only by the
        # projection falling just outside the other segment)
        ends = [a[0], a[1], b[0], b[1]]
        d = [math.hypot(nx[e] - px, ny[e] - py) for e in ends]
        e = int(np.argmin(d))
        if d[e] < 0.5 * snap_m:
            n = ends[e]
        else:
            n = nodes.nearest_within(px, py, 0.25 * snap_m)
            if n < 0:
                n = nodes.add(px, py)
                n_new += 1
        for seg, tt in ((a, t[k]), (b, u[k])):
            if n not in seg:
                hits[seg].append((tt, n))
    inserts = {seg: [n for _, n in sorted(v)] for seg, v in hits.items()}
    return _apply_inserts(lines, inserts), n_new


def _remove_spikes(lines, nodes: _Nodes, max_len: float):
    out = []
    for seq in lines:
        changed = True
        while changed and len(seq) >= 3:
            changed = False
            new = [seq[0]]
            k = 1
            while k < len(seq):
                if (k + 1 < len(seq) and seq[k + 1] == new[-1]
                        and math.hypot(nodes.x[seq[k]] - nodes.x[new[-1]], nodes.y[seq[k]] - nodes.y[new[-1]]) < max_len):
                    k += 2  # drop the tip and the return
                    changed = True
                    continue
                new.append(seq[k])
                k += 1
            seq = _dedupe(new)
        out.append(seq)
    return out


def planar_graph(polylines_xy, snap_m: float):
    """Node sequences of the polylines on one planar graph (steps 1-4 of the module docstring).

    Returns ``(nodes, lines)``: a :class:`_Nodes` and one list of node indices per polyline.
    """
    nodes = _Nodes(cell=snap_m)
    lines = []
    for x, y in polylines_xy:
        seq = []
        for xi, yi in zip(x, y):
            n = nodes.nearest_within(xi, yi, snap_m)
            if n < 0:
                n = nodes.add(xi, yi)
            seq.append(n)
        lines.append(_dedupe(seq))
    for _ in range(3):
        lines, n = _snap_nodes_to_segments(lines, nodes, snap_m)
        if not n:
            break
    lines, n_cross = _crossings(lines, nodes, snap_m)
    if n_cross:
        for _ in range(2):
            lines, n = _snap_nodes_to_segments(lines, nodes, snap_m)
            if not n:
                break
        lines, _ = _crossings(lines, nodes, snap_m)
    lines = _remove_spikes(lines, nodes, 2.0 * snap_m)
    return nodes, lines


def join_close_junctions(lines, nodes: _Nodes, join_m: float = JUNCTION_JOIN_M, *, chains=()):
    """Join junctions closer than ``join_m`` along the road into one node (step 4b).

    A road crossing drawn by several shapes becomes a few junctions metres apart (each crossing
    or merge of two shapes gets its own node), joined by links shorter than a car. SUMO then
    builds a junction at each, with its own signal where it has four neighbours, and the road
    between two of them holds less than one car: a car waiting at the second stands on the
    first's internal lanes and blocks every movement there (what jammed Cairns under ``light``
    traffic, :data:`JUNCTION_JOIN_M`). This is netconvert's ``--junctions.join`` done on the
    graph, so that edge ids stay known: a junction (roads to three or more neighbours) is joined
    with every junction it reaches within ``join_m`` of road through pass-through nodes
    (transitively), the pass-through nodes between them included; the joined node sits at their
    centroid. ``chains``: node lists to join as well (each into one node; the roads
    :func:`short_junction_roads` finds in a built net). Returns ``(lines, n_joined)``: the node sequences with each cluster's nodes
    replaced by its node (repeats removed), and how many nodes were joined away.
    """
    nb = defaultdict(set)
    for seq in lines:
        for a, b in zip(seq[:-1], seq[1:]):
            nb[a].add(b)
            nb[b].add(a)
    junction = {n for n, s in nb.items() if len(s) >= 3}
    parent = {}

    def find(n):
        while parent.get(n, n) != n:
            parent[n] = parent.get(parent[n], parent[n])
            n = parent[n]
        return n

    def union(a, b):
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)

    def d(a, b):
        return math.hypot(nodes.x[a] - nodes.x[b], nodes.y[a] - nodes.y[b])

    for j in sorted(junction):
        for first in sorted(nb[j]):
            path, prev, cur, length = [j], j, first, d(j, first)
            while length < join_m:
                path.append(cur)
                if cur in junction:
                    for n in path[1:]:
                        union(j, n)
                    break
                nxt = [m for m in nb[cur] if m != prev]
                if len(nxt) != 1:
                    break  # a dead end or a ring
                prev, cur = cur, nxt[0]
                length += d(prev, cur)
    for ch in chains:
        for n in ch[1:]:
            union(ch[0], n)
    clusters = defaultdict(list)
    for n in set(parent) | set(parent.values()):  # the roots too
        clusters[find(n)].append(n)
    new_of = {}
    for members in clusters.values():
        if len(members) < 2:
            continue
        m = nodes.add(float(np.mean([nodes.x[n] for n in members])), float(np.mean([nodes.y[n] for n in members])))
        for n in members:
            new_of[n] = m
    if not new_of:
        return lines, 0
    out = [_dedupe([new_of.get(n, n) for n in seq]) for seq in lines]
    return out, len(new_of) - len(set(new_of.values()))


def short_junction_roads(net_file, edges: dict, min_road_m: float = MIN_ROAD_M,
                         min_signal_road_m: float = MIN_SIGNAL_ROAD_M) -> list:
    """The node lists (``edges[eid]``) of the roads between two junctions (three or more
    neighbours each) that are shorter than ``min_road_m`` in the built net ``net_file``, after
    netconvert cut the junction shapes out of them (a car waiting at the far junction stands on
    the near one), or shorter than ``min_signal_road_m`` between two traffic lights (whose
    programmes netconvert makes independently: :data:`MIN_SIGNAL_ROAD_M`)."""
    import sumolib

    net = sumolib.net.readNet(str(net_file))
    out = []
    for eid, ch in edges.items():
        if not net.hasEdge(eid):
            continue
        e = net.getEdge(eid)
        a, b = e.getFromNode(), e.getToNode()
        if len(a.getNeighboringNodes()) < 3 or len(b.getNeighboringNodes()) < 3:
            continue
        signals = a.getType() == "traffic_light" and b.getType() == "traffic_light"
        if e.getLength() < (max(min_road_m, min_signal_road_m) if signals else min_road_m):
            out.append(list(ch))
    return out


def terminal_links(lines, nodes: _Nodes, radius_m: float = TERMINAL_LINK_M):
    """Roads at the ends of lines that shapes do not draw, so that a bus can go on from a dead end.

    A network from shapes has only the links the shapes drive, so a line that ends where no
    shape starts (the last stop of a one-way terminal loop, the far side of a terminus) is a
    dead end, and a line that starts where none ends cannot be reached. Returns ``(links,
    turn_back)``:

    * ``links``: (a, b) node pairs for a straight one-way link, from every *sink* (a node with
      links in and none out) to every line start within ``radius_m``; a sink with no line start
      that close gets one link to the nearest node with a way on within ``radius_m``; then
      every *source* (links out, none in) that still has no way in gets one from the nearest
      node with links in within ``radius_m``;
    * ``turn_back``: sinks and sources with no node within ``radius_m``: the edge they end or
      start is made two-way (netconvert then builds the turnaround at the dead end).
    """
    pairs = {(a, b) for seq in lines for a, b in zip(seq[:-1], seq[1:])}
    has_out = {a for a, _ in pairs}
    has_in = {b for _, b in pairs}
    starts = sorted({seq[0] for seq in lines if len(seq) > 1})
    nx, ny = nodes.xy()

    def near(n, cands):
        """Candidates within radius_m of node n, nearest first (n itself left out)."""
        if not cands:
            return []
        c = np.asarray(cands)
        d = np.hypot(nx[c] - nx[n], ny[c] - ny[n])
        k = np.argsort(d, kind="stable")
        return [int(c[i]) for i in k if d[i] <= radius_m and c[i] != n]

    with_out = sorted(has_out)
    with_in = sorted(has_in)
    links, turn_back = [], []
    sinks = sorted(has_in - has_out)
    for s in sinks:
        to = near(s, starts) or near(s, with_out)[:1]
        if to:
            links.extend((s, t) for t in to)
        else:
            turn_back.append(s)
    reached = {b for _, b in links}
    for s in sorted(has_out - has_in - reached):
        frm = near(s, with_in)[:1]
        if frm:
            links.append((frm[0], s))
        else:
            turn_back.append(s)
    return links, turn_back


def join_chains(lines, protected):
    """Join pass-through nodes into edges. Returns ``(edges, link_edge)``.

    ``edges``: edge id -> node list (driving order); ``link_edge``: (u, v) -> (edge id, index of
    the link in the edge).
    """
    links = {(a, b) for seq in lines for a, b in zip(seq[:-1], seq[1:])}
    ins, outs = defaultdict(set), defaultdict(set)
    for a, b in links:
        outs[a].add(b)
        ins[b].add(a)
    uturn = {b for seq in lines for a, b, c in zip(seq[:-2], seq[1:-1], seq[2:]) if a == c}
    all_nodes = set(ins) | set(outs)

    def removable(n):
        if n in protected or n in uturn:
            return False
        i, o = ins[n], outs[n]
        if len(i) == 1 and len(o) == 1:
            return i != o
        if len(i) == 2 and len(o) == 2:
            return i == o
        return False

    keep = {n for n in all_nodes if not removable(n)}

    def nxt(prev, n):
        o = outs[n] - {prev} if len(outs[n]) == 2 else outs[n]
        return next(iter(o))

    chains = []
    used = set()

    def walk(a, b):
        chain = [a, b]
        used.add((a, b))
        while chain[-1] not in keep:
            c = nxt(chain[-2], chain[-1])
            used.add((chain[-1], c))
            chain.append(c)
        return chain

    for a, b in sorted(links):
        if a in keep and (a, b) not in used:
            chains.append(walk(a, b))
    # rings of pass-through nodes only: cut each at one node
    for a, b in sorted(links):
        if (a, b) not in used:
            keep.add(a)
            chains.append(walk(a, b))
    # a chain from a node back to itself would be a self-loop edge: keep its middle node
    final = []
    for ch in chains:
        if ch[0] == ch[-1]:
            mid = len(ch) // 2
            keep.add(ch[mid])
            final.extend([ch[: mid + 1], ch[mid:]])
        else:
            final.append(ch)
    by_nodes = {}
    edges = {}
    link_edge = {}
    k = 0
    for ch in final:
        rev = by_nodes.get(tuple(ch[::-1]))
        if rev is not None and not rev.startswith("-"):
            eid = "-" + rev
        else:
            eid = f"e{k}"
            k += 1
        by_nodes[tuple(ch)] = eid
        edges[eid] = ch
        for idx, (a, b) in enumerate(zip(ch[:-1], ch[1:])):
            link_edge[(a, b)] = (eid, idx)
    return edges, link_edge, keep


def line_edges(seq, link_edge):
    """The edge sequence of a node sequence."""
    route = []
    last_idx = None
    for a, b in zip(seq[:-1], seq[1:]):
        eid, idx = link_edge[(a, b)]
        if not route or route[-1] != eid or idx <= last_idx:
            route.append(eid)
        last_idx = idx
    return route


def _add_terminal_roads(edges: dict, links, turn_back) -> set:
    """Add :func:`terminal_links`' roads to ``edges`` (id -> node list); returns their ids.

    A link is ``t<k>``; a dead end's edge gets its reverse (``-e`` of ``e``, ``e`` of ``-e``)."""
    added = set()
    for k, (a, b) in enumerate(links):
        edges[f"t{k}"] = [a, b]
        added.add(f"t{k}")
    ends_at = set(turn_back)
    for eid, ch in list(edges.items()):
        if eid in added or not (ch[-1] in ends_at or ch[0] in ends_at):
            continue
        rev = eid[1:] if eid.startswith("-") else "-" + eid
        if rev not in edges:
            edges[rev] = ch[::-1]
            added.add(rev)
    return added


# --- the builder -------------------------------------------------------------------------------


def _xml(path, root):
    etree.ElementTree(root).write(str(path), pretty_print=True, xml_declaration=True, encoding="UTF-8")


def _fmt(v):
    return f"{v:.2f}"


#: An extra road must stay this close to the shapes' bounding box [m] (a road given as
#: (lat, lon) lands thousands of km away and would make a continent-sized network).
EXTRA_ROAD_MAX_M = 50_000.0


def _extra_roads(extra_roads, shape_lon, shape_lat) -> list:
    """``network_from_shapes(extra_roads=...)`` checked: a list of (lon, lat) arrays near the shapes."""
    from ebussim.geodesy import haversine_m

    if extra_roads is None:
        return []
    out = []
    for i, road in enumerate(extra_roads):
        try:
            pts = np.asarray(road, dtype=float)
        except (TypeError, ValueError):
            pts = np.empty((0,))
        if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2:
            raise ParameterError(f"extra_roads[{i}]: give a road as a sequence of at least two (lon, lat) points")
        lon, lat = pts[:, 0], pts[:, 1]
        if not (np.isfinite(pts).all() and (np.abs(lon) <= 180).all() and (np.abs(lat) <= 85).all()):
            raise ParameterError(f"extra_roads[{i}]: points must be (lon, lat) in degrees, longitude first")
        far = haversine_m(lat, lon, np.clip(lat, shape_lat.min(), shape_lat.max()), np.clip(lon, shape_lon.min(), shape_lon.max()))
        k = int(np.argmax(far))
        if far[k] > EXTRA_ROAD_MAX_M:
            raise ParameterError(f"extra_roads[{i}]: point ({lon[k]:.6f}, {lat[k]:.6f}) lies {far[k] / 1000:,.0f} km from the feed's "
                                 "shapes; give (lon, lat) points near the network, longitude first")
        out.append((lon, lat))
    return out


def _tls_node_ids(tls_nodes, nodes, junctions, proj_utm, offset, notes):
    if not tls_nodes:
        return set()
    jx = np.array([nodes.x[n] for n in junctions])
    jy = np.array([nodes.y[n] for n in junctions])
    out = set()
    for item in tls_nodes:
        if isinstance(item, str):
            if not item.startswith("n") or not item[1:].isdigit() or int(item[1:]) not in junctions:
                raise ParameterError(f"tls_nodes: {item!r} is not a junction of this network; give (lon, lat) positions or node ids 'n<k>'")
            out.add(int(item[1:]))
            continue
        try:
            lon, lat = (float(v) for v in item)
        except (TypeError, ValueError):
            raise ParameterError(f"tls_nodes: {item!r} is neither a (lon, lat) pair nor a node id") from None
        x, y = proj_utm.forward(lon, lat)
        x, y = x + offset[0], y + offset[1]
        if not len(jx):
            notes.add(f"tls_nodes: no junction for a traffic light at ({lon:.6f}, {lat:.6f}); the network has none")
            continue
        d = np.hypot(jx - x, jy - y)
        k = int(np.argmin(d))
        if d[k] > TLS_SNAP_M:
            notes.add(f"tls_nodes: no junction within {TLS_SNAP_M:.0f} m of ({lon:.6f}, {lat:.6f}) (nearest {d[k]:.0f} m); no traffic light there")
            continue
        out.add(junctions[k])
    return out


def network_from_shapes(
    feed,
    out_dir,
    *,
    trip_ids=None,
    name: str = "net",
    elevation: ElevationSource | None = None,
    lanes: int = 1,
    speed_kmh: float = 50.0,
    tls_nodes=None,
    tls_guess: bool = True,
    snap_m: float = 8.0,
    join_m: float = JUNCTION_JOIN_M,
    extra_roads=None,
) -> NetworkBuild:
    """Build a SUMO network from a feed's shapes and map its trips onto it.

    Parameters
    ----------
    feed : ebussim.gtfs.Feed
    out_dir : directory for ``<name>.nod.xml``, ``<name>.edg.xml`` and ``<name>.net.xml`` (created).
    trip_ids : trips to include (default: all); their shapes make the network.
    name : file stem.
    elevation : an :mod:`ebussim.network.elevation` source for node heights (default flat, warned).
    lanes, speed_kmh : of every edge.
    tls_nodes : traffic lights at these junctions: ``(lon, lat)`` pairs (nearest junction within
        30 m) or node ids ``"n<k>"``.
    tls_guess : traffic lights at every crossing (junction with four or more neighbours; module doc).
    snap_m : points and lines closer than this are one.
    join_m : junctions closer than this along the road are one (:func:`join_close_junctions`; 0 keeps them apart).
    extra_roads : roads that no trip of the feed drives but buses need, e.g. a depot's access
        road (a network from shapes has only the roads of the shapes): a list of polylines, each
        a sequence of ``(lon, lat)`` points [deg]. Each is built as a two-way road and joins the
        bus roads where it comes within ``snap_m`` of them (start it on a shape's point, e.g. a
        terminal, to connect it there).

    Returns
    -------
    NetworkBuild

    Raises
    ------
    GtfsError : unknown trip ids.
    ParameterError : bad options.
    SumoError : netconvert failed, or a trip's route is not connected in the built net.
    """
    t_start = time.perf_counter()
    if not (isinstance(lanes, (int, np.integer)) and 1 <= lanes <= 8):
        raise ParameterError(f"lanes={lanes!r}: give a whole number of lanes 1..8")
    if not (np.isfinite(speed_kmh) and 5.0 <= speed_kmh <= 150.0):
        raise ParameterError(f"speed_kmh={speed_kmh!r}: give a speed limit of 5..150 km/h")
    if not (np.isfinite(snap_m) and 0.5 <= snap_m <= 50.0):
        raise ParameterError(f"snap_m={snap_m!r}: give a snapping distance of 0.5..50 m")
    if not (np.isfinite(join_m) and 0.0 <= join_m <= 100.0):
        raise ParameterError(f"join_m={join_m!r}: give a junction joining distance of 0..100 m (0: no joining)")
    elevation = elevation_or_flat(elevation)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    notes = Notes()
    trips = select_trips(feed, trip_ids)

    # polylines, one per distinct shape (or stop sequence), then the extra roads both ways
    key_of, poly, shape_of, length_of = trip_polylines(feed, trips, notes)
    keys = list(poly)
    roads = _extra_roads(extra_roads, np.concatenate([poly[k][0] for k in keys]), np.concatenate([poly[k][1] for k in keys]))
    all_lon = np.concatenate([poly[k][0] for k in keys] + [r[0] for r in roads])
    all_lat = np.concatenate([poly[k][1] for k in keys] + [r[1] for r in roads])
    utm = Utm.for_points(all_lon, all_lat)
    ux, uy = utm.forward(all_lon, all_lat)
    offset = (-math.floor(float(ux.min())), -math.floor(float(uy.min())))
    polylines_xy = []
    for lon, lat in [poly[k] for k in keys] + roads:
        x, y = utm.forward(lon, lat)
        polylines_xy.append((x + offset[0], y + offset[1]))
    for x, y in polylines_xy[len(keys):]:
        polylines_xy.append((x[::-1], y[::-1]))

    nodes, lines = planar_graph(polylines_xy, snap_m)
    lines, n_joined = join_close_junctions(lines, nodes, join_m)
    labels = [f"{k[0]} {k[1] if k[0] == 'shape' else ''}" for k in keys]
    labels += [f"extra_roads[{i}]" for i in range(len(roads))] * 2
    for label, seq in zip(labels, lines):
        if len(seq) < 2:
            raise ParameterError(f"{label}: all its points lie within snap_m={snap_m} m; it is no road")
    on_bus_roads = {n for seq in lines[:len(keys)] for n in seq}
    for i, seq in enumerate(lines[len(keys):len(keys) + len(roads)]):
        if on_bus_roads.isdisjoint(seq):  # (extra roads joined only to each other are not looked for)
            raise ParameterError(f"extra_roads[{i}]: meets no bus road; let it start or end on a shape "
                                 f"(within snap_m={snap_m} m), e.g. at a terminal")
    # Build, then join the junctions whose road in the built net holds no car (netconvert's junction
    # shapes decide that; JUNCTION_JOIN_M is the first guess), and build again, until none is left
    # (a joined junction's larger shape can shorten the next road) or JOIN_ROUNDS rebuilds.
    for join_round in range(JOIN_ROUNDS + 1):
        round_notes = Notes()
        ends = {seq[0] for seq in lines} | {seq[-1] for seq in lines}
        # junction candidates for traffic lights: nodes where lines meet or part
        deg = defaultdict(set)
        for seq in lines:
            for a, b in zip(seq[:-1], seq[1:]):
                deg[a].add(b)
                deg[b].add(a)
        junctions = sorted(n for n, nb in deg.items() if len(nb) >= 3)
        tls = _tls_node_ids(tls_nodes, nodes, junctions, utm, offset, round_notes)
        if tls_guess:
            tls |= {n for n in junctions if len(deg[n]) >= 4}
        links, turn_back = terminal_links(lines, nodes)
        edges, link_edge, keep = join_chains(lines, ends | tls | {n for pair in links for n in pair})
        bus_only = _add_terminal_roads(edges, links, turn_back)
        if links or turn_back:
            round_notes.add(f"{len(links)} terminal links (straight, bus only, at most {TERMINAL_LINK_M:.0f} m) from line ends with "
                      f"no way on to nearby line starts, and {len(turn_back)} dead ends made two-way to turn at")
        used_nodes = sorted({n for ch in edges.values() for n in ch})

        # elevation of every node (junctions and geometry points alike)
        nx_all, ny_all = nodes.xy()
        ids = np.array(used_nodes)
        lon_n, lat_n = utm.inverse(nx_all[ids] - offset[0], ny_all[ids] - offset[1])
        if elevation.is_flat:
            z, z_notes = elevation.sample(lon_n, lat_n)
        else:  # a DEM or many GPS points: seconds on a city
            with Progress("elevation", note=f"{len(ids):,} nodes, {getattr(elevation, 'description', type(elevation).__name__)}"):
                z, z_notes = elevation.sample(lon_n, lat_n)
        round_notes.extend(z_notes)
        z_of = dict(zip(used_nodes, np.asarray(z, float)))

        # plain XML
        speed = speed_kmh / 3.6
        lon_min, lat_min = float(all_lon.min()), float(all_lat.min())
        lon_max, lat_max = float(all_lon.max()), float(all_lat.max())
        root = etree.Element("nodes")
        etree.SubElement(root, "location", netOffset=f"{offset[0]:.2f},{offset[1]:.2f}",
                         convBoundary=f"{nx_all[ids].min():.2f},{ny_all[ids].min():.2f},{nx_all[ids].max():.2f},{ny_all[ids].max():.2f}",
                         origBoundary=f"{lon_min:.6f},{lat_min:.6f},{lon_max:.6f},{lat_max:.6f}",
                         projParameter=utm.proj_parameter)
        for n in sorted(keep & set(used_nodes)):
            attrs = dict(id=f"n{n}", x=_fmt(nodes.x[n]), y=_fmt(nodes.y[n]), z=_fmt(z_of[n]))
            if n in tls:
                attrs["type"] = "traffic_light"
            etree.SubElement(root, "node", **attrs)
        nod_file = out_dir / f"{name}.nod.xml"
        _xml(nod_file, root)
        root = etree.Element("edges")
        for eid, ch in edges.items():
            two_way = ("-" + eid if not eid.startswith("-") else eid[1:]) in edges
            shape = " ".join(f"{nodes.x[n]:.2f},{nodes.y[n]:.2f},{z_of[n]:.2f}" for n in ch)
            extra = {"allow": "bus", "speed": f"{min(speed, TERMINAL_LINK_SPEED_MPS):.2f}"} if eid in bus_only else {}
            etree.SubElement(root, "edge", id=eid, **{"from": f"n{ch[0]}"}, to=f"n{ch[-1]}", numLanes=str(int(lanes)),
                             **{"speed": f"{speed:.2f}", **extra}, shape=shape, spreadType="right" if two_way else "center")
        edg_file = out_dir / f"{name}.edg.xml"
        _xml(edg_file, root)

        net_file = out_dir / f"{name}.net.xml"
        args = ["--node-files", nod_file.name, "--edge-files", edg_file.name, "--output-file", net_file.name,
                "--offset.disable-normalization", "--no-turnarounds.geometry", "false",
                "--geometry.remove", "false", "--no-warnings", "--xml-validation", "never"]
        netconvert_s = run_netconvert(args, cwd=out_dir, what="network from shapes")
        short = short_junction_roads(net_file, edges) if join_m > 0 else []
        if short and join_round == JOIN_ROUNDS:
            round_notes.add(f"{len(short)} roads between two junctions are still shorter than {MIN_ROAD_M:g} m (or "
                            f"{MIN_SIGNAL_ROAD_M:g} m between signals) after {JOIN_ROUNDS} rebuilds: expect jams there")
            break
        if not short:
            break
        lines, n_more = join_close_junctions(lines, nodes, 0.0, chains=short)
        n_joined += n_more
    notes.extend(round_notes.items)
    if n_joined:
        notes.add(f"{n_joined} junctions joined into a neighbour closer than join_m={join_m:g} m along the road or with "
                  f"less than {MIN_ROAD_M:g} m of road between them in the net ({MIN_SIGNAL_ROAD_M:g} m between signals)")

    # routes and stops on the built net
    net = load_net(net_file)
    graph = EdgeGraph(net)
    proj = NetProjection.from_net(net)
    route_of_key = {k: line_edges(seq, link_edge) for k, seq in zip(keys, lines)}
    missing = {e for r in route_of_key.values() for e in r if e not in graph.edges}
    if missing:
        raise SumoError(f"{net_file}: netconvert dropped edges {sorted(missing)[:5]} that trips drive; see its log")
    broken = {}
    for tid in trips:
        b = graph.broken_links(route_of_key[key_of[tid]])
        if b:
            broken[tid] = b
    if broken:
        raise_broken(net_file, broken, graph)
    placer = StopPlacer(feed, graph, proj, notes)
    placer.prepare(trips)
    stop_frames, trip_rows = [], []
    route_edges = {}
    for tid in trips:
        key = key_of[tid]
        route = route_of_key[key]
        route_edges[tid] = list(route)
        stop_frames.append(placer.place(tid, key, route))
        length = graph.route_length(route)
        shape_len = length_of[tid]
        trip_rows.append((tid, shape_of[tid], shape_len, length, length, length / shape_len if shape_len > 0 else np.nan,
                          len(route), "ok"))
    stops = pd.concat(stop_frames, ignore_index=True) if stop_frames else pd.DataFrame(columns=STOP_COLUMNS)
    far = stops[stops["offset_m"] > 2 * snap_m + 10.0]
    if len(far):
        notes.add(f"{len(far)} stops lie more than {2 * snap_m + 10:.0f} m from their route's lane (worst {far['offset_m'].max():.0f} m)")
    n_nodes, n_edges, stats = net_stats(net)
    build = NetworkBuild(
        net_file=net_file, route_edges=route_edges, stops=stops,
        trips=pd.DataFrame(trip_rows, columns=TRIP_COLUMNS), n_nodes=n_nodes, n_edges=n_edges,
        length_stats=stats, build_time_s=time.perf_counter() - t_start, netconvert_s=netconvert_s,
        elevation=getattr(elevation, "description", repr(elevation)), warnings=notes.items, _net=net,
    )
    notes.emit()
    return build
