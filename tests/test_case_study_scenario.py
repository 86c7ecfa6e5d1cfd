"""The shipped case-study scenario (sumo_networks/platon_case_study/) against the reference's numbers.

PLATON D4.2 sections 5.5-5.7: 5 buses, 18 round trips each, 5.5 km one way with 10 stops
between the terminals, pull-out and pull-in of 3.8 km, 300 s at terminal 1 after every round
trip. The folder is built by tools/build_case_study.py; the last tests rebuild it into a temp
folder and check that the depot road option (``extra_roads``) is what makes the depot reachable.
"""

import importlib.util
import json
import warnings
from pathlib import Path

import pandas as pd
import pytest
from lxml import etree

from ebussim.errors import ParameterError

ROOT = Path(__file__).resolve().parents[1]
FOLDER = ROOT / "sumo_networks" / "platon_case_study"


def _tool():
    spec = importlib.util.spec_from_file_location("build_case_study", ROOT / "tools" / "build_case_study.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def tool():
    return _tool()


@pytest.fixture(scope="module")
def files():
    import sumolib

    return {
        "trips": pd.read_csv(FOLDER / "trips.csv"),
        "blocks": pd.read_csv(FOLDER / "blocks.csv"),
        "stops": pd.read_csv(FOLDER / "stops.csv"),
        "routes": etree.parse(str(FOLDER / "buses.rou.xml")).getroot(),
        "net": sumolib.net.readNet(str(FOLDER / "scenario.net.xml")),
    }


def _vehicle_trips(veh):
    """tripId -> [(busStop, until)] of one SUMO vehicle, in driving order."""
    out = {}
    for s in veh.iter("stop"):
        out.setdefault(s.get("tripId"), []).append((s.get("busStop"), float(s.get("until"))))
    return out


def test_folder_has_the_files_ebussim_gtfs_build_writes():
    for f in ("scenario.sumocfg", "scenario.net.xml", "buses.rou.xml", "stops.add.xml", "trips.csv", "blocks.csv", "stops.csv",
              "fleet.csv", "chargers.json", "README.md", "gtfs/stop_times.txt"):
        assert (FOLDER / f).is_file(), f
    assert not (FOLDER / "network").exists()
    assert not (FOLDER / "stops.out.xml").exists()  # run outputs are not shipped


def test_five_buses_with_18_round_trips_of_12_stops(files):
    trips, blocks, routes = files["trips"], files["blocks"], files["routes"]
    assert blocks["bus"].nunique() == 5 and len(blocks) == 5  # one SUMO vehicle per bus
    assert (trips.groupby("bus").size() == 36).all()
    for _, g in trips.sort_values("start_s").groupby("bus"):
        assert list(g["trip_id"].str.rsplit("_", n=1).str[1]) == ["out", "in"] * 18
    assert (trips["stops"] == 12).all()
    vehicles = list(routes.iter("vehicle"))
    assert len(vehicles) == 5
    for veh in vehicles:
        assert veh.get("type") == "solaris_urbino12_platon"
        assert all(len(s) == 12 for s in _vehicle_trips(veh).values())
    vt = routes.find("vType")
    assert vt.get("id") == "solaris_urbino12_platon" and vt.get("vClass") == "bus"
    # headway: (46 min + 300 s) / 5 buses = 612 s (README: not the reference's 10 min)
    first = blocks.sort_values("first_departure_s")["first_departure_s"].to_numpy()
    assert set(first[1:] - first[:-1]) == {612.0}
    assert first[0] == 5.5 * 3600


def test_one_way_trip_is_5_5_km_on_the_network_edges(files):
    net, stops = files["net"], files["stops"]
    edge_of = dict(zip(stops["bus_stop"], stops["lane_id"].str.rsplit("_", n=1).str[0]))
    veh = next(files["routes"].iter("vehicle"))
    route = veh.find("route").get("edges").split()
    for tid in ("b1_r01_out", "b1_r01_in"):
        st = _vehicle_trips(veh)[tid]
        a = route.index(edge_of[st[0][0]])
        b = route.index(edge_of[st[-1][0]], a)
        length = sum(net.getEdge(e).getLength() for e in route[a:b + 1])
        assert length == pytest.approx(5500.0, rel=0.02), tid
        # the two terminals are the trip's ends, 500 m between stops
        ends = [s for s, _ in st[:: len(st) - 1]]
        assert [stops.set_index("bus_stop").loc[s, "stop_id"] for s in ends] == (["T1", "T2"] if tid.endswith("out") else ["T2", "T1"])


def test_pull_out_and_pull_in_are_3_8_km_on_network_edges(files):
    blocks, net = files["blocks"], files["net"]
    assert blocks["pull_out_m"].to_numpy() == pytest.approx(3800.0, rel=0.05)
    assert blocks["pull_in_m"].to_numpy() == pytest.approx(3800.0, rel=0.05)
    for veh in files["routes"].iter("vehicle"):
        edges = veh.find("route").get("edges").split()
        first, last = net.getEdge(edges[0]), net.getEdge(edges[-1])
        # out of the depot and back to it, each way once (not to the road's end and back)
        assert first.getFromNode() == last.getToNode()
        assert edges.count(edges[0]) == 1 and edges.count(edges[-1]) == 1


def test_300_s_at_terminal_1_between_inbound_arrival_and_next_departure(files):
    trips = files["trips"]
    for _, g in trips.sort_values("start_s").groupby("bus"):
        arr = g["end_s"].to_numpy()[1:-1:2]  # inbound arrivals at terminal 1, but the last
        dep = g["start_s"].to_numpy()[2::2]  # the next outbound departures
        assert list(dep - arr) == [300.0] * 17
        lay2 = g["start_s"].to_numpy()[1::2] - g["end_s"].to_numpy()[0::2]  # at terminal 2
        assert set(lay2) == {160.0}
        # round trip 46 min incl. dwell and the layover at terminal 2
        assert set(g["end_s"].to_numpy()[1::2] - g["start_s"].to_numpy()[0::2]) == {46 * 60.0}
    start = dict(zip(trips["trip_id"], trips["start_s"]))
    for veh in files["routes"].iter("vehicle"):
        for tid, st in _vehicle_trips(veh).items():
            assert st[0][1] == start[tid], tid  # the bus leaves each trip's first stop on time
            assert st[0][0].startswith("T1@" if tid.endswith("out") else "T2@")
            if tid.endswith("out"):
                assert [u2 - u1 for (_, u1), (_, u2) in zip(st[:-1], st[1:])] == [120.0] * 11  # 100 s leg + 20 s dwell


def test_chargers_json_names_terminal_1(files):
    spec = json.loads((FOLDER / "chargers.json").read_text())
    by_id = {c["id"]: c for c in spec["chargers"]}
    t1 = by_id["terminal_1"]
    assert t1["power_kw"] == 120 and t1["points"] == 1 and t1["efficiency"] == 0.95
    assert set(t1["stop_ids"]) <= set(files["stops"]["stop_id"].astype(str))
    assert t1["stop_ids"] == ["T1"]
    assert by_id["depot"] == {"id": "depot", "depot": True, "power_kw": 30, "efficiency": 0.95, "points": 5}
    # terminal 1 is where every outbound trip starts
    first = {s.get("tripId"): s.get("busStop") for s in reversed(list(files["routes"].iter("stop")))}
    assert {first[t].split("@")[0] for t in first if t.endswith("_out")} == set(t1["stop_ids"])


def _assert_same_table(built: Path, shipped: Path, rel=1e-9, abs_=1e-6):
    """Same columns, rows and strings; floats within ``rel`` (or ``abs_`` in the file's unit, metres or degrees
    here, for values near zero). The last digits of a float differ between machines (libm, pyproj builds):
    ``496.7938876510773`` vs ``496.79388765107745`` is the same stop position, so bytes are not compared."""
    a = pd.read_csv(built, keep_default_na=False)
    b = pd.read_csv(shipped, keep_default_na=False)
    assert list(a.columns) == list(b.columns), built.name
    assert len(a) == len(b), built.name
    for col in b.columns:
        x, y = a[col], b[col]
        if pd.api.types.is_float_dtype(y) or pd.api.types.is_float_dtype(x):
            assert x.to_numpy(dtype=float) == pytest.approx(y.to_numpy(dtype=float), rel=rel, abs=abs_), f"{built.name}:{col}"
        else:
            assert x.astype(str).tolist() == y.astype(str).tolist(), f"{built.name}:{col}"


def test_tool_reproduces_the_shipped_trips(tool, tmp_path):
    tool.build(tmp_path / "cs", run=False)
    for f in ("trips.csv", "blocks.csv", "stops.csv", "fleet.csv"):
        _assert_same_table(tmp_path / "cs" / f, FOLDER / f)
    assert json.loads((tmp_path / "cs" / "chargers.json").read_text()) == json.loads((FOLDER / "chargers.json").read_text())
    shipped = sorted(f.name for f in (FOLDER / "gtfs").iterdir())
    assert sorted(f.name for f in (tmp_path / "cs" / "gtfs").iterdir()) == shipped
    for name in shipped:
        _assert_same_table(tmp_path / "cs" / "gtfs" / name, FOLDER / "gtfs" / name)


def test_table_comparison_sees_a_moved_stop_but_not_the_last_digit(tmp_path):
    """The comparison above must still fail on a real difference (a stop 1 mm further on, a renamed stop)."""
    b = pd.read_csv(FOLDER / "stops.csv", keep_default_na=False)
    for change, fails in ((1 + 1e-15, False), (1 + 1e-5, True)):
        a = b.copy()
        a["end_pos_m"] = a["end_pos_m"] * change
        a.to_csv(tmp_path / "a.csv", index=False)
        if fails:
            with pytest.raises(AssertionError):
                _assert_same_table(tmp_path / "a.csv", FOLDER / "stops.csv")
        else:
            _assert_same_table(tmp_path / "a.csv", FOLDER / "stops.csv")
    a = b.copy()
    a.loc[0, "name"] = "T9"
    a.to_csv(tmp_path / "a.csv", index=False)
    with pytest.raises(AssertionError):
        _assert_same_table(tmp_path / "a.csv", FOLDER / "stops.csv")


def test_constants_add_up_to_the_reference(tool):
    assert tool.LEG_S == 100 and tool.HEADWAY_S == 612 and tool.CYCLE_S == 51 * 60
    assert 2 * ((tool.INTERMEDIATE_STOPS + 1) * tool.LEG_S + tool.INTERMEDIATE_STOPS * tool.DWELL_S) + tool.TERMINAL_2_LAYOVER_S \
        == tool.ROUND_TRIP_S


# --- the depot road: network_from_shapes(extra_roads=...) / build_gtfs_scenario(extra_roads=...) ---


def test_without_the_depot_road_the_depot_is_off_the_network(tool, tmp_path):
    from ebussim.schedule.build import build_gtfs_scenario

    feed = tool.write_feed(tmp_path / "gtfs")
    with warnings.catch_warnings(), pytest.raises(ParameterError, match="no bus edge within 500 m"):
        warnings.simplefilter("ignore")
        build_gtfs_scenario(feed, tmp_path / "s", date=tool.SERVICE_DATE, depot_lonlat=tool.depot_lonlat())


def test_extra_roads_are_checked(tool, tmp_path):
    from ebussim.gtfs import read_feed
    from ebussim.network import network_from_shapes
    from ebussim.schedule.build import build_gtfs_scenario

    feed_path = tool.write_feed(tmp_path / "gtfs")
    feed = read_feed(feed_path)
    with pytest.raises(ParameterError, match=r"extra_roads\[0\]: give a road"):
        network_from_shapes(feed, tmp_path / "n", extra_roads=[[(11.62, 52.12)]])
    with pytest.raises(ParameterError, match="longitude first"):
        network_from_shapes(feed, tmp_path / "n", extra_roads=[[(11.62, 52.12), (11.63, 95.0)]])
    with pytest.raises(ParameterError, match=r"lies [\d,]+ km from the feed's shapes; .* longitude first"):
        network_from_shapes(feed, tmp_path / "n", extra_roads=[[(52.12, 11.62), (52.13, 11.62)]])  # (lat, lon)
    with pytest.raises(ParameterError, match="meets no bus road"):
        network_from_shapes(feed, tmp_path / "n", extra_roads=[[(11.60, 52.10), (11.61, 52.10)]])
    with pytest.raises(ParameterError, match="only for networks from shapes"):
        build_gtfs_scenario(feed_path, tmp_path / "s", date=tool.SERVICE_DATE, osm="x.osm", extra_roads=[tool.depot_road_lonlat()])


def test_extra_road_joins_the_route_as_a_two_way_road(tool, files):
    net = files["net"]
    stops = files["stops"]
    route_edges = set(stops["lane_id"].str.rsplit("_", n=1).str[0])
    extra = [e for e in net.getEdges() if e.getID() not in route_edges]
    assert len(extra) == 2  # the depot road, one edge each way
    a, b = extra
    assert a.getFromNode() == b.getToNode() and a.getToNode() == b.getFromNode()
    assert a.getLength() == pytest.approx(tool.DEPOT_ROAD_M, rel=0.01)
    # it meets the route at terminal 1 and both ways connect there
    t1_lanes = stops.loc[stops["stop_id"] == "T1", "lane_id"].str.rsplit("_", n=1).str[0]
    t1_edges = [net.getEdge(e) for e in t1_lanes]
    inbound = next(e for e in t1_edges if e.getToNode() in (a.getFromNode(), b.getFromNode()))
    outbound = next(e for e in t1_edges if e is not inbound)
    to_depot = a if a.getFromNode() == inbound.getToNode() else b
    from_depot = b if to_depot is a else a
    assert to_depot in inbound.getOutgoing() and outbound in from_depot.getOutgoing()
