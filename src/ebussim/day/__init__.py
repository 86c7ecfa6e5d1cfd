"""A whole service day: the coupled run, opportunity and overnight charging, trip/block/charger tables."""

from ebussim.day.config import DayConfig
from ebussim.day.overnight import overnight_charging
from ebussim.day.run import DayResult, scenario_config, simulate_day, write_run_config
from ebussim.day.tables import block_table, energy_closure, trip_table

__all__ = ["DayConfig", "DayResult", "block_table", "overnight_charging", "scenario_config", "simulate_day", "energy_closure",
           "trip_table", "write_run_config"]
