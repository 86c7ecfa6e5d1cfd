"""SIGINT (Ctrl-C) and SIGTERM during ``ebussim simulate`` and ``ebussim optimise`` on a pool.

Each command runs as a subprocess in its own session, as in a terminal; SIGINT goes to the
whole process group (what Ctrl-C does), SIGTERM to the ebussim process only (what ``kill``
does). Then: exit code 130, one line on stderr and no traceback, no process of the session
left, the run folder marked ``stopped``, and a rerun into it with ``--overwrite`` that gives
the same tables as a run never interrupted.
"""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
TH = ROOT / "sumo_networks" / "terre_haute_shapes"  # a whole day in about 5 s: 18 series chunks
DAY = ["--end-s", "43200"]  # until noon: 8 chunks, enough to stop in the middle
TABLES = ("trips.csv", "blocks.csv", "chargers.csv", "stranded.csv", "overnight.csv")
SIGNALS = {"SIGINT": signal.SIGINT, "SIGTERM": signal.SIGTERM}


def ebussim(*args) -> list:
    return [sys.executable, "-m", "ebussim.cli", *map(str, args)]


def start(args, err_file: Path):
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src") + os.pathsep + os.environ.get("PYTHONPATH", "")}
    err = open(err_file, "w")
    proc = subprocess.Popen(ebussim(*args), stdout=subprocess.DEVNULL, stderr=err, env=env, start_new_session=True)
    err.close()
    return proc


def send(proc, name: str) -> None:
    if name == "SIGINT":
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C: the terminal signals the whole foreground group
    else:
        os.kill(proc.pid, signal.SIGTERM)  # kill -TERM PID: the parent only


def wait_until(cond, what: str, timeout_s: float = 90.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not cond():
        if time.monotonic() > deadline:
            pytest.fail(f"gave up waiting for {what}")
        time.sleep(0.05)


def session_processes(sid: int) -> list:
    """Processes still alive in the session ``sid`` (the subprocess's own: children stay in it)."""
    left = []
    for d in Path("/proc").iterdir():
        if not d.name.isdigit():
            continue
        try:
            stat = (d / "stat").read_text()
            cmd = (d / "cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()  # state ppid pgrp session ...
        if int(fields[3]) == sid and fields[0] != "Z":
            left.append(f"{d.name}: {cmd}")
    return left


def check_stopped(proc, err_file: Path, out: Path, headline: str) -> str:
    try:
        proc.wait(timeout=30)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        pytest.fail("the run did not stop within 30 s of the signal")
    err = err_file.read_text()
    assert proc.returncode == 130, err
    assert "Traceback" not in err, err
    last = [ln for ln in err.replace("\r", "\n").splitlines() if ln.strip()][-1]
    assert last.startswith(f"ebussim: {headline}") and last.endswith("status: stopped"), err
    assert err.count("ebussim:") == 1, err
    time.sleep(0.2)
    assert session_processes(proc.pid) == [], "processes left behind"
    st = json.loads((out / "run_status.json").read_text())
    assert st["status"] == "stopped" and st["message"] == last[len("ebussim: "):]
    assert not list(out.glob("*.pid"))
    return last


@pytest.fixture(scope="module")
def th_day(tmp_path_factory):
    """Terre Haute's day until noon, never interrupted."""
    out = tmp_path_factory.mktemp("signals") / "whole"
    subprocess.run(ebussim("simulate", TH, "--out", out, "--no-figures", "--quiet", *DAY), check=True, capture_output=True,
                   env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    return out


@pytest.mark.sumo
@pytest.mark.parametrize("name", SIGNALS)
def test_a_signal_stops_simulate_and_its_child_and_a_rerun_is_the_same(tmp_path, th_day, name):
    out = tmp_path / "out"
    err = tmp_path / "stderr.txt"
    proc = start(["simulate", TH, "--out", out, "--no-figures", *DAY], err)
    wait_until(lambda: (out / "series" / "part-000001.parquet").exists(), "the second series chunk")
    send(proc, name)
    last = check_stopped(proc, err, out, "simulation stopped at ")
    chunks = sorted(out.glob("series/part-*.parquet"))
    assert f"; {len(chunks)} series chunks kept in {out}" in last
    assert len(chunks) < len(list(th_day.glob("series/part-*.parquet"))), "stopped before the end of the day"
    assert not list(out.glob("series/.part-*")) and not (out / "summary.json").exists()
    for c in chunks:  # every chunk kept is whole and readable
        assert len(pd.read_parquet(c)) > 0
    # the rerun needs --overwrite, and then equals the uninterrupted day
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    again = subprocess.run(ebussim("simulate", TH, "--out", out, "--no-figures", "--quiet", *DAY), capture_output=True, text=True,
                           env=env)
    assert again.returncode == 2 and "--overwrite" in again.stderr
    subprocess.run(ebussim("simulate", TH, "--out", out, "--no-figures", "--quiet", "--overwrite", *DAY), check=True,
                   capture_output=True, env=env)
    assert json.loads((out / "run_status.json").read_text())["status"] == "complete"
    for t in TABLES:
        pd.testing.assert_frame_equal(pd.read_csv(out / t), pd.read_csv(th_day / t), check_exact=True)
    assert len(list(out.glob("series/part-*.parquet"))) == len(list(th_day.glob("series/part-*.parquet")))


OPT = ["optimise", "virtual", "--workers", "2", "--seed", "3"]
SAME = ("best_lines.csv", "best_stations.csv")


@pytest.mark.parametrize("name", SIGNALS)
def test_a_signal_stops_optimise_and_its_pool_and_a_rerun_is_the_same(tmp_path, name):
    out = tmp_path / "out"
    err = tmp_path / "stderr.txt"
    proc = start([*OPT, "--variants", "2000000", "--out", out], err)
    # The pool's workers are up (progress lines reach a log only every few seconds, and the
    # search may be half done by then): the signal falls while chunks are being computed.
    # (forked workers: the parent and two more processes in the session)
    wait_until(lambda: len(session_processes(proc.pid)) >= 3, "the pool's two workers")
    time.sleep(0.3)
    send(proc, name)
    last = check_stopped(proc, err, out, "Monte-Carlo search stopped after ")
    assert "of 2,000,000 variants" in last
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    run = lambda folder, *extra: subprocess.run(ebussim(*OPT, "--variants", "200000", "--quiet", "--out", folder, *extra),  # noqa: E731
                                                check=True, capture_output=True, env=env)
    run(out, "--overwrite")
    run(tmp_path / "whole")
    for t in SAME:
        pd.testing.assert_frame_equal(pd.read_csv(out / t), pd.read_csv(tmp_path / "whole" / t), check_exact=True)
    a, b = (json.loads((f / "summary.json").read_text()) for f in (out, tmp_path / "whole"))
    for s in (a, b):
        s.pop("mc_wall_s"), s.pop("mc_s_per_1e5_variants")
    assert a == b
    assert json.loads((out / "run_status.json").read_text())["status"] == "complete"


@pytest.mark.sumo
def test_the_simulation_child_ends_when_its_parent_is_killed(tmp_path, th_day):
    """SIGKILL cannot be handled: the child notices it lost its parent, flushes and ends; the
    marker still says ``running`` for a dead pid, and --overwrite may clear it."""
    out = tmp_path / "out"
    proc = start(["simulate", TH, "--out", out, "--no-figures", "--quiet", *DAY], tmp_path / "stderr.txt")
    wait_until(lambda: (out / "series" / "part-000001.parquet").exists(), "the second series chunk")
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    wait_until(lambda: session_processes(proc.pid) == [], "the orphaned child to end", timeout_s=15)
    chunks = sorted(out.glob("series/part-*.parquet"))
    assert len(chunks) < len(list(th_day.glob("series/part-*.parquet"))) and not list(out.glob("series/.part-*"))
    st = json.loads((out / "run_status.json").read_text())
    assert st["status"] == "running" and st["pid"] == proc.pid
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    subprocess.run(ebussim("simulate", TH, "--out", out, "--no-figures", "--quiet", "--overwrite", "--end-s", "21600"),
                   check=True, capture_output=True, env=env)
    assert json.loads((out / "run_status.json").read_text())["status"] == "complete"


def test_an_interrupt_of_the_search_in_this_process_says_how_far_it_got():
    """workers=1: the chunks run here; an interrupt between two of them is one RunStopped."""
    from ebussim.errors import RunStopped
    from ebussim.optimise.model import build_model
    from ebussim.optimise.montecarlo import monte_carlo
    from ebussim.optimise.network import virtual_network

    model = build_model(virtual_network(3))
    calls = []
    evaluate = model.evaluate

    def interrupted_second_time(*a, **k):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return evaluate(*a, **k)

    model.evaluate = interrupted_second_time
    with pytest.raises(RunStopped, match=r"^Monte-Carlo search stopped after 1,000 of 3,000 variants; no result written$"):
        monte_carlo(model, 3000, chunk=1000, workers=1, progress=False)
