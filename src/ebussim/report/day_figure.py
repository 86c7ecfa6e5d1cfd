"""SOC over a full day of service, per block and for the whole fleet (the reference's Figure 6).

Figure 6 of PLATON D4.2 (section 5.7) shows one bus's state of charge from pull-out at 100 %
through 18 duty cycles with opportunity charging at terminal 1 to pull-in and the overnight
depot charge, its minimum (67 %) reached after the last duty cycle. :func:`plot_soc_day` draws
that figure for one block of a traffic-coupled day, :func:`plot_soc_fleet` overlays every block
with the fleet's minimum-SOC envelope, and :func:`write_soc_figures` writes both as PNGs.

Inputs are the day simulation's tables (pandas DataFrames):

``series``
    one row per bus per step while the bus is in the simulation: ``time_s`` [s since midnight
    of the service day, may exceed 86,400], ``bus``, ``soc`` [0..1] and, optionally,
    ``charger_power_w`` [W, >= 0, power accepted from a charger]; charging periods are the
    rows with ``charger_power_w > 0`` (without the column nothing is shaded). Other columns
    (``speed_mps``, ``terminal_power_w``...) are ignored.
``trips``
    ``bus``, ``trip_id``, ``depart_s``, ``arrive_s`` [s] (actual times): revenue trips, marked
    as a light strip at the bottom of a block's figure.
``overnight``
    ``bus``, ``time_s`` [s], ``soc`` [0..1]: the depot charge after the day, in another colour.
``stranded``
    ``bus``, ``time_s`` [s], ``soc`` [0..1]: where a bus ran out of usable energy, a red x.

SI units throughout; hours appear only on the time axis (hh:mm, past 24:00 for a service day
that runs past midnight, as GTFS writes it).

A day is ~65,000 one-second rows per bus, so lines are decimated per bus with
:func:`decimate_minmax` (the minimum and maximum of every bucket of rows are kept, so no SOC
minimum is lost); the minimum annotated is computed on the full series (:func:`soc_minimum`).
Figures are built on :class:`matplotlib.figure.Figure` with the Agg canvas, not through
pyplot, so no global figure registry holds them: they are freed as soon as they are no longer
referenced, and nothing needs closing.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.errors import ParameterError

SERIES_COLUMNS = ("time_s", "bus", "soc")
TRIP_COLUMNS = ("bus", "trip_id", "depart_s", "arrive_s")
POINT_COLUMNS = ("bus", "time_s", "soc")

DAY_COLOUR = "tab:blue"
OVERNIGHT_COLOUR = "tab:orange"
CHARGING_COLOUR = "tab:green"
RESERVE_COLOUR = "tab:red"


@dataclass(frozen=True)
class SocMinimum:
    """The lowest SOC of a block on the road: value [0..1] and when [s], first time reached."""

    bus: str
    soc: float
    time_s: float


@dataclass(frozen=True)
class _Block:
    """One bus's rows of ``series`` as time-sorted arrays."""

    bus: str
    time_s: np.ndarray
    soc: np.ndarray
    charger_power_w: np.ndarray | None


# ---------------------------------------------------------------------------- validation


def _check_frame(df, columns, name: str, what: str) -> None:
    if not isinstance(df, pd.DataFrame):
        raise ParameterError(f"{name} must be a pandas DataFrame with columns {', '.join(columns)}; got {type(df).__name__}")
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise ParameterError(
            f"{name} is missing column{'s' if len(missing) > 1 else ''} {', '.join(repr(c) for c in missing)} "
            f"(it has {', '.join(map(str, df.columns)) or 'no columns'}); {what}"
        )


def _check_values(name: str, column: str, values: np.ndarray, *, fraction: bool = False) -> None:
    bad = ~np.isfinite(values)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ParameterError(f"{name}[{column!r}] has {int(bad.sum())} missing or non-finite values (first at row {i}); drop or fill them")
    if fraction and len(values):
        lo, hi = float(values.min()), float(values.max())
        if lo < 0.0 or hi > 1.0 + 1e-9:
            hint = "; it looks like percent: divide by 100" if hi > 1.5 else ""
            raise ParameterError(f"{name}[{column!r}] must be a fraction in [0, 1]; got {lo:g}..{hi:g}{hint}")


def _fraction(value, name: str) -> float | None:
    if value is None:
        return None
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a number in [0, 1]; got {value!r}") from None
    if not 0.0 <= x <= 1.0:
        hint = "; it looks like percent: divide by 100" if 1.0 < x <= 100.0 else ""
        raise ParameterError(f"{name} must be a fraction in [0, 1]; got {x:g}{hint}")
    return x


def _split(df, name: str, time_col: str) -> dict[str, np.ndarray]:
    """Row indices of each bus in ``df``, sorted by ``time_col`` (stable)."""
    codes, uniques = pd.factorize(df["bus"], sort=False)
    if (codes < 0).any():
        raise ParameterError(f"{name}['bus'] has {int((codes < 0).sum())} missing values; every row needs its bus")
    t = df[time_col].to_numpy(dtype=float)
    order = np.argsort(codes, kind="stable")
    bounds = np.searchsorted(codes[order], np.arange(len(uniques) + 1))
    out = {}
    for k, bus in enumerate(str(u) for u in uniques):
        idx = order[bounds[k] : bounds[k + 1]]
        tk = t[idx]
        if len(tk) > 1 and (np.diff(tk) < 0).any():
            idx = idx[np.argsort(tk, kind="stable")]
        out[bus] = idx
    return out


def _blocks(series) -> dict[str, _Block]:
    """Validate ``series`` and split it into time-sorted per-bus arrays (one pass over the table)."""
    _check_frame(
        series,
        SERIES_COLUMNS,
        "series",
        "the per-step table of the day simulation needs time_s [s since midnight], bus and soc [0..1] "
        "(and charger_power_w [W] to shade charging)",
    )
    if len(series) == 0:
        raise ParameterError("series has no rows; run the day simulation first (one row per bus per step)")
    t = series["time_s"].to_numpy(dtype=float)
    soc = series["soc"].to_numpy(dtype=float)
    _check_values("series", "time_s", t)
    _check_values("series", "soc", soc, fraction=True)
    p = series["charger_power_w"].to_numpy(dtype=float) if "charger_power_w" in series.columns else None
    if p is not None:
        p = np.nan_to_num(p, nan=0.0)
    return {
        bus: _Block(bus, t[idx], soc[idx], None if p is None else p[idx])
        for bus, idx in _split(series, "series", "time_s").items()
    }


def _pick(blocks: dict[str, _Block], bus) -> _Block:
    key = str(bus)
    if key not in blocks:
        known = sorted(blocks)
        shown = ", ".join(known[:8]) + (f", ... ({len(known)} buses)" if len(known) > 8 else "")
        raise ParameterError(f"bus {key!r} is not in series (it has {shown}); pass one of series['bus'].unique()")
    return blocks[key]


def _points(df, name: str) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``overnight`` or ``stranded``: per bus (time_s, soc), time-sorted."""
    if df is None:
        return {}
    _check_frame(df, POINT_COLUMNS, name, f"{name} needs bus, time_s [s since midnight] and soc [0..1] per sample")
    if len(df) == 0:
        return {}
    t = df["time_s"].to_numpy(dtype=float)
    soc = df["soc"].to_numpy(dtype=float)
    _check_values(name, "time_s", t)
    _check_values(name, "soc", soc, fraction=True)
    return {bus: (t[idx], soc[idx]) for bus, idx in _split(df, name, "time_s").items()}


def _trips(df) -> dict[str, np.ndarray]:
    """``trips``: per bus an array (n, 2) of [depart_s, arrive_s]; trips without both times are left out."""
    if df is None:
        return {}
    if isinstance(df, pd.DataFrame) and {"bus", "trip_id"} <= set(df.columns) and not {"depart_s", "arrive_s"} & set(df.columns):
        return {}  # a run stopped before the first departure: its trips table has no times yet, no trip to mark
    _check_frame(df, TRIP_COLUMNS, "trips", "trips needs bus, trip_id, depart_s and arrive_s [s since midnight] (actual times)")
    if len(df) == 0:
        return {}
    dep = pd.to_numeric(df["depart_s"], errors="coerce").to_numpy(dtype=float)
    arr = pd.to_numeric(df["arrive_s"], errors="coerce").to_numpy(dtype=float)
    ok = np.isfinite(dep) & np.isfinite(arr)
    if (arr[ok] < dep[ok]).any():
        i = int(np.flatnonzero(ok & (arr < dep))[0])
        raise ParameterError(
            f"trips row {i} (trip {df['trip_id'].iloc[i]!r}) arrives before it departs "
            f"({arr[i]:g} s < {dep[i]:g} s); arrive_s and depart_s may be swapped"
        )
    out = {}
    for bus, idx in _split(df, "trips", "depart_s").items():
        idx = idx[ok[idx]]
        out[bus] = np.column_stack([dep[idx], arr[idx]])
    return out


# ---------------------------------------------------------------------------- pure helpers


def decimate_minmax(values, *, max_points: int = 4000) -> np.ndarray:
    """Indices of at most ``max_points`` samples of ``values`` that keep its shape and extremes.

    The samples are cut into ``max_points // 2 - 1`` buckets of consecutive rows; from each the
    row of the minimum and the row of the maximum are kept, plus the first and the last row.
    The exact minimum and maximum of ``values`` are therefore always among the rows kept
    (first occurrence), and a line through the kept rows draws the same envelope on screen as
    the full series when there are more buckets than pixels.

    Parameters
    ----------
    values : array [any unit], in time order
    max_points : upper bound of rows returned (>= 4)

    Returns
    -------
    Sorted unique integer indices into ``values``.

    Examples
    --------
    >>> v = np.array([5, 4, 3, 9, 2, 8, 7, 1, 6, 5.])
    >>> idx = decimate_minmax(v, max_points=6)
    >>> idx.tolist(), float(v[idx].min()), float(v[idx].max())
    ([0, 3, 4, 5, 7, 9], 1.0, 9.0)
    """
    v = np.asarray(values, dtype=float)
    n = len(v)
    if max_points < 4:
        raise ParameterError(f"max_points must be at least 4 (first, last, a minimum and a maximum); got {max_points}")
    if n <= max_points:
        return np.arange(n)
    buckets = max_points // 2 - 1
    size = -(-n // buckets)  # ceil: full buckets of `size` rows, the last one shorter
    full = n // size
    head = v[: full * size].reshape(full, size)
    start = np.arange(full) * size
    keep = [np.array([0, n - 1]), start + head.argmin(axis=1), start + head.argmax(axis=1)]
    if full * size < n:
        tail = v[full * size :]
        keep.append(np.array([full * size + tail.argmin(), full * size + tail.argmax()]))
    return np.unique(np.concatenate(keep))


def _gap_s(time_s: np.ndarray) -> float:
    """A break in a line: a step longer than ten typical steps (and at least 60 s)."""
    if len(time_s) < 2:
        return np.inf
    return max(60.0, 10.0 * float(np.median(np.diff(time_s))))


def _line(time_s, soc, *, max_points: int) -> tuple[np.ndarray, np.ndarray]:
    """Decimated line [h, %] with NaN breaks where the bus was out of the simulation."""
    t = np.asarray(time_s, dtype=float)
    y = np.asarray(soc, dtype=float)
    if len(t) == 0:
        return t, y
    gap = np.flatnonzero(np.diff(t) > _gap_s(t))  # a gap between row i and i + 1
    idx = np.unique(np.concatenate([decimate_minmax(y, max_points=max_points), gap, gap + 1]))
    x_h, y_pct = t[idx] / 3600.0, y[idx] * 100.0
    if len(gap):
        at = np.searchsorted(idx, gap, side="right")  # insert a NaN after the kept row `gap`
        x_h = np.insert(x_h, at, np.nan)
        y_pct = np.insert(y_pct, at, np.nan)
    return x_h, y_pct


def charging_intervals_s(time_s, charger_power_w) -> np.ndarray:
    """[start_s, end_s] of every run of consecutive steps with ``charger_power_w > 0``, shape (n, 2).

    A step charges from its time stamp to the next one, so a run ends one step after its last
    charging row (the typical step for the last row of the series).

    >>> charging_intervals_s([0, 1, 2, 3, 4, 5], [0, 5e4, 5e4, 0, 0, 1e5])
    array([[1., 3.],
           [5., 6.]])
    """
    t = np.asarray(time_s, dtype=float)
    on = np.asarray(charger_power_w, dtype=float) > 0
    if not on.any():
        return np.empty((0, 2))
    edges = np.diff(on.astype(np.int8), prepend=0, append=0)
    first = np.flatnonzero(edges == 1)
    last = np.flatnonzero(edges == -1) - 1
    step = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    nxt = np.append(t[1:], t[-1] + step)[last]
    # a bus that leaves the simulation while charging charges for one step, not over the gap
    end = np.where(nxt - t[last] > _gap_s(t), t[last] + step, nxt)
    return np.column_stack([t[first], end])


def _minimum(block: _Block) -> SocMinimum:
    i = int(np.argmin(block.soc))
    return SocMinimum(block.bus, float(block.soc[i]), float(block.time_s[i]))


def soc_minimum(series, bus) -> SocMinimum:
    """The lowest SOC [0..1] of ``bus`` in ``series`` and the time [s] it is first reached.

    This is the value :func:`plot_soc_day` annotates (computed on every row, not on the
    decimated line).
    """
    return _minimum(_pick(_blocks(series), bus))


def hhmm(hours: float) -> str:
    """Time of day [h] as hh:mm, past 24:00 for a service day that runs past midnight.

    >>> hhmm(7.5), hhmm(25.25), hhmm(23.9999)
    ('07:30', '25:15', '24:00')
    """
    minutes = int(round(abs(hours) * 60.0))
    return f"{'-' if hours < 0 else ''}{minutes // 60:02d}:{minutes % 60:02d}"


def safe_filename(bus: str) -> str:
    """A bus name as a file name part: letters, digits, ``.``, ``_`` and ``-``; anything else becomes ``_``.

    >>> safe_filename("b1/2 (night)")
    'b1_2_night'
    """
    name = re.sub(r"[^A-Za-z0-9._-]+", "_", str(bus)).strip("._")
    return name or "bus"


# ---------------------------------------------------------------------------- drawing


def _figure(figsize, margins=None):
    """A Figure on the Agg canvas; fixed ``margins`` (subplots_adjust) instead of constrained layout.

    Fixed margins save a third of the time of a day figure (constrained layout measures every
    text on each save), which matters when a fleet's figures are written in one go.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, constrained_layout=margins is None)
    if margins is not None:
        fig.subplots_adjust(**margins)
    FigureCanvasAgg(fig)
    return fig


def _time_axis(ax, lo_h: float, hi_h: float) -> None:
    from matplotlib.ticker import FuncFormatter, MultipleLocator

    span = max(hi_h - lo_h, 0.5)
    pad = 0.02 * span
    ax.set_xlim(lo_h - pad, hi_h + pad)
    step = next(s for s in (0.25, 0.5, 1, 2, 3, 4, 6) if span / s <= 14)
    ax.xaxis.set_major_locator(MultipleLocator(step))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda h, _pos: hhmm(h)))
    ax.set_xlabel("time of day [hh:mm]")
    ax.set_ylabel("SOC [%]")
    ax.grid(alpha=0.3)


def _spans(ax, intervals_s: np.ndarray, y0: float, y1: float, **style):
    """Vertical bands over [start, end] (seconds) between axes fractions y0..y1, one collection."""
    from matplotlib.collections import PolyCollection

    if len(intervals_s) == 0:
        return None
    a, b = intervals_s[:, 0] / 3600.0, intervals_s[:, 1] / 3600.0
    verts = np.stack([np.column_stack([a, np.full_like(a, y0)]), np.column_stack([b, np.full_like(a, y0)]),
                      np.column_stack([b, np.full_like(a, y1)]), np.column_stack([a, np.full_like(a, y1)])], axis=1)
    coll = PolyCollection(verts, transform=ax.get_xaxis_transform(), **style)
    ax.add_collection(coll, autolim=False)
    return coll


def _annotate_minimum(ax, m: SocMinimum, lo_h: float, hi_h: float, text: str) -> None:
    """Mark and label the minimum; the label below the point when there is room, else above (call after the y limits)."""
    x = m.time_s / 3600.0
    right_side = x < lo_h + 0.7 * (hi_h - lo_h)
    y_lo, y_hi = ax.get_ylim()
    below = (m.soc * 100 - y_lo) > 0.15 * (y_hi - y_lo)
    ax.plot([x], [m.soc * 100], "v", color="black", ms=6, zorder=5)
    ax.annotate(
        text,
        xy=(x, m.soc * 100),
        xytext=(12 if right_side else -12, -22 if below else 22),
        textcoords="offset points",
        ha="left" if right_side else "right",
        va="top" if below else "bottom",
        fontsize=9,
        arrowprops=dict(arrowstyle="-", color="black", lw=0.7),
        bbox=dict(boxstyle="round,pad=0.25", fc="white", ec="0.6", alpha=0.9),
        gid="soc_minimum",
        zorder=6,
    )


def _ylim(ax, lowest_pct: float, reserve_soc: float | None) -> None:
    lo = min(lowest_pct, 100 * reserve_soc if reserve_soc is not None else np.inf)
    ax.set_ylim(max(-2.0, lo - max(6.0, 0.12 * (100 - lo))), 102.0)


def _draw_day(block: _Block, *, trips=None, overnight=None, reserve_soc=None, stranded=None, title=None, max_points=4000):
    fig = _figure((11, 4.8), margins=dict(left=0.065, right=0.985, bottom=0.105, top=0.925))
    ax = fig.add_subplot()
    m = _minimum(block)
    t = block.time_s
    lo_h, hi_h = t[0] / 3600.0, t[-1] / 3600.0
    lowest = m.soc * 100

    x_h, y_pct = _line(t, block.soc, max_points=max_points)
    ax.plot(x_h, y_pct, color=DAY_COLOUR, lw=1.3, label="SOC in service", zorder=3)

    charging = charging_intervals_s(t, block.charger_power_w) if block.charger_power_w is not None else np.empty((0, 2))
    charge_min = float((charging[:, 1] - charging[:, 0]).sum() / 60.0) if len(charging) else 0.0
    _spans(ax, charging, 0.0, 1.0, facecolor=CHARGING_COLOUR, alpha=0.25, edgecolor="none",
           label=f"charging ({len(charging)}x, {charge_min:.0f} min)", zorder=1)
    if trips is not None and len(trips):
        _spans(ax, trips, 0.0, 0.035, facecolor="0.45", alpha=0.55, edgecolor="white", linewidth=0.3,
               label=f"revenue trips ({len(trips)})", zorder=2)
    if overnight is not None:
        ot, osoc = overnight
        ox, oy = _line(ot, osoc, max_points=max_points)
        ax.plot(ox, oy, color=OVERNIGHT_COLOUR, lw=1.6, label="overnight depot charge", zorder=3)
        lo_h, hi_h = min(lo_h, ot[0] / 3600.0), max(hi_h, ot[-1] / 3600.0)
        lowest = min(lowest, float(osoc.min()) * 100)
    if reserve_soc is not None:
        ax.axhline(100 * reserve_soc, color=RESERVE_COLOUR, lw=1.0, ls="--", label=f"reserve {100 * reserve_soc:.0f} %")
    if stranded is not None:
        st, ssoc = stranded
        ax.plot(st / 3600.0, ssoc * 100, "x", color="red", ms=10, mew=2.2, label="stranded", zorder=7)
        lowest = min(lowest, float(ssoc.min()) * 100)
        lo_h, hi_h = min(lo_h, st.min() / 3600.0), max(hi_h, st.max() / 3600.0)

    _time_axis(ax, lo_h, hi_h)
    _ylim(ax, lowest, reserve_soc)
    _annotate_minimum(ax, m, lo_h, hi_h, f"min {m.soc * 100:.1f} % at {hhmm(m.time_s / 3600.0)}")
    ax.legend(loc="lower left", bbox_to_anchor=(0.0, 0.05), fontsize=8, ncol=2, framealpha=0.9)
    ax.set_title(
        title
        or f"Block {block.bus}: SOC {100 * block.soc[0]:.1f} % at {hhmm(t[0] / 3600)} -> {100 * block.soc[-1]:.1f} % "
        f"at {hhmm(t[-1] / 3600)}, minimum {100 * m.soc:.1f} %",
        fontsize=11,
    )
    return fig


def _save(fig, path, dpi: int = 110) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    return path


def plot_soc_day(
    series,
    *,
    bus,
    trips=None,
    overnight=None,
    reserve_soc: float | None = None,
    stranded=None,
    path=None,
    title: str | None = None,
):
    """SOC [%] over the day of one block, as the reference's Figure 6; returns the Figure.

    The bus's SOC in service (blue; decimated with :func:`decimate_minmax`), charging periods
    (``charger_power_w > 0``) shaded green, revenue trips (from ``trips``) as a light strip at
    the bottom, the overnight depot charge (from ``overnight``) in orange, an optional reserve
    line [0..1] and stranded points (red x). The minimum SOC in service is annotated with its
    value and time (:func:`soc_minimum`; the annotation's ``xy`` is (time [h], SOC [%]) and its
    gid ``"soc_minimum"``). Saved as PNG when ``path`` is given.

    Raises :class:`ebussim.errors.ParameterError` for a missing column, an unknown bus or a
    SOC outside [0, 1].
    """
    blocks = _blocks(series)
    block = _pick(blocks, bus)
    reserve_soc = _fraction(reserve_soc, "reserve_soc")
    fig = _draw_day(
        block,
        trips=_trips(trips).get(block.bus),
        overnight=_points(overnight, "overnight").get(block.bus),
        reserve_soc=reserve_soc,
        stranded=_points(stranded, "stranded").get(block.bus),
        title=title,
    )
    if path is not None:
        _save(fig, path)
    return fig


def _envelope(blocks: dict[str, _Block], bin_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Fleet minimum SOC [0..1] per time bin [s, bin start] over the buses on the road; NaN where none is."""
    t0 = min(float(b.time_s[0]) for b in blocks.values())
    t1 = max(float(b.time_s[-1]) for b in blocks.values())
    n_bins = int((t1 - t0) // bin_s) + 1
    env = np.full(n_bins, np.inf)
    for b in blocks.values():
        k = ((b.time_s - t0) // bin_s).astype(np.int64)  # sorted per bus: reduce by runs of equal bins
        starts = np.flatnonzero(np.diff(k, prepend=-1))
        np.minimum.at(env, k[starts], np.minimum.reduceat(b.soc, starts))
    env[np.isinf(env)] = np.nan
    return t0 + bin_s * np.arange(n_bins), env


def _draw_fleet(blocks, overnight, *, reserve_soc=None, max_lines=100, envelope_bin_s=60.0, title=None, max_points=2000):
    from matplotlib.collections import LineCollection

    fig = _figure((11, 5.2))
    ax = fig.add_subplot()
    minima = sorted((_minimum(b) for b in blocks.values()), key=lambda m: (m.soc, m.time_s))
    shown = [m.bus for m in minima[: max(0, int(max_lines))]]

    def segments(t, soc):
        x, y = _line(t, soc, max_points=max_points)
        pieces = np.split(np.column_stack([x, y]), np.flatnonzero(np.isnan(x)))
        return [p[~np.isnan(p[:, 0])] for p in pieces]

    day = [s for bus in shown for s in segments(blocks[bus].time_s, blocks[bus].soc)]
    label = f"SOC of {len(shown)} blocks" + (f" (of {len(blocks)}, lowest minima)" if len(shown) < len(blocks) else "")
    ax.add_collection(LineCollection(day, colors=DAY_COLOUR, linewidths=0.6, alpha=0.45, label=label, zorder=2))
    lo_h = min(b.time_s[0] for b in blocks.values()) / 3600.0
    hi_h = max(b.time_s[-1] for b in blocks.values()) / 3600.0
    lowest = minima[0].soc * 100
    night = [(bus, overnight[bus]) for bus in shown if bus in overnight]
    if night:
        segs = [s for _bus, (t, soc) in night for s in segments(t, soc)]
        ax.add_collection(LineCollection(segs, colors=OVERNIGHT_COLOUR, linewidths=0.6, alpha=0.55,
                                         label="overnight depot charge", zorder=2))
        lo_h = min(lo_h, min(t[0] for _, (t, _s) in night) / 3600.0)
        hi_h = max(hi_h, max(t[-1] for _, (t, _s) in night) / 3600.0)
        lowest = min(lowest, min(float(s.min()) for _, (_t, s) in night) * 100)

    bins_s, env = _envelope(blocks, envelope_bin_s)
    ax.step(np.append(bins_s, bins_s[-1] + envelope_bin_s) / 3600.0, np.append(env, env[-1]) * 100, where="post",
            color="black", lw=2.0, label=f"fleet minimum ({envelope_bin_s:g} s bins)", zorder=4)
    if reserve_soc is not None:
        ax.axhline(100 * reserve_soc, color=RESERVE_COLOUR, lw=1.0, ls="--", label=f"reserve {100 * reserve_soc:.0f} %")
    _time_axis(ax, lo_h, hi_h)
    _ylim(ax, lowest, reserve_soc)
    m = minima[0]
    _annotate_minimum(ax, m, lo_h, hi_h, f"fleet min {m.soc * 100:.1f} % (block {m.bus}) at {hhmm(m.time_s / 3600.0)}")
    ax.legend(loc="lower left", bbox_to_anchor=(0.0, 0.02), fontsize=8, framealpha=0.9)
    below = sum(1 for x in minima if reserve_soc is not None and x.soc < reserve_soc)
    ax.set_title(
        title
        or f"SOC over the day, {len(blocks)} blocks: lowest minimum {100 * m.soc:.1f} % (block {m.bus}), "
        f"median minimum {100 * float(np.median([x.soc for x in minima])):.1f} %"
        + (f", {below} below the reserve" if reserve_soc is not None else ""),
        fontsize=11,
    )
    return fig


def plot_soc_fleet(
    series,
    *,
    overnight=None,
    reserve_soc: float | None = None,
    path=None,
    max_lines: int = 100,
    envelope_bin_s: float = 60.0,
    title: str | None = None,
):
    """Every block's SOC [%] over the day overlaid (thin), the fleet's minimum SOC envelope bold.

    The envelope is the lowest SOC of the buses on the road (``series``) in each
    ``envelope_bin_s`` [s] bin; the overnight curves are drawn but not part of it. With more
    than ``max_lines`` blocks only the ``max_lines`` with the lowest minimum are drawn (the
    envelope always covers all). The fleet's lowest SOC is annotated (gid ``"soc_minimum"``).
    Saved as PNG when ``path`` is given; returns the Figure.
    """
    blocks = _blocks(series)
    if not envelope_bin_s > 0:
        raise ParameterError(f"envelope_bin_s must be > 0 s; got {envelope_bin_s!r}")
    fig = _draw_fleet(blocks, _points(overnight, "overnight"), reserve_soc=_fraction(reserve_soc, "reserve_soc"),
                      max_lines=max_lines, envelope_bin_s=float(envelope_bin_s), title=title)
    if path is not None:
        _save(fig, path)
    return fig


def write_soc_figures(series, out_dir, *, trips=None, overnight=None, reserve_soc=None, stranded=None) -> list[Path]:
    """Write ``soc_<bus>.png`` for every bus in ``series`` and ``soc_fleet.png`` into ``out_dir``.

    Bus names are made safe for file names with :func:`safe_filename` (a clash gets ``-2``,
    ``-3``... in order of appearance). Inputs are validated and split per bus once. Returns
    the paths, the blocks' in order of first appearance in ``series``, the fleet figure last.
    """
    blocks = _blocks(series)
    reserve_soc = _fraction(reserve_soc, "reserve_soc")
    trip_map = _trips(trips)
    night = _points(overnight, "overnight")
    strand = _points(stranded, "stranded")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths, used = [], set()
    for bus, block in blocks.items():
        stem = safe_filename(bus)
        name, k = stem, 1
        while name.lower() in used or name.lower() == "fleet":
            k += 1
            name = f"{stem}-{k}"
        used.add(name.lower())
        fig = _draw_day(block, trips=trip_map.get(bus), overnight=night.get(bus), reserve_soc=reserve_soc,
                        stranded=strand.get(bus))
        paths.append(_save(fig, out / f"soc_{name}.png"))
        fig.clear()
    fig = _draw_fleet(blocks, night, reserve_soc=reserve_soc)
    paths.append(_save(fig, out / "soc_fleet.png"))
    fig.clear()
    return paths


def write_day_figures(result, out_dir=None, *, reserve_soc=None) -> list[Path]:
    """The SOC figures of a simulated day (a :class:`~ebussim.day.DayResult`): its series read back
    from the run folder, its trips, overnight charge and stranded buses, into ``out_dir`` (default:
    ``figures/`` in the run folder); ``reserve_soc`` draws the reserve line. See :func:`write_soc_figures`."""
    from ebussim.simulation.coupled import read_series  # the run folder's series, written by the simulation

    folder = Path(result.folder)
    stranded = result.stranded if result.stranded is not None and len(result.stranded) else None
    # Only the columns the figures draw (4 of the series' 17: a quarter of the memory of the whole series).
    series = read_series(folder, columns=("time_s", "bus", "soc", "charger_power_w"))
    return write_soc_figures(series, Path(out_dir) if out_dir is not None else folder / "figures",
                             trips=result.trips, overnight=result.overnight_soc, reserve_soc=reserve_soc, stranded=stranded)
