"""Property-based fuzz of GTFS feeds: random corruptions of the shipped test feeds.

Each case takes the Israel route 2126 feed (a folder) or, twice as often, Google's sample
feed (a zip, with frequencies.txt and calendar_dates.txt) and applies one to four
corruptions drawn by ``hypothesis``: a file dropped or emptied, a column dropped, cells
blanked or overwritten (text for numbers, bad times such as 25:99:00 and -1, bad dates, huge
and non-finite numbers, stray quotes, unknown ids so that a stop_times row points at a
missing trip or stop), rows duplicated (exactly, or with the key kept and a value changed),
rows shuffled, a file cut in mid-line, a byte-order mark, Latin-1 or UTF-16 bytes, CR or
CRLF line ends, ragged rows, random bytes; the feed is then written as a folder, a zip or a
truncated zip.

The property: :func:`~ebussim.gtfs.read_feed` (alone, and cut to a service day as
``gtfs build`` reads it, followed by the day's trips and stop times that the build takes
before it runs netconvert), :func:`~ebussim.gtfs.inspect_feed` (validate_feed's checks, and
the summary: service days, trips per day, headway expansion, shapes) and, on a feed read, one
trip's stops either give a usable result or raise an
:class:`~ebussim.errors.EbussimError` (a ``GtfsError`` for the feed itself); never any other
exception. And the two modes agree: read_feed refuses a feed exactly when validate_feed
finds an error in it (other than the missing calendar that read_feed only warns about).

150 cases from the fixed seed 20261217 (``@seed``, no example database), about 20-30 s of CPU.
"""

import io
import random
import tempfile
import warnings
import zipfile
from collections import Counter
from pathlib import Path

import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, seed, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from ebussim.errors import EbussimError  # noqa: E402
from ebussim.gtfs import Feed, inspect_feed, read_feed  # noqa: E402
from ebussim.schedule.build import day_trips  # noqa: E402

DATA = Path(__file__).resolve().parent / "data" / "gtfs"
FUZZ_SEED = 20261217
FUZZ_CASES = 150


def _tables(path: Path) -> dict[str, bytes]:
    if path.is_dir():
        return {p.name: p.read_bytes() for p in sorted(path.iterdir()) if p.suffix == ".txt"}
    with zipfile.ZipFile(path) as zf:
        return {n: zf.read(n) for n in zf.namelist() if n.endswith(".txt")}


# name -> (tables, a service day with trips)
BASES = {
    "israel": (_tables(DATA / "israel_route_2126"), "2018-03-04"),
    "sample": (_tables(DATA / "sample_gtfs.zip"), "2007-06-05"),
}

VALUES = [
    "", " ", "abc", "25:99:00", "24:60:00", "-1", "-1:00:00", "1:2:3", "99999999999999999999:00:00", "20181345",
    "2018-03-04", "00000000", "99999999", "1e400", "-1e400", "nan", "inf", "9" * 40, "-0", "0", "3.5", "1,5", '"', '"x',
    'x"y', "nosuch", "é", "\t", "0x1F", "١٢", "18446744073709551616",
]
# Extreme values for the typed columns, by the column's kind (the first key in its name).
EXTREMES = {
    "time": ["99999999999999999999:00:00", "168:00:00", "167:59:59", "-1:00:00", "24:60:00", "x", ""],
    "date": ["99991231", "00000000", "20180230", "2018-03-04", "x", ""],
    "": ["9" * 40, "1e400", "-1", "nan", "2147483648", "18446744073709551616", "x", ""],
}
TYPED = ("time", "date", "secs", "sequence", "lat", "lon", "type", "day", "exact", "dist")
KINDS = [
    "extreme", "extreme", "extreme", "drop_file", "empty_file", "header_only", "drop_column", "blank_cell", "set_cell",
    "set_cell", "duplicate_row", "duplicate_key", "shuffle_rows", "truncate", "bom", "latin1", "utf16", "line_ends",
    "stray_quote", "ragged_row", "random_bytes", "unknown_trip", "unknown_stop", "blank_lines",
]
CHECKED = ("stops.txt", "routes.txt", "trips.txt", "stop_times.txt", "calendar.txt", "calendar_dates.txt",
           "frequencies.txt", "shapes.txt")
# The tables read_feed types and checks are hit three times as often as the others.
FILES = sorted(set().union(*(t for t, _ in BASES.values())) - set(CHECKED)) + 3 * list(CHECKED)

# A corruption: its kind, the file it hits, and the seed of its choices (row, column, value, bytes).
mutation = st.tuples(st.sampled_from(KINDS), st.sampled_from(FILES), st.integers(0, 2**32 - 1))
case = st.tuples(
    st.sampled_from(["israel", "sample", "sample"]), st.lists(mutation, min_size=1, max_size=4),
    st.sampled_from(["dir", "dir", "zip", "cut_zip"]),
)


def _rows(data: bytes) -> list[list[str]]:
    return [line.split(",") for line in data.decode("utf-8", errors="replace").splitlines()]


def _join(rows) -> bytes:
    return ("\n".join(",".join(r) for r in rows) + "\n").encode("utf-8")


def mutate(tables: dict, m) -> dict:
    """``tables`` with one corruption ``m = (kind, file, seed)`` (a file the feed lacks: one of its own)."""
    kind, name, r = m
    rnd = random.Random(r)
    if name not in tables:
        name = rnd.choice(sorted(tables))
    if kind in ("unknown_trip", "unknown_stop") and "stop_times.txt" in tables:
        name = "stop_times.txt"
    data = tables[name]
    rows = _rows(data)
    header, body = (rows[0] if rows else []), rows[1:]
    row = rnd.choice(body) if body else None
    out = data
    if kind == "drop_file":
        return {n: d for n, d in tables.items() if n != name}
    elif kind == "empty_file":
        out = b""
    elif kind == "header_only":
        out = _join(rows[:1])
    elif kind == "drop_column" and header:
        k = rnd.randrange(len(header))
        out = _join([r[:k] + r[k + 1:] for r in rows])
    elif kind in ("blank_cell", "set_cell") and row:
        row[rnd.randrange(len(row))] = "" if kind == "blank_cell" else rnd.choice(VALUES)
        out = _join(rows)
    elif kind in ("unknown_trip", "unknown_stop") and row:
        col = "trip_id" if kind == "unknown_trip" else "stop_id"
        if col in header and header.index(col) < len(row):
            row[header.index(col)] = "nosuch"  # a stop_times row pointing at a missing trip or stop
        out = _join(rows)
    elif kind == "extreme" and row:
        # Every typed column of one row (or of all rows) set to an extreme value of its kind.
        for r in body if rnd.random() < 0.3 else [row]:
            for k, c in enumerate(header[: len(r)]):
                if any(t in c for t in TYPED):
                    r[k] = rnd.choice(next(v for key, v in EXTREMES.items() if key in c))
        out = _join(rows)
    elif kind == "duplicate_row" and body:
        i = rnd.randrange(1, len(rows))
        out = _join(rows[: i + 1] + [rows[i]] + rows[i + 1:])
    elif kind == "duplicate_key" and body:
        i = rnd.randrange(1, len(rows))
        copy = list(rows[i])
        copy[-1] = rnd.choice(VALUES)
        out = _join(rows[: i + 1] + [copy] + rows[i + 1:])
    elif kind == "shuffle_rows" and body:
        rnd.shuffle(body)
        out = _join([header, *body])
    elif kind == "truncate" and data:
        out = data[: rnd.randrange(len(data))]
    elif kind == "bom":
        out = b"\xef\xbb\xbf" + data
    elif kind == "latin1":
        out = data.replace(b",", "é,".encode("latin-1"), 1) if rnd.random() < 0.5 else data + "Zürich\n".encode("latin-1")
    elif kind == "utf16":
        out = data.decode("utf-8", errors="replace").encode("utf-16")
    elif kind == "line_ends":
        out = data.replace(b"\n", rnd.choice([b"\r\n", b"\r", b"\r\r\n"]))
    elif kind == "stray_quote" and data:
        i = rnd.randrange(len(data))
        out = data[:i] + b'"' + data[i:]
    elif kind == "ragged_row" and row:
        if rnd.random() < 0.5:
            row.extend(["x", "y"])  # more fields than the header
        else:
            del row[max(0, len(row) - 2):]  # fewer
        out = _join(rows)
    elif kind == "random_bytes" and data:
        i = rnd.randrange(len(data))
        out = data[:i] + rnd.randbytes(rnd.randint(1, 40)) + data[i:]
    elif kind == "blank_lines":
        out = data.replace(b"\n", b"\n\n", rnd.randint(1, 5))
    return {**tables, name: out}


def write(tables: dict, folder: Path, how: str, cut: int) -> Path:
    if how == "dir":
        feed = folder / "feed"
        feed.mkdir()
        for n, d in tables.items():
            (feed / n).write_bytes(d)
        return feed
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for n, d in tables.items():
            zf.writestr(n, d)
    data = buf.getvalue()
    if how == "cut_zip":
        data = data[: cut % max(1, len(data))]
    feed = folder / "feed.zip"
    feed.write_bytes(data)
    return feed


def outcome(f, *args, **kw):
    """("ok", result) or ("error", the EbussimError); any other exception propagates and fails the test."""
    try:
        return "ok", f(*args, **kw)
    except EbussimError as e:
        assert str(e).strip(), f"{f.__name__}: an error without a message"
        return "error", e


def check_case(base, mutations, how) -> str:
    tables, day = BASES[base]
    for m in mutations:
        tables = mutate(tables, m)
    with tempfile.TemporaryDirectory() as tmp, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        path = write(tables, Path(tmp), how, mutations[0][2])
        kind, feed = outcome(read_feed, path)
        report = inspect_feed(path)  # validate_feed's problems and the summary of the feed
        report.to_text()
        problems = report.problems
        assert (report.error() is None) == (report.readable and not report.errors)
        fatal = [p for p in problems if p.severity == "error" and "neither calendar.txt nor" not in p.message]
        if kind == "ok":
            assert isinstance(feed, Feed)
            assert not fatal, [str(p) for p in fatal]
            if len(feed.trips):
                outcome(feed.trip_stops, feed.trips["trip_id"].iloc[mutations[0][2] % len(feed.trips)])
        else:
            assert problems and any(p.severity == "error" for p in problems), (str(feed), [str(p) for p in problems])
        # What gtfs build reads before netconvert: the feed cut to the day, its trips and stop times.
        kind_day, cut = outcome(read_feed, path, date=day)
        if kind_day == "ok":
            outcome(day_trips, cut, day)
    return kind


def test_corrupted_feeds_give_a_feed_or_a_typed_error():
    seen = Counter()

    @seed(FUZZ_SEED)
    @settings(max_examples=FUZZ_CASES, deadline=None, database=None, suppress_health_check=list(HealthCheck))
    @given(case)
    def run(c):
        seen[check_case(*c)] += 1

    run()
    print(f"GTFS fuzz: {sum(seen.values())} cases from seed {FUZZ_SEED}: {seen['ok']} read, {seen['error']} refused")
    assert seen["ok"] and seen["error"], seen  # the corruptions reach both outcomes
