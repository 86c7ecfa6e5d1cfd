"""The simulation's parts: one step loop with a typed result, the plugin's state set in __init__,
the series writer's chunks, and one runner for SUMO's tools with one error style."""

import ast
import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from ebussim.errors import SumoError
from ebussim.simulation.series import FLOAT64_COLUMNS, SERIES, SeriesWriter, clear_series, read_series, series_chunks

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "ebussim"
ISRAEL = ROOT / "sumo_networks" / "israel_2126_shapes" / "scenario.sumocfg"


# -- the series writer --

def _block(rng, n_steps, codes):
    return {k: rng.normal(size=(n_steps, len(codes))) for k in SERIES[2:]}


def test_the_series_writer_writes_whole_chunks_that_read_back_as_the_blocks(tmp_path):
    rng = np.random.default_rng(1)
    w = SeriesWriter(tmp_path, ["A", "B", "C"])
    w.flush()  # nothing added: no chunk
    assert w.files == [] and series_chunks(tmp_path) == []
    b1, b2 = _block(rng, 3, [0, 2]), _block(rng, 2, [1])
    w.add([1.0, 2.0, 3.0], np.array([0, 2]), b1)
    w.add([4.0, 5.0], np.array([1]), b2)
    seen = []
    w.flush(on_rows=lambda codes, data: seen.append((codes.copy(), data["soc"].copy())))
    w.add([6.0], np.array([0, 1, 2]), _block(rng, 1, [0, 1, 2]))
    w.flush()
    assert [Path(f) for f in w.files] == series_chunks(tmp_path) == [tmp_path / "series" / "part-000000.parquet",
                                                                      tmp_path / "series" / "part-000001.parquet"]
    assert not list((tmp_path / "series").glob(".*"))  # no hidden half-written file left
    first = pd.read_parquet(w.files[0])
    assert list(first.columns) == list(SERIES)
    assert first["time_s"].tolist() == [1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 4.0, 5.0]
    assert first["bus"].astype(str).tolist() == ["A", "C"] * 3 + ["B", "B"]
    assert list(first["bus"].cat.categories) == ["A", "B", "C"]
    for k in SERIES[2:]:
        expected = np.concatenate([b1[k].ravel(), b2[k].ravel()])
        assert first[k].dtype == (np.float64 if k in FLOAT64_COLUMNS else np.float32), k
        np.testing.assert_array_equal(first[k].to_numpy(), expected.astype(first[k].dtype))
    codes, soc = seen[0]  # the plugin's totals see the same rows, in float64
    assert codes.tolist() == [0, 2, 0, 2, 0, 2, 1, 1]
    np.testing.assert_array_equal(soc, np.concatenate([b1["soc"].ravel(), b2["soc"].ravel()]))
    assert len(read_series(tmp_path)) == 8 + 3
    clear_series(tmp_path)
    assert series_chunks(tmp_path) == []


def test_sumo_power_is_a_column_only_where_it_is_booked(tmp_path):
    rng = np.random.default_rng(2)
    w = SeriesWriter(tmp_path, ["A"], sumo_energy=True)
    w.add([1.0, 2.0], np.array([0]), _block(rng, 2, [0]), np.array([[10.0], [20.0]]))
    w.flush()
    s = read_series(tmp_path)
    assert list(s.columns) == [*SERIES, "sumo_power_w"] and s["sumo_power_w"].tolist() == [10.0, 20.0]


# -- the plugin: everything set in __init__, nothing injected from outside --

def _self_assignments(fn) -> set:
    out = set()
    for node in ast.walk(fn):
        targets = node.targets if isinstance(node, ast.Assign) else [node.target] if isinstance(
            node, (ast.AugAssign, ast.AnnAssign)) else []
        for t in targets:
            for el in (t.elts if isinstance(t, ast.Tuple) else [t]):
                if isinstance(el, ast.Attribute) and isinstance(el.value, ast.Name) and el.value.id == "self":
                    out.add(el.attr)
    return out


def test_every_plugin_attribute_is_set_in_init_and_no_module_sets_one_from_outside():
    tree = ast.parse((PACKAGE / "simulation" / "plugin.py").read_text())
    cls = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "EnergyPlugin")
    methods = {f.name: f for f in cls.body if isinstance(f, ast.FunctionDef)}
    in_init = _self_assignments(methods["__init__"])
    later = {a for name, f in methods.items() if name != "__init__" for a in _self_assignments(f)}
    assert later <= in_init, f"set outside __init__ only: {sorted(later - in_init)}"
    assert {"dt_s", "read_only"} <= in_init and {"road_soc", "road_bus"} <= later  # the check sees the methods' state
    for path in (PACKAGE / "simulation").glob("*.py"):  # e.g. plugin.dt = ..., plugin.read_only = True
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Assign):
                for t in node.targets:
                    if isinstance(t, ast.Attribute) and isinstance(t.value, ast.Name) and t.value.id == "plugin":
                        pytest.fail(f"{path.name}:{node.lineno} sets plugin.{t.attr} after construction")


def test_the_plugin_starts_with_its_buses_off_the_road(tmp_path):
    """Built without SUMO running (the getters are only looked up): every bus at the start SOC,
    none on the road, the step length and read-only switch as given."""
    from types import SimpleNamespace

    from ebussim.energy.kernel import KernelOptions
    from ebussim.simulation.plugin import EnergyPlugin, PluginConfig
    from ebussim.vehicle import bus_parameters, get_vehicle

    ls = SimpleNamespace(vehicle=SimpleNamespace(getSpeed=None, getPosition3D=None, getElectricityConsumption=None))
    bus = get_vehicle("solaris_urbino12_platon")
    cfg = PluginConfig(bus_names=("A", "B"), bus_of_vehicle={"bus_1": 0, "bus_2": 1, "bus_3": 1},
                       params=bus_parameters([bus, bus]), options=KernelOptions(), soc_start=0.8, read_only=True)
    p = EnergyPlugin(ls, cfg, tmp_path, dt_s=0.5)
    assert p.dt_s == 0.5 and p.read_only and p.on_road == [] and len(p.road_bus) == 0
    assert p.soc.tolist() == [0.8, 0.8] and p.vehicles_left.tolist() == [1, 2] and p.lowest_soc() == 0.8
    p.flush()  # nothing evaluated yet: no chunk
    assert p.series_files == [] and not (tmp_path / "series").exists()


# -- the one loop and its typed result --

@pytest.mark.skipif(not ISRAEL.is_file(), reason="the shipped Israel example is missing")
def test_a_session_answers_with_a_typed_result_and_stops_at_its_end_time(tmp_path):
    from ebussim.schedule.folder import read_scenario
    from ebussim.simulation.session import SessionResult, SessionSpec, run_day, run_session

    end_s = read_scenario(ISRAEL).begin_s + 300.0
    spec = SessionSpec(sumocfg=str(ISRAEL), sumo_args=("-c", str(ISRAEL), "--no-warnings", "true"),
                       parent_pid=os.getpid(), end_s=end_s, sumo_log=str(tmp_path / "sumo.log"), out_dir=str(tmp_path))
    status, r = run_session(spec, timeout_s=120, log_dir=tmp_path)
    assert status == "ok" and isinstance(r, SessionResult)
    assert r.end_s == end_s and r.steps == 300 and r.steps == round((r.end_s - r.begin_s) / r.dt_s) and r.buses is None and r.series == []
    assert 0.0 < r.sumo_s <= r.wall_s and r.plugin_s == 0.0
    assert (tmp_path / "sumo.log").stat().st_size > 0  # SUMO's own messages went to the log
    day = run_day(ISRAEL, end_s=end_s)
    assert (day.begin_s, day.end_s, day.steps) == (r.begin_s, r.end_s, r.steps)


# -- one runner for SUMO's tools --

def test_a_failing_tool_names_itself_its_exit_code_and_its_stderr():
    from ebussim.sumo import run_tool

    with pytest.raises(SumoError) as e:
        run_tool("netconvert", ["--no-such-option"], what="a test")
    msg = str(e.value)
    assert msg.startswith("netconvert failed on a test (exit code ") and "(exit code 0)" not in msg
    stderr_tail = msg.split("\n", 1)[1]  # after the command: netconvert's own words
    assert "no-such-option" in stderr_tail and "Quitting (on error)" in stderr_tail


def test_a_missing_tool_script_is_a_sumo_error():
    from ebussim.sumo import run_tool

    with pytest.raises(SumoError, match=r"SUMO tool .*noSuchTool\.py not found; reinstall with pip install eclipse-sumo"):
        run_tool("noSuchTool.py", [])


def test_a_chunk_that_cannot_be_written_is_an_error_at_its_flush(tmp_path):
    """A chunk the writer cannot write (here: a folder holds its file name) raises at its flush,
    not a silent loss, and the chunk before it stays on disk."""
    from ebussim.simulation.series import SERIES_DIR

    rng = np.random.default_rng(3)
    w = SeriesWriter(tmp_path, ["A"])
    w.add([1.0], np.array([0]), _block(rng, 1, [0]))
    w.flush()
    assert len(w.files) == 1
    (tmp_path / SERIES_DIR / "part-000001.parquet").mkdir()  # the next chunk's name is taken by a folder
    w.add([2.0], np.array([0]), _block(rng, 1, [0]))
    with pytest.raises(OSError):
        w.flush()
    assert read_series(tmp_path)["time_s"].tolist() == [1.0]
