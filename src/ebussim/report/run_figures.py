"""The figures of a run's HTML report (:mod:`ebussim.report.html`), each a matplotlib Figure on the Agg canvas.

:func:`plot_soc_blocks` every block's SOC over the day as one heat map (56 blocks stay readable,
one image), :func:`plot_energy_routes` kWh/km per route split into traction, auxiliaries and
regeneration, :func:`plot_occupancy` buses plugged in and waiting per charger over the day,
:func:`plot_site_power` each charging site's grid power over the day, :func:`plot_network_map`
the roads, stops, chargers and where buses reached the reserve. :func:`png_base64` turns a
Figure into the text an ``<img src="data:...">`` embeds. The fleet's SOC is
:func:`ebussim.report.day_figure.plot_soc_fleet`.
"""

from __future__ import annotations

import base64
import io

import numpy as np
import pandas as pd

from ebussim.report.day_figure import hhmm

SOC_BIN_S = 300.0  # heat map columns: the lowest SOC of each 5 min


def figure(figsize):
    """A Figure on the Agg canvas with constrained layout (not through pyplot: freed when unreferenced)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, constrained_layout=True)
    FigureCanvasAgg(fig)
    return fig


def png_base64(fig, dpi: int = 96) -> str:
    """The Figure as a base64 PNG (for ``data:image/png;base64,...``); at 96 dpi an 11 in wide figure is 1,056 px."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    fig.clear()
    return base64.b64encode(buf.getvalue()).decode("ascii")


def time_axis(ax, lo_s: float, hi_s: float) -> None:
    """x axis in hours of the service day, labelled hh:mm (past 24:00 after midnight)."""
    from matplotlib.ticker import FuncFormatter, MultipleLocator

    span_h = max((hi_s - lo_s) / 3600.0, 0.5)
    step = next(s for s in (0.25, 0.5, 1, 2, 3, 4, 6) if span_h / s <= 14)
    ax.set_xlim(lo_s / 3600.0 - 0.02 * span_h, hi_s / 3600.0 + 0.02 * span_h)
    ax.xaxis.set_major_locator(MultipleLocator(step))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda h, _pos: hhmm(h)))
    ax.set_xlabel("time of day [hh:mm]")


def soc_grid(series: pd.DataFrame, overnight_soc: pd.DataFrame | None = None, *, bin_s: float = SOC_BIN_S):
    """(buses, bin starts [s], lowest SOC per bus and bin [0..1], NaN where the bus was not simulated).

    ``series``: time_s, bus, soc (the day on the road); ``overnight_soc``: the depot samples
    (time_s, bus, soc), each holding until the next sample of its bus."""
    parts = [series[["time_s", "bus", "soc"]].assign(bus=series["bus"].astype(str))]
    if overnight_soc is not None and len(overnight_soc):
        o = overnight_soc.assign(bus=overnight_soc["bus"].astype(str)).sort_values(["bus", "time_s"])
        filled = []
        for bus, g in o.groupby("bus"):  # samples every 300 s: one value per bin between them
            t = g["time_s"].to_numpy(float)
            grid = np.arange(np.floor(t[0] / bin_s) * bin_s, t[-1] + bin_s, bin_s)
            idx = np.clip(np.searchsorted(t, grid, side="right") - 1, 0, len(t) - 1)
            filled.append(pd.DataFrame({"time_s": np.maximum(grid, t[0]), "bus": bus, "soc": g["soc"].to_numpy(float)[idx]}))
        parts.extend(filled)
    d = pd.concat(parts, ignore_index=True)
    lo = np.floor(d["time_s"].min() / bin_s) * bin_s
    col = ((d["time_s"].to_numpy(float) - lo) // bin_s).astype(int)
    buses = sorted(d["bus"].unique())
    row = pd.Categorical(d["bus"], categories=buses).codes
    grid = np.full((len(buses), col.max() + 1), np.inf)
    np.minimum.at(grid, (row, col), d["soc"].to_numpy(float))
    grid[np.isinf(grid)] = np.nan
    return buses, lo + bin_s * np.arange(grid.shape[1]), grid


def plot_soc_blocks(series, overnight_soc=None, *, reserve_soc: float | None = None, bin_s: float = SOC_BIN_S):
    """Every block's SOC [%] over the day as a heat map: one row per block, one column per ``bin_s``
    (its lowest SOC there), the overnight depot charge included; blank where the bus was not simulated.
    Blocks whose lowest SOC fell below ``reserve_soc`` are labelled in red."""
    from matplotlib.colors import BoundaryNorm

    buses, t0, grid = soc_grid(series, overnight_soc, bin_s=bin_s)
    n = len(buses)
    fig = figure((11, min(2.0 + 0.16 * n, 14.0)))
    ax = fig.add_subplot()
    levels = np.arange(0, 105, 5)
    import matplotlib as mpl

    cmap = mpl.colormaps["RdYlGn"]
    im = ax.imshow(grid * 100, aspect="auto", interpolation="nearest", cmap=cmap, norm=BoundaryNorm(levels, cmap.N),
                   extent=(t0[0] / 3600.0, (t0[-1] + bin_s) / 3600.0, n - 0.5, -0.5))
    every = max(1, int(np.ceil(n / 90)))  # at most ~90 labels: a city's fleet stays legible
    rows = np.arange(0, n, every)
    ax.set_yticks(rows)
    ax.set_yticklabels([buses[i] for i in rows], fontsize=max(4.5, min(8.0, 400.0 / max(len(rows), 1))))
    if reserve_soc is not None:
        low = np.nanmin(grid, axis=1) < reserve_soc
        for lab, i in zip(ax.get_yticklabels(), rows):
            if low[i]:
                lab.set_color("tab:red")
    time_axis(ax, t0[0], t0[-1] + bin_s)
    ax.set_ylabel("block (bus)")
    cb = fig.colorbar(im, ax=ax, pad=0.01, fraction=0.03)
    cb.set_label("lowest SOC in 5 min [%]" if bin_s == 300 else f"lowest SOC in {bin_s:g} s [%]")
    title = f"SOC over the day per block ({n} blocks; overnight depot charge to the right)"
    if reserve_soc is not None:
        title += f"; red labels: below the {100 * reserve_soc:.0f} % reserve"
    ax.set_title(title, fontsize=10)
    return fig


def route_energy(trips: pd.DataFrame) -> pd.DataFrame:
    """Per route, the complete revenue trips' km and kWh/km split: traction, auxiliaries, regeneration
    (what the battery took back, counted negative) and their sum, the needed kWh/km (at the terminals)."""
    cols = ["distance_km", "traction_kwh", "auxiliary_kwh", "regen_kwh", "needed_kwh", "unmet_kwh"]
    t = trips[trips["complete"].astype(bool)] if "complete" in trips else trips
    if not set(cols) <= set(t.columns):  # no trip got under way (a run stopped early): no energy columns
        t = pd.DataFrame({"route_id": pd.Series(dtype=str), **{c: pd.Series(dtype=float) for c in cols}})
    g = t.groupby(t["route_id"].astype(str))
    out = g[cols].sum()
    km = out["distance_km"].where(out["distance_km"] > 0)
    table = pd.DataFrame({
        "trips": g.size(), "distance_km": out["distance_km"],
        "traction_kwh_per_km": out["traction_kwh"] / km, "auxiliary_kwh_per_km": out["auxiliary_kwh"] / km,
        "regen_kwh_per_km": -out["regen_kwh"] / km, "needed_kwh_per_km": out["needed_kwh"] / km,
        "unmet_kwh": out["unmet_kwh"],
    })
    return table.rename_axis("route_id").reset_index()


def plot_energy_routes(table: pd.DataFrame):
    """kWh/km per route (:func:`route_energy`): traction and auxiliaries stacked up, regeneration down,
    the net (needed) kWh/km a black mark."""
    n = len(table)
    fig = figure((11, 4.2 if n <= 12 else 5.2))
    ax = fig.add_subplot()
    x = np.arange(n)
    w = 0.8 if n > 3 else 0.35
    ax.bar(x, table["traction_kwh_per_km"], w, color="tab:blue", label="traction")
    ax.bar(x, table["auxiliary_kwh_per_km"], w, bottom=table["traction_kwh_per_km"], color="tab:orange", label="auxiliaries")
    ax.bar(x, table["regen_kwh_per_km"], w, color="tab:green", label="regeneration (returned)")
    ax.plot(x, table["needed_kwh_per_km"], "k_", ms=14, mew=2.5, label="net: needed at the battery")
    ax.axhline(0, color="black", lw=0.8)
    ax.set_xticks(x)
    ax.set_xticklabels(table["route_id"], rotation=90 if n > 12 else 0, fontsize=7 if n > 12 else 9)
    ax.set_xlabel("route")
    ax.set_ylabel("energy per km [kWh/km]")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, ncols=4, loc="lower right")
    ax.set_title("Energy per km by route (complete revenue trips, at the battery terminals)", fontsize=10)
    return fig


def _steps(ax, t_s, y, **style):
    """A step function (each value holds until the next time) in hours."""
    t = np.asarray(t_s, float) / 3600.0
    ax.step(np.append(t, t[-1]), np.append(y, y[-1] if len(y) else 0), where="post", **style)


def _site_panels(frame: pd.DataFrame, sites: pd.DataFrame, panel_h: float):
    """A figure with one panel per site (sharing the time axis) and the time span of ``frame``'s
    ``time_s`` (the whole day where it is empty)."""
    n = len(sites)
    fig = figure((11, 1.2 + panel_h * n))
    axes = fig.subplots(n, 1, squeeze=False, sharex=True)[:, 0]
    lo = frame["time_s"].min() if len(frame) else 0.0
    hi = frame["time_s"].max() if len(frame) else 86400.0
    return fig, axes, lo, hi


def plot_occupancy(occupancy: pd.DataFrame, sites: pd.DataFrame):
    """Per charger (one panel each), the buses plugged in and the buses waiting for a point over the day."""
    fig, axes, lo, hi = _site_panels(occupancy, sites, 1.9)
    for ax, row in zip(axes, sites.itertuples(index=False)):
        o = occupancy[occupancy["charger"] == row.site]
        if len(o):
            t_h = o["time_s"].to_numpy(float) / 3600.0
            ax.fill_between(t_h, o["plugged"].to_numpy(), step="post", color="tab:blue", alpha=0.45, lw=0,
                            label="plugged in")
            _steps(ax, o["time_s"], o["waiting"].to_numpy(), color="tab:red", lw=1.0, label="waiting for a point")
        ax.axhline(row.points, color="grey", ls="--", lw=0.8, label=f"points ({row.points})")
        ax.set_ylabel("buses")
        ax.set_ylim(bottom=0, top=max(row.points, float(o[["plugged", "waiting"]].to_numpy().max()) if len(o) else 1) * 1.15 + 0.2)
        ax.set_title(f"{row.site} ({row.kind}, {row.power_kw:g} kW x {row.points}): {row.sessions} sessions, "
                     f"{row.buses_waited} waits, {row.wait_h:.2f} h waiting", fontsize=9, loc="left")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    time_axis(axes[-1], lo, hi)
    return fig


def plot_site_power(power: pd.DataFrame, sites: pd.DataFrame):
    """Per charging site (one panel each, the depot included), the grid power [kW] over the day, its peak marked."""
    fig, axes, lo, hi = _site_panels(power, sites, 2.0)
    for ax, row in zip(axes, sites.itertuples(index=False)):
        p = power[power["site"] == row.site]
        if len(p):
            if row.kind == "stop":  # per simulation step: zero between the steps with power
                t = p["time_s"].to_numpy(float)
                gaps = np.flatnonzero(np.diff(t) > 1.5 * np.median(np.diff(t))) if len(t) > 1 else np.empty(0, int)
                tt = np.insert(t, gaps + 1, t[gaps] + 1.0)
                yy = np.insert(p["grid_kw"].to_numpy(float), gaps + 1, 0.0)
                ax.fill_between(tt / 3600.0, yy, step="post", color="tab:purple", alpha=0.7, lw=0)
            else:
                _steps(ax, p["time_s"], p["grid_kw"].to_numpy(), color="tab:purple", lw=1.0)
            ax.plot(row.peak_at_s / 3600.0, row.peak_grid_kw, "v", color="black", ms=6)
        ax.set_ylabel("grid kW")
        ax.set_ylim(bottom=0)
        ax.set_title(f"{row.site} ({row.kind}): peak {row.peak_grid_kw:,.0f} kW at {hhmm(row.peak_at_s / 3600.0) if row.peak_at_s == row.peak_at_s else '-'}, "
                     f"{row.energy_grid_kwh:,.0f} kWh from the grid", fontsize=9, loc="left")
        ax.grid(alpha=0.3)
    time_axis(axes[-1], lo, hi)
    return fig


def road_lines(net) -> list:
    """Every non-internal edge of a sumolib net as an (n, 2) array of x, y [m] (its shape)."""
    return [np.asarray(e.getShape(), float)[:, :2] for e in net.getEdges() if e.getFunction() != "internal"]


def bus_stop_xy(net, bus_stops: pd.DataFrame) -> pd.DataFrame:
    """bus_stop, x_m, y_m: the middle of every busStop on its lane (net coordinates)."""
    from sumolib.geomhelper import positionAtShapeOffset

    rows = []
    for b in bus_stops.itertuples(index=False):
        try:
            lane = net.getLane(b.lane_id)
        except KeyError:
            continue
        x, y = positionAtShapeOffset(lane.getShape(), 0.5 * (b.start_pos_m + b.end_pos_m))[:2]
        rows.append((b.bus_stop, float(x), float(y)))
    return pd.DataFrame(rows, columns=["bus_stop", "x_m", "y_m"])


def depot_xy(net, routes) -> tuple[float, float] | None:
    """Where the buses set off: the start of the commonest first edge of their routes (vehicle -> edges)."""
    firsts = pd.Series([r[0] for r in routes.values() if r])
    if firsts.empty:
        return None
    try:
        x, y = net.getEdge(firsts.mode().iloc[0]).getShape()[0][:2]
    except KeyError:
        return None
    return float(x), float(y)


def plot_network_map(roads, stops_xy: pd.DataFrame, charger_stops: dict, stranded: pd.DataFrame | None = None, *,
                     reserve_soc: float | None = None, depot=None):
    """The network's roads (grey), its busStops (dots), the stop chargers (squares, named), the depot
    (``depot``: x, y [m], a triangle) and where buses reached the reserve (red crosses, ``stranded``:
    x_m, y_m), in net coordinates [km]."""
    from matplotlib.collections import LineCollection

    fig = figure((9, 7))
    ax = fig.add_subplot()
    ax.add_collection(LineCollection([r / 1000.0 for r in roads], colors="0.6", linewidths=0.7, label="roads"))
    if len(stops_xy):
        ax.plot(stops_xy["x_m"] / 1000.0, stops_xy["y_m"] / 1000.0, ".", color="tab:blue", ms=3,
                label=f"bus stops ({len(stops_xy)})")
    first = True
    for cid, bss in charger_stops.items():
        c = stops_xy[stops_xy["bus_stop"].isin(bss)]
        if not len(c):
            continue
        ax.plot(c["x_m"] / 1000.0, c["y_m"] / 1000.0, "s", color="tab:green", ms=9, mec="black",
                label="stop charger" if first else None)
        ax.annotate(cid, (c["x_m"].mean() / 1000.0, c["y_m"].mean() / 1000.0), xytext=(6, 6), textcoords="offset points",
                    fontsize=8, color="darkgreen")
        first = False
    if depot is not None:
        ax.plot(depot[0] / 1000.0, depot[1] / 1000.0, "^", color="black", ms=10, label="depot (where buses set off)")
    if stranded is not None and len(stranded) and {"x_m", "y_m"} <= set(stranded.columns):
        s = stranded.dropna(subset=["x_m", "y_m"])
        what = f"reserve ({100 * reserve_soc:.0f} %) reached" if reserve_soc is not None else "reserve reached"
        ax.plot(s["x_m"] / 1000.0, s["y_m"] / 1000.0, "x", color="tab:red", ms=8, mew=2, label=f"{what}: {len(s)} buses")
    else:
        ax.plot([], [], "x", color="tab:red", ms=8, mew=2, label="no bus reached the reserve")
    ax.autoscale()
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [km] (network coordinates)")
    ax.set_ylabel("y [km]")
    ax.grid(alpha=0.2)
    ax.legend(fontsize=8, loc="best")
    ax.set_title("The network: roads, stops, chargers and where buses reached the reserve", fontsize=10)
    return fig
