"""The two city examples (issue 16): Bologna as published and MoST with its network rebuilt.

Fast: the shipped files are the ones their READMEs describe (Bologna's hashes; MoST's file list and
repair counts), every MoST busStop and parkingArea lies on a lane of the shipped net, every route edge
is in it, and the scenario files parse. Slow: both import through ebussim's importer with their
scenario files' options (counts). SUMO: a short libsumo run of each completes bus trips.
"""

from __future__ import annotations

import csv
import gzip
import importlib.util
import re
from collections import Counter
from pathlib import Path

import pytest
from lxml import etree

ROOT = Path(__file__).resolve().parents[1]
BOLOGNA = ROOT / "sumo_networks" / "bologna"
MOST = ROOT / "sumo_networks" / "most_monaco"


def _tool(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def most_lanes() -> dict:
    """Lane id -> length [m] of the shipped MoST net (internal lanes left out)."""
    lanes = {}
    with gzip.open(MOST / "most.net.xml.gz", "rb") as fh:
        for _, el in etree.iterparse(fh, tag="edge"):
            if el.get("function") is None:
                for lane in el.iter("lane"):
                    lanes[lane.get("id")] = float(lane.get("length"))
            el.clear()
    return lanes


# -- Bologna -----------------------------------------------------------------------------
def test_bologna_is_the_published_copy():
    tool = _tool("build_bologna")
    for name, digest in tool.FILES.items():
        assert tool.sha256(BOLOGNA / name) == digest, f"{name} is not the published file"
    shipped = {p.name for p in BOLOGNA.iterdir() if p.is_file()} - {"tripinfos.xml", "sumo_log.txt"}
    assert shipped == set(tool.FILES) | {"README.md", "bologna.toml"}


def test_bologna_readme_says_what_the_files_hold():
    f = _tool("build_bologna").facts(BOLOGNA)
    readme = (BOLOGNA / "README.md").read_text(encoding="utf-8")
    assert f["buses"] == 176 and len(f["lines"]) == 20 and f["stops"] == 56
    assert f"Bus stops: {f['stops']}, {f['stops_on_lane']} of them on an existing lane" in readme
    assert f"Buses: {f['buses']} vehicles" in readme and f"of {len(f['lines'])} lines" in readme
    assert f"with {f['planned_stops']} stops in all" in readme
    for vtype, n in f["types"].items():
        assert f"`{vtype}` {n:,}" in readme


def test_the_examples_list_bologna_by_its_own_run_sumocfg():
    from ebussim import examples
    from ebussim.schedule.folder import find_sumocfg

    if ROOT / "src" not in Path(examples.__file__).resolve().parents:
        pytest.skip("ebussim is imported from an install, not from this checkout")
    assert {"bologna", "most_monaco"} <= set(examples.example_names())
    assert find_sumocfg(BOLOGNA) == BOLOGNA / "run.sumocfg"
    assert find_sumocfg(MOST) == MOST / "most.sumocfg"


# -- MoST ---------------------------------------------------------------------------------
def test_most_stops_and_parking_areas_lie_on_lanes_of_the_shipped_net(most_lanes):
    stops = list(etree.parse(str(MOST / "most.busstops.add.xml")).getroot().iter("busStop"))
    parking = list(etree.parse(str(MOST / "most.parking.allvisible.add.xml")).getroot().iter("parkingArea"))
    assert len(stops) == 181 and len(parking) == 127
    assert [s.get("id") for s in stops if s.get("lane") not in most_lanes] == []
    assert [p.get("id") for p in parking if p.get("lane") not in most_lanes] == []
    served = {s.get("busStop") for s in etree.parse(str(MOST / "most.buses.flows.xml")).getroot().iter("stop")}
    assert len(served) == 172 and served <= {s.get("id") for s in stops}


def test_most_routes_use_only_edges_of_the_shipped_net(most_lanes):
    edges = {lane.rsplit("_", 1)[0] for lane in most_lanes}
    cfg = etree.parse(str(MOST / "most.sumocfg")).getroot()
    files = cfg.find("input/route-files").get("value").split(",")
    assert "most.buses.flows.xml" in files and "most.commercial.rou.xml" in files
    used = Counter()
    for name in files:
        root = etree.parse(str(MOST / name)).getroot()
        for route in root.iter("route"):
            for e in route.get("edges").split():
                used[e in edges] += 1
        for el in root.iter("flow", "trip"):
            for e in (el.get("from"), el.get("to")):
                if e:
                    used[e in edges] += 1
    assert used[False] == 0 and used[True] > 100_000


def test_most_readme_counts_are_the_repairs_file_and_the_folder():
    readme = (MOST / "README.md").read_text(encoding="utf-8")
    with open(MOST / "repairs.csv", newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    assert rows, "repairs.csv lists the broken routes"
    for name, n in Counter(r["file"] for r in rows).items():
        rep = sum(r["file"] == name and r["status"] == "repaired" for r in rows)
        drop = sum(r["file"] == name and r["status"] == "dropped" for r in rows)
        assert re.search(rf"\| `{re.escape(name)}` \| [\d,]+ \| {n} \| {rep} \| {drop} \|", readme), name
    buses = [r for r in rows if r["file"] == "most.buses.flows.xml"]
    assert len(buses) == 13 and all(r["status"] == "repaired" for r in buses)
    listed = set(re.findall(r"^- `([^`]+)`: [\d.]+ MB$", readme, flags=re.M))
    on_disk = {p.name for p in MOST.iterdir() if p.is_file()} - {"README.md"}
    assert listed == {n for n in on_disk if not n.endswith(".out.xml")}
    assert (MOST / "most.net.xml.gz").stat().st_size < 3_000_000  # ships in the wheel


def test_the_city_scenario_files_parse():
    from ebussim.spec.file import RunSpec

    b = RunSpec.from_toml(BOLOGNA / "bologna.toml")
    m = RunSpec.from_toml(MOST / "most.toml")
    assert Path(b.network.scenario) == BOLOGNA / "run.sumocfg" and dict(b.network.imports)["line_pattern"] == r"bus_(\d+)_"
    assert Path(m.network.scenario) == MOST / "most.sumocfg" and dict(m.network.imports)["buses"] == "vclass=bus"


# -- through the importer -----------------------------------------------------------------
def _imports(spec_file):
    from ebussim.spec.file import RunSpec

    s = RunSpec.from_toml(spec_file)
    return Path(s.network.scenario), dict(s.network.imports)


def test_bologna_imports_176_trips_of_20_lines(tmp_path):
    from ebussim.schedule.folder import read_scenario
    from ebussim.schedule.foreign import import_scenario

    cfg, opts = _imports(BOLOGNA / "bologna.toml")
    scen = read_scenario(import_scenario(cfg, tmp_path / "b", **opts))
    assert len(scen.trips) == 176 and scen.trips["bus"].nunique() == 176
    assert scen.trips["route_id"].nunique() == 20
    assert len(scen.bus_stops) == 56


def test_most_imports_960_trips_into_42_buses(tmp_path):
    from ebussim.schedule.folder import read_scenario
    from ebussim.schedule.foreign import import_scenario

    cfg, opts = _imports(MOST / "most.toml")
    scen = read_scenario(import_scenario(cfg, tmp_path / "m", **opts))
    assert len(scen.trips) == 960 and scen.trips["bus"].nunique() == 42
    assert scen.trips["route_id"].nunique() == 12  # M1..M5, 1..6, 100: both directions of each
    assert len(scen.bus_stops) == 181


# -- a short run of each ------------------------------------------------------------------
@pytest.mark.parametrize("spec_file, end_s", [(BOLOGNA / "bologna.toml", 600.0), (MOST / "most.toml", 14400.0 + 2400.0)],
                         ids=["bologna", "most"])
def test_a_short_libsumo_run_completes_bus_trips(tmp_path, monkeypatch, spec_file, end_s):
    from ebussim.day import simulate_day

    monkeypatch.setenv("EBUSSIM_BUILD_CACHE", str(tmp_path / "cache"))
    cfg, opts = _imports(spec_file)
    r = simulate_day(cfg, tmp_path / "run", vehicle_id="solaris_urbino12_platon", end_s=end_s, **opts)
    done = r.trips[r.trips["complete"]]
    assert len(done) >= 5, f"{len(done)} bus trips completed by {end_s:.0f} s"
    # every completed trip moved its battery, and together they drew on it (MoST's downhill trips regenerate
    # more than they use: Monaco's lines run down from La Turbie to the sea)
    assert (done["soc_end"] != done["soc_start"]).all() and (done["soc_start"] - done["soc_end"]).sum() > 0


# -- the rebuild's parts (ebussim.network.rebuild) -----------------------------------------
OSM = """<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6">
  <node id="-1" lat="43.7" lon="7.4"><tag k="ele" v="10.0"/></node>
  <node id="-2" lat="43.7" lon="7.4"><tag k="ele" v="10.0"/></node>
  <node id="-3" lat="43.7" lon="7.4"><tag k="ele" v="12.0"/></node>
  <node id="-4" lat="43.71" lon="7.41"/>
  <way id="-10"><nd ref="-1"/><nd ref="-2"/><nd ref="-4"/><tag k="highway" v="primary"/></way>
  <way id="7"><nd ref="-4"/><nd ref="-3"/><tag k="highway" v="primary"/></way>
  <relation id="-20"><member type="way" ref="7" role="from"/><member type="node" ref="-2" role="via"/>
    <member type="way" ref="-10" role="to"/><tag k="type" v="restriction"/></relation>
</osm>
"""


def test_ways_are_renumbered_in_file_order_and_equal_nodes_merged(tmp_path):
    from ebussim.network.rebuild import renumber_osm_ways

    src = tmp_path / "a.osm.gz"
    with gzip.open(src, "wt", encoding="utf-8") as fh:
        fh.write(OSM)
    info = renumber_osm_ways(src, tmp_path / "b.osm", first_way_id=152132)
    assert (info.ways, info.first_way_id, info.last_way_id, info.nodes, info.nodes_merged, info.relations) == \
        (2, 152132, 152133, 3, 1, 1)
    root = etree.parse(str(tmp_path / "b.osm")).getroot()
    ways = root.findall("way")
    assert [w.get("id") for w in ways] == ["152132", "152133"]
    # -2 is -1 (same lat, lon, ele): the first way's repeat collapses; -3 differs in elevation and stays
    assert [nd.get("ref") for nd in ways[0].findall("nd")] == ["-1", "-4"]
    assert [nd.get("ref") for nd in ways[1].findall("nd")] == ["-4", "-3"]
    members = [(m.get("type"), m.get("ref")) for m in root.find("relation").findall("member")]
    assert members == [("way", "152133"), ("node", "-1"), ("way", "152132")]


def test_a_relation_naming_a_missing_way_is_an_error(tmp_path):
    from ebussim.errors import ScenarioError
    from ebussim.network.rebuild import renumber_osm_ways

    src = tmp_path / "a.osm"
    src.write_text(OSM.replace('ref="7" role="from"', 'ref="99" role="from"'), encoding="utf-8")
    with pytest.raises(ScenarioError, match="relation -20 names way 99"):
        renumber_osm_ways(src, tmp_path / "b.osm", first_way_id=1)


LINE_NET = ROOT / "tests" / "data" / "foreign" / "line.net.xml"  # A-B-C-D both ways, no turnaround but at D


def test_route_check_names_unknown_edges_and_missing_connections():
    from ebussim.network.rebuild import RouteCheck

    check = RouteCheck(LINE_NET)
    assert check.problems(["AB", "BC", "CD"], {"bus"}) == []
    assert check.problems(["AB", "XY", "BC"], {"bus"}) == ["edge XY is not in the net"]
    assert check.problems(["AB", "BA"], {"bus", "passenger"}) == ["no connection AB -> BA for bus",
                                                                 "no connection AB -> BA for passenger"]


def test_a_broken_route_is_reconnected_through_its_known_edges(tmp_path):
    from ebussim.network.rebuild import RouteCheck, RouteToRepair, repair_routes

    check = RouteCheck(LINE_NET)
    vtype = tmp_path / "vtype.add.xml"
    vtype.write_text('<additional><vType id="bus" vClass="bus"/></additional>', encoding="utf-8")
    out = repair_routes(check, [RouteToRepair("v", "bus", ("AB", "XY", "BA"))], additional_files=[vtype],
                        workdir=tmp_path / "w")
    assert out == {"v": ("AB", "BC", "CD", "DC", "CB", "BA")}  # the turnaround at D fills the gap
    assert check.problems(out["v"], {"bus"}) == []
