"""GPS tracks (GPX or CSV): fixes -> along-track distance and speed -> :class:`~ebussim.trace.Trace`.

A GPS track is a list of fixes (time, latitude, longitude, optionally elevation). Raw fixes
are unusable as a speed trace: they come out of order or twice, jump kilometres when the
receiver loses lock, and wander a few metres while the bus stands, which differentiated
at 1 Hz looks like walking pace and adds distance. :func:`read_track` repairs what can be
repaired, warning about each repair and listing it in :attr:`GpsTrack.repairs`, and refuses
the rest with a :class:`~ebussim.errors.TrackError` naming the file, the point and the fix:

1. sort the fixes by time; drop fixes that repeat an earlier time;
2. drop jumps: the fewest fixes such that no step between the remaining ones is longer than
   ``max_speed_mps * dt + POSITION_NOISE_M``;
3. smooth the positions with a local linear fit in time over ``smooth_s`` (white GPS noise
   of 2 m per axis would otherwise add 9-19 % of distance on the SORT 2 cycle at 1 Hz);
4. snap standstills: consecutive fixes within ``STANDSTILL_RADIUS_M`` of their running mean
   (wider at the track ends, where the fit is noisier) are moved to that mean, and
   neighbouring clusters closer than the radius are merged, so jitter at a stop adds no
   distance;
5. ``distance_m``: cumulative haversine distance along that path; ``speed_mps``: the mean
   speed over a centred window of ``smooth_s`` (>= 0, and it integrates to the distance).

Known limits: a bus creeping below about 2 m/s gets its distance in steps of a few metres,
so its speed comes in pulses of the right mean; smoothing over 5 s cuts corners slightly
(-0.3 % of distance on a 200 m radius circle driven at SORT 2 speeds). GPS elevation is used
as recorded (it is noisy: prefer ``elevation=`` with terrain points).
"""

from __future__ import annotations

import csv
import math
import os
import re
import warnings
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from ebussim.errors import ParameterError, TrackError
from ebussim.geodesy import EARTH_RADIUS_M, haversine_m  # noqa: F401 (re-exported)
from ebussim.trace import Trace, check_step_s
from ebussim.userfile import check_readable, read_text

#: Fixes closer than this to the running mean of a standstill cluster are taken as standing [m].
#: 4 m keeps 2 m (per axis) white jitter at a stop at zero speed after smoothing, while a bus
#: creeping at 1 m/s still accumulates its distance, in steps of a few metres.
STANDSTILL_RADIUS_M = 4.0

#: Allowance for position noise when judging jumps [m]: at 10 Hz a 3 m fix error alone would
#: imply 30 m/s, so a step is a jump only if longer than ``max_speed_mps * dt`` plus this.
POSITION_NOISE_M = 25.0
#: Road length over which the grade is taken from the track's elevation [m].
GRADE_WINDOW_M = 50.0

# A burst of up to this many consecutive bad fixes can be bridged by the jump filter.
_JUMP_WINDOW = 50

_TIME_COLUMNS = ("time_s", "time", "timestamp", "datetime")
_LAT_COLUMNS = ("lat", "latitude", "lat_deg")
_LON_COLUMNS = ("lon", "lng", "longitude", "lon_deg", "long")
_ELEVATION_COLUMNS = ("elevation_m", "elevation", "ele", "altitude", "altitude_m", "alt")


@dataclass(frozen=True)
class GpsTrack:
    """A repaired GPS track, one entry per kept fix.

    Attributes
    ----------
    time_s : seconds since the first kept fix.
    lat_deg, lon_deg : the kept fixes as recorded (not smoothed) [deg].
    distance_m : cumulative along-track distance [m] along the smoothed path with standstill
        jitter removed; therefore not the plain haversine sum of ``lat_deg``/``lon_deg`` steps.
    speed_mps : mean speed over a centred window of ``smooth_s`` [m/s].
    elevation_m : height per fix [m] (from the track or the ``elevation`` source), or ``None``.
    name : label for reports.
    repairs : one sentence per repair made while reading (each was also warned).
    smooth_s : the smoothing window the speed was computed with [s].
    """

    time_s: np.ndarray
    lat_deg: np.ndarray
    lon_deg: np.ndarray
    distance_m: np.ndarray
    speed_mps: np.ndarray
    elevation_m: np.ndarray | None = None
    name: str = "track"
    repairs: list = field(default_factory=list)
    smooth_s: float = 5.0

    def __post_init__(self):
        t = np.asarray(self.time_s, dtype=float)
        for label in ("time_s", "lat_deg", "lon_deg", "distance_m", "speed_mps", "elevation_m"):
            a = getattr(self, label)
            if a is None:
                continue
            a = np.asarray(a, dtype=float)
            if a.shape != t.shape or t.ndim != 1:
                raise TrackError(f"{self.name}: {label} has shape {a.shape}, time_s has {t.shape}; all arrays need one value per fix")
            object.__setattr__(self, label, a)
        if len(t) < 2 or np.any(np.diff(t) <= 0):
            raise TrackError(f"{self.name}: a track needs at least 2 fixes at strictly increasing times")

    @property
    def duration_s(self) -> float:
        return float(self.time_s[-1] - self.time_s[0])

    def to_trace(self, dt_s: float = 1.0) -> Trace:
        """The track as a speed trace on a uniform grid ``0, dt_s, 2 dt_s, ...`` up to its end.

        Speed is the same centred window mean as :attr:`speed_mps`, over
        ``max(smooth_s, dt_s)``, so that each step's trapezoid carries the distance driven in
        it; elevation (if any) is interpolated linearly in time.
        """
        if not dt_s > 0:
            raise ParameterError(f"dt_s={dt_s!r}: the trace step must be > 0 s")
        check_step_s(dt_s, self.duration_s, self.name)  # not too many samples either
        t_grid = np.arange(0.0, self.duration_s + 1e-9 * max(1.0, self.duration_s), dt_s) + self.time_s[0]
        if len(t_grid) < 2:
            raise ParameterError(f"{self.name}: dt_s={dt_s:g} s is longer than the track ({self.duration_s:g} s); use a shorter step")
        speed = _window_speed(t_grid, self.time_s, self.distance_m, 0.5 * max(self.smooth_s, dt_s))
        # The window mean already carries each step's distance; this removes the residual of
        # the trapezoid rule (largest on short tracks and coarse steps) so the trace drives
        # exactly the track's distance.
        driven_m = float(np.sum(0.5 * (speed[1:] + speed[:-1])) * dt_s)
        if driven_m > 0:
            speed = speed * (float(np.interp(t_grid[-1], self.time_s, self.distance_m)) - self.distance_m[0]) / driven_m
        kw = {}
        if self.elevation_m is not None:
            # Heights at the distance the trace itself drives (its speed integrated), so each
            # step's rise is grade x the step's own distance.
            driven = self.distance_m[0] + np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * dt_s)])
            kw["elevation_m"] = self._elevation_along(driven)
        return Trace(t_grid - t_grid[0], speed, name=self.name, **kw)

    def _elevation_along(self, at_m, window_m: float = GRADE_WINDOW_M, step_m: float = 5.0):
        """Elevation at distances ``at_m``, smoothed over ``window_m`` of road.

        Smoothed over distance, not time, because GPS heights are noisy: a metre of noise over
        the half metre a creeping bus moves in a second would read as a 60 % grade, while a
        height smooth in distance changes by grade x distance in every step. The heights go
        onto a ``step_m`` grid along the road and through a first-order Savitzky-Golay filter
        (a moving straight-line fit, which keeps a steady grade exact up to the ends), then
        are interpolated linearly, so the profile is continuous.
        """
        from scipy.signal import savgol_filter

        d = self.distance_m
        h = self.elevation_m
        keep = np.r_[True, np.diff(d) > 0]  # standing still repeats a distance
        d, h = d[keep], h[keep]
        at = np.clip(at_m, d[0], d[-1])
        grid = np.linspace(d[0], d[-1], int(np.ceil((d[-1] - d[0]) / step_m)) + 1)  # ends on the track's ends
        h_grid = np.interp(grid, d, h)
        n = int(window_m / step_m) | 1  # odd number of grid points
        if len(grid) > n:
            h_grid = savgol_filter(h_grid, n, 1, mode="interp")
        elif len(grid) > 2:
            h_grid = np.polyval(np.polyfit(grid, h_grid, 1), grid)
        return np.interp(at, grid, h_grid)


def read_track(path, *, elevation=None, name: str | None = None, max_speed_mps: float = 30.0, smooth_s: float = 5.0) -> GpsTrack:
    """Read a GPS track from GPX (1.0 or 1.1) or CSV and repair it (see the module docstring).

    Parameters
    ----------
    path : ``.gpx`` (all ``<trkpt>`` of all ``<trkseg>`` in file order; each needs
        ``lat``, ``lon`` and ``<time>``, ``<ele>`` optional) or ``.csv`` (``,``, ``;`` or tab
        separated, header row; columns time (``time``, ``time_s``, ``timestamp``: ISO 8601,
        or seconds), ``lat``/``latitude``, ``lon``/``lng``/``longitude`` and optionally
        ``ele``/``elevation``/``elevation_m``/``altitude``). ISO times without a zone are UTC.
    elevation : ``None`` keeps the track's own elevation; a callable
        ``f(lat_deg, lon_deg) -> elevation_m`` (arrays); or the path of a CSV of points
        ``lat,lon,elevation_m`` (see :func:`elevation_from_points`). Replaces the track's own.
    name : label for reports (default: the GPX track name or the file name).
    max_speed_mps : steps implying more than this (plus :data:`POSITION_NOISE_M`) are jumps.
    smooth_s : smoothing window for positions and speed [s]; 0 = none. Tracks sampled more
        sparsely than this give the mean speed between fixes.
    """
    if not max_speed_mps > 0:
        raise ParameterError(f"max_speed_mps={max_speed_mps!r}: must be > 0 m/s")
    if not smooth_s >= 0:
        raise ParameterError(f"smooth_s={smooth_s!r}: must be >= 0 s (0 = no smoothing)")
    if elevation is not None and not callable(elevation) and not isinstance(elevation, (str, os.PathLike)):
        raise ParameterError(f"elevation={elevation!r}: give None, a callable f(lat_deg, lon_deg) or a CSV path of points")
    path = check_readable(path, "GPS track file", TrackError, "give a .gpx file or a .csv with time, lat, lon columns")
    suffix = path.suffix.lower()
    if suffix == ".gpx":
        t, lat, lon, ele, label = _read_gpx(path)
    elif suffix == ".csv":
        t, lat, lon, ele, label = _read_csv(path)
    else:
        raise TrackError(
            f"{path}: unknown track format {path.suffix or '(no extension)'!r}; "
            "give a .gpx file or a .csv with time, lat, lon columns"
        )
    label = name or label
    if elevation is not None:
        ele = np.full(len(t), math.nan)  # replaced below: its gaps need no repair
    repairs = []
    t, lat, lon, ele = _repair(str(path), t, lat, lon, ele, max_speed_mps, repairs)
    if elevation is not None:
        f = elevation if callable(elevation) else elevation_from_points(elevation)
        ele = _call_elevation(f, lat, lon, path)
    t = t - t[0]
    distance = _distance_along(t, lat, lon, 0.5 * smooth_s)
    speed = _window_speed(t, t, distance, 0.5 * smooth_s)
    return GpsTrack(t, lat, lon, distance, speed, ele, name=label, repairs=repairs, smooth_s=float(smooth_s))


def elevation_from_points(csv_path):
    """A callable ``f(lat_deg, lon_deg) -> elevation_m`` interpolating scattered points.

    ``csv_path`` holds columns ``lat``, ``lon`` and ``elevation_m`` (or the other names
    :func:`read_track` accepts), e.g. spot heights or a DEM exported as points. Inside their
    convex hull the height is interpolated linearly on a Delaunay triangulation; outside, the
    nearest point's height is used with a warning.
    """
    from scipy.interpolate import LinearNDInterpolator
    from scipy.spatial import QhullError, cKDTree

    path = check_readable(csv_path, "elevation points file", TrackError, "give a CSV of lat, lon, elevation_m points")
    header, line, rows = _csv_rows(path, "elevation points file")
    cols = {k: _find_column(path, header, line, aliases, what) for k, aliases, what in (
        ("lat", _LAT_COLUMNS, "latitude"), ("lon", _LON_COLUMNS, "longitude"), ("ele", _ELEVATION_COLUMNS, "elevation"))}
    lat, lon, ele = (np.array([_number(path, ln, r, cols[k], header) for ln, r in rows]) for k in ("lat", "lon", "ele"))
    for (ln, _), la, lo in zip(rows, lat, lon):
        _check_lat_lon(f"{path} line {ln}", la, lo)
    if len(lat) < 3:
        raise TrackError(f"{path}: {len(lat)} elevation points; interpolation needs at least 3 not on one line")
    lat0, lon0 = float(lat.mean()), float(lon.mean())
    xy = np.column_stack(_local_xy(lat, lon, lat0, lon0))
    try:
        linear = LinearNDInterpolator(xy, ele)
    except QhullError:
        raise TrackError(f"{path}: the elevation points lie on one line; they must span an area around the track") from None
    tree = cKDTree(xy)

    def elevation_at(lat_deg, lon_deg):
        la, lo = np.asarray(lat_deg, dtype=float).ravel(), np.asarray(lon_deg, dtype=float).ravel()
        q = np.column_stack(_local_xy(la, lo, lat0, lon0))
        z = linear(q)
        outside = ~np.isfinite(z)
        if np.any(outside):
            d, i = tree.query(q[outside])
            z[outside] = ele[i]
            warnings.warn(
                f"{path.name}: {int(outside.sum())} of {len(z)} points lie outside the elevation points' area; "
                f"used the nearest point's elevation (up to {float(d.max()):.0f} m away)",
                stacklevel=2,
            )
        return z.reshape(np.shape(lat_deg))

    elevation_at.__doc__ = f"Elevation [m] interpolated from the {len(ele)} points of {path.name}."
    return elevation_at


# --- reading -------------------------------------------------------------------------------


def _read_gpx(path: Path):
    from lxml import etree

    # No entity expansion or network access: a GPX file is data, not a document to resolve.
    parser = etree.XMLParser(resolve_entities=False, no_network=True)
    try:
        root = etree.parse(str(path), parser).getroot()
    except etree.XMLSyntaxError as e:
        raise TrackError(f"{path}: not valid GPX (XML error: {e}); export the track again as GPX 1.1") from None
    if etree.QName(root).localname != "gpx":
        raise TrackError(f"{path}: root element is <{etree.QName(root).localname}>, expected <gpx>")
    names = (root.find(p) for p in ("{*}trk/{*}name", "{*}metadata/{*}name", "{*}name"))  # 1.1 and 1.0 places
    label = next((el.text.strip() for el in names if el is not None and (el.text or "").strip()), path.name)
    t, lat, lon, ele = [], [], [], []
    for k, pt in enumerate(root.iter("{*}trkpt"), start=1):
        where = f"{path} trkpt {k} (line {pt.sourceline})"
        for attr in ("lat", "lon"):
            if pt.get(attr) is None:
                raise TrackError(f"{where}: no {attr} attribute; each <trkpt> needs lat and lon in decimal degrees")
        la, lo = _float(f"{where}, lat", pt.get("lat")), _float(f"{where}, lon", pt.get("lon"))
        _check_lat_lon(where, la, lo)
        tel = pt.find("{*}time")
        if tel is None or not (tel.text or "").strip():
            raise TrackError(f"{where}: no <time>; speed needs a timestamp per point: export the recorded track, not a planned route")
        t.append(_iso_seconds(f"{where}, <time>", tel.text))
        eel = pt.find("{*}ele")
        ele.append(_float(f"{where}, <ele>", eel.text) if eel is not None and (eel.text or "").strip() else math.nan)
        lat.append(la)
        lon.append(lo)
    if not t:
        others = sum(1 for _ in root.iter("{*}rtept", "{*}wpt"))
        hint = f" (found {others} <rtept>/<wpt>: routes and waypoints carry no times)" if others else ""
        raise TrackError(f"{path}: no <trkpt> points{hint}; a GPS track needs <trk><trkseg><trkpt> with <time>")
    return np.array(t), np.array(lat), np.array(lon), np.array(ele), label


def _csv_rows(path: Path, what: str = "GPS track file"):
    """Header, its line number and ``(line number, fields)`` rows; blank lines skipped."""
    text = read_text(path, what, TrackError)
    lines = text.splitlines()
    first = next((i for i, ln in enumerate(lines) if ln.strip()), None)
    if first is None:
        raise TrackError(f"{path}: empty file; a track CSV needs a header (e.g. time,lat,lon) and rows")
    sep = ";" if ";" in lines[first] else "\t" if "\t" in lines[first] else ","
    header = [h.strip() for h in next(csv.reader([lines[first]], delimiter=sep))]
    rows = []
    for i, fields in enumerate(csv.reader(lines[first + 1:], delimiter=sep), start=first + 2):
        if not any(f.strip() for f in fields):
            continue
        if len(fields) != len(header):
            raise TrackError(f"{path} line {i}: {len(fields)} fields, the header has {len(header)}")
        rows.append((i, fields))
    return header, first + 1, rows


def _find_column(path, header, line, aliases, what, required=True):
    lower = {h.lower(): j for j, h in enumerate(header)}
    j = next((lower[a] for a in aliases if a in lower), None)
    if j is None and required:
        raise TrackError(f"{path} line {line}: no {what} column; found {header}, name it one of {', '.join(aliases)}")
    return j


def _read_csv(path: Path):
    header, line, rows = _csv_rows(path)
    jt = _find_column(path, header, line, _TIME_COLUMNS, "time")
    jla = _find_column(path, header, line, _LAT_COLUMNS, "latitude")
    jlo = _find_column(path, header, line, _LON_COLUMNS, "longitude")
    je = _find_column(path, header, line, _ELEVATION_COLUMNS, "elevation", required=False)
    numeric_time = None
    t, lat, lon, ele = [], [], [], []
    for ln, r in rows:
        where = f"{path} line {ln}"
        s = r[jt].strip()
        if not s:
            raise TrackError(f"{where}, column {header[jt]!r}: blank time; every fix needs a time")
        if numeric_time is None:
            numeric_time = _is_number(s)  # the first row decides: seconds or ISO 8601
        if numeric_time:
            t.append(_float(f"{where}, column {header[jt]!r}", s, "a number of seconds (the first row gives seconds)"))
        else:
            t.append(_iso_seconds(f"{where}, column {header[jt]!r}", s, " or a number of seconds"))
        la, lo = _number(path, ln, r, jla, header), _number(path, ln, r, jlo, header)
        _check_lat_lon(where, la, lo)
        lat.append(la)
        lon.append(lo)
        ele.append(_number(path, ln, r, je, header, blank_ok=True) if je is not None else math.nan)
    return np.array(t), np.array(lat), np.array(lon), np.array(ele), path.name


def _number(path, ln, fields, j, header, blank_ok=False):
    s = fields[j].strip()
    if not s:
        if blank_ok:
            return math.nan
        raise TrackError(f"{path} line {ln}, column {header[j]!r}: blank; fill or delete the row")
    return _float(f"{path} line {ln}, column {header[j]!r}", s)


def _is_number(s: str) -> bool:
    try:
        float(s)
    except ValueError:
        return False
    return True


def _float(where, s, what="a number"):
    try:
        v = float(s)
    except (TypeError, ValueError):
        raise TrackError(f"{where}: {s!r} is not {what}") from None
    if not math.isfinite(v):
        raise TrackError(f"{where}: {s!r} is not a finite number; fill or delete the point")
    return v


def _check_lat_lon(where, lat_deg, lon_deg):
    if abs(lat_deg) > 90:
        raise TrackError(f"{where}: latitude {lat_deg:g} is outside [-90, 90]; give decimal degrees (are lat and lon swapped?)")
    if abs(lon_deg) > 180:
        raise TrackError(f"{where}: longitude {lon_deg:g} is outside [-180, 180]; give decimal degrees")


_FRACTION = re.compile(r"(?<=:\d\d)\.(\d+)")


def _iso_seconds(where, text, alternative="") -> float:
    """POSIX seconds of an ISO 8601 time; without a zone it is taken as UTC."""
    s = text.strip()
    if s[-1:] in ("Z", "z"):
        s = s[:-1] + "+00:00"
    s = _FRACTION.sub(lambda m: "." + (m.group(1) + "000000")[:6], s, count=1)  # Python 3.10 wants 3 or 6 digits
    try:
        stamp = datetime.fromisoformat(s)
    except ValueError:
        raise TrackError(f"{where}: {text.strip()!r} is not an ISO 8601 time (e.g. 2024-05-01T08:00:00Z){alternative}") from None
    if stamp.tzinfo is None:
        stamp = stamp.replace(tzinfo=timezone.utc)
    return stamp.timestamp()


# --- repairs -------------------------------------------------------------------------------


def _note(src, repairs, text):
    repairs.append(text)
    warnings.warn(f"{src}: {text}", UserWarning, stacklevel=4)


def _plural(n, word):
    return f"{n} {word}" if n == 1 else f"{n} {word}es" if word.endswith("x") else f"{n} {word}s"


def _repair(src, t, lat, lon, ele, max_speed_mps, repairs):
    if len(t) < 2:
        raise TrackError(f"{src}: {_plural(len(t), 'fix')}; a track needs at least 2")
    order = np.argsort(t, kind="stable")
    if np.any(np.diff(t) < 0):
        n_out = len(t) - _longest_nondecreasing(t)
        _note(src, repairs, f"{_plural(n_out, 'fix')} out of time order; sorted the track by time")
        t, lat, lon, ele = t[order], lat[order], lon[order], ele[order]
    dup = np.concatenate([[False], np.diff(t) == 0])
    if np.any(dup):
        _note(src, repairs, f"dropped {_plural(int(dup.sum()), 'fix')} repeating an earlier time (kept the first fix at each time)")
        t, lat, lon, ele = t[~dup], lat[~dup], lon[~dup], ele[~dup]
    if len(t) < 2:
        raise TrackError(f"{src}: only 1 fix with a distinct time; a track needs at least 2")
    keep, worst_mps = _drop_jumps(t, lat, lon, max_speed_mps)
    n_drop = int((~keep).sum())
    if n_drop:
        if n_drop > len(t) / 2:
            raise TrackError(
                f"{src}: {n_drop} of {len(t)} fixes jump faster than max_speed_mps={max_speed_mps:g} "
                f"(worst {worst_mps:,.0f} m/s); check that lat/lon are decimal degrees and times are right, "
                "or raise max_speed_mps"
            )
        _note(src, repairs, f"dropped {_plural(n_drop, 'fix')} jumping away from the track (implied speed up to "
              f"{worst_mps:,.0f} m/s > max_speed_mps={max_speed_mps:g})")
        t, lat, lon, ele = t[keep], lat[keep], lon[keep], ele[keep]
    if len(t) < 2:
        raise TrackError(f"{src}: only {_plural(len(t), 'fix')} left after dropping jumps; a track needs at least 2")
    gaps = np.isnan(ele)
    if np.all(gaps):
        ele = None
    elif np.any(gaps):
        _note(src, repairs, f"elevation missing at {int(gaps.sum())} of {len(ele)} fixes; interpolated in time")
        ele = ele.copy()
        ele[gaps] = np.interp(t[gaps], t[~gaps], ele[~gaps])
    return t, lat, lon, ele


def _longest_nondecreasing(t) -> int:
    """Length of the longest non-decreasing subsequence: fixes not in it are 'out of order'."""
    import bisect

    tails = []
    for v in t:
        i = bisect.bisect_right(tails, v)
        if i == len(tails):
            tails.append(v)
        else:
            tails[i] = v
    return len(tails)


def _drop_jumps(t, lat, lon, max_speed_mps):
    """Keep the longest chain of fixes whose every step is plausible; return (keep mask, worst m/s).

    The longest chain (dynamic programming over up to ``_JUMP_WINDOW`` predecessors) rather
    than a point-by-point test, so that a burst of several bad fixes, or a bad first fix,
    is dropped instead of the good fixes around it.
    """
    n = len(t)

    def plausible(i, j):
        return haversine_m(lat[i], lon[i], lat[j], lon[j]) <= max_speed_mps * (t[j] - t[i]) + POSITION_NOISE_M

    idx = np.arange(n)
    if np.all(plausible(idx[:-1], idx[1:])):
        return np.ones(n, dtype=bool), 0.0
    window = min(_JUMP_WINDOW, n - 1)
    ok = np.zeros((n, window), dtype=bool)  # ok[j, k - 1]: the step from fix j - k to fix j is plausible
    for k in range(1, window + 1):
        ok[k:, k - 1] = plausible(idx[:-k], idx[k:])
    best = np.ones(n, dtype=int)
    prev = np.full(n, -1)
    for j in range(1, n):
        lags = np.flatnonzero(ok[j, : min(window, j)]) + 1
        if lags.size:
            c = int(np.argmax(best[j - lags]))  # first maximum = nearest predecessor
            best[j] = best[j - lags[c]] + 1
            prev[j] = j - lags[c]
    keep = np.zeros(n, dtype=bool)
    j = n - 1 - int(np.argmax(best[::-1]))
    while j >= 0:
        keep[j] = True
        j = prev[j]
    kept = np.flatnonzero(keep)
    worst = 0.0
    for i in np.flatnonzero(~keep):
        pos = np.searchsorted(kept, i)
        for k in (kept[pos - 1] if pos > 0 else None, kept[pos] if pos < len(kept) else None):
            if k is not None:
                worst = max(worst, float(haversine_m(lat[k], lon[k], lat[i], lon[i]) / abs(t[i] - t[k])))
    return keep, worst


def _call_elevation(f, lat, lon, path):
    try:
        z = np.asarray(f(lat, lon), dtype=float)
    except TrackError:
        raise
    except Exception as e:  # a user callable can fail in any way; say which input it was
        raise TrackError(f"{path}: the elevation function failed on the track's {len(lat)} points: {e!r}") from e
    if z.shape != lat.shape:
        raise TrackError(
            f"{path}: the elevation function returned shape {z.shape} for {len(lat)} points; it must return one height per point"
        )
    bad = ~np.isfinite(z)
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        raise TrackError(
            f"{path}: the elevation function returned {z[i]!r} at fix {i} ({lat[i]:.6f}, {lon[i]:.6f}); "
            "it must cover the whole track"
        )
    return z


# --- distance and speed --------------------------------------------------------------------


def _local_xy(lat_deg, lon_deg, lat0_deg, lon0_deg):
    """Equirectangular metres about (lat0, lon0): exact enough for distances of a few km."""
    x = np.radians(lon_deg - lon0_deg) * EARTH_RADIUS_M * math.cos(math.radians(lat0_deg))
    y = np.radians(lat_deg - lat0_deg) * EARTH_RADIUS_M
    return x, y


def _local_linear(t, series, half_s):
    """Local linear fits in time over ``|t - t_i| <= half_s``, evaluated at each ``t_i``.

    Returns the smoothed series and each fix's noise gain: the variance of its fitted value
    relative to one fix's (white noise), 1 where the window holds a single fix. Loops over
    index offsets rather than cumulative sums of ``t**2`` so long tracks keep full precision.
    """
    n = len(t)
    if half_s <= 0 or n < 3:
        return [x.copy() for x in series], np.ones(n)
    idx = np.arange(n)
    lo = np.searchsorted(t, t - half_s, "left")
    hi = np.searchsorted(t, t + half_s, "right")
    reach = int(max((idx - lo).max(), (hi - 1 - idx).max()))
    s0, s1, s2 = np.zeros(n), np.zeros(n), np.zeros(n)
    sx = [np.zeros(n) for _ in series]
    stx = [np.zeros(n) for _ in series]
    for k in range(-reach, reach + 1):
        j = np.clip(idx + k, 0, n - 1)
        tau = t[j] - t
        w = ((idx + k >= 0) & (idx + k < n) & (np.abs(tau) <= half_s)).astype(float)
        s0 += w
        s1 += w * tau
        s2 += w * tau * tau
        for x, a, b in zip(series, sx, stx):
            dx = (x[j] - x) * w  # about the fix itself: no loss of digits on degrees
            a += dx
            b += tau * dx
    den = s0 * s2 - s1 * s1
    fit = den > 1e-9 * s0 * s2
    gain = np.ones(n)
    gain[fit] = s2[fit] / den[fit]
    out = []
    for x, a, b in zip(series, sx, stx):
        y = x.copy()
        y[fit] += (s2[fit] * a[fit] - s1[fit] * b[fit]) / den[fit]
        out.append(y)
    return out, gain


def _distance_along(t, lat, lon, half_s):
    """Cumulative haversine distance [m] along the smoothed, standstill-snapped path."""
    lon_u = np.degrees(np.unwrap(np.radians(lon)))  # no 360 deg step across the antimeridian
    (la, lo), gain = _local_linear(t, [lat, lon_u], half_s)
    x, y = _local_xy(la, lo, float(np.mean(la)), float(np.mean(lo)))
    # One-sided windows at the ends (and around gaps) average fewer fixes: widen the radius
    # there by the extra noise, so a stop at the end of the track stays a stop.
    radius = (STANDSTILL_RADIUS_M * np.sqrt(np.maximum(gain / np.median(gain), 1.0))).tolist()
    xs, ys = x.tolist(), y.tolist()
    n, i = len(xs), 0
    clusters = []  # [first, end, sum x, sum y]
    while i < n:
        # Greedy cluster: extend while the next fix stays within the radius of the running mean.
        sx, sy, j = xs[i], ys[i], i + 1
        while j < n and math.hypot(xs[j] - sx / (j - i), ys[j] - sy / (j - i)) <= radius[j]:
            sx, sy, j = sx + xs[j], sy + ys[j], j + 1
        clusters.append([i, j, sx, sy])
        # Jitter that strayed out of a stop and came back forms a cluster next to it: merge.
        while len(clusters) > 1:
            (a0, a1, ax, ay), (b0, b1, bx, by) = clusters[-2], clusters[-1]
            if math.hypot(ax / (a1 - a0) - bx / (b1 - b0), ay / (a1 - a0) - by / (b1 - b0)) > STANDSTILL_RADIUS_M:
                break
            clusters[-2:] = [[a0, b1, ax + bx, ay + by]]
        i = j
    for i, j, _, _ in clusters:
        if j - i > 1:
            la[i:j] = la[i:j].mean()
            lo[i:j] = lo[i:j].mean()
    return np.concatenate([[0.0], np.cumsum(haversine_m(la[:-1], lo[:-1], la[1:], lo[1:]))])


def _window_speed(t_query, t, distance_m, half_s):
    """Mean speed over ``[t - half_s, t + half_s]`` of the piecewise-linear distance.

    This is a centred moving average of the step speeds: never negative, and it integrates to
    the distance. Beyond the ends the distance is reflected (odd), so a track cut while
    driving keeps its speed at the ends instead of ramping to zero.
    """
    half_s = max(half_s, 1e-6)  # smooth_s=0: the mean of the two steps at a fix

    def dist(tq):
        before, after = tq < t[0], tq > t[-1]
        d = np.interp(tq, t, distance_m)
        d[before] = 2 * distance_m[0] - np.interp(2 * t[0] - tq[before], t, distance_m)
        d[after] = 2 * distance_m[-1] - np.interp(2 * t[-1] - tq[after], t, distance_m)
        return d

    tq = np.asarray(t_query, dtype=float)
    return np.maximum((dist(tq + half_s) - dist(tq - half_s)) / (2 * half_s), 0.0)
