"""A run folder holds one run and says how it ended (run_status.json); --overwrite clears only
such a folder; --out is never a scenario; a failure in the simulation child keeps its cause."""

import hashlib
import json
import shutil
from pathlib import Path

import pytest

from ebussim.cli import main
from ebussim.errors import EbussimError, InternalError, ParameterError, RunStopped, SumoError
from ebussim.runfolder import MARKER, RunFolder, is_scenario_folder, read_status

EXAMPLES = Path(__file__).resolve().parents[1] / "sumo_networks"
ISRAEL = EXAMPLES / "israel_2126_shapes"  # the smallest shipped scenario (one bus)
OPTIMISE = ["optimise", "virtual", "--variants", "2000", "--chunk", "1000", "--workers", "1", "--quiet"]


def digest(folder: Path) -> dict:
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(folder.rglob("*")) if p.is_file()}


# -- the marker's states --

def test_a_claimed_folder_is_running_then_complete(tmp_path):
    rf = RunFolder.claim(tmp_path / "new" / "run", "simulate")
    st = read_status(rf.path)
    assert st["status"] == "running" and st["command"] == "simulate" and st["end_utc"] is None
    with rf.running():
        assert read_status(rf.path)["status"] == "running"
    st = read_status(rf.path)
    assert st["status"] == "complete" and st["end_utc"] >= st["start_utc"] and "pid" not in st


def test_an_error_marks_the_run_failed_and_goes_on(tmp_path):
    rf = RunFolder.claim(tmp_path / "o", "optimise")
    with pytest.raises(ZeroDivisionError):
        with rf.running():
            1 / 0
    st = read_status(rf.path)
    assert st["status"] == "failed" and "ZeroDivisionError" in st["message"]


def test_a_stopped_run_is_marked_stopped_never_complete(tmp_path):
    rf = RunFolder.claim(tmp_path / "a", "simulate")
    with pytest.raises(RunStopped, match="at 07:12 simulated; status: stopped"):
        with rf.running():
            raise RunStopped("simulation stopped at 07:12 simulated")
    assert read_status(rf.path)["status"] == "stopped"
    rf = RunFolder.claim(tmp_path / "b", "simulate")
    with pytest.raises(RunStopped, match="stopped by SIGINT"):  # Ctrl-C outside any child: still one line
        with rf.running():
            raise KeyboardInterrupt
    assert read_status(rf.path)["status"] == "stopped"


def test_more_can_be_recorded_in_the_marker_and_is_kept(tmp_path):
    rf = RunFolder.claim(tmp_path / "o", "simulate")
    with rf.running():
        rf.update(scenario="x", seed=7)
    st = read_status(rf.path)
    assert (st["scenario"], st["seed"], st["status"]) == ("x", 7, "complete")


# -- what a run may write into --

def test_a_folder_of_another_run_is_refused_and_overwrite_clears_it(tmp_path, capsys):
    out = tmp_path / "o"
    assert main([*OPTIMISE, "--out", str(out)]) == 0
    assert read_status(out)["status"] == "complete"
    (out / "figures").mkdir()
    (out / "figures" / "left_over.png").write_bytes(b"old")
    before = digest(out)
    capsys.readouterr()
    assert main([*OPTIMISE, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "holds another run (optimise, status complete)" in err and "--overwrite" in err
    assert digest(out) == before
    assert main([*OPTIMISE, "--out", str(out), "--overwrite"]) == 0
    assert not (out / "figures").exists() and read_status(out)["status"] == "complete"
    assert (out / "summary.json").is_file()


@pytest.mark.parametrize("overwrite", [[], ["--overwrite"]])
def test_a_non_empty_folder_without_a_marker_is_refused_even_with_overwrite(tmp_path, capsys, overwrite):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "thesis.tex").write_text("precious")
    assert main([*OPTIMISE, "--out", str(out), *overwrite]) == 2
    err = capsys.readouterr().err
    assert "is not empty and holds no ebussim run" in err and MARKER in err
    assert [p.name for p in out.iterdir()] == ["thesis.tex"]


def test_an_empty_folder_or_a_new_one_is_fine(tmp_path):
    (tmp_path / "empty").mkdir()
    assert RunFolder.claim(tmp_path / "empty", "optimise").path == tmp_path / "empty"
    assert read_status(tmp_path / "empty")["status"] == "running"


def test_out_naming_a_file_is_a_clear_error(tmp_path):
    f = tmp_path / "file.txt"
    f.write_text("x")
    with pytest.raises(ParameterError, match="is a file, not a folder"):
        RunFolder.claim(f, "simulate")
    with pytest.raises(ParameterError, match="cannot create the folder"):
        RunFolder.claim(f / "below", "simulate")


@pytest.mark.parametrize("overwrite", [[], ["--overwrite"]])
def test_simulate_into_the_scenario_folder_refuses_and_leaves_it_untouched(tmp_path, capsys, overwrite):
    scen = tmp_path / "scen"
    shutil.copytree(ISRAEL, scen)
    before = digest(scen)
    assert main(["simulate", str(scen), "--out", str(scen), "--quiet", *overwrite]) == 2
    err = capsys.readouterr().err
    assert "is the scenario folder" in err and "give another --out" in err and "Traceback" not in err
    assert digest(scen) == before
    # another scenario as --out, even one that someone marked as a run folder
    other = tmp_path / "other"
    shutil.copytree(ISRAEL, other)
    (other / MARKER).write_text(json.dumps({"status": "complete", "command": "simulate"}))
    before = digest(other)
    assert main(["simulate", str(scen), "--out", str(other), "--quiet", *overwrite]) == 2
    assert "is a scenario folder" in capsys.readouterr().err
    assert digest(other) == before


def test_a_scenario_folder_is_recognised_and_a_run_folder_is_not(tmp_path):
    assert is_scenario_folder(ISRAEL)
    rf = RunFolder.claim(tmp_path / "run", "simulate")
    (rf.path / "run.sumocfg").write_text("<configuration/>")
    (rf.path / "trips.csv").write_text("trip_id\n")
    assert not is_scenario_folder(rf.path)


@pytest.mark.sumo
def test_a_run_folder_of_simulate_ends_complete_and_leaves_no_pid_file(tmp_path):
    from ebussim.day import simulate_day

    out = tmp_path / "o"
    simulate_day(ISRAEL, out, end_s=None, closure=False)
    st = read_status(out)
    assert st["status"] == "complete" and st["command"] == "simulate"
    assert not list(out.glob("*.pid"))
    with pytest.raises(ParameterError, match="pass --overwrite"):
        simulate_day(ISRAEL, out, closure=False)
    r = simulate_day(ISRAEL, out, closure=False, overwrite=True)
    assert r.summary["trips_complete"] == r.summary["trips"] > 0


# -- failures inside the simulation child keep their cause --

@pytest.mark.sumo
def test_a_bug_in_the_child_is_an_internal_error_with_the_childs_traceback_in_a_log(tmp_path):
    from ebussim.day import simulate_day

    out = tmp_path / "o"
    with pytest.raises(InternalError) as e:  # not an input error (exit 2): a bug (exit 1)
        simulate_day(ISRAEL, out, options=object(), closure=False)  # no KernelOptions: fails in the child
    assert not isinstance(e.value, EbussimError)
    log = Path(e.value.log_path)
    assert log == out / "error.log" and str(log) in str(e.value) and "\n" not in str(e.value)
    text = log.read_text()
    assert "Traceback (most recent call last)" in text and "AttributeError" in text and "simulation/plugin.py" in text
    assert read_status(out)["status"] == "failed"


@pytest.mark.sumo
def test_an_input_error_in_the_child_reaches_the_caller_as_itself(tmp_path):
    from ebussim.day import simulate_day

    out = tmp_path / "o"
    # a jam watch that gives up at once: its SumoError is raised in the child
    with pytest.raises(SumoError, match=r"^the simulation stopped at \d\d:\d\d: bus .* cannot finish its block"):
        simulate_day(ISRAEL, out, closure=False, jam_watch={"stuck_s": -1, "abort_s": -1})
    assert read_status(out)["status"] == "failed" and not (out / "error.log").exists()


def test_overwrite_never_clears_a_folder_a_live_run_is_writing(tmp_path):
    import os

    out = tmp_path / "o"
    rf = RunFolder.claim(out, "simulate")
    rf.update(pid=os.getppid())  # as if another, living process had claimed it
    (out / "series_0000.parquet").write_bytes(b"PAR1")
    with pytest.raises(ParameterError, match=rf"a run \(pid {os.getppid()}\) is still writing it"):
        RunFolder.claim(out, "simulate", overwrite=True)
    assert (out / "series_0000.parquet").exists()
