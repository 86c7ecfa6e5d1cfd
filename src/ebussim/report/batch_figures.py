"""Figures of a batch of days (:func:`ebussim.day.batch.run_many`): each varying parameter
against kWh/km and minimum SOC.

One PNG per numeric config field that varies in the batch's table (``batch_<field>.png``): two
panels, the kWh/km needed by the complete revenue trips (``revenue_kwh_per_km``) and the fleet's
minimum SOC, against the field; when
another numeric field varies too, one line per value of it. Rows that are not ``complete`` are
left out. Built on :class:`matplotlib.figure.Figure` with the Agg canvas (no pyplot registry).
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

#: Table columns that are results or bookkeeping (when, where and how often a run ran: the batch's
#: TIME_COLUMNS and PLACE_COLUMNS), never a varying parameter.
_NOT_PARAMETERS = {"name", "status", "reused", "message", "start_utc", "end_utc", "wall_s", "host", "retries"}


def numeric_parameters(table: pd.DataFrame) -> list:
    """The varying config fields of a batch table that are numbers (in the table's order)."""
    from ebussim.day.batch import HEADLINE

    out = []
    for c in table.columns:
        if c in _NOT_PARAMETERS or c in HEADLINE:
            continue
        if pd.api.types.is_numeric_dtype(table[c]) and not pd.api.types.is_bool_dtype(table[c]):
            out.append(c)
    return out


def plot_batch_parameter(table: pd.DataFrame, field: str, *, by: str | None = None):
    """The figure of ``field`` (see the module docs); ``by``: another field drawn as one line per value."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    t = table[table["status"] == "complete"].sort_values(field)
    fig = Figure(figsize=(9.0, 3.6), layout="constrained")
    FigureCanvasAgg(fig)
    ax_e, ax_s = fig.subplots(1, 2)
    groups = [(None, t)] if by is None else list(t.groupby(by, sort=True))
    for value, g in groups:
        label = None if by is None else f"{by} = {value:g}"
        ax_e.plot(g[field], g["revenue_kwh_per_km"], marker="o", label=label)
        ax_s.plot(g[field], 100.0 * g["soc_min"], marker="o", label=label)
    ax_e.set_ylabel("energy needed [kWh/km]")
    ax_s.set_ylabel("minimum SOC [%]")
    for ax in (ax_e, ax_s):
        ax.set_xlabel(field)
        ax.grid(True, alpha=0.3)
    if by is not None:
        ax_s.legend(fontsize="small")
    fig.suptitle(f"{len(t)} runs: {field}" + ("" if by is None else f" (one line per {by})"))
    return fig


def write_batch_figures(table: pd.DataFrame, out_dir) -> list:
    """``out_dir/batch_<field>.png`` for every numeric varying field; returns the paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    fields = numeric_parameters(table)
    paths = []
    for f in fields:
        others = [o for o in fields if o != f]
        fig = plot_batch_parameter(table, f, by=others[0] if others else None)
        p = out / f"batch_{f}.png"
        fig.savefig(p, dpi=100)
        paths.append(p)
    return paths


__all__ = ["numeric_parameters", "plot_batch_parameter", "write_batch_figures"]
