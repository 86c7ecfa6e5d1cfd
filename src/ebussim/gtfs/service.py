"""Service days (calendar.txt, calendar_dates.txt) and headway-based trips (frequencies.txt).

Pure computations on the typed tables that :func:`~ebussim.gtfs.read_feed` builds:

* calendar: ``start_day``, ``end_day`` (``datetime64``) and ``weekday_mask`` (bit 0 Monday ...
  bit 6 Sunday) beside the raw columns;
* calendar_dates: ``day`` (``datetime64``) and ``exception`` (1 adds the service on that day,
  2 removes it);
* frequencies: ``start_s``, ``end_s``, ``headway_s`` and ``exact`` (0 or 1).

A service runs on a day when calendar.txt says so (the day is within ``start_date`` ..
``end_date`` and its weekday flag is 1) or calendar_dates.txt adds it, unless
calendar_dates.txt removes it. Either file may be missing.
"""

from __future__ import annotations

import datetime as _dt
import re

import numpy as np
import pandas as pd

from ebussim.errors import GtfsError

WEEKDAYS = ("monday", "tuesday", "wednesday", "thursday", "friday", "saturday", "sunday")


def to_day(value) -> np.datetime64:
    """A day as ``numpy.datetime64[D]`` from a ``datetime.date``, ``'YYYY-MM-DD'`` or ``'YYYYMMDD'``.

    Examples
    --------
    >>> [str(to_day(d)) for d in ("2014-06-09", "20140609", _dt.date(2014, 6, 9))]
    ['2014-06-09', '2014-06-09', '2014-06-09']
    """
    if isinstance(value, np.datetime64):
        return value.astype("datetime64[D]")
    if isinstance(value, (_dt.datetime, pd.Timestamp)):
        value = value.date()
    if isinstance(value, _dt.date):
        return np.datetime64(value.isoformat(), "D")
    text = str(value).strip()
    m = re.fullmatch(r"(\d{4})-?(\d{2})-?(\d{2})", text)
    if m:
        try:
            return np.datetime64(_dt.date(*(int(x) for x in m.groups())).isoformat(), "D")
        except ValueError:
            pass
    raise GtfsError(f"date {value!r} is not a calendar date; give a datetime.date or 'YYYY-MM-DD' (e.g. '2014-06-09')")


def as_date(day: np.datetime64) -> _dt.date:
    """``datetime.date`` of a ``datetime64`` day."""
    return _dt.date.fromisoformat(str(np.datetime64(day, "D")))


def _days(series) -> np.ndarray:
    return np.asarray(series, dtype="datetime64[D]")


def _weekday(days: np.ndarray) -> np.ndarray:
    """0 = Monday ... 6 = Sunday (1970-01-01 was a Thursday)."""
    return (days.astype(np.int64) + 3) % 7


def _usable(calendar, calendar_dates):
    cal = None
    if calendar is not None and len(calendar):
        cal = calendar[calendar["start_day"].notna() & calendar["end_day"].notna() & (calendar["weekday_mask"] >= 0)]
    cd = None
    if calendar_dates is not None and len(calendar_dates):
        cd = calendar_dates[calendar_dates["day"].notna() & calendar_dates["exception"].isin([1, 2])]
    return cal, cd


def services_on(calendar, calendar_dates, day) -> list[str]:
    """Sorted service_ids running on ``day`` (rows with unreadable dates are skipped)."""
    if calendar is None and calendar_dates is None:
        raise GtfsError(
            "the feed has neither calendar.txt nor calendar_dates.txt, so its service days are unknown; "
            "add calendar.txt (weekdays and date range per service_id) or calendar_dates.txt (one row per service day)"
        )
    day = to_day(day)
    cal, cd = _usable(calendar, calendar_dates)
    on = set()
    if cal is not None:
        bit = 1 << int(_weekday(np.array([day]))[0])
        runs = (_days(cal["start_day"]) <= day) & (day <= _days(cal["end_day"])) & ((cal["weekday_mask"].to_numpy() & bit) != 0)
        on |= set(cal["service_id"].to_numpy()[runs])
    if cd is not None:
        today = cd[_days(cd["day"]) == day]
        on |= set(today.loc[today["exception"] == 1, "service_id"])
        on -= set(today.loc[today["exception"] == 2, "service_id"])
    return sorted(on)


def service_range(calendar, calendar_dates):
    """First and last day (``datetime64[D]``) that any calendar row mentions, or ``(None, None)``."""
    cal, cd = _usable(calendar, calendar_dates)
    ends = []
    if cal is not None and len(cal):
        ends += [_days(cal["start_day"]).min(), _days(cal["end_day"]).max()]
    if cd is not None and len(cd):
        d = _days(cd["day"])
        ends += [d.min(), d.max()]
    if not ends:
        return None, None
    return min(ends), max(ends)


def service_matrix(calendar, calendar_dates):
    """Days of the feed's range, service_ids, and ``active[day, service]`` (bool).

    Vectorised equivalent of :func:`services_on` over every day.
    """
    first, last = service_range(calendar, calendar_dates)
    if first is None:
        return np.array([], dtype="datetime64[D]"), [], np.zeros((0, 0), bool)
    cal, cd = _usable(calendar, calendar_dates)
    ids = set()
    if cal is not None:
        ids |= set(cal["service_id"])
    if cd is not None:
        ids |= set(cd["service_id"])
    ids = sorted(ids)
    col = {s: i for i, s in enumerate(ids)}
    days = np.arange(first, last + np.timedelta64(1, "D"), dtype="datetime64[D]")
    active = np.zeros((len(days), len(ids)), dtype=bool)
    if cal is not None and len(cal):
        bits = 1 << _weekday(days)
        start, end = _days(cal["start_day"]), _days(cal["end_day"])
        mask = cal["weekday_mask"].to_numpy()
        cols = np.array([col[s] for s in cal["service_id"]])
        runs = (days[:, None] >= start) & (days[:, None] <= end) & ((bits[:, None] & mask) != 0)
        # A service_id with several calendar rows (invalid, reported) runs when any row says so.
        for j in range(len(cols)):
            active[:, cols[j]] |= runs[:, j]
    if cd is not None and len(cd):
        rows = (_days(cd["day"]) - first).astype(np.int64)
        cols = np.array([col[s] for s in cd["service_id"]])
        exc = cd["exception"].to_numpy()
        active[rows[exc == 1], cols[exc == 1]] = True
        active[rows[exc == 2], cols[exc == 2]] = False
    return days, ids, active


def expand_frequencies(frequencies: pd.DataFrame, first_departure_s: pd.Series) -> pd.DataFrame:
    """One row per departure of each headway-based trip.

    Parameters
    ----------
    frequencies : DataFrame
        Typed frequencies.txt (``trip_id``, ``start_s``, ``end_s``, ``headway_s``, ``exact``).
    first_departure_s : Series
        Departure [s] of each template trip at its first stop, indexed by trip_id.

    Returns
    -------
    DataFrame
        ``trip_id`` (``f"{base}#{k}"``, k = 0, 1, ... in departure order over all rows of the
        base trip), ``base_trip_id``, ``departure_s`` (at the first stop: ``start_time +
        i * headway_secs`` while before ``end_time``), ``time_shift_s`` (to add to the
        template's stop times), ``headway_s`` and ``exact_times``. Rows with unusable values
        (reported by the checks) and trips without stop times are skipped.

    Examples
    --------
    >>> f = pd.DataFrame({"trip_id": ["T"], "start_s": [21600.0], "end_s": [25199.0], "headway_s": [1800.0], "exact": [0]})
    >>> expand_frequencies(f, pd.Series({"T": 21000.0}))[["trip_id", "departure_s", "time_shift_s"]].values.tolist()
    [['T#0', 21600.0, 600.0], ['T#1', 23400.0, 2400.0]]
    """
    columns = ["trip_id", "base_trip_id", "departure_s", "time_shift_s", "headway_s", "exact_times"]
    if frequencies is None or frequencies.empty:
        return pd.DataFrame({c: pd.Series(dtype=float if c.endswith("_s") else object) for c in columns})
    f = frequencies
    base_dep = f["trip_id"].map(first_departure_s).to_numpy(dtype=float)
    start, end, head = (f[c].to_numpy(dtype=float) for c in ("start_s", "end_s", "headway_s"))
    ok = np.isfinite(start) & np.isfinite(end) & np.isfinite(head) & (head > 0) & (end > start) & np.isfinite(base_dep)
    with np.errstate(invalid="ignore", divide="ignore"):
        count = np.where(ok, np.ceil((end - start) / np.where(ok, head, 1.0)), 0.0)
    # The checks bound the times to a week; a row beyond a departure a second for it is skipped.
    ok &= count <= 7 * 86400
    n = np.where(ok, count, 0).astype(np.int64)
    rows = np.repeat(np.arange(len(f)), n)
    k_in_row = np.arange(len(rows)) - np.repeat(np.cumsum(n) - n, n)
    dep = start[rows] + k_in_row * head[rows]
    base = f["trip_id"].to_numpy()[rows]
    out = pd.DataFrame({
        "base_trip_id": base,
        "departure_s": dep,
        "time_shift_s": dep - base_dep[rows],
        "headway_s": head[rows],
        "exact_times": f["exact"].to_numpy()[rows],
    })
    out = out.sort_values(["base_trip_id", "departure_s"], kind="stable").reset_index(drop=True)
    k = out.groupby("base_trip_id", sort=False).cumcount().to_numpy()
    out.insert(0, "trip_id", out["base_trip_id"].astype(str) + "#" + k.astype(str))
    return out[columns]
