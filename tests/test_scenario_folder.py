"""The scenario folder reader (:func:`ebussim.schedule.folder.read_scenario`): every shipped example
reads (no SUMO run), its buses and heights agree with the simulation's own readers, a foreign SUMO
scenario without tables reads, bad folders and files are typed errors naming the file and the fix,
and a trip id ``007`` survives a build (and a day)."""

import ast
import shutil
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from lxml import etree

from ebussim.errors import EbussimError, NetworkError, ScenarioError
from ebussim.optimise.network import network_from_scenario, resolve_network
from ebussim.schedule.folder import TABLES, read_scenario
from ebussim.schedule.scenario import stops_reached

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted(p.parent for p in (ROOT / "sumo_networks").glob("*/scenario.sumocfg"))
ISRAEL = ROOT / "sumo_networks" / "israel_2126_shapes"
ISRAEL_FEED = ROOT / "tests" / "data" / "gtfs" / "israel_route_2126"
ISRAEL_TRIP = "435227_040318"  # the feed's one trip on Sunday 2018-03-04


def copy_scenario(src: Path, dst: Path, *, tables=True) -> Path:
    dst.mkdir(parents=True)
    for f in src.iterdir():
        if f.is_file() and (tables or f.suffix != ".csv"):
            shutil.copyfile(f, dst / f.name)
    return dst


def test_the_examples_are_found():
    assert {p.name for p in EXAMPLES} >= {"cairns_shapes", "israel_2126_shapes", "platon_case_study",
                                          "terre_haute_osm", "terre_haute_shapes"}


@pytest.mark.parametrize("folder", EXAMPLES, ids=lambda p: p.name)
def test_every_example_reads_with_string_ids(folder):
    s = read_scenario(folder)
    assert s.sumocfg == folder / "scenario.sumocfg" and s.absent_tables == ()
    assert s.net_file.is_file() and s.net_file.name.startswith("scenario.net.xml")
    assert [p.name for p in s.route_files][0] == "buses.rou.xml" and [p.name for p in s.additional_files] == ["stops.add.xml"]
    cfg = etree.parse(str(folder / "scenario.sumocfg")).getroot()
    assert s.begin_s == float(cfg.find("time/begin").get("value")) and s.end_s == float(cfg.find("time/end").get("value"))
    assert s.outputs["stop-output"] == folder / "stops.out.xml"
    for name, (file, ids, numeric, _) in TABLES.items():
        table = getattr(s, name)
        raw = pd.read_csv(folder / file, dtype=str, keep_default_na=False)
        assert len(table) == len(raw), name
        for c in ids:
            if c in raw:  # every id exactly as written in the file
                assert table[c].tolist() == raw[c].tolist(), (name, c)
        for c in numeric:
            assert pd.api.types.is_numeric_dtype(table[c]), (name, c)
    trips, blocks = s.trips, s.blocks
    assert set(trips["block"]) <= set(blocks["block"]) and set(trips["bus"]) == set(blocks["bus"])
    assert (trips["start_s"] < trips["end_s"]).all() and trips["trip_id"].is_unique


@pytest.mark.parametrize("folder", EXAMPLES, ids=lambda p: p.name)
def test_buses_are_the_blocks_vehicles_and_the_shipped_nets_are_flat(folder):
    """The buses the simulation numbers: one row per block's vehicle, its bus as in blocks.csv, a
    vType named after a catalogue bus. No shipped example was built with a DEM (the graded case
    is tests/test_day.py's test_slopes_come_from_the_heights_on_a_graded_network)."""
    from ebussim.vehicle import get_vehicle

    s = read_scenario(folder)
    assert list(s.buses.columns) == ["vehicle", "bus", "vtype", "depart_s", "unroaded_deadhead_m"]
    assert s.buses["vehicle"].is_unique
    by_vehicle = {f"bus_{k}": b for k, b in zip(s.blocks["block"], s.blocks["bus"])}
    assert s.buses["bus"].tolist() == [by_vehicle[v] for v in s.buses["vehicle"]]
    for vt in s.buses["vtype"].unique():
        get_vehicle(vt)  # a VehicleError if the vType is not a catalogue bus
    assert s.has_elevation is False
    assert s.buses["depart_s"].is_monotonic_increasing
    assert set(s.buses["vehicle"]) == set(s.routes) and set(s.buses["bus"]) == set(s.blocks["bus"])
    assert set(s.buses["vehicle"]) == {f"bus_{b}" for b in s.blocks["block"]}
    # a deadhead without a road is carried by the vehicle after it, as blocks.csv says (examples
    # built before the column have none)
    unroaded = dict(zip("bus_" + s.blocks["block"], s.blocks["unroaded_deadhead_m"].fillna(0.0)))
    assert s.buses["unroaded_deadhead_m"].round(1).tolist() == [round(unroaded[v], 1) for v in s.buses["vehicle"]]


@pytest.mark.parametrize("folder", EXAMPLES, ids=lambda p: p.name)
def test_stop_calls_and_bus_stops_match_the_tables(folder):
    s = read_scenario(folder)
    calls, bus_stops, stops, trips = s.stop_calls, s.bus_stops, s.stops, s.trips
    # every timetabled stop of every trip is one <stop> of its bus, with the trip's id
    assert calls.groupby("trip_id").size().reindex(trips["trip_id"]).tolist() == trips["stops"].tolist()
    assert set(calls["bus_stop"]) <= set(bus_stops["bus_stop"])
    merged = stops.merge(bus_stops, on="bus_stop", suffixes=("", "_add"), validate="one_to_one")
    assert len(merged) == len(stops) == len(bus_stops)
    assert (merged["stop_id"] == merged["stop_id_add"]).all() and (merged["lane_id"] == merged["lane_id_add"]).all()
    assert np.allclose(merged["start_pos_m"], merged["start_pos_m_add"], atol=0.006)  # written with 2 decimals
    assert np.allclose(merged["end_pos_m"], merged["end_pos_m_add"], atol=0.006)
    # lon/lat from the net's projection fall inside the net's own geographic boundary
    loc = next(etree.iterparse(str(s.net_file), tag="location"))[1] if s.net_file.suffix != ".gz" else None
    if loc is not None:
        lon0, lat0, lon1, lat1 = (float(v) for v in loc.get("origBoundary").split(","))
        assert bus_stops["lon_deg"].between(lon0 - 1e-3, lon1 + 1e-3).all()
        assert bus_stops["lat_deg"].between(lat0 - 1e-3, lat1 + 1e-3).all()
    assert bus_stops[["lon_deg", "lat_deg"]].notna().all().all()


def test_tables_are_copies_and_the_sumocfg_reads_like_its_folder():
    s = read_scenario(ISRAEL)
    t = s.trips
    t.loc[:, "trip_id"] = "changed"
    assert s.trips["trip_id"].iloc[0] != "changed"
    f = read_scenario(ISRAEL / "scenario.sumocfg")
    assert f.folder == s.folder and f.net_file == s.net_file and f.route_files == s.route_files
    pd.testing.assert_frame_equal(f.trips, s.trips)


def test_a_foreign_scenario_without_tables_reads(tmp_path):
    folder = copy_scenario(ISRAEL, tmp_path / "foreign", tables=False)
    s = read_scenario(folder)
    assert set(s.absent_tables) == set(TABLES)
    assert any("no trips.csv" in n for n in s.notes)
    for name, (file, ids, numeric, _) in TABLES.items():
        table = getattr(s, name)
        assert table.empty and list(table.columns) == list(ids + numeric), name
    assert len(s.buses) == 1 and len(s.bus_stops) == 18 and not s.has_elevation
    with pytest.raises(ScenarioError, match=r"trips\.csv, blocks\.csv are missing, which simulating needs.*ebussim gtfs build"):
        s.require("trips", "blocks", purpose="simulating")
    with pytest.raises(ScenarioError, match="trips.csv is missing"):
        stops_reached(folder)
    with pytest.raises(NetworkError, match="not a scenario folder of `ebussim gtfs build`"):
        network_from_scenario(s)


def test_a_vehicle_on_a_named_route_and_stops_without_until(tmp_path):
    folder = copy_scenario(ISRAEL, tmp_path / "named", tables=False)
    root = etree.parse(str(folder / "buses.rou.xml")).getroot()
    veh = root.find("vehicle")
    route = veh.find("route")
    veh.remove(route)
    route.set("id", "r0")
    root.insert(list(root).index(veh), route)
    veh.set("route", "r0")
    for st in veh.findall("stop")[1:]:
        del st.attrib["until"]
    etree.ElementTree(root).write(str(folder / "buses.rou.xml"))
    s = read_scenario(folder)
    assert s.routes["bus_C001"] == tuple(route.get("edges").split())
    calls = s.stop_calls
    assert len(calls) == 18 and np.isfinite(calls["until_s"].iloc[0]) and calls["until_s"].iloc[1:].isna().all()


# -- errors ---------------------------------------------------------------------------------
def test_a_missing_folder_or_sumocfg_is_a_clear_error(tmp_path):
    with pytest.raises(ScenarioError, match=r"no such scenario folder; build one with `ebussim gtfs build"):
        read_scenario(tmp_path / "nowhere")
    (tmp_path / "empty").mkdir()
    with pytest.raises(ScenarioError, match=r"empty: no \.sumocfg in this folder.*ebussim gtfs build"):
        read_scenario(tmp_path / "empty")
    two = copy_scenario(ISRAEL, tmp_path / "two")
    shutil.copyfile(two / "scenario.sumocfg", two / "other.sumocfg")
    with pytest.raises(ScenarioError, match=r"2 \.sumocfg files \(other\.sumocfg, scenario\.sumocfg\); give the one"):
        read_scenario(two)
    assert read_scenario(two / "other.sumocfg").trips["trip_id"].tolist() == [ISRAEL_TRIP]
    # a run folder holds only its run.sumocfg: it reads (the coupled run reads its buses)
    run = tmp_path / "run"
    run.mkdir()
    shutil.copyfile(ISRAEL / "scenario.sumocfg", run / "run.sumocfg")
    with pytest.raises(ScenarioError, match=r"run\.sumocfg: net-file scenario\.net\.xml is missing"):
        read_scenario(run)
    assert issubclass(ScenarioError, EbussimError)


@pytest.mark.parametrize("victim, match", [
    ("scenario.net.xml", r"net-file scenario\.net\.xml is missing .*restore it or rebuild the scenario with `ebussim gtfs build"),
    ("buses.rou.xml", r"route-files buses\.rou\.xml is missing"),
    ("stops.add.xml", r"additional-files stops\.add\.xml is missing"),
])
def test_a_file_the_sumocfg_names_is_missing(tmp_path, victim, match):
    folder = copy_scenario(ISRAEL, tmp_path / "s")
    (folder / victim).unlink()
    with pytest.raises(ScenarioError, match=match):
        read_scenario(folder)


@pytest.mark.parametrize("text, match", [
    ("<configuration><input>", r"scenario\.sumocfg: not a readable SUMO configuration"),
    ("<configuration><input/></configuration>", r"no <net-file> in <input>"),
    ('<configuration><input><net-file value="scenario.net.xml"/></input><time><end value="late"/></time></configuration>',
     r"<time><end> = 'late'; give seconds"),
])
def test_a_bad_sumocfg_is_a_clear_error(tmp_path, text, match):
    folder = copy_scenario(ISRAEL, tmp_path / "s")
    (folder / "scenario.sumocfg").write_text(text)
    with pytest.raises(ScenarioError, match=match):
        read_scenario(folder)


def test_sumo_clock_times_in_the_sumocfg(tmp_path):
    folder = copy_scenario(ISRAEL, tmp_path / "s")
    cfg = folder / "scenario.sumocfg"
    cfg.write_text(cfg.read_text().replace('<begin value="18300"/>', '<begin value="05:05:00"/>')
                   .replace('<end value="23334"/>', '<end value="1:00:00:00"/>'))
    s = read_scenario(folder)
    assert (s.begin_s, s.end_s) == (18300.0, 86400.0)


@pytest.mark.parametrize("content, match", [
    (b"", r"trips\.csv: the file is empty"),
    (b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe\x00binary", r"trips\.csv: not a readable CSV table"),
    (b"trip_id,block,bus,route_id,start_s,end_s,stops\n1,C1,C1,r,0,10,3\n2,C1,C1,r,20,30,3,extra,fields\n",
     r"trips\.csv: not a readable CSV table"),
    (b"trip_id,block,bus,route_id,start_s,end_s\n1,C1,C1,r,0,10\n", r"trips\.csv: no column\(s\) stops"),
    (b"trip_id,block,bus,route_id,start_s,end_s,stops\n1,C1,C1,r,0,10,3\n2,C1,C1,r,noon,30,3\n",
     r"trips\.csv: column start_s, row 3: 'noon' is not a number"),
])
def test_a_malformed_table_is_a_clear_error_naming_the_file(tmp_path, content, match):
    folder = copy_scenario(ISRAEL, tmp_path / "s")
    (folder / "trips.csv").write_bytes(content)
    s = read_scenario(folder)  # cheap checks pass; the table is read on first use
    with pytest.raises(ScenarioError, match=match + r".*; rebuild the scenario with `ebussim gtfs build FEED"):
        s.trips
    assert len(s.blocks) == 1  # a bad table spoils only itself


def test_ids_that_look_like_numbers_or_missing_values_stay_strings(tmp_path):
    folder = copy_scenario(ISRAEL, tmp_path / "s")
    (folder / "trips.csv").write_text("trip_id,block,bus,route_id,start_s,end_s,stops\n"
                                      "007,0042,NA,1e3,100,200,18\n"
                                      "null,1.50,None,,NA,300,18\n")
    t = read_scenario(folder).trips
    assert t["trip_id"].tolist() == ["007", "null"] and t["block"].tolist() == ["0042", "1.50"]
    assert t["bus"].tolist() == ["NA", "None"] and t["route_id"].tolist() == ["1e3", ""]
    assert t["start_s"].iloc[0] == 100.0 and np.isnan(t["start_s"].iloc[1])  # numbers keep pandas' missing values


@pytest.mark.parametrize("edit, match", [
    (lambda s: s.replace('lane="', 'lane="nolane', 1), r"stands on lane 'nolane.*which the network scenario\.net\.xml does not have"),
    (lambda s: s.replace('endPos="', 'endPos="far', 1), r"startPos .* / endPos 'far.* are not numbers"),
    (lambda s: s[:-40], r"stops\.add\.xml: not a readable SUMO additional file"),
])
def test_bad_bus_stops_are_clear_errors(tmp_path, edit, match):
    folder = copy_scenario(ISRAEL, tmp_path / "s")
    add = folder / "stops.add.xml"
    add.write_text(edit(add.read_text()))
    s = read_scenario(folder)
    with pytest.raises(ScenarioError, match=match):
        s.bus_stops


def test_a_broken_net_is_a_clear_error(tmp_path):
    folder = copy_scenario(ISRAEL, tmp_path / "s")
    net = folder / "scenario.net.xml"
    net.write_text(net.read_text()[: len(net.read_text()) // 2])
    s = read_scenario(folder)
    with pytest.raises(ScenarioError, match=r"scenario\.net\.xml: not a readable SUMO network"):
        s.bus_stops
    with pytest.raises(ScenarioError, match=r"scenario\.net\.xml: not a readable SUMO network"):
        s.read_net()
    gz = copy_scenario(ISRAEL, tmp_path / "gz")
    (gz / "scenario.net.xml").unlink()
    (gz / "scenario.net.xml.gz").write_bytes(b"\x1f\x8b\x08\x00garbage")
    cfg = gz / "scenario.sumocfg"
    cfg.write_text(cfg.read_text().replace("scenario.net.xml", "scenario.net.xml.gz"))
    with pytest.raises(ScenarioError, match=r"scenario\.net\.xml\.gz: not a readable SUMO network"):
        read_scenario(gz).has_elevation


def test_a_broken_route_file_is_a_clear_error(tmp_path):
    folder = copy_scenario(ISRAEL, tmp_path / "s")
    rou = folder / "buses.rou.xml"
    rou.write_text(rou.read_text()[:-30])
    with pytest.raises(ScenarioError, match=r"buses\.rou\.xml: not a readable SUMO route file"):
        read_scenario(folder).buses
    rou.write_text((ISRAEL / "buses.rou.xml").read_text().replace('depart="18300"', 'depart="whenever"'))
    with pytest.raises(ScenarioError, match=r"vehicle 'bus_C001' departs at 'whenever'"):
        read_scenario(folder).buses


def test_stops_reached_counts_string_trip_ids(tmp_path):
    folder = copy_scenario(ISRAEL, tmp_path / "s")
    trips = (folder / "trips.csv").read_text().replace(ISRAEL_TRIP, "007")
    (folder / "trips.csv").write_text(trips)
    out = etree.Element("stops")
    for k in range(5):
        etree.SubElement(out, "stopinfo", id="bus_C001", tripId="007", busStop=f"b{k}")
    etree.SubElement(out, "stopinfo", id="bus_C001", tripId="7.0", busStop="b9")  # what a float id would have matched
    etree.ElementTree(out).write(str(folder / "stops.out.xml"))
    r = stops_reached(folder)
    assert r["trip_id"].tolist() == ["007"] and r["stops_reached"].tolist() == [5] and r["stops"].tolist() == [18]


def test_the_optimiser_reads_a_scenario_through_the_reader():
    s = read_scenario(ISRAEL)
    a = network_from_scenario(s)
    b = resolve_network(str(ISRAEL / "scenario.sumocfg"))
    assert a.to_dict() == b.to_dict()
    (line,) = a.lines
    calls = s.stop_calls
    assert list(line.stops) == list(dict.fromkeys(calls["bus_stop"].str.rsplit("@", n=1).str[0]))
    assert a.length_km(line) == pytest.approx(8.0, rel=0.5)  # the route's km


# -- a trip id 007 ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def built_007(tmp_path_factory):
    """The Israel feed with its Sunday trip renamed ``007``, built from shapes (netconvert)."""
    from ebussim.schedule.build import build_gtfs_scenario

    tmp = tmp_path_factory.mktemp("t007")
    feed = tmp / "feed"
    shutil.copytree(ISRAEL_FEED, feed)
    for name in ("trips.txt", "stop_times.txt"):
        text = (feed / name).read_text(encoding="utf-8")
        assert ISRAEL_TRIP in text
        (feed / name).write_text(text.replace(ISRAEL_TRIP, "007"), encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        scen, _ = build_gtfs_scenario(feed, tmp / "scenario", date="2018-03-04")
    return scen


def test_a_trip_id_007_survives_a_build(built_007):
    scen = built_007
    assert scen.trips["trip_id"].tolist() == ["007"]
    again = read_scenario(scen.folder)
    assert again.trips["trip_id"].tolist() == ["007"] and again.stops["stop_id"].str.len().min() > 0
    trip_ids = {el.get("tripId") for el in etree.parse(str(scen.folder / "buses.rou.xml")).iter("stop")}
    assert trip_ids == {"007"}
    assert set(again.stop_calls["trip_id"]) == {"007"} and len(again.stop_calls) == int(again.trips["stops"].iloc[0])
    r = stops_reached(scen)  # not run: none reached, but the trip is found as '007'
    assert r["trip_id"].tolist() == ["007"] and r["stops_reached"].tolist() == [0]


def test_a_trip_id_007_survives_a_day(built_007, tmp_path):
    from ebussim.day import simulate_day

    r = simulate_day(built_007.folder, tmp_path / "day")
    assert r.trips["trip_id"].tolist() == ["007"]
    assert r.trips["complete"].all() and (r.trips["stops_reached"] == r.trips["stops"]).all()
    assert pd.read_csv(r.folder / "trips.csv", dtype={"trip_id": str})["trip_id"].tolist() == ["007"]


# -- one reader ---------------------------------------------------------------------------------
PACKAGE = ROOT / "src" / "ebussim"
#: The reader and the writer of a scenario folder.
SCENARIO_MODULES = {"schedule/folder.py", "schedule/scenario.py"}
#: Still reading scenario files themselves until they switch to read_scenario (issue 11; the lead
#: switches day/ and simulation/ after the branches merge, the CLI's glob goes with it). Remove an
#: entry when its module is switched.
NOT_YET_ON_THE_READER = set()  # every module reads scenario files through the reader
#: Modules that only look whether a folder is a scenario (to refuse writing a run into one, to list the shipped
#: examples: examples.py, a core module, cannot import the reader) and read nothing of it.
PRESENCE_ONLY = {"runfolder.py", "examples.py"}
_TABLE_FILES = {"trips.csv", "blocks.csv", "stops.csv", "fleet.csv"}
_SCENARIO_SUFFIXES = (".sumocfg", ".rou.xml", ".add.xml", ".net.xml", ".net.xml.gz")
_CFG_KEYS = {"input/net-file", "input/route-files", "input/additional-files", "time/begin", "time/end"}
_READ_CALLS = {"read_csv", "parse", "iterparse", "readNet", "open", "read_text", "read_bytes", "glob", "read_xml"}


def scenario_file_reads(source: str) -> set:
    """Calls in ``source`` that read a scenario folder's file by its name: a read (read_csv, parse,
    iterparse, readNet, open, glob, ...) whose arguments or receiver hold a scenario file name or
    pattern, or a look-up of a sumocfg option (``find("input/net-file")``). A heuristic over
    literal names: it cannot see a name built at run time."""
    def strings(node):
        return {n.value for n in ast.walk(node) if isinstance(n, ast.Constant) and isinstance(n.value, str)}

    hits = set()
    for n in ast.walk(ast.parse(source)):
        if not isinstance(n, ast.Call):
            continue
        name = n.func.attr if isinstance(n.func, ast.Attribute) else getattr(n.func, "id", "")
        found = set()
        for a in [*n.args, *(k.value for k in n.keywords), *([n.func.value] if isinstance(n.func, ast.Attribute) else [])]:
            found |= strings(a)
        if name in _READ_CALLS:
            hits |= {f"{name}({v!r})" for v in found if v in _TABLE_FILES or v.endswith(_SCENARIO_SUFFIXES)}
        if name in ("find", "findall", "iterfind", "findtext"):
            hits |= {f"{name}({v!r})" for v in found if v in _CFG_KEYS}
    return hits


def test_the_boundary_check_sees_the_reads_it_is_meant_to_see():
    assert scenario_file_reads('pd.read_csv(folder / "trips.csv", dtype=str)') == {"read_csv('trips.csv')"}
    assert scenario_file_reads('sorted(p.glob("*.sumocfg"))') == {"glob('*.sumocfg')"}
    assert scenario_file_reads('etree.parse(str(folder / "buses.rou.xml"))') == {"parse('buses.rou.xml')"}
    assert scenario_file_reads('root.find("input/net-file")') == {"find('input/net-file')"}
    assert scenario_file_reads('(out / "trips.csv")') == set()  # naming an output is not reading
    assert scenario_file_reads('tt.to_csv(out / "trips.csv", index=False)') == set()


def test_nothing_outside_the_scenario_reader_opens_a_scenario_folders_files():
    offenders = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        module = path.relative_to(PACKAGE).as_posix()
        hits = scenario_file_reads(path.read_text(encoding="utf-8"))
        if hits and module not in SCENARIO_MODULES:
            offenders[module] = sorted(hits)
    new = {m: h for m, h in offenders.items() if m not in NOT_YET_ON_THE_READER | PRESENCE_ONLY}
    assert not new, f"read the scenario with ebussim.schedule.folder.read_scenario instead: {new}"
    assert {m for m in NOT_YET_ON_THE_READER if (PACKAGE / m).is_file()} == NOT_YET_ON_THE_READER
