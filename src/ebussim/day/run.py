"""A whole service day, depot to depot, in traffic: the coupled run, overnight charging, the tables.

:func:`simulate_day` takes a scenario folder of ``ebussim gtfs build`` (read by
:func:`ebussim.schedule.folder.read_scenario`; any other SUMO scenario is imported first,
:mod:`ebussim.schedule.foreign`) and a :class:`~ebussim.day.config.DayConfig`, and

1. keeps the run's record (:mod:`ebussim.day.record`): the inputs copied into ``inputs/``,
   ``run.json`` with the config, vehicles, versions and input hashes;
2. writes ``run.sumocfg`` in the output folder (the copied inputs by relative paths, SUMO's
   outputs into the output folder, background traffic as built, none, or regenerated at
   another level with its own seed);
3. runs it with the energy plugin (:func:`ebussim.simulation.coupled.run_coupled`): stop
   chargers, stranded buses, per-step series;
4. charges every bus overnight at the depot (:mod:`ebussim.day.overnight`);
5. writes ``trips.csv``, ``blocks.csv``, ``chargers.csv``, ``stranded.csv``, ``overnight.csv``,
   ``stop_events.csv``, ``charger_sessions.csv`` and ``summary.json`` beside the series
   (``series/part-*.parquet``).
"""

from __future__ import annotations

import json
import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from lxml import etree

from ebussim.day.config import DayConfig
from ebussim.day.overnight import overnight_charging
from ebussim.day.tables import (StreamedSeriesIndex, block_table, deadhead_table, energy_summary, record_queries,
                                stop_event_table, trip_table)
from ebussim.errors import ParameterError, SumoError
from ebussim.simulation.chargers import SESSION_COLUMNS, Charger, default_depot, read_chargers
from ebussim.simulation.coupled import CoupledRun, run_coupled
from ebussim.simulation.series import iter_series

IMPORT_RECORD = "import.json"  # ebussim.schedule.foreign.IMPORT_RECORD: an imported folder's record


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
    stop_events: pd.DataFrame | None = None  # stop_events.csv
    charger_sessions: pd.DataFrame | None = None  # charger_sessions.csv


def scenario_config(scenario) -> Path:
    """The ``.sumocfg`` of a scenario folder (or the file itself)."""
    from ebussim.schedule.folder import find_sumocfg

    return find_sumocfg(scenario)


def write_run_config(scen, out: Path, *, traffic=None, traffic_seed: int = 0, traffic_counts=None,
                     end_s: float | None = None) -> tuple[Path, dict]:
    """``out/run.sumocfg``: the scenario's files (a :class:`~ebussim.schedule.folder.Scenario`, or
    a folder or sumocfg to read) by paths relative to ``out``, outputs into ``out``, traffic as asked.
    Relative paths: a run folder holding its inputs (``inputs/``) runs the same wherever it is moved.

    traffic : None (as built), ``"none"``, ``"light"``, ``"heavy"`` or vehicles per hour.
    traffic_counts : a counts file: the traffic sampled to match it
        (:func:`ebussim.schedule.counts.day_counts_traffic`) in place of the built traffic.
    end_s : the run ends then (``DayConfig.end_s``): a level's jam check confirms its traffic up to then.
    """
    from ebussim.schedule.folder import read_scenario
    from ebussim.schedule.traffic import day_traffic, traffic_level

    scen = read_scenario(scen)
    out = Path(out)
    base = out.resolve()
    root = scen.config()
    inp = root.find("input")

    def rel(p) -> str:
        return os.path.relpath(Path(p).resolve(), base)

    def point(tag, paths):
        el = inp.find(tag)
        if el is not None:
            el.set("value", ",".join(rel(p) for p in paths))
        return el

    point("net-file", [scen.net_file])
    point("additional-files", scen.additional_files)
    routes = point("route-files", scen.route_files)
    info = {"traffic": "as built"}
    if traffic_counts is not None:
        from ebussim.schedule.counts import day_counts_traffic

        kept = [rel(r) for r in scen.route_files if not Path(r).name.startswith("traffic.rou")]
        tf = out / "traffic.rou.xml"
        s = day_counts_traffic(scen.net_file, tf, traffic_counts, first_departure_s=scen.trips["start_s"].min(),
                               last_arrival_s=scen.trips["end_s"].max(), seed=traffic_seed)
        kept.append(tf.name)
        info = {"traffic": "counts", "traffic_seed": traffic_seed,
                **{("traffic_" + k if k in ("vehicles", "begin_s", "end_s") else k): v for k, v in s.items()
                   if np.isscalar(v) and k not in ("source", "counts_file", "candidates")},
                "traffic_counts": os.path.relpath(Path(traffic_counts).resolve(), base),
                "worst_counts": "; ".join(f"{w['edge']} {w['begin_s']:g}-{w['end_s']:g} s: {w['counted']:g} counted, "
                                          f"{w['sampled']:g} sampled, GEH {w['geh']:g}" for w in s["worst_counts"])}
        routes.set("value", ",".join(kept))
    elif traffic is not None:
        kept = [rel(r) for r in scen.route_files if not Path(r).name.startswith("traffic.rou")]
        trips = scen.trips
        tf = out / "traffic.rou.xml"
        s = day_traffic(scen.net_file, tf, traffic, first_departure_s=trips["start_s"].min(),
                        last_arrival_s=trips["end_s"].max(), seed=traffic_seed,
                        bus_routes=[r for r in scen.route_files if not Path(r).name.startswith("traffic.rou")],
                        additional_files=scen.additional_files, run_end_s=end_s)
        if s is None:
            info = {"traffic": "none"}
        else:
            kept.append(tf.name)
            info = {"traffic": traffic_level(traffic), "traffic_seed": traffic_seed,
                    **{k: v for k, v in s.items() if np.isscalar(v)}}
        routes.set("value", ",".join(kept))
    for el in root.find("output") if root.find("output") is not None else []:
        el.set("value", Path(el.get("value")).name)
    run = out / "run.sumocfg"
    etree.ElementTree(root).write(str(run), pretty_print=True, xml_declaration=True, encoding="UTF-8")
    return run, info


def _chargers(chargers, stops: pd.DataFrame) -> list[Charger]:
    if chargers is None:
        return []
    if isinstance(chargers, (str, Path)):
        return read_chargers(chargers, stops)
    return list(chargers)


def _with_load(tt: pd.DataFrame, loads, masses, params, names) -> pd.DataFrame:
    """The trips table with each trip's ``mass_kg`` (its bus's mass on the trip) and, with a load
    over the day, its ``passengers``."""
    tt = tt.copy()
    base = dict(zip(names, np.asarray(params.mass_kg, dtype=float)))
    trip = tt["trip_id"].astype(str)
    mass = trip.map(masses) if masses else pd.Series(np.nan, index=tt.index)
    tt["mass_kg"] = mass.fillna(tt["bus"].astype(str).map(base))
    if loads:
        tt["passengers"] = trip.map(loads)
    return tt


def simulate_day(scenario, out_dir, config: DayConfig | None = None, *, overwrite: bool = False,
                 progress: bool = False, **options) -> DayResult:
    """Run a scenario's day in traffic with charging; write and return the tables.

    scenario : a scenario folder (or its sumocfg, or a read
        :class:`~ebussim.schedule.folder.Scenario`) with the tables of ``ebussim gtfs build``; or
        any SUMO scenario with buses (a sumocfg without those tables), imported first with the
        config's import fields (:func:`ebussim.schedule.foreign.cached_import`: once, in the build
        cache; ``summary["import"]`` says which and whether it was reused; ``run.json`` names the
        sumocfg as the source).
    config : a :class:`~ebussim.day.config.DayConfig` (chargers, traffic, vehicle, SOC, seeds,
        ambient, ...); instead, its fields may be given as keywords (``simulate_day(s, out,
        ambient_c=10)``), not both. Without chargers no stop charges; a depot charger with one
        point per bus is added whenever none is given
        (:data:`~ebussim.simulation.chargers.DEFAULT_DEPOT_POWER_KW`).
    overwrite : ``out_dir`` may hold an earlier run (it carries ``run_status.json``), which is
        cleared first; a folder with anything else in it, or the scenario's own, is always refused
        (:class:`ebussim.runfolder.RunFolder`). The marker says ``running`` until the day ends as
        ``complete``, ``stopped`` (SIGINT/SIGTERM: :class:`~ebussim.errors.RunStopped`) or ``failed``.

    The run folder keeps its record (:mod:`ebussim.day.record`): ``inputs/`` (copies of the
    scenario's files and the chargers file, which ``run.sumocfg`` names by relative paths) and
    ``run.json`` (config, vehicles, software versions, input hashes), so ``ebussim rerun`` can run
    it again from the folder alone.
    """
    from ebussim.runfolder import RunFolder
    from ebussim.schedule.folder import read_scenario

    if config is None:
        config = DayConfig(**options)  # checked (ambient, SOC, ...) before the scenario is looked at
    elif options:
        raise TypeError(f"simulate_day: give a DayConfig or its fields as keywords, not both ({', '.join(options)})")
    elif not isinstance(config, DayConfig):
        raise ParameterError(f"config: give a DayConfig, not {type(config).__name__}")
    scen = read_scenario(scenario)
    source, imported = scen.folder, None
    if "trips" in scen.absent_tables:  # a SUMO scenario ebussim did not build: import it (cached)
        from ebussim.schedule.foreign import cached_import

        imported = cached_import(scen.sumocfg, config.import_config())
        source = scen.sumocfg
        scen = read_scenario(imported.folder)
    elif config.imports() and not (scen.folder / IMPORT_RECORD).is_file():
        given = ", ".join(k for k in DayConfig.IMPORT_FIELDS if getattr(config, k) is not None)
        raise ParameterError(f"{scen.folder}: has its tables (trips.csv), so its buses are known; {given} are for "
                             "importing a SUMO scenario without them: leave them out")
    scen.require("trips", "blocks", "stops", purpose="simulating a day")
    rf = RunFolder.claim(out_dir, "simulate", overwrite=overwrite, protect=(scen.folder, Path(source).parent))
    with rf.running():
        return _simulate_day(scen, rf, config, progress, source=source, imported=imported)


def _simulate_day(scen, rf, c: DayConfig, progress: bool, *, source=None, imported=None) -> DayResult:
    from ebussim.day.fleet import fleet_params, trip_loads, trip_masses
    from ebussim.day.record import copy_counts_file, copy_inputs, copy_traffic_counts_file, copy_vehicle_files, write_record

    out = rf.path
    folder = scen.folder
    trips, blocks, stops = scen.trips, scen.blocks, scen.stops
    # battery_kwh, vehicle_files, passengers: the buses are made here (a load above a bus's capacity is
    # refused before any copying); else the simulation looks them up
    params = c.params if c.params is not None else fleet_params(scen, c)
    loads = trip_loads(scen, c)  # a load over the day: each trip's passengers (counts checked here, before copying)
    masses = trip_masses(scen, c, loads)
    if c.traffic_counts is not None:  # the counts checked before any copying or SUMO work
        from ebussim.schedule.counts import read_counts

        read_counts(c.traffic_counts)
    local, _, chargers_content = copy_inputs(scen, out, c.chargers)
    c, vehicle_sources = copy_vehicle_files(out, c)
    c = copy_counts_file(out, c)
    c = copy_traffic_counts_file(out, c)
    write_record(rf, folder if source is None else source, local, c, c.chargers, chargers_content, vehicle_sources)
    run_cfg, traffic_info = write_run_config(local, out, traffic=c.traffic,
                                             traffic_seed=c.seed if c.traffic_seed is None else c.traffic_seed,
                                             traffic_counts=c.traffic_counts, end_s=c.end_s)
    # The chargers as given: a list as it is, a file from where the user has it (its errors name
    # that file; inputs/chargers.json holds the same bytes).
    charger_list = _chargers(c.chargers, stops)
    options = c.options
    run = run_coupled(run_cfg, out, vehicle_id=c.vehicle_id, params=params, options=options,
                      chargers=[x for x in charger_list if not x.depot], soc_start=c.soc_start,
                      reserve_soc=c.reserve_soc, seed=c.seed, ambient_c=c.ambient_c, sumo_energy=c.sumo_energy,
                      chunk_steps=c.chunk_steps, end_s=c.end_s, progress=progress, timeout_s=c.timeout_s,
                      jam_watch=c.jam_watch, driver=c.driver, trip_mass_kg=masses,
                      trip_stops=dict(zip(trips["trip_id"].astype(str), trips["stops"].astype(int))) if masses else None)
    closure, reserve_soc, seed = c.closure, c.reserve_soc, c.seed
    buses = run.buses
    params = run.params
    names = list(buses["bus"])
    depot = next((x for x in charger_list if x.depot), None) or default_depot(len(names))
    night, night_soc = overnight_charging(buses, params, depot, options=options)
    soc_e = index = None
    if run.series:
        # The tables from the series read one chunk at a time (memory flat in the period simulated):
        # what they ask is recorded first, then answered in one pass (day.tables.StreamedSeriesIndex).
        index = StreamedSeriesIndex(
            iter_series(out), run.dt_s, record_queries(run.events, trips),
            closure=(dict(zip(buses["bus"], buses["soc_start"])), params, names) if closure else None)
        soc_e = index.closure
        tt = trip_table(run.events, trips, index)
    else:
        tt = trip_table(run.events.iloc[0:0], trips, None)
    tt = _with_load(tt, loads, masses, run.params, names)
    stop_events = stop_event_table(run.events, index)
    deadheads = deadhead_table(run.events, index)
    del index
    bt = block_table(buses, tt, blocks, night, soc_e, run.stranded, reserve_soc, deadheads=deadheads)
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
        "scenario": str(folder if source is None else source), "sumo_seed": seed,
        **({"import": {"folder": str(imported.folder), "reused": imported.reused, "key": imported.key,
                       "imported_s": round(imported.built_s, 2), "described": imported.describe()}}
           if imported is not None else {}), "driver": c.driver, **traffic_info, "buses": len(names), "trips": len(tt),
        "trips_complete": int(len(done)), "steps": run.steps, "simulated_s": run.end_s - run.begin_s,
        "wall_s": round(run.wall_s, 2), "plugin_s": round(run.kernel_s, 2),
        # Energy of the complete revenue trips (tables.energy_split): what they needed, whatever the
        # battery could give, is the headline (revenue_kwh_per_km); what empty batteries could not
        # give is unmet (SUMO drove the bus anyway), the rest delivered.
        **energy_summary("revenue", done, km),
        "buses_with_unmet": int((bt["unmet_kwh"] > 0).sum()),
        "day_km": float(buses["distance_km"].sum()),
        "deadhead_km": float(bt["deadhead_km"].sum()), "deadhead_kwh": float(bt["deadhead_kwh"].sum()),
        "unroaded_deadheads": int(bt["unroaded_deadheads"].sum()),
        "unroaded_deadhead_kwh": float(bt["unroaded_deadhead_kwh"].sum()),
        **{f"day_{k}": float(bt[k].sum()) for k in ("needed_kwh", "delivered_kwh", "unmet_kwh", "chemical_energy_kwh",
                                                     "terminal_energy_kwh")},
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
    sessions = charger_sessions(run.sessions, night, depot)
    stop_events.to_csv(out / "stop_events.csv", index=False)
    sessions.to_csv(out / "charger_sessions.csv", index=False)
    night_soc.to_csv(out / "overnight_soc.csv", index=False)
    (out / "summary.json").write_text(json.dumps(summary, indent=2, default=float))
    if summary["stranded"]:
        warnings.warn(f"{summary['stranded']} bus(es) reached the {100 * reserve_soc:.0f} % SOC reserve: see stranded.csv")
    if run.steps == 0:
        raise SumoError(f"{scen.sumocfg}: the simulation made no step")
    return DayResult(out, tt, bt, ch, run.stranded, night, night_soc, summary, run, stop_events, sessions)


def charger_sessions(stop_sessions, night: pd.DataFrame, depot: Charger) -> pd.DataFrame:
    """``charger_sessions.csv``: every stop-charger session of the run, then each bus's overnight
    charge at the depot (bus_stop ``(depot)``; start after any wait for a point, end when full or
    when it must leave); columns :data:`~ebussim.simulation.chargers.SESSION_COLUMNS`."""
    n = night[night["charge_h"] > 0]
    hours = n["charge_h"].to_numpy()
    dep = pd.DataFrame({"bus": n["bus"].to_numpy(), "charger": depot.id, "bus_stop": "(depot)",
                        "start_s": n["start_s"].to_numpy(), "end_s": n["end_s"].to_numpy(),
                        "energy_dc_kwh": n["energy_dc_kwh"].to_numpy(),
                        "mean_kw": n["energy_dc_kwh"].to_numpy() / hours}, columns=SESSION_COLUMNS)
    stops = stop_sessions if stop_sessions is not None else pd.DataFrame(columns=SESSION_COLUMNS)
    parts = [t for t in (stops, dep) if len(t)]
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=SESSION_COLUMNS)
