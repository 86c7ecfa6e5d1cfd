"""Trip and block tables of a coupled day, and the energy closure per block.

A trip runs from its departure at the first stop to its arrival at the last (SUMO's stop
events; the counters are snapshot at each). Definitions:

* energy (the names are defined once in :mod:`ebussim.simulation.series`; :func:`energy_split`;
  battery power > 0 is discharge, energies at the battery terminals unless named chemical):
  ``chemical_energy_kwh`` / ``terminal_energy_kwh`` what left the cells / passed the terminals;
  ``needed_kwh`` what the drive and the auxiliaries asked of the battery, net of
  the regeneration it accepted (traction + auxiliaries - regen), whatever the battery could
  give; ``delivered_kwh`` what the battery and chargers gave them; ``unmet_kwh`` = needed -
  delivered, what an empty battery (or its C-rate) could not give; ``charged_kwh`` the chargers'
  DC energy accepted while plugged in during the trip, apart: a trip's energy does not go
  negative because it charged (the charger's power that fed the auxiliaries counts as
  delivered, the rest as charging). ``needed_kwh`` < 0 only when a trip regenerates more than
  it uses (``regenerates_net``, warned about);
* ``regen_share``: regenerated electric energy the battery accepted / braking energy at the
  wheels (what the reference calls recuperation);
* kinetic intensity (O'Keefe et al., SAE 2007-01-0302): :func:`ebussim.dutycycle.kinetic_metrics`
  of the per-step terms the series sums (:func:`ebussim.dutycycle.step_terms`, SUMO's distance);
* ``delay_s``: actual arrival at the last stop - the timetable's (trips.csv ``end_s``);
* ``halts``: stops to standstill (speed through 0.1 m/s), timetabled or not;
* ``dwell_extended_s``: seconds a charger's target-SOC policy kept the bus past the timetable.

Everything is summed from the per-step series (:class:`SeriesIndex`), the one record of the run.
The same energy columns are in the block table, over the bus's whole day.

The energy closure (:func:`energy_closure`) compares, per block, the battery's energy out - in
from its SOC path (sum of OCV(SOC) x capacity x dSOC over every step) with the booked
``traction + auxiliaries + losses - regen - charged - unmet`` of the same steps.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pandas as pd

from ebussim.constants import GRAVITY_MPS2
from ebussim.dutycycle import kinetic_metrics
from ebussim.energy.battery import interpolate_ocv_v
from ebussim.simulation.coupled import step_amounts


def energy_split(needed_kwh, refused_kwh) -> dict:
    """Needed, delivered and unmet energy of a stretch of driving (a trip, a bus's day) [kWh].

    ``needed_kwh``: traction + auxiliaries - accepted regen; ``refused_kwh``: the sum of the
    steps' unmet power (what the battery refused to give in those steps). Per step, needed =
    terminal + charger + unmet exactly, so ``needed - refused`` is what the battery and the
    chargers gave. An empty battery still takes in the regeneration of every braking and gives
    it back in the next acceleration, so a stretch that ends just after braking can leave the
    battery with more than it had at the start: then refused > needed and the battery and
    chargers gave less than nothing. That is not the stretch's own shortfall: its unmet energy
    is at most what it needed (``delivered`` is then 0) and the rest, the regeneration the
    battery still holds at its end for what follows, is ``regen_held_kwh``.

    Returns ``delivered_kwh``, ``unmet_kwh`` (``needed = delivered + unmet``) and
    ``regen_held_kwh`` (``refused = unmet + regen_held``), elementwise.
    """
    needed = np.asarray(needed_kwh, dtype=float)
    refused = np.maximum(np.asarray(refused_kwh, dtype=float), 0.0)
    unmet = np.minimum(refused, np.maximum(needed, 0.0))
    out = {"delivered_kwh": needed - unmet, "unmet_kwh": unmet, "regen_held_kwh": refused - unmet}
    return {k: float(v) if v.ndim == 0 else v for k, v in out.items()}


def _window(d: dict, soc_start: float, soc_end: float, soc_min: float) -> dict:
    """:meth:`SeriesIndex.between`'s answer from the window's sums ``d`` of step_amounts (SI) and its SOCs."""
    out = {f"{k}_kwh": d.get(k, 0.0) / 3.6e6 for k in ("traction", "auxiliary", "regen", "braking", "friction", "loss",
                                                      "charged", "unmet", "sumo")}
    out["chemical_energy_kwh"] = d["chemical"] / 3.6e6
    out["terminal_energy_kwh"] = d["terminal"] / 3.6e6
    out["needed_kwh"] = out["traction_kwh"] + out["auxiliary_kwh"] - out["regen_kwh"]
    out.update(energy_split(out["needed_kwh"], out.pop("unmet_kwh")))
    out["distance_km"] = d["distance_m"] / 1000.0
    out["ke_pos"], out["v3_dt"], out["halts"] = d["ke_pos_j_per_kg"], d["v3_dt"], d["halts"]
    out["soc_start"], out["soc_end"], out["soc_min"] = soc_start, soc_end, soc_min
    return out


class SeriesIndex:
    """The per-step series grouped by bus, with running sums, for what happened between two times."""

    def __init__(self, series: pd.DataFrame, dt_s: float):
        bus = series["bus"].astype(str).to_numpy()
        order = np.lexsort((series["time_s"].to_numpy(), bus))
        self.bus = bus[order]
        self.time = series["time_s"].to_numpy()[order]
        self.soc = series["soc"].to_numpy()[order]
        d = {c: series[c].to_numpy(dtype=float)[order] for c in series.columns if c not in ("bus", "time_s")}
        self.cum = {k: np.concatenate(([0.0], np.cumsum(x))) for k, x in step_amounts(d, dt_s, GRAVITY_MPS2).items()}
        names, first = np.unique(self.bus, return_index=True)
        last = np.append(first[1:], len(self.bus))
        self.span = {str(n): (int(a), int(b)) for n, a, b in zip(names, first, last)}

    def position(self, bus: str, t: float) -> int:
        """The bus's rows up to and including time ``t`` end at this position (of the sorted rows)."""
        a, b = self.span[bus]
        return a + int(np.searchsorted(self.time[a:b], t, side="right"))

    def between(self, bus: str, t0: float, t1: float) -> dict:
        """Sums of :func:`~ebussim.simulation.coupled.step_amounts` over the steps in (t0, t1]
        (energies in kWh, distance in km), SOC at t0 and t1 and the lowest SOC in between."""
        i0, i1 = self.position(bus, t0), self.position(bus, t1)
        d = {k: float(c[i1] - c[i0]) for k, c in self.cum.items()}
        a, _ = self.span[bus]
        soc_start = float(self.soc[i0 - 1]) if i0 > a else np.nan
        soc_end = float(self.soc[i1 - 1]) if i1 > a else np.nan
        soc_min = float(self.soc[i0:i1].min()) if i1 > i0 else soc_start
        return _window(d, soc_start, soc_end, soc_min)

    def soc_at(self, bus: str, t: float) -> float:
        """The bus's SOC after the last step at or before ``t`` (NaN before its first step)."""
        if bus not in self.span:
            return np.nan
        a, _ = self.span[bus]
        i = self.position(bus, t)
        return float(self.soc[i - 1]) if i > a else np.nan


#: The columns of ``stop_events.csv``: one row per stop a bus made (SUMO's stop events).
STOP_EVENT_COLUMNS = ["bus", "vehicle", "trip_id", "bus_stop", "arrive_s", "depart_s", "until_s", "extended_s",
                      "soc_arrive", "soc_depart"]


def stop_event_table(events: pd.DataFrame, index: SeriesIndex | None) -> pd.DataFrame:
    """Every stop: bus, vehicle, trip, busStop, arrival and departure (NaN: still standing when the
    run ended), timetabled departure (``until_s``), dwell a charger added, and the SOC at arrival and
    at departure (from the series; NaN without one)."""
    ev = events.copy()
    soc_of = (lambda b, t: index.soc_at(str(b), t) if index is not None and np.isfinite(t) else np.nan)  # noqa: E731
    ev["soc_arrive"] = [soc_of(b, t) for b, t in zip(ev["bus"], ev["arrive_s"])]
    ev["soc_depart"] = [soc_of(b, t) for b, t in zip(ev["bus"], ev["depart_s"])]
    return ev.reindex(columns=STOP_EVENT_COLUMNS)


def trip_table(events: pd.DataFrame, trips: pd.DataFrame, index: SeriesIndex) -> pd.DataFrame:
    """One row per timetabled trip (``trips``: the scenario's trips.csv) with what it took."""
    rows = []
    by_trip = {t: g for t, g in events.groupby("trip_id", sort=False)} if len(events) else {}
    for tr in trips.itertuples(index=False):
        g = by_trip.get(str(tr.trip_id))
        base = {"trip_id": tr.trip_id, "bus": tr.bus, "block": tr.block, "route_id": getattr(tr, "route_id", ""),
                "scheduled_start_s": tr.start_s, "scheduled_end_s": tr.end_s, "stops": int(tr.stops)}
        if g is None or len(g) < 2 or index is None or str(tr.bus) not in index.span:
            rows.append({**base, "stops_reached": 0 if g is None else len(g), "complete": False})
            continue
        g = g.sort_values("arrive_s")
        if not np.isfinite(g["depart_s"].iloc[0]):
            rows.append({**base, "stops_reached": len(g), "complete": False})
            continue
        t0, t1 = float(g["depart_s"].iloc[0]), float(g["arrive_s"].iloc[-1])
        q = index.between(str(tr.bus), t0, t1)
        dist_km = q["distance_km"]
        ki = kinetic_metrics(q["ke_pos"], q["v3_dt"], dist_km * 1000.0)
        rows.append({
            **base, "stops_reached": len(g), "complete": len(g) == int(tr.stops),
            "depart_s": t0, "arrive_s": t1, "trip_time_s": t1 - t0,
            "delay_start_s": t0 - tr.start_s, "delay_s": t1 - tr.end_s,
            "distance_km": dist_km, **_energy_columns(q, dist_km),
            "traction_kwh": q["traction_kwh"], "auxiliary_kwh": q["auxiliary_kwh"], "regen_kwh": q["regen_kwh"],
            "braking_kwh": q["braking_kwh"], "friction_kwh": q["friction_kwh"],
            "regen_share": q["regen_kwh"] / q["braking_kwh"] if q["braking_kwh"] > 0 else np.nan,
            "loss_kwh": q["loss_kwh"], "charged_kwh": q["charged_kwh"],
            "soc_start": q["soc_start"], "soc_end": q["soc_end"], "soc_min": q["soc_min"],
            "soc_drop": q["soc_start"] - q["soc_end"],
            "char_accel_mps2": ki["characteristic_accel_mps2"], "aero_speed_mps": ki["aerodynamic_speed_mps"],
            "kinetic_intensity_per_km": ki["kinetic_intensity_per_km"],
            "halts": q["halts"], "halts_per_km": q["halts"] / dist_km if dist_km > 0 else np.nan,
            "dwell_extended_s": float(g["extended_s"].sum()) if "extended_s" in g else 0.0,
            "sumo_kwh": q["sumo_kwh"],
        })
    table = pd.DataFrame(rows)
    if "regenerates_net" in table:
        net = table[table["regenerates_net"].fillna(False).astype(bool)]
        if len(net):
            warnings.warn(f"{len(net)} trip(s) regenerate more than they use (needed_kwh < 0, e.g. {net['trip_id'].iloc[0]}: "
                          f"{net['needed_kwh'].iloc[0]:.3f} kWh): their energy is negative by the physics, see trips.csv "
                          "regenerates_net")
    return table


def _energy_columns(q: dict, distance_km: float) -> dict:
    """The energy columns of a trip or block row from its ``needed_kwh`` and :func:`energy_split`."""
    per_km = (lambda x: x / distance_km) if distance_km > 0 else (lambda x: np.nan)  # noqa: E731
    return {"needed_kwh": q["needed_kwh"], "delivered_kwh": q["delivered_kwh"], "unmet_kwh": q["unmet_kwh"],
            "needed_kwh_per_km": per_km(q["needed_kwh"]), "delivered_kwh_per_km": per_km(q["delivered_kwh"]),
            "regen_held_kwh": q["regen_held_kwh"], "regenerates_net": bool(q["needed_kwh"] < 0),
            "chemical_energy_kwh": q["chemical_energy_kwh"], "chemical_kwh_per_km": per_km(q["chemical_energy_kwh"]),
            "terminal_energy_kwh": q["terminal_energy_kwh"], "terminal_kwh_per_km": per_km(q["terminal_energy_kwh"])}


def _closure_row(bus, soc_kwh, books, scale) -> dict:
    return {"bus": str(bus), "battery_soc_kwh": soc_kwh, "battery_books_kwh": books,
            "closure_rel_error": abs(soc_kwh - books) / max(scale, 1e-9)}


_CLOSURE_COLUMNS = ["bus", "battery_soc_kwh", "battery_books_kwh", "closure_rel_error"]


def energy_closure(series: pd.DataFrame, soc_start: dict, params, names, dt_s: float) -> pd.DataFrame:
    """Per bus, the battery's energy out - in two ways, from the per-step series.

    ``battery_soc_kwh``: from the SOC path alone, sum over steps of OCV(SOC mid-step) x capacity
    x (-dSOC); ``battery_books_kwh``: from the booked powers, sum of (traction + auxiliaries +
    internal loss - regen accepted - charger - unmet) x dt. They agree when every step's SOC
    change is what its powers say and no step is missing from either.
    """
    index = {b: i for i, b in enumerate(names)}
    rows = []
    for bus, g in series.groupby("bus", observed=True, sort=False):
        i = index[str(bus)]
        g = g.sort_values("time_s")
        soc = np.concatenate(([soc_start[str(bus)]], g["soc"].to_numpy()))
        mid = 0.5 * (soc[1:] + soc[:-1])
        ocv = interpolate_ocv_v(mid, params.ocv_table_v[i])
        soc_kwh = float(np.sum(ocv * (soc[:-1] - soc[1:])) * params.battery_capacity_as[i] / 3.6e6)
        p = {c: g[c].to_numpy(dtype=float) for c in ("traction_power_w", "auxiliary_power_w", "loss_w", "regen_power_w",
                                                       "charger_power_w", "unmet_power_w")}
        books = float(np.sum(p["traction_power_w"] + p["auxiliary_power_w"] + p["loss_w"] - p["regen_power_w"]
                             - p["charger_power_w"] - p["unmet_power_w"]) * dt_s / 3.6e6)
        scale = float(np.sum(p["traction_power_w"] + p["auxiliary_power_w"]) * dt_s / 3.6e6)
        rows.append(_closure_row(bus, soc_kwh, books, scale))
    return pd.DataFrame(rows, columns=_CLOSURE_COLUMNS)


def deadhead_table(events: pd.DataFrame, index: SeriesIndex | None) -> pd.DataFrame:
    """Per bus, what it drove outside its trips: ``deadhead_km`` and ``deadhead_kwh`` (needed:
    traction + auxiliaries - accepted regen).

    The deadheads are the pull-out (to arriving at the first trip's first stop), every stretch from
    leaving one trip's last stop to arriving at the next trip's first stop, and the pull-in; a
    deadhead with no road on the network is among them (its steps lie between the two trips).
    Standing at a terminal stop for the departure is layover, not deadhead. Buses without stop
    events or series rows are absent."""
    rows = []
    if index is None or not len(events):
        return pd.DataFrame(rows, columns=["bus", "deadhead_km", "deadhead_kwh"])
    ev = events[events["trip_id"].astype(str) != ""]
    for bus, g in ev.groupby("bus", sort=False):
        bus = str(bus)
        if bus not in index.span:
            continue
        w = g.groupby("trip_id", sort=False).agg(a=("arrive_s", "min"), d=("depart_s", "max")).sort_values("a")
        a = w["a"].to_numpy(float)
        d = w["d"].to_numpy(float)
        starts = np.concatenate(([-np.inf], d))
        ends = np.concatenate((a, [np.inf]))
        km = kwh = 0.0
        for t0, t1 in zip(starts, ends):
            if np.isnan(t0) or np.isnan(t1) or t1 <= t0:  # NaN: still at the stop when the run ended
                continue
            q = index.between(bus, t0, t1)
            km += q["distance_km"]
            kwh += q["needed_kwh"]
        rows.append({"bus": bus, "deadhead_km": km, "deadhead_kwh": kwh})
    return pd.DataFrame(rows, columns=["bus", "deadhead_km", "deadhead_kwh"])


def block_table(buses: pd.DataFrame, trips: pd.DataFrame, blocks: pd.DataFrame, overnight: pd.DataFrame | None,
                closure: pd.DataFrame | None, stranded: pd.DataFrame, reserve_soc: float,
                deadheads: pd.DataFrame | None = None) -> pd.DataFrame:
    """One row per bus (its whole day, depot to depot, and the night after).

    ``deadheads``: :func:`deadhead_table` (``deadhead_km``, ``deadhead_kwh``; NaN without it).
    ``unroaded_deadheads`` (and the flag ``unroaded_deadhead``), ``unroaded_deadhead_km``,
    ``unroaded_deadhead_kwh``: the deadheads the network has no road for, booked on the battery
    over an estimated distance (:mod:`ebussim.simulation.deadhead`); part of ``deadhead_km``."""
    dh = deadheads.set_index("bus") if deadheads is not None and len(deadheads) else None
    t = trips.groupby("bus").agg(trips=("trip_id", "size"), trips_complete=("complete", "sum"))
    bl = blocks.groupby("bus").agg(pull_out_m=("pull_out_m", "sum"), pull_in_m=("pull_in_m", "sum"))
    rows = []
    for b in buses.itertuples(index=False):
        needed = b.traction_kwh + b.auxiliary_kwh - b.regen_kwh
        energy = {"needed_kwh": needed, **energy_split(needed, b.unmet_kwh),
                  "chemical_energy_kwh": b.chemical_energy_kwh, "terminal_energy_kwh": b.terminal_energy_kwh}
        st = stranded[stranded["bus"] == b.bus]
        row = {
            "bus": b.bus, "trips": int(t["trips"].get(b.bus, 0)), "trips_complete": int(t["trips_complete"].get(b.bus, 0)),
            "pull_out_m": float(bl["pull_out_m"].get(b.bus, np.nan)), "pull_in_m": float(bl["pull_in_m"].get(b.bus, np.nan)),
            "first_depart_s": b.first_depart_s, "last_arrive_s": b.last_arrive_s, "distance_km": b.distance_km,
            **_energy_columns(energy, b.distance_km),
            "traction_kwh": b.traction_kwh, "auxiliary_kwh": b.auxiliary_kwh, "regen_kwh": b.regen_kwh,
            "braking_kwh": b.braking_kwh, "friction_kwh": b.friction_kwh, "regen_share": b.regen_kwh / b.braking_kwh if b.braking_kwh > 0 else np.nan,
            "loss_kwh": b.loss_kwh, "charged_kwh": b.charged_kwh,
            "soc_start": b.soc_start, "soc_min": b.soc_min, "soc_end": b.soc_end,
            "stranded": bool(len(st)), "stranded_at_s": float(st["time_s"].iloc[0]) if len(st) else np.nan,
            "stranded_trip": st["trip_id"].iloc[0] if len(st) else "", "reserve_soc": reserve_soc,
            "halts": b.halts, "teleports": b.teleports,
            "deadhead_km": float(dh["deadhead_km"].get(b.bus, np.nan)) if dh is not None else np.nan,
            "deadhead_kwh": float(dh["deadhead_kwh"].get(b.bus, np.nan)) if dh is not None else np.nan,
            "unroaded_deadheads": int(getattr(b, "unroaded_deadheads", 0)),
            "unroaded_deadhead": bool(getattr(b, "unroaded_deadheads", 0)),
            "unroaded_deadhead_km": float(getattr(b, "unroaded_deadhead_km", 0.0)),
            "unroaded_deadhead_kwh": float(getattr(b, "unroaded_deadhead_kwh", 0.0)),
        }
        if closure is not None and (closure["bus"] == b.bus).any():
            row.update(closure[closure["bus"] == b.bus].iloc[0].drop("bus").to_dict())
        if overnight is not None and len(overnight):
            o = overnight[overnight["bus"] == b.bus]
            if len(o):
                o = o.iloc[0]
                row.update({"overnight_kwh": o["energy_dc_kwh"], "overnight_grid_kwh": o["energy_grid_kwh"],
                            "overnight_h": o["charge_h"], "overnight_wait_h": o["waited_h"], "soc_morning": o["soc_to"],
                            "full_by_morning": bool(o["full"])})
        rows.append(row)
    return pd.DataFrame(rows)


def energy_summary(prefix: str, trips: pd.DataFrame, km: float) -> dict:
    """Needed (the headline ``<prefix>_kwh_per_km``), delivered and unmet energy of some trips, and
    their chemical and terminal energy (the names of :mod:`ebussim.simulation.series`)."""
    keys = ("needed_kwh", "delivered_kwh", "unmet_kwh", "chemical_energy_kwh", "terminal_energy_kwh")
    kwh = {k: float(trips[k].sum()) if len(trips) and k in trips else 0.0 for k in keys}
    per_km = (lambda x: x / km) if km > 0 else (lambda x: math.nan)  # noqa: E731
    return {f"{prefix}_km": km, **{f"{prefix}_{k}": v for k, v in kwh.items()},
            f"{prefix}_kwh_per_km": per_km(kwh["needed_kwh"]),
            f"{prefix}_delivered_kwh_per_km": per_km(kwh["delivered_kwh"]),
            f"{prefix}_chemical_kwh_per_km": per_km(kwh["chemical_energy_kwh"]),
            f"{prefix}_terminal_kwh_per_km": per_km(kwh["terminal_energy_kwh"])}


# --- The same tables from the series read chunk by chunk (bounded memory) -----------------------
#
# The tables ask the series a fixed set of questions, known before the series is read: the sums
# and SOCs of a bus's steps between two times (SeriesIndex.between) and its SOC at a time
# (SeriesIndex.soc_at). SeriesQueries records them by running the table functions once without
# a series; StreamedSeriesIndex then answers exactly those from one pass over the chunks, keeping
# per bus only running sums (a prefix sum at every asked time, the lowest SOC of every asked
# window), never the rows. The answers equal SeriesIndex's to rounding (its running sums run over
# all buses' rows at once, these per bus), checked by a test on a run folder.


class _AnyBus(dict):
    """A span mapping that holds every bus (the recorder asks about every bus a table names)."""

    def __contains__(self, bus) -> bool:
        return True


class SeriesQueries:
    """Stands in for a :class:`SeriesIndex` and records what the tables ask of it.

    ``points``: bus -> the times at which a prefix sum or SOC is asked; ``windows``: bus -> the
    (t0, t1) whose lowest SOC is asked. Its answers are placeholders (zeros, NaN SOCs).
    """

    def __init__(self):
        self.points: dict[str, set] = {}
        self.windows: dict[str, set] = {}
        self.span = _AnyBus()

    def between(self, bus: str, t0: float, t1: float) -> dict:
        bus = str(bus)
        self.points.setdefault(bus, set()).update((float(t0), float(t1)))
        self.windows.setdefault(bus, set()).add((float(t0), float(t1)))
        return _window(_Zeros(), np.nan, np.nan, np.nan)

    def soc_at(self, bus: str, t: float) -> float:
        self.points.setdefault(str(bus), set()).add(float(t))
        return np.nan


class _Zeros(dict):
    def __missing__(self, key):
        return 0.0


def record_queries(events: pd.DataFrame, trips: pd.DataFrame) -> SeriesQueries:
    """What :func:`trip_table`, :func:`stop_event_table` and :func:`deadhead_table` will ask of the
    series for these events and trips (their placeholder tables are dropped)."""
    q = SeriesQueries()
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        trip_table(events, trips, q)
        stop_event_table(events, q)
        deadhead_table(events, q)
    return q


class StreamedSeriesIndex:
    """:class:`SeriesIndex`'s answers to recorded questions (:class:`SeriesQueries`), from the series
    read one chunk at a time; with ``closure`` (``(soc_start, params, names)``) also
    :func:`energy_closure`'s table (``self.closure``), from the same pass.

    ``chunks`` yields the series chunks in time order (DataFrames with the series' columns; a
    bus's rows never go back in time from one chunk to the next, as the writer writes them).
    Memory: per bus a few numbers per asked time and window, whatever the period simulated.
    """

    def __init__(self, chunks, dt_s: float, queries: SeriesQueries, closure=None):
        self._pt_time = {b: np.array(sorted(ts), dtype=float) for b, ts in queries.points.items()}
        self._pt_index = {b: {t: i for i, t in enumerate(ts)} for b, ts in self._pt_time.items()}
        self._cum = {}  # bus -> (points, amounts) prefix sums at the asked times
        self._soc = {b: np.full(len(ts), np.nan) for b, ts in self._pt_time.items()}
        self._seen = {b: np.zeros(len(ts), bool) for b, ts in self._pt_time.items()}
        self._win = {b: sorted(w) for b, w in queries.windows.items()}
        self._win_t0 = {b: np.array([w[0] for w in ws]) for b, ws in self._win.items()}
        self._win_t1 = {b: np.array([w[1] for w in ws]) for b, ws in self._win.items()}
        self._win_min = {b: np.full(len(ws), np.inf) for b, ws in self._win.items()}
        self._win_index = {b: {w: i for i, w in enumerate(ws)} for b, ws in self._win.items()}
        self._keys = None
        carry: dict[str, np.ndarray] = {}
        rows: dict[str, int] = {}
        closing = {} if closure is not None else None
        for chunk in chunks:
            bus_col = chunk["bus"].astype(str).to_numpy()
            if closing is not None:  # energy_closure's rows come in the order buses first appear in the series
                for name in pd.unique(bus_col):
                    closing.setdefault(str(name), None)
            order = np.lexsort((chunk["time_s"].to_numpy(), bus_col))
            bus = bus_col[order]
            time = chunk["time_s"].to_numpy()[order]
            soc = chunk["soc"].to_numpy()[order]
            d = {c: chunk[c].to_numpy(dtype=float)[order] for c in chunk.columns if c not in ("bus", "time_s")}
            amounts = step_amounts(d, dt_s, GRAVITY_MPS2)
            if self._keys is None:
                self._keys = list(amounts)
            table = np.array([amounts[k] for k in self._keys])  # (amounts, rows)
            names, first = np.unique(bus, return_index=True)
            last = np.append(first[1:], len(bus))
            for name, a, b in zip(names, first, last):
                name = str(name)
                rows[name] = rows.get(name, 0) + int(b - a)
                c0 = carry.get(name)
                if c0 is None:
                    c0 = np.zeros(len(self._keys))
                cum = np.cumsum(np.concatenate([c0[:, None], table[:, a:b]], axis=1), axis=1)
                carry[name] = cum[:, -1].copy()
                self._answer(name, time[a:b], soc[a:b], cum)
                if closing is not None:
                    self._close(closing, name, soc[a:b], d, a, b, closure, dt_s)
        self.span = {b: (0, n) for b, n in rows.items()}
        self.closure = None
        if closing is not None:
            out = []
            _, params, names_all = closure
            index = {b: i for i, b in enumerate(names_all)}
            for bus, c in closing.items():  # insertion order: first appearance
                i = index[bus]
                out.append(_closure_row(bus, c["soc_sum"] * params.battery_capacity_as[i] / 3.6e6,
                                        c["books"] * dt_s / 3.6e6, c["scale"] * dt_s / 3.6e6))
            self.closure = pd.DataFrame(out, columns=_CLOSURE_COLUMNS)

    def _answer(self, bus, time, soc, cum):
        pts = self._pt_time.get(bus)
        if pts is not None and len(pts):
            s = int(np.searchsorted(pts, time[0], side="left"))  # earlier times: no row of this chunk is <= them
            if s < len(pts):
                k = np.searchsorted(time, pts[s:], side="right")  # >= 1: rows of this chunk up to each time
                c = self._cum.get(bus)
                if c is None:
                    c = self._cum[bus] = np.zeros((len(pts), len(self._keys)))
                c[s:] = cum[:, k].T
                self._soc[bus][s:] = soc[k - 1]
                self._seen[bus][s:] = True
        t0s = self._win_t0.get(bus)
        if t0s is not None and len(t0s):
            t1s = self._win_t1[bus]
            i0 = np.searchsorted(time, t0s, side="right")
            i1 = np.searchsorted(time, t1s, side="right")
            mins = self._win_min[bus]
            for j in np.flatnonzero(i1 > i0):
                mins[j] = min(mins[j], float(soc[i0[j]:i1[j]].min()))

    @staticmethod
    def _close(closing, bus, soc, d, a, b, closure, dt_s):
        soc_start, params, names = closure
        st = closing.get(bus)
        if st is None:
            i = list(names).index(bus)
            st = closing[bus] = {"prev": float(soc_start[bus]), "i": i, "soc_sum": 0.0, "books": 0.0, "scale": 0.0}
        s = np.concatenate(([st["prev"]], soc))
        mid = 0.5 * (s[1:] + s[:-1])
        ocv = interpolate_ocv_v(mid, params.ocv_table_v[st["i"]])
        st["soc_sum"] += float(np.sum(ocv * (s[:-1] - s[1:])))
        p = {c: d[c][a:b] for c in ("traction_power_w", "auxiliary_power_w", "loss_w", "regen_power_w",
                                     "charger_power_w", "unmet_power_w")}
        st["books"] += float(np.sum(p["traction_power_w"] + p["auxiliary_power_w"] + p["loss_w"] - p["regen_power_w"]
                                    - p["charger_power_w"] - p["unmet_power_w"]))
        st["scale"] += float(np.sum(p["traction_power_w"] + p["auxiliary_power_w"]))
        st["prev"] = float(soc[-1])

    def _point(self, bus, t):
        i = self._pt_index[bus][float(t)]
        c = self._cum.get(bus)
        values = c[i] if c is not None else np.zeros(len(self._keys or ()))
        return dict(zip(self._keys or (), values)), (float(self._soc[bus][i]) if self._seen[bus][i] else np.nan)

    def between(self, bus: str, t0: float, t1: float) -> dict:
        """As :meth:`SeriesIndex.between`, for a (bus, t0, t1) the tables asked."""
        bus = str(bus)
        (c0, soc_start), (c1, soc_end) = self._point(bus, t0), self._point(bus, t1)
        d = {k: float(c1[k] - c0[k]) for k in c0}
        m = self._win_min[bus][self._win_index[bus][(float(t0), float(t1))]]
        return _window(d, soc_start, soc_end, float(m) if np.isfinite(m) else soc_start)

    def soc_at(self, bus: str, t: float) -> float:
        """As :meth:`SeriesIndex.soc_at`, for a (bus, t) the tables asked."""
        bus = str(bus)
        if bus not in self.span:
            return np.nan
        return self._point(bus, t)[1]
