"""Overnight depot charging: after the last pull-in, each bus charges back to full.

Buses plug in in the order they pull in; a depot with fewer points than buses makes the later
ones wait for a free point (first come, first served). The charge runs on the battery model of
the energy core (C-rate limit and CC-CV taper) with the bus switched off (no auxiliaries), in
steps of ``dt_s``, until the battery is full, or the current has tapered to the usual CV
cut-off of C/20 (the charge is then complete too), or the bus must leave for the next day's
first departure.
"""

from __future__ import annotations

import heapq

import numpy as np
import pandas as pd

from ebussim.energy.battery import battery_advance
from ebussim.energy.kernel import KernelOptions, _derived

DAY_S = 86400.0


def overnight_charging(buses: pd.DataFrame, params, depot, *, dt_s: float = 30.0, full_tol: float = 1e-3,
                       options: KernelOptions | None = None, sample_every_s: float = 300.0):
    """Charge every bus at the depot after its day.

    buses : per bus ``bus``, ``soc_end``, ``last_arrive_s`` (pull-in), ``first_depart_s``
        (its pull-out; the bus must leave again 24 h later), optionally ``home`` (False: still
        on the road when the run ended, no overnight charge), in the order of ``params``.
    params : :class:`~ebussim.energy.kernel.BusParameters`, one row per bus.
    depot : the depot :class:`~ebussim.simulation.chargers.Charger`.

    Returns (table, samples): per bus plug-in, start (after waiting for a point), end, hours
    charging, SOC before and after, DC and grid energy, whether it was full; and the SOC every
    ``sample_every_s`` while charging (for the SOC-over-the-day figure).
    """
    options = options or KernelOptions()
    order = np.argsort(buses["last_arrive_s"].to_numpy(), kind="stable")
    free_at = [0.0] * depot.points  # when each point frees
    heapq.heapify(free_at)
    rows, samples = [], []
    for i in order:
        b = buses.iloc[i]
        arrive = float(b["last_arrive_s"])
        soc0 = float(b["soc_end"])
        if not np.isfinite(arrive) or not bool(b.get("home", True)):
            rows.append({"bus": b["bus"], "plug_in_s": np.nan, "start_s": np.nan, "end_s": np.nan, "waited_h": 0.0,
                         "charge_h": 0.0, "soc_from": soc0, "soc_to": soc0, "energy_dc_kwh": 0.0, "energy_grid_kwh": 0.0,
                         "full": False, "note": "not back at the depot when the run ended"})
            continue
        point_free = heapq.heappop(free_at)
        start = max(arrive, point_free) + depot.connect_s
        leave = float(b["first_depart_s"]) + DAY_S if np.isfinite(b["first_depart_s"]) else arrive + DAY_S
        c1 = _derived(params.select(np.array([i])), options).battery
        soc = np.array([soc0])
        soc_max = float(params.soc_max[i])
        cutoff_w = float(params.battery_capacity_as[i] * params.ocv_table_v[i].mean()) / 3600.0 / 20.0  # C/20
        cut = False
        t = start
        energy = 0.0
        offer = np.array([depot.power_w])
        zero = np.zeros(1)
        samples.append({"bus": b["bus"], "time_s": t, "soc": soc0})
        next_sample = t + sample_every_s
        while soc[0] < soc_max - full_tol and t < leave:
            step = min(dt_s, leave - t)
            r = battery_advance(soc, zero, zero, offer, step, c1)
            used = float(r.charger_used_w[0])
            if used < min(cutoff_w, 0.999 * depot.power_w):
                cut = True  # the CV phase has tapered to the cut-off: charged
                break
            energy += used * step
            soc = r.soc
            t += step
            if t >= next_sample:
                samples.append({"bus": b["bus"], "time_s": t, "soc": float(soc[0])})
                next_sample += sample_every_s
        samples.append({"bus": b["bus"], "time_s": t, "soc": float(soc[0])})
        full = bool(soc[0] >= soc_max - full_tol or cut)
        heapq.heappush(free_at, t)
        rows.append({"bus": b["bus"], "plug_in_s": arrive, "start_s": start, "end_s": t,
                     "waited_h": (start - depot.connect_s - arrive) / 3600.0, "charge_h": (t - start) / 3600.0,
                     "soc_from": soc0, "soc_to": float(soc[0]), "energy_dc_kwh": energy / 3.6e6,
                     "energy_grid_kwh": energy / 3.6e6 / depot.efficiency, "full": full,
                     "note": "" if full else "must leave"})
    table = pd.DataFrame(rows).set_index("bus").loc[list(buses["bus"])].reset_index()
    return table, pd.DataFrame(samples, columns=["bus", "time_s", "soc"])
