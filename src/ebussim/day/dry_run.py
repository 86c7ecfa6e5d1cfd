"""A scenario's day driven by SUMO alone, without the energy core: are the timetable's stops reached?

``ebussim gtfs build --run`` checks a freshly built scenario this way (every bus stop reached,
teleports counted) before anyone spends a coupled day on it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from ebussim.schedule.scenario import stops_reached
from ebussim.simulation.session import run_day


@dataclass(frozen=True)
class DryRun:
    """A SUMO-only day: ``trips`` per GTFS trip with ``stops`` and ``stops_reached``; steps, teleports, wall time [s]."""

    trips: pd.DataFrame
    steps: int
    teleports: int
    wall_s: float

    @property
    def stops(self) -> int:
        return int(self.trips["stops"].sum())

    @property
    def stops_reached(self) -> int:
        return int(self.trips["stops_reached"].sum())

    @property
    def trips_short(self) -> int:
        """Trips that reached fewer stops than scheduled."""
        return int((self.trips["stops_reached"] < self.trips["stops"]).sum())


def dry_run(sumocfg, *, progress: bool = False) -> DryRun:
    """Run the scenario of ``sumocfg`` in libsumo until every vehicle has arrived; count the stops reached
    (from the ``stops.out.xml`` SUMO writes beside it)."""
    day = run_day(sumocfg, progress=progress)
    return DryRun(trips=stops_reached(Path(sumocfg).parent), steps=day.steps, teleports=day.teleports, wall_s=day.wall_s)
