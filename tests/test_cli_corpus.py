"""Bad input over the whole command line: exit code 2, one line, never a traceback.

The corpus (every command x missing, empty, binary, folder, unwritable --out, out of range,
malformed, unknown id) lives in ``tools/bad_input_corpus.py``, which also prints the table;
here each case is one test, a few run in a real subprocess, and ``main()``'s handling of
internal errors, signals, OS errors and warnings is checked with injected failures.
"""

import errno
import importlib.util
import math
import os
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

import ebussim.cli as cli
from ebussim.errors import EbussimError, InternalError, ParameterError, RunStopped, TraceError, TrackError

_TOOL = Path(__file__).resolve().parents[1] / "tools" / "bad_input_corpus.py"
_spec = importlib.util.spec_from_file_location("bad_input_corpus", _TOOL)
corpus = importlib.util.module_from_spec(_spec)
sys.modules["bad_input_corpus"] = corpus
_spec.loader.exec_module(corpus)

RESULTS = {}  # case -> (exit code, problems), for the table at the end


@pytest.fixture(scope="module")
def bad_files(tmp_path_factory):
    return corpus.make_files(tmp_path_factory.mktemp("corpus"))


def _run(case, tmp):
    rc, err = corpus.run_in_process(case.args(tmp))
    problems = corpus.check(rc, err)
    RESULTS[case] = (rc, problems)
    return rc, err, problems


@pytest.mark.parametrize("case", [c for c in corpus.CASES if corpus.applies(c)], ids=corpus.case_id)
def test_bad_input_is_one_clear_line(case, bad_files):
    rc, err, problems = _run(case, bad_files)
    assert not problems, f"{' '.join(case.args(bad_files))}\n{problems}\nstderr:\n{err}"


SUBPROCESS_CASES = [("cycle", "binary file"), ("drive", "out of range"), ("gtfs build", "out of range"),
                    ("simulate", "unknown id"), ("optimise", "unwritable --out")]


@pytest.mark.parametrize("cell", SUBPROCESS_CASES, ids=lambda c: f"{c[0]}-{c[1]}".replace(" ", "_"))
def test_no_traceback_reaches_the_terminal(cell, bad_files):
    case = next(c for c in corpus.CASES if (c.command, c.kind) == cell)
    rc, err = corpus.run_subprocess(case.args(bad_files))
    assert corpus.check(rc, err) == [], err
    assert len(err.strip().splitlines()) == 1


def test_corpus_table(bad_files):
    """The matrix the issue asks for: >= 8 commands x >= 8 kinds, 0 tracebacks (run with -s to see it)."""
    for case in corpus.CASES:
        if case not in RESULTS and corpus.applies(case):
            _run(case, bad_files)
    print("\n" + corpus.matrix(RESULTS))  # shown with -s
    assert len({c.command for c in RESULTS}) >= 8 and len({c.kind for c in RESULTS}) >= 8
    assert not [c for c, (_, p) in RESULTS.items() if "a traceback on stderr" in p]
    assert not [c for c, (_, p) in RESULTS.items() if p]


def test_the_checker_catches_what_it_should():
    assert corpus.check(2, "ebussim: error: x.csv: not found\n") == []
    assert corpus.check(2, "ebussim: error: feed: 2 problems\n  stops.txt line 3: ...\n  trips.txt line 9: ...\n") == []
    assert corpus.check(2, "warning: repaired\nebussim: error: bad\n") == []
    assert "exit code 0, expected 2" in corpus.check(0, "ebussim: error: bad\n")
    assert "a traceback on stderr" in corpus.check(2, "Traceback (most recent call last):\nValueError: x\n")
    assert any("more unindented" in p for p in corpus.check(2, "ebussim: error: bad\nusage: ebussim ...\n"))
    assert "no error message on stderr" in corpus.check(2, "")


# --- main(): what reaches the user for each kind of failure ----------------------------------


def _failing(monkeypatch, exc, command="cmd_vehicles"):
    def boom(args):
        raise exc

    monkeypatch.setattr(cli, command, boom)


def test_a_bug_is_one_line_and_a_log_with_the_traceback(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr("tempfile.tempdir", str(tmp_path))
    _failing(monkeypatch, ZeroDivisionError("division by zero"))
    assert cli.main(["vehicles"]) == 1
    err = capsys.readouterr().err
    assert err.startswith("ebussim: internal error: ZeroDivisionError: division by zero (full traceback in ")
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    log = Path(err.split("full traceback in ")[1].rstrip(")\n"))
    assert log.parent == tmp_path
    text = log.read_text()
    assert "Traceback (most recent call last)" in text and "ZeroDivisionError" in text and "command: ebussim vehicles" in text


def test_the_log_goes_to_the_out_folder_when_there_is_one(monkeypatch, tmp_path, capsys):
    _failing(monkeypatch, KeyError("bus"), "cmd_demo")
    assert cli.main(["demo", "--no-day", "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    logs = list(tmp_path.glob("ebussim-*.log"))
    assert len(logs) == 1 and str(logs[0]) in err and "KeyError" in logs[0].read_text()


def test_internal_error_names_its_own_log(monkeypatch, tmp_path, capsys):
    log = tmp_path / "run" / "error.log"
    _failing(monkeypatch, InternalError("the simulation child failed: IndexError: 7", log_path=log))
    assert cli.main(["vehicles"]) == 1
    err = capsys.readouterr().err
    assert err == f"ebussim: internal error: the simulation child failed: IndexError: 7 (full traceback in {log})\n"


def test_internal_error_without_a_log_gets_one(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr("tempfile.tempdir", str(tmp_path))
    _failing(monkeypatch, InternalError("energy closure broke"))
    assert cli.main(["vehicles"]) == 1
    err = capsys.readouterr().err
    assert "energy closure broke (full traceback in " in err and len(list(tmp_path.glob("ebussim-*.log"))) == 1


@pytest.mark.parametrize("code, words", [
    (errno.ENOSPC, "no space left"), (errno.EACCES, "permission denied"), (errno.EISDIR, "is a folder"),
    (errno.ENOTDIR, "is a file, not a folder"), (errno.EROFS, "read-only"),
])
def test_an_os_error_on_a_path_is_bad_input_naming_the_path(monkeypatch, capsys, code, words):
    _failing(monkeypatch, OSError(code, os.strerror(code), "/data/out/steps.parquet"))
    assert cli.main(["vehicles"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("ebussim: error: /data/out/steps.parquet: ") and words in err and err.count("\n") == 1


def test_an_os_error_without_a_path_is_internal(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr("tempfile.tempdir", str(tmp_path))
    _failing(monkeypatch, OSError("socket closed"))
    assert cli.main(["vehicles"]) == 1
    assert capsys.readouterr().err.startswith("ebussim: internal error: OSError: socket closed")


def test_an_unreachable_scheduler_is_named(monkeypatch, tmp_path, capsys):
    def unreachable(*a, **k):
        raise TimeoutError("Timed out trying to connect to tcp://10.9.9.9:8786 after 30 s")

    monkeypatch.setattr("ebussim.optimise.montecarlo.monte_carlo", unreachable)
    for i, address in enumerate(("tcp://10.9.9.9:8786", "10.9.9.9:8786", "tls://[::1]:8786")):
        out = tmp_path / f"run{i}"  # each run its own folder (a run folder refuses a second run)
        assert cli.main(["optimise", "virtual", "--out", str(out), "--scheduler", address, "--quiet"]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"ebussim: error: --scheduler {address}: Timed out") and "leave --scheduler out" in err


def test_stopping(monkeypatch, capsys):
    _failing(monkeypatch, KeyboardInterrupt())
    assert cli.main(["vehicles"]) == 130
    assert capsys.readouterr().err == "ebussim: stopped\n"
    _failing(monkeypatch, RunStopped("stopped by SIGTERM at 08:12:30 simulated; 3 chunks kept in day/, status stopped"))
    assert cli.main(["vehicles"]) == 130
    assert capsys.readouterr().err == "ebussim: stopped by SIGTERM at 08:12:30 simulated; 3 chunks kept in day/, status stopped\n"


def test_several_problems_keep_one_headline_and_indented_lines(monkeypatch, capsys):
    _failing(monkeypatch, ParameterError("feed.zip: 2 problems\nstops.txt line 4: stop_lat 91\n  trips.txt line 2: no route"))
    assert cli.main(["vehicles"]) == 2
    assert capsys.readouterr().err == ("ebussim: error: feed.zip: 2 problems\n  stops.txt line 4: stop_lat 91\n"
                                       "  trips.txt line 2: no route\n")


def test_warnings_print_as_warning_lines(monkeypatch, capsys):
    def warns(args):
        warnings.warn("trace repaired: 2 rows dropped")
        return 0

    monkeypatch.setattr(cli, "cmd_vehicles", warns)
    assert cli.main(["vehicles"]) == 0
    assert capsys.readouterr().err == "warning: trace repaired: 2 rows dropped\n"


def test_usage_errors_are_one_line(capsys):
    assert cli.main(["cycle", "SORT2"]) == 2  # --vehicle missing
    err = capsys.readouterr().err
    assert err.startswith("ebussim: error: the following arguments are required: --vehicle") and err.count("\n") == 1
    assert cli.main(["--help"]) == 0


def test_an_output_never_overwrites_an_input(tmp_path, capsys):
    trace = tmp_path / "mine.csv"
    text = "time_s,speed_mps\n0,0\n1,1\n2,0\n"
    trace.write_text(text)
    for argv in (["cycle", str(trace), "--vehicle", "byd_k9", "--out", str(trace)],
                 ["drive", str(trace), "--vehicle", "byd_k9", "--plot", str(tmp_path / "." / "mine.csv")],
                 ["cycle", str(tmp_path / "mine.csv"), "--vehicle", "byd_k9", "--out", str(tmp_path / "mine.csv")]):
        assert cli.main(argv) == 2
        assert "is the input" in capsys.readouterr().err
    summary_named = tmp_path / "run_summary.csv"
    summary_named.write_text(text)
    assert cli.main(["cycle", str(summary_named), "--vehicle", "byd_k9", "--out", str(tmp_path / "run.parquet")]) == 2
    assert "its summary" in capsys.readouterr().err
    assert trace.read_text() == text and summary_named.read_text() == text


def test_output_paths_are_checked_before_anything_runs(tmp_path, capsys):
    (tmp_path / "afile").write_text("x")
    assert cli.main(["cycle", "SORT2", "--vehicle", "byd_k9", "--out", str(tmp_path / "afile" / "s.csv")]) == 2
    out, err = capsys.readouterr()
    assert out == "" and "afile is a file, not a folder" in err  # no summary printed: nothing was computed
    assert cli.main(["cycle", "SORT2", "--vehicle", "byd_k9", "--out", str(tmp_path / "s.txt")]) == 2
    assert capsys.readouterr().out == ""
    # a folder that does not exist yet is fine: it is created
    assert cli.main(["cycle", "SORT2", "--vehicle", "byd_k9", "--out", str(tmp_path / "new" / "deeper" / "s.csv")]) == 0
    assert (tmp_path / "new" / "deeper" / "s.csv").is_file()
    assert not list(tmp_path.rglob(".ebussim-write-test-*"))  # the write probe leaves nothing


# --- values that used to be refused, or accepted ------------------------------------------


def _parse(argv):
    parser = cli.build_parser()
    return parser.parse_args(cli._attach_negative_values(argv, parser))


def test_southern_and_western_coordinates_are_taken():
    a = _parse(["gtfs", "build", "feed.zip", "--date", "2020-01-01", "--out", "o", "--depot", "-16.92,145.78",
                "--tls", "-16.92,145.78;-16.93,145.77"])
    assert a.depot == "-16.92,145.78" and a.tls == "-16.92,145.78;-16.93,145.77"
    assert cli._lat_lon("--depot", a.depot) == (145.78, -16.92)
    assert cli._lat_lon("--depot", "-33.87,-70.65") == (-70.65, -33.87)
    a = _parse(["cycle", "SORT2", "--vehicle", "byd_k9", "--ambient-c", "-5", "--headwind-mps", "-1e1"])
    assert a.ambient_c == -5 and a.headwind_mps == -10
    # an option followed by another option still misses its value
    with pytest.raises(SystemExit):
        _parse(["gtfs", "build", "feed.zip", "--date", "2020-01-01", "--depot", "--out", "o"])


@pytest.mark.parametrize("text, words", [
    ("95,200", "latitude 95 is outside [-90, 90]"), ("45,200", "longitude 200 is outside [-180, 180]"),
    ("145.78,-16.92", "did you mean -16.92,145.78"), ("nan,1", "latitude nan"), ("1,2,3", "give LAT,LON"),
    ("north", "give LAT,LON"),
])
def test_coordinates_out_of_range_are_named(text, words):
    with pytest.raises(ParameterError, match=None) as e:
        cli._lat_lon("--depot", text)
    assert words in str(e.value) and "--depot" in str(e.value)


@pytest.mark.parametrize("argv, words", [
    (["drive", "SORT2", "--vehicle", "byd_k9", "--dt", "-1"], "argument --dt: -1 is out of range; give a number [0.001, 60] s"),
    (["cycle", "SORT2", "--vehicle", "byd_k9", "--passengers", "nan"], "argument --passengers: nan is out of range"),
    (["cycle", "SORT2", "--vehicle", "byd_k9", "--headwind-mps", "90"], "headwind_mps = 90.0"),
    (["simulate", "x", "--out", "o", "--soc-start", "0"], "soc_start = 0.0: must be in (0, 1]"),
    (["simulate", "x", "--out", "o", "--reserve-soc", "-0.1"], "give a number [0, 1)"),
    (["optimise", "virtual", "--out", "o", "--variants", "2.5"], "'2.5' is not a whole number"),
    (["gtfs", "build", "f", "--date", "2020-01-01", "--out", "o", "--max-deadhead-m", "-5"], "give a number [0, 100000] m"),
    (["profile", "f", "--trip", "t", "--dwell-s", "inf"], "argument --dwell-s: inf is out of range"),
])
def test_numeric_options_name_option_value_and_range(argv, words, capsys):
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert words in err and err.count("\n") == 1


def test_reserve_must_be_below_the_start_soc(capsys):
    assert cli.main(["simulate", "nowhere", "--out", "o", "--soc-start", "0.3", "--reserve-soc", "0.3"]) == 2
    assert "--reserve-soc 0.3 is not below --soc-start 0.3" in capsys.readouterr().err


def test_every_numeric_option_has_a_range():
    """No option of any command parses a bare float or int (which takes nan, inf, 0 or -1 anywhere)."""
    def walk(parser):
        for a in parser._actions:
            if isinstance(a, cli.argparse._SubParsersAction):
                for sp in a.choices.values():
                    yield from walk(sp)
            elif a.type in (float, int):
                yield f"{parser.prog} {a.option_strings}"
    assert list(walk(cli.build_parser())) == []


# --- the library checks behind them (the Python API gets them too) ------------------------


def test_ambient_temperature_is_checked_where_it_enters_the_model(table2):
    from ebussim.cycle import run_cycle
    from ebussim.day import simulate_day
    from ebussim.driver import drive_trace
    from ebussim.energy.auxiliary import AMBIENT_RANGE_C, check_ambient_c
    from ebussim.trace import load_cycle

    assert AMBIENT_RANGE_C == (-60.0, 60.0) and check_ambient_c(-60) == -60.0
    for bad in (500, -61, math.nan, "warm"):
        with pytest.raises(ParameterError, match="ambient_c"):
            check_ambient_c(bad)
    with pytest.raises(ParameterError, match="ambient_c = 500"):
        run_cycle(load_cycle("SORT2"), table2, ambient_c=500)
    with pytest.raises(ParameterError, match="ambient_c = 500"):
        drive_trace(load_cycle("SORT2"), table2, ambient_c=500)
    with pytest.raises(ParameterError, match="ambient_c = 500"):
        simulate_day("no/such/scenario", "no/such/out", ambient_c=500)  # before the scenario is even looked at
    assert not Path("no/such/out").exists()


def test_start_soc_and_step_length_in_the_library(table2):
    from ebussim.cycle import run_cycle
    from ebussim.driver import drive_trace
    from ebussim.trace import load_cycle

    c = load_cycle("SORT2")
    with pytest.raises(ParameterError, match=r"soc_start = 0: must be in \(0, 1\]"):
        run_cycle(c, table2, soc_start=0)
    for dt in (0, -1, math.nan):
        with pytest.raises(TraceError, match="step dt_s"):
            drive_trace(c, table2, dt_s=dt)
    with pytest.raises(TraceError, match="samples"):
        c.resample(1e-6)
    assert len(c.resample(0.5).time_s) == 2 * len(c.time_s) - 1


def test_readers_name_unusable_files(tmp_path):
    from ebussim.gps import read_track
    from ebussim.network.elevation import PointsElevation
    from ebussim.trace import read_trace

    binary = tmp_path / "b.csv"
    binary.write_bytes(b"time_s,speed_mps\n0,\xff\xfe\n")
    with pytest.raises(TraceError, match=r"b.csv: not a text file \(byte 0xff at offset 19"):
        read_trace(binary)
    with pytest.raises(TraceError, match="is a folder, not a trace file"):
        read_trace(tmp_path)
    with pytest.raises(TrackError, match="is a folder, not a GPS track file"):
        read_track(tmp_path)
    with pytest.raises(TrackError, match="not a text file"):
        read_track(binary)
    empty = tmp_path / "e.csv"
    empty.write_text("\n\n")
    with pytest.raises(ParameterError, match="e.csv: empty file"):
        PointsElevation(empty)
    with pytest.raises(ParameterError, match="not a text file"):
        PointsElevation(binary)
    ragged = tmp_path / "r.csv"
    ragged.write_text("lat;lon;elevation_m\n1;2;3;4;5\n\"x\n")
    with pytest.raises(ParameterError, match="r.csv"):
        PointsElevation(ragged)


def test_all_typed_errors_stay_input_errors():
    assert issubclass(TraceError, EbussimError) and not issubclass(InternalError, EbussimError)
    assert np.isfinite(cli.MAX_SEED)


def test_a_write_failing_without_a_file_name_still_names_the_output(monkeypatch, tmp_path, capsys):
    """pyarrow's OSErrors carry no file name; the command names its output and exits 2."""
    import pyarrow.parquet as pq

    def full(*a, **k):
        raise OSError(errno.ENOSPC, "IOError: No space left on device")

    monkeypatch.setattr(pq, "write_table", full)  # what CycleResult.write and pandas' to_parquet call
    for command in ("cycle", "drive"):
        out = tmp_path / f"{command}.parquet"
        assert cli.main([command, "SORT1", "--vehicle", "byd_k9", "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert err == f"ebussim: error: {out}: no space left on the device; free some space or write to another disk\n"


def test_an_unknown_vehicle_for_the_day_is_named_as_such():
    import pandas as pd

    from ebussim.errors import VehicleError
    from ebussim.simulation.coupled import catalogue_params

    buses = pd.DataFrame({"vtype": ["solaris_urbino12_platon", "solaris_urbino12_platon"]})
    assert catalogue_params(buses).n_buses == 2
    with pytest.raises(VehicleError, match="unknown vehicle 'nobus'"):
        catalogue_params(buses, vehicle_id="nobus")
    with pytest.raises(VehicleError, match="bus vType 'mystery' is not in the vehicle catalogue"):
        catalogue_params(pd.DataFrame({"vtype": ["mystery"]}))


# --- the readers of user files, fuzzed: a typed error or a result, never anything else -----

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_CELLS = st.sampled_from(["0", "1", "2.5", "-1", "1e308", "nan", "inf", "", " ", '"', "x", "1,5", "90", "181", "-91",
                          "2020-01-01T00:00:00Z", "\x00", "é", "1e-9", "3600"])
_HEADERS = {"trace": "time_s,speed_mps", "gps": "time_s,lat,lon,elevation_m", "points": "lat,lon,elevation_m",
            "vehicle": "vehicle,parameter,value,unit,source"}


@st.composite
def _user_csv(draw):
    kind = draw(st.sampled_from(sorted(_HEADERS)))
    sep = draw(st.sampled_from([",", ";", "\t"]))
    header = draw(st.sampled_from([_HEADERS[kind].replace(",", sep)] * 6 + [_HEADERS[kind], "", "a,b"]))
    width = len(header.split(sep))  # rows mostly as wide as the header, so the values themselves get read
    row = st.one_of(st.lists(_CELLS, min_size=width, max_size=width), st.lists(_CELLS, max_size=6))
    rows = draw(st.lists(row.map(sep.join), max_size=8))
    newline = draw(st.sampled_from(["\n", "\r\n"]))
    return kind, newline.join([header, *rows])


@settings(max_examples=200, derandomize=True, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=_user_csv())
def test_readers_never_raise_an_untyped_error(case, tmp_path):
    from ebussim.gps import read_track
    from ebussim.network.elevation import PointsElevation
    from ebussim.trace import read_trace
    from ebussim.vehicle import load_catalogue

    kind, text = case
    path = tmp_path / "input.csv"
    path.write_text(text, encoding="utf-8")
    read = {"trace": read_trace, "gps": read_track, "points": PointsElevation, "vehicle": lambda p: load_catalogue([p])}[kind]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            read(path)
        except EbussimError:
            pass
