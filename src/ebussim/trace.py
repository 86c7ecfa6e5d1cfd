"""Speed traces: reading, validating and naming the shipped driving cycles.

A trace is speed sampled at increasing times (steps need not be equal), optionally with
elevation [m] or road grade at the same samples. Readers map foreign column names to ours at
the boundary; the rest of ebussim only sees :class:`Trace`.
"""

from __future__ import annotations

import csv
import re
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ebussim.errors import TraceError
from ebussim.userfile import PACKAGE_DATA, read_text

_TIME_COLUMNS = ("time_s", "time", "t", "t_s", "seconds")
_SPEED_UNITS = {"mps": 1.0, "m_s": 1.0, "ms": 1.0, "kmh": 1 / 3.6, "km_h": 1 / 3.6, "kph": 1 / 3.6, "mph": 0.44704}

#: Shipped cycles: name -> (file, speed column, grade file or None, description).
CYCLES = {
    "SORT1": ("sort_1_2_3.csv", "SORT1_kmh", None, "UITP SORT 1 heavy urban (152 s, 518.6 m)"),
    "SORT2": ("sort_1_2_3.csv", "SORT2_kmh", None, "UITP SORT 2 easy urban (182 s, 938.1 m)"),
    "SORT3": ("sort_1_2_3.csv", "SORT3_kmh", None, "UITP SORT 3 suburban (225 s, 1,456.9 m)"),
    "MANHATTAN": ("manhattan.csv", "speed_m_s", None, "Manhattan bus (1,089 s, 3.32 km, 20 stops)"),
    "NEWYORKBUS": ("newyorkbus.csv", "speed_m_s", None, "New York bus (600 s, 0.99 km)"),
    "OCC": ("occ.csv", "speed_m_s", None, "Orange County bus (1,909 s, 10.53 km)"),
    "CBD": ("cbdbus.csv", "speed_m_s", None, "SAE J1376 central business district (3.23 km)"),
    "CBD14": ("cbd14.csv", "speed_m_s", None, "CBD with 14 cycles at 0.1 s steps"),
    "WVUCITY": ("wvucity.csv", "speed_m_s", None, "West Virginia University city"),
    "UDDSHDV": ("uddshdv.csv", "speed_m_s", None, "EPA UDDS heavy-duty"),
    "VECTO_URBAN_13M": ("vecto_bus_cycles.csv", "Urban, 13m", "vecto_bus_gradient.csv", "VECTO Urban, 13 m bus, with gradient"),
    "VECTO_URBAN_18M": ("vecto_bus_cycles.csv", "Urban, 18m", "vecto_bus_gradient.csv", "VECTO Urban, 18 m bus, with gradient"),
    "VECTO_COACH_13M": ("vecto_bus_cycles.csv", "Coach, 13m", "vecto_bus_gradient.csv", "VECTO Coach, 13 m, with gradient"),
}
_TRACE_HINT = f"give a CSV trace (time_s, speed_mps...) or a shipped cycle: {', '.join(CYCLES)}"


@dataclass(frozen=True)
class Trace:
    """A speed trace. ``grade`` is rise over run [-] per sample; ``elevation_m`` the height per sample.

    With both, ``grade`` sets the road angle of each step and ``elevation_m`` serves only the
    duty-cycle metrics (the closed-loop driver hands its exact per-step slopes on this way).
    """

    time_s: np.ndarray
    speed_mps: np.ndarray
    name: str = "trace"
    elevation_m: np.ndarray | None = None
    grade: np.ndarray | None = None

    def __post_init__(self):
        t = np.asarray(self.time_s, dtype=float)
        v = np.asarray(self.speed_mps, dtype=float)
        src = self.name
        if t.ndim != 1 or v.shape != t.shape:
            raise TraceError(f"{src}: time_s and speed_mps must be 1-D of equal length (got {t.shape} and {v.shape})")
        if len(t) < 2:
            raise TraceError(f"{src}: a trace needs at least 2 samples, got {len(t)}")
        _check_finite(src, "time_s", t)
        _check_finite(src, "speed", v)
        dt = np.diff(t)
        if np.any(dt <= 0):
            i = int(np.flatnonzero(dt <= 0)[0])
            kind = "repeats" if dt[i] == 0 else "goes back"
            raise TraceError(
                f"{src}: time {kind} at sample {i + 1} ({t[i]:g} s -> {t[i + 1]:g} s); "
                "times must strictly increase: sort the file by time and drop duplicated rows"
            )
        if np.any(v < 0):
            i = int(np.flatnonzero(v < 0)[0])
            raise TraceError(f"{src}: negative speed {v[i]:g} m/s at sample {i}; speeds must be >= 0 (reverse driving is not modelled)")
        for label, arr in (("elevation_m", self.elevation_m), ("grade", self.grade)):
            if arr is not None:
                a = np.asarray(arr, dtype=float)
                if a.shape != t.shape:
                    raise TraceError(f"{src}: {label} has {a.size} samples, speed has {t.size}")
                _check_finite(src, label, a)
                object.__setattr__(self, label, a)
        if self.grade is not None and np.any(np.abs(self.grade) > 0.5):
            i = int(np.flatnonzero(np.abs(self.grade) > 0.5)[0])
            raise TraceError(
                f"{src}: grade {self.grade[i]:g} at sample {i} is steeper than 50 %; grade is a fraction (0.02 = 2 %)"
            )
        if v.max() > 45:
            warnings.warn(f"{src}: top speed {v.max():.1f} m/s ({v.max() * 3.6:.0f} km/h) is high for a bus; check the speed unit")
        object.__setattr__(self, "time_s", t)
        object.__setattr__(self, "speed_mps", v)

    @property
    def dt_s(self) -> np.ndarray:
        return np.diff(self.time_s)

    @property
    def duration_s(self) -> float:
        return float(self.time_s[-1] - self.time_s[0])

    @property
    def distance_m(self) -> float:
        return float(np.sum(0.5 * (self.speed_mps[1:] + self.speed_mps[:-1]) * self.dt_s))

    def step_slope_rad(self) -> np.ndarray:
        """Road angle for each step [rad]: from elevation (eq. 1.3-1.4) or from the grade at the step start."""
        n = len(self.time_s) - 1
        if self.grade is not None:
            return np.arctan(self.grade[:-1])
        if self.elevation_m is not None:
            ds = 0.5 * (self.speed_mps[1:] + self.speed_mps[:-1]) * self.dt_s
            dh = np.diff(self.elevation_m)
            with np.errstate(divide="ignore", invalid="ignore"):
                return np.where(ds > 0.01, np.arctan(dh / np.where(ds > 0.01, ds, 1.0)), 0.0)
        return np.zeros(n)

    def resample(self, dt_s: float) -> "Trace":
        """The same trace linearly interpolated to a uniform step (for step-size studies)."""
        check_step_s(dt_s, self.duration_s, self.name)
        t = np.arange(self.time_s[0], self.time_s[-1] + 1e-9, dt_s)
        kw = {}
        if self.elevation_m is not None:
            kw["elevation_m"] = np.interp(t, self.time_s, self.elevation_m)
        if self.grade is not None:
            kw["grade"] = np.interp(t, self.time_s, self.grade)
        return Trace(t, np.interp(t, self.time_s, self.speed_mps), name=f"{self.name}@{dt_s:g}s", **kw)


#: Most samples a resampled trace may have: 10^7 (a day at 0.01 s); more is a typo in the step.
MAX_SAMPLES = 10_000_000


def check_step_s(dt_s, duration_s: float, src: str = "trace") -> float:
    """A step length [s] for resampling: finite, > 0 and giving at most :data:`MAX_SAMPLES` samples."""
    try:
        dt = float(dt_s)
    except (TypeError, ValueError):
        raise TraceError(f"{src}: step dt_s = {dt_s!r}: give a number of seconds > 0") from None
    if not np.isfinite(dt) or dt <= 0:
        raise TraceError(f"{src}: step dt_s = {dt_s!r}: give a number of seconds > 0 (e.g. 1.0)")
    if duration_s / dt > MAX_SAMPLES:
        raise TraceError(
            f"{src}: step dt_s = {dt:g} s makes {duration_s / dt:,.0f} samples of a {duration_s:,.0f} s trace; "
            f"at most {MAX_SAMPLES:,}: give a longer step (e.g. 1.0)"
        )
    return dt


def _check_finite(src, label, arr):
    bad = ~np.isfinite(arr)
    if np.any(bad):
        i = int(np.flatnonzero(bad)[0])
        raise TraceError(f"{src}: {label} is {float(arr[i])!r} at sample {i} ({int(bad.sum())} bad values); fill or drop those rows")


def _speed_factor(col: str):
    low = col.lower().replace(" ", "")
    for suffix, f in _SPEED_UNITS.items():
        if low.endswith("_" + suffix) or low.endswith("[" + suffix + "]") or low == "speed" + suffix:
            return f
    return None


def _read_table(path: Path):
    text = read_text(path, "trace file", TraceError, _TRACE_HINT)
    first, skip, body_at = _header_line(text)
    if first is None:
        raise TraceError(f"{path}: empty file; a trace needs a header (e.g. time_s,speed_mps) and rows")
    sep = ";" if ";" in first else ","  # VECTO headers hold commas ("Urban, 13m") inside ;-separated fields
    if sep == "," and '"' not in text:  # a plain numeric table (every field a number): numpy's C parser, 6x the split below
        header = [h.strip() for h in first.split(sep)]
        try:  # from the file itself (a third of the time of parsing the text again); it skips empty lines as below.
            # Opened here: numpy's own opener imports gzip, bz2 and lzma for names that end so.
            with open(path, encoding="utf-8-sig") as f:
                data = np.loadtxt(f, delimiter=sep, comments=None, ndmin=2, skiprows=skip)
        except (ValueError, UnicodeDecodeError):  # a blank or bad field, a short row: the rows below, whose errors name the line
            data = None
        if data is not None and data.shape[1] == len(header) and _every_line_read(text, body_at, len(data)):
            return header, data
    lines = [ln for ln in text.splitlines() if ln.strip()]
    sep = ";" if ";" in lines[0] else ","  # from the first line as splitlines() cuts it (a file of bare CR line ends)
    if '"' in text:  # quoted fields: the csv module
        rows = list(csv.reader(lines, delimiter=sep))
    else:  # no quotes: splitting at the separator gives the csv module's fields, in a seventh of the time
        rows = [ln.split(sep) for ln in lines]
    header = [h.strip() for h in rows[0]]
    body = rows[1:]
    if set(map(len, body)) - {len(header)}:
        for i, r in enumerate(body, start=2):
            if len(r) != len(header):
                raise TraceError(f"{path} line {i}: {len(r)} fields, the header has {len(header)}")
    return header, body


_BLANK_LINE = re.compile(r"^[^\S\n]*\n", re.M)  # a line of nothing but blanks, its line end included


def _header_line(text: str):
    """The header (the first line with anything on it, or None), the number of lines up to and
    including it and where the text after it starts, read line by line from the top (not the whole text)."""
    n = start = 0
    while start < len(text):
        end = text.find("\n", start)
        end = len(text) if end < 0 else end + 1
        n += 1
        line = text[start:end].rstrip("\r\n")
        if line.strip():
            return line, n, end
        start = end
    return None, n, len(text)


def _every_line_read(text: str, start: int, n_rows: int) -> bool:
    """Is every line of ``text[start:]`` with anything on it one of the ``n_rows`` rows read?

    Counted in C, a third of the time of listing the lines; the blank lines are searched for
    only when the count of all lines is off (``n_rows`` can be no more than the non-blank ones).
    ``start`` is where a line begins.
    """
    last = text[text.rfind("\n") + 1:]  # the text after the last line end ('' when it ends with one)
    lines = text.count("\n", start) + (1 if last.strip() else 0)
    return n_rows == lines or n_rows == lines - len(_BLANK_LINE.findall(text, start))


def _column(path, header, body, name):
    j = header.index(name)
    if isinstance(body, np.ndarray):  # the numeric table of _read_table's fast path
        return body[:, j].copy()
    try:  # every field a number (float() strips blanks itself): one pass, 2x the loop below
        return np.array([float(r[j]) for r in body])
    except ValueError:
        pass  # blanks (NaN) or a bad field: the loop below takes blanks and names the bad line
    out = np.empty(len(body))
    for i, r in enumerate(body):
        s = r[j].strip()
        try:
            out[i] = float(s) if s else np.nan
        except ValueError:
            raise TraceError(f"{path} line {i + 2}, column {name!r}: {s!r} is not a number") from None
    return out


def read_trace(path, column: str | None = None, grade_file=None, name: str | None = None) -> Trace:
    """Read a speed trace from CSV (``,`` or ``;`` separated, header row required).

    Recognised columns: time ``time_s`` (or ``time``, ``t``); speed ``speed_mps``,
    ``speed_m_s``, ``*_kmh`` or ``*_mph``; optional ``elevation_m`` or ``grade`` (fraction),
    ``grade_pct``, ``slope_deg``. Files with several speed columns (SORT 1-3, VECTO) need
    ``column``; columns without a unit suffix are taken as km/h only in VECTO files (``Time``
    column, ``;`` separated) and otherwise refused. ``grade_file`` is a second file whose
    ``column`` holds the grade (fraction) aligned row by row, as VECTO ships it.
    """
    path = Path(path)
    header, body = _read_table(path)
    label = name or (f"{path.name}:{column}" if column else path.name)
    lower = {h.lower(): h for h in header}
    tcol = next((lower[c] for c in _TIME_COLUMNS if c in lower), None)
    if tcol is None:
        raise TraceError(f"{path}: no time column; found {header}, expected one of {', '.join(_TIME_COLUMNS)}")
    vecto = tcol == "Time" and read_text(path, "trace file", TraceError).splitlines()[0].count(";") > 0
    candidates = [h for h in header if h != tcol and (_speed_factor(h) is not None or "speed" in h.lower())]
    if vecto:
        candidates = [h for h in header if h != tcol]
    if column is None:
        mps = [h for h in candidates if _speed_factor(h) == 1.0]
        if len(candidates) == 1:
            column = candidates[0]
        elif len(mps) == 1:
            column = mps[0]  # e.g. ADVISOR files carry both speed_mph and speed_m_s
        elif not candidates:
            raise TraceError(f"{path}: no speed column; found {header}, expected e.g. speed_mps, speed_kmh or speed_mph")
        else:
            raise TraceError(f"{path}: several speed columns {candidates}; choose one with column= (--column)")
    if column not in header:
        raise TraceError(f"{path}: column {column!r} not found; columns: {header}")
    factor = _speed_factor(column)
    if factor is None:
        if not vecto:
            raise TraceError(
                f"{path}: speed column {column!r} has no unit suffix; rename it speed_mps, speed_kmh or speed_mph"
            )
        factor = 1 / 3.6
    # Files holding several cycles of different length (SORT 1-3) leave the shorter columns
    # blank at the end: the cycle ends at its last filled row. Blanks inside stay errors.
    j = header.index(column)
    end = len(body)
    while isinstance(body, list) and end > 0 and not body[end - 1][j].strip():
        end -= 1
    body = body[:end]
    if vecto:
        # VECTO's file pads shorter cycles with zero speed up to the longest one and leaves
        # the Time column blank past row 5,826: keep rows up to the cycle's last moving sample
        # plus one standstill sample, and number the rows at VECTO's fixed 1 Hz.
        moving = [i for i, r in enumerate(body) if r[j].strip() and float(r[j]) != 0.0]
        body = body[: (moving[-1] + 2 if moving else len(body))]
        tj = header.index(tcol)
        blank = [i for i, r in enumerate(body) if not r[tj].strip()]
        if blank:
            first = float(body[0][tj]) if body[0][tj].strip() else 1.0
            warnings.warn(
                f"{path.name}: Time is blank from line {blank[0] + 2}; filled at VECTO's 1 Hz "
                f"({len(blank)} rows)"
            )
            body = [list(r) for r in body]
            for i, r in enumerate(body):
                r[tj] = repr(first + i)
    t = _column(path, header, body, tcol)
    v = _column(path, header, body, column) * factor
    kw = {}
    if "elevation_m" in lower:
        kw["elevation_m"] = _column(path, header, body, lower["elevation_m"])
    if "grade" in lower:
        kw["grade"] = _column(path, header, body, lower["grade"])
    elif "grade_pct" in lower:
        kw["grade"] = _column(path, header, body, lower["grade_pct"]) / 100.0
    elif "slope_deg" in lower:
        kw["grade"] = np.tan(np.radians(_column(path, header, body, lower["slope_deg"])))
    if grade_file is not None:
        gpath = Path(grade_file)
        gheader, gbody = _read_table(gpath)
        if column not in gheader:
            raise TraceError(f"{gpath}: grade column {column!r} not found; columns: {gheader}")
        gbody = gbody[: len(body)] if len(gbody) >= len(body) else gbody
        if len(gbody) != len(body):
            raise TraceError(f"{gpath}: {len(gbody)} rows, the speed file {path.name} has {len(body)}; they must align row by row")
        kw["grade"] = _column(gpath, gheader, gbody, column)
    return Trace(t, v, name=label, **kw)


def cycle_path(filename: str) -> Path:
    """Path of a shipped cycle file."""
    return PACKAGE_DATA / "cycles" / filename


def load_cycle(name: str) -> Trace:
    """A shipped driving cycle by name (see :data:`CYCLES`), e.g. ``load_cycle("SORT2")``."""
    key = name.upper()
    if key not in CYCLES:
        raise TraceError(f"unknown cycle {name!r}; shipped cycles: {', '.join(CYCLES)}")
    fname, col, gfile, _ = CYCLES[key]
    return read_trace(cycle_path(fname), column=col, grade_file=cycle_path(gfile) if gfile else None, name=key)


def resolve_trace(spec: str, column: str | None = None) -> Trace:
    """A CLI trace argument: a shipped cycle name, a file path, or ``path:column``."""
    if spec.upper() in CYCLES and not Path(spec).exists():
        if column is not None:
            raise TraceError(f"column {column!r}: {spec} is a shipped cycle with its own speed column; "
                             "--column chooses among the columns of a trace file")
        return load_cycle(spec)
    if column is None and ":" in spec and not Path(spec).exists():
        spec, column = spec.rsplit(":", 1)
    return read_trace(spec, column=column)
