"""The run record: config as data, run.json, the inputs kept in the run folder, and ``ebussim rerun``.

A run folder of ``simulate`` holds its inputs (``inputs/``) and ``run.json``; copied elsewhere,
with the scenario it came from deleted, it re-runs to the same tables. Two runs that differ in one
option differ in that key of ``run.json`` alone (besides its time).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pandas as pd
import pytest

from ebussim.cli import main
from ebussim.day.config import DayConfig
from ebussim.errors import ParameterError
from ebussim.schedule.config import BuildConfig
from ebussim.schedule.folder import read_scenario

ROOT = Path(__file__).resolve().parents[1]
ISRAEL = ROOT / "sumo_networks" / "israel_2126_shapes"
TABLES = ("trips", "blocks", "chargers", "overnight", "stop_events", "charger_sessions")
#: Keys of run.json that may differ between two runs of the same inputs and options.
TIME_KEYS = {"created_utc"}


def flat(d, prefix=""):
    """A nested record as {"a.b.c": value}."""
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and v:
            out.update(flat(v, key + "."))
        else:
            out[key] = v
    return out


def tables(folder) -> dict:
    ids = {"bus": str, "trip_id": str, "block": str, "route_id": str, "bus_stop": str, "vehicle": str, "charger": str}
    return {t: pd.read_csv(Path(folder) / f"{t}.csv", dtype=ids) for t in TABLES}


# -- config as data (no SUMO) --

def test_day_config_round_trips_through_json_with_chargers_params_and_options(table2):
    from ebussim.energy.kernel import KernelOptions
    from ebussim.simulation.chargers import Charger

    chargers = (Charger("t1", 120e3, 0.93, 2, ("A@e0_0", "A@-e0_0"), max_session_s=300.0, connect_s=5.0),
                Charger("depot", 30e3, points=4, depot=True))
    c = DayConfig(chargers=chargers, traffic="light", traffic_seed=3, params=table2.bus_parameters(),
                  options=KernelOptions(charging="linear"), soc_start=0.8, reserve_soc=0.15, seed=7, ambient_c=-5,
                  end_s=3600.0, jam_watch={"stuck_s": 600.0})
    d = json.loads(json.dumps(c.to_dict(), allow_nan=False))  # plain JSON, nothing non-finite
    back = DayConfig.from_dict(d)
    assert back.to_dict() == c.to_dict()
    assert back.chargers == chargers and back.options == c.options
    assert back.params.mass_kg.tolist() == c.params.mass_kg.tolist()
    assert DayConfig.from_dict(DayConfig().to_dict()) == DayConfig()


def test_day_config_refuses_bad_values_and_unknown_keys_with_typed_errors():
    for bad, match in [(dict(ambient_c=500), "ambient_c = 500"), (dict(soc_start=1.5), "soc_start = 1.5"),
                       (dict(seed=1.5), "seed = 1.5"), (dict(traffic="rush"), "traffic = 'rush'"),
                       (dict(chunk_steps=0), "chunk_steps = 0"), (dict(chargers=[1]), "chargers")]:
        with pytest.raises(ParameterError, match=match):
            DayConfig(**bad)
    with pytest.raises(ParameterError, match=r"unknown key\(s\) ambient \(did you mean ambient_c\?\)"):
        DayConfig.from_dict({"ambient": 10})
    with pytest.raises(TypeError, match="not both"):
        from ebussim.day import simulate_day

        simulate_day(ISRAEL, "never", DayConfig(), ambient_c=10)


def test_build_config_round_trips_and_checks_its_values():
    c = BuildConfig(date="2018-03-04", routes=["2126"], depot_lonlat=(34.8, 32.1), tls_lonlat=[(34.81, 32.11)],
                    extra_roads=[[(34.8, 32.1), (34.81, 32.11)]], traffic="heavy", seed=3, lanes=2)
    d = json.loads(json.dumps(c.to_dict()))
    assert BuildConfig.from_dict(d) == c and d["date"] == "2018-03-04"
    with pytest.raises(ParameterError, match=r"--date '4.3.2018': give YYYY-MM-DD"):
        BuildConfig(date="4.3.2018")
    with pytest.raises(ParameterError, match="lanes = 0"):
        BuildConfig(date="2018-03-04", lanes=0)
    with pytest.raises(ParameterError, match=r"unknown key\(s\) dat \(did you mean date\?\)"):
        BuildConfig.from_dict({"dat": "2018-03-04"})


# -- run folders of the Israel example (about a second each) --

@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Two runs of a copy of the Israel example with a stop charger, at 10 and at 25 degC; then
    the copy is deleted, so only the run folders know the inputs."""
    tmp = tmp_path_factory.mktemp("record")
    scen = tmp / "scenario"
    shutil.copytree(ISRAEL, scen)
    calls = read_scenario(scen).stop_calls
    busiest = calls["bus_stop"].value_counts().index[0]
    chargers = tmp / "chargers.json"
    chargers.write_text(json.dumps({"chargers": [
        {"id": "stop", "bus_stops": [busiest], "power_kw": 150, "points": 1},
        {"id": "depot", "depot": True, "power_kw": 40, "points": 2}]}))
    out = {}
    for c in (10, 25):
        folder = tmp / f"ambient{c}"
        assert main(["simulate", str(scen), "--chargers", str(chargers), "--ambient-c", str(c), "--out", str(folder),
                     "--no-figures", "--quiet"]) == 0
        out[c] = folder
    shutil.rmtree(scen)
    chargers.unlink()
    return out


def test_run_json_of_two_runs_differs_in_the_changed_option_alone(runs):
    a, b = (flat(json.loads((runs[c] / "run.json").read_text())) for c in (10, 25))
    differ = {k for k in a.keys() | b.keys() if a.get(k) != b.get(k)}
    assert differ - TIME_KEYS == {"config.ambient_c"}
    assert (a["config.ambient_c"], b["config.ambient_c"]) == (10.0, 25.0)


def test_run_json_holds_the_config_vehicle_chargers_versions_and_input_hashes(runs):
    from ebussim.runfolder import file_sha256, read_status

    folder = runs[10]
    rec = json.loads((folder / "run.json").read_text())
    assert rec["command"] == "simulate" and rec["status_file"] == "run_status.json"
    assert read_status(folder)["status"] == "complete" and "status" not in rec  # one source of truth
    assert {k: rec["config"][k] for k in ("soc_start", "reserve_soc", "seed", "traffic")} == \
        {"soc_start": 1.0, "reserve_soc": 0.2, "seed": 42, "traffic": None}
    assert rec["config"]["chargers"] == "inputs/chargers.json"
    assert rec["chargers"]["content"] == json.loads((folder / "inputs" / "chargers.json").read_text())
    (vid, v), = rec["vehicles"].items()
    from ebussim.vehicle import get_vehicle

    assert v["parameters"]["battery_capacity_kwh"] == get_vehicle(vid).values["battery_capacity_kwh"]
    assert v["buses"] == read_scenario(folder / "inputs" / "scenario").buses["bus"].nunique()
    assert set(rec["software"]) >= {"ebussim", "eclipse-sumo", "numpy", "pandas", "pyarrow", "python"}
    files = {p.relative_to(folder).as_posix() for p in (folder / "inputs").rglob("*") if p.is_file()}
    assert set(rec["inputs"]) == files and any(f.endswith(".net.xml") for f in files)
    assert all(file_sha256(folder / f) == h for f, h in rec["inputs"].items())
    assert str(folder.parent) not in (folder / "run.sumocfg").read_text()  # relative paths only


def test_stop_events_and_charger_sessions_agree_with_the_run(runs):
    t = tables(runs[10])
    ev, ses, ch = t["stop_events"], t["charger_sessions"], t["chargers"].set_index("charger")
    assert len(ev) and ev["soc_arrive"].notna().all()
    assert set(ses["charger"]) == {"stop", "depot"}
    charged_at = set(ses.loc[ses["charger"] == "stop", "bus_stop"])
    elsewhere = ev[~ev["bus_stop"].isin(charged_at) & ev["depart_s"].notna()]
    assert (elsewhere["soc_depart"] <= elsewhere["soc_arrive"] + 1e-9).all()  # standing without a charger only drains
    for name, g in ses.groupby("charger"):
        assert len(g) == ch.loc[name, "sessions"]
        assert g["energy_dc_kwh"].sum() == pytest.approx(ch.loc[name, "energy_dc_kwh"], rel=1e-9)
        assert (g["end_s"] >= g["start_s"]).all()
    assert (ses["mean_kw"] <= pd.Series(ses["charger"]).map({"stop": 150.0, "depot": 40.0}) + 1e-6).all()


def test_a_run_folder_moved_elsewhere_reruns_from_its_record_to_identical_tables(runs, tmp_path):
    moved = tmp_path / "elsewhere" / "run"
    shutil.copytree(runs[10], moved)
    assert main(["rerun", str(moved), "--no-figures", "--quiet"]) == 0
    again = moved.parent / "run-rerun"  # the default: beside the run
    first, second = tables(runs[10]), tables(again)
    for t in TABLES:
        pd.testing.assert_frame_equal(first[t], second[t], obj=t)
    rec = json.loads((again / "run.json").read_text())
    assert rec["config"] == json.loads((runs[10] / "run.json").read_text())["config"]


def test_rerun_refuses_a_changed_input_and_a_folder_without_a_record(runs, tmp_path, capsys):
    from ebussim.day.record import rerun

    moved = tmp_path / "run"
    shutil.copytree(runs[10], moved)
    (moved / "inputs" / "chargers.json").write_text('{"chargers": []}')
    with pytest.raises(ParameterError, match="inputs/chargers.json changed since the run"):
        rerun(moved, tmp_path / "again")
    assert not (tmp_path / "again").exists()
    (moved / "run.json").unlink()
    assert main(["rerun", str(moved), "--out", str(tmp_path / "again")]) == 2
    assert "holds no run.json" in capsys.readouterr().err


def test_optimise_records_its_settings(tmp_path):
    out = tmp_path / "opt"
    assert main(["optimise", "virtual", "--variants", "2000", "--chunk", "1000", "--workers", "1", "--seed", "5",
                 "--out", str(out), "--quiet"]) in (0, 1)
    rec = json.loads((out / "run.json").read_text())
    assert rec["command"] == "optimise" and rec["network"] == "virtual"
    assert (rec["settings"]["variants"], rec["settings"]["seed"], rec["settings"]["workers"]) == (2000, 5, 1)


def test_a_scenario_naming_files_outside_its_folder_is_copied_whole(tmp_path):
    from ebussim.day import simulate_day
    from ebussim.day.record import rerun

    scen = tmp_path / "scenario"
    shutil.copytree(ISRAEL, scen)
    cfg = next(scen.glob("*.sumocfg"))
    net = read_scenario(scen).net_file
    (tmp_path / "shared_net").mkdir()
    shutil.move(net, tmp_path / "shared_net" / net.name)
    cfg.write_text(cfg.read_text().replace(f'value="{net.name}"', f'value="../shared_net/{net.name}"'))
    assert read_scenario(scen).net_file.resolve() == (tmp_path / "shared_net" / net.name).resolve()
    first = simulate_day(scen, tmp_path / "run", closure=False)
    shutil.rmtree(scen)
    shutil.rmtree(tmp_path / "shared_net")
    copied = read_scenario(tmp_path / "run" / "inputs" / "scenario")
    assert copied.net_file.parent.name == "external" and copied.net_file.is_file()
    again = rerun(tmp_path / "run", tmp_path / "again")
    pd.testing.assert_frame_equal(first.trips, again.trips)
    pd.testing.assert_frame_equal(first.stop_events, again.stop_events)
