"""Each charging site's day as the grid sees it, and each charger's occupancy, from a run folder.

A site is one charger of the run (its ``id``): a stop charger at its busStops, or the depot.

Power over the day [kW]
    Stop chargers: the per-step series' ``charger_power_w`` (what each bus's battery took from a
    charger, DC) summed over the buses plugged into that charger, each step assigned to the
    charger by the bus's session in ``charger_sessions.csv`` (start < time <= end: a row books the
    step that ends at its time). The series is read part by part, three columns only.
    Depot: the overnight charge is simulated on 30 s steps but kept as SOC samples every 300 s
    (``overnight_soc.csv``); each bus's session energy (DC) is spread over its sample intervals in
    proportion to the SOC gained in each, so the energy is exact and the CC-CV taper shows at
    300 s resolution (a session without samples: its mean power from start to end).
    Grid power is DC power / the charger's efficiency (grid to DC).

Occupancy [buses]
    Plugged: sessions from start to end. Waiting: at a stop charger, a bus standing at one of its
    busStops (``stop_events.csv``) before its session there started (all of its stay when it got no
    session: it left uncharged); at the depot, from pull-in to the start of its overnight charge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ebussim.day.folder import RunRecord
from ebussim.simulation.chargers import Charger, chargers_from_records, default_depot
from ebussim.simulation.series import series_chunks

DEPOT_STOP = "(depot)"


@dataclass(frozen=True)
class ChargingSites:
    """A run's charging sites: ``table`` (one row per site), ``power`` (site, time_s, dc_kw,
    grid_kw: stop chargers per simulation step with power, the depot per sample interval start,
    piecewise constant until the next row of the site) and ``occupancy`` (charger, time_s,
    plugged, waiting: step functions, each value holding until the next row of the charger)."""

    table: pd.DataFrame
    power: pd.DataFrame
    occupancy: pd.DataFrame


def run_chargers(run: RunRecord) -> list[Charger]:
    """The run's chargers as it ran them: its chargers file's content (``run.json``), the default depot
    (one point per bus) added when it names none, as :func:`ebussim.day.simulate_day` does."""
    content = run.chargers_content
    out = []
    if content:
        items = content.get("chargers", content) if isinstance(content, dict) else content
        out = chargers_from_records(items, run.scenario().stops, source=f"{run.folder}/run.json chargers")
    if not any(c.depot for c in out):
        out.append(default_depot(int(run.blocks["bus"].nunique()) if len(run.blocks) else 1))
    return out


def _stop_power(run: RunRecord, sessions: pd.DataFrame) -> pd.DataFrame:
    """Per stop charger and step: the DC power [W] of its plugged buses (series rows in their sessions)."""
    cols = ["site", "time_s", "dc_w"]
    if sessions.empty:
        return pd.DataFrame(columns=cols)
    sess = sessions[["bus", "charger", "start_s", "end_s"]].astype({"bus": str}).sort_values("start_s")
    parts = []
    for f in series_chunks(run.folder):
        s = pd.read_parquet(f, columns=["time_s", "bus", "charger_power_w"])
        s = s[s["charger_power_w"] > 0]
        if s.empty:
            continue
        s = s.assign(bus=s["bus"].astype(str)).sort_values("time_s")
        m = pd.merge_asof(s, sess, left_on="time_s", right_on="start_s", by="bus", allow_exact_matches=False)
        m = m[m["time_s"] <= m["end_s"]]
        parts.append(m.groupby(["charger", "time_s"], as_index=False)["charger_power_w"].sum())
    if not parts:
        return pd.DataFrame(columns=cols)
    p = pd.concat(parts, ignore_index=True).groupby(["charger", "time_s"], as_index=False)["charger_power_w"].sum()
    return p.rename(columns={"charger": "site", "charger_power_w": "dc_w"})[cols]


def _depot_power(run: RunRecord, sessions: pd.DataFrame, depot_id: str) -> pd.DataFrame:
    """The depot's DC power [W] per interval start, summed over its buses (see the module docs)."""
    rows = []
    samples = run.overnight_soc
    by_bus = {str(b): g.sort_values("time_s") for b, g in samples.groupby("bus")} if len(samples) else {}
    for s in sessions.itertuples(index=False):
        kwh = float(s.energy_dc_kwh)
        g = by_bus.get(str(s.bus))
        g = g[(g["time_s"] >= s.start_s) & (g["time_s"] <= s.end_s)] if g is not None else None
        if g is not None and len(g) >= 2 and (gain := float(g["soc"].iloc[-1] - g["soc"].iloc[0])) > 0:
            t = g["time_s"].to_numpy(float)
            dsoc = np.diff(g["soc"].to_numpy(float))
            dt = np.diff(t)
            ok = dt > 0
            w = kwh * 3.6e6 * dsoc[ok] / gain / dt[ok]
            rows.append(pd.DataFrame({"t0": t[:-1][ok], "t1": t[1:][ok], "w": w}))
        elif s.end_s > s.start_s:
            rows.append(pd.DataFrame({"t0": [s.start_s], "t1": [s.end_s], "w": [kwh * 3.6e6 / (s.end_s - s.start_s)]}))
    if not rows:
        return pd.DataFrame(columns=["site", "time_s", "dc_w"])
    iv = pd.concat(rows, ignore_index=True)
    # the sum of piecewise-constant intervals: +w at t0, -w at t1, cumulated over the event times
    ev = pd.concat([pd.DataFrame({"time_s": iv["t0"], "dw": iv["w"]}), pd.DataFrame({"time_s": iv["t1"], "dw": -iv["w"]})])
    ev = ev.groupby("time_s", as_index=False)["dw"].sum().sort_values("time_s")
    dc = np.cumsum(ev["dw"].to_numpy())
    dc[np.abs(dc) < 1e-6 * max(1.0, float(np.abs(iv["w"]).max()))] = 0.0  # cumsum rounding, not a real load
    return pd.DataFrame({"site": depot_id, "time_s": ev["time_s"].to_numpy(), "dc_w": dc})


def wait_intervals(stop_events: pd.DataFrame, sessions: pd.DataFrame, chargers: list[Charger]) -> pd.DataFrame:
    """charger, bus, start_s, end_s of every wait at a stop charger (see the module docs).

    >>> from ebussim.simulation.chargers import Charger
    >>> c = Charger("t1", bus_stops=("T1_0",), power_w=1e5, efficiency=0.95, points=1)
    >>> ev = pd.DataFrame({"bus": ["a", "b", "c"], "bus_stop": ["T1_0"] * 3,
    ...                    "arrive_s": [0.0, 10.0, 20.0], "depart_s": [100.0, 200.0, 60.0]})
    >>> ss = pd.DataFrame({"bus": ["a", "b"], "charger": ["t1", "t1"], "start_s": [0.0, 100.0], "end_s": [100.0, 200.0]})
    >>> wait_intervals(ev, ss, [c]).values.tolist()
    [['t1', 'b', 10.0, 100.0], ['t1', 'c', 20.0, 60.0]]
    """
    cols = ["charger", "bus", "start_s", "end_s"]
    at = {bs: c.id for c in chargers if not c.depot for bs in c.bus_stops}
    if not at or stop_events.empty:
        return pd.DataFrame(columns=cols)
    ev = stop_events[stop_events["bus_stop"].isin(at)]
    ev = ev.assign(charger=ev["bus_stop"].map(at), bus=ev["bus"].astype(str))
    starts = {}
    for s in sessions.itertuples(index=False):
        starts.setdefault((str(s.bus), s.charger), []).append(float(s.start_s))
    for k in starts:
        starts[k] = np.sort(starts[k])
    # a bus still at the stop when the run ended has no departure: it stood there until the end
    ends = pd.to_numeric(pd.concat([sessions["end_s"], ev["arrive_s"]]), errors="coerce")
    run_end_s = float(ends.max()) if ends.notna().any() else math.inf
    rows = []
    for e in ev.itertuples(index=False):
        a, d = float(e.arrive_s), float(e.depart_s)
        d = d if math.isfinite(d) else max(run_end_s, a)
        st = starts.get((e.bus, e.charger), np.empty(0))
        i = np.searchsorted(st, a)  # the first session that started at or after the arrival
        first = st[i] if i < len(st) and st[i] <= d else math.inf
        end = min(first, d)
        if end > a:
            rows.append((e.charger, e.bus, a, end))
    return pd.DataFrame(rows, columns=cols)


def _counts(intervals: pd.DataFrame, key: str) -> pd.DataFrame:
    """Per ``key`` the number of open intervals (start_s <= t < end_s) at every change, as a step function."""
    if intervals.empty:
        return pd.DataFrame(columns=[key, "time_s", "n"])
    ev = pd.concat([intervals[[key]].assign(time_s=intervals["start_s"], d=1),
                    intervals[[key]].assign(time_s=intervals["end_s"], d=-1)])
    ev = ev.groupby([key, "time_s"], as_index=False)["d"].sum().sort_values([key, "time_s"])
    ev["n"] = ev.groupby(key)["d"].cumsum()
    return ev[[key, "time_s", "n"]]


def charging_sites(run: RunRecord) -> ChargingSites:
    """Power over the day, energy, peak and occupancy of every charging site of ``run`` (module docs)."""
    chargers = run_chargers(run)
    sessions = run.charger_sessions
    if sessions.empty:
        sessions = pd.DataFrame(columns=["bus", "charger", "bus_stop", "start_s", "end_s", "energy_dc_kwh", "mean_kw"])
    sessions = sessions.astype({"charger": str})
    depot = next(c for c in chargers if c.depot)
    is_depot = sessions["bus_stop"].astype(str).eq(DEPOT_STOP) | sessions["charger"].eq(depot.id)
    power = pd.concat([_stop_power(run, sessions[~is_depot]), _depot_power(run, sessions[is_depot], depot.id)],
                      ignore_index=True)
    eff = {c.id: c.efficiency for c in chargers}
    power["dc_kw"] = power.pop("dc_w").astype(float) / 1000.0
    power["grid_kw"] = power["dc_kw"] / power["site"].map(eff).astype(float)

    waits = wait_intervals(run.stop_events, sessions[~is_depot], chargers)
    night = run.overnight
    if len(night) and {"plug_in_s", "start_s"} <= set(night.columns):
        n = night[night["start_s"] - depot.connect_s > night["plug_in_s"]]
        waits = pd.concat([waits, pd.DataFrame({"charger": depot.id, "bus": n["bus"].astype(str),
                                                "start_s": n["plug_in_s"], "end_s": n["start_s"] - depot.connect_s})],
                          ignore_index=True)
    plugged = _counts(sessions[["charger", "start_s", "end_s"]], "charger").rename(columns={"n": "plugged"})
    waiting = _counts(waits, "charger").rename(columns={"n": "waiting"})
    occ = pd.concat([plugged, waiting], ignore_index=True).sort_values(["charger", "time_s"], kind="stable")
    occ = occ.groupby(["charger", "time_s"], as_index=False).last()
    occ[["plugged", "waiting"]] = occ.groupby("charger")[["plugged", "waiting"]].ffill().fillna(0).astype(int)

    rows = []
    for c in chargers:
        s = sessions[sessions["charger"] == c.id]
        p = power[power["site"] == c.id]
        w = waits[waits["charger"] == c.id]
        i = int(p["grid_kw"].to_numpy().argmax()) if len(p) else -1
        kwh = float(pd.to_numeric(s["energy_dc_kwh"]).sum())
        rows.append({
            "site": c.id, "kind": "depot" if c.depot else "stop", "bus_stops": " ".join(c.bus_stops) or DEPOT_STOP,
            "power_kw": c.power_w / 1000.0, "points": c.points, "efficiency": c.efficiency, "sessions": len(s),
            "energy_dc_kwh": kwh, "energy_grid_kwh": kwh / c.efficiency,
            "peak_grid_kw": float(p["grid_kw"].iloc[i]) if i >= 0 else 0.0,
            "peak_at_s": float(p["time_s"].iloc[i]) if i >= 0 else math.nan,
            "plugged_h": float((pd.to_numeric(s["end_s"]) - pd.to_numeric(s["start_s"])).sum()) / 3600.0,
            "buses_waited": int(w["bus"].nunique() if c.depot else len(w)),
            "wait_h": float((w["end_s"] - w["start_s"]).sum()) / 3600.0,
        })
    return ChargingSites(pd.DataFrame(rows), power.sort_values(["site", "time_s"], ignore_index=True), occ)
