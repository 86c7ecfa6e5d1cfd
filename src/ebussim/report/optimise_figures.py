"""Figures of the charging optimiser: the reference's Figures 10, 13 and 14, and MC convergence."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ebussim.report.drive_figure import _pyplot, _save


def plot_sorted_costs(mc, path, exact_eur_per_year=None, top=100_000) -> Path:
    """Sorted total cost of the best ``top`` Monte-Carlo variants (the reference's Figure 14)."""
    plt = _pyplot()
    c = mc.cost_eur_per_year[:top] / 1e6
    fig, ax = plt.subplots(figsize=(8, 4.5), constrained_layout=True)
    ax.plot(np.arange(1, len(c) + 1), c, color="tab:blue", lw=1.2, label=f"best {len(c):,} of {mc.n_variants:,} variants")
    if exact_eur_per_year is not None and math.isfinite(exact_eur_per_year):
        ax.axhline(exact_eur_per_year / 1e6, color="tab:red", lw=1.0, ls="--", label="exact optimum (MILP)")
    ax.set_xscale("log")
    ax.set_xlabel("rank of variant")
    ax.set_ylabel("total cost [M EUR / year]")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    ax.set_title("Sorted total cost of the best Monte-Carlo variants")
    return _save(fig, plt, path)


def plot_network_map(model, built, path, title=None, dod=None, charge_time_s=None) -> Path:
    """The network with its lines and the variant's charging stations (the reference's Figure 13)."""
    plt = _pyplot()
    net = model.network
    fig, ax = plt.subplots(figsize=(7.5, 7), constrained_layout=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, line in enumerate(net.lines):
        xy = np.array([[net.stops[s].x_km, net.stops[s].y_km] for s in line.stops])
        off = (i - len(net.lines) / 2) * 0.02  # small offset so shared stretches show every line
        ax.plot(xy[:, 0] + off, xy[:, 1] + off, "-o", color=colours[i % len(colours)], lw=2, ms=3, label=line.name)
    built = np.asarray(built, bool)
    for s, sid in enumerate(model.stations):
        st = net.stops[sid]
        if built[s]:
            ax.scatter(st.x_km, st.y_km, s=260, marker="*" if model.terminal[s] else "P", color="black", zorder=5)
            ax.annotate(sid, (st.x_km, st.y_km), xytext=(6, 6), textcoords="offset points", fontsize=8)
    ax.scatter([], [], s=120, marker="*", color="black", label="charger at a terminal")
    ax.scatter([], [], s=120, marker="P", color="black", label="charger at a shared / intermediate stop")
    ax.set_aspect("equal")
    ax.set_xlabel("x [km]")
    ax.set_ylabel("y [km]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    extra = ""
    if dod is not None:
        extra += f", DoD {dod:.0%}"
    if charge_time_s is not None:
        extra += f", {charge_time_s:.0f} s charging"
    ax.set_title(title or f"{net.name}: {int(built.sum())} charging stations{extra}")
    return _save(fig, plt, path)


def plot_dod_curves(curves, path) -> Path:
    """Yearly cost against depth of discharge, one curve per scenario (the reference's Figure 10).

    curves : list of (label, :class:`ebussim.optimise.cost.DodCurve`).
    """
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 4.5), constrained_layout=True)
    for label, c in curves:
        line, = ax.plot(c.dod * 100, c.total_eur_per_year / 1e3, lw=1.5, label=label)
        ax.scatter([c.optimal_dod * 100], [c.minimum_eur_per_year / 1e3], color=line.get_color(), zorder=5)
        ax.annotate(f"optimum {c.optimal_dod:.0%}", (c.optimal_dod * 100, c.minimum_eur_per_year / 1e3),
                    xytext=(8, -12), textcoords="offset points", fontsize=8)
    ax.set_xlabel("depth of discharge [%]")
    ax.set_ylabel("battery + electricity [k EUR / year]")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("Optimal depth of discharge")
    return _save(fig, plt, path)


def plot_convergence(curves, path, exact_eur_per_year=None) -> Path:
    """Best cost found against variants evaluated (log), per run, with the exact optimum.

    curves : list of (label, (M, 2) array of (variants, best cost)).
    """
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 4.5), constrained_layout=True)
    for label, c in curves:
        c = np.asarray(c)
        ok = np.isfinite(c[:, 1])
        ax.plot(c[ok, 0], c[ok, 1] / 1e6, lw=1.3, label=label)
    if exact_eur_per_year is not None and math.isfinite(exact_eur_per_year):
        ax.axhline(exact_eur_per_year / 1e6, color="tab:red", ls="--", lw=1.0, label="exact optimum (MILP)")
    ax.set_xscale("log")
    ax.set_xlabel("variants evaluated")
    ax.set_ylabel("best total cost so far [M EUR / year]")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    ax.set_title("Monte-Carlo convergence towards the exact optimum")
    return _save(fig, plt, path)


def write_optimise_figures(result, out_dir=None) -> list[Path]:
    """The four figures of a feasible optimiser study (an :class:`~ebussim.optimise.study.OptimiseResult`)
    into ``out_dir`` (default: the study's folder): ``sorted_costs.png``, ``network_map.png``,
    ``convergence.png`` and ``dod_curves.png``. Returns their paths."""
    out = Path(out_dir if out_dir is not None else result.folder)
    mc, exact_cost = result.mc, result.exact_eur_per_year
    return [
        plot_sorted_costs(mc, out / "sorted_costs.png", exact_cost),
        plot_network_map(result.model, result.best_built, out / "network_map.png", dod=result.best_dod,
                         charge_time_s=result.best_charge_time_s),
        plot_convergence([(f"seed {result.settings.seed}", mc.best_so_far)], out / "convergence.png", exact_cost),
        plot_dod_curves(result.dod_curves, out / "dod_curves.png"),
    ]
