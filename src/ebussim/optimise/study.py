"""One optimiser study: a network, its search space, the Monte-Carlo search, the exact optimum,
and the tables and ``summary.json`` written to a folder.

:func:`optimise_network` is what ``ebussim optimise`` runs between parsing its arguments and
printing: everything it prints is a field of the :class:`OptimiseResult` returned, so the
command line computes nothing. The figures are :mod:`ebussim.report` 's
(:func:`ebussim.report.optimise_figures.write_optimise_figures`), downstream of this layer.
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from ebussim.errors import ParameterError
from ebussim.optimise import cost as C
from ebussim.optimise import exact as _exact
from ebussim.optimise import montecarlo as _montecarlo
from ebussim.optimise.model import Model, SearchSpace, build_model, consumption_from_energy_core
from ebussim.optimise.network import Network, resolve_network

#: The grid ``vary`` lets variants choose from (depth of discharge [-], charging time per stop [s]).
VARY_DOD = (0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8)
VARY_CHARGE_TIME_S = (120.0, 180.0, 300.0, 450.0, 600.0)

#: The bus whose consumption a network without its own gets (the reference's Table 2 bus).
DEFAULT_VEHICLE = "solaris_urbino12_platon"

#: Rows of the top-variants table that list their stations (the rest: cost, DoD, time only).
TOP_WITH_STATIONS = 10_000

#: The files a feasible study writes into its folder, in the order ``ebussim optimise`` names them
#: (tables by :func:`optimise_network`, figures by the report layer).
RESULT_FILES = ("summary.json", "best_lines.csv", "best_stations.csv", "best_variants.parquet", "sorted_costs.png",
                "network_map.png", "convergence.png", "dod_curves.png", "network.json")


@dataclass(frozen=True)
class OptimiseSettings:
    """What ``ebussim optimise`` takes besides the network, as data (the CLI builds it from its options).

    variants, seed, chunk : Monte-Carlo variants, seed and variants per chunk (same seed, same result).
    workers, scheduler : local processes (None: all CPUs) or a Dask scheduler address.
    exact, exact_time_limit_s : also solve the exact optimum (MILP), each MILP's time limit [s].
    vary : variants choose DoD and charging time from :data:`VARY_DOD` x :data:`VARY_CHARGE_TIME_S`;
        otherwise ``dod`` [-] and ``charge_time_s`` [s] are fixed.
    max_pole_power_kw, max_battery_kwh : limits of a feasible variant.
    vehicle, cycle : consumption from this catalogue bus on this cycle (None: :data:`DEFAULT_VEHICLE`;
        a ``.json`` network keeps its own consumption unless a vehicle is given).
    mass_feedback : battery mass raises the consumption.
    routes : GTFS feeds only: these route ids.
    progress : show the search's progress bar.
    """

    variants: int = 1_000_000
    seed: int = 0
    chunk: int = 100_000
    workers: int | None = None
    scheduler: str | None = None
    exact: bool = False
    exact_time_limit_s: float = 120.0
    vary: bool = False
    dod: float = 0.3
    charge_time_s: float = 300.0
    max_pole_power_kw: float = 600.0
    max_battery_kwh: float = 500.0
    vehicle: str | None = None
    cycle: str = "SORT2"
    mass_feedback: bool = True
    routes: tuple | None = None
    progress: bool = True

    def __post_init__(self):
        # the CLI checks these ranges at parsing; a library caller gets the same refusal here, before any work
        for name, lo in (("variants", 1), ("chunk", 1), ("seed", 0)):
            v = getattr(self, name)
            if not (isinstance(v, (int, np.integer)) and not isinstance(v, bool) and v >= lo):
                raise ParameterError(f"OptimiseSettings.{name} = {v!r}: give a whole number >= {lo}")
        if self.workers is not None and not (isinstance(self.workers, (int, np.integer)) and self.workers >= 1):
            raise ParameterError(f"OptimiseSettings.workers = {self.workers!r}: give a whole number >= 1, or None for all CPUs")
        if not (self.exact_time_limit_s > 0 and math.isfinite(self.exact_time_limit_s)):
            raise ParameterError(f"OptimiseSettings.exact_time_limit_s = {self.exact_time_limit_s!r}: give a time limit > 0 s")
        self.search_space()  # DoD, charging time and limits: SearchSpace refuses bad ones with their names

    def search_space(self) -> SearchSpace:
        if self.vary:
            space = SearchSpace(dod_options=VARY_DOD, charge_time_s_options=VARY_CHARGE_TIME_S)
        else:
            space = SearchSpace(dod_options=(self.dod,), charge_time_s_options=(self.charge_time_s,))
        return dataclasses.replace(space, max_pole_power_kw=self.max_pole_power_kw, max_battery_kwh=self.max_battery_kwh)


@dataclass
class OptimiseResult:
    """A study's results; the fields from ``mc`` on are set as the study gets there.

    ``summary`` is what ``summary.json`` holds. Without a feasible variant (``feasible`` False)
    only ``network``, ``space``, ``model`` and ``mc`` are set and only ``network.json`` is written.
    ``dod_curves``: the reference's Figure 10 data, ``(label, DodCurve)`` for the lines with the
    shortest and the longest stretch between charges of the best variant.
    """

    folder: Path
    settings: OptimiseSettings
    network: Network
    space: SearchSpace
    model: Model
    mc: object = None  # MonteCarloResult
    exact: object = None  # ExactResult, with settings.exact
    summary: dict | None = None
    lines: pd.DataFrame | None = None
    stations: pd.DataFrame | None = None
    top: pd.DataFrame | None = None
    dod_curves: list | None = None

    @property
    def feasible(self) -> bool:
        return self.mc is not None and len(self.mc.cost_eur_per_year) > 0

    @property
    def s_per_1e5_variants(self) -> float:
        """Wall time of the search per 100,000 variants [s]."""
        return self.mc.wall_s / self.mc.n_variants * 1e5

    @property
    def best_built(self) -> np.ndarray:
        return self.mc.built[0]

    @property
    def best_dod(self) -> float:
        return self.space.dod_options[int(self.mc.dod_index[0])]

    @property
    def best_charge_time_s(self) -> float:
        return self.space.charge_time_s_options[int(self.mc.time_index[0])]

    @property
    def exact_eur_per_year(self) -> float | None:
        """The exact solve's answer (the MILP's, or the Monte-Carlo best it proved or could not beat)."""
        if self.exact is None or not self.summary:
            return None
        return self.summary.get("exact_eur_per_year")


def _stations(model: Model, built) -> list:
    return [s for s, b in zip(model.stations, built) if b]


def _search(model: Model, settings: OptimiseSettings):
    try:
        return _montecarlo.monte_carlo(model, settings.variants, seed=settings.seed, chunk=settings.chunk,
                                       workers=settings.workers, scheduler=settings.scheduler, progress=settings.progress)
    except OSError as e:
        if not settings.scheduler or e.filename is not None:
            raise
        # dask's connection errors (refused, timed out) name no file: they are about the address
        raise ParameterError(f"--scheduler {settings.scheduler}: {e}; check that a Dask scheduler runs there "
                             "(`dask scheduler`) and is reachable, or leave --scheduler out to use local processes") from e


def top_variants(model: Model, space: SearchSpace, mc) -> pd.DataFrame:
    """The kept variants by rank: cost, DoD, charging time and (the first :data:`TOP_WITH_STATIONS`) stations."""
    n = len(mc.cost_eur_per_year)
    return pd.DataFrame({
        "rank": np.arange(1, n + 1), "cost_eur_per_year": mc.cost_eur_per_year,
        "dod": np.asarray(space.dod_options)[mc.dod_index], "charge_time_s": np.asarray(space.charge_time_s_options)[mc.time_index],
        "stations": [" ".join(_stations(model, row)) for row in mc.built[:TOP_WITH_STATIONS]]
        + [""] * max(0, n - TOP_WITH_STATIONS),
    })


def dod_curves(network: Network, lines: pd.DataFrame, charge_time_s: float) -> list:
    """Figure 10's data: cost against DoD for the lines with the shortest and the longest stretch
    between charges (one line when they are the same), each ``(label, DodCurve)``."""
    curves = []
    by_gap = lines.sort_values("max_gap_km")
    for _, row in by_gap.iloc[[0, -1]].drop_duplicates("line").iterrows():
        line = next(ln for ln in network.lines if ln.name == row["line"])
        trip_kwh = network.consumption_kwh_per_km(line) * row["max_gap_km"]
        c = C.optimal_dod_curve(trip_kwh, charge_time_s / 3600, line.tour_time_h / row["charges_per_round_trip"],
                                n_buses=int(row["buses"]))
        curves.append((f"line {row['line']}: {row['max_gap_km']:.1f} km between charges", c))
    return curves


def optimise_network(network_spec: str, settings: OptimiseSettings, out, *,
                     on_stage: Callable[[str, OptimiseResult], None] | None = None) -> OptimiseResult:
    """Run one study on ``network_spec`` (see :func:`~ebussim.optimise.network.resolve_network`)
    into the folder ``out`` (created): ``network.json``, then, with a feasible variant,
    ``best_lines.csv``, ``best_stations.csv``, ``best_variants.parquet`` and ``summary.json``.

    ``on_stage(stage, result)`` is called as each stage ends, ``"model"`` (network, space and
    model set), ``"montecarlo"`` and, with ``settings.exact``, ``"exact"``, so a caller can report
    while the next one runs.
    """
    stage = on_stage or (lambda name, result: None)
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    net = resolve_network(network_spec, routes=list(settings.routes) if settings.routes else None)
    if settings.vehicle or not network_spec.endswith(".json"):
        e0, beta = consumption_from_energy_core(settings.vehicle or DEFAULT_VEHICLE, settings.cycle)
        net = dataclasses.replace(net, energy_kwh_per_km=e0, energy_kwh_per_km_per_kwh=beta if settings.mass_feedback else 0.0)
    space = settings.search_space()
    model = build_model(net, space)
    r = OptimiseResult(folder=folder, settings=settings, network=net, space=space, model=model)
    stage("model", r)
    net.to_json(folder / "network.json")

    mc = r.mc = _search(model, settings)
    if not r.feasible:
        stage("montecarlo", r)
        return r
    r.summary = summary = {
        "network": net.name, "variants": mc.n_variants, "seed": settings.seed, "feasible": mc.n_feasible,
        "mc_best_eur_per_year": mc.best_cost_eur_per_year, "mc_best_stations": _stations(model, r.best_built),
        "mc_best_dod": r.best_dod, "mc_best_charge_time_s": r.best_charge_time_s,
        "mc_wall_s": mc.wall_s, "mc_s_per_1e5_variants": r.s_per_1e5_variants,
    }
    # The Monte-Carlo results are written before the exact solve, whatever it then does.
    r.lines, r.stations = model.breakdown(r.best_built, int(mc.dod_index[0]), int(mc.time_index[0]))
    r.lines.to_csv(folder / "best_lines.csv", index=False)
    r.stations.to_csv(folder / "best_stations.csv", index=False)
    r.top = top_variants(model, space, mc)
    r.top.to_parquet(folder / "best_variants.parquet", index=False)
    r.dod_curves = dod_curves(net, r.lines, r.best_charge_time_s)
    _write_summary(folder, summary)
    stage("montecarlo", r)
    if settings.exact:
        summary.update(_exact_summary(r, settings))
        _write_summary(folder, summary)
        stage("exact", r)
    return r


def _write_summary(folder: Path, summary: dict) -> None:
    (folder / "summary.json").write_text(json.dumps(summary, indent=1, default=float))


def _exact_summary(r: OptimiseResult, settings: OptimiseSettings) -> dict:
    """Solve the exact optimum with the Monte-Carlo best as incumbent; the ``exact_*`` fields of
    ``summary.json``. A time limit, a solver disagreement or a failing solver is reported here
    (``exact_status``, ``exact_message``, a warning) with what was found, never raised: the
    Monte-Carlo results are already written."""
    import warnings

    from ebussim.errors import RunStopped

    model, space, mc = r.model, r.space, r.mc
    mc_best = float(mc.best_cost_eur_per_year)
    out = {"exact_time_limit_s": settings.exact_time_limit_s}
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            ex = r.exact = _exact.exact_optimum(model, time_limit_s=settings.exact_time_limit_s,
                                                incumbent_eur_per_year=mc_best)
    except (RunStopped, KeyboardInterrupt, MemoryError):
        raise
    except Exception as e:  # noqa: BLE001 (the solver's own failure must not lose the run)
        message = f"the exact solve failed ({type(e).__name__}: {e}); the Monte-Carlo results stand"
        warnings.warn(f"optimise --exact: {message}", RuntimeWarning, stacklevel=2)
        return {**out, "exact_status": "failed", "exact_message": message, "exact_eur_per_year": None,
                "exact_proven_optimal": False}
    for w in caught:  # shown to the user as they came, and kept in the summary
        warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    if ex.feasible and ex.cost_eur_per_year < mc_best:
        cost, built, d, t, found_by = ex.cost_eur_per_year, ex.built, ex.dod_index, ex.time_index, "MILP"
    else:
        # The MILP found nothing cheaper than the Monte-Carlo best it was given as incumbent
        # (every combination solved above it or bounded by it): that variant is the answer.
        cost, built, d, t = mc_best, r.best_built, int(mc.dod_index[0]), int(mc.time_index[0])
        found_by = "Monte-Carlo (the MILP found nothing cheaper)"
    lower = min(float(ex.lower_bound_eur_per_year), cost)
    gap = max(0.0, (cost - lower) / cost) if cost > 0 else 0.0
    by_status = {str(k): int(n) for k, n in zip(*np.unique(ex.status.astype(str), return_counts=True))}
    status = ("disagreement" if ex.disagreements else "optimal" if ex.optimal else "not proven (time limit)")
    out.update({
        "exact_eur_per_year": cost, "exact_stations": _stations(model, built),
        "exact_dod": space.dod_options[d], "exact_charge_time_s": space.charge_time_s_options[t],
        "exact_wall_s": ex.wall_time_s, "mc_gap_to_exact": (mc_best - cost) / cost if cost else float("nan"),
        "exact_status": status, "exact_proven_optimal": bool(ex.optimal), "exact_found_by": found_by,
        "exact_lower_bound_eur_per_year": lower, "exact_mip_gap": gap, "exact_combinations": by_status,
        "exact_disagreements": list(ex.disagreements),
        "exact_warnings": [str(w.message) for w in caught],
    })
    return out


__all__ = ["OptimiseResult", "OptimiseSettings", "RESULT_FILES", "dod_curves", "optimise_network", "top_variants"]
