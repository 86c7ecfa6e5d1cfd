"""GTFS reader: real feeds (Israel route 2126, Terre Haute, Cairns, Google's sample) and broken copies."""

import doctest
import shutil
import warnings
import zipfile
from pathlib import Path

import numpy as np
import pytest

import ebussim.gtfs.feed as feed_module
from ebussim.errors import GtfsError
from ebussim.gtfs import EARTH_RADIUS_M, parse_gtfs_time, read_feed
from ebussim.gtfs.feed import haversine_m

DATA = Path(__file__).resolve().parent / "data" / "gtfs"
ISRAEL = DATA / "israel_route_2126"
SAMPLE = DATA / "sample_gtfs.zip"
SHARED = Path(__file__).resolve().parents[2] / "shared" / "data" / "gtfs"
CAIRNS = SHARED / "cairns_gtfs.zip"
TERRE_HAUTE = DATA / "terre-haute-gtfs.zip"  # copied from shared/data (tests/data/README.md)
needs_cairns = pytest.mark.skipif(not CAIRNS.is_file(), reason="shared/data/gtfs not beside the checkout")
needs_terre_haute = pytest.mark.skipif(not TERRE_HAUTE.is_file(), reason="shared/data/gtfs not beside the checkout")

ISRAEL_TRIP = "435227_230218"
COLUMNS = ["stop_sequence", "stop_id", "stop_name", "lat_deg", "lon_deg", "arrival_s", "departure_s", "distance_m"]


@pytest.fixture(scope="module")
def israel():
    return read_feed(ISRAEL)


def broken_copy(tmp_path, edit=None):
    """A copy of the Israel feed with ``edit(folder)`` applied."""
    folder = tmp_path / "feed"
    shutil.copytree(ISRAEL, folder)
    for p in folder.iterdir():
        p.chmod(0o644)
    if edit:
        edit(folder)
    return folder


def replace_line(path, line_no, old, new):
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    assert old in lines[line_no - 1], (old, lines[line_no - 1])
    lines[line_no - 1] = lines[line_no - 1].replace(old, new, 1)
    path.write_text("".join(lines), encoding="utf-8")


def test_docstring_examples():
    result = doctest.testmod(feed_module)
    assert result.attempted > 0 and result.failed == 0


def test_gtfs_times_past_midnight_and_malformed():
    assert parse_gtfs_time("05:10:00") == 18600.0
    assert parse_gtfs_time("25:10:00") == 90600.0
    assert parse_gtfs_time(" 6:00:05 ") == 21605.0
    for bad in ("25:61:00", "abc", "12:00", "12:00:60", ""):
        with pytest.raises(GtfsError, match="is not H:MM:SS"):
            parse_gtfs_time(bad)


def test_israel_shape_is_5_19_km(israel):
    length_m = israel.shape_length_m("93890")
    assert round(length_m / 1000, 2) == 5.19  # shared/data/README.md: 150 points, 5.19 km
    assert israel.trip_shape_length_m(ISRAEL_TRIP) == length_m
    # shapes.txt lists the points out of order (it starts at sequence 143): they are sorted.
    assert israel.shapes["shape_pt_sequence"].is_monotonic_increasing
    # Haversine by hand over the first segment, with the stated radius.
    pts = israel.shapes.iloc[:2]
    lat1, lat2 = np.radians(pts["lat_deg"])
    dlon = np.radians(pts["lon_deg"].iloc[1] - pts["lon_deg"].iloc[0])
    h = np.sin((lat2 - lat1) / 2) ** 2 + np.cos(lat1) * np.cos(lat2) * np.sin(dlon / 2) ** 2
    assert haversine_m(*pts.iloc[0][["lat_deg", "lon_deg"]], *pts.iloc[1][["lat_deg", "lon_deg"]]) == pytest.approx(
        2 * EARTH_RADIUS_M * np.arcsin(np.sqrt(h)), rel=1e-12
    )


def test_israel_trip_stops_on_the_shape(israel):
    stops = israel.trip_stops(ISRAEL_TRIP)
    assert list(stops.columns) == COLUMNS
    assert stops["stop_sequence"].tolist() == list(range(1, 19))
    assert stops["arrival_s"].iloc[0] == 5 * 3600 + 10 * 60  # 05:10:00
    assert stops["arrival_s"].iloc[-1] == 5 * 3600 + 28 * 60 + 54  # 05:28:54
    d = stops["distance_m"].to_numpy()
    assert np.all(np.diff(d) > 0)
    assert stops.attrs["distance_source"] == "shape"
    assert stops.attrs["max_stop_offset_m"] < 10.0
    # The last stop projects 22 m before the shape's end (5,163.7 of 5,186.1 m): within 1 %.
    length_m = israel.shape_length_m("93890")
    assert abs(d[-1] / length_m - 1) < 0.01
    assert d[0] == pytest.approx(70.9, abs=1.0)  # the shape starts 71 m before the first stop
    # This feed's shape_dist_traveled happens to be metres from the first stop: it agrees
    # with the projection (not used by it) to within 4 m at every stop.
    sdt = stops.attrs["shape_dist_traveled"]
    assert np.max(np.abs((d - d[0]) - sdt)) < 4.0


def test_unknown_trip_lists_valid_ids(israel):
    with pytest.raises(GtfsError, match=r"unknown trip_id 'nope'; 4 trips, e.g. '435227_230218'"):
        israel.trip_stops("nope")
    with pytest.raises(GtfsError, match="unknown shape_id 'x'; 1 shapes, e.g. '93890'"):
        israel.shape_length_m("x")


def test_zip_with_a_folder_inside_reads_the_same(tmp_path, israel):
    z = tmp_path / "israel.zip"
    with zipfile.ZipFile(z, "w") as zf:
        for p in ISRAEL.iterdir():
            zf.write(p, f"israel/{p.name}")
    zipped = read_feed(z)
    assert zipped.trip_stops(ISRAEL_TRIP).equals(israel.trip_stops(ISRAEL_TRIP))


def test_bom_and_padded_headers_are_cleaned(tmp_path):
    def edit(folder):
        p = folder / "stops.txt"
        text = p.read_text(encoding="utf-8").split("\n", 1)
        header = ", ".join(text[0].split(","))
        p.write_bytes(("\ufeff" + header + "\n" + text[1]).encode("utf-8"))

    feed = read_feed(broken_copy(tmp_path, edit))
    assert {"stop_id", "stop_lat", "stop_lon"} <= set(feed.stops.columns)
    assert len(feed.trip_stops(ISRAEL_TRIP)) == 18


def test_sample_feed_without_shapes_uses_the_stops():
    feed = read_feed(SAMPLE)
    assert feed.shapes.empty
    with pytest.warns(UserWarning, match="distances are derived from the stops"):
        stops = feed.trip_stops("AB1")
    assert stops.attrs["distance_source"] == "stops"
    lat, lon = stops["lat_deg"].to_numpy(), stops["lon_deg"].to_numpy()
    expected = np.r_[0.0, np.cumsum(haversine_m(lat[:-1], lon[:-1], lat[1:], lon[1:]))]
    np.testing.assert_allclose(stops["distance_m"], expected)
    assert stops["distance_m"].iloc[-1] == pytest.approx(3285.4, abs=0.5)  # Beatty airport to Bullfrog, Nevada
    with pytest.warns(UserWarning, match="derived from the stops"):
        assert feed.trip_shape_length_m("AB1") == stops["distance_m"].iloc[-1]
    with pytest.raises(GtfsError, match="the feed has no shapes"):
        feed.shape_length_m("anything")


@needs_cairns
def test_cairns_reads_with_times_past_midnight():
    # (no wall-time bound here: on a shared CI machine it failed at 2.4 s; tools/bench_gtfs_build.py measures speed)
    with pytest.warns(UserWarning, match="65 of 37790 rows have no arrival/departure time"):
        feed = read_feed(CAIRNS)
    assert len(feed.stop_times) == 37_790
    assert feed.stop_times["departure_s"].max() == parse_gtfs_time("29:39:00")
    trip_id = "CNS2014-CNS_MUL-Weekday-00-4165936"  # City - Palm Cove, 23:10 -> 24:02
    stops = feed.trip_stops(trip_id)
    assert stops["arrival_s"].iloc[-1] == parse_gtfs_time("24:02:00")
    length_m = feed.trip_shape_length_m(trip_id)
    assert abs(stops["distance_m"].iloc[-1] / length_m - 1) < 0.001


@needs_terre_haute
def test_terre_haute_loop_and_interpolated_times():
    with pytest.warns(UserWarning, match="942 of 1866 rows have no arrival/departure time"):
        feed = read_feed(TERRE_HAUTE)
    # Ivy Tech -> Honey Creek Mall -> Ivy Tech: the first and last stop are one stop, at
    # both ends of a 24 km loop. A nearest-point projection would put both at the start.
    loop = feed.trip_stops("t_14617_b_236_tn_0")
    assert loop["stop_id"].iloc[0] == loop["stop_id"].iloc[-1]
    d = loop["distance_m"].to_numpy()
    assert d[0] < 5 and d[-1] == pytest.approx(feed.trip_shape_length_m("t_14617_b_236_tn_0"), abs=20)
    # The feed's shape_dist_traveled (metres here) agrees within 0.1 % although it is not used.
    np.testing.assert_allclose(d[1:], loop.attrs["shape_dist_traveled"][1:], rtol=1e-3)

    with pytest.warns(UserWarning, match=r"11 of 18 stop times were blank .* interpolated by distance"):
        stops = feed.trip_stops("t_76524_b_236_tn_9")
    assert stops.attrs["interpolated_times"] == 11
    arr, dep, d = stops["arrival_s"].to_numpy(), stops["departure_s"].to_numpy(), stops["distance_m"].to_numpy()
    assert not np.isnan(arr).any() and np.all(np.diff(arr) >= 0)
    timed = ~feed.stop_times.loc[feed.stop_times["trip_id"] == "t_76524_b_236_tn_9", "arrival_time"].eq("").to_numpy()
    # Between two timed stops the interpolated times are linear in distance.
    i0, i1 = np.flatnonzero(timed)[:2]
    if i1 - i0 > 1:
        k = i0 + 1
        expected = dep[i0] + (arr[i1] - dep[i0]) * (d[k] - d[i0]) / (d[i1] - d[i0])
        assert arr[k] == pytest.approx(expected)
    assert abs(d[-1] / feed.trip_shape_length_m("t_76524_b_236_tn_9") - 1) < 0.001


# --- broken copies of the Israel feed -------------------------------------------------------

def test_missing_stops_file(tmp_path):
    folder = broken_copy(tmp_path, lambda f: (f / "stops.txt").unlink())
    with pytest.raises(GtfsError, match=r"required file stops.txt missing \(found: .*routes.txt.*\).*add it"):
        read_feed(folder)


def test_missing_column_names_file_column_and_fix(tmp_path):
    def edit(folder):
        p = folder / "stops.txt"
        p.write_text(p.read_text(encoding="utf-8").replace("stop_lat,", "latitude,", 1), encoding="utf-8")

    with pytest.raises(GtfsError, match=r"stops.txt: required column 'stop_lat' missing .*add the column"):
        read_feed(broken_copy(tmp_path, edit))


def test_time_with_61_minutes_names_line_and_value(tmp_path):
    folder = broken_copy(tmp_path, lambda f: replace_line(f / "stop_times.txt", 5, "05:13:20,05:13:20", "25:61:00,05:13:20"))
    with pytest.raises(GtfsError, match=r"stop_times.txt line 5, column 'arrival_time': '25:61:00' is not a GTFS time"):
        read_feed(folder)


def test_text_time_names_line_and_value(tmp_path):
    folder = broken_copy(tmp_path, lambda f: replace_line(f / "stop_times.txt", 9, "05:19:00,381", "abc,381"))
    with pytest.raises(GtfsError, match=r"line 9, column 'departure_time': 'abc' is not a GTFS time"):
        read_feed(folder)


def test_unknown_stop_id_names_line_and_value(tmp_path):
    folder = broken_copy(tmp_path, lambda f: replace_line(f / "stop_times.txt", 7, ",387,", ",999999,"))
    with pytest.raises(GtfsError, match=r"stop_times.txt line 7, column 'stop_id': '999999' is not in stops.txt"):
        read_feed(folder)


def test_decreasing_time_names_the_row(tmp_path):
    folder = broken_copy(tmp_path, lambda f: replace_line(f / "stop_times.txt", 6, "05:16:03,05:16:03", "05:12:00,05:12:00"))
    with pytest.raises(GtfsError, match=r"line 6, column 'arrival_time': '05:12:00' is before departure_time '05:13:20' \(line 5\)"):
        read_feed(folder)


def test_blank_time_at_the_first_stop_is_refused(tmp_path):
    folder = broken_copy(tmp_path, lambda f: replace_line(f / "stop_times.txt", 2, "05:10:00,05:10:00", ","))
    with pytest.raises(GtfsError, match="line 2, column 'arrival_time': '' is blank at the trip's first stop"):
        read_feed(folder)


def test_blank_times_inside_a_trip_are_interpolated_and_counted(tmp_path):
    def edit(folder):
        replace_line(folder / "stop_times.txt", 5, "05:13:20,05:13:20", ",")
        replace_line(folder / "stop_times.txt", 6, "05:16:03,05:16:03", ",")

    with pytest.warns(UserWarning, match="2 of 72 rows have no arrival/departure time"):
        feed = read_feed(broken_copy(tmp_path, edit))
    with pytest.warns(UserWarning, match="2 of 18 stop times were blank"):
        stops = feed.trip_stops(ISRAEL_TRIP)
    d, t = stops["distance_m"].to_numpy(), stops["arrival_s"].to_numpy()
    # Stops 4 and 5 (index 3, 4) between 05:11:41 (index 2) and 05:16:51 (index 5).
    frac = (d[3:5] - d[2]) / (d[5] - d[2])
    np.testing.assert_allclose(t[3:5], t[2] + frac * (t[5] - t[2]))


def test_empty_shapes_file_falls_back_to_stops(tmp_path):
    folder = broken_copy(tmp_path, lambda f: (f / "shapes.txt").write_text("shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence\n"))
    feed = read_feed(folder)
    with pytest.warns(UserWarning, match="shape '93890' has no points; distances are derived from the stops"):
        stops = feed.trip_stops(ISRAEL_TRIP)
    # Straight lines between stops are shorter than the road.
    assert 0.8 * 5092 < stops["distance_m"].iloc[-1] < 5092


def test_no_warning_for_a_clean_feed():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        read_feed(ISRAEL).trip_stops(ISRAEL_TRIP)
