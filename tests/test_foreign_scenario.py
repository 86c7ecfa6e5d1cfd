"""A SUMO scenario ebussim did not build, imported (ebussim.schedule.foreign) and run.

Fixtures in tests/data/foreign/ (README there): one street A-B-C-D and three conventions: per-trip
vehicles with stop durations (Bologna's), bus flows on routes with relative ``until`` (MoST's), and
what SUMO's gtfs2pt.py writes (vehicles ``<trip>.<day>`` with ``line`` and ``gtfs.route_name``).
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ebussim.errors import ParameterError
from ebussim.schedule.folder import read_scenario
from ebussim.schedule.foreign import ImportConfig, cached_import, chain_vehicles, import_scenario

DATA = Path(__file__).parent / "data" / "foreign"


def _import(tmp_path, name, **kw):
    return import_scenario(DATA / f"{name}.sumocfg", tmp_path / f"imp_{name}", **kw)


def test_per_trip_vehicles_chain_by_line_and_terminal(tmp_path):
    scen = _import(tmp_path, "pertrip", line_pattern=r"bus_(\d+)_")
    assert scen.notes[0] == "4 vehicles -> 2 buses (blocks), 4 trips, 2 lines, 6 busStops (6 served)"
    trips = scen.trips.set_index("trip_id")
    # line 1: out (0 s), back (400 s), out (800 s), each starting 3.2 m from where the last ended: one bus
    assert trips.loc[["bus_1_0", "bus_1_1", "bus_1_2"], "bus"].nunique() == 1
    assert trips.loc["bus_2_0", "bus"] != trips.loc["bus_1_0", "bus"]
    assert trips["stops"].tolist() == [3, 3, 3, 2]
    # the reader sees the buses: every bus vehicle has its bus parameter, the car none
    buses = scen.buses.set_index("vehicle")
    assert set(buses.index) == {"bus_1_0", "bus_1_1", "bus_1_2", "bus_2_0"}
    # the deadhead between chained trips (end of CD to start of DC, 3.2 m apart) is booked, x 1.3
    assert buses.loc["bus_1_0", "unroaded_deadhead_m"] == 0.0
    assert buses.loc["bus_1_1", "unroaded_deadhead_m"] == pytest.approx(1.3 * 3.2, abs=0.1)
    # every stop of a bus names its trip
    calls = scen.stop_calls
    assert (calls["trip_id"] == calls["vehicle"]).all() and len(calls) == 11
    # free-flow timing x 1.5 with 20 s dwells: the first stop (110 m in) is left at 1.5 * 110 / 13.89 + 20 s
    assert trips.loc["bus_1_0", "start_s"] == pytest.approx(1.5 * 110 / 13.89 + 20.0, abs=0.2)
    rec = json.loads((scen.folder / "import.json").read_text())
    assert rec["counts"]["vehicles"] == 4 and rec["options"]["line_pattern"] == r"bus_(\d+)_"
    assert rec["buses"][trips.loc["bus_1_0", "bus"]] == ["bus_1_0", "bus_1_1", "bus_1_2"]
    # the car's file is rewritten, the other files copied as they were
    assert (scen.folder / "line.net.xml").read_bytes() == (DATA / "line.net.xml").read_bytes()


def test_gzipped_route_additional_and_net_files_import_like_plain_ones(tmp_path):
    """SUMO reads ``.rou.xml.gz``/``.add.xml.gz``/``.net.xml.gz``; so does the import (MoST's 2 MB demand
    gzipped failed before with lxml's "Start tag expected"), and a rewritten gzipped file stays gzipped."""
    import gzip

    src = tmp_path / "src"
    shutil.copytree(DATA, src)
    for name in ("pertrip.rou.xml", "stops.add.xml", "line.net.xml"):
        (src / f"{name}.gz").write_bytes(gzip.compress((src / name).read_bytes()))
        (src / name).unlink()
    cfg = src / "pertrip.sumocfg"
    cfg.write_text(re.sub(r'(pertrip\.rou\.xml|stops\.add\.xml|line\.net\.xml)', r"\1.gz", cfg.read_text()))
    plain = _import(tmp_path, "pertrip", line_pattern=r"bus_(\d+)_")
    gz = import_scenario(cfg, tmp_path / "imp_gz", line_pattern=r"bus_(\d+)_")
    assert gz.notes[0] == plain.notes[0]
    pd.testing.assert_frame_equal(gz.trips, plain.trips)
    pd.testing.assert_frame_equal(gz.bus_stops, plain.bus_stops)
    rewritten = [p for p in gz.route_files if p.name.endswith(".gz")]
    assert rewritten and all(p.read_bytes()[:2] == b"\x1f\x8b" for p in rewritten)
    assert set(gz.buses["vehicle"]) == set(plain.buses["vehicle"])


def test_without_a_line_pattern_a_per_trip_vehicle_s_stops_are_its_line(tmp_path):
    scen = _import(tmp_path, "pertrip")  # no line attribute: the line is the busStops; out and back are two lines
    assert scen.trips["route_id"].nunique() == 3
    assert scen.trips["bus"].nunique() == 4  # bus_1_2 starts 1.8 km from where bus_1_0 (its line) ended: not chained


def test_flows_expand_as_sumo_names_and_departs_them(tmp_path):
    scen = _import(tmp_path, "flows", line_pattern=r"bus_(L\d+)")
    b = scen.buses.set_index("vehicle")
    assert list(scen.buses["vehicle"]) == ["bus_L1:out.0", "bus_L2.0", "bus_L2.1", "bus_L2.2", "bus_L1:in.0",
                                           "bus_L1:out.1", "bus_L1:in.1", "bus_L1:out.2"]
    # number=3 over 50..400 s: period 116.667 s (SUMO's milliseconds)
    assert b.loc["bus_L2.2", "depart_s"] == pytest.approx(283.334)
    # route stops' until are offset by the depart, a flow's own stops by N x period
    calls = scen.stop_calls
    until = dict(zip(zip(calls["vehicle"], calls["bus_stop"]), calls["until_s"]))
    assert until[("bus_L1:out.1", "s3")] == 800.0 and until[("bus_L1:in.0", "s4")] == 330.0
    assert until[("bus_L2.1", "s4")] == pytest.approx(216.667)
    # L1 out and in chained into one bus through the pattern; L2's three vehicles run the same way, never chained
    assert b.loc[[v for v in b.index if v.startswith("bus_L1")], "bus"].nunique() == 1
    assert b.loc[["bus_L2.0", "bus_L2.1", "bus_L2.2"], "bus"].nunique() == 3
    assert scen.notes[0].startswith("8 vehicles (8 from 3 flows) -> 4 buses")


def test_flows_without_a_pattern_keep_their_line_attribute(tmp_path):
    scen = _import(tmp_path, "flows")
    assert scen.trips["route_id"].nunique() == 3  # L1:out, L1:in, L2: out and back are two lines, never chained
    assert scen.trips["bus"].nunique() == 8


def test_gtfs2pt_vehicles_chain_by_route_name_across_their_line_variants(tmp_path):
    scen = _import(tmp_path, "gtfs2pt")
    t = scen.trips.set_index("trip_id")
    assert list(t.index) == ["t1.0", "t2.0", "t3.0"] and t["route_id"].eq("5").all()
    assert t["bus"].nunique() == 1  # line 5 and 5#1 (another stop sequence) are route 5's two directions
    # the timetable: route-relative until + depart; the first stop (30 m in) is left at its until or after its
    # duration, whichever is later (SUMO's rule); the arrival at the last stop is its until - duration
    assert t.loc["t2.0", "start_s"] == pytest.approx(400.0 + 1.5 * 30 / 13.89 + 20.0, abs=0.1)
    assert t.loc["t2.0", "end_s"] == 400.0 + 150 - 20
    assert t.loc["t1.0", "stops"] == 3 and t.loc["t2.0", "stops"] == 2


@pytest.mark.parametrize("name,kw", [("pertrip", {"line_pattern": r"bus_(\d+)_"}), ("flows", {"line_pattern": "bus_(L\\d+)"}),
                                     ("gtfs2pt", {})])
def test_sumo_runs_the_imported_folder_as_it_runs_the_source(tmp_path, name, kw):
    """The same vehicles, departures and stop times (SUMO's own tripinfo and stop output) from the
    imported folder as from the source: the flows were expanded and the until offsets applied as SUMO does."""
    import sumo

    scen = _import(tmp_path, name, **kw)

    def run(cfg):
        so, ti = tmp_path / "so.xml", tmp_path / "ti.xml"
        subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "sumo"), "-c", str(cfg), "--stop-output", str(so),
                        "--tripinfo-output", str(ti), "--no-step-log", "--no-warnings"], check=True, capture_output=True)
        trips = sorted(re.findall(r'id="([^"]+)" depart="([^"]+)"', ti.read_text()))
        stops = sorted(re.findall(r'id="([^"]+)".*?ended="([^"]+)".*?busStop="([^"]+)"', so.read_text()))
        return trips, stops

    source, imported = run(DATA / f"{name}.sumocfg"), run(scen.sumocfg)
    assert imported == source and len(source[1]) >= 8


def test_chaining_takes_the_bus_that_waited_longest_within_the_bounds():
    t = pd.DataFrame({
        "vehicle": ["a", "b", "c", "d", "e"], "line": ["1", "1", "1", "1", "2"],
        "depart_s": [0.0, 60.0, 700.0, 760.0, 700.0], "end_s": [600.0, 650.0, 1300.0, 1350.0, 1300.0],
        "start_x_m": [0.0, 0.0, 1000.0, 1000.0, 1000.0], "start_y_m": [0.0] * 5,
        "end_x_m": [1000.0, 1000.0, 0.0, 0.0, 0.0], "end_y_m": [0.0] * 5})
    blocks = chain_vehicles(t)
    assert blocks.tolist() == [0, 1, 0, 1, 2]  # c takes a (ended first), d takes b; e is another line
    assert chain_vehicles(t.iloc[::-1]).sort_index().tolist() == blocks.tolist()  # row order does not matter
    # outside the layover bound or the terminal radius, no chain
    assert chain_vehicles(t, max_layover_s=40.0).nunique() == 5  # c leaves 50 s after b ended (bounds inclusive)
    far = t.assign(start_x_m=[0.0, 0.0, 1400.0, 1400.0, 1000.0])
    assert chain_vehicles(far, terminal_m=300.0).nunique() == 5  # c, d start 400 m from where a, b ended
    assert chain_vehicles(t, min_layover_s=200.0).nunique() == 5  # c and d would leave too soon after a, b


def test_a_blocks_file_gives_the_blocks(tmp_path):
    f = tmp_path / "blocks.csv"
    f.write_text("vehicle,block\nbus_1_0,A\nbus_2_0,A\nbus_1_1,B\n")
    with pytest.warns(UserWarning) as caught:
        scen = _import(tmp_path, "pertrip", blocks_file=f)
    said = [str(w.message) for w in caught]
    assert "1 bus vehicle(s) not in the blocks file were chained by line and terminal" in said
    assert any(m.startswith("1 trip(s) of the blocks file start more than terminal_m = 300 m") for m in said)  # bus_2_0
    b = scen.buses.set_index("vehicle")["bus"]
    assert b["bus_1_0"] == b["bus_2_0"] == "A" and b["bus_1_1"] == "B"
    assert b["bus_1_2"] not in ("A", "B")  # not in the file: chained on its own
    assert any("not in the blocks file" in n for n in scen.notes)


@pytest.mark.parametrize("text,match", [
    ("vehicle,block\nbus_1_0,A\nnobody,B\n", r"line 3: vehicle 'nobody' is not a bus"),
    ("vehicle,block\nbus_1_0,A\nbus_1_0,B\n", r"line 3: vehicle 'bus_1_0' is given a block twice"),
    ("vehicle,block\nbus_1_0,\n", r"line 2: .*both must be given"),
    ("veh,blk\nbus_1_0,A\n", r"columns \['blk', 'veh'\]"),
])
def test_a_bad_blocks_file_names_the_row(tmp_path, text, match):
    f = tmp_path / "blocks.csv"
    f.write_text(text)
    with pytest.raises(ParameterError, match=match):
        _import(tmp_path, "pertrip", blocks_file=f)


def test_selection_errors_name_what_exists(tmp_path):
    with pytest.raises(ParameterError, match=r"no vType 'coach'.*its vTypes: .*bus.*car"):
        _import(tmp_path, "pertrip", buses="vtype=coach")
    with pytest.raises(ParameterError, match=r"no vehicle or flow .* vClass 'tram'.*bus \(bus\), car \(passenger\)"):
        _import(tmp_path, "pertrip", buses="vclass=tram")
    with pytest.raises(ParameterError, match=r"line matching 'L9'.*their lines: L1:in, L1:out, L2"):
        _import(tmp_path, "flows", buses="line=L9")
    with pytest.raises(ParameterError, match=r"give vclass=CLASS"):
        ImportConfig(buses="bus")
    with pytest.raises(ParameterError, match=r"line_pattern '\(': not a regular expression"):
        ImportConfig(line_pattern="(")
    with pytest.raises(ParameterError, match=r"max_layover_s = 10 is below min_layover_s = 60"):
        ImportConfig(min_layover_s=60, max_layover_s=10)


def test_select_by_vtype_and_by_line(tmp_path):
    by_type = _import(tmp_path, "pertrip", buses="vtype=bus")
    assert len(by_type.buses) == 4
    by_line = import_scenario(DATA / "flows.sumocfg", tmp_path / "l2", buses="line=L2")
    assert set(by_line.buses["vehicle"]) == {"bus_L2.0", "bus_L2.1", "bus_L2.2"}


def test_a_random_bus_flow_is_refused(tmp_path):
    src = tmp_path / "src"
    shutil.copytree(DATA, src)
    rou = src / "flows.rou.xml"
    rou.write_text(rou.read_text().replace('number="3"', 'probability="0.1"'))
    with pytest.raises(ParameterError, match=r"bus flow 'bus_L2' departs at random"):
        import_scenario(src / "flows.sumocfg", tmp_path / "out")


def test_an_import_is_cached_by_its_inputs(tmp_path):
    cfg = ImportConfig(line_pattern=r"bus_(\d+)_")
    first = cached_import(DATA / "pertrip.sumocfg", cfg, root=tmp_path / "cache")
    again = cached_import(DATA / "pertrip.sumocfg", cfg, root=tmp_path / "cache")
    other = cached_import(DATA / "pertrip.sumocfg", ImportConfig(), root=tmp_path / "cache")
    assert not first.reused and again.reused and again.folder == first.folder and "import reused" in again.describe()
    assert other.key != first.key
    assert read_scenario(first.folder).trips["bus"].nunique() == 2
    src = tmp_path / "src"
    shutil.copytree(DATA, src)
    (src / "pertrip.rou.xml").write_text((src / "pertrip.rou.xml").read_text().replace('depart="800"', 'depart="900"'))
    changed = cached_import(src / "pertrip.sumocfg", cfg, root=tmp_path / "cache")
    assert not changed.reused and changed.key != first.key


def test_two_processes_importing_the_same_key_keep_one_import(tmp_path, monkeypatch):
    """Two runs of one foreign scenario importing at once (a sweep's jobs): the second to finish
    finds the first's entry renamed into place (its own rename fails) and uses it, no error."""
    import ebussim.schedule.foreign as foreign

    cfg = ImportConfig(line_pattern=r"bus_(\d+)_")
    real_replace = foreign.os.replace
    raced = []

    def replace(src, dst):
        if not raced and Path(dst).name.startswith("import-"):  # the other process finishes its import of the same key just before this one renames
            raced.append(True)
            monkeypatch.setattr(foreign.os, "replace", real_replace)
            other = tmp_path / "other"
            foreign.import_scenario(DATA / "pertrip.sumocfg", other, config=cfg)
            (other / "cache.json").write_text((Path(src) / "cache.json").read_text())
            real_replace(other, dst)
        return real_replace(src, dst)

    monkeypatch.setattr(foreign.os, "replace", replace)
    info = cached_import(DATA / "pertrip.sumocfg", cfg, root=tmp_path / "cache")
    assert raced and not info.reused
    assert read_scenario(info.folder).trips["bus"].nunique() == 2
    assert [p.name for p in (tmp_path / "cache").iterdir()] == [info.folder.name]  # its own copy removed


def test_simulate_day_refuses_import_options_on_a_built_folder(tmp_path):
    from ebussim.day import simulate_day

    scen = _import(tmp_path, "pertrip")
    shutil.copytree(scen.folder, tmp_path / "built")
    (tmp_path / "built" / "import.json").unlink()  # as if ebussim gtfs build had written it
    with pytest.raises(ParameterError, match=r"has its tables.*line_pattern are for importing"):
        simulate_day(tmp_path / "built", tmp_path / "run", line_pattern="x")


def test_a_battery_carries_across_two_chained_trips(tmp_path, monkeypatch):
    """One libsumo day of the per-trip fixture: bus 1 drives three vehicles (trips), its SOC on trip 2
    starts where trip 1 left it (less the layover's auxiliaries and the 4 m deadhead), not full again."""
    from ebussim.day import simulate_day

    monkeypatch.setenv("EBUSSIM_BUILD_CACHE", str(tmp_path / "cache"))
    chargers = tmp_path / "chargers.json"  # at the first stop of the outbound trips (trip 2, inbound, passes none)
    chargers.write_text(json.dumps({"chargers": [{"id": "west", "bus_stops": ["s1"], "power_kw": 300, "points": 2}]}))
    r = simulate_day(DATA / "pertrip.sumocfg", tmp_path / "run", line_pattern=r"bus_(\d+)_",
                     vehicle_id="solaris_urbino12_platon", driver="limit", chargers=str(chargers))
    t = r.trips.set_index("trip_id")
    assert t["complete"].all() and len(t) == 4
    one, two = t.loc["bus_1_0"], t.loc["bus_1_1"]
    assert one["bus"] == two["bus"]
    used_on_trip_one = one["soc_start"] - one["soc_end"]
    assert used_on_trip_one > 0.002
    assert two["soc_start"] <= one["soc_end"]
    assert one["soc_end"] - two["soc_start"] < used_on_trip_one  # the layover took less than a trip
    assert r.summary["import"]["reused"] is False and r.summary["scenario"].endswith("pertrip.sumocfg")
    rec = json.loads((tmp_path / "run" / "run.json").read_text())
    assert rec["config"]["line_pattern"] == r"bus_(\d+)_" and rec["scenario"]["source"].endswith("pertrip.sumocfg")
    assert (tmp_path / "run" / "inputs" / "scenario" / "import.json").is_file()
    blocks = r.blocks.set_index("bus")
    assert blocks.loc[one["bus"], "unroaded_deadheads"] == 2 and np.isfinite(blocks.loc[one["bus"], "soc_end"])
    # the charger at an imported busStop charged the buses that stopped there (the 20 s dwells of trips 1 and 3, bus 2)
    west = r.chargers.set_index("charger").loc["west"]
    assert west["sessions"] == 3 and west["energy_dc_kwh"] > 0 and t.loc["bus_1_1", "charged_kwh"] == 0.0


def test_a_chargers_file_finds_an_imported_scenario_s_bus_stops(tmp_path):
    from ebussim.simulation.chargers import read_chargers

    scen = _import(tmp_path, "pertrip")
    f = tmp_path / "chargers.json"
    f.write_text(json.dumps({"chargers": [{"id": "east", "stop_ids": ["s3", "s4"], "power_kw": 150}]}))
    assert read_chargers(f, scen.stops)[0].bus_stops == ("s3", "s4")
    f.write_text(json.dumps({"chargers": [{"id": "x", "bus_stops": ["s9"], "power_kw": 150}]}))
    with pytest.raises(ParameterError, match=r"busStop 's9' is not in the scenario's stops.csv"):
        read_chargers(f, scen.stops)


def test_a_scenario_file_names_a_sumocfg_and_the_import_keys(tmp_path):
    from ebussim.spec import RunSpec
    from ebussim.spec.file import SpecError

    toml = tmp_path / "city.toml"
    toml.write_text(f'[network]\nscenario = "{DATA / "pertrip.sumocfg"}"\nline_pattern = "bus_(\\\\d+)_"\n'
                    'max_layover_s = 900\n[fleet]\nvehicle = "solaris_urbino12_platon"\n')
    spec = RunSpec.from_toml(toml)
    c = spec.day_config()
    assert c.line_pattern == r"bus_(\d+)_" and c.max_layover_s == 900.0 and c.import_config().max_layover_s == 900.0
    again = tmp_path / "again.toml"
    again.write_text(spec.to_toml())
    assert RunSpec.from_toml(again).network == spec.network
    swept = spec.with_values({"network.max_layover_s": 600})
    assert swept.day_config().max_layover_s == 600.0 and swept.network.scenario == spec.network.scenario
    bad = tmp_path / "bad.toml"
    bad.write_text(f'[network]\nscenario = "{DATA / "pertrip.sumocfg"}"\nbuses = "bus"\nterminal_m = -1\n')
    with pytest.raises(SpecError) as e:
        RunSpec.from_toml(bad)
    assert [p for p, _ in e.value.problems] == ["network.buses", "network.terminal_m"]
    gtfs = tmp_path / "gtfs.toml"
    gtfs.write_text('[network]\nfeed = "x.zip"\ndate = "2020-01-01"\nbuses = "vclass=bus"\n')
    with pytest.raises(SpecError, match=r"network.buses: only for a SUMO scenario to import"):
        RunSpec.from_toml(gtfs)


def test_the_runner_imports_a_foreign_scenario_once(tmp_path):
    from ebussim.spec import RunSpec
    from ebussim.spec.runner import scenario_folder

    spec = RunSpec.from_dict({"network": {"scenario": str(DATA / "pertrip.sumocfg"), "line_pattern": r"bus_(\d+)_"}})
    said = []
    folder, _ = scenario_folder(spec, build_cache=tmp_path / "cache", notify=said.append)
    again, _ = scenario_folder(spec, build_cache=tmp_path / "cache", notify=said.append)
    assert folder == again and read_scenario(folder).trips["bus"].nunique() == 2
    assert "imported" in said[0] and "import reused" in said[1]


def test_cli_import_sumo_prints_the_counts(tmp_path, capsys):
    from ebussim.cli import main

    rc = main(["import-sumo", str(DATA / "flows.sumocfg"), "--out", str(tmp_path / "imp"), "--line-pattern", r"bus_(L\d+)",
               "--max-layover-min", "20"])
    out = capsys.readouterr().out
    assert rc == 0 and out.splitlines()[0] == "8 vehicles (8 from 3 flows) -> 4 buses (blocks), 8 trips, 2 lines, 6 busStops (5 served)"
    assert json.loads((tmp_path / "imp" / "import.json").read_text())["options"]["max_layover_s"] == 1200.0
    rc = main(["import-sumo", str(DATA / "flows.sumocfg"), "--out", str(tmp_path / "imp2"), "--buses", "vtype=coach"])
    err = capsys.readouterr().err
    assert rc != 0 and "no vType 'coach'" in err and "Traceback" not in err


def test_a_bus_off_the_network_is_dropped_with_a_note(tmp_path):
    src = tmp_path / "src"
    shutil.copytree(DATA, src)
    rou = src / "pertrip.rou.xml"
    text = rou.read_text()
    assert text.count('<route edges="AB BC">') == 1  # bus_2_0's
    rou.write_text(text.replace('<route edges="AB BC">', '<route edges="AB XY">'))
    with pytest.warns(UserWarning, match=r"1 bus vehicle\(s\) drive edges .* dropped .*'bus_2_0': edge 'XY'"):
        scen = import_scenario(src / "pertrip.sumocfg", tmp_path / "out", line_pattern=r"bus_(\d+)_")
    assert "bus_2_0" not in set(scen.buses["vehicle"]) and len(scen.trips) == 3
    assert "bus_2_0" not in (scen.folder / "pertrip.rou.xml").read_text()
    rec = json.loads((scen.folder / "import.json").read_text())
    assert any("dropped" in n for n in rec["notes"])


def test_the_import_options_are_recorded_and_read_back(tmp_path):
    from ebussim.day.config import DayConfig

    c = DayConfig(buses="vtype=bus", line_pattern=r"bus_(\d+)_", blocks_file=tmp_path / "b.csv", max_layover_s=600)
    d = c.to_dict()
    assert d["blocks_file"] == str(tmp_path / "b.csv") and d["max_layover_s"] == 600
    assert DayConfig.from_dict(json.loads(json.dumps(d))) == c
    assert DayConfig().imports() is False and c.imports()
    with pytest.raises(ParameterError, match=r"buses = 'tram'"):
        DayConfig(buses="tram")
