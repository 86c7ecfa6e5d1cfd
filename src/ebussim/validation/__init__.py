"""External cross-checks of the energy model (SUMO's ``Energy`` model via ``emissionsDrivingCycle``)."""

from ebussim.validation.sumo_energy import (
    SumoCompatible,
    compare,
    crosscheck,
    run_emissions_driving_cycle,
    sumo_binary,
    sumo_compatible,
    sumo_home,
    with_sumo_battery,
)

__all__ = [
    "SumoCompatible", "compare", "crosscheck", "run_emissions_driving_cycle", "sumo_binary",
    "sumo_compatible", "sumo_home", "with_sumo_battery",
]
