"""A SUMO network from OpenStreetMap, with the GTFS trips map-matched onto it.

1. netconvert reads the OSM extract and keeps the edges open to buses or cars inside the selected
   trips' bounding box plus ``margin_m`` (``--keep-edges.in-geo-boundary``,
   ``--keep-edges.by-vclass bus,passenger``, ``--remove-edges.isolated``): the roads cars use
   around the bus routes stay, so background traffic has somewhere to go (the bus routes are
   still matched onto bus edges only, step 3). The usual OSM clean-up
   (``--geometry.remove --ramps.guess --junctions.join --roundabouts.guess``, traffic lights
   from OSM signals: ``--tls.guess-signals --tls.discard-simple --tls.join``).
2. Elevation: a :class:`~ebussim.network.elevation.GeoTiffElevation` in degrees is handed to
   netconvert (``--heightmap.geotiff``, one run); any other source is applied to the nodes and
   edge shape points of netconvert's plain-XML output, which a second run turns into the net.
   Flat: one run, noted.
3. Each distinct shape is map-matched with a hidden Markov model (Newson & Krumm 2009): the
   shape is resampled every ``sample_m``; candidates are the bus edges within ``candidate_m``
   (twice that where there are none); a candidate's score falls with its distance (sigma
   ``sigma_m``) and with the angle between the edge and the shape's heading (so the right
   carriageway of a two-way road wins); a transition's with the difference between the
   driving distance (shortest path on the net, bounded Dijkstra, U-turns penalised) and the
   distance along the shape. Viterbi gives one connected edge route in driving direction.
   Where no transition is possible (the shape leaves the net) the pieces are joined by the
   shortest path and a note says where.
4. Stops go on the bus lane of the route edge that the stop projects onto, in stop order
   (so a stop served twice on a loop lands on the right pass), at its position along the lane.

``trips.matched_length_m`` is the route's driving length from the shape's first projected point to
its last; ``length_ratio`` compares it with the shape's length.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pandas as pd
from lxml import etree

from ebussim.errors import ParameterError
from ebussim.network.build import (
    STOP_COLUMNS, TRIP_COLUMNS, EdgeGraph, NetworkBuild, Notes, StopPlacer, load_net, net_stats, raise_broken,
    run_netconvert, select_trips, stop_signatures, trip_polylines,
)
from ebussim.network.elevation import ElevationSource, GeoTiffElevation, elevation_or_flat
from ebussim.network.geo import NetProjection
from ebussim.progress import Progress

_M_PER_DEG = 111_195.0
#: Stops farther than this from their route are noted [m].
FAR_STOP_M = 50.0

#: SUMO's OSM typemap closes ``highway.service`` to buses; bus stations, malls and hospitals are
#: reached by service roads, so they are opened to buses (and coaches) here.
SERVICE_TYPE = (
    '<types>\n    <type id="highway.service" numLanes="1" speed="5.56" priority="1" oneway="false" '
    'allow="delivery pedestrian bicycle bus coach"/>\n</types>\n'
)

#: netconvert options for OSM input (besides input, output, crop and elevation).
OSM_OPTIONS = (
    "--keep-edges.by-vclass", "bus,passenger", "--remove-edges.isolated",
    "--geometry.remove", "--ramps.guess", "--junctions.join", "--roundabouts.guess",
    "--tls.guess-signals", "--tls.discard-simple", "--tls.join",
    "--output.street-names", "--no-warnings", "--xml-validation", "never",
)


# --- map matching ------------------------------------------------------------------------------


def _resample(x, y, step):
    """Points every ``step`` along a polyline (ends kept), their along-distance and heading."""
    seg = np.hypot(np.diff(x), np.diff(y))
    keep = np.r_[True, seg > 1e-6]
    x, y = x[keep], y[keep]
    seg = np.hypot(np.diff(x), np.diff(y))
    s = np.r_[0.0, np.cumsum(seg)]
    total = float(s[-1])
    n = max(int(math.ceil(total / step)), 1)
    at = np.linspace(0.0, total, n + 1)
    rx, ry = np.interp(at, s, x), np.interp(at, s, y)
    # heading: direction of the shape over +-step/2 around each point
    a0, a1 = np.clip(at - step / 2, 0, total), np.clip(at + step / 2, 0, total)
    hx = np.interp(a1, s, x) - np.interp(a0, s, x)
    hy = np.interp(a1, s, y) - np.interp(a0, s, y)
    return rx, ry, at, np.arctan2(hy, hx), total


class MapMatcher:
    """HMM map matching of polylines (net coordinates) onto an :class:`EdgeGraph`."""

    def __init__(self, graph: EdgeGraph, *, candidate_m=30.0, sample_m=25.0, sigma_m=10.0,
                 heading_sigma_deg=45.0, beta_m=15.0, uturn_penalty_m=50.0, max_candidates=8, max_gap_m=500.0):
        from scipy.spatial import cKDTree

        self.g = graph
        self.candidate_m = float(candidate_m)
        self.sample_m = float(sample_m)
        self.sigma = float(sigma_m)
        self.hsigma = math.radians(heading_sigma_deg)
        self.beta = float(beta_m)
        self.uturn = float(uturn_penalty_m)
        self.k = int(max_candidates)
        self.max_gap_m = float(max_gap_m)
        # a shape that steps back this little along an edge (digitising noise) stays in place
        self.back_tol_m = 10.0
        self.edge_ids = list(graph.edges)
        x1, y1, x2, y2, eidx, off, scale = [], [], [], [], [], [], []
        for i, eid in enumerate(self.edge_ids):
            e = graph.edges[eid]
            shp = np.asarray(e.getShape(), dtype=float)[:, :2]
            ln = np.hypot(*np.diff(shp, axis=0).T)
            tot = float(ln.sum())
            x1.append(shp[:-1, 0]); y1.append(shp[:-1, 1]); x2.append(shp[1:, 0]); y2.append(shp[1:, 1])
            eidx.append(np.full(len(ln), i))
            off.append(np.r_[0.0, np.cumsum(ln)[:-1]])
            scale.append(np.full(len(ln), graph.length[eid] / tot if tot > 0 else 1.0))
        self.x1, self.y1 = np.concatenate(x1), np.concatenate(y1)
        self.x2, self.y2 = np.concatenate(x2), np.concatenate(y2)
        self.seg_edge, self.seg_off, self.seg_scale = np.concatenate(eidx), np.concatenate(off), np.concatenate(scale)
        self.seg_len = np.hypot(self.x2 - self.x1, self.y2 - self.y1)
        self.seg_head = np.arctan2(self.y2 - self.y1, self.x2 - self.x1)
        # sample points along segments (every 10 m) index the segments
        pts, owner = [], []
        for k in range(len(self.x1)):
            n = max(int(math.ceil(self.seg_len[k] / 10.0)), 1)
            f = (np.arange(n) + 0.5) / n
            pts.append(np.column_stack([self.x1[k] + f * (self.x2[k] - self.x1[k]), self.y1[k] + f * (self.y2[k] - self.y1[k])]))
            owner.append(np.full(n, k))
        self.tree = cKDTree(np.concatenate(pts))
        self.owner = np.concatenate(owner)
        self._cache = {}

    def candidates(self, x, y, heading, radius):
        """Per edge the nearest point within ``radius``: list of (edge, pos_m, dist_m, log_emission)."""
        near = self.tree.query_ball_point((x, y), radius + 6.0)
        if not near:
            return []
        segs = np.unique(self.owner[near])
        ax, ay = self.x1[segs], self.y1[segs]
        ux, uy = self.x2[segs] - ax, self.y2[segs] - ay
        l2 = np.maximum(ux * ux + uy * uy, 1e-12)
        t = np.clip(((x - ax) * ux + (y - ay) * uy) / l2, 0.0, 1.0)
        d = np.hypot(ax + t * ux - x, ay + t * uy - y)
        ok = d <= radius
        best = {}
        for k, tt, dd in zip(segs[ok], t[ok], d[ok]):
            e = int(self.seg_edge[k])
            dh = abs((self.seg_head[k] - heading + math.pi) % (2 * math.pi) - math.pi)
            score = -0.5 * (dd / self.sigma) ** 2 - 0.5 * (dh / self.hsigma) ** 2
            if e not in best or score > best[e][3]:
                pos = (self.seg_off[k] + tt * self.seg_len[k]) * self.seg_scale[k]
                best[e] = (e, float(pos), float(dd), float(score))
        return sorted(best.values(), key=lambda c: -c[3])[: self.k]

    def _search(self, e, bound):
        hit = self._cache.get(e)
        if hit is None or hit[0] < bound:
            cost, pred = self.g.search(self.edge_ids[e], bound, self.uturn)
            hit = (bound, cost, pred)
            self._cache[e] = hit
        return hit

    def _drive(self, a, b, bound):
        """Driving distance from candidate a to candidate b (inf when beyond ``bound``)."""
        ea, pa = a[0], a[1]
        eb, pb = b[0], b[1]
        if ea == eb and pb >= pa - self.back_tol_m:
            return max(pb - pa, 0.0)
        la = self.g.length[self.edge_ids[ea]]
        _, cost, _ = self._search(ea, bound)
        c = cost.get(self.edge_ids[eb])
        if c is None:
            return math.inf
        return (la - pa) + c + pb

    def _path(self, a, b, bound):
        """Edge ids after a's edge up to and including b's edge (empty when b is on a's edge ahead)."""
        ea, eb = a[0], b[0]
        if ea == eb and b[1] >= a[1] - self.back_tol_m:
            return []
        _, _, pred = self._search(ea, bound)
        target = self.edge_ids[eb]
        start = self.edge_ids[ea]
        path = [target]
        e = pred[target]
        while e != start:
            path.append(e)
            e = pred[e]
        return path[::-1]

    def match(self, x, y):
        """Match one polyline. Returns dict: route, start_pos, end_pos, breaks, skipped, n_samples."""
        rx, ry, at, head, total = _resample(np.asarray(x, float), np.asarray(y, float), self.sample_m)
        steps = []  # (along_m, candidates)
        skipped = 0
        for k in range(len(rx)):
            c = self.candidates(rx[k], ry[k], head[k], self.candidate_m)
            if not c:
                c = self.candidates(rx[k], ry[k], head[k], 2.0 * self.candidate_m)
            if c:
                steps.append((at[k], c))
            else:
                skipped += 1
        if not steps:
            return None
        # Viterbi. A point no candidate of the last kept point can reach is dropped; after
        # more than max_gap_m of dropped shape the chain restarts (joined later by a shortest path).
        pieces = []
        kept = [0]
        backs = [None]
        score = np.array([c[3] for c in steps[0][1]])
        dropped = 0
        for i in range(1, len(steps)):
            last = kept[-1]
            ds = steps[i][0] - steps[last][0]
            bound = 3.0 * ds + 150.0
            prev, cur = steps[last][1], steps[i][1]
            new = np.full(len(cur), -np.inf)
            arg = np.full(len(cur), -1)
            for jb, b in enumerate(cur):
                for ja, a in enumerate(prev):
                    rd = self._drive(a, b, bound)
                    if not np.isfinite(rd):
                        continue
                    v = score[ja] - abs(rd - ds) / self.beta + b[3]
                    if v > new[jb]:
                        new[jb], arg[jb] = v, ja
            if np.isfinite(new).any():
                kept.append(i)
                backs.append(arg)
                score = new
            elif ds <= self.max_gap_m:
                dropped += 1
            else:
                pieces.append((kept, backs, score))
                kept, backs = [i], [None]
                score = np.array([c[3] for c in cur])
        pieces.append((kept, backs, score))
        chosen = []
        for kp, bk, sc in pieces:
            j = int(np.argmax(sc))
            seq = [j]
            for i in range(len(kp) - 1, 0, -1):
                j = int(bk[i][j])
                seq.append(j)
            seq = seq[::-1]
            chosen.append([steps[kp[i]][1][seq[i]] for i in range(len(kp))])
        starts = [steps[kp[0]][0] for kp, _, _ in pieces]
        route = []
        breaks = []
        for p, cands in enumerate(chosen):
            if p == 0:
                route.append(self.edge_ids[cands[0][0]])
            else:
                a = chosen[p - 1][-1]
                gap = self.g.shortest_path(self.edge_ids[a[0]], self.edge_ids[cands[0][0]], max_cost=20_000.0)
                breaks.append((float(starts[p]), gap is not None))
                if gap is None:
                    return {"route": None, "breaks": breaks, "skipped": skipped, "dropped": dropped, "n_samples": len(rx),
                            "total": total}
                if cands[0][0] == a[0] and cands[0][1] >= a[1] - self.back_tol_m:
                    pass
                else:
                    route.extend(gap + [self.edge_ids[cands[0][0]]])
            for a, b in zip(cands[:-1], cands[1:]):
                bound = max(3.0 * self.sample_m + 150.0, self._cache.get(a[0], (0,))[0])
                route.extend(self._path(a, b, bound))
        return {
            "route": route, "start_pos": chosen[0][0][1], "end_pos": chosen[-1][-1][1],
            "breaks": breaks, "skipped": skipped, "dropped": dropped, "n_samples": len(rx), "total": total,
            "chosen": [(float(steps[kp[i]][0]), self.edge_ids[c[0]], c[1], c[2])
                       for (kp, _, _), cands in zip(pieces, chosen) for i, c in enumerate(cands)],
        }


# --- elevation on plain XML --------------------------------------------------------------------


def _apply_elevation(prefix: Path, elevation: ElevationSource, notes: Notes):
    """Set z on the plain nodes and edge shape points written by netconvert."""
    nod = Path(str(prefix) + ".nod.xml")
    edg = Path(str(prefix) + ".edg.xml")
    ntree = etree.parse(str(nod))
    loc = ntree.getroot().find("location")
    fake = type("N", (), {"_location": dict(loc.attrib)})()
    proj = NetProjection.from_net(fake)
    nodes = ntree.getroot().findall("node")
    x = np.array([float(n.get("x")) for n in nodes])
    y = np.array([float(n.get("y")) for n in nodes])
    z, z_notes = elevation.sample(*proj.to_lonlat(x, y))
    notes.extend(z_notes)
    for n, zi in zip(nodes, z):
        n.set("z", f"{zi:.2f}")
    ntree.write(str(nod), xml_declaration=True, encoding="UTF-8")
    etree_ = etree.parse(str(edg))
    shaped = [e for e in etree_.getroot().iter("edge") if e.get("shape")]
    pts = [[tuple(float(v) for v in p.split(",")[:2]) for p in e.get("shape").split()] for e in shaped]
    if pts:
        flat = np.array([p for ps in pts for p in ps])
        zz, z_notes = elevation.sample(*proj.to_lonlat(flat[:, 0], flat[:, 1]))
        notes.extend(z_notes)
        k = 0
        for e, ps in zip(shaped, pts):
            e.set("shape", " ".join(f"{px:.2f},{py:.2f},{zz[k + i]:.2f}" for i, (px, py) in enumerate(ps)))
            k += len(ps)
    etree_.write(str(edg), xml_declaration=True, encoding="UTF-8")


def _bbox(polys, stops_lonlat, margin_m):
    lon = np.concatenate([p[0] for p in polys] + [stops_lonlat[0]])
    lat = np.concatenate([p[1] for p in polys] + [stops_lonlat[1]])
    lat_c = 0.5 * (lat.min() + lat.max())
    dlat = margin_m / _M_PER_DEG
    dlon = margin_m / (_M_PER_DEG * max(math.cos(math.radians(lat_c)), 0.05))
    return (float(lon.min() - dlon), float(lat.min() - dlat), float(lon.max() + dlon), float(lat.max() + dlat))


def network_from_osm(
    osm_file,
    feed,
    out_dir,
    *,
    trip_ids=None,
    margin_m: float = 500.0,
    elevation: ElevationSource | None = None,
    name: str = "osm",
    candidate_m: float = 30.0,
    sample_m: float = 25.0,
) -> NetworkBuild:
    """Build a SUMO network from an OSM extract around the trips and map the trips onto it.

    Parameters
    ----------
    osm_file : ``.osm``/``.osm.xml`` (optionally ``.gz``) extract covering the trips.
    feed : ebussim.gtfs.Feed.
    out_dir : output directory (created); the net is ``<name>.net.xml``.
    trip_ids : trips to map (default: all); the crop is their bounding box (shapes and stops).
    margin_m : added around that box [m].
    elevation : node heights (default flat, noted); a GeoTIFF goes to netconvert directly.
    candidate_m, sample_m : map matching: search radius for candidate edges and the spacing of
        the shape's resampled points [m].

    Returns
    -------
    NetworkBuild : ``trips.status`` is ``"ok"`` or why the trip could not be matched;
        unmatched trips have no ``route_edges`` and no stops.
    """
    t_start = time.perf_counter()
    osm_file = Path(osm_file)
    if not osm_file.is_file():
        raise ParameterError(f"{osm_file}: OSM file not found")
    if not (np.isfinite(margin_m) and 0.0 <= margin_m <= 20_000.0):
        raise ParameterError(f"margin_m={margin_m!r}: give 0..20000 m")
    if not (5.0 <= candidate_m <= 200.0) or not (5.0 <= sample_m <= 200.0):
        raise ParameterError(f"candidate_m={candidate_m!r}, sample_m={sample_m!r}: give 5..200 m each")
    elevation = elevation_or_flat(elevation)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    notes = Notes()
    trips = select_trips(feed, trip_ids)
    key_of, poly, shape_of, length_of = trip_polylines(feed, trips, notes)
    sigs = stop_signatures(feed, trips)
    stop_ids = {s for ids, _ in sigs.values() for s in ids}
    used = feed.stops[feed.stops["stop_id"].isin(stop_ids)]
    bbox = _bbox(list(poly.values()), (used["lon_deg"].to_numpy(float), used["lat_deg"].to_numpy(float)), margin_m)

    net_file = out_dir / f"{name}.net.xml"
    from ebussim.sumo import sumo_home

    typ = out_dir / f"{name}.bus.typ.xml"
    typ.write_text(SERVICE_TYPE)
    default_types = sumo_home() / "data" / "typemap" / "osmNetconvert.typ.xml"
    type_files = f"{default_types},{typ.name}" if default_types.is_file() else typ.name
    base = ["--type-files", type_files, "--osm-files", str(osm_file.resolve()), "--keep-edges.in-geo-boundary", ",".join(f"{v:.6f}" for v in bbox),
            *OSM_OPTIONS]
    netconvert_s = 0.0
    if elevation.is_flat:
        notes.extend(elevation.sample(np.zeros(1), np.zeros(1))[1])
        netconvert_s += run_netconvert(base + ["--output-file", net_file.name], cwd=out_dir, what="OSM import and crop")
    elif isinstance(elevation, GeoTiffElevation) and elevation.netconvert_args:
        netconvert_s += run_netconvert(base + list(elevation.netconvert_args) + ["--output-file", net_file.name], cwd=out_dir,
                                       what="OSM import and crop, heights from the GeoTIFF")
    else:
        prefix = out_dir / f"{name}.plain"
        netconvert_s += run_netconvert(base + ["--plain-output-prefix", prefix.name], cwd=out_dir,
                                       what="OSM import and crop (plain XML)")
        with Progress("elevation", note=getattr(elevation, "description", type(elevation).__name__)):
            _apply_elevation(prefix, elevation, notes)
        p = prefix.name
        args = ["--node-files", p + ".nod.xml", "--edge-files", p + ".edg.xml", "--connection-files", p + ".con.xml",
                "--offset.disable-normalization", "--output-file", net_file.name, "--no-warnings", "--xml-validation", "never"]
        if (out_dir / (p + ".tll.xml")).is_file():
            args += ["--tllogic-files", p + ".tll.xml"]
        if (out_dir / (p + ".typ.xml")).is_file():
            args += ["--type-files", p + ".typ.xml"]
        netconvert_s += run_netconvert(args, cwd=out_dir, what="network with heights")

    net = load_net(net_file)
    graph = EdgeGraph(net)
    if not graph.edges:
        raise ParameterError(f"{osm_file}: no bus edges inside {bbox}; does the extract cover the feed?")
    proj = NetProjection.from_net(net)
    matcher = MapMatcher(graph, candidate_m=candidate_m, sample_m=sample_m)
    results = {}
    with Progress("map matching", total=len(poly), unit="shapes") as bar:
        for i, (key, (lon, lat)) in enumerate(poly.items()):
            x, y = proj.to_xy(lon, lat)
            results[key] = matcher.match(np.asarray(x), np.asarray(y))
            bar.update(i + 1)
    for key, res in results.items():
        label = f"shape {key[1]!r}" if key[0] == "shape" else f"stop sequence {key[1][0]!r}..{key[1][-1]!r}"
        if res is None:
            notes.add(f"{label}: no bus edge within {2 * candidate_m:.0f} m of any of its points; not matched")
            continue
        if res["dropped"]:
            notes.add(f"{label}: {res['dropped']} of {res['n_samples']} resampled points could not be reached from the "
                      "previous one on the net and were left out of the matching")
        if res["skipped"]:
            notes.add(f"{label}: {res['skipped']} of {res['n_samples']} resampled points have no bus edge within "
                      f"{2 * candidate_m:.0f} m (off the map or on a road buses may not use)")
        for at, ok in res["breaks"]:
            notes.add(f"{label}: map matching broke {at:.0f} m along the shape"
                      + (" and was bridged by the shortest path" if ok else "; no path joins the pieces, not matched"))
    route_edges, stop_frames, trip_rows, broken = {}, [], [], {}
    placer = StopPlacer(feed, graph, proj, notes)
    placer.prepare(trips)
    with Progress("stop placement", total=len(trips), unit="trips") as bar:
        for n_done, tid in enumerate(trips):
            bar.update(n_done)
            key = key_of[tid]
            res = results[key]
            shape_len = length_of[tid]
            if res is None or res["route"] is None:
                trip_rows.append((tid, shape_of[tid], shape_len, np.nan, np.nan, np.nan, 0, "not matched"))
                continue
            route = res["route"]
            b = graph.broken_links(route)
            if b:
                broken[tid] = b
                continue
            length = graph.route_length(route)
            matched = length - res["start_pos"] - (graph.length[route[-1]] - res["end_pos"])
            route_edges[tid] = list(route)
            stop_frames.append(placer.place(tid, key, route))
            trip_rows.append((tid, shape_of[tid], shape_len, length, matched, matched / shape_len if shape_len > 0 else np.nan,
                              len(route), "ok"))
        bar.update(len(trips))
    if broken:
        raise_broken(net_file, broken, graph)
    trips_df = pd.DataFrame(trip_rows, columns=TRIP_COLUMNS)
    off = trips_df[(trips_df["status"] == "ok") & ((trips_df["length_ratio"] - 1.0).abs() > 0.05)]
    if len(off):
        notes.add(f"{len(off)} trips' matched route length differs from the shape's by more than 5 % "
                  f"(ratios {off['length_ratio'].min():.2f}..{off['length_ratio'].max():.2f}): check trips.length_ratio")
    stops = pd.concat(stop_frames, ignore_index=True) if stop_frames else pd.DataFrame(columns=STOP_COLUMNS)
    far = stops[stops["offset_m"] > FAR_STOP_M]
    if len(far):
        worst = far.loc[far["offset_m"].idxmax()]
        notes.add(
            f"{far['stop_id'].nunique()} stops lie more than {FAR_STOP_M:.0f} m from their trip's route (worst: stop "
            f"{worst['stop_id']!r}, {worst['offset_m']:.0f} m): the shape serves them off the mapped bus roads "
            "(parking lots, bus stations); SUMO places them at the nearest point of the route"
        )
    n_nodes, n_edges, stats = net_stats(net)
    build = NetworkBuild(
        net_file=net_file, route_edges=route_edges, stops=stops, trips=trips_df, n_nodes=n_nodes, n_edges=n_edges,
        length_stats=stats, build_time_s=time.perf_counter() - t_start, netconvert_s=netconvert_s,
        elevation=getattr(elevation, "description", repr(elevation)), warnings=notes.items, _net=net,
    )
    notes.emit()
    return build
