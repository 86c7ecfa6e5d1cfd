"""Background traffic for a scenario: seeded random trips at a set intensity, with a gridlock guard.

SUMO's ``randomTrips.py`` draws origin-destination pairs on the network (fringe edges
favoured, so cars cross the area) and routes them with ``duarouter``; we set its period from
the intensity the user asks for. A grid with too many cars locks up (SUMO-NOTES: ``-p 0.2``
gridlocked a 6x6 grid with 4,036 teleports), so the intensity is checked against the network's
size first (``max_vehicles_per_lane_km_h``: 120 veh/h per lane-km keeps, with trips of a few
minutes, well under 10 cars per lane-km on the road at once, far below the ~25 at which
urban traffic breaks down), and a run's teleports are counted and reported by
:func:`teleports_from_log`.
"""

from __future__ import annotations

import re
from pathlib import Path

from ebussim.errors import ParameterError
from ebussim.progress import Progress

#: Intensity levels of the CLI's --traffic [vehicles per hour per km of lane].
LEVELS = {"none": 0.0, "light": 2.0, "heavy": 8.0}


def traffic_level(traffic):
    """A ``--traffic`` value as a level of :data:`LEVELS` or a number of vehicles per hour
    (numbers given as text too); ParameterError for anything else."""
    if isinstance(traffic, str) and traffic not in LEVELS:
        try:
            return float(traffic)
        except ValueError:
            raise ParameterError(f"traffic = {traffic!r}: give none, light, heavy or a number of vehicles per hour") from None
    return traffic if isinstance(traffic, str) else float(traffic)


def day_traffic(net_file, out_file, traffic, *, first_departure_s: float, last_arrival_s: float, seed: int = 0):
    """Background traffic for a service day, from 10 minutes before the first departure to the
    last arrival: a level of :data:`LEVELS` (vehicles per hour per lane-km of the network) or
    vehicles per hour. Returns :func:`background_traffic`'s summary, or None for no traffic."""
    level = traffic_level(traffic)
    vph = LEVELS[level] * lane_km(net_file) if isinstance(level, str) else level
    if vph == 0:
        return None
    return background_traffic(net_file, out_file, vehicles_per_hour=vph, begin_s=max(float(first_departure_s) - 600.0, 0.0),
                              end_s=float(last_arrival_s), seed=seed)


def lane_km(net_file) -> float:
    """Total lane length of the network's normal (non-internal) edges [km]."""
    import sumolib

    net = sumolib.net.readNet(str(net_file))
    return sum(lane.getLength() for e in net.getEdges() for lane in e.getLanes()) / 1000.0


def background_traffic(
    net_file,
    out_file,
    *,
    vehicles_per_hour: float,
    begin_s: float,
    end_s: float,
    seed: int = 0,
    max_vehicles_per_lane_km_h: float = 120.0,
    vclass: str = "passenger",
    extra_args=(),
) -> dict:
    """Write seeded random car routes (``.rou.xml``) for ``[begin_s, end_s)``.

    Returns a summary (vehicles, period, lane km, intensity per lane km). Raises
    ParameterError when the intensity would exceed ``max_vehicles_per_lane_km_h`` (the
    gridlock guard; raise it knowingly) and SumoError when randomTrips fails.
    """
    from ebussim.sumo import run_tool

    if not (vehicles_per_hour >= 0):
        raise ParameterError(f"vehicles_per_hour = {vehicles_per_hour!r}: give a number >= 0")
    if not (end_s > begin_s):
        raise ParameterError(f"background traffic: end_s {end_s} must be after begin_s {begin_s}")
    out_file = Path(out_file)
    out_file.parent.mkdir(parents=True, exist_ok=True)
    km = lane_km(net_file)
    density = vehicles_per_hour / km if km > 0 else float("inf")
    if density > max_vehicles_per_lane_km_h:
        raise ParameterError(
            f"background traffic of {vehicles_per_hour:g} veh/h on {km:.1f} lane-km is {density:.1f} veh/h per lane-km, above "
            f"the gridlock guard of {max_vehicles_per_lane_km_h:g}; lower the intensity or raise max_vehicles_per_lane_km_h"
        )
    if vehicles_per_hour == 0:
        out_file.write_text('<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"/>\n')
        return {"vehicles": 0, "period_s": None, "lane_km": km, "vehicles_per_lane_km_h": 0.0}
    period = 3600.0 / vehicles_per_hour
    trips = out_file.with_suffix(".trips.xml")
    args = [
        "-n", str(net_file), "-o", str(trips), "-r", str(out_file),
        "-b", f"{begin_s:g}", "-e", f"{end_s:g}", "-p", f"{period:.6g}", "--seed", str(int(seed)),
        "--validate", "--remove-loops", "--fringe-factor", "5", "--min-distance", "300",
        "--vehicle-class", vclass, "--prefix", "car", *extra_args,
    ]
    hours = (end_s - begin_s) / 3600.0
    with Progress("traffic", note=f"randomTrips + duarouter, {vehicles_per_hour:,.0f} veh/h over {hours:.1f} h"):
        run_tool("randomTrips.py", args, timeout_s=None, what=str(net_file))  # it calls duarouter by name
    n = len(re.findall(r"<vehicle ", out_file.read_text()))
    return {"vehicles": n, "period_s": period, "lane_km": km, "vehicles_per_lane_km_h": density}


def teleports_from_log(text: str) -> int:
    """Teleports a SUMO run reported (its 'Teleports: N' statistic or the per-teleport warnings)."""
    m = re.search(r"Teleports:\s*(\d+)", text)
    if m:
        return int(m.group(1))
    return len(re.findall(r"Teleporting vehicle", text))
