"""A corpus of deliberately broken copies of the Israel feed (route 2126): validate_feed reports
each problem with its table, line and value; read_feed raises GtfsError on the fatal ones with
the same information and warns (UserWarning) on the others."""

import re
import shutil
import warnings
from pathlib import Path

import pytest

from ebussim.errors import GtfsError
from ebussim.gtfs import Problem, inspect_feed, read_feed, validate_feed

DATA = Path(__file__).resolve().parent / "data" / "gtfs"
ISRAEL = DATA / "israel_route_2126"
SAMPLE = DATA / "sample_gtfs.zip"
TERRE_HAUTE = DATA / "terre-haute-gtfs.zip"
CAIRNS = Path(__file__).resolve().parents[2] / "shared" / "data" / "gtfs" / "cairns_gtfs.zip"
TRIP = "435227_230218"


def broken_copy(tmp_path, *edits):
    folder = tmp_path / "feed"
    shutil.copytree(ISRAEL, folder)
    for p in folder.iterdir():
        p.chmod(0o644)
    for edit in edits:
        edit(folder)
    return folder


def replace_line(name, line_no, old, new):
    def edit(folder):
        path = folder / name
        lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
        assert old in lines[line_no - 1], (old, lines[line_no - 1])
        lines[line_no - 1] = lines[line_no - 1].replace(old, new, 1)
        path.write_text("".join(lines), encoding="utf-8")
    return edit


def append_line(name, text):
    def edit(folder):
        path = folder / name
        path.write_text(path.read_text(encoding="utf-8") + text + "\n", encoding="utf-8")
    return edit


def delete(name):
    return lambda folder: (folder / name).unlink()


def where(p: Problem):
    return (p.severity, p.table, p.row, p.column, p.value)


# Each case: the edits, the problem validate_feed must report (severity, table, row, column,
# value), a regex of its message, and whether read_feed refuses the feed.
CASES = {
    "missing stops.txt": (
        [delete("stops.txt")],
        ("error", "stops.txt", None, None, None), r"required file stops.txt missing \(found: .*routes.txt.*\).*add it", True,
    ),
    "time 25:61:00": (
        [replace_line("stop_times.txt", 5, "05:13:20,05:13:20", "25:61:00,05:13:20")],
        ("error", "stop_times.txt", 5, "arrival_time", "25:61:00"), r"is not a GTFS time H:MM:SS; minutes and seconds run 00-59", True,
    ),
    "time abc": (
        [replace_line("stop_times.txt", 9, "05:19:00,381", "abc,381")],
        ("error", "stop_times.txt", 9, "departure_time", "abc"), r"is not a GTFS time", True,
    ),
    "unknown stop": (
        [replace_line("stop_times.txt", 7, ",387,", ",999999,")],
        ("error", "stop_times.txt", 7, "stop_id", "999999"), r"is not in stops.txt; add it to stops.txt or fix the id", True,
    ),
    "unknown trip": (
        [replace_line("stop_times.txt", 20, "435227_040318,", "nosuchtrip,")],
        ("error", "stop_times.txt", 20, "trip_id", "nosuchtrip"), r"is not in trips.txt", True,
    ),
    "unknown route": (
        [replace_line("trips.txt", 3, "2126,", "9999,")],
        ("error", "trips.txt", 3, "route_id", "9999"), r"is not in routes.txt; add it to routes.txt or fix the id", True,
    ),
    "decreasing times": (
        [replace_line("stop_times.txt", 6, "05:16:03,05:16:03", "05:12:00,05:12:00")],
        ("error", "stop_times.txt", 6, "arrival_time", "05:12:00"),
        r"is before departure_time '05:13:20' \(line 5\) of trip '435227_230218'; times must not decrease", True,
    ),
    "missing column": (
        [replace_line("stops.txt", 1, "stop_lat,", "latitude,")],
        ("error", "stops.txt", 1, "stop_lat", None), r"required column 'stop_lat' missing .*add the column or fix its spelling", True,
    ),
    "duplicate stop_id": (
        [append_line("stops.txt", "354,1,copy,,32.3,34.8,0,,7400")],
        ("error", "stops.txt", 20, "stop_id", "354"), r"repeats \(duplicate stop_id\); stop_id must be unique", True,
    ),
    "duplicate stop_sequence": (
        [replace_line("stop_times.txt", 4, ",396,3,", ",396,2,")],
        ("error", "stop_times.txt", 4, "stop_sequence", "2"), r"repeats \(duplicate trip_id \+ stop_sequence\)", True,
    ),
    "calendar date": (
        [replace_line("calendar.txt", 3, "20180223", "2018-02-23")],
        ("error", "calendar.txt", 3, "start_date", "2018-02-23"), r"is not a date YYYYMMDD; write the date as YYYYMMDD", True,
    ),
    "calendar impossible date": (
        [replace_line("calendar.txt", 5, "20180424", "20180431")],
        ("error", "calendar.txt", 5, "end_date", "20180431"), r"is not a date YYYYMMDD", True,
    ),
    "calendar_dates exception 3": (
        [lambda f: (f / "calendar_dates.txt").write_text("service_id,date,exception_type\n56449780,20180310,3\n")],
        ("error", "calendar_dates.txt", 2, "exception_type", "3"), r"is not 1 or 2; 1 adds the service on that date, 2 removes it", True,
    ),
    "latitude out of range": (
        [replace_line("stops.txt", 4, "32.334658", "132.334658")],
        ("error", "stops.txt", 4, "stop_lat", "132.334658"), r"is outside -90..90", True,
    ),
    "served stop at (0, 0)": (
        [replace_line("stops.txt", 2, "32.328953,34.858496", "0,0")],
        ("error", "stops.txt", 2, "stop_lat,stop_lon", "0,0"), r"is a placeholder position served by trips; \(0, 0\) is a placeholder", True,
    ),
    "headway 0": (
        [lambda f: (f / "frequencies.txt").write_text(f"trip_id,start_time,end_time,headway_secs\n{TRIP},06:00:00,08:00:00,0\n")],
        ("error", "frequencies.txt", 2, "headway_secs", "0"), r"is not an integer >= 1", True,
    ),
    # warnings: read, repaired or ignored, and said
    "stop 5,000 km away": (
        [replace_line("stops.txt", 2, "32.328953,34.858496", "77.328953,34.858496")],
        ("warning", "stops.txt", 2, "stop_lat,stop_lon", "77.328953,34.858496"),
        r"is 5,0\d\d km from the median position \(32\.\d+, 34\.\d+\) of the feed's stops; stops further than 100 km are likely wrong", False,
    ),
    "unserved stop at (0, 0)": (
        [append_line("stops.txt", "777,1,nowhere,,0,0,0,,7400")],
        ("warning", "stops.txt", 20, "stop_lat,stop_lon", "0,0"), r"is a placeholder position \(no trip serves the stop\)", False,
    ),
    "empty shapes.txt": (
        [lambda f: (f / "shapes.txt").write_text("shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence\n")],
        ("warning", "shapes.txt", None, None, None), r"has no rows; trip shapes are derived from the stops", False,
    ),
    "unknown shape": (
        [replace_line("trips.txt", 4, ",93890", ",77777")],
        ("warning", "trips.txt", 4, "shape_id", "77777"), r"is not in shapes.txt; the trip's shape is derived from its stops", False,
    ),
    "trip without stop times": (
        [append_line("trips.txt", "2126,56449780,lonely,x,1,93890")],
        ("warning", "trips.txt", 6, "trip_id", "lonely"), r"has no rows in stop_times.txt; the trip is skipped", False,
    ),
    "service in no calendar": (
        [replace_line("trips.txt", 5, "56449767", "123")],
        ("warning", "trips.txt", 5, "service_id", "123"), r"is not in calendar.txt or calendar_dates.txt; the trip never runs", False,
    ),
    # Found by tests/test_gtfs_fuzz.py: values that overflowed the headway expansion.
    "end_time a week after midnight": (
        [lambda f: (f / "frequencies.txt").write_text(
            f"trip_id,start_time,end_time,headway_secs\n{TRIP},06:00:00,99999999999999999999:00:00,600\n")],
        ("error", "frequencies.txt", 2, "end_time", "99999999999999999999:00:00"),
        r"is 168:00:00 or later \(a week after the service day began\); check the hours", True,
    ),
    "stop_sequence beyond 32 bits": (
        [replace_line("stop_times.txt", 4, ",396,3,", ",396,18446744073709551616,")],
        ("error", "stop_times.txt", 4, "stop_sequence", "18446744073709551616"),
        r"is larger than 2,147,483,647; give a whole number that fits 32 bits", True,
    ),
    # Exact copies of a row are dropped with a warning (as partridge, gtfs-kit and MobilityData's
    # validator do); a repeated key with other values stays an error.
    "calendar_dates repeats a row exactly": (
        [lambda f: (f / "calendar_dates.txt").write_text(
            "service_id,date,exception_type\n56449780,20180310,2\n56449780,20180311,2\n56449780,20180310,2\n")],
        ("warning", "calendar_dates.txt", 4, None, None),
        r"1 row repeats an earlier row exactly \(line 4 = line 2\); the copies are dropped", False,
    ),
    "stop_times repeats rows exactly": (
        [append_line("stop_times.txt", "435227_230218,05:13:20,05:13:20,25438,4,0,0,764"),
         append_line("stop_times.txt", "435227_230218,05:10:00,05:10:00,606,1,0,1,0")],
        ("warning", "stop_times.txt", 74, None, None),
        r"2 rows repeat earlier rows exactly \(line 74 = line 5, line 75 = line 2\); the copies are dropped", False,
    ),
    "calendar_dates repeats a key with another exception": (
        [lambda f: (f / "calendar_dates.txt").write_text(
            "service_id,date,exception_type\n56449780,20180310,2\n56449780,20180310,1\n")],
        ("error", "calendar_dates.txt", 3, "date", "20180310"),
        r"repeats \(duplicate service_id \+ date\); one exception per service_id and date", True,
    ),
}


@pytest.mark.parametrize("case", list(CASES))
def test_validate_reports_it_and_read_feed_refuses_or_warns(tmp_path, case):
    edits, expected, message, fatal = CASES[case]
    folder = broken_copy(tmp_path, *edits)
    problems = validate_feed(folder)
    hits = [p for p in problems if where(p) == expected]
    assert hits, f"{case}: {expected} not in {[where(p) for p in problems]}"
    assert any(re.search(message, p.message) for p in hits), [p.message for p in hits]
    assert fatal == any(p.severity == "error" for p in problems), [str(p) for p in problems]
    if fatal:
        with pytest.raises(GtfsError) as info:
            read_feed(folder)
        text = str(info.value)
        p = info.value.problem
        assert where(p) == expected and p.message == hits[0].message
        assert p.table in text and (p.value is None or repr(p.value) in text)
        if p.row is not None and p.row > 1:
            assert f"line {p.row}, column {p.column!r}" in text
    else:
        with pytest.warns(UserWarning) as caught:
            feed = read_feed(folder)
        texts = [str(w.message) for w in caught]
        line = f" line {expected[2]}" if expected[2] is not None else ""
        assert any(
            expected[1] + line in t and (expected[4] is None or repr(expected[4]) in t) and re.search(message, t)
            for t in texts
        ), texts
        assert len(feed.trips) >= 4


def test_all_problems_are_collected_not_just_the_first(tmp_path):
    folder = broken_copy(
        tmp_path,
        replace_line("stop_times.txt", 5, "05:13:20,05:13:20", "25:61:00,05:13:20"),
        replace_line("stop_times.txt", 9, "05:19:00,381", "abc,381"),
        replace_line("stop_times.txt", 7, ",387,", ",999999,"),
        replace_line("trips.txt", 3, "2126,", "9999,"),
        replace_line("stops.txt", 3, "32.331154,34.858841", "77.331154,34.858841"),
        replace_line("calendar.txt", 3, "20180223", "2018-02-23"),
        replace_line("stops.txt", 1, "stop_name,", "name,"),  # optional column: no problem
    )
    problems = validate_feed(folder)
    got = [where(p) for p in problems]
    for expected in [
        ("error", "calendar.txt", 3, "start_date", "2018-02-23"),
        ("error", "trips.txt", 3, "route_id", "9999"),
        ("error", "stop_times.txt", 5, "arrival_time", "25:61:00"),
        ("error", "stop_times.txt", 9, "departure_time", "abc"),
        ("error", "stop_times.txt", 7, "stop_id", "999999"),
        ("warning", "stops.txt", 3, "stop_lat,stop_lon", "77.331154,34.858841"),
    ]:
        assert expected in got, (expected, got)
    # The moved stop is also far from the shape of every trip that serves it (once per shape).
    off = [p for p in problems if p.table == "stop_times.txt" and p.column == "stop_id" and "km from shape" in p.message]
    assert [p.value for p in off] == ["356"] and "5,0" in off[0].message
    assert all(isinstance(p.row, int) or p.row is None for p in problems)
    # read_feed names every error in one GtfsError, in reading order (calendar.txt before trips
    # and stop times), as validate_feed lists them: a headline with the count, a line each.
    errors = [p for p in problems if p.severity == "error"]
    with pytest.raises(GtfsError) as info:
        read_feed(folder)
    assert info.value.problems == errors and info.value.problem == errors[0]
    lines = str(info.value).splitlines()
    assert lines[0] == f"{folder}: {len(errors)} errors in the feed; fix them and read it again:"
    assert lines[1].startswith("  calendar.txt line 3, column 'start_date': '2018-02-23' is not a date")
    assert lines[1:] == [f"  {p.text}" for p in errors]
    # Every row of a repeated problem is listed (two bad times in one column, one message each).
    folder2 = broken_copy(
        tmp_path / "two",
        replace_line("stop_times.txt", 5, "05:13:20,05:13:20", "25:61:00,05:13:20"),
        replace_line("stop_times.txt", 8, "05:17:46,05:17:46", "5:77:00,05:17:46"),
    )
    bad = [(p.row, p.value) for p in validate_feed(folder2) if p.column == "arrival_time"]
    assert bad == [(5, "25:61:00"), (8, "5:77:00")]
    with pytest.raises(GtfsError, match=r"2 errors in the feed(.|\n)*line 5, column 'arrival_time': '25:61:00' is not a "
                       r"GTFS time H:MM:SS(.|\n)*line 8, column 'arrival_time': '5:77:00' is not a GTFS time"):
        read_feed(folder2)


def test_every_decreasing_step_is_reported(tmp_path):
    folder = broken_copy(
        tmp_path,
        replace_line("stop_times.txt", 6, "05:16:03,05:16:03", "05:12:00,05:12:00"),
        replace_line("stop_times.txt", 12, "05:22:44,05:22:44", "05:22:44,05:20:00"),
    )
    steps = [(p.row, p.column, p.value) for p in validate_feed(folder) if "before" in p.message]
    assert steps == [(6, "arrival_time", "05:12:00"), (12, "departure_time", "05:20:00")]


def test_stop_far_from_its_shape_but_near_the_others(tmp_path):
    # 0.03 deg (3.3 km) east: within the city, off the route.
    folder = broken_copy(tmp_path, replace_line("stops.txt", 5, "32.337669,34.859541", "32.337669,34.889541"))
    problems = validate_feed(folder)
    off = [p for p in problems if "km from shape" in p.message]
    assert [(p.severity, p.table, p.column, p.value) for p in off] == [("warning", "stop_times.txt", "stop_id", "368")]
    assert off[0].row == 15 and "2.6 km from shape '93890' of trip '435227_230218'" in off[0].message
    assert not [p for p in problems if p.table == "stops.txt"]  # not far from the rest of the feed
    with pytest.warns(UserWarning, match=r"stop '368' is \d+ m from shape '93890'"):
        read_feed(folder).trip_stops(TRIP)


def test_not_a_feed():
    problems = validate_feed("/nonexistent/feed.zip")
    assert [(p.severity, p.row) for p in problems] == [("error", None)] and "GTFS feed not found" in problems[0].message


@pytest.mark.parametrize("path", [ISRAEL, TERRE_HAUTE, CAIRNS], ids=["israel", "terre_haute", "cairns"])
def test_clean_feeds_have_no_problems(path):
    if not Path(path).exists():
        pytest.skip("shared/data/gtfs not beside the checkout")
    assert validate_feed(path) == []


def test_sample_feed_has_only_its_empty_shapes():
    assert [where(p) for p in validate_feed(SAMPLE)] == [("warning", "shapes.txt", None, None, None)]


def test_inspect_a_broken_feed_lists_its_problems(tmp_path):
    folder = broken_copy(tmp_path, replace_line("stop_times.txt", 5, "05:13:20,05:13:20", "25:61:00,05:13:20"))
    report = inspect_feed(folder)
    assert [where(p) for p in report.errors] == [("error", "stop_times.txt", 5, "arrival_time", "25:61:00")]
    text = report.to_text()
    assert "Problems: 1 errors, 0 warnings" in text and "read_feed refuses this feed" in text
    assert "error: stop_times.txt line 5, column 'arrival_time': '25:61:00' is not a GTFS time" in text
    missing = inspect_feed(broken_copy(tmp_path / "m", delete("stops.txt")))
    assert missing.counts == {} and "required file stops.txt missing" in missing.to_text()


def test_clean_read_stays_silent():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        feed = read_feed(ISRAEL)
        feed.trips_on("2018-03-01")
        feed.service_dates()


def test_empty_calendar_and_one_point_shape_are_named_repairs(tmp_path):
    """Two more broken copies: an empty calendar.txt (no calendar_dates.txt) and a shape of one point."""
    import shutil
    import warnings

    from ebussim.gtfs import read_feed, validate_feed
    from ebussim.schedule.build import build_gtfs_scenario
    from ebussim.errors import EbussimError

    src = Path(__file__).parent / "data" / "gtfs" / "israel_route_2126"
    cal = tmp_path / "cal"
    shutil.copytree(src, cal)
    (cal / "calendar.txt").write_text((cal / "calendar.txt").read_text().splitlines()[0] + "\n")
    (cal / "calendar_dates.txt").unlink(missing_ok=True)
    probs = validate_feed(cal)
    assert probs and all(p.table == "trips.txt" and p.column == "service_id" and "never runs" in p.message for p in probs)
    with pytest.warns(UserWarning, match="never runs"):
        feed = read_feed(cal)
    assert len(feed.trips_on("2018-03-04")) == 0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with pytest.raises(EbussimError, match="no trips"):
            build_gtfs_scenario(cal, tmp_path / "out", date="2018-03-04")

    one = tmp_path / "one"
    shutil.copytree(src, one)
    lines = (one / "shapes.txt").read_text().splitlines()
    (one / "shapes.txt").write_text("\n".join(lines[:2]) + "\n")
    (p,) = validate_feed(one)
    assert (p.severity, p.table, p.row, p.column) == ("warning", "shapes.txt", 2, "shape_id") and "single point" in p.message
    with pytest.warns(UserWarning, match="single point"):
        feed = read_feed(one)
    with pytest.warns(UserWarning, match="derived"):
        shape = feed.trip_shape(feed.trips["trip_id"].iloc[0])
    assert shape.attrs["derived"] and len(shape) >= 2


def test_build_reads_a_feed_that_repeats_a_calendar_dates_row(tmp_path, capsys):
    """The report's case: calendar_dates.txt repeats one row exactly; the build warns and goes on."""
    from ebussim.cli import main

    folder = broken_copy(tmp_path, lambda f: (f / "calendar_dates.txt").write_text(
        "service_id,date,exception_type\n56449780,20180311,2\n56449780,20180311,2\n"))
    assert main(["gtfs", "build", str(folder), "--date", "2018-03-04", "--out", str(tmp_path / "s")]) == 0
    out, err = capsys.readouterr()
    assert "1 trips in 1 buses" in out
    assert f"warning: {folder / 'calendar_dates.txt'} line 3: 1 row repeats an earlier row exactly (line 3 = line 2)" in err


def every_stop_unplaced(folder):
    path = folder / "stops.txt"
    lines = path.read_text(encoding="utf-8").splitlines()
    header = lines[0].split(",")
    i, j = header.index("stop_lat"), header.index("stop_lon")
    rows = [line.split(",") for line in lines[1:]]
    for r in rows:
        r[i], r[j] = "north", "east"
    path.write_text("\n".join([lines[0], *(",".join(r) for r in rows)]) + "\n", encoding="utf-8")
    return len(rows)


def test_build_names_every_fatal_problem_at_once(tmp_path, capsys):
    from ebussim.cli import main
    from ebussim.gtfs.problems import MAX_LISTED

    folder = broken_copy(tmp_path, every_stop_unplaced)
    n_stops = len((folder / "stops.txt").read_text(encoding="utf-8").splitlines()) - 1
    n = 2 * n_stops  # a latitude and a longitude each
    assert n > MAX_LISTED
    # The library: one GtfsError holding every error, as inspect lists them.
    inspected = inspect_feed(folder).errors
    assert len(inspected) == n
    with pytest.raises(GtfsError) as info:
        read_feed(folder, date="2018-03-04")
    assert info.value.problems == inspected
    # The command line: a headline with the count, MAX_LISTED lines, then where to see them all.
    assert main(["gtfs", "build", str(folder), "--date", "2018-03-04", "--out", str(tmp_path / "s")]) == 2
    out, err = capsys.readouterr()
    lines = err.splitlines()
    assert lines[0] == f"ebussim: error: {folder}: {n} errors in the feed; fix them and read it again:"
    assert lines[1:1 + MAX_LISTED] == [f"  {p.text}" for p in inspected[:MAX_LISTED]]
    assert lines[1 + MAX_LISTED:] == [f"  ... and {n - MAX_LISTED} more; `ebussim gtfs inspect {folder}` lists them all"]
    assert "stops.txt line 2, column 'stop_lat': 'north' is not a number" in lines[1]
    assert not (tmp_path / "s" / "network").exists()  # refused before any network was built
    # ... and inspect does list them all.
    assert main(["gtfs", "inspect", str(folder)]) == 2
    out, err = capsys.readouterr()
    assert all(f"  {p}" in out.splitlines() for p in inspected)
    assert err.splitlines() == [f"ebussim: error: {folder}: {n} errors (listed above); `ebussim gtfs build` and read_feed refuse "
                                "the feed until they are fixed"]


@pytest.mark.parametrize("ends", [b"\r\n", b"\r", b"\r\r\n"], ids=["crlf", "cr", "crcrlf"])
def test_line_ends_read_alike_with_and_without_a_date(tmp_path, ends):
    """Found by the fuzz: a date cut preselected lines on \\n alone and lost rows ended by \\r."""
    folder = broken_copy(tmp_path)
    for name in ("stop_times.txt", "shapes.txt"):
        p = folder / name
        p.write_bytes(p.read_bytes().replace(b"\n", ends))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # \r\r: pandas reads blank lines between the rows
        for date in (None, "2018-03-04"):
            got, want = read_feed(folder, date=date), read_feed(ISRAEL, date=date)
            for table in ("stop_times", "shapes"):
                a, b = getattr(got, table), getattr(want, table)
                assert len(a) == len(b) > 0
                assert (a.drop(columns="shape_dist_traveled_raw", errors="ignore").to_numpy() ==
                        b.drop(columns="shape_dist_traveled_raw", errors="ignore").to_numpy()).all()
