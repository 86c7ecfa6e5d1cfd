"""Validation of a GTFS feed: every problem of every row, errors and warnings.

:func:`validate_feed` runs the checks of :func:`~ebussim.gtfs.read_feed` in collecting mode
and a few more that reading skips:

* errors (``read_feed`` refuses the feed): a missing required file or column; a malformed
  time (``25:61:00``, ``abc``, 168:00:00 or later), date, number or flag (integers beyond
  32 bits); unknown stop_id, trip_id or route_id references; times decreasing along a trip; duplicate keys (stop_id, route_id, trip_id,
  trip_id + stop_sequence, shape_id + shape_pt_sequence, calendar service_id, calendar_dates
  service_id + date); latitude/longitude out of range; a served stop at (0, 0); no
  calendar.txt and no calendar_dates.txt;
* warnings (``read_feed`` reads the feed and warns): rows that repeat an earlier row exactly
  (dropped); stops far from the rest of the feed
  (:data:`~ebussim.gtfs.feed.FAR_STOP_MIN_M`) or more than 1 km from the shape of a trip
  serving them; unknown shape_ids and an empty shapes.txt (shapes derived from the stops);
  trips with no or a single stop time; services in no calendar; overlapping headway periods;
  no agency.txt.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.errors import GtfsError
from ebussim.gtfs.feed import EARTH_RADIUS_M, Feed, _load
from ebussim.gtfs.problems import Checker, Problem

#: A stop further than this from the shape of a trip serving it is reported [m].
OFF_SHAPE_LIMIT_M = 1000.0


def validate_feed(path) -> list[Problem]:
    """All problems of a GTFS feed (directory or ``.zip``), errors and warnings, in file order.

    Parameters
    ----------
    path : str or Path
        The feed.

    Returns
    -------
    list of Problem
        Empty for a clean feed. Each names the table, the line (1-based, header = 1; None
        for a whole file), the column, the value as written and the fix.

    Examples
    --------
    >>> from pathlib import Path
    >>> feed = Path(__file__).parents[3] / "tests" / "data" / "gtfs" / "israel_route_2126"
    >>> validate_feed(feed) if feed.is_dir() else []
    []
    """
    chk = Checker(collect=True)
    try:
        feed = _load(path, chk)
    except GtfsError as e:  # not a feed at all (no such path, not a zip, a damaged zip, no tables)
        return [Problem("error", str(path), None, None, None, str(e).removeprefix(f"{Path(path)}: "))]
    check_more(feed, chk, path)
    return chk.problems


def check_more(feed: Feed | None, chk: Checker, path) -> None:
    """The checks that only validation runs (they cost time or concern files reading ignores)."""
    from ebussim.gtfs.feed import _Source

    src = _Source(path)
    if "agency.txt" not in src.members:
        chk.add("warning", "agency.txt", str(src.path), None, None, None, "is missing",
                "GTFS requires agency.txt (agency_name, agency_url, agency_timezone): add it")
    if feed is not None:
        _stops_far_from_shapes(feed, chk, src)


def _stops_far_from_shapes(feed: Feed, chk: Checker, src) -> None:
    trips = feed.trips.loc[feed.trips["shape_id"] != "", ["trip_id", "shape_id"]]
    if trips.empty or feed.shapes.empty:
        return
    st = feed.stop_times[["trip_id", "stop_id"]].reset_index()
    pairs = st.merge(trips, on="trip_id").sort_values("line", kind="stable").drop_duplicates(["shape_id", "stop_id"])
    label = src.label("stop_times.txt")
    found = []
    for shape_id, group in pairs.groupby("shape_id", sort=False):
        pts = feed._shape_points(shape_id)
        if pts is None or len(pts[0]) < 2:
            continue
        at = feed._stop_of.get_indexer(group["stop_id"])
        ok = at >= 0
        if not ok.any():
            continue
        group = group[ok]
        stops = feed.stops.iloc[at[ok]]
        d = distance_to_polyline_m(pts[0], pts[1], stops["lat_deg"].to_numpy(), stops["lon_deg"].to_numpy())
        for (_, row), dist in zip(group.iterrows(), d):
            if dist > OFF_SHAPE_LIMIT_M:
                found.append((row["line"], row["stop_id"], shape_id, row["trip_id"], dist))
    for line, stop_id, shape_id, trip_id, dist in sorted(found):
        chk.add(
            "warning", "stop_times.txt", label, line, "stop_id", stop_id,
            f"is {dist / 1000:,.1f} km from shape {shape_id!r} of trip {trip_id!r} serving it",
            "check the stop's coordinates in stops.txt or the trip's shape_id (distances along the trip will be off)",
        )


def distance_to_polyline_m(line_lat, line_lon, lat, lon) -> np.ndarray:
    """Distance [m] of each point to the nearest segment of a polyline (local plane, exact enough to ~1 %).

    Examples
    --------
    >>> float(distance_to_polyline_m(np.array([0.0, 0.0]), np.array([0.0, 1.0]), np.array([0.01]), np.array([0.5]))[0]).__round__()
    1112
    """
    lat0 = 0.5 * (np.nanmin(line_lat) + np.nanmax(line_lat))
    lon0 = 0.5 * (np.nanmin(line_lon) + np.nanmax(line_lon))
    kx = np.radians(1.0) * EARTH_RADIUS_M * np.cos(np.radians(lat0))
    ky = np.radians(1.0) * EARTH_RADIUS_M

    def xy(la, lo):
        return ((np.asarray(lo) - lon0 + 180.0) % 360.0 - 180.0) * kx, (np.asarray(la) - lat0) * ky

    px, py = xy(line_lat, line_lon)
    qx, qy = xy(lat, lon)
    ax, ay, ux, uy = px[:-1], py[:-1], np.diff(px), np.diff(py)
    l2 = ux * ux + uy * uy
    out = np.empty(len(qx))
    for i in range(0, len(qx), 256):  # bounded memory for long shapes
        sx, sy = qx[i:i + 256, None], qy[i:i + 256, None]
        with np.errstate(invalid="ignore", divide="ignore"):
            t = np.clip(np.nan_to_num(((sx - ax) * ux + (sy - ay) * uy) / l2, nan=0.0), 0.0, 1.0)
        out[i:i + 256] = np.hypot(ax + t * ux - sx, ay + t * uy - sy).min(axis=1)
    return out


def problems_frame(problems: list[Problem]) -> pd.DataFrame:
    """Problems as a table (severity, table, row, column, value, message)."""
    return pd.DataFrame(
        [(p.severity, p.table, p.row, p.column, p.value, p.message) for p in problems],
        columns=["severity", "table", "row", "column", "value", "message"],
    )
