"""Scenario files run end to end (ebussim.spec.run): a shipped file, build reuse and rebuild,
a comparison of two files that differ in one value, a sweep that resumes, the pool and Dask
giving the same table, and a script without a ``__main__`` guard.

Small days: the shipped ``israel_2126_shapes`` (one bus, one trip, about 1.5 s a day) and the
case study (5 buses)."""

import dataclasses
import json
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import pandas as pd
import pytest

from ebussim.day.batch import TIME_COLUMNS
from ebussim.spec import RunSpec, compare, run
from ebussim.spec.runner import scenario_folder

ROOT = Path(__file__).resolve().parents[1]
ISRAEL = ROOT / "sumo_networks" / "israel_2126_shapes"
CASE = ROOT / "sumo_networks" / "platon_case_study"


def israel(**sections) -> RunSpec:
    return RunSpec.from_dict({"network": {"scenario": str(ISRAEL)}, "fleet": {"vehicle": "byd_k9"}, **sections})


def test_the_case_study_file_runs_and_an_unchanged_build_is_reused(tmp_path):
    cache = tmp_path / "cache"
    lines = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        first = run(CASE / "case_study.toml", tmp_path / "a", build_cache=cache, progress=False, notify=lines.append)
    (b1,) = first.builds
    assert not b1.reused and "built (hash" in lines[0]
    s = first.summary.iloc[0]
    assert s["trips_complete"] == s["trips"] == 180 and s["stranded"] == 0
    assert (tmp_path / "a" / "report.html").is_file() and (tmp_path / "a" / "figures" / "soc_B1.png").is_file()
    # run.toml is the resolved scenario: it reads back to the same RunSpec, and runs the same day
    again = RunSpec.from_toml(tmp_path / "a" / "run.toml")
    assert again.to_dict() == first.spec.to_dict()
    # the build is the shipped scenario's (the same trips and blocks as tools/build_case_study.py)
    for f in ("trips.csv", "blocks.csv", "buses.rou.xml"):
        assert (b1.folder / f).read_bytes() == (CASE / f).read_bytes()

    lines.clear()
    short = again.with_values({"simulation.end_s": 21600.0})  # the same build, a shorter day
    second = run(short, tmp_path / "b", build_cache=cache, progress=False, notify=lines.append, report=False,
                 figures=False)
    (b2,) = second.builds
    assert b2.reused and b2.folder == b1.folder and b2.built_s == b1.built_s
    assert lines == [f"{tmp_path / 'a' / 'run.toml'}: build reused (hash {b1.key[:12]}…, built in {b1.built_s:.1f} s) "
                     f"-> {b1.folder}"]
    # one input changed (a byte of the feed, or an option): another build
    feed = tmp_path / "gtfs"
    shutil.copytree(CASE / "gtfs", feed)
    (feed / "agency.txt").write_text((feed / "agency.txt").read_text() + "\n")
    moved = dataclasses.replace(short, network=dataclasses.replace(short.network, feed=str(feed)))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        folder, b3 = scenario_folder(moved, build_cache=cache)
    assert not b3.reused and b3.key != b1.key and folder != b1.folder


def test_two_files_that_differ_in_one_value_differ_in_exactly_that_input(tmp_path, capsys):
    a = tmp_path / "small.toml"
    b = tmp_path / "large.toml"
    base = f'[network]\nscenario = "{ISRAEL}"\n[fleet]\nvehicle = "byd_k9"\nbattery_kwh = {{}}\n'
    a.write_text(base.format(250))
    b.write_text(base.format(400))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        table = compare([a, b], tmp_path / "cmp", progress=False)
    inputs = [k for k in table.index if str(k).startswith("input: ")]
    assert inputs == ["input: fleet.battery_kwh"]
    assert list(table.loc["input: fleet.battery_kwh"]) == [250.0, 400.0]
    assert table.loc["soc_min", "small"] < table.loc["soc_min", "large"]  # the same energy from a smaller pack
    assert (tmp_path / "cmp" / "comparison.html").is_file()
    # given again, the scenario files' runs are reused (their run.toml is the same resolved scenario)
    said = []
    compare([a, b], tmp_path / "cmp", progress=False, notify=said.append)
    assert len(said) == 2 and all("run reused" in s for s in said)
    # and `ebussim compare` takes the scenario files as they are (reusing the same runs)
    from ebussim.cli import main

    assert main(["compare", str(a), str(b), "--out", str(tmp_path / "cmp"), "--quiet"]) == 0
    printed = capsys.readouterr().out
    assert "run reused" in printed and "fleet.battery_kwh" in printed


def _starts(root, names):
    return {n: json.loads((root / n / "run_status.json").read_text())["start_utc"] for n in names}


def test_a_killed_sweep_rerun_simulates_exactly_the_remaining_runs(tmp_path):
    out = tmp_path / "sweep"
    part = israel(sweep={"weather.ambient_c": [0, 20]})
    first = run(part, out, workers=2, progress=False)  # as if killed after these two
    assert first.batch.simulated == ["ambient_c=0", "ambient_c=20"]
    before = _starts(out, first.batch.simulated)
    full = israel(sweep={"weather.ambient_c": [-10, 0, 10, 20, 30]})
    # and one run was cut short: its folder says stopped
    cut = out / "ambient_c=10"
    cut.mkdir()
    (cut / "run_status.json").write_text(json.dumps({"status": "stopped", "command": "simulate",
                                                     "start_utc": "2026-01-01T00:00:00Z"}))
    again = run(full, out, workers=2, progress=False)
    assert again.batch.reused == ["ambient_c=0", "ambient_c=20"]
    assert again.batch.simulated == ["ambient_c=-10", "ambient_c=10", "ambient_c=30"]
    assert _starts(out, again.batch.reused) == before
    t = again.summary
    assert list(t["name"]) == [f"ambient_c={a}" for a in (-10, 0, 10, 20, 30)] and (t["status"] == "complete").all()
    # every run folder has its own run.toml, which is that run's scenario, and its report; a reused run's
    # report is the one it had
    first_report = (out / "ambient_c=0" / "report.html").stat().st_mtime_ns
    for name, one in full.runs():
        assert RunSpec.from_toml(out / name / "run.toml").to_dict() == one.to_dict()
        assert 'id="soc-fleet"' in (out / name / "report.html").read_text(encoding="utf-8")
    assert RunSpec.from_toml(out / "sweep.toml").to_dict() == full.to_dict()
    assert (out / "runs.parquet").is_file() and (out / "batch_ambient_c.png").is_file()
    assert set(again.trips["run"]) == set(t["name"])
    # the byd_k9's HVAC: heating below 18 degC, cooling above 24 degC; mild weather costs least
    e = t.set_index("ambient_c")["revenue_kwh_per_km"]
    assert e[-10.0] > e[0.0] > e[10.0] > e[20.0] < e[30.0]
    third = run(full, out, workers=2, progress=False)
    assert third.batch.simulated == [] and len(third.batch.reused) == 5
    assert (out / "ambient_c=0" / "report.html").stat().st_mtime_ns == first_report


EIGHT = {"weather.ambient_c": [-10, 0, 20, 35], "fleet.soc_start": [1.0, 0.8]}


def test_a_sweep_of_eight_on_dask_gives_the_pool_s_table(tmp_path):
    distributed = pytest.importorskip("distributed")
    spec = israel(sweep=EIGHT)
    pool = run(spec, tmp_path / "pool", workers=2, progress=False)
    assert len(pool.batch.simulated) == 8
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as client:
        dask = run(spec, tmp_path / "dask", scheduler=client, progress=False)
    assert len(dask.batch.simulated) == 8
    pd.testing.assert_frame_equal(dask.summary.drop(columns=list(TIME_COLUMNS)),
                                  pool.summary.drop(columns=list(TIME_COLUMNS)))


SCRIPT = """
from ebussim.spec import RunSpec, run

spec = RunSpec.from_dict({{"network": {{"scenario": {scen!r}}}, "fleet": {{"vehicle": "byd_k9"}}}})
one = run(spec, "one", progress=False, report=False)
print("one", round(float(one.summary["revenue_kwh_per_km"].iloc[0]), 6))
many = run(RunSpec.from_dict(
    {{"network": {{"scenario": {scen!r}}}, "sweep": {{"weather.ambient_c": [0, 20]}}}}), "many", workers=2, progress=False)
print("many", list(many.summary["status"]))
"""


def test_a_script_without_a_main_guard_runs(tmp_path):
    script = tmp_path / "plain_script.py"
    script.write_text(SCRIPT.format(scen=str(ISRAEL)))
    import os

    import ebussim

    here = str(Path(ebussim.__file__).resolve().parents[1])  # this ebussim, from any working folder
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (here, os.environ.get("PYTHONPATH")) if p)}
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=300, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    assert r.stdout.count("one ") == 1 and "many ['complete', 'complete']" in r.stdout  # the script ran once
    assert (tmp_path / "one" / "run.toml").is_file()


def test_cli_run_prints_the_day_refuses_an_earlier_run_and_overwrites_it(tmp_path, capsys):
    from ebussim.cli import main

    toml = tmp_path / "israel.toml"
    toml.write_text(f'title = "one bus"\n[network]\nscenario = "{ISRAEL}"\n[fleet]\nvehicle = "byd_k9"\n')
    out = tmp_path / "run"
    assert main(["run", str(toml), "--out", str(out), "--quiet"]) == 0
    text = capsys.readouterr().out
    assert "1 buses, 1 of 1 trips complete" in text and f"report -> {out / 'report.html'}" in text
    assert main(["run", str(toml), "--out", str(out), "--quiet"]) == 2
    assert "pass --overwrite" in capsys.readouterr().err
    assert main(["run", str(toml), "--out", str(out), "--quiet", "--overwrite"]) == 0


def test_optimise_hands_the_day_to_the_optimiser(tmp_path):
    """[optimise]: the day-based optimiser's closed loop (ebussim.optimise.closed_loop) into RUN/optimise/."""
    spec = RunSpec.from_toml(CASE / "optimise.toml")  # the shipped file
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = run(spec, tmp_path / "o", progress=False, figures=False)
    summary = json.loads((tmp_path / "o" / "optimise" / "summary.json").read_text())
    assert r.optimised is not None and summary and r.notes[0].startswith(f"optimised into {tmp_path / 'o' / 'optimise'}")
    assert (tmp_path / "o" / "optimise" / "chargers.json").is_file()
    assert 'id="cost"' in (tmp_path / "o" / "report.html").read_text()  # the report shows the optimiser's answer


def test_a_sweep_killed_by_a_signal_resumes_with_exactly_the_unfinished_runs(tmp_path):
    """`ebussim run` of a sweep, SIGTERMed once its first run is complete (exit 130, the finished
    runs stay complete), then the same command: exactly the runs that were not complete are simulated."""
    import os
    import signal
    import time

    import ebussim
    from ebussim.runfolder import read_status

    toml = tmp_path / "sweep.toml"
    toml.write_text(f'[network]\nscenario = "{ISRAEL}"\n[fleet]\nvehicle = "byd_k9"\n'
                    '[sweep]\n"weather.ambient_c" = [-10, 0, 10, 20]\n')
    out = tmp_path / "out"
    names = ["ambient_c=-10", "ambient_c=0", "ambient_c=10", "ambient_c=20"]
    here = str(Path(ebussim.__file__).resolve().parents[1])
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (here, os.environ.get("PYTHONPATH")) if p)}
    proc = subprocess.Popen([sys.executable, "-m", "ebussim.cli", "run", str(toml), "--out", str(out), "--workers", "1",
                             "--quiet"], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if any((read_status(out / n) or {}).get("status") == "complete" for n in names):
            break
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err[-2000:]
    done = [n for n in names if (read_status(out / n) or {}).get("status") == "complete"]
    assert 1 <= len(done) < len(names)
    again = run(toml, out, workers=1, progress=False)
    assert again.batch.reused == done
    assert again.batch.simulated == [n for n in names if n not in done]
    assert (again.summary["status"] == "complete").all()
