"""The runner of many days (ebussim.day.batch.run_many): one table on a process pool and on a
two-worker Dask LocalCluster (whose workers are daemonic), resuming a killed batch, reuse only of
complete runs of the same config.

Scenario: the shipped ``israel_2126_shapes`` (one bus, one trip; a day in about 1.5 s of wall
time, mostly the libsumo child's start)."""

import json
import multiprocessing as mp
import warnings
from pathlib import Path

import pandas as pd
import pytest

from ebussim.day import DayConfig
from ebussim.day.batch import HEADLINE, PLACE_COLUMNS, TABLE, TIME_COLUMNS, Job, run_many
from ebussim.errors import ParameterError
from ebussim.report.batch_figures import write_batch_figures

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "sumo_networks" / "israel_2126_shapes"
#: Chosen: four temperatures (heating below 18 degC, none between the set-points, cooling above
#: 24 degC) and two SOCs at pull-out; byd_k9 has the 12 m class's HVAC (vehicles.csv), so the
#: temperature shows in kWh/km (the scenario's own bus, the reference's, has none).
AMBIENT_C = (-10.0, 0.0, 20.0, 35.0)
SOC_START = (1.0, 0.8)
VEHICLE = "byd_k9"


def eight_jobs():
    return [Job(f"t{a:+g}_soc{s:g}", SCENARIO, DayConfig(vehicle_id=VEHICLE, ambient_c=a, soc_start=s))
            for a in AMBIENT_C for s in SOC_START]


def results_only(table: pd.DataFrame) -> pd.DataFrame:
    """Without when and where a run ran (a reused row has no host: this batch did not run it)."""
    return table.drop(columns=[*TIME_COLUMNS, *PLACE_COLUMNS]).reset_index(drop=True)


def start_times(root: Path, names) -> dict:
    return {n: json.loads((root / n / "run_status.json").read_text())["start_utc"] for n in names}


def _daemon() -> bool:
    return mp.current_process().daemon


@pytest.fixture(scope="module")
def dask_client():
    """A two-worker Dask LocalCluster with default (daemonic) worker processes."""
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=40) as cluster, distributed.Client(cluster) as client:
        yield client


def test_pool_and_dask_give_the_same_table(tmp_path, dask_client):
    jobs = eight_jobs()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no job may fail or warn
        pool = run_many(jobs, tmp_path / "pool", workers=2, progress=False)
    assert pool.simulated == [j.name for j in jobs] and pool.reused == [] and pool.failed == []
    t = pool.table
    assert list(t["name"]) == [j.name for j in jobs]
    assert {"ambient_c", "soc_start"} <= set(t.columns) and "seed" not in t.columns  # only what varies
    assert (t["status"] == "complete").all() and not t["reused"].any()
    assert t[list(HEADLINE)].notna().all().all()
    # the jobs differ in what they should: a lower SOC at pull-out ends lower, heating and cooling
    # cost energy next to mild weather, and the table is on disk
    by = t.set_index(["ambient_c", "soc_start"])
    for a in AMBIENT_C:
        assert by.loc[(a, 0.8), "soc_min"] < by.loc[(a, 1.0), "soc_min"]
    for s in SOC_START:
        e = by.xs(s, level="soc_start")["revenue_kwh_per_km"]
        assert e[-10.0] > e[0.0] > e[20.0] < e[35.0]
    pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "pool" / TABLE), t)
    figs = write_batch_figures(t, tmp_path / "figures")
    assert [p.name for p in figs] == ["batch_soc_start.png", "batch_ambient_c.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in figs)

    assert all(dask_client.run(_daemon).values())  # Dask's workers are daemonic: the case the runner must handle
    dask = run_many(jobs, tmp_path / "dask", scheduler=dask_client, progress=False)
    assert dask.simulated == [j.name for j in jobs] and dask.failed == []
    pd.testing.assert_frame_equal(results_only(dask.table), results_only(t))


def test_a_dask_job_stops_when_the_batch_stops(tmp_path, dask_client):
    """The batch's stop event (set by run_many on SIGINT/SIGTERM): a task not yet begun does not
    run; a running day is SIGTERMed in its process and marks its folder stopped."""
    import time

    from distributed import Event

    from ebussim.day.batch import _dask_job

    job = Job("th", ROOT / "sumo_networks" / "terre_haute_shapes")  # a 9-bus day: about 4 s in SUMO
    stop = Event("test-batch-stop-before", client=dask_client)
    stop.set()
    early = dask_client.submit(_dask_job, job, str(tmp_path / "early"), stop.name, pure=False).result()
    assert early["status"] == "cancelled" and not (tmp_path / "early").exists()

    stop = Event("test-batch-stop-during", client=dask_client)
    fut = dask_client.submit(_dask_job, job, str(tmp_path / "during"), stop.name, pure=False)
    deadline = time.monotonic() + 60
    while not (tmp_path / "during" / "run.sumocfg").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)  # the libsumo child is stepping by now
    stop.set()
    out = fut.result(timeout=60)
    assert out["status"] == "stopped", out
    marker = json.loads((tmp_path / "during" / "run_status.json").read_text())
    assert marker["status"] == "stopped", marker


def _pool_worker_daemonic() -> bool:
    import concurrent.futures as cf

    with cf.ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
        return pool.submit(_daemon).result()


def test_pool_workers_may_have_children():
    assert _pool_worker_daemonic() is False  # so simulate_day's libsumo child can start in a pool worker


def test_a_killed_batch_resumes_with_exactly_the_remaining_runs(tmp_path):
    jobs = eight_jobs()
    first = run_many(jobs[:3], tmp_path, workers=2, progress=False)  # a batch "killed" after 3 runs
    assert first.simulated == [j.name for j in jobs[:3]]
    before = start_times(tmp_path, first.simulated)
    # one more run was cut short: its folder says stopped, so it is run again
    stopped = tmp_path / jobs[3].name
    stopped.mkdir()
    (stopped / "run_status.json").write_text(json.dumps({"status": "stopped", "command": "simulate",
                                                         "start_utc": "2026-01-01T00:00:00Z"}))
    again = run_many(jobs, tmp_path, workers=2, progress=False)
    assert again.reused == [j.name for j in jobs[:3]]
    assert again.simulated == [j.name for j in jobs[3:]]
    assert list(again.table["reused"]) == [True] * 3 + [False] * 5
    assert (again.table["status"] == "complete").all()
    assert start_times(tmp_path, again.reused) == before  # the reused folders were not touched
    assert start_times(tmp_path, [jobs[3].name])[jobs[3].name] != "2026-01-01T00:00:00Z"
    # the reused rows are the runs' own numbers: the same as the first batch found
    pd.testing.assert_frame_equal(results_only(again.table.iloc[:3]).drop(columns="reused"),
                                  results_only(first.table).drop(columns="reused"), check_dtype=False)

    # a third call simulates nothing; a changed config is simulated again (into its folder, overwritten)
    third = run_many(jobs, tmp_path, workers=2, progress=False)
    assert third.simulated == [] and len(third.reused) == 8
    changed = [*jobs[:7], Job(jobs[7].name, SCENARIO, jobs[7].config.replace(reserve_soc=0.25))]
    fourth = run_many(changed, tmp_path, workers=1, progress=False)
    assert fourth.simulated == [jobs[7].name] and len(fourth.reused) == 7


def test_bad_jobs_are_refused_before_anything_runs(tmp_path):
    with pytest.raises(ParameterError, match="given twice"):
        run_many([Job("a", SCENARIO), Job("a", SCENARIO)], tmp_path)
    with pytest.raises(ParameterError, match="folder name"):
        Job("../x", SCENARIO)
    with pytest.raises(ParameterError, match="DayConfig"):
        Job("x", SCENARIO, {"ambient_c": 3})
    with pytest.raises(ParameterError, match="scenario folder"):
        run_many([Job("a", SCENARIO)], SCENARIO)
    assert not any(tmp_path.iterdir())


def test_a_failing_job_is_a_row_and_the_others_run(tmp_path):
    jobs = [Job("ok", SCENARIO), Job("missing", tmp_path / "no_such_scenario")]
    with pytest.warns(UserWarning, match="1 of 2 jobs failed"):
        r = run_many(jobs, tmp_path / "runs", workers=1, progress=False)
    assert r.simulated == ["ok"] and r.failed == ["missing"]
    row = r.table.set_index("name").loc["missing"]
    assert row["status"] == "failed" and "no_such_scenario" in row["message"]


STOP_SCRIPT = """
import sys
from ebussim.day import DayConfig
from ebussim.day.batch import Job, run_many
from ebussim.errors import RunStopped

if __name__ == "__main__":
    jobs = [Job(f"s{i}", sys.argv[2], DayConfig(seed=i)) for i in range(6)]
    try:
        run_many(jobs, sys.argv[1], workers=2, progress=False)
    except RunStopped as e:
        print(e, file=sys.stderr)
        sys.exit(130)
"""


def test_a_stopped_batch_keeps_its_finished_runs_and_resumes(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time

    script = tmp_path / "batch.py"
    script.write_text(STOP_SCRIPT)
    root = tmp_path / "runs"
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    proc = subprocess.Popen([sys.executable, str(script), str(root), str(SCENARIO)], env=env,
                            stderr=subprocess.PIPE, text=True)
    names = [f"s{i}" for i in range(6)]

    def statuses():
        out = {}
        for n in names:
            try:
                out[n] = json.loads((root / n / "run_status.json").read_text())["status"]
            except (OSError, ValueError, KeyError):
                out[n] = None
        return out

    deadline = time.monotonic() + 120
    # Signal once a run is complete and another is running: between two jobs (both workers just done)
    # no run would be there to be stopped, and the test once failed on that race, not on the batch.
    while (not {"complete", "running"} <= set(statuses().values()) and proc.poll() is None
           and time.monotonic() < deadline):
        time.sleep(0.05)
    complete_before = list(statuses().values()).count("complete")
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=90)
    assert proc.returncode == 130, err
    assert "batch stopped" in err and "run the same jobs again" in err
    st = statuses()
    assert "running" not in st.values()  # every run the signal caught is marked stopped
    done = [n for n in names if st[n] == "complete"]
    assert 1 <= len(done) < len(names)
    # the stop starts no further job: only the two running when it came have folders besides the finished ones
    assert "stopped" in st.values()
    assert sum(v is not None for v in st.values()) <= complete_before + 2
    table = pd.read_parquet(root / TABLE)  # the table so far is written
    assert list(table.loc[table["status"] == "complete", "name"]) == done

    jobs = [Job(f"s{i}", SCENARIO, DayConfig(seed=i)) for i in range(6)]
    again = run_many(jobs, root, workers=2, progress=False)
    assert again.reused == done and again.simulated == [n for n in names if n not in done]
    assert (again.table["status"] == "complete").all()


def test_the_table_has_a_row_per_job_even_without_runs(tmp_path):
    from ebussim.day.batch import batch_table

    jobs = [Job("a", SCENARIO, DayConfig(traffic="light")), Job("b", SCENARIO, DayConfig(traffic=100.0)),
            Job("c", SCENARIO)]
    t = batch_table(jobs, tmp_path)
    assert list(t["name"]) == ["a", "b", "c"] and list(t["status"]) == ["missing"] * 3
    assert list(t.columns[:2]) == ["name", "traffic"]  # only the varying field
    assert t.loc[0, "traffic"] == "light" and t.loc[1, "traffic"] == "100.0"  # a word and a number: as text
    t.to_parquet(tmp_path / "t.parquet")  # one type per column
