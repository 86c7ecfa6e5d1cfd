"""A charging plan as files a planner and ``ebussim simulate`` take: the chargers file and the stations table.

:func:`chargers_document` turns a :class:`~ebussim.optimise.blocks.Layout` (a plan's stations) into the
chargers JSON that :func:`ebussim.simulation.chargers.read_chargers` reads (``simulate --chargers``), with
the base run's depot charger kept as it was; :func:`write_chargers` writes it. A station whose busStops
are exactly its GTFS stop's busStops is written by ``stop_ids`` (what a planner reads), any other by
``bus_stops``; either way reading the file back gives the same layout
(``Layout.from_chargers(read_chargers(path, stops)) == layout``, tested).

:func:`station_table` is ``stations.csv``: per station its GTFS stop id, the stop's name and
coordinates, the busStops, pole power, points, connection delay and its investment and annual cost
(from the plan's ``cost_items`` where it has them). Names and coordinates come from the scenario's
``stops.csv`` (``name``, ``gtfs_lat_deg``/``gtfs_lon_deg``: the GTFS stop_name, stop_lat, stop_lon as the
build writes them); a folder without them gets the busStops' position through the net's projection
(:attr:`ebussim.schedule.folder.Scenario.bus_stops`, the mean over the stop's busStops) and the
stop id as its name.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.optimise.blocks import Layout

#: Grid to DC efficiency written for a plan's stations (the chargers file's default, chargers.DEFAULT_EFFICIENCY).
STATION_EFFICIENCY = 0.95

STATION_COLUMNS = ["station", "stop_id", "name", "lat_deg", "lon_deg", "coordinates_from", "bus_stops", "power_kw",
                   "points", "connect_s", "investment_eur", "cost_eur_per_year"]


def _stop_bus_stops(stops: pd.DataFrame) -> dict:
    """GTFS stop id -> its busStops in stops.csv order (the order read_chargers resolves stop_ids in)."""
    out: dict = {}
    for sid, bs in zip(stops["stop_id"].astype(str), stops["bus_stop"].astype(str)):
        out.setdefault(sid, []).append(bs)
    return {k: tuple(v) for k, v in out.items()}


def chargers_document(layout: Layout, stops: pd.DataFrame, depot: dict | None = None) -> dict:
    """The chargers JSON (a dict) of ``layout``'s stations, then ``depot`` (a depot record of a
    chargers file, e.g. the base run's; None: none, so ``simulate`` adds its default depot)."""
    by_stop = _stop_bus_stops(stops)
    items = []
    for s in layout.stations:
        rec = {"id": s.id}
        if by_stop.get(s.id) == tuple(s.bus_stops):
            rec["stop_ids"] = [s.id]
        else:
            rec["bus_stops"] = list(s.bus_stops)
        rec.update({"power_kw": float(s.power_kw), "efficiency": STATION_EFFICIENCY, "points": int(s.points)})
        if s.connect_s:
            rec["connect_s"] = float(s.connect_s)
        if math.isfinite(s.max_session_s):
            rec["max_session_s"] = float(s.max_session_s)
        items.append(rec)
    if depot is not None:
        items.append(dict(depot))
    return {"chargers": items}


def base_depot(chargers_content: dict | None) -> dict | None:
    """The depot record of a run's chargers content (``RunRecord.chargers_content``), if it had one."""
    for item in (chargers_content or {}).get("chargers", []):
        if isinstance(item, dict) and item.get("depot"):
            return dict(item)
    return None


def write_chargers(layout: Layout, path, stops: pd.DataFrame, depot: dict | None = None) -> Path:
    """Write :func:`chargers_document` to ``path`` (JSON); returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    items = chargers_document(layout, stops, depot)["chargers"]
    lines = ",\n".join("  " + json.dumps(item) for item in items)  # one charger a line, as the README shows the format
    path.write_text("{\"chargers\": [\n" + lines + "\n]}\n", encoding="utf-8")
    return path


def station_places(scenario) -> pd.DataFrame:
    """Per GTFS stop id: ``name``, ``lat_deg``, ``lon_deg`` and ``coordinates_from`` (``"gtfs"``: stops.csv
    has the feed's stop_lat/stop_lon; ``"net"``: the busStops' mean position through the net's projection;
    ``""``: neither)."""
    stops = scenario.stops
    sid = stops["stop_id"].astype(str)
    name = stops["name"].astype(str) if "name" in stops else sid
    out = pd.DataFrame({"stop_id": sid, "name": name.where(name.ne("") & name.ne("nan"), sid)})
    if {"gtfs_lat_deg", "gtfs_lon_deg"} <= set(stops.columns):
        out["lat_deg"] = pd.to_numeric(stops["gtfs_lat_deg"], errors="coerce").to_numpy()
        out["lon_deg"] = pd.to_numeric(stops["gtfs_lon_deg"], errors="coerce").to_numpy()
    else:
        out["lat_deg"] = np.nan
        out["lon_deg"] = np.nan
    out = out.groupby("stop_id", sort=False).agg(name=("name", "first"), lat_deg=("lat_deg", "mean"),
                                                 lon_deg=("lon_deg", "mean"))
    out["coordinates_from"] = np.where(out["lat_deg"].notna(), "gtfs", "")
    if out["lat_deg"].isna().any():
        try:
            bs = scenario.bus_stops
        except Exception:  # a scenario whose additional files cannot be read: no coordinates, said in the column
            bs = None
        if bs is not None and len(bs):
            net = bs.groupby(bs["stop_id"].astype(str))[["lat_deg", "lon_deg"]].mean()
            miss = out["lat_deg"].isna() & out.index.isin(net.index) & out.index.map(
                lambda s: bool(np.isfinite(net["lat_deg"].get(s, np.nan))))
            out.loc[miss, "lat_deg"] = net.loc[out.index[miss], "lat_deg"].to_numpy()
            out.loc[miss, "lon_deg"] = net.loc[out.index[miss], "lon_deg"].to_numpy()
            out.loc[miss, "coordinates_from"] = "net"
    return out.reset_index()


def station_table(layout: Layout, scenario, cost_items: pd.DataFrame | None = None) -> pd.DataFrame:
    """``stations.csv`` of a plan (see the module docs): one row per station."""
    places = station_places(scenario).set_index("stop_id")
    cost = {}
    if cost_items is not None and len(cost_items) and "station" in cost_items:
        per = cost_items[cost_items["station"].notna() & cost_items["station"].astype(str).ne("")]
        cost = per.groupby(per["station"].astype(str))[["investment_eur", "cost_eur_per_year"]].sum().to_dict("index")
    rows = []
    for s in layout.stations:
        p = places.loc[s.id] if s.id in places.index else None
        c = cost.get(s.id, {})
        rows.append({"station": s.id, "stop_id": s.id,
                     "name": p["name"] if p is not None else s.id,
                     "lat_deg": float(p["lat_deg"]) if p is not None else np.nan,
                     "lon_deg": float(p["lon_deg"]) if p is not None else np.nan,
                     "coordinates_from": p["coordinates_from"] if p is not None else "",
                     "bus_stops": " ".join(s.bus_stops), "power_kw": float(s.power_kw), "points": int(s.points),
                     "connect_s": float(s.connect_s), "investment_eur": c.get("investment_eur", np.nan),
                     "cost_eur_per_year": c.get("cost_eur_per_year", np.nan)})
    return pd.DataFrame(rows, columns=STATION_COLUMNS)
