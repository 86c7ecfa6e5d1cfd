"""GTFS feeds: the tables typed and checked, service days, headway-based trips, per-trip stop lists.

A feed is a directory or a ``.zip`` of GTFS ``.txt`` tables. Every table is read as strings
(pandas guesses nothing), headers and values are stripped of byte-order marks and padding,
and the columns this package uses are typed into SI columns with a unit suffix beside the
raw GTFS ones:

* ``stops``: ``lat_deg``, ``lon_deg``;
* ``stop_times``: ``arrival_s``, ``departure_s`` (seconds after midnight of the service day,
  beyond 86,400 for trips running past midnight; NaN where a non-timepoint is left blank),
  ``stop_sequence`` (int);
* ``shapes``: ``lat_deg``, ``lon_deg``, ``shape_pt_sequence`` (int);
* ``calendar``: ``start_day``, ``end_day``, ``weekday_mask``; ``calendar_dates``: ``day``,
  ``exception``; ``frequencies``: ``start_s``, ``end_s``, ``headway_s``, ``exact``
  (see :mod:`ebussim.gtfs.service`).

Each table's index is the row's line number in its file (the header is line 1); error
messages quote it. ``shape_dist_traveled`` is used only when the caller declares its unit
(``read_feed(..., shape_dist_units="m")``): GTFS does not declare it (feeds use m, km,
miles or feet), so by default distances are measured on the shape.

The checks live beside the readers and report to a :class:`~ebussim.gtfs.problems.Checker`:
:func:`read_feed` runs them all, raises one :class:`~ebussim.errors.GtfsError` naming every
error (a headline with the count, a line each) and warns (``UserWarning``) once for each kind
of warning; :func:`~ebussim.gtfs.validate_feed` runs the same checks, collects every problem
and adds the stop-to-shape check. Rows that repeat an earlier row of their table exactly are
dropped with one warning per table (a repeated key with other values is an error). With ``routes=`` or
``date=``, the rows of the other trips in stop_times.txt and shapes.txt are skipped before
parsing where that is safe, and are not checked (their trip_ids still are).

Service days and headway-based trips: :meth:`Feed.service_ids_on`, :meth:`Feed.trips_on`,
:meth:`Feed.stop_times_of`, :meth:`Feed.service_dates`.

Not handled: flexible-service rows without ``stop_id``, ``transfers.txt``, fares,
``agency_timezone`` (times are local service-day seconds).
"""

from __future__ import annotations

import datetime as _dt
import io
import re
import warnings
import zipfile
import zlib
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.errors import GtfsError, ParameterError
from ebussim.geodesy import EARTH_RADIUS_M, haversine_m  # noqa: F401 (re-exported)
from ebussim.gtfs.problems import Checker, user_stacklevel
from ebussim.gtfs.service import (
    WEEKDAYS, as_date, expand_frequencies, service_matrix, service_range, services_on, to_day,
)

#: Required tables and the columns of each that this reader needs.
REQUIRED_COLUMNS = {
    "stops.txt": ("stop_id", "stop_lat", "stop_lon"),
    "routes.txt": ("route_id", "route_type"),
    "trips.txt": ("route_id", "service_id", "trip_id"),
    "stop_times.txt": ("trip_id", "arrival_time", "departure_time", "stop_id", "stop_sequence"),
}
SHAPE_COLUMNS = ("shape_id", "shape_pt_lat", "shape_pt_lon", "shape_pt_sequence")
CALENDAR_COLUMNS = ("service_id", *WEEKDAYS, "start_date", "end_date")
CALENDAR_DATES_COLUMNS = ("service_id", "date", "exception_type")
FREQUENCY_COLUMNS = ("trip_id", "start_time", "end_time", "headway_secs")

#: Metres per unit of ``shape_dist_traveled`` for ``read_feed(shape_dist_units=...)``.
SHAPE_DIST_UNITS_M = {"m": 1.0, "km": 1000.0, "mi": 1609.344, "ft": 0.3048}

_TIME_PATTERN = r"^(\d+):([0-5]\d):([0-5]\d)$"
# A time this long after the service day's midnight is a typo, not a night service (and a
# headway period that long would expand to millions of departures).
_TIME_MAX_S = 168 * 3600
# Sequences, headways and the like are 32-bit in practice; beyond, the value is a typo.
_INT_MAX = 2**31 - 1
# A stop this far from its trip's shape is more likely a wrong shape or stop than GPS noise.
_OFF_SHAPE_WARN_M = 100.0
# A stop further than this from the median position of all stops, and further than 10 times
# the median stop's distance from it, is reported as far from the rest of the feed (Google's
# sample feed has a legitimate rural stop 63 km out; cities are within 25 km).
FAR_STOP_MIN_M = 100_000.0
FAR_STOP_MEDIAN_FACTOR = 10.0
# shape_dist_traveled and the projection onto the shape may differ by this fraction.
_SHAPE_DIST_TOLERANCE = 0.05


def parse_gtfs_time(value: str) -> float:
    """Seconds after midnight of a GTFS ``H:MM:SS`` time; hours may exceed 24.

    Examples
    --------
    >>> parse_gtfs_time("25:10:00")
    90600.0
    >>> parse_gtfs_time("6:00:05")
    21605.0
    """
    m = re.fullmatch(_TIME_PATTERN, str(value).strip())
    if m is None:
        raise GtfsError(f"time {value!r} is not H:MM:SS (minutes and seconds 00-59; hours may exceed 24)")
    h, mi, s = (float(x) for x in m.groups())
    return h * 3600.0 + mi * 60.0 + s


def format_gtfs_time(seconds) -> np.ndarray:
    """``H:MM:SS`` strings (hours past 24 kept) of seconds after midnight; ``""`` for NaN.

    Examples
    --------
    >>> format_gtfs_time([90600.0, 21605.0, float("nan")]).tolist()
    ['25:10:00', '06:00:05', '']
    """
    s = np.asarray(seconds, dtype=float)
    ok = np.isfinite(s)
    t = np.where(ok, np.round(s), 0).astype(np.int64)
    h, m, sec = t // 3600, t // 60 % 60, t % 60
    text = pd.Series(h).astype(str).str.zfill(2) + ":" + pd.Series(m).astype(str).str.zfill(2) + ":" + pd.Series(sec).astype(str).str.zfill(2)
    return np.where(ok, text.to_numpy(dtype=object), "")


#: What a feed is, for the messages that refuse a path.
_WHAT_A_FEED_IS = "give a directory of GTFS .txt tables or a .zip of them"
# Damaged zips fail in zipfile, zlib or the OS while a member is read.
_ZIP_ERRORS = (zipfile.BadZipFile, zipfile.LargeZipFile, zlib.error, EOFError, OSError, NotImplementedError,
               RuntimeError)  # RuntimeError: an encrypted member


class _Source:
    """The tables of a feed directory or zip, by file name.

    Raises GtfsError for a path that is no feed at all: missing, not a directory or zip, a
    damaged zip, or one without a single .txt table.
    """

    def __init__(self, path):
        self.path = Path(path)
        try:
            is_dir, is_file = self.path.is_dir(), self.path.is_file()
        except OSError as e:  # e.g. a name too long
            raise GtfsError(f"{self.path}: cannot be opened ({e.strerror or e}); {_WHAT_A_FEED_IS}") from None
        if is_dir:
            try:
                self.members = {p.name: p for p in self.path.iterdir() if p.suffix == ".txt" and p.is_file()}
            except OSError as e:
                raise GtfsError(f"{self.path}: the folder cannot be read ({e.strerror or e}); check its permissions") from None
            self.zip = None
        elif is_file:
            self.members = self._zip_members()
            self.zip = self.path
        elif self.path.exists():
            raise GtfsError(f"{self.path}: not a GTFS feed (neither a folder nor a file); {_WHAT_A_FEED_IS}")
        else:
            raise GtfsError(f"{self.path}: GTFS feed not found; {_WHAT_A_FEED_IS}")
        if not self.members:
            kind = "folder" if self.zip is None else "zip"
            raise GtfsError(f"{self.path}: the {kind} holds no GTFS .txt tables (stops.txt, routes.txt, trips.txt, "
                            f"stop_times.txt ...); {_WHAT_A_FEED_IS}")

    def _zip_members(self) -> dict:
        try:
            with self.path.open("rb") as f:
                head = f.read(4)
            if not zipfile.is_zipfile(self.path):
                if head.startswith(b"PK"):
                    raise zipfile.BadZipFile("no central directory at its end")
                what = "an empty file" if not head else "neither a folder nor a zip"
                if self.path.suffix == ".txt":
                    what = "one table; give the folder that holds it and the other tables"
                raise GtfsError(f"{self.path}: not a GTFS feed ({what}); {_WHAT_A_FEED_IS}")
            with zipfile.ZipFile(self.path) as zf:
                names = [n for n in zf.namelist() if n.endswith(".txt") and not n.startswith("__MACOSX/")]
        except _ZIP_ERRORS as e:
            raise GtfsError(f"{self.path}: a damaged or truncated zip ({e}); download or zip the feed again") from None
        # Feeds zipped with their folder keep the tables one level down: take the shallowest copy.
        members = {}
        for n in sorted(names, key=lambda n: n.count("/")):
            members.setdefault(n.rsplit("/", 1)[-1], n)
        return members

    def label(self, name: str) -> str:
        return f"{self.path}:{name}" if self.zip else str(self.path / name)

    def read_bytes(self, name: str) -> bytes:
        try:
            if self.zip is None:
                return self.members[name].read_bytes()
            with zipfile.ZipFile(self.zip) as zf:
                return zf.read(self.members[name])
        except _ZIP_ERRORS as e:
            what = "the file" if self.zip is None else "the zip"
            fix = "check its permissions" if self.zip is None else "download or zip the feed again"
            raise GtfsError(f"{self.label(name)}: cannot be read ({getattr(e, 'strerror', None) or e}); "
                            f"{what} is damaged or unreadable: {fix}") from None


def _read_table(src: _Source, name: str, cut=None):
    """One table as stripped strings, indexed by line number, blank lines dropped.

    ``cut=(column, keep, known)``: keep only the rows whose ``column`` is in ``keep``,
    selecting the lines before parsing when that is safe (no quotes in the file, every
    value of the column in ``known``). Returns ``(table, cut_done)``; without ``cut``, the table.
    """
    label = src.label(name)
    data = src.read_bytes(name)
    if cut is not None:
        subset = _preselect(data, *cut)
        if subset is not None:
            lines, body = subset
            try:
                df = _parse(body, label)
            except GtfsError:
                pass  # reparse the whole file below, for an error message with its line numbers
            else:
                df.index = pd.Index(lines, name="line")
                return _clean(df), True
    df = _parse(data, label)
    df.index = pd.RangeIndex(2, len(df) + 2, name="line")
    df = _clean(df)
    return (df, False) if cut is not None else df


def _parse(data: bytes, label) -> pd.DataFrame:
    try:
        df = pd.read_csv(
            io.BytesIO(data), dtype=str, keep_default_na=False, skip_blank_lines=False, encoding="utf-8-sig",
        )
    except pd.errors.EmptyDataError:
        df = pd.DataFrame()
    except UnicodeDecodeError as e:
        raise GtfsError(f"{label}: not UTF-8 ({e.reason} at byte {e.start}); GTFS tables are UTF-8: re-save the file as UTF-8") from None
    except pd.errors.ParserError as e:
        raise GtfsError(f"{label}: {e}; every row needs as many fields as the header (quote fields that hold commas)") from None
    df.columns = [str(c).lstrip("\ufeff").strip() for c in df.columns]
    # Blank lines are kept while reading so that the index can be the line number in the file.
    return df


def _clean(df):
    for c in df.columns:
        df[c] = df[c].astype(str).str.strip()
    if len(df.columns) and len(df):
        df = df[~(df == "").all(axis=1)]
    return df


def _preselect(data: bytes, column, keep, known):
    """Line numbers and header + lines of the rows whose ``column`` is in ``keep``, or None if unsafe."""
    if b'"' in data or b"\r\r" in data or (b"\r" in data and b"\r\n" not in data):
        return None  # quoted fields, or lines not ended by \n alone or \r\n: pandas splits them otherwise
    lines = data.split(b"\n")
    header = [h.strip() for h in lines[0].decode("utf-8-sig", errors="replace").lstrip("\ufeff").split(",")]
    if column not in header:
        return None
    k = header.index(column)
    if k == 0:
        keys = [line.split(b",", 1)[0].strip() for line in lines[1:]]
    else:
        keys = [(p[k] if len(p) > k else b"").strip() for p in (line.split(b",", k + 1) for line in lines[1:])]
    keep_b = {str(v).encode() for v in keep}
    if known is not None:
        known_b = {str(v).encode() for v in pd.unique(np.asarray(known, dtype=object))}
        if set(keys) - known_b - {b""}:
            return None  # unknown ids: the full read reports them with their lines
    rows = [i for i, key in enumerate(keys) if key in keep_b]
    body = b"\n".join([lines[0], *(lines[i + 1] for i in rows)]) + b"\n"
    return np.asarray(rows, dtype=np.int64) + 2, body


def _isin(series: pd.Series, values) -> np.ndarray:
    """``series.isin(values)`` as a bool array, by hashing (pandas' arrow-string isin loops in Python)."""
    if isinstance(values, (set, frozenset, tuple)):
        values = list(values)
    index = pd.Index(pd.unique(np.asarray(values, dtype=object)))
    return index.get_indexer(np.asarray(series, dtype=object)) >= 0


# --- checks shared by read_feed and validate_feed ----------------------------------------------

class _Ctx:
    """A feed source and the checker its problems go to."""

    def __init__(self, src: _Source, chk: Checker):
        self.src, self.chk = src, chk

    def table(self, name, *, required=False, cut=None):
        """The table ``name``, or None when it is absent (reported when required) or unreadable.

        With ``cut`` (see :func:`_read_table`), ``(table, cut_done)``.
        """
        if name not in self.src.members:
            if required:
                found = ", ".join(sorted(self.src.members)) or "no .txt tables"
                need = ", ".join(REQUIRED_COLUMNS)
                self.chk.add(
                    "error", name, str(self.src.path), None, None, None,
                    f"required file {name} missing (found: {found})",
                    f"a GTFS feed needs {need}: add it, or point at the folder or zip that holds the tables",
                )
            return None if cut is None else (None, False)
        try:
            got = _read_table(self.src, name, cut)
        except GtfsError as e:
            what, _, fix = str(e).split(": ", 1)[-1].rpartition("; ")
            self.chk.add("error", name, self.src.label(name), None, None, None, what or fix, fix if what else "fix the file",
                         text=str(e))
            return None if cut is None else (None, False)
        df, done = got if cut is not None else (got, False)
        df = self._exact_duplicates(df, name)
        return (df, done) if cut is not None else df

    def _exact_duplicates(self, df, name):
        """The table without rows that repeat an earlier row in every column (one warning per file).

        Peers (partridge, gtfs-kit, MobilityData's validator) treat such repeats as a
        warning: the copy says nothing new. A repeated key with other values stays an error.
        """
        if not len(df.columns) or len(df) < 2:
            return df
        dup = df.duplicated(keep="first").to_numpy()
        if not dup.any():
            return df
        lines = df.index.to_numpy()
        first_of = df.groupby(list(df.columns), sort=False, dropna=False).ngroup().to_numpy()
        first_line = {}
        for g, line in zip(first_of, lines):
            first_line.setdefault(g, line)
        pairs = [f"line {lines[i]} = line {first_line[first_of[i]]}" for i in np.flatnonzero(dup)[:5]]
        n = int(dup.sum())
        more = ", ..." if n > len(pairs) else ""
        what = "1 row repeats an earlier row exactly" if n == 1 else f"{n:,} rows repeat earlier rows exactly"
        self.chk.add(
            "warning", name, self.src.label(name), int(lines[np.flatnonzero(dup)[0]]), None, None,
            f"{what} ({', '.join(pairs)}{more})", "the copies are dropped: remove them from the file",
        )
        return df[~dup]

    def require(self, df, name, columns) -> bool:
        """Whether ``df`` has all ``columns``; each missing one is reported."""
        missing = [c for c in columns if c not in df.columns]
        for c in missing:
            self._missing_column(df, name, c, columns)
        return not missing

    def _missing_column(self, df, name, c, columns):
        label = self.src.label(name)
        what = f"required column {c!r} missing (header: {list(df.columns)})"
        fix = f"GTFS {name} needs {', '.join(columns)}: add the column or fix its spelling"
        # Its own message names the file, not a line.
        self.chk.add("error", name, label, 1, c, None, what, fix, text=f"{label}: {what}; {fix}")

    def rows(self, df, mask, name, column, what, fix, **kw):
        self.chk.rows(df, mask, name, self.src.label(name), column, what, fix, **kw)

    def add(self, severity, name, row, column, value, what, fix):
        self.chk.add(severity, name, self.src.label(name), row, column, value, what, fix)

    # typed columns: bad values become NaN (or -1) after being reported

    def floats(self, df, name, column, *, allow_empty=False) -> np.ndarray:
        s = df[column]
        vals = pd.to_numeric(s, errors="coerce").to_numpy(dtype=float, copy=True)
        empty = (s == "").to_numpy()
        bad = np.isnan(vals) & ~empty
        if not allow_empty:
            bad |= empty
        self.rows(df, bad, name, column, "is not a number", "give a decimal number")
        vals[bad] = np.nan
        return vals

    def ints(self, df, name, column, *, minimum=0) -> np.ndarray:
        vals = pd.to_numeric(df[column], errors="coerce").to_numpy(dtype=float)
        bad = ~np.isfinite(vals) | (vals < minimum) | (vals != np.floor(vals))
        what = "is not a non-negative integer" if minimum == 0 else f"is not an integer >= {minimum}"
        self.rows(df, bad, name, column, what, f"give a whole number >= {minimum}")
        huge = ~bad & (vals > _INT_MAX)
        self.rows(df, huge, name, column, f"is larger than {_INT_MAX:,}", "give a whole number that fits 32 bits")
        return np.where(bad | huge, -1, vals).astype(np.int64)

    def times(self, df, name, column) -> tuple[np.ndarray, np.ndarray]:
        """Seconds after midnight (NaN where blank or bad) and the blank mask."""
        codes, uniq = pd.factorize(df[column].to_numpy(dtype=object))  # few distinct times: parse each once
        parts = pd.Series(uniq, dtype=object).str.extract(_TIME_PATTERN)
        hms = parts.astype(float).to_numpy()
        secs_u = hms[:, 0] * 3600.0 + hms[:, 1] * 60.0 + hms[:, 2] if len(uniq) else np.zeros(0)
        empty_u = np.asarray(uniq == "", dtype=bool) if len(uniq) else np.zeros(0, bool)
        bad_u = np.isnan(secs_u) & ~empty_u
        late_u = secs_u >= _TIME_MAX_S
        secs_u[late_u] = np.nan
        secs, empty, bad, late = secs_u[codes], empty_u[codes], bad_u[codes], late_u[codes]
        self.rows(
            df, bad, name, column, "is not a GTFS time H:MM:SS",
            "minutes and seconds run 00-59, hours may exceed 24 for trips past midnight (25:10:00)",
        )
        self.rows(df, late, name, column, f"is {_TIME_MAX_S // 3600}:00:00 or later (a week after the service day began)",
                  "check the hours: times count from the service day's midnight (25:10:00 is 01:10 the next morning)")
        return secs, empty

    def dates(self, df, name, column) -> pd.Series:
        s = df[column]
        days = pd.to_datetime(s.where(s.str.fullmatch(r"\d{8}"), None), format="%Y%m%d", errors="coerce")
        self.rows(df, days.isna().to_numpy(), name, column, "is not a date YYYYMMDD", "write the date as YYYYMMDD, e.g. 20240131")
        return days

    def duplicates(self, df, name, columns, fix):
        """Report repeated keys; the table without the repeats (only reached when collecting)."""
        dup = df.duplicated(list(columns)).to_numpy()
        self.rows(df, dup, name, columns[-1], f"repeats (duplicate {' + '.join(columns)})", fix)
        return df[~dup] if dup.any() else df

    def unknown(self, df, name, column, known, table, *, severity="error", fix=None, skip_empty=False):
        if known is None:
            return
        bad = ~_isin(df[column], known)
        if skip_empty:
            bad &= (df[column] != "").to_numpy()
        self.rows(df, bad, name, column, f"is not in {table}", fix or f"add it to {table} or fix the id", severity=severity)


# --- the tables ------------------------------------------------------------------------------

def _stops(ctx: _Ctx):
    name = "stops.txt"
    df = ctx.table(name, required=True)
    if df is None or not ctx.require(df, name, REQUIRED_COLUMNS[name]):
        return None
    lat = ctx.floats(df, name, "stop_lat", allow_empty=True)
    lon = ctx.floats(df, name, "stop_lon", allow_empty=True)
    # Generic nodes (3) and boarding areas (4) may leave their position blank; stops may not.
    located = ~df["location_type"].isin(["3", "4"]).to_numpy() if "location_type" in df.columns else np.ones(len(df), bool)
    blank_lat, blank_lon = (df["stop_lat"] == "").to_numpy(), (df["stop_lon"] == "").to_numpy()
    ctx.rows(df, located & blank_lat, name, "stop_lat", "is blank", "a stop needs its latitude in degrees")
    ctx.rows(df, located & blank_lon, name, "stop_lon", "is blank", "a stop needs its longitude in degrees")
    out_lat, out_lon = np.abs(lat) > 90, np.abs(lon) > 180
    ctx.rows(df, out_lat, name, "stop_lat", "is outside -90..90", "give the latitude in degrees (WGS84)")
    ctx.rows(df, out_lon, name, "stop_lon", "is outside -180..180", "give the longitude in degrees (WGS84)")
    if "parent_station" in df.columns:
        ctx.unknown(df, name, "parent_station", df["stop_id"], "stops.txt (as a stop_id)", severity="warning",
                    fix="the parent station is ignored by this package: add the station or clear the field", skip_empty=True)
    if "stop_name" not in df.columns:
        df["stop_name"] = ""
    df["lat_deg"] = np.where(out_lat, np.nan, lat)
    df["lon_deg"] = np.where(out_lon, np.nan, lon)
    return ctx.duplicates(df, name, ("stop_id",), "stop_id must be unique")


def _routes(ctx: _Ctx):
    name = "routes.txt"
    df = ctx.table(name, required=True)
    if df is None or not ctx.require(df, name, REQUIRED_COLUMNS[name]):
        return None
    df = ctx.duplicates(df, name, ("route_id",), "route_id must be unique")
    for c in ("route_short_name", "route_long_name", "agency_id"):
        if c not in df.columns:
            df[c] = ""
    return df


def _calendar(ctx: _Ctx):
    name = "calendar.txt"
    df = ctx.table(name)
    if df is None or not ctx.require(df, name, CALENDAR_COLUMNS):
        return None
    mask = np.zeros(len(df), dtype=np.int64)
    bad_any = np.zeros(len(df), dtype=bool)
    for bit, day in enumerate(WEEKDAYS):
        bad = ~df[day].isin(["0", "1"]).to_numpy()
        ctx.rows(df, bad, name, day, "is not 0 or 1", f"write 1 if the service runs on {day}s, else 0")
        bad_any |= bad
        mask |= (df[day] == "1").to_numpy().astype(np.int64) << bit
    df["weekday_mask"] = np.where(bad_any, -1, mask)
    df["start_day"] = ctx.dates(df, name, "start_date")
    df["end_day"] = ctx.dates(df, name, "end_date")
    ctx.rows(df, (df["end_day"] < df["start_day"]).to_numpy(), name, "end_date", "is before start_date",
             "end_date is the service's last day: swap or fix the dates")
    ctx.duplicates(df, name, ("service_id",), "service_id must be unique in calendar.txt (add exceptions in calendar_dates.txt)")
    return df


def _calendar_dates(ctx: _Ctx):
    name = "calendar_dates.txt"
    df = ctx.table(name)
    if df is None or not ctx.require(df, name, CALENDAR_DATES_COLUMNS):
        return None
    df["day"] = ctx.dates(df, name, "date")
    bad = ~df["exception_type"].isin(["1", "2"]).to_numpy()
    ctx.rows(df, bad, name, "exception_type", "is not 1 or 2", "1 adds the service on that date, 2 removes it")
    df["exception"] = np.where(bad, 0, pd.to_numeric(df["exception_type"], errors="coerce").fillna(0)).astype(np.int64)
    ctx.duplicates(df, name, ("service_id", "date"), "one exception per service_id and date")
    return df


def _trips(ctx: _Ctx, routes, service_ids):
    name = "trips.txt"
    df = ctx.table(name, required=True)
    if df is None or not ctx.require(df, name, REQUIRED_COLUMNS[name]):
        return None
    df = ctx.duplicates(df, name, ("trip_id",), "trip_id must be unique")
    ctx.unknown(df, name, "route_id", None if routes is None else routes["route_id"], "routes.txt")
    if service_ids is not None:
        ctx.unknown(df, name, "service_id", service_ids, "calendar.txt or calendar_dates.txt", severity="warning",
                    fix="the trip never runs: add its service to calendar.txt or calendar_dates.txt, or fix the id")
    for c in ("shape_id", "direction_id", "block_id"):
        if c not in df.columns:
            df[c] = ""
    return df


def _frequencies(ctx: _Ctx, trip_ids):
    name = "frequencies.txt"
    df = ctx.table(name)
    if df is None or not ctx.require(df, name, FREQUENCY_COLUMNS):
        return None
    ctx.unknown(df, name, "trip_id", trip_ids, "trips.txt")
    df["start_s"], blank_start = ctx.times(df, name, "start_time")
    df["end_s"], blank_end = ctx.times(df, name, "end_time")
    ctx.rows(df, blank_start, name, "start_time", "is blank", "give the first departure H:MM:SS of the headway")
    ctx.rows(df, blank_end, name, "end_time", "is blank", "give the end H:MM:SS of the headway")
    head = ctx.ints(df, name, "headway_secs", minimum=1)
    df["headway_s"] = np.where(head > 0, head, np.nan)
    ctx.rows(df, (df["end_s"] <= df["start_s"]).to_numpy(), name, "end_time", "is not after start_time",
             "end_time is when the headway ends: make it later than start_time")
    exact = df["exact_times"] if "exact_times" in df.columns else pd.Series("", index=df.index)
    bad = ~exact.isin(["", "0", "1"]).to_numpy()
    ctx.rows(df, bad, name, "exact_times", "is not 0 or 1", "0 (or blank): frequency-based, 1: exact schedule", values=exact.to_numpy())
    df["exact"] = (exact == "1").to_numpy().astype(np.int64)
    # Two headway periods of one trip overlapping run the trip twice at once.
    srt = df.sort_values(["trip_id", "start_s"], kind="stable")
    same = srt["trip_id"].to_numpy()[1:] == srt["trip_id"].to_numpy()[:-1]
    overlap = np.r_[False, same & (srt["start_s"].to_numpy()[1:] < srt["end_s"].to_numpy()[:-1])]
    ctx.rows(srt, overlap, name, "start_time", "is before the end_time of the trip's previous headway period",
             "periods of one trip must not overlap (the trip would run twice): fix the times", severity="warning")
    return df


def _shapes(ctx: _Ctx, keep_ids=None):
    name = "shapes.txt"
    empty = pd.DataFrame({c: pd.Series(dtype=str) for c in SHAPE_COLUMNS})
    empty["lat_deg"] = empty["lon_deg"] = pd.Series(dtype=float)
    empty.index.name = "line"
    if name not in ctx.src.members:
        return empty
    if keep_ids is None:
        df, done = ctx.table(name), False
    else:
        df, done = ctx.table(name, cut=("shape_id", keep_ids, None))
    if df is None:
        return empty
    if df.empty and not done:  # header only: the feed has no shapes (trips fall back to their stops)
        ctx.add("warning", name, None, None, None, "has no rows",
                "trip shapes are derived from the stops (straight lines between stops): add the shapes for road distances")
        return empty
    if not ctx.require(df, name, SHAPE_COLUMNS):
        return empty
    if keep_ids is not None and not done:
        df = df[_isin(df["shape_id"], keep_ids)]
    lat = ctx.floats(df, name, "shape_pt_lat")
    lon = ctx.floats(df, name, "shape_pt_lon")
    ctx.rows(df, np.abs(lat) > 90, name, "shape_pt_lat", "is outside -90..90", "give degrees (WGS84)")
    ctx.rows(df, np.abs(lon) > 180, name, "shape_pt_lon", "is outside -180..180", "give degrees (WGS84)")
    df["lat_deg"] = np.where(np.abs(lat) > 90, np.nan, lat)
    df["lon_deg"] = np.where(np.abs(lon) > 180, np.nan, lon)
    df["shape_pt_sequence"] = ctx.ints(df, name, "shape_pt_sequence")
    ctx.duplicates(df, name, ("shape_id", "shape_pt_sequence"), "each point of a shape needs its own sequence number")
    df = df[np.isfinite(df["lat_deg"].to_numpy()) & np.isfinite(df["lon_deg"].to_numpy())]
    df = df.sort_values(["shape_id", "shape_pt_sequence"], kind="stable")
    n = df.groupby("shape_id", sort=False)["shape_id"].transform("size").to_numpy()
    first = np.r_[True, df["shape_id"].to_numpy()[1:] != df["shape_id"].to_numpy()[:-1]] if len(df) else np.zeros(0, bool)
    ctx.rows(df, first & (n < 2), name, "shape_id", "has a single point",
             "a shape needs at least 2 points; the trips using it get shapes derived from their stops", severity="warning")
    return df


def _stop_times(ctx: _Ctx, stops, trip_ids, keep_ids=None):
    name = "stop_times.txt"
    label = ctx.src.label(name)
    if keep_ids is None:
        df, done = ctx.table(name, required=True), False
    else:
        df, done = ctx.table(name, required=True, cut=("trip_id", keep_ids, trip_ids))
    if df is None or not ctx.require(df, name, REQUIRED_COLUMNS[name]):
        return None
    if not done:
        ctx.unknown(df, name, "trip_id", trip_ids, "trips.txt")
        if keep_ids is not None:
            df = df[_isin(df["trip_id"], keep_ids)].copy()
    ctx.unknown(df, name, "stop_id", None if stops is None else stops["stop_id"], "stops.txt")
    df["stop_sequence"] = ctx.ints(df, name, "stop_sequence")
    arr, blank_arr = ctx.times(df, name, "arrival_time")
    dep, blank_dep = ctx.times(df, name, "departure_time")
    # A timepoint with only one of the two times stands still for no time at all.
    arr = np.where(np.isnan(arr), dep, arr)
    dep = np.where(np.isnan(dep), arr, dep)
    df["arrival_s"] = arr
    df["departure_s"] = dep
    df["shape_dist_traveled_raw"] = (
        pd.to_numeric(df["shape_dist_traveled"], errors="coerce") if "shape_dist_traveled" in df.columns else np.nan
    )  # unit undeclared: used only with read_feed(shape_dist_units=...)
    df = df.sort_values(["trip_id", "stop_sequence"], kind="stable")
    untimed = (df["arrival_time"] == "").to_numpy() & (df["departure_time"] == "").to_numpy()
    ctx.duplicates(df, name, ("trip_id", "stop_sequence"), "stop_sequence must be unique within a trip")

    trip = df["trip_id"].to_numpy()
    first = np.r_[True, trip[1:] != trip[:-1]] if len(df) else np.zeros(0, bool)
    last = np.r_[trip[1:] != trip[:-1], True] if len(df) else np.zeros(0, bool)
    fix = "GTFS requires times at the first and last stop of a trip (blank times are interpolated only in between)"
    ctx.rows(df, first & untimed, name, "arrival_time", "is blank at the trip's first stop", fix)
    ctx.rows(df, last & untimed, name, "arrival_time", "is blank at the trip's last stop", fix)
    _check_monotonic(ctx, df, name)
    n_blank = int(untimed.sum())
    if n_blank and not ctx.chk.collect:
        warnings.warn(
            f"{label}: {n_blank} of {len(df)} rows have no arrival/departure time (non-timepoints); "
            "Feed.trip_stops interpolates them by distance along the trip",
            stacklevel=user_stacklevel(),
        )
    return df


def _check_monotonic(ctx, df, name):
    """Times must not decrease along a trip: arrival <= departure <= next arrival (blanks skipped)."""
    times = np.column_stack([df["arrival_s"].to_numpy(), df["departure_s"].to_numpy()]).ravel()
    trip = np.repeat(df["trip_id"].to_numpy(), 2)
    row = np.repeat(np.arange(len(df)), 2)
    col = np.tile([0, 1], len(df))
    known = ~np.isnan(times)
    times, trip, row, col = times[known], trip[known], row[known], col[known]
    back = np.r_[False, (np.diff(times) < 0) & (trip[1:] == trip[:-1])] if len(times) else np.zeros(0, bool)
    ks = np.flatnonzero(back)
    if not len(ks):
        return
    columns = ("arrival_time", "departure_time")
    fix = "times must not decrease along a trip in stop_sequence order: fix the time or the sequence"
    lines = df.index.to_numpy()
    for k in ks:
        column, prev_col = columns[col[k]], columns[col[k - 1]]
        what = (
            f"is before {prev_col} {df[prev_col].iloc[row[k - 1]]!r} (line {lines[row[k - 1]]}) "
            f"of trip {df['trip_id'].iloc[row[k]]!r}"
        )
        ctx.chk.add("error", name, ctx.src.label(name), lines[row[k]], column, df[column].iloc[row[k]], what, fix)


def _post_checks(ctx: _Ctx, stops, trips, stop_times, shapes):
    """Checks across tables, once all are read."""
    if trips is not None and stop_times is not None:
        n = trips["trip_id"].map(stop_times["trip_id"].value_counts()).fillna(0).to_numpy()
        ctx.rows(trips, n == 0, "trips.txt", "trip_id", "has no rows in stop_times.txt",
                 "the trip is skipped: add its stop times or remove the trip", severity="warning")
        ctx.rows(trips, n == 1, "trips.txt", "trip_id", "has a single row in stop_times.txt",
                 "a trip needs at least 2 stops; it is skipped", severity="warning")
    if trips is not None:
        named = (trips["shape_id"] != "").to_numpy()
        if len(shapes):
            ctx.unknown(trips, "trips.txt", "shape_id", shapes["shape_id"].unique(), "shapes.txt", severity="warning",
                        fix="the trip's shape is derived from its stops: add the shape or fix the id", skip_empty=True)
        elif named.any() and "shapes.txt" not in ctx.src.members:
            ctx.rows(trips, named, "trips.txt", "shape_id", "names a shape but the feed has no shapes.txt",
                     "trip shapes are derived from the stops: add shapes.txt", severity="warning")
    if stops is None:
        return
    lat, lon = stops["lat_deg"].to_numpy(), stops["lon_deg"].to_numpy()
    where = (stops["stop_lat"] + "," + stops["stop_lon"]).to_numpy()
    used = _isin(stops["stop_id"], stop_times["stop_id"]) if stop_times is not None else np.ones(len(stops), bool)
    zero = (lat == 0) & (lon == 0)
    fix0 = "(0, 0) is a placeholder in the Gulf of Guinea, not a stop position: give the stop's coordinates"
    ctx.rows(stops, zero & used, "stops.txt", "stop_lat,stop_lon", "is a placeholder position served by trips", fix0, values=where)
    ctx.rows(stops, zero & ~used, "stops.txt", "stop_lat,stop_lon", "is a placeholder position (no trip serves the stop)", fix0,
             values=where, severity="warning")
    ok = np.isfinite(lat) & np.isfinite(lon) & ~zero
    if ok.sum() < 3:
        return
    lat0, lon0 = float(np.median(lat[ok])), float(np.median(lon[ok]))
    d = np.full(len(stops), np.nan)
    d[ok] = haversine_m(lat0, lon0, lat[ok], lon[ok])
    limit = max(FAR_STOP_MIN_M, FAR_STOP_MEDIAN_FACTOR * float(np.median(d[ok])))
    far = ok & (d > limit)
    if far.any():
        whats = np.array([f"is {x / 1000:,.0f} km from the median position ({lat0:.5f}, {lon0:.5f}) of the feed's stops" for x in np.nan_to_num(d)], dtype=object)
        ctx.rows(stops, far, "stops.txt", "stop_lat,stop_lon", None,
                 f"stops further than {limit / 1000:,.0f} km are likely wrong (swapped lat/lon, a lost sign or digit): check the coordinates",
                 values=where, whats=whats, severity="warning")


def _route_ids(routes: pd.DataFrame, wanted, path) -> list[str]:
    """route_ids for ``wanted`` route_ids or route_short_names (one string or several)."""
    if isinstance(wanted, str):
        wanted = [wanted]
    ids = routes["route_id"].tolist()
    known = set(ids)
    out, unknown = [], []
    for w in (str(x).strip() for x in wanted):
        if w in known:
            out.append(w)
            continue
        by_name = routes.loc[routes["route_short_name"] == w, "route_id"].tolist()
        if by_name:
            out.extend(by_name)
        else:
            unknown.append(w)
    if unknown:
        some = ", ".join(f"{r} ({n})" if n else r for r, n in zip(ids[:8], routes["route_short_name"].iloc[:8]))
        raise GtfsError(
            f"{path}: route(s) {unknown} not in routes.txt as route_id or route_short_name; "
            f"{len(ids)} routes, e.g. {some}"
        )
    return list(dict.fromkeys(out))


def _selection(src, trips, route_tab, calendar, calendar_dates, routes, day):
    """The route_ids asked for (or None) and the trip_ids to keep, of ``routes`` on ``day``."""
    read_routes = None
    sel = trips
    if routes is not None:
        if route_tab is None:
            raise GtfsError(f"{src.path}: routes={routes!r} asked for, but routes.txt is unusable; fix it first")
        read_routes = tuple(_route_ids(route_tab, routes, src.path))
        sel = sel[_isin(sel["route_id"], read_routes)]
    if day is not None:
        if calendar is None and calendar_dates is None:
            # Reported as an error above, or the calendar files are unusable.
            raise GtfsError(f"{src.path}: date={as_date(day)} asked for, but the feed has no usable calendar.txt or "
                            "calendar_dates.txt; fix them first")
        sel = sel[_isin(sel["service_id"], services_on(calendar, calendar_dates, day))]
        if sel.empty:
            first, last = service_range(calendar, calendar_dates)
            span = f"{as_date(first)} .. {as_date(last)}" if first is not None else "no readable dates"
            on = f" on route(s) {list(read_routes)}" if read_routes else ""
            raise GtfsError(
                f"{src.path}: no trips{on} run on {as_date(day)} (the calendar spans {span}); pick a service day: "
                "read_feed(path).service_dates() lists the trips per day"
            )
    return read_routes, sel["trip_id"]


def _load(path, chk: Checker, *, routes=None, date=None, shape_dist_units=None):
    """Read and check a feed; the Feed, or None when a table it needs is unusable (collect mode)."""
    if shape_dist_units is not None and shape_dist_units not in SHAPE_DIST_UNITS_M:
        raise ParameterError(
            f"shape_dist_units={shape_dist_units!r} is not one of {sorted(SHAPE_DIST_UNITS_M)}; "
            "declare the unit of the feed's shape_dist_traveled, or leave it None to measure along the shapes"
        )
    day = None if date is None else to_day(date)
    ctx = _Ctx(_Source(path), chk)
    src = ctx.src
    for name in REQUIRED_COLUMNS:
        if name not in src.members:
            ctx.table(name, required=True)  # reports it (raises in read mode)
    stops = _stops(ctx) if "stops.txt" in src.members else None
    route_tab = _routes(ctx) if "routes.txt" in src.members else None
    calendar = _calendar(ctx)
    calendar_dates = _calendar_dates(ctx)
    if calendar is None and calendar_dates is None and "calendar.txt" not in src.members and "calendar_dates.txt" not in src.members:
        severity = "error" if (chk.collect or day is not None) else "warning"
        ctx.chk.add(
            severity, "calendar.txt", str(src.path), None, None, None,
            "neither calendar.txt nor calendar_dates.txt is in the feed, so its service days are unknown",
            "add calendar.txt (weekdays and date range per service_id) or calendar_dates.txt (one row per service day)",
        )
    service_ids = None
    if calendar is not None or calendar_dates is not None:
        service_ids = pd.concat([t["service_id"] for t in (calendar, calendar_dates) if t is not None]).unique()
    trips = _trips(ctx, route_tab, service_ids) if "trips.txt" in src.members else None

    keep = None
    read_routes = None
    if trips is not None and (routes is not None or day is not None):
        try:
            read_routes, keep = _selection(src, trips, route_tab, calendar, calendar_dates, routes, day)
        except GtfsError:
            if not chk.collect:
                chk.raise_errors(src.path)  # the errors so far are the likelier cause (a bad date, a lost route)
            raise
    all_trip_ids = None if trips is None else trips["trip_id"]
    frequencies = _frequencies(ctx, all_trip_ids)
    if keep is not None:
        trips = trips[_isin(trips["trip_id"], keep)]
        if frequencies is not None:
            frequencies = frequencies[_isin(frequencies["trip_id"], keep)]
    stop_times = _stop_times(ctx, stops, all_trip_ids, keep) if "stop_times.txt" in src.members else None
    shapes = _shapes(ctx, None if keep is None else trips["shape_id"].unique())
    _post_checks(ctx, stops, trips, stop_times, shapes)
    if not chk.collect:
        chk.raise_errors(src.path)
    if any(t is None for t in (stops, route_tab, trips, stop_times)):
        return None
    return Feed(
        str(src.path), stops, route_tab, trips, stop_times, shapes,
        calendar=calendar, calendar_dates=calendar_dates, frequencies=frequencies,
        shape_dist_units=shape_dist_units, read_date=None if day is None else as_date(day), read_routes=read_routes,
    )


def read_feed(path, *, routes=None, date=None, shape_dist_units=None) -> "Feed":
    """Read a GTFS feed from a directory or a ``.zip``.

    Parameters
    ----------
    path : str or Path
        Directory holding the ``.txt`` tables, or a zip of them (also one folder deep).
    routes : str or list of str, optional
        Keep only these routes (route_id, or route_short_name standing for all routes of that
        name). Trips, frequencies, stop_times and shapes are cut to them while reading, before
        the stop times are typed and checked: the other routes' rows are not checked.
    date : datetime.date or str, optional
        Keep only the trips of this service day (``'YYYY-MM-DD'``); the Feed then answers
        :meth:`Feed.trips_on` for that day only.
    shape_dist_units : {"m", "km", "mi", "ft"}, optional
        The unit of ``shape_dist_traveled`` in stop_times.txt, if you know it. Given, it is
        used by :meth:`Feed.trip_stops` (checked against the projection onto the shape);
        otherwise it is ignored (GTFS does not declare it, and it is never guessed).

    Returns
    -------
    Feed
        Typed tables; see the module docstring for the added columns.

    Raises
    ------
    GtfsError
        The path is no feed (missing, not a folder or zip, a damaged zip, no tables); or a
        required file (stops, routes, trips, stop_times) or column is missing, or values
        cannot be used (bad time or date, unknown stop, trip or route, duplicate id,
        decreasing times, a served stop at (0, 0)). One error for all of them: its message
        names each one's file, line, column and value (one line each, at most
        :data:`~ebussim.gtfs.problems.MAX_LISTED`, then ``... and N more``); ``err.problems``
        holds the :class:`~ebussim.gtfs.Problem` of each, ``err.problem`` the first. Also an
        unknown route in ``routes`` or a ``date`` without trips.

    Warns
    -----
    UserWarning
        Once per kind of repair or doubt, naming the first row and the count: stop_times rows
        without times (non-timepoints, interpolated later), trips without stop times
        (skipped), unknown shape_ids or an empty shapes.txt (shapes derived from the stops),
        stops far from the rest of the feed, services in no calendar, no calendar at all.
    """
    return _load(path, Checker(collect=False), routes=routes, date=date, shape_dist_units=shape_dist_units)


_TRIP_COLUMNS = [
    "trip_id", "base_trip_id", "route_id", "service_id", "direction_id", "block_id", "shape_id",
    "first_departure_s", "last_arrival_s", "time_shift_s",
]


@dataclass(repr=False)
class Feed:
    """A GTFS feed's typed tables (each indexed by line number in its file).

    Build it with :func:`read_feed`. ``shapes`` is empty when the feed has none;
    ``calendar``, ``calendar_dates`` and ``frequencies`` are None when their file is absent.
    ``read_date`` and ``read_routes`` record the filters the feed was read with (None: all).
    """

    path: str
    stops: pd.DataFrame
    routes: pd.DataFrame
    trips: pd.DataFrame
    stop_times: pd.DataFrame
    shapes: pd.DataFrame
    calendar: pd.DataFrame | None = None
    calendar_dates: pd.DataFrame | None = None
    frequencies: pd.DataFrame | None = None
    shape_dist_units: str | None = None
    read_date: _dt.date | None = None
    read_routes: tuple | None = field(default=None)

    def __post_init__(self):
        if self.shape_dist_units is not None and self.shape_dist_units not in SHAPE_DIST_UNITS_M:
            raise ParameterError(f"shape_dist_units={self.shape_dist_units!r} is not one of {sorted(SHAPE_DIST_UNITS_M)}")
        # Positions (not labels) of each trip's and shape's rows, already in sequence order.
        self._trip_rows = self.stop_times.groupby("trip_id", sort=False).indices
        self._shape_rows = self.shapes.groupby("shape_id", sort=False).indices
        self._trip_of = dict(zip(self.trips["trip_id"], range(len(self.trips))))
        self._stop_of = pd.Index(self.stops["stop_id"])

    def __repr__(self):
        cut = ""
        if self.read_routes is not None:
            cut += f", routes {list(self.read_routes)}"
        if self.read_date is not None:
            cut += f", date {self.read_date}"
        return (
            f"Feed({self.path!r}: {len(self.routes)} routes, {len(self.trips)} trips, "
            f"{len(self.stop_times)} stop_times, {len(self.stops)} stops, {len(self._shape_rows)} shapes{cut})"
        )

    # --- service days and headway-based trips ----------------------------------------------

    def service_ids_on(self, date) -> list[str]:
        """Sorted service_ids running on ``date`` (``datetime.date`` or ``'YYYY-MM-DD'``).

        calendar.txt (weekday flags between ``start_date`` and ``end_date``) and/or
        calendar_dates.txt (``exception_type`` 1 adds the service that day, 2 removes it).

        Raises
        ------
        GtfsError
            When the feed has neither file (add one), or the date is malformed.
        """
        try:
            return services_on(self.calendar, self.calendar_dates, date)
        except GtfsError as e:
            raise GtfsError(f"{self.path}: {e}") from None

    def _only_read_date(self, date, what):
        if self.read_date is not None and (date is None or as_date(to_day(date)) != self.read_date):
            asked = "other days" if date is None else str(as_date(to_day(date)))
            raise GtfsError(
                f"{self.path}: read with date={self.read_date}, so it holds that day's trips only and cannot give "
                f"{what} for {asked}; read it with read_feed(path) (no date=) instead"
            )

    @cached_property
    def _trip_times(self) -> pd.DataFrame:
        """Per trip_id with stop times: first departure, last arrival [s] and number of stops."""
        st = self.stop_times
        trip = st["trip_id"].to_numpy()
        if not len(trip):
            return pd.DataFrame({"first_departure_s": [], "last_arrival_s": [], "n_stops": []}, index=pd.Index([], name="trip_id"))
        first = np.r_[True, trip[1:] != trip[:-1]]
        last = np.r_[trip[1:] != trip[:-1], True]
        return pd.DataFrame(
            {
                "first_departure_s": st["departure_s"].to_numpy()[first],
                "last_arrival_s": st["arrival_s"].to_numpy()[last],
                "n_stops": np.diff(np.r_[np.flatnonzero(first), len(trip)]),
            },
            index=pd.Index(trip[first], name="trip_id"),
        )

    @cached_property
    def _frequency_trip_ids(self) -> set:
        return set() if self.frequencies is None else set(self.frequencies["trip_id"])

    @cached_property
    def _expansion(self) -> pd.DataFrame:
        """Every departure of every headway-based trip (see :func:`~ebussim.gtfs.service.expand_frequencies`)."""
        freq = self.frequencies
        if freq is not None:
            tt = self._trip_times
            runnable = tt.index[tt["n_stops"] >= 2]
            freq = freq[_isin(freq["trip_id"], runnable)]
        return expand_frequencies(freq, self._trip_times["first_departure_s"])

    @cached_property
    def _expanded_of(self) -> dict:
        e = self._expansion
        return dict(zip(e["trip_id"], zip(e["base_trip_id"], e["time_shift_s"].to_numpy(dtype=float))))

    def _runs(self, trips: pd.DataFrame) -> np.ndarray:
        """How many times each trip runs on a day of its service: 0 (fewer than 2 stops), 1, or its departures."""
        n_stops = trips["trip_id"].map(self._trip_times["n_stops"]).fillna(0).to_numpy()
        runs = (n_stops >= 2).astype(np.int64)
        freq = _isin(trips["trip_id"], self._frequency_trip_ids)
        if freq.any():
            per_base = self._expansion["base_trip_id"].value_counts()
            runs[freq] = trips["trip_id"][freq].map(per_base).fillna(0).to_numpy(dtype=np.int64)
        return runs

    def trips_on(self, date, routes=None) -> pd.DataFrame:
        """The trips that run on a service day, headway-based ones expanded to one row per departure.

        Parameters
        ----------
        date : datetime.date or str
            The service day (``'YYYY-MM-DD'``). Its trips may run past midnight: their times
            stay seconds after that day's midnight (beyond 86,400). Trips of the day before
            that run past midnight are in the day before's list.
        routes : str or list of str, optional
            route_ids or route_short_names (see :func:`read_feed`).

        Returns
        -------
        pandas.DataFrame
            One row per trip run, by ``first_departure_s`` then ``trip_id``: ``trip_id``,
            ``base_trip_id`` (the trips.txt trip), ``route_id``, ``service_id``,
            ``direction_id``, ``block_id`` and ``shape_id`` (``""`` where blank),
            ``first_departure_s``, ``last_arrival_s`` and ``time_shift_s`` (to add to the
            base trip's stop times). A trip listed in frequencies.txt runs only as its
            expansion ``f"{base}#{k}"``, k = 0, 1, ...: one departure every ``headway_secs``
            from ``start_time`` while before ``end_time``, its stop times those of the
            template shifted so that it leaves its first stop then (GTFS leaves the template's
            own times meaningless). Trips with fewer than 2 stop times are left out
            (:func:`read_feed` warns about them).
        """
        self._only_read_date(date, "the trips")
        sel = self.trips[_isin(self.trips["service_id"], self.service_ids_on(date))]
        if routes is not None:
            sel = sel[_isin(sel["route_id"], _route_ids(self.routes, routes, self.path))]
        tt = self._trip_times
        sel = sel[sel["trip_id"].map(tt["n_stops"]).fillna(0).to_numpy() >= 2]
        attrs = ["route_id", "service_id", "direction_id", "block_id", "shape_id"]
        freq = _isin(sel["trip_id"], self._frequency_trip_ids)
        plain = sel.loc[~freq, ["trip_id", *attrs]].copy()
        plain.insert(1, "base_trip_id", plain["trip_id"])
        plain["time_shift_s"] = 0.0
        exp = self._expansion
        exp = exp.loc[_isin(exp["base_trip_id"], sel["trip_id"][freq]), ["trip_id", "base_trip_id", "time_shift_s"]]
        exp = exp.merge(sel[["trip_id", *attrs]].rename(columns={"trip_id": "base_trip_id"}), on="base_trip_id", how="left")
        out = pd.concat([plain, exp], ignore_index=True) if len(exp) else plain.reset_index(drop=True)
        shift = out["time_shift_s"].to_numpy(dtype=float)
        out["first_departure_s"] = out["base_trip_id"].map(tt["first_departure_s"]).to_numpy(dtype=float) + shift
        out["last_arrival_s"] = out["base_trip_id"].map(tt["last_arrival_s"]).to_numpy(dtype=float) + shift
        out["time_shift_s"] = shift
        out = out[_TRIP_COLUMNS].sort_values(["first_departure_s", "trip_id"], kind="stable").reset_index(drop=True)
        out.attrs.update(date=as_date(to_day(date)), feed=self.path)
        return out

    def stop_times_of(self, trips_df) -> pd.DataFrame:
        """The stop_times rows of some trips, e.g. of :meth:`trips_on`, with times shifted.

        Parameters
        ----------
        trips_df : DataFrame
            With ``trip_id`` and, for expanded trips, ``base_trip_id`` and ``time_shift_s``
            (as :meth:`trips_on` returns); without them the trip_ids are trips.txt ones.

        Returns
        -------
        pandas.DataFrame
            The stop_times columns, trips in the order of ``trips_df`` and stops in
            ``stop_sequence`` order; ``trip_id`` is the expanded id, ``base_trip_id`` the
            trips.txt one; ``arrival_s``/``departure_s`` are shifted by ``time_shift_s`` (NaN
            kept for blank non-timepoints) and, for shifted rows, ``arrival_time`` and
            ``departure_time`` are rewritten to match. The index is the line in
            stop_times.txt (repeated for the runs of a headway-based trip).
        """
        trip_ids = trips_df["trip_id"].astype(str).to_numpy()
        base = trips_df["base_trip_id"].astype(str).to_numpy() if "base_trip_id" in trips_df.columns else trip_ids
        shift = trips_df["time_shift_s"].to_numpy(dtype=float) if "time_shift_s" in trips_df.columns else np.zeros(len(trip_ids))
        empty = np.zeros(0, dtype=np.int64)
        rows = [self._trip_rows.get(b, empty) for b in base]
        missing = [b for b in base if b not in self._trip_of]
        if missing:
            raise GtfsError(f"{self.path}: trip_id(s) {missing[:5]} not in trips.txt ({len(missing)} of {len(base)} trips)")
        n = np.array([len(r) for r in rows], dtype=np.int64)
        st = self.stop_times.iloc[np.concatenate(rows) if rows else empty].copy()
        st["trip_id"] = np.repeat(trip_ids, n)
        st.insert(1, "base_trip_id", np.repeat(base, n))
        s = np.repeat(shift, n)
        st["arrival_s"] = st["arrival_s"].to_numpy() + s
        st["departure_s"] = st["departure_s"].to_numpy() + s
        moved = s != 0
        if moved.any():
            for col, sec in (("arrival_time", "arrival_s"), ("departure_time", "departure_s")):
                raw = st[col].to_numpy(dtype=object).copy()
                fill = moved & (raw != "")
                raw[fill] = format_gtfs_time(st[sec].to_numpy()[fill])
                st[col] = raw
        return st

    def service_dates(self) -> pd.DataFrame:
        """Every day of the feed's calendar range with the number of trips run that day.

        Returns
        -------
        pandas.DataFrame
            ``date`` (``datetime.date``), ``weekday`` (``'Mon'`` ...), ``services`` (service_ids
            running) and ``trips`` (trips run, headway-based ones counted per departure:
            ``len(trips_on(date))``). Empty when no calendar row has readable dates.
        """
        self._only_read_date(None, "the trips per day")
        if self.calendar is None and self.calendar_dates is None:
            self.service_ids_on("2000-01-01")  # raises: no calendar at all
        days, ids, active = service_matrix(self.calendar, self.calendar_dates)
        runs = pd.Series(self._runs(self.trips), index=self.trips.index).groupby(self.trips["service_id"].to_numpy()).sum()
        per_service = runs.reindex(ids).fillna(0).to_numpy(dtype=np.int64)
        names = np.array(["Mon", "Tue", "Wed", "Thu", "Fri", "Sat", "Sun"])
        return pd.DataFrame({
            "date": [as_date(d) for d in days],
            "weekday": names[(days.astype(np.int64) + 3) % 7] if len(days) else np.array([], dtype=str),
            "services": active.sum(axis=1).astype(np.int64),
            "trips": active.astype(np.int64) @ per_service if len(ids) else np.zeros(len(days), np.int64),
        })

    # --- trips, stops and shapes ------------------------------------------------------------

    def _resolve(self, trip_id):
        """The trips.txt row of a trip_id (or of an expanded ``base#k``), its time shift and the id."""
        trip_id = str(trip_id)
        i = self._trip_of.get(trip_id)
        if i is not None:
            return self.trips.iloc[i], 0.0, trip_id
        if "#" in trip_id and self.frequencies is not None:
            hit = self._expanded_of.get(trip_id)
            if hit is not None:
                return self.trips.iloc[self._trip_of[hit[0]]], float(hit[1]), trip_id
        some = ", ".join(repr(t) for t in self.trips["trip_id"].iloc[:5])
        raise GtfsError(f"{self.path}: unknown trip_id {trip_id!r}; {len(self.trips)} trips, e.g. {some}")

    def _trip(self, trip_id) -> pd.Series:
        return self._resolve(trip_id)[0]

    def _shape_points(self, shape_id):
        rows = self._shape_rows.get(shape_id)
        if rows is None:
            return None
        pts = self.shapes.iloc[rows]
        return pts["lat_deg"].to_numpy(), pts["lon_deg"].to_numpy()

    def shape_length_m(self, shape_id) -> float:
        """Length of a shape [m]: haversine sum over its points in sequence order."""
        pts = self._shape_points(str(shape_id))
        if pts is None:
            if not self._shape_rows:
                raise GtfsError(f"{self.path}: unknown shape_id {shape_id!r}; the feed has no shapes (shapes.txt absent or empty)")
            some = ", ".join(repr(s) for s in list(self._shape_rows)[:5])
            raise GtfsError(f"{self.path}: unknown shape_id {shape_id!r}; {len(self._shape_rows)} shapes, e.g. {some}")
        lat, lon = pts
        return float(np.sum(haversine_m(lat[:-1], lon[:-1], lat[1:], lon[1:])))

    def trip_shape_length_m(self, trip_id) -> float:
        """Length of a trip's shape [m]; for a trip without shape points, the stop-to-stop length (warns)."""
        trip = self._trip(trip_id)
        pts = self._shape_points(trip["shape_id"])
        if pts is not None and len(pts[0]) >= 2:
            return self.shape_length_m(trip["shape_id"])
        return float(self.trip_stops(trip_id)["distance_m"].iloc[-1])

    def _stops_of(self, trip, trip_id):
        rows = self._trip_rows.get(trip["trip_id"])
        if rows is None or len(rows) < 2:
            n = 0 if rows is None else len(rows)
            raise GtfsError(f"{self.path}: trip {trip_id!r} has {n} row(s) in stop_times.txt; a trip needs at least 2 stops")
        st = self.stop_times.iloc[rows]
        return st, self.stops.iloc[self._stop_of.get_indexer(st["stop_id"])]

    def trip_shape(self, trip_id) -> pd.DataFrame:
        """The path of a trip: its shape's points, or, without a usable shape, its stops.

        Returns
        -------
        pandas.DataFrame
            ``lat_deg``, ``lon_deg`` and ``distance_m`` (haversine sum from the first point).
            ``attrs``: ``trip_id``, ``shape_id`` and ``derived`` (True when built from the
            stops: straight lines between consecutive stops, repeated positions dropped).

        Warns
        -----
        UserWarning
            When the shape is derived from the stops, naming the trip.
        """
        trip, _, trip_id = self._resolve(trip_id)
        shape_id = trip["shape_id"]
        pts = self._shape_points(shape_id) if shape_id else None
        if pts is not None and len(pts[0]) >= 2:
            lat, lon = pts
            derived = False
        else:
            why = f"shape {shape_id!r} has no points" if shape_id else "it has no shape_id"
            warnings.warn(
                f"trip {trip_id!r}: {why}; its shape is derived from its stops (straight lines between consecutive "
                "stops: shorter than the road, and a network built from it follows the stops only)",
                stacklevel=2,
            )
            _, stop = self._stops_of(trip, trip_id)
            lat, lon = stop["lat_deg"].to_numpy(), stop["lon_deg"].to_numpy()
            keep = np.r_[True, (np.diff(lat) != 0) | (np.diff(lon) != 0)]
            lat, lon = lat[keep], lon[keep]
            derived = True
        out = pd.DataFrame({
            "lat_deg": lat, "lon_deg": lon,
            "distance_m": np.r_[0.0, np.cumsum(haversine_m(lat[:-1], lon[:-1], lat[1:], lon[1:]))],
        })
        out.attrs.update(trip_id=trip_id, shape_id=shape_id, derived=derived)
        return out

    def trip_stops(self, trip_id) -> pd.DataFrame:
        """The stop list of one trip with times and distance along the trip.

        Parameters
        ----------
        trip_id : str
            A ``trip_id`` of trips.txt, or an expanded ``f"{base}#{k}"`` of :meth:`trips_on`
            (the template's stops with times shifted).

        Returns
        -------
        pandas.DataFrame
            One row per stop in ``stop_sequence`` order: ``stop_sequence``, ``stop_id``,
            ``stop_name``, ``lat_deg``, ``lon_deg``, ``arrival_s``, ``departure_s`` (seconds
            after midnight; blank GTFS times interpolated by distance) and ``distance_m``.
            With a shape, ``distance_m`` is the distance along the shape from its first point
            to each stop's projection; without one, the haversine distance summed from the
            first stop. When the feed was read with ``shape_dist_units``, ``distance_m`` is
            the feed's ``shape_dist_traveled`` in metres instead (where every stop has one and
            they do not decrease). ``attrs`` holds ``trip_id``, ``base_trip_id``, ``shape_id``,
            ``distance_source`` (``"shape"``, ``"stops"`` or ``"shape_dist_traveled"``),
            ``interpolated_times`` (count), ``max_stop_offset_m`` (largest stop-to-shape
            distance) and ``shape_dist_traveled`` (as in the feed).

        Warns
        -----
        UserWarning
            When distances are derived from the stops (no shape), when times were
            interpolated, when a stop lies more than 100 m from the shape, or when the
            declared ``shape_dist_traveled`` disagrees with the shape by more than 5 % (or is
            unusable).
        """
        trip, shift, trip_id = self._resolve(trip_id)
        st, stop = self._stops_of(trip, trip_id)
        lat = stop["lat_deg"].to_numpy()
        lon = stop["lon_deg"].to_numpy()
        shape_id = trip["shape_id"]
        pts = self._shape_points(shape_id) if shape_id else None
        offset_m = np.full(len(st), np.nan)
        if pts is not None and len(pts[0]) >= 2:
            distance_m, offset_m = _project_onto_shape(pts[0], pts[1], lat, lon)
            source = "shape"
            worst = int(np.argmax(offset_m))
            if offset_m[worst] > _OFF_SHAPE_WARN_M:
                warnings.warn(
                    f"trip {trip_id!r}: stop {st['stop_id'].iloc[worst]!r} is {offset_m[worst]:.0f} m from shape "
                    f"{shape_id!r}; its distance along the trip may be off (check the shape or the stop position)",
                    stacklevel=2,
                )
        else:
            why = f"shape {shape_id!r} has no points" if shape_id else "it has no shape_id"
            warnings.warn(
                f"trip {trip_id!r}: {why}; distances are derived from the stops (straight lines between "
                "consecutive stops, shorter than the road)",
                stacklevel=2,
            )
            distance_m = np.r_[0.0, np.cumsum(haversine_m(lat[:-1], lon[:-1], lat[1:], lon[1:]))]
            source = "stops"
        sdt = st["shape_dist_traveled_raw"].to_numpy(dtype=float)
        if self.shape_dist_units is not None:
            declared = _declared_distance(trip_id, sdt, self.shape_dist_units, distance_m, source)
            if declared is not None:
                distance_m, source = declared, "shape_dist_traveled"
        arr = st["arrival_s"].to_numpy(dtype=float) + shift
        dep = st["departure_s"].to_numpy(dtype=float) + shift
        n_interp = _interpolate_times(arr, dep, distance_m)
        if n_interp:
            warnings.warn(
                f"trip {trip_id!r}: {n_interp} of {len(st)} stop times were blank (non-timepoints) and are "
                "interpolated by distance along the trip",
                stacklevel=2,
            )
        out = pd.DataFrame({
            "stop_sequence": st["stop_sequence"].to_numpy(),
            "stop_id": st["stop_id"].to_numpy(),
            "stop_name": stop["stop_name"].to_numpy(),
            "lat_deg": lat,
            "lon_deg": lon,
            "arrival_s": arr,
            "departure_s": dep,
            "distance_m": distance_m,
        })
        out.attrs.update(
            trip_id=trip_id, base_trip_id=trip["trip_id"], shape_id=shape_id, distance_source=source,
            interpolated_times=n_interp,
            max_stop_offset_m=float(np.nanmax(offset_m)) if np.isfinite(offset_m).any() else float("nan"),
            shape_dist_traveled=sdt,
        )
        return out


def _ratio_text(ratio) -> str:
    return f"{100 * (ratio - 1):+.1f} %" if 0.5 < ratio < 2 else f"{ratio:.4g} times as long"


def _declared_distance(trip_id, sdt, units, measured_m, source):
    """``shape_dist_traveled`` in metres if usable, else None (warns either way when in doubt)."""
    factor = SHAPE_DIST_UNITS_M[units]
    if not np.isfinite(sdt).all() or np.any(np.diff(sdt) < 0):
        why = "is blank at some stops" if not np.isfinite(sdt).all() else "decreases along the trip"
        warnings.warn(
            f"trip {trip_id!r}: shape_dist_traveled {why}; distances are measured on the {'shape' if source == 'shape' else 'stops'} instead",
            stacklevel=3,
        )
        return None
    d = sdt * factor
    span, ref = d[-1] - d[0], measured_m[-1] - measured_m[0]
    if ref > 0:
        ratio = span / ref
        if source == "shape" and abs(ratio - 1) > _SHAPE_DIST_TOLERANCE:
            warnings.warn(
                f"trip {trip_id!r}: shape_dist_traveled in {units} spans {span:,.0f} m, the stops projected on the "
                f"shape {ref:,.0f} m ({_ratio_text(ratio)}); check the declared unit (m, km, mi, ft)",
                stacklevel=3,
            )
        elif source == "stops" and not (1 - _SHAPE_DIST_TOLERANCE <= ratio <= 3.0):
            warnings.warn(
                f"trip {trip_id!r}: shape_dist_traveled in {units} spans {span:,.0f} m, the straight lines between "
                f"its stops {ref:,.0f} m ({ratio:.4g} times as long; a road is 1-3 times longer); check the declared unit (m, km, mi, ft)",
                stacklevel=3,
            )
    return d


def _interpolate_times(arr, dep, distance_m) -> int:
    """Fill blank times in place, linear in distance between the timed stops around them."""
    miss = np.isnan(arr)
    if not miss.any():
        return 0
    n = len(arr)
    idx = np.arange(n)
    prev = np.maximum.accumulate(np.where(~miss, idx, -1))[miss]
    nxt = np.minimum.accumulate(np.where(~miss, idx, n)[::-1])[::-1][miss]
    d0, d1 = distance_m[prev], distance_m[nxt]
    span = d1 - d0
    # Stops at one place (span 0) share the time evenly by their order instead.
    frac = np.where(span > 0, (distance_m[miss] - d0) / np.where(span > 0, span, 1.0), (idx[miss] - prev) / (nxt - prev))
    t = dep[prev] + frac * (arr[nxt] - dep[prev])
    arr[miss] = t
    dep[miss] = t
    return int(miss.sum())


def ordered_projection(px, py, qx, qy):
    """Project points q onto polyline p in order: segment indices never decrease along q.

    Returns ``(seg, t, dist)``: segment index, fraction along it and distance per point. The
    sum of distances is least among monotone assignments (dynamic programming), so a stop served twice on a loop goes to the pass that fits
    the order of the stops.
    """
    ax, ay = px[:-1], py[:-1]
    ux, uy = np.diff(px), np.diff(py)
    l2 = ux * ux + uy * uy
    with np.errstate(invalid="ignore", divide="ignore"):
        t = ((qx[:, None] - ax) * ux + (qy[:, None] - ay) * uy) / l2
    t = np.clip(np.nan_to_num(t, nan=0.0), 0.0, 1.0)
    dist = np.hypot(ax + t * ux - qx[:, None], ay + t * uy - qy[:, None])
    n_q, n_seg = dist.shape
    seg = np.arange(n_seg)
    back = np.empty((n_q, n_seg), dtype=np.int64)
    cost = dist[0].copy()
    for i in range(1, n_q):
        best = np.minimum.accumulate(cost)
        new = np.r_[True, cost[1:] < best[:-1]]
        back[i] = np.maximum.accumulate(np.where(new, seg, 0))
        cost = dist[i] + best
    j = np.empty(n_q, dtype=np.int64)
    j[-1] = int(np.argmin(cost))
    for i in range(n_q - 1, 0, -1):
        j[i - 1] = back[i, j[i]]
    rows = np.arange(n_q)
    return j, t[rows, j], dist[rows, j]


def _project_onto_shape(shape_lat, shape_lon, stop_lat, stop_lon):
    """Distance along a shape [m] of each stop's projection, in stop order, and each stop's offset [m].

    The shape and stops are projected to a local equirectangular plane around the shape's
    centre (good to well under 0.1 % over a city). Each stop is matched to a segment so that
    the segments never go back along the trip and the summed stop-to-segment distance is
    least (dynamic programming over stops x segments): a stop served twice (loops, out and
    back) is thus placed on the pass that fits the order of the stops, not on whichever pass
    happens to be nearest. Along-shape positions use haversine segment lengths, so that the
    last position at the shape's end equals :meth:`Feed.shape_length_m`.
    """
    lat0 = 0.5 * (np.min(shape_lat) + np.max(shape_lat))
    lon0 = 0.5 * (np.min(shape_lon) + np.max(shape_lon))
    kx = np.radians(1.0) * EARTH_RADIUS_M * np.cos(np.radians(lat0))
    ky = np.radians(1.0) * EARTH_RADIUS_M

    def xy(lat, lon):
        dlon = (np.asarray(lon) - lon0 + 180.0) % 360.0 - 180.0  # across the antimeridian too
        return dlon * kx, (np.asarray(lat) - lat0) * ky

    px, py = xy(shape_lat, shape_lon)
    qx, qy = xy(stop_lat, stop_lon)
    j, t_seg, offset = ordered_projection(px, py, qx, qy)

    seg_m = haversine_m(shape_lat[:-1], shape_lon[:-1], shape_lat[1:], shape_lon[1:])
    start_m = np.r_[0.0, np.cumsum(seg_m)[:-1]]
    along = start_m[j] + t_seg * seg_m[j]
    # Two stops on one segment may project in reverse order: keep the distance non-decreasing.
    return np.maximum.accumulate(along), offset
