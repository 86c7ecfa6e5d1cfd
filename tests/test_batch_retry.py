"""Lost workers (ebussim.day.batch.run_many): a worker killed during a batch has its jobs run
again, on the process pool (a fresh pool) and on a Dask LocalCluster (the scheduler), and both
give the same table as each other; a job that fails by itself is not run again; the retry never
races the lost run (its processes are gone, nothing writes the folders after the batch).

Scenario: the shipped ``israel_2126_shapes`` (one bus, one trip; a day in about 1.5 s of wall
time, mostly the libsumo child's start), three temperatures so that every row differs."""

import os
import signal
import subprocess
import sys
import threading
import time
import warnings
from pathlib import Path

import pandas as pd
import pytest

from ebussim.day import DayConfig
from ebussim.day.batch import (MAX_RETRIES, PLACE_COLUMNS, TIME_COLUMNS, Job, _FolderLock, _wait_for_lost_run,
                               local_workers, run_many, running_jobs, writers)
from ebussim.errors import ParameterError

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "sumo_networks" / "israel_2126_shapes"
#: Chosen: temperatures with heating, none and cooling (byd_k9 has the 12 m class's HVAC), so each row differs.
AMBIENT_C = (-10.0, 20.0, 35.0)


def jobs(tmp_path):
    good = [Job(f"t{a:+g}", SCENARIO, DayConfig(vehicle_id="byd_k9", ambient_c=a)) for a in AMBIENT_C]
    return [Job("bad", tmp_path / "no_such_scenario"), *good]  # fails by itself: its failure is not retried


def _state(pid: int) -> str | None:
    """A process's state letter (Z: a zombie, ended), None if it is gone."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return None


def _parent(pid: int) -> int:
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])


class Killer(threading.Thread):
    """SIGKILLs, once, the worker of the first job whose day has started SUMO: the process that runs
    it (a pool worker) or, ``parent``, that process's parent (the Dask worker of a job's process)."""

    def __init__(self, root: Path, parent: bool):
        super().__init__(daemon=True)
        self.root, self.parent = root, parent
        self.killed = None  # (job, pid that ran its day, pid killed)

    def run(self):
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            for name, pid in running_jobs(self.root).items():
                try:
                    victim = _parent(pid) if self.parent else pid
                    os.kill(victim, signal.SIGKILL)
                except (OSError, ValueError):  # it ended between the look and the kill: take the next
                    continue
                self.killed = (name, pid, victim)
                return
            time.sleep(0.02)


def killed_batch(tmp_path, where: str, **kw):
    root = tmp_path / where
    killer = Killer(root, parent=where == "dask")
    killer.start()
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = run_many(jobs(tmp_path), root, workers=2, progress=False, **kw)
    killer.join()
    assert killer.killed is not None, "no worker was killed: the test did not test anything"
    return result, killer.killed, [str(w.message) for w in caught]


def results(table: pd.DataFrame) -> pd.DataFrame:
    return table.drop(columns=[*TIME_COLUMNS, *PLACE_COLUMNS]).reset_index(drop=True)


def test_a_killed_worker_s_jobs_run_again_and_the_pool_and_the_cluster_agree(tmp_path):
    pytest.importorskip("distributed")
    pool, (p_job, p_pid, _), p_warn = killed_batch(tmp_path, "pool")
    dask, (d_job, d_pid, d_worker), d_warn = killed_batch(tmp_path, "dask", scheduler="local:2")
    good = [f"t{a:+g}" for a in AMBIENT_C]
    for r, job, w in ((pool, p_job, p_warn), (dask, d_job, d_warn)):
        t = r.table.set_index("name")
        assert r.simulated == good and r.failed == ["bad"] and list(t.index) == ["bad", *good]
        assert (t.loc[good, "status"] == "complete").all() and t.loc["bad", "status"] == "failed"
        assert t.loc[job, "retries"] >= 1  # the killed job was run again, and its row is the retry's
        # bad input is not run again for failing; on Dask the scheduler's count would take one
        # if the task happened to be queued on the lost worker
        assert t.loc["bad", "retries"] <= (1 if r is dask else 0)
        assert t["retries"].max() <= MAX_RETRIES
        assert any("run again after their worker was lost" in m for m in w)
        assert not running_jobs(r.out_root)
        for n in good:  # nothing of a lost run still writes a folder
            assert writers(r.out_root / n) == []
    # the processes that ran the killed days died with their workers, not orphaned
    assert _state(p_pid) in (None, "Z") and _state(d_worker) in (None, "Z") and _state(d_pid) in (None, "Z")
    # same jobs, same table, whatever ran them and whichever worker was lost
    pd.testing.assert_frame_equal(results(dask.table), results(pool.table))
    assert pool.table.loc[pool.table["name"] != "bad", "revenue_kwh_per_km"].nunique() == len(good)


def test_local_cluster_sizes_are_checked():
    assert local_workers("local:3") == 3 and local_workers("local", 2) == 2
    assert local_workers("tcp://10.0.0.5:8786") is None and local_workers(None) is None
    for bad in ("local:0", "local:x", "local:"):
        with pytest.raises(ParameterError, match="local:N"):
            local_workers(bad)


def test_a_writer_of_a_folder_is_found_and_a_reader_is_not(tmp_path):
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "sumo.log").write_text("x")
    code = "import sys, time; f = open(sys.argv[1], sys.argv[2]); print('open', flush=True); time.sleep(30)"
    for mode, found in (("a", True), ("r", False)):
        p = subprocess.Popen([sys.executable, "-c", code, str(tmp_path / "run" / "sumo.log"), mode],
                             stdout=subprocess.PIPE, text=True)
        try:
            assert p.stdout.readline() == "open\n"
            assert (p.pid in writers(tmp_path / "run")) is found
            assert writers(tmp_path) == ([p.pid] if found else [])  # a file in a folder below counts
        finally:
            p.kill()
            p.wait()
    assert writers(tmp_path / "run") == []


def test_a_job_waits_for_the_lock_of_a_lost_run_and_says_when_it_cannot(tmp_path):
    out = tmp_path / "j"
    held = _FolderLock(out)
    assert held.acquire(1.0)
    try:
        t0 = time.monotonic()
        busy = _wait_for_lost_run(out, _FolderLock(out), timeout_s=0.5)
        assert "still holds its lock" in busy and time.monotonic() - t0 >= 0.5
    finally:
        held.release()
    mine = _FolderLock(out)
    try:
        assert _wait_for_lost_run(out, mine, timeout_s=0.5) == ""  # free now (and no folder: nothing to wait for)
    finally:
        mine.release()


def test_the_place_columns_are_no_parameter_of_the_batch_figures():
    from ebussim.report.batch_figures import numeric_parameters

    t = pd.DataFrame({"name": ["a", "b"], "ambient_c": [0.0, 20.0], "status": ["complete"] * 2, "wall_s": [1.0, 2.0],
                      "host": ["h", "h"], "retries": [0, 1]})
    assert numeric_parameters(t) == ["ambient_c"]  # a figure per swept value, none of retries
