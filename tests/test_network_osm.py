"""SUMO network from the Terre Haute OSM extract, with the GTFS trips map-matched onto it.

Needs shared/data beside the checkout (the OSM extract is not copied into tests/data). Measured
on the extract: routes 1952, 1958 and 1995 match within 2 % of their shapes' length; the others
lose up to 12 % to off-road parts of their shapes (mall parking lots the extract does not map,
mid-road U-turns that SUMO can only make at a junction), and route 1960 drives north on US 41 /
US 150 where the extract has only the southbound carriageway.
"""

import contextlib
import io
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

from ebussim.errors import ParameterError
from ebussim.gtfs import read_feed
from ebussim.network import GeoTiffElevation, NetProjection, PointsElevation, network_from_osm, write_geotiff
from ebussim.network.build import EdgeGraph, check_loads, ordered_projection, route_geometry

DATA = Path(__file__).resolve().parent / "data" / "gtfs"
TERRE_HAUTE = DATA / "terre-haute-gtfs.zip"
OSM = Path(__file__).resolve().parents[2] / "shared" / "data" / "gtfs" / "terre_haute" / "terre-haute.osm.xml.gz"
pytestmark = pytest.mark.skipif(not OSM.is_file(), reason="shared/data/gtfs/terre_haute not beside the checkout")

ROUTES = ["1952", "1958", "1995"]


def quiet(f, *a, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return f(*a, **kw)


@pytest.fixture(scope="module")
def feed():
    return quiet(read_feed, TERRE_HAUTE)


@pytest.fixture(scope="module")
def build_and_progress(feed, tmp_path_factory):
    """The build and what it wrote to stderr (its progress lines; module scope, so not capsys)."""
    trips = list(feed.trips.loc[feed.trips["route_id"].isin(ROUTES), "trip_id"])
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        b = quiet(network_from_osm, OSM, feed, tmp_path_factory.mktemp("osm"), trip_ids=trips)
    return b, err.getvalue()


@pytest.fixture(scope="module")
def build(build_and_progress):
    return build_and_progress[0]


def test_an_osm_build_shows_its_phases_in_one_style(build_and_progress):
    build, err = build_and_progress
    lines = err.splitlines()
    final = [ln for ln in lines if " | done in " in ln]
    # stderr is no terminal here: plain lines, and one final line per phase, in the order they ran
    phases = [ln.split(" | ")[0] for ln in final]
    assert phases == ["ebussim: netconvert: OSM import and crop", "ebussim: map matching", "ebussim: stop placement"], err
    n_shapes = build.trips["shape_id"].nunique()
    assert f"ebussim: map matching | {n_shapes}/{n_shapes} shapes (100 %) | done in" in err
    assert f"ebussim: stop placement | {len(build.trips)}/{len(build.trips)} trips (100 %) | done in" in err
    assert all(ln.startswith("ebussim: ") and "\r" not in ln for ln in lines), err


def test_three_routes_match_within_five_percent_of_their_shapes(feed, build):
    trips = build.trips
    assert len(trips) == int(feed.trips["route_id"].isin(ROUTES).sum())
    assert (trips["status"] == "ok").all()
    assert ((trips["length_ratio"] - 1.0).abs() < 0.05).all(), trips.drop_duplicates("shape_id")
    assert (trips["matched_length_m"] <= trips["route_length_m"]).all()


def test_matched_routes_are_connected_in_driving_direction_with_stops_in_order(feed, build):
    net = build.net()
    graph = EdgeGraph(net)
    proj = NetProjection.from_net(net)
    for tid in build.trips.drop_duplicates("shape_id")["trip_id"]:
        route = build.route_edges[tid]
        assert graph.broken_links(route) == []
        st = build.stops[build.stops["trip_id"] == tid]
        assert list(st["stop_id"]) == list(quiet(feed.trip_stops, tid)["stop_id"])
        assert np.all(np.diff(st["distance_m"].to_numpy()) >= -1e-9)
        assert all(net.getLane(lane).allows("bus") for lane in st["lane_id"])
        # driving direction: where the route runs on the shape, its lanes head the way the shape goes
        shape = quiet(feed.trip_shape, tid)
        x, y = (np.asarray(v) for v in proj.to_xy(shape["lon_deg"].to_numpy(), shape["lat_deg"].to_numpy()))
        gx, gy = route_geometry(graph, route)[:2]
        j, _, dist = ordered_projection(gx, gy, x[:-1], y[:-1])
        seg_head = np.arctan2(np.diff(gy), np.diff(gx))[j]
        shape_head = np.arctan2(np.diff(y), np.diff(x))
        step = np.hypot(np.diff(x), np.diff(y))
        on = dist < 15.0
        same_way = np.abs((seg_head - shape_head + math.pi) % (2 * math.pi) - math.pi) < math.radians(60)
        # measured: 94-100 % of each shape's length within 15 m of its route, 98 % of that heading the same way
        assert step[on].sum() > 0.9 * step.sum()
        assert step[on & same_way].sum() > 0.95 * step[on].sum()
    # most stops sit on the road; route 1995 serves several inside Honey Creek Mall, which the
    # extract does not map (up to ~200 m from the nearest bus road, noted in build.warnings)
    assert build.stops["offset_m"].median() < 15.0
    assert any("stops lie more than 50 m from their trip's route" in w for w in build.warnings)


def test_osm_net_is_cropped_keeps_car_roads_and_loads_in_sumo(build):
    net = build.net()
    xmin, ymin, xmax, ymax = net.getBoundary()
    assert (xmax - xmin) < 15_000 and (ymax - ymin) < 25_000  # the crop, not the whole extract
    edges = net.getEdges(withInternal=False)
    assert all(e.allows("bus") or e.allows("passenger") for e in edges)  # --keep-edges.by-vclass bus,passenger
    assert sum(e.allows("passenger") for e in edges) > 0.5 * len(edges)  # cars have a road network
    matched = {e for r in build.route_edges.values() for e in r}
    assert all(net.getEdge(e).allows("bus") for e in matched)  # buses are matched onto bus edges only
    assert build.n_edges > 500 and build.n_nodes > 200
    check_loads(build.net_file)


def _plane_z(lat):
    return 150.0 + 0.01 * (np.asarray(lat) - 39.30) * 111_195.0  # 1 % rising north


@pytest.mark.parametrize("kind", ["points", "geotiff"])
def test_elevation_reaches_the_osm_nodes(feed, tmp_path, kind, capsys, monkeypatch):
    # What Dask's LocalCluster leaves in os.environ (and netconvert's GeoTIFF reader crashed on,
    # after tests/test_batch.py in the same session): the tools must not see it.
    monkeypatch.setenv("MALLOC_TRIM_THRESHOLD_", "65536")
    trips = list(feed.trips.loc[feed.trips["route_id"] == "1958", "trip_id"])
    if kind == "points":  # applied to netconvert's plain output, then a second run
        LA, LO = np.meshgrid(np.linspace(39.30, 39.60, 7), np.linspace(-87.50, -87.30, 7))
        src = PointsElevation((LA.ravel(), LO.ravel(), _plane_z(LA.ravel())))
    else:  # handed to netconvert --heightmap.geotiff
        d = 0.001
        lat_c = 39.60 - (np.arange(300) + 0.5) * d
        grid = np.repeat(_plane_z(lat_c)[:, None], 200, axis=1)
        src = GeoTiffElevation(write_geotiff(tmp_path / "dem.tif", grid, lon_min=-87.50, lat_max=39.60, dlon_deg=d, dlat_deg=d))
        assert src.netconvert_args
    b = quiet(network_from_osm, OSM, feed, tmp_path / "net", trip_ids=trips, elevation=src, margin_m=200.0)
    err = capsys.readouterr().err
    if kind == "points":  # two netconvert runs with our heights applied between them, each a phase
        for phase in ("netconvert: OSM import and crop (plain XML)", "elevation", "netconvert: network with heights"):
            assert f"ebussim: {phase} | " in err, err
    else:
        assert "ebussim: netconvert: OSM import and crop, heights from the GeoTIFF | " in err, err
    assert (b.trips["status"] == "ok").all()
    assert not any("flat" in w for w in b.warnings)
    net = b.net()
    proj = NetProjection.from_net(net)
    nodes = [n for n in net.getNodes() if n.getType() != "internal"]
    xyz = np.array([n.getCoord3D() for n in nodes])
    _, lat_n = proj.to_lonlat(xyz[:, 0], xyz[:, 1])
    assert np.allclose(xyz[:, 2], _plane_z(lat_n), atol=0.1)


def test_missing_osm_file_is_refused(feed, tmp_path):
    with pytest.raises(ParameterError, match="OSM file not found"):
        network_from_osm(tmp_path / "none.osm", feed, tmp_path)
