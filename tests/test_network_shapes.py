"""SUMO networks from GTFS shapes: Israel route 2126, Terre Haute's hub, and a synthetic cross."""

import itertools
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from ebussim.errors import GtfsError, ParameterError
from ebussim.gtfs import read_feed
from ebussim.network import NetProjection, Utm, network_from_shapes
from ebussim.network.build import EdgeGraph, check_loads

DATA = Path(__file__).resolve().parent / "data" / "gtfs"
ISRAEL = DATA / "israel_route_2126"
TERRE_HAUTE = DATA / "terre-haute-gtfs.zip"
ISRAEL_TRIP = "435227_230218"
M_PER_DEG = 111_195.0


def quiet(f, *a, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return f(*a, **kw)


def local_to_lonlat(x, y, lon0=34.80, lat0=32.0):
    return lon0 + np.asarray(x) / (M_PER_DEG * math.cos(math.radians(lat0))), lat0 + np.asarray(y) / M_PER_DEG


def write_feed(folder: Path, lines: dict, lon0=34.80, lat0=32.0):
    """A minimal GTFS feed: ``lines`` maps a route id to (shape points [(x, y) m], stop point indices)."""
    folder.mkdir(parents=True, exist_ok=True)
    stops, shapes, trips, times = [], [], [], []
    for r, (pts, stop_idx) in lines.items():
        lon, lat = local_to_lonlat([p[0] for p in pts], [p[1] for p in pts], lon0, lat0)
        for k, (lo, la) in enumerate(zip(lon, lat)):
            shapes.append(f"s{r},{la:.7f},{lo:.7f},{k + 1}")
        trips.append(f"{r},svc,t{r},s{r}")
        for seq, i in enumerate(stop_idx):
            stops.append(f"{r}_{seq},{r} stop {seq},{lat[i]:.7f},{lon[i]:.7f}")
            t = 6 * 3600 + 60 * seq
            hms = f"{t // 3600:02d}:{t % 3600 // 60:02d}:00"
            times.append(f"t{r},{hms},{hms},{r}_{seq},{seq + 1}")
    files = {
        "agency.txt": ["agency_id,agency_name,agency_url,agency_timezone", "a,A,https://example.org,UTC"],
        "routes.txt": ["route_id,agency_id,route_short_name,route_type"] + [f"{r},a,{r},3" for r in lines],
        "calendar.txt": ["service_id,monday,tuesday,wednesday,thursday,friday,saturday,sunday,start_date,end_date",
                         "svc,1,1,1,1,1,1,1,20240101,20241231"],
        "stops.txt": ["stop_id,stop_name,stop_lat,stop_lon"] + stops,
        "trips.txt": ["route_id,service_id,trip_id,shape_id"] + trips,
        "stop_times.txt": ["trip_id,arrival_time,departure_time,stop_id,stop_sequence"] + times,
        "shapes.txt": ["shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence"] + shapes,
    }
    for name, rows in files.items():
        (folder / name).write_text("\n".join(rows) + "\n")
    return folder


def check_route(build, trip_id):
    """The trip's route is connected for buses; its stops lie on it, in order, within their lanes."""
    graph = EdgeGraph(build.net())
    route = build.route_edges[trip_id]
    assert route and graph.broken_links(route) == []
    st = build.stops[build.stops["trip_id"] == trip_id]
    assert len(st) > 0
    assert np.all(np.diff(st["route_index"].to_numpy()) >= 0)
    assert np.all(np.diff(st["distance_m"].to_numpy()) >= -1e-9)
    for row in st.itertuples():
        assert row.edge_id == route[row.route_index]
        assert row.lane_id.startswith(row.edge_id + "_")
        assert 0.0 <= row.pos_m <= graph.length[row.edge_id] + 1e-6
    return graph, route, st


# --- Israel route 2126 -------------------------------------------------------------------------


@pytest.fixture(scope="module")
def israel():
    return read_feed(ISRAEL)


@pytest.fixture(scope="module")
def israel_build(israel, tmp_path_factory):
    return quiet(network_from_shapes, israel, tmp_path_factory.mktemp("israel"), name="israel")


def test_israel_route_is_connected_and_as_long_as_the_shape(israel, israel_build):
    graph, route, st = check_route(israel_build, ISRAEL_TRIP)
    shape_m = israel.trip_shape_length_m(ISRAEL_TRIP)
    assert abs(graph.route_length(route) / shape_m - 1.0) < 0.01
    row = israel_build.trips.set_index("trip_id").loc[ISRAEL_TRIP]
    assert row["status"] == "ok" and abs(row["length_ratio"] - 1.0) < 0.01
    # every stop, in order, about where the feed puts it along the shape
    assert list(st["stop_id"]) == list(israel.trip_stops(ISRAEL_TRIP)["stop_id"])
    along = quiet(israel.trip_stops, ISRAEL_TRIP)["distance_m"].to_numpy()
    assert np.max(np.abs(st["distance_m"].to_numpy() - along)) < 50.0
    assert st["offset_m"].max() < 15.0


def test_israel_net_loads_in_sumolib_and_sumo_and_carries_the_projection(israel, israel_build):
    net = israel_build.net()
    assert israel_build.n_edges == len(net.getEdges(withInternal=False)) >= 2
    assert israel_build.n_nodes >= 2 and israel_build.length_stats["total_m"] > 5000
    assert all(net.hasEdge(e) for r in israel_build.route_edges.values() for e in r)
    check_loads(israel_build.net_file)  # sumo -n net --end 1
    proj = NetProjection.from_net(net)
    assert proj.utm == Utm(36, False)
    lat, lon = israel.shapes["lat_deg"].to_numpy(), israel.shapes["lon_deg"].to_numpy()
    x, y = proj.to_xy(lon, lat)
    xmin, ymin, xmax, ymax = net.getBoundary()
    assert xmin - 20 <= x.min() and x.max() <= xmax + 20 and ymin - 20 <= y.min() and y.max() <= ymax + 20
    sx, sy = net.convertLonLat2XY(float(lon[0]), float(lat[0]))  # sumolib's own conversion (pyproj, a dependency)
    assert math.hypot(sx - x[0], sy - y[0]) < 0.01


def test_flat_network_is_noted(israel, tmp_path):
    with pytest.warns(UserWarning, match="the network is flat"):
        build = network_from_shapes(israel, tmp_path, trip_ids=[ISRAEL_TRIP], tls_guess=False)
    assert any("flat" in w for w in build.warnings)
    assert list(build.route_edges) == [ISRAEL_TRIP]


def test_bad_inputs_are_refused(israel, tmp_path):
    with pytest.raises(GtfsError, match="trip_ids not in trips.txt"):
        network_from_shapes(israel, tmp_path, trip_ids=["nope"])
    with pytest.raises(ParameterError, match="lanes"):
        network_from_shapes(israel, tmp_path, lanes=0)
    with pytest.raises(ParameterError, match="snap_m"):
        network_from_shapes(israel, tmp_path, snap_m=0.0)
    with pytest.raises(ParameterError, match="elevation"):
        network_from_shapes(israel, tmp_path, elevation=lambda lat, lon: 0.0)


# --- Terre Haute: loops from a hub -------------------------------------------------------------


@pytest.fixture(scope="module")
def terre_haute():
    return quiet(read_feed, TERRE_HAUTE)


@pytest.fixture(scope="module")
def th_build(terre_haute, tmp_path_factory):
    return quiet(network_from_shapes, terre_haute, tmp_path_factory.mktemp("terre_haute"))


def _one_trip_per_shape(feed):
    return dict(feed.trips.drop_duplicates("shape_id")[["shape_id", "trip_id"]].itertuples(index=False))


def test_terre_haute_every_trip_is_mapped_and_lines_connect_at_the_hub(terre_haute, th_build):
    trips = th_build.trips
    assert (trips["status"] == "ok").all() and len(trips) == len(terre_haute.trips)
    assert ((trips["length_ratio"] - 1.0).abs() < 0.01).all()
    graph = EdgeGraph(th_build.net())
    by_route = terre_haute.trips.drop_duplicates("route_id")[["route_id", "trip_id"]].to_numpy()
    (ra, ta), (rb, tb) = by_route[0], by_route[1]
    assert ra != rb
    a, b = th_build.route_edges[ta], th_build.route_edges[tb]
    # from the end of one route's trip onto another route's first edge, and back
    assert graph.shortest_path(a[-1], b[0]) is not None
    assert graph.shortest_path(b[-1], a[0]) is not None
    # lines leaving the same hub share their first stretch of road: every line shares edges with another
    edges = {t: set(r) for t, r in th_build.route_edges.items()}
    for t, e in list(edges.items())[:20]:
        assert any(e & other for u, other in edges.items() if u != t)
    for t in _one_trip_per_shape(terre_haute).values():
        check_route(th_build, t)


def _crossings(a, b, min_angle_deg=45.0):
    """Proper crossings of two polylines (net xy) at more than min_angle."""
    out = []
    bx, by = b
    q = np.column_stack([bx[:-1], by[:-1]])
    s = np.column_stack([np.diff(bx), np.diff(by)])
    for i in range(len(a[0]) - 1):
        p = np.array([a[0][i], a[1][i]])
        r = np.array([a[0][i + 1] - p[0], a[1][i + 1] - p[1]])
        den = r[0] * s[:, 1] - r[1] * s[:, 0]
        with np.errstate(all="ignore"):
            t = ((q[:, 0] - p[0]) * s[:, 1] - (q[:, 1] - p[1]) * s[:, 0]) / den
            u = ((q[:, 0] - p[0]) * r[1] - (q[:, 1] - p[1]) * r[0]) / den
        for j in np.flatnonzero((t > 0) & (t < 1) & (u > 0) & (u < 1)):
            ang = abs(math.degrees(math.atan2(r[0] * s[j, 1] - r[1] * s[j, 0], r[0] * s[j, 0] + r[1] * s[j, 1])))
            if min(ang, 180.0 - ang) >= min_angle_deg:
                out.append(p + t[j] * r)
    return out


def _met_near(net, route, point, r=20.0):
    """Junctions and roads (edge ids without the direction sign) of a route within r of a point."""
    found = set()
    for eid in route:
        e = net.getEdge(eid)
        for n in (e.getFromNode(), e.getToNode()):
            if math.hypot(n.getCoord()[0] - point[0], n.getCoord()[1] - point[1]) < r:
                found.add(("node", n.getID()))
        shp = np.asarray(e.getShape())
        ax, ay, ux, uy = shp[:-1, 0], shp[:-1, 1], np.diff(shp[:, 0]), np.diff(shp[:, 1])
        t = np.clip(((point[0] - ax) * ux + (point[1] - ay) * uy) / np.maximum(ux * ux + uy * uy, 1e-9), 0, 1)
        if np.min(np.hypot(ax + t * ux - point[0], ay + t * uy - point[1])) < r:
            found.add(("road", eid.lstrip("-")))
    return found


def test_terre_haute_crossing_shapes_meet_at_a_shared_node_or_road(terre_haute, th_build):
    net = th_build.net()
    proj = NetProjection.from_net(net)
    per_shape = _one_trip_per_shape(terre_haute)
    polys = {}
    for s in per_shape:
        pts = terre_haute.shapes[terre_haute.shapes["shape_id"] == s]
        x, y = proj.to_xy(pts["lon_deg"].to_numpy(), pts["lat_deg"].to_numpy())
        polys[s] = (np.asarray(x), np.asarray(y))
    n = 0
    for sa, sb in itertools.combinations(sorted(polys), 2):
        for p in _crossings(polys[sa], polys[sb]):
            n += 1
            a = _met_near(net, th_build.route_edges[per_shape[sa]], p)
            b = _met_near(net, th_build.route_edges[per_shape[sb]], p)
            assert a & b, f"shapes {sa} and {sb} cross at {proj.to_lonlat(*p)} but share no junction or road there"
    assert n > 50  # measured: 197 crossings of the 12 shapes


# --- synthetic: a cross and a shared stretch ---------------------------------------------------


@pytest.fixture(scope="module")
def cross(tmp_path_factory):
    """A: west -> east, 2 km, points every 40 m. B: south -> north crossing A at x = 1000 (no shared
    point). C: east -> west on A's road from x = 1600 to x = 400 with points 3 m off A's line at
    other places, then north."""
    a = [(x, 0.0) for x in np.arange(0.0, 2001.0, 40.0)]
    b = [(1000.0 + 7.0, y) for y in np.arange(-1000.0, 1001.0, 45.0)]
    c = [(x, 3.0) for x in np.arange(1610.0, 399.0, -55.0)] + [(400.0 - 2.0, y) for y in np.arange(60.0, 800.0, 60.0)]
    folder = write_feed(tmp_path_factory.mktemp("cross") / "feed", {
        "A": (a, [0, 10, 25, 40, len(a) - 1]), "B": (b, [0, 10, len(b) - 1]), "C": (c, [0, 5, 15, len(c) - 1]),
    })
    feed = read_feed(folder)
    return feed, quiet(network_from_shapes, feed, tmp_path_factory.mktemp("cross_net"))


def test_crossing_lines_share_a_signalled_node_and_connect(cross):
    feed, build = cross
    net = build.net()
    for t in ("tA", "tB", "tC"):
        check_route(build, t)
    to_nodes = {t: {net.getEdge(e).getToNode().getID() for e in build.route_edges[t]} for t in ("tA", "tB")}
    common = to_nodes["tA"] & to_nodes["tB"]
    assert len(common) == 1
    node = net.getNode(common.pop())
    x, y = node.getCoord()
    lon, lat = NetProjection.from_net(net).to_lonlat(x, y)
    ex, ey = local_to_lonlat(1000.0 + 7.0, 0.0)
    assert math.hypot((lon - ex) * M_PER_DEG * math.cos(math.radians(32.0)), (lat - ey) * M_PER_DEG) < 12.0
    assert node.getType() == "traffic_light"  # a crossing with four arms
    graph = EdgeGraph(net)
    assert graph.shortest_path(build.route_edges["tA"][0], build.route_edges["tB"][-1]) is not None
    assert graph.shortest_path(build.route_edges["tB"][0], build.route_edges["tA"][-1]) is not None


def test_shared_stretch_in_opposite_direction_becomes_a_two_way_road(cross):
    feed, build = cross
    net = build.net()
    a, c = build.route_edges["tA"], build.route_edges["tC"]
    # C drives A's road backwards: its edges are the reverse edges of A's (same junctions, other way)
    pairs = [(e, "-" + e if not e.startswith("-") else e[1:]) for e in a]
    shared = [rev for e, rev in pairs if rev in c]
    assert shared
    shared_m = sum(net.getEdge(e).getLength() for e in shared)
    assert 1000.0 < shared_m < 1300.0  # C runs 1200 m along A
    for e in shared:
        fwd = net.getEdge(e.lstrip("-") if e.startswith("-") else "-" + e)
        assert net.getEdge(e).getFromNode() == fwd.getToNode() and net.getEdge(e).getToNode() == fwd.getFromNode()


def test_traffic_lights_at_chosen_positions_only(cross, tmp_path):
    feed, _ = cross
    lon, lat = local_to_lonlat(400.0, 5.0)  # where C leaves A's road to the north
    far = local_to_lonlat(5000.0, 5000.0)
    build = quiet(network_from_shapes, feed, tmp_path, tls_guess=False, tls_nodes=[(lon, lat), far])
    net = build.net()
    signals = [n for n in net.getNodes() if n.getType() == "traffic_light"]
    assert len(signals) == 1
    x, y = NetProjection.from_net(net).to_xy(lon, lat)
    assert math.hypot(signals[0].getCoord()[0] - x, signals[0].getCoord()[1] - y) < 15.0
    assert any("no junction within 30 m" in w for w in build.warnings)
    with pytest.raises(ParameterError, match="not a junction"):
        network_from_shapes(feed, tmp_path, tls_nodes=["n999999"])


# --- junctions closer than a car -----------------------------------------------------------------


def _graph(points):
    from ebussim.network.shapes import _Nodes

    nodes = _Nodes(cell=8.0)
    for x, y in points:
        nodes.add(x, y)
    return nodes


def test_junctions_closer_than_join_m_along_the_road_become_one():
    from ebussim.network.shapes import join_close_junctions

    # a main road 0-1-2-3-4 (x = 0, 100, 112, 142, 300), side roads north at 1, south at 2 (12 m
    # apart: a staggered crossing) and north at 3 (30 m from 2: a junction of its own)
    nodes = _graph([(0, 0), (100, 0), (112, 0), (142, 0), (300, 0), (100, 200), (112, -200), (142, 200)])
    lines = [[0, 1, 2, 3, 4], [5, 1], [2, 6], [7, 3]]
    joined, n = join_close_junctions(lines, nodes, 20.0)
    assert n == 1
    m = joined[0][1]
    assert joined[0] == [0, m, 3, 4] and joined[1] == [5, m] and joined[2] == [m, 6] and joined[3] == [7, 3]
    assert (nodes.x[m], nodes.y[m]) == (106.0, 0.0)  # the centroid
    same, n0 = join_close_junctions(lines, nodes, 0.0)
    assert n0 == 0 and same == lines
    # a pass-through point between two junctions is joined with them; a chain given is joined too
    nodes = _graph([(0, 0), (100, 0), (106, 0), (112, 0), (300, 0), (100, 200), (112, -200)])
    joined, n = join_close_junctions([[0, 1, 2, 3, 4], [5, 1], [3, 6]], nodes, 20.0)
    assert n == 2 and len(joined[0]) == 3
    joined, n = join_close_junctions([[0, 1, 2, 3, 4], [5, 1], [3, 6]], nodes, 0.0, chains=[[1, 2, 3]])
    assert n == 2 and len(joined[0]) == 3


@pytest.fixture(scope="module")
def staggered(tmp_path_factory):
    """A main road crossed by two roads 13 m apart (each drawn by its own shape)."""
    main = [(x, 0.0) for x in np.arange(0.0, 1201.0, 50.0)]
    north = [(600.0, y) for y in np.arange(600.0, -601.0, -50.0)]
    south = [(613.0, y) for y in np.arange(-600.0, 601.0, 50.0)]
    folder = write_feed(tmp_path_factory.mktemp("staggered") / "feed", {
        "M": (main, [0, 10, len(main) - 1]), "N": (north, [0, 5, len(north) - 1]), "S": (south, [0, 5, len(south) - 1]),
    })
    return read_feed(folder)


def _short_roads(net, limit_m):
    return [e.getID() for e in net.getEdges()
            if e.getFunction() != "internal" and e.getLength() < limit_m and len(e.getFromNode().getNeighboringNodes()) >= 3
            and len(e.getToNode().getNeighboringNodes()) >= 3]


def test_no_road_between_junctions_shorter_than_a_car(staggered, tmp_path):
    from ebussim.network.shapes import MIN_ROAD_M

    apart = quiet(network_from_shapes, staggered, tmp_path / "apart", join_m=0.0)
    assert _short_roads(apart.net(), 2 * MIN_ROAD_M)  # two signals 13 m apart: a road of a car or less
    build = quiet(network_from_shapes, staggered, tmp_path / "joined")
    assert _short_roads(build.net(), 2 * MIN_ROAD_M) == []
    assert any("junctions joined" in w for w in build.warnings)
    for t in ("tM", "tN", "tS"):
        check_route(build, t)
    with pytest.raises(ParameterError, match="join_m"):
        network_from_shapes(staggered, tmp_path / "bad", join_m=-1.0)
