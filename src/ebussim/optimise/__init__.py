"""Cost-based optimisation of charging infrastructure for electric buses (reference document ch. 6).

:mod:`ebussim.optimise.cost` prices a charging variant per year: the buses' batteries (size,
C-rate, cycle and calendar life), the electricity they charge, and the charging stations (poles,
transformer, cable, grid access). All functions are vectorised numpy and broadcast, so a
Monte-Carlo search can evaluate 10^6 variants in one call. The optional :func:`blast_cycle_life`
(NREL BLAST-Lite, ``pip install blast-lite``) calibrates the cycle-life law for a chosen cell.

:mod:`~ebussim.optimise.network` holds the bus networks, :mod:`~ebussim.optimise.model` the
variant model (tables over each line's charging patterns), :mod:`~ebussim.optimise.montecarlo`
the seeded Monte-Carlo search (local pool or Dask), :mod:`~ebussim.optimise.exact` the
exact optimum as a MILP, and :mod:`~ebussim.optimise.study` one whole study as ``ebussim
optimise`` runs it (:func:`~ebussim.optimise.study.optimise_network`).
"""

from ebussim.optimise.cost import (
    DEFAULT_ASSUMPTIONS,
    HOURS_PER_YEAR,
    BatteryTco,
    CostAssumptions,
    DodCurve,
    InfrastructureTco,
    battery_life_years,
    battery_size_kwh,
    battery_tco_eur_per_year,
    blast_cycle_life,
    buses_in_circulation,
    c_rate,
    charging_efficiency,
    charging_power_kw,
    cycle_life,
    fit_cycle_life_power_law,
    infrastructure_tco_eur_per_year,
    optimal_dod_curve,
    specific_battery_cost_eur_per_kwh,
    station_use_hours_per_year,
)

__all__ = [
    "DEFAULT_ASSUMPTIONS", "HOURS_PER_YEAR", "BatteryTco", "CostAssumptions", "DodCurve", "InfrastructureTco",
    "battery_life_years", "battery_size_kwh", "battery_tco_eur_per_year", "blast_cycle_life",
    "buses_in_circulation", "c_rate", "charging_efficiency", "charging_power_kw", "cycle_life",
    "fit_cycle_life_power_law", "infrastructure_tco_eur_per_year", "optimal_dod_curve",
    "specific_battery_cost_eur_per_kwh", "station_use_hours_per_year",
]
