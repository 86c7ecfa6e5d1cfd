"""What a GTFS feed holds, at a glance: routes, service days, shapes, headways, blocks, problems.

:func:`inspect_feed` reads the feed once in validating mode (so a feed that
:func:`~ebussim.gtfs.read_feed` refuses is still described, with its problems) and returns an
:class:`InspectReport`; :meth:`InspectReport.to_text` renders it for ``ebussim gtfs inspect``.
"""

from __future__ import annotations

import datetime as _dt
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.errors import GtfsError
from ebussim.gtfs.feed import _load, _read_table, _Source
from ebussim.gtfs.problems import Checker, Problem, feed_error
from ebussim.gtfs.validate import check_more

#: GTFS route_type codes (basic and the common extended ones).
ROUTE_TYPES = {
    "0": "tram", "1": "metro", "2": "rail", "3": "bus", "4": "ferry", "5": "cable tram", "6": "aerial lift",
    "7": "funicular", "11": "trolleybus", "12": "monorail", "700": "bus", "702": "express bus", "704": "local bus",
    "800": "trolleybus", "900": "tram",
}


@dataclass
class InspectReport:
    """Summary of a GTFS feed (see :func:`inspect_feed`)."""

    path: str
    counts: dict = field(default_factory=dict)
    agencies: pd.DataFrame = field(default_factory=pd.DataFrame)
    routes: pd.DataFrame = field(default_factory=pd.DataFrame)
    service_days: pd.DataFrame = field(default_factory=pd.DataFrame)
    calendar_files: tuple = ()
    first_date: _dt.date | None = None
    last_date: _dt.date | None = None
    busiest_date: _dt.date | None = None
    busiest_trips: int = 0
    trips_per_day: dict = field(default_factory=dict)
    shape_coverage: float = float("nan")
    shape_count: int = 0
    shape_km_total: float = 0.0
    frequencies: dict = field(default_factory=dict)
    blocks: dict = field(default_factory=dict)
    problems: list = field(default_factory=list)
    note: str | None = None
    #: False when no feed could be read at all (no such path, not a feed, a damaged zip, a
    #: required table missing or unusable): the report then holds only the problems.
    readable: bool = True

    @property
    def errors(self) -> list[Problem]:
        return [p for p in self.problems if p.severity == "error"]

    @property
    def warnings(self) -> list[Problem]:
        return [p for p in self.problems if p.severity == "warning"]

    def error(self) -> GtfsError | None:
        """The error ``ebussim gtfs inspect`` exits with (2), or None for a feed without errors.

        An unreadable feed: its errors (one line, or a headline and a line each). A readable
        feed with errors: one line with their count, pointing at the report that lists them.
        """
        errs = self.errors
        if not self.readable:
            return feed_error(self.path, errs)
        if errs:
            err = GtfsError(f"{self.path}: {len(errs)} error{'s' if len(errs) > 1 else ''} (listed above); "
                            "`ebussim gtfs build` and read_feed refuse the feed until they are fixed")
            err.problem, err.problems = errs[0], errs
            return err
        return None

    def to_text(self, *, max_routes: int = 40, max_problems: int = 25) -> str:
        """A readable multi-section summary: every error, and warnings up to ``max_problems`` problems in all."""
        out = [f"GTFS feed {self.path}"]
        c = self.counts
        if c:
            out.append(
                f"  {c.get('agencies', 0)} agencies, {c['routes']} routes, {c['trips']:,} trips, {c['stop_times']:,} stop times, "
                f"{c['stops']:,} stops, {c['shapes']} shapes"
            )
        if self.note:
            out.append(f"  note: {self.note}")

        if len(self.agencies):
            out += ["", "Agencies"] + _indent(self.agencies.to_string(index=False))
        if len(self.routes):
            out += ["", f"Routes ({len(self.routes)})"]
            table = self.routes.head(max_routes).copy()
            table["route_long_name"] = table["route_long_name"].str.slice(0, 40)
            out += _indent(table.to_string(index=False))
            if len(self.routes) > max_routes:
                out.append(f"  ... and {len(self.routes) - max_routes} more routes")

        out += ["", "Service days"]
        if self.first_date is None:
            out.append("  no readable calendar (" + (", ".join(self.calendar_files) or "no calendar.txt, no calendar_dates.txt") + ")")
        else:
            t = self.trips_per_day
            out.append(f"  from {', '.join(self.calendar_files)}: {self.first_date} .. {self.last_date} "
                       f"({t['days']} days, {t['service_days']} with service)")
            if t["service_days"]:
                out.append(f"  busiest day: {self.busiest_date} ({self.busiest_date:%a}), {self.busiest_trips:,} trips")
                out.append(f"  trips per service day: min {t['min']:,}, median {t['median']:,.0f}, max {t['max']:,}")
                by_wd = ", ".join(f"{wd} {n:,.0f}" for wd, n in t["median_by_weekday"].items())
                out.append(f"  median trips by weekday: {by_wd}")
                if t["days_without_service"]:
                    out.append(f"  {t['days_without_service']} days in the range without service")

        out += ["", "Shapes"]
        if self.shape_count:
            out.append(f"  {self.shape_count} shapes, {self.shape_km_total:,.1f} km in all; "
                       f"{100 * self.shape_coverage:.1f} % of trips have a shape")
        else:
            out.append("  none: trip shapes are derived from the stops (straight lines)")
            if self.counts:
                out.append(f"  {100 * self.shape_coverage:.1f} % of trips have a shape")

        f = self.frequencies
        out += ["", "Frequencies (headway-based trips)"]
        if f.get("rows"):
            out.append(f"  {f['rows']} rows for {f['trips']} template trips; {f['departures_busiest_day']:,} departures on the busiest day"
                       f" ({f['exact']} rows with exact_times=1)")
        else:
            out.append("  none")
        b = self.blocks
        out += ["", "Blocks"]
        if b.get("blocks"):
            out.append(f"  {b['blocks']} block_ids on {b['trips']:,} of {self.counts.get('trips', 0):,} trips")
        else:
            out.append("  none (no block_id)")

        errs, warns = self.errors, self.warnings
        out += ["", f"Problems: {len(errs)} errors, {len(warns)} warnings"]
        if errs:
            out.append("  read_feed refuses this feed until the errors are fixed")
        shown = errs + warns[:max(0, max_problems - len(errs))]
        for p in shown:
            out.append(f"  {p}")
        if len(self.problems) > len(shown):
            out.append(f"  ... and {len(self.problems) - len(shown)} more warnings (--max-problems, or validate_feed, lists them all)")
        return "\n".join(out) + "\n"


def _indent(text: str) -> list[str]:
    return ["  " + line for line in text.splitlines()]


def inspect_feed(path) -> InspectReport:
    """Summarise a GTFS feed: routes, service days, shapes, frequencies, blocks and problems.

    Parameters
    ----------
    path : str or Path
        The feed (directory or ``.zip``).

    Returns
    -------
    InspectReport
        ``counts`` (rows per table), ``agencies``, ``routes`` (route_id, short and long name,
        type, trips in trips.txt, trips on the busiest day, distinct shapes),
        ``service_days`` (:meth:`Feed.service_dates`: trips per date), ``first_date``,
        ``last_date``, ``busiest_date``/``busiest_trips``, ``trips_per_day`` (min, median,
        max over service days, median by weekday), ``shape_coverage`` (share of trips.txt
        trips whose shape has points), ``shape_count``/``shape_km_total``, ``frequencies``,
        ``blocks`` and ``problems`` (as :func:`~ebussim.gtfs.validate_feed`).
    """
    chk = Checker(collect=True)
    try:
        src = _Source(path)
        feed = _load(path, chk)
    except GtfsError as e:
        p = Problem("error", str(path), None, None, None, str(e).removeprefix(f"{Path(path)}: "))
        return InspectReport(str(path), problems=[p], note="not a GTFS feed", readable=False)
    check_more(feed, chk, path)
    report = InspectReport(str(src.path), problems=chk.problems)
    report.calendar_files = tuple(n for n in ("calendar.txt", "calendar_dates.txt") if n in src.members)
    if "agency.txt" in src.members:
        try:
            agency = _read_table(src, "agency.txt")
            cols = [c for c in ("agency_id", "agency_name", "agency_timezone") if c in agency.columns]
            report.agencies = agency[cols].reset_index(drop=True)
        except GtfsError:
            pass
    if feed is None:
        report.note = "a required table is missing or unusable: see the problems"
        report.readable = False
        return report
    report.counts = {
        "agencies": len(report.agencies), "routes": len(feed.routes), "trips": len(feed.trips),
        "stop_times": len(feed.stop_times), "stops": len(feed.stops), "shapes": int(feed.shapes["shape_id"].nunique()),
    }

    # service days
    busiest = None
    if feed.calendar is not None or feed.calendar_dates is not None:
        days = feed.service_dates()
        report.service_days = days
        if len(days):
            report.first_date, report.last_date = days["date"].iloc[0], days["date"].iloc[-1]
            on = days[days["trips"] > 0]
            t = {"days": len(days), "service_days": len(on), "days_without_service": int(len(days) - len(on))}
            if len(on):
                i = int(np.argmax(days["trips"].to_numpy()))
                busiest = days["date"].iloc[i]
                report.busiest_date, report.busiest_trips = busiest, int(days["trips"].iloc[i])
                order = ["Mon", "Tue", "Wed", "Thu", "Fri", "Sat", "Sun"]
                by_wd = on.groupby("weekday")["trips"].median()
                t.update(
                    min=int(on["trips"].min()), median=float(on["trips"].median()), max=int(on["trips"].max()),
                    mean=float(on["trips"].mean()), median_by_weekday={wd: float(by_wd[wd]) for wd in order if wd in by_wd.index},
                )
            report.trips_per_day = t

    # routes
    trips = feed.trips
    per_route = trips.groupby("route_id").agg(
        trips=("trip_id", "size"), shapes=("shape_id", lambda s: int(s[s != ""].nunique())),
    )
    routes = feed.routes[["route_id", "route_short_name", "route_long_name", "route_type"]].copy()
    routes["route_type"] = routes["route_type"].map(lambda x: f"{x} {ROUTE_TYPES.get(x, '')}".strip())
    routes["trips"] = routes["route_id"].map(per_route["trips"]).fillna(0).astype(int).to_numpy()
    if busiest is not None:
        day_trips = feed.trips_on(busiest)
        routes[f"trips_{busiest}"] = routes["route_id"].map(day_trips["route_id"].value_counts()).fillna(0).astype(int).to_numpy()
    routes["shapes"] = routes["route_id"].map(per_route["shapes"]).fillna(0).astype(int).to_numpy()
    report.routes = routes.reset_index(drop=True)

    # shapes
    lengths = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for sid, rows in feed._shape_rows.items():
            if len(rows) >= 2:
                lengths[sid] = feed.shape_length_m(sid)
    report.shape_count = len(lengths)
    report.shape_km_total = float(sum(lengths.values())) / 1000.0
    report.shape_coverage = float(trips["shape_id"].isin(list(lengths)).mean()) if len(trips) else float("nan")

    # frequencies and blocks
    if feed.frequencies is not None and len(feed.frequencies):
        fr = feed.frequencies
        n_busy = 0
        if busiest is not None:
            n_busy = int((day_trips["trip_id"] != day_trips["base_trip_id"]).sum())
        report.frequencies = {
            "rows": len(fr), "trips": int(fr["trip_id"].nunique()), "exact": int((fr["exact"] == 1).sum()),
            "departures_busiest_day": n_busy,
        }
    blocked = trips["block_id"] != ""
    report.blocks = {"blocks": int(trips.loc[blocked, "block_id"].nunique()), "trips": int(blocked.sum())}
    if report.errors:
        report.note = f"{len(report.errors)} errors: read_feed refuses the feed; the counts below include the bad rows"
    return report
