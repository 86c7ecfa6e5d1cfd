"""A whole service day, depot to depot, in traffic: the coupled run, overnight charging, the tables.

:func:`simulate_day` takes a scenario folder of ``ebussim gtfs build`` and

1. writes ``run.sumocfg`` in the output folder (the scenario's files by absolute path, SUMO's
   outputs into the output folder, background traffic as built, none, or regenerated at
   another level with its own seed);
2. runs it with the energy plugin (:func:`ebussim.simulation.coupled.run_coupled`): stop
   chargers, stranded buses, per-step series;
3. charges every bus overnight at the depot (:mod:`ebussim.day.overnight`);
4. writes ``trips.csv``, ``blocks.csv``, ``chargers.csv``, ``stranded.csv``, ``overnight.csv``
   and ``summary.json`` beside the series (``series/part-*.parquet``).
"""

from __future__ import annotations

import json
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from lxml import etree

from ebussim.day.overnight import overnight_charging
from ebussim.day.tables import SeriesIndex, block_table, energy_closure, energy_summary, trip_table
from ebussim.energy.auxiliary import check_ambient_c
from ebussim.errors import ParameterError, SumoError
from ebussim.simulation.chargers import Charger, default_depot, read_chargers
from ebussim.simulation.coupled import CoupledRun, read_series, run_coupled


@dataclass
class DayResult:
    folder: Path
    trips: pd.DataFrame
    blocks: pd.DataFrame
    chargers: pd.DataFrame
    stranded: pd.DataFrame
    overnight: pd.DataFrame
    overnight_soc: pd.DataFrame
    summary: dict
    run: CoupledRun


def scenario_config(scenario) -> Path:
    """The ``.sumocfg`` of a scenario folder (or the file itself)."""
    p = Path(scenario)
    if p.is_file():
        return p
    if not p.is_dir():
        raise ParameterError(f"{p}: no such scenario folder; build one with `ebussim gtfs build FEED --date ... --out DIR`")
    cfgs = sorted(p.glob("*.sumocfg"))
    cfgs = [c for c in cfgs if c.name != "run.sumocfg"] or cfgs
    if len(cfgs) != 1:
        raise ParameterError(f"{p}: expected one .sumocfg, found {len(cfgs)}; give the file itself")
    return cfgs[0]


def write_run_config(cfg: Path, out: Path, *, traffic=None, traffic_seed: int = 0) -> tuple[Path, dict]:
    """``out/run.sumocfg``: the scenario by absolute path, outputs into ``out``, traffic as asked.

    traffic : None (as built), ``"none"``, ``"light"``, ``"heavy"`` or vehicles per hour.
    """
    from ebussim.schedule.traffic import day_traffic, traffic_level

    root = etree.parse(str(cfg)).getroot()
    base = cfg.parent.resolve()
    inp = root.find("input")

    def absolute(tag):
        el = inp.find(tag)
        if el is not None:
            el.set("value", ",".join(str((base / v.strip()).resolve()) for v in el.get("value").split(",") if v.strip()))
        return el

    net_el = absolute("net-file")
    absolute("additional-files")
    routes = absolute("route-files")
    info = {"traffic": "as built"}
    if traffic is not None:
        kept = [r for r in routes.get("value").split(",") if not Path(r).name.startswith("traffic.rou")]
        trips = pd.read_csv(base / "trips.csv")
        tf = out / "traffic.rou.xml"
        s = day_traffic(Path(net_el.get("value")), tf, traffic, first_departure_s=trips["start_s"].min(),
                        last_arrival_s=trips["end_s"].max(), seed=traffic_seed)
        if s is None:
            info = {"traffic": "none"}
        else:
            kept.append(str(tf.resolve()))
            info = {"traffic": traffic_level(traffic), "traffic_seed": traffic_seed,
                    **{k: v for k, v in s.items() if np.isscalar(v)}}
        routes.set("value", ",".join(kept))
    for el in root.find("output") if root.find("output") is not None else []:
        el.set("value", str((out / Path(el.get("value")).name).resolve()))
    run = out / "run.sumocfg"
    etree.ElementTree(root).write(str(run), pretty_print=True, xml_declaration=True, encoding="UTF-8")
    return run, info


def _chargers(chargers, stops: pd.DataFrame) -> list[Charger]:
    if chargers is None:
        return []
    if isinstance(chargers, (str, Path)):
        return read_chargers(chargers, stops)
    return list(chargers)


def simulate_day(scenario, out_dir, *, chargers=None, traffic=None, traffic_seed: int | None = None,
                 vehicle_id: str | None = None, params=None, options=None, soc_start: float = 1.0,
                 reserve_soc: float = 0.2, seed: int = 42, ambient_c: float = 20.0, sumo_energy: bool = False,
                 closure: bool = True, progress: bool = False, end_s: float | None = None, chunk_steps: int = 3600,
                 timeout_s: float = 7200.0) -> DayResult:
    """Run a scenario's day in traffic with charging; write and return the tables.

    chargers : a chargers JSON file, a list of :class:`~ebussim.simulation.chargers.Charger`,
        or None (no stop chargers; a depot charger with one point per bus is added whenever
        none is given: :data:`~ebussim.simulation.chargers.DEFAULT_DEPOT_POWER_KW`).
    seed : SUMO's seed; ``traffic_seed`` (default: ``seed``) seeds regenerated traffic.
    closure : also compute the battery energy from the SOC path for the energy closure
        (reads the whole series back).
    """
    check_ambient_c(ambient_c)
    cfg = scenario_config(scenario)
    folder = cfg.parent
    for need in ("trips.csv", "blocks.csv", "stops.csv"):
        if not (folder / need).is_file():
            raise ParameterError(f"{folder}: {need} is missing; simulate a scenario written by `ebussim gtfs build`")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    trips = pd.read_csv(folder / "trips.csv", dtype={"trip_id": str, "bus": str, "block": str, "route_id": str})
    blocks = pd.read_csv(folder / "blocks.csv", dtype={"bus": str, "block": str})
    stops = pd.read_csv(folder / "stops.csv", dtype={"stop_id": str, "bus_stop": str})
    run_cfg, traffic_info = write_run_config(cfg, out, traffic=traffic, traffic_seed=seed if traffic_seed is None else traffic_seed)
    charger_list = _chargers(chargers, stops)
    run = run_coupled(run_cfg, out, vehicle_id=vehicle_id, params=params, options=options,
                      chargers=[c for c in charger_list if not c.depot], soc_start=soc_start, reserve_soc=reserve_soc,
                      seed=seed, ambient_c=ambient_c, sumo_energy=sumo_energy, chunk_steps=chunk_steps, end_s=end_s,
                      progress=progress, timeout_s=timeout_s)
    buses = run.buses
    params = run.params
    names = list(buses["bus"])
    depot = next((c for c in charger_list if c.depot), None) or default_depot(len(names))
    night, night_soc = overnight_charging(buses, params, depot, options=options)
    series = read_series(out) if run.series else None
    soc_e = None
    if closure and series is not None:
        soc_e = energy_closure(series, dict(zip(buses["bus"], buses["soc_start"])), params, names, run.dt_s)
    if series is not None:
        tt = trip_table(run.events, trips, SeriesIndex(series, run.dt_s))
    else:
        tt = trip_table(run.events.iloc[0:0], trips, None)
    del series
    bt = block_table(buses, tt, blocks, night, soc_e, run.stranded, reserve_soc)
    ch = run.chargers.copy()
    depot_row = {"charger": depot.id, "bus_stops": "(depot, overnight)", "power_kw": depot.power_w / 1000.0,
                 "points": depot.points, "efficiency": depot.efficiency, "sessions": int(night["charge_h"].gt(0).sum()),
                 "energy_dc_kwh": float(night["energy_dc_kwh"].sum()), "energy_grid_kwh": float(night["energy_grid_kwh"].sum()),
                 "plugged_h": float(night["charge_h"].sum()), "occupancy": np.nan,
                 "buses_waited": int(night["waited_h"].gt(0).sum()), "wait_h": float(night["waited_h"].sum()),
                 "left_uncharged": int((~night["full"]).sum())}
    ch = pd.concat([ch, pd.DataFrame([depot_row])], ignore_index=True) if len(ch) else pd.DataFrame([depot_row])
    done = tt[tt["complete"]] if "complete" in tt else tt.iloc[0:0]
    km = float(done["distance_km"].sum()) if len(done) else 0.0
    summary = {
        "scenario": str(folder), "sumo_seed": seed, **traffic_info, "buses": len(names), "trips": len(tt),
        "trips_complete": int(len(done)), "steps": run.steps, "simulated_s": run.end_s - run.begin_s,
        "wall_s": round(run.wall_s, 2), "plugin_s": round(run.kernel_s, 2),
        # Energy of the complete revenue trips (tables.energy_split): what they needed, whatever the
        # battery could give, is the headline (revenue_kwh_per_km); what empty batteries could not
        # give is unmet (SUMO drove the bus anyway), the rest delivered.
        **energy_summary("revenue", done, km),
        "buses_with_unmet": int((bt["unmet_kwh"] > 0).sum()),
        "day_km": float(buses["distance_km"].sum()),
        **{f"day_{k}": float(bt[k].sum()) for k in ("needed_kwh", "delivered_kwh", "unmet_kwh")},
        "regen_share": float(buses["regen_kwh"].sum() / buses["braking_kwh"].sum()) if buses["braking_kwh"].sum() > 0 else math.nan,
        "soc_min": float(buses["soc_min"].min()), "stranded": int(buses["stranded"].sum()), "reserve_soc": reserve_soc,
        "opportunity_kwh": float(buses["charged_kwh"].sum()), "overnight_kwh": float(night["energy_dc_kwh"].sum()),
        "overnight_h_max": float(night["charge_h"].max()), "mean_delay_s": float(done["delay_s"].mean()) if len(done) else math.nan,
        "teleports": int(buses["teleports"].sum()),
        "closure_max_rel_error": float(bt["closure_rel_error"].max()) if "closure_rel_error" in bt else math.nan,
    }
    tt.to_csv(out / "trips.csv", index=False)
    bt.to_csv(out / "blocks.csv", index=False)
    ch.to_csv(out / "chargers.csv", index=False)
    run.stranded.to_csv(out / "stranded.csv", index=False)
    night.to_csv(out / "overnight.csv", index=False)
    night_soc.to_csv(out / "overnight_soc.csv", index=False)
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=float))
    if summary["stranded"]:
        warnings.warn(f"{summary['stranded']} bus(es) reached the {100 * reserve_soc:.0f} % SOC reserve: see stranded.csv")
    if run.steps == 0:
        raise SumoError(f"{cfg}: the simulation made no step")
    return DayResult(out, tt, bt, ch, run.stranded, night, night_soc, summary, run)
