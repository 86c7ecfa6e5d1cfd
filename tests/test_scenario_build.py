"""GTFS -> SUMO scenario, end to end: build, run SUMO for the whole day, count the stops reached."""

import re
import subprocess
import warnings
from pathlib import Path

import pandas as pd
import pytest

from ebussim.errors import EbussimError
from ebussim.schedule.blocks import check_blocks, peak_simultaneous_trips
from ebussim.schedule.build import build_gtfs_scenario
from ebussim.schedule.scenario import stops_reached
from ebussim.schedule.traffic import teleports_from_log
from ebussim.sumo import sumo_binary

SHARED = Path(__file__).resolve().parents[2] / "shared" / "data" / "gtfs"

DATA = Path(__file__).parent / "data" / "gtfs"


def build(feed, date, out, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return build_gtfs_scenario(DATA / feed, out, date=date, **kw)


def run_sumo(scen):
    p = subprocess.run([str(sumo_binary("sumo")), "-c", str(scen.sumocfg)], capture_output=True, text=True, cwd=scen.folder)
    assert p.returncode == 0, p.stderr[-2000:]
    return p.stdout + p.stderr


@pytest.fixture(scope="module")
def terre_haute(tmp_path_factory):
    """The whole day run in libsumo (its own process, ebussim.simulation.session)."""
    from ebussim.simulation.session import run_day

    out = tmp_path_factory.mktemp("th")
    scen, nb = build("terre-haute-gtfs.zip", "2017-06-07", out, depot_lonlat=(-87.40, 39.47))
    day = run_day(scen.sumocfg)
    return scen, nb, f"Teleports: {day.teleports}"


def test_terre_haute_day_every_stop_served_in_order(terre_haute):
    scen, nb, log = terre_haute
    assert len(scen.trips) == 144  # Wednesday: the feed's Mon-Thu count
    r = stops_reached(scen.folder)
    print(f"Terre Haute 2017-06-07: {r['stops_reached'].sum()} of {r['stops'].sum()} stops reached, "
          f"{teleports_from_log(log)} teleports")
    assert (r["stops_reached"] == r["stops"]).all()
    # stops are reached in the timetable's order within each trip
    st = pd.read_xml(scen.folder / "stops.out.xml", xpath="//stopinfo")
    for tid, g in st.groupby("tripId"):
        assert (g["started"].diff().dropna() >= 0).all(), tid


def test_terre_haute_blocks_and_fleet(terre_haute):
    scen, nb, _ = terre_haute
    trips = pd.read_csv(scen.folder / "trips.csv")
    assert trips["trip_id"].is_unique and len(trips) == 144
    assert check_blocks(trips.rename(columns={}), 300.0) == []
    peak = peak_simultaneous_trips(trips["start_s"], trips["end_s"])
    fleet = scen.blocks["bus"].nunique()
    assert peak <= fleet <= peak + 2  # measured 9 buses for a peak of 8 simultaneous trips
    assert (scen.blocks["pull_out_m"] > 0).all() and (scen.blocks["pull_in_m"] > 0).all()  # from and to the depot
    for f in ("scenario.net.xml", "stops.add.xml", "buses.rou.xml", "scenario.sumocfg", "trips.csv", "blocks.csv", "stops.csv"):
        assert (scen.folder / f).is_file()


def test_frequencies_and_no_shapes(tmp_path):
    """Google's sample feed: trips from frequencies.txt, shapes derived from the stops."""
    scen, nb = build("sample_gtfs.zip", "2007-06-05", tmp_path)
    assert len(scen.trips) == 140  # 136 headway departures + 4 timetabled trips on a weekday
    assert nb.trips["status"].eq("ok").all()
    log = run_sumo(scen)
    r = stops_reached(scen.folder)
    assert r["stops_reached"].sum() >= 0.98 * r["stops"].sum(), log[-500:]


def test_background_traffic_and_bad_input(tmp_path):
    scen, _ = build("israel_route_2126", "2018-03-04", tmp_path / "a", traffic=200.0, seed=1)
    cars = len(re.findall(r"<vehicle ", (scen.folder / "traffic.rou.xml").read_text()))
    assert cars > 0 and "traffic.rou.xml" in scen.sumocfg.read_text()
    with pytest.raises(EbussimError, match="2018-03-03"):  # a Saturday: no service
        build("israel_route_2126", "2018-03-03", tmp_path / "b")
    with pytest.raises(EbussimError, match="YYYY-MM-DD"):
        build("israel_route_2126", "4 March", tmp_path / "c")


def test_a_level_is_sized_with_the_buses_and_stops_the_build_has_written(tmp_path, monkeypatch):
    """gtfs build sizes a level after writing the buses, so its jam check runs them (a stand-in
    for the sizing records what it was given and what existed then)."""
    from ebussim.schedule import build as b

    seen = {}

    def sized(net_file, out_file, traffic, **kw):
        seen.update(kw, traffic=traffic, buses_then=[Path(r).read_text() for r in kw["bus_routes"]],
                    stops_then=[Path(a).read_text() for a in kw["additional_files"]])
        Path(out_file).write_text('<routes><vehicle id="car0" depart="0"><route edges="x"/></vehicle></routes>')
        return {"vehicles": 1}

    monkeypatch.setattr(b, "day_traffic", sized)
    scen, _ = build("israel_route_2126", "2018-03-04", tmp_path / "a", traffic="heavy", seed=1)
    assert seen["traffic"] == "heavy" and [Path(r).name for r in seen["bus_routes"]] == ["buses.rou.xml"]
    assert "<vehicle " in seen["buses_then"][0] and "<busStop " in seen["stops_then"][0]
    assert "traffic.rou.xml" in scen.sumocfg.read_text() and "car0" in (scen.folder / "traffic.rou.xml").read_text()


@pytest.mark.parametrize("name", ["israel_2126_shapes", "terre_haute_shapes"])
def test_shipped_examples_open_and_run(name, tmp_path):
    import shutil

    src = Path(__file__).resolve().parents[1] / "sumo_networks" / name
    dest = tmp_path / name
    shutil.copytree(src, dest)  # the run writes its outputs beside the config
    p = subprocess.run([str(sumo_binary("sumo")), "-c", "scenario.sumocfg"], capture_output=True, text=True, cwd=dest)
    assert p.returncode == 0, p.stderr[-2000:]
    r = stops_reached(dest)
    assert (r["stops_reached"] == r["stops"]).all()


@pytest.mark.skipif(not (SHARED / "cairns_gtfs.zip").is_file(), reason="shared/data/gtfs not beside the checkout")
def test_cairns_whole_weekday_in_libsumo(tmp_path):
    from ebussim.simulation.session import run_day

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        scen, nb = build_gtfs_scenario(SHARED / "cairns_gtfs.zip", tmp_path, date="2014-06-10")
    assert len(scen.trips) == 622
    day = run_day(scen.sumocfg)
    r = stops_reached(scen.folder)
    fleet = scen.blocks["bus"].nunique()
    vehicles = len(scen.blocks)
    peak = int(scen.fleet.iloc[-1]["peak_simultaneous_trips"])
    print(f"Cairns 2014-06-10: {r['stops_reached'].sum()} of {r['stops'].sum()} stops reached, {day.teleports} teleports, "
          f"{fleet} buses ({vehicles} SUMO vehicles) for a peak of {peak} simultaneous trips")
    assert (r["stops_reached"] == r["stops"]).all()
    assert peak <= fleet <= 1.6 * peak  # measured 56 for 39 (a 5 min layover; terminals up to 1 km apart)
    assert int(scen.fleet.iloc[-1]["blocks"]) == fleet
    # terminal links: every bus drives its block as one SUMO vehicle (375 vehicles for 56 buses without them)
    assert vehicles == fleet and (scen.blocks["unroaded_deadhead_m"] == 0).all()
