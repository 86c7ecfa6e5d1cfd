"""inspect_feed on the real feeds: numbers checked against the raw files, and the text report."""

import datetime as dt
import warnings
from pathlib import Path

import numpy as np
import pytest

from ebussim.gtfs import InspectReport, inspect_feed, read_feed

DATA = Path(__file__).resolve().parent / "data" / "gtfs"
ISRAEL = DATA / "israel_route_2126"
SAMPLE = DATA / "sample_gtfs.zip"
TERRE_HAUTE = DATA / "terre-haute-gtfs.zip"
CAIRNS = Path(__file__).resolve().parents[2] / "shared" / "data" / "gtfs" / "cairns_gtfs.zip"


@pytest.fixture(scope="module")
def sample():
    return inspect_feed(SAMPLE)


def test_sample_report(sample):
    r = sample
    assert isinstance(r, InspectReport)
    assert r.counts == {"agencies": 1, "routes": 5, "trips": 11, "stop_times": 28, "stops": 9, "shapes": 0}
    assert r.agencies["agency_name"].tolist() == ["Demo Transit Authority"]
    routes = r.routes.set_index("route_id")
    assert routes["trips"].to_dict() == {"AB": 2, "BFC": 2, "STBA": 1, "CITY": 2, "AAMV": 4}
    # The busiest day is the first Saturday: 144 trips, 136 of them headway departures.
    assert r.busiest_date == dt.date(2007, 1, 6) and r.busiest_trips == 144
    assert routes["trips_2007-01-06"].to_dict() == {"AB": 2, "BFC": 2, "STBA": 32, "CITY": 104, "AAMV": 4}
    assert (r.first_date, r.last_date) == (dt.date(2007, 1, 1), dt.date(2010, 12, 31))
    assert r.trips_per_day["days"] == 1461 and r.trips_per_day["service_days"] == 1460
    assert (r.trips_per_day["min"], r.trips_per_day["max"]) == (140, 144)
    assert r.frequencies == {"rows": 11, "trips": 3, "exact": 0, "departures_busiest_day": 136}
    assert r.blocks == {"blocks": 2, "trips": 4}
    assert r.shape_count == 0 and r.shape_coverage == 0.0
    assert [p.table for p in r.warnings] == ["shapes.txt"] and not r.errors


def test_sample_text(sample):
    text = sample.to_text()
    for section in ("GTFS feed", "Agencies", "Routes (5)", "Service days", "Shapes", "Frequencies", "Blocks", "Problems"):
        assert f"\n{section}" in "\n" + text, section
    assert "busiest day: 2007-01-06 (Sat), 144 trips" in text
    assert "11 rows for 3 template trips; 136 departures on the busiest day" in text
    assert "2 block_ids on 4 of 11 trips" in text
    assert "Problems: 0 errors, 1 warnings" in text and "warning: shapes.txt: has no rows" in text


def test_terre_haute_shapes_and_days():
    r = inspect_feed(TERRE_HAUTE)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        feed = read_feed(TERRE_HAUTE)
    lengths = [feed.shape_length_m(s) for s in feed.shapes["shape_id"].unique()]
    assert r.shape_count == 12 and r.shape_km_total == pytest.approx(sum(lengths) / 1000)
    assert r.shape_km_total == pytest.approx(277.8, abs=0.1)
    assert r.shape_coverage == 1.0
    assert r.trips_per_day["median_by_weekday"] == {"Mon": 144, "Tue": 144, "Wed": 144, "Thu": 144, "Fri": 125, "Sat": 87}
    assert r.trips_per_day["days_without_service"] == 1097 - 935
    assert r.frequencies == {}  # frequencies.txt is there but header-only
    assert r.blocks == {"blocks": 0, "trips": 0} and r.problems == []
    assert "Blocks\n  none (no block_id)" in r.to_text()


def test_israel_text_is_complete():
    r = inspect_feed(ISRAEL)
    assert r.counts["trips"] == 4 and r.shape_count == 1 and r.shape_km_total == pytest.approx(5.186, abs=0.001)
    text = r.to_text()
    assert "from calendar.txt: 2018-02-23 .. 2018-04-24 (61 days, 43 with service)" in text
    assert "Problems: 0 errors, 0 warnings" in text


@pytest.mark.skipif(not CAIRNS.is_file(), reason="shared/data/gtfs not beside the checkout")
def test_cairns_busiest_day_and_routes():
    r = inspect_feed(CAIRNS)
    assert r.busiest_date == dt.date(2014, 5, 30) and r.busiest_trips == 636  # the first Friday
    assert r.trips_per_day["median_by_weekday"]["Sun"] == 266
    assert len(r.routes) == 22 and r.routes["trips"].sum() == 1339
    assert r.routes[f"trips_{r.busiest_date}"].sum() == 636
    assert r.shape_count == 54 and r.shape_km_total == pytest.approx(1255.0, abs=0.1)
    assert r.problems == []
    assert np.isclose(r.shape_coverage, 1.0)


def test_not_a_feed_report():
    r = inspect_feed("/nonexistent/feed")
    assert r.note == "not a GTFS feed" and len(r.errors) == 1
    assert "GTFS feed not found" in r.to_text()


# --- ebussim gtfs inspect: exit codes ----------------------------------------------------------
# 0: a feed read_feed accepts (warnings allowed); 2 with only the one-line error: no feed at all;
# 2 after the report: a feed with errors (gtfs build refuses it).

def _zip_of(folder: Path, out: Path, skip=()) -> Path:
    import zipfile

    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as zf:
        for p in sorted(folder.iterdir()):
            if p.name not in skip:
                zf.write(p, p.name)
    return out


def _damaged_member(tmp_path) -> Path:
    """A zip whose directory is intact but whose stop_times.txt data is not (bytes flipped)."""
    import zipfile

    good = _zip_of(ISRAEL, tmp_path / "good.zip")
    with zipfile.ZipFile(good) as zf:
        info = zf.getinfo("stop_times.txt")
    data = bytearray(good.read_bytes())
    start = info.header_offset + 30 + len(info.filename) + len(info.extra)  # local header, then the data
    for k in range(start + 20, start + 60):
        data[k] ^= 0xA5
    out = tmp_path / "damaged.zip"
    out.write_bytes(bytes(data))
    return out


def _unreadable(kind, tmp_path) -> Path:
    if kind == "missing":
        return tmp_path / "nope.zip"
    if kind == "one table":
        return ISRAEL / "stops.txt"
    if kind == "empty file":
        (tmp_path / "empty.zip").write_bytes(b"")
        return tmp_path / "empty.zip"
    if kind == "empty folder":
        (tmp_path / "feed").mkdir()
        return tmp_path / "feed"
    if kind == "not a zip":
        (tmp_path / "feed.zip").write_text("route_id,route_type\n")
        return tmp_path / "feed.zip"
    if kind == "truncated zip":
        data = _zip_of(ISRAEL, tmp_path / "whole.zip").read_bytes()
        (tmp_path / "cut.zip").write_bytes(data[: len(data) // 2])
        return tmp_path / "cut.zip"
    if kind == "zip without tables":
        import zipfile

        with zipfile.ZipFile(tmp_path / "docs.zip", "w") as zf:
            zf.writestr("README.md", "no tables here")
        return tmp_path / "docs.zip"
    if kind == "no stops.txt":
        return _zip_of(ISRAEL, tmp_path / "nostops.zip", skip=("stops.txt",))
    if kind == "damaged member":
        return _damaged_member(tmp_path)
    raise AssertionError(kind)


UNREADABLE = {
    "missing": "GTFS feed not found",
    "one table": r"not a GTFS feed \(one table; give the folder that holds it",
    "empty file": r"not a GTFS feed \(an empty file\)",
    "empty folder": "the folder holds no GTFS .txt tables",
    "not a zip": r"not a GTFS feed \(neither a folder nor a zip\)",
    "truncated zip": "a damaged or truncated zip",
    "zip without tables": "the zip holds no GTFS .txt tables",
    "no stops.txt": r"stops.txt: required file stops.txt missing \(found: agency.txt, calendar.txt",
    "damaged member": r"stop_times.txt: cannot be read \(.*\); the zip is damaged or unreadable: download or zip the feed again",
}


@pytest.mark.parametrize("kind", list(UNREADABLE))
def test_inspect_exits_2_with_one_line_for_no_feed(kind, tmp_path, capsys):
    import re

    from ebussim.cli import main

    path = _unreadable(kind, tmp_path)
    assert main(["gtfs", "inspect", str(path)]) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert len(err.splitlines()) == 1 and err.startswith(f"ebussim: error: {path}")
    assert re.search(UNREADABLE[kind], err), err
    assert "Traceback" not in err
    # gtfs build refuses it the same way, before it writes anything.
    assert main(["gtfs", "build", str(path), "--date", "2018-03-04", "--out", str(tmp_path / "out")]) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.splitlines()) == 1 and err.startswith(f"ebussim: error: {path}")
    assert not (tmp_path / "out" / "network").exists()


def test_inspect_exit_code_follows_the_errors(tmp_path, capsys):
    from ebussim.cli import main

    # Clean, and warnings only (the sample's empty shapes.txt): the report, exit 0.
    for feed, warns in ((ISRAEL, 0), (SAMPLE, 1)):
        assert main(["gtfs", "inspect", str(feed)]) == 0
        out, err = capsys.readouterr()
        assert f"Problems: 0 errors, {warns} warnings" in out and err == ""
    # An error: the report with the error, then one line, exit 2.
    import shutil

    folder = tmp_path / "feed"
    shutil.copytree(ISRAEL, folder)
    (folder / "calendar.txt").chmod(0o644)
    path = folder / "calendar.txt"
    path.write_text(path.read_text(encoding="utf-8").replace("20180223", "2018-02-23", 1), encoding="utf-8")
    assert main(["gtfs", "inspect", str(folder)]) == 2
    out, err = capsys.readouterr()
    assert "Problems: 1 errors, 0 warnings" in out
    assert "error: calendar.txt line 3, column 'start_date': '2018-02-23' is not a date YYYYMMDD" in out
    assert err == (f"ebussim: error: {folder}: 1 error (listed above); `ebussim gtfs build` and read_feed refuse the feed "
                   "until they are fixed\n")
