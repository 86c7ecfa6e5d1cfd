"""Command line: ``ebussim demo | vehicles | cycle | drive | profile | optimise | gtfs``.

The argparse Namespace stops here: commands call the library with plain arguments.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from pathlib import Path

from ebussim.errors import EbussimError


def _fmt_summary(s) -> str:
    rows = [
        ("cycle", s["cycle"], ""),
        ("vehicle", s["vehicle"], ""),
        ("mass", f"{s['mass_kg']:,.0f}", "kg"),
        ("duration", f"{s['duration_s']:,.0f}", "s"),
        ("distance", f"{s['distance_km']:.3f}", "km"),
        ("battery energy", f"{s['energy_kwh']:.3f}", "kWh"),
        ("consumption", f"{s['kwh_per_km']:.3f}", "kWh/km"),
        ("  traction (electric)", f"{s['traction_kwh']:.3f}", "kWh"),
        ("  auxiliaries", f"{s['auxiliary_kwh']:.3f}", "kWh"),
        ("  regeneration returned", f"{s['regen_kwh']:.3f}", "kWh"),
        ("  battery internal loss", f"{s['battery_loss_kwh']:.3f}", "kWh"),
        ("braking energy at wheels", f"{s['braking_kwh']:.3f}", "kWh"),
        ("  friction brakes", f"{s['friction_brake_kwh']:.3f}", "kWh"),
        ("regen share of braking", f"{100 * s['regen_share_of_braking']:.1f}", "%"),
        ("SOC start -> end", f"{100 * s['soc_start']:.1f} -> {100 * s['soc_end']:.1f}", "%"),
        ("min SOC", f"{100 * s['min_soc']:.2f}", "%"),
        ("peak current (dis/charge)", f"{s['max_current_a']:.0f} / {s['min_current_a']:.0f}", "A"),
        ("characteristic acceleration", f"{s['characteristic_accel_mps2']:.4f}", "m/s2"),
        ("aerodynamic speed", f"{s['aerodynamic_speed_mps']:.2f}", "m/s"),
        ("kinetic intensity", f"{s['kinetic_intensity_per_km']:.3f}", "1/km"),
    ]
    if s["limited_steps"]:
        rows.append(("steps beyond motor limits", f"{s['limited_steps']}", ""))
    if s["unmet_kwh"] > 0:
        rows.append(("energy the battery could not give", f"{s['unmet_kwh']:.3f}", "kWh"))
    w = max(len(r[0]) for r in rows)
    return "\n".join(f"{a:<{w}}  {b:>16} {c}" for a, b, c in rows)


def cmd_vehicles(args) -> int:
    from ebussim.vehicle import load_catalogue

    cat = load_catalogue(args.vehicle_file or ())
    if args.show:
        v = cat.get(args.show)
        print(f"{v.vehicle_id}: {v.name}")
        t = v.table()
        t["default"] = t.pop("is_default").map({True: "default", False: ""})
        print(t.to_string(index=False, max_colwidth=70))
        return 0
    print(cat.summary().to_string(index=False))
    print("\n'defaults' counts values taken from the size class; `ebussim vehicles --show ID` lists every value with its source.")
    return 0


def cmd_cycle(args) -> int:
    from ebussim.cycle import run_cycle
    from ebussim.energy import KernelOptions
    from ebussim.trace import resolve_trace
    from ebussim.vehicle import get_vehicle

    trace = resolve_trace(args.trace, column=args.column)
    vehicle = get_vehicle(args.vehicle, args.vehicle_file or ())
    options = KernelOptions(speed_dependent_rolling=args.speed_dependent_rolling)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = run_cycle(
            trace, vehicle, passengers=args.passengers, ambient_c=args.ambient_c,
            headwind_mps=args.headwind_mps, soc_start=args.soc_start, options=options,
        )
    print(_fmt_summary(result.summary))
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    if args.out:
        out = Path(args.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        if out.suffix == ".parquet":
            result.steps.to_parquet(out, index=False)
        elif out.suffix == ".csv":
            result.steps.to_csv(out, index=False)
        else:
            raise EbussimError(f"--out {out}: use a .parquet or .csv file name")
        summary_path = out.with_name(out.stem + "_summary.csv")
        result.summary.to_frame("value").to_csv(summary_path)
        print(f"\nper-step table ({len(result.steps)} rows) -> {out}; summary -> {summary_path}")
    if args.plot:
        from ebussim.report.cycle_figure import plot_cycle

        print(f"figure -> {plot_cycle(result, args.plot)}")
    return 0


def _is_gps(path: str) -> bool:
    """A .gpx file, or a CSV whose header has latitude and longitude columns."""
    p = Path(path)
    if p.suffix.lower() == ".gpx":
        return True
    if p.suffix.lower() != ".csv" or not p.is_file():
        return False
    with open(p, encoding="utf-8-sig") as f:
        header = {h.strip().lower() for h in f.readline().split(",")}
    return bool(header & {"lat", "latitude"}) and bool(header & {"lon", "lng", "longitude"})


def _write_table(df, out: Path, what: str) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    if out.suffix == ".parquet":
        df.to_parquet(out, index=False)
    elif out.suffix == ".csv":
        df.to_csv(out, index=False)
    else:
        raise EbussimError(f"--out {out}: use a .parquet or .csv file name for the {what}")


def cmd_drive(args) -> int:
    from ebussim.driver import DriverSettings, drive_trace
    from ebussim.energy import KernelOptions
    from ebussim.trace import resolve_trace
    from ebussim.vehicle import get_vehicle

    vehicle = get_vehicle(args.vehicle, args.vehicle_file or ())
    settings = DriverSettings(kp=args.kp, ki=args.ki, feedforward=not args.no_feedforward, brake_decel_mps2=args.brake_decel_mps2)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        gps = None
        if _is_gps(args.trace):
            from ebussim.gps import read_track

            gps = read_track(args.trace, elevation=args.elevation)
            trace = gps.to_trace(dt_s=args.dt or 1.0)
            label = "GPS"
        else:
            trace = resolve_trace(args.trace, column=args.column)
            label = "planned"
        result = drive_trace(
            trace, vehicle, passengers=args.passengers, ambient_c=args.ambient_c, headwind_mps=args.headwind_mps,
            soc_start=args.soc_start, settings=settings, options=KernelOptions(), dt_s=args.dt if gps is None else None,
        )
    s = result.summary
    print(_fmt_summary(s))
    print(f"{'desired distance':<27}  {s['desired_distance_km']:>16.3f} km")
    print(f"{'RMS / max speed error':<27}  {s['rms_speed_error_mps']:>7.3f} / {s['max_speed_error_mps']:.2f} m/s")
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    if args.out:
        out = Path(args.out)
        _write_table(result.steps, out, "per-step table")
        summary_path = out.with_name(out.stem + "_summary.csv")
        s.to_frame("value").to_csv(summary_path)
        print(f"\nper-step table ({len(result.steps)} rows) -> {out}; summary -> {summary_path}")
    if args.plot:
        from ebussim.report.drive_figure import plot_drive, plot_speed_comparison

        print(f"figure -> {plot_drive(result, args.plot, planned_label=label)}")
        if gps is not None:
            st = result.steps
            cmp_path = Path(args.plot).with_name(Path(args.plot).stem + "_speed.png")
            plot_speed_comparison(st["time_s"], st["desired_speed_mps"], st["speed_mps"], cmp_path, reference_label="GPS")
            print(f"figure -> {cmp_path}")
    return 0


def cmd_profile(args) -> int:
    from ebussim.gtfs import read_feed
    from ebussim.profile import ExtraStops, trip_profile

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        feed = read_feed(args.feed)
        extra = None
        if args.extra_stops_per_km:
            extra = ExtraStops(rate_per_km=args.extra_stops_per_km, mean_duration_s=args.extra_stop_s, seed=args.seed)
        prof = trip_profile(
            feed, args.trip, max_speed_mps=args.max_speed_kmh / 3.6, accel_mps2=args.accel_mps2, decel_mps2=args.decel_mps2,
            default_dwell_s=args.dwell_s, extra_stops=extra,
        )
    scheduled = float(prof.scheduled_arrival_s[-1] - prof.scheduled_departure_s[0])
    duration = prof.duration_s
    km = float(prof.stop_distance_m[-1]) / 1000
    print(f"trip {args.trip}: {len(prof.stop_distance_m)} stops, {km:.3f} km, scheduled {scheduled / 60:.1f} min, "
          f"profile {duration / 60:.1f} min ({100 * (duration / scheduled - 1) if scheduled > 0 else float('nan'):+.1f} %)")
    if prof.late_legs:
        print(f"{len(prof.late_legs)} legs cannot keep their own scheduled time at {args.max_speed_kmh:g} km/h "
              f"(often minute-rounded timetables); the bus catches up where later legs allow: "
              f"{prof.end_late_s:.0f} s late at the last stop")
    if len(prof.extra_stop_distance_m):
        print(f"{len(prof.extra_stop_distance_m)} random extra stops (seed {args.seed}), "
              f"{float(prof.extra_stop_duration_s.sum()):.0f} s in all")
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    trace = prof.to_trace()
    if args.out:
        import pandas as pd

        out = Path(args.out)
        _write_table(pd.DataFrame({"time_s": trace.time_s, "speed_mps": trace.speed_mps, "distance_m": prof.distance_m}), out, "profile")
        print(f"profile ({len(trace.time_s)} samples) -> {out}; drive it with `ebussim drive {out} --vehicle ...`")
    if args.vehicle:
        from ebussim.driver import drive_trace
        from ebussim.vehicle import get_vehicle

        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = drive_trace(trace, get_vehicle(args.vehicle, args.vehicle_file or ()))
        s = result.summary
        print(f"{args.vehicle}: {s['energy_kwh']:.2f} kWh, {s['kwh_per_km']:.3f} kWh/km, RMS speed error "
              f"{s['rms_speed_error_mps']:.2f} m/s, SOC {100 * s['soc_start']:.1f} -> {100 * s['soc_end']:.1f} %")
        for w in caught:
            print(f"warning: {w.message}", file=sys.stderr)
        if args.plot:
            from ebussim.report.drive_figure import plot_drive

            print(f"figure -> {plot_drive(result, args.plot, planned_label='timetable profile')}")
    elif args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(10, 3.5), constrained_layout=True)
        ax.plot(trace.time_s, trace.speed_mps * 3.6, color="black", lw=1.0)
        for t in prof.stop_time_s:
            ax.axvline(t, color="tab:blue", lw=0.4, alpha=0.5)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("desired speed [km/h]")
        ax.set_title(f"trip {args.trip}: synthetic speed profile from the timetable ({km:.2f} km, {duration / 60:.1f} min)")
        ax.grid(alpha=0.3)
        Path(args.plot).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(args.plot, dpi=110)
        plt.close(fig)
        print(f"figure -> {args.plot}")
    return 0


def cmd_optimise(args) -> int:
    import dataclasses
    import json

    import numpy as np
    import pandas as pd

    from ebussim.optimise import cost as C
    from ebussim.optimise.model import SearchSpace, build_model, consumption_from_energy_core
    from ebussim.optimise.montecarlo import monte_carlo
    from ebussim.optimise.network import resolve_network
    from ebussim.report import optimise_figures as F

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        net = resolve_network(args.network, routes=args.routes)
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    if args.vehicle or not args.network.endswith(".json"):
        e0, beta = consumption_from_energy_core(args.vehicle or "solaris_urbino12_platon", args.cycle)
        net = dataclasses.replace(net, energy_kwh_per_km=e0, energy_kwh_per_km_per_kwh=0.0 if args.no_mass_feedback else beta)
    if args.vary:
        space = SearchSpace(dod_options=(0.1, 0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8), charge_time_s_options=(120.0, 180.0, 300.0, 450.0, 600.0))
    else:
        space = SearchSpace(dod_options=(args.dod,), charge_time_s_options=(args.charge_time_s,))
    space = dataclasses.replace(space, max_pole_power_kw=args.max_pole_power_kw, max_battery_kwh=args.max_battery_kwh)
    model = build_model(net, space)
    n_lines = len(net.lines)
    print(f"{net.name}: {n_lines} lines, {model.n_stations} candidate stations, consumption {net.energy_kwh_per_km:.3f} kWh/km"
          f"{f' + {net.energy_kwh_per_km_per_kwh * 1000:.2f} Wh/km per kWh of battery' if net.energy_kwh_per_km_per_kwh else ''}; "
          f"DoD {list(space.dod_options)}, charging {list(space.charge_time_s_options)} s")
    net.to_json(out / "network.json")
    mc = monte_carlo(model, args.variants, seed=args.seed, chunk=args.chunk, workers=args.workers, scheduler=args.scheduler,
                     progress=not args.quiet)
    per_1e5 = mc.wall_s / mc.n_variants * 1e5
    print(f"Monte-Carlo: {mc.n_variants:,} variants in {mc.wall_s:.2f} s ({per_1e5:.3f} s per 100,000), "
          f"{mc.n_feasible:,} feasible; seed {args.seed}")
    for reason, n in mc.reason_counts.items():
        if n:
            print(f"  infeasible: {n:,} variants: {reason}")
    if not len(mc.cost_eur_per_year):
        print("no feasible variant: raise --max-battery-kwh / --max-pole-power-kw, or --vary DoD and charging time")
        return 1
    best = mc.built[0]
    d0, t0 = int(mc.dod_index[0]), int(mc.time_index[0])
    summary = {
        "network": net.name, "variants": mc.n_variants, "seed": args.seed, "feasible": mc.n_feasible,
        "mc_best_eur_per_year": mc.best_cost_eur_per_year, "mc_best_stations": [s for s, b in zip(model.stations, best) if b],
        "mc_best_dod": space.dod_options[d0], "mc_best_charge_time_s": space.charge_time_s_options[t0],
        "mc_wall_s": mc.wall_s, "mc_s_per_1e5_variants": per_1e5,
    }
    print(f"best variant: {mc.best_cost_eur_per_year:,.0f} EUR/year, {int(best.sum())} stations {summary['mc_best_stations']}, "
          f"DoD {space.dod_options[d0]:.0%}, {space.charge_time_s_options[t0]:.0f} s charging")
    exact_cost = None
    if args.exact:
        from ebussim.optimise.exact import exact_optimum

        ex = exact_optimum(model, time_limit_s=args.exact_time_limit_s)
        exact_cost = ex.cost_eur_per_year
        gap = (mc.best_cost_eur_per_year - exact_cost) / exact_cost if exact_cost and np.isfinite(exact_cost) else float("nan")
        summary.update({
            "exact_eur_per_year": exact_cost, "exact_stations": [s for s, b in zip(model.stations, ex.built) if b],
            "exact_dod": space.dod_options[ex.dod_index], "exact_charge_time_s": space.charge_time_s_options[ex.time_index],
            "exact_wall_s": ex.wall_time_s, "mc_gap_to_exact": gap,
        })
        print(f"exact optimum (MILP, HiGHS): {exact_cost:,.0f} EUR/year, stations {summary['exact_stations']}, "
              f"DoD {summary['exact_dod']:.0%}, {summary['exact_charge_time_s']:.0f} s ({ex.wall_time_s:.1f} s); "
              f"Monte-Carlo best is {100 * gap:.2f} % above it")
    lines, stations = model.breakdown(best, d0, t0)
    lines.to_csv(out / "best_lines.csv", index=False)
    stations.to_csv(out / "best_stations.csv", index=False)
    top = pd.DataFrame({
        "rank": np.arange(1, len(mc.cost_eur_per_year) + 1), "cost_eur_per_year": mc.cost_eur_per_year,
        "dod": np.asarray(space.dod_options)[mc.dod_index], "charge_time_s": np.asarray(space.charge_time_s_options)[mc.time_index],
        "stations": [" ".join(s for s, b in zip(model.stations, row) if b) for row in mc.built[:10_000]]
        + [""] * max(0, len(mc.cost_eur_per_year) - 10_000),
    })
    top.to_parquet(out / "best_variants.parquet", index=False)
    print(lines[["line", "buses", "charging_stops", "battery_kwh", "power_kw", "c_rate", "battery_life_years", "cost_eur_per_year"]]
          .round(2).to_string(index=False))
    F.plot_sorted_costs(mc, out / "sorted_costs.png", exact_cost)
    F.plot_network_map(model, best, out / "network_map.png", dod=space.dod_options[d0], charge_time_s=space.charge_time_s_options[t0])
    F.plot_convergence([(f"seed {args.seed}", mc.best_so_far)], out / "convergence.png", exact_cost)
    # Figure 10: cost against DoD for the lines with the shortest and the longest stretch.
    li = lines.sort_values("max_gap_km")
    curves = []
    for _, row in li.iloc[[0, -1]].drop_duplicates("line").iterrows():
        line = next(ln for ln in net.lines if ln.name == row["line"])
        trip = net.consumption_kwh_per_km(line) * row["max_gap_km"]
        c = C.optimal_dod_curve(trip, space.charge_time_s_options[t0] / 3600, line.tour_time_h / row["charges_per_round_trip"],
                                n_buses=int(row["buses"]))
        curves.append((f"line {row['line']}: {row['max_gap_km']:.1f} km between charges", c))
    F.plot_dod_curves(curves, out / "dod_curves.png")
    (out / "summary.json").write_text(json.dumps(summary, indent=1, default=float))
    print(f"results -> {out}/ (summary.json, best_lines.csv, best_stations.csv, best_variants.parquet, "
          "sorted_costs.png, network_map.png, convergence.png, dod_curves.png, network.json)")
    return 0


def cmd_gtfs_inspect(args) -> int:
    """The report; exit 2 for a feed that cannot be read (its error only) or has errors (the report, then one line)."""
    from ebussim.gtfs import inspect_feed

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the report lists every problem itself
        report = inspect_feed(args.feed)
    err = report.error()
    if not report.readable:
        raise err
    print(report.to_text(max_routes=args.max_routes, max_problems=args.max_problems))
    if err is not None:
        raise err
    return 0


def cmd_gtfs_build(args) -> int:
    from ebussim.schedule.build import build_gtfs_scenario

    depot = None
    if args.depot:
        try:
            lat, lon = (float(x) for x in args.depot.split(","))
        except ValueError:
            raise EbussimError(f"--depot {args.depot!r}: give LAT,LON in degrees, e.g. 39.4667,-87.4139") from None
        depot = (lon, lat)
    tls = None
    if args.tls:
        try:
            tls = [(float(p.split(",")[1]), float(p.split(",")[0])) for p in args.tls.split(";") if p.strip()]
        except (ValueError, IndexError):
            raise EbussimError(f"--tls {args.tls!r}: give LAT,LON;LAT,LON;... of the junctions to signalise") from None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        scen, nb = build_gtfs_scenario(
            args.feed, args.date, args.out, routes=args.routes, osm=args.osm, dem=args.dem, depot_lonlat=depot,
            traffic=args.traffic, seed=args.seed, min_layover_s=args.min_layover_s, max_deadhead_m=args.max_deadhead_m,
            vehicle=args.vehicle, lanes=args.lanes, speed_kmh=args.speed_kmh, tls_lonlat=tls, name=args.name,
        )
    shown = 0
    for w in caught:
        if shown < 12:
            print(f"warning: {w.message}", file=sys.stderr)
        shown += 1
    if shown > 12:
        print(f"warning: ... and {shown - 12} more (see network/ build notes)", file=sys.stderr)
    print(f"network: {nb.n_nodes} junctions, {nb.n_edges} edges, {nb.length_stats['total_m'] / 1000:.1f} km of road "
          f"({'OSM ' + str(args.osm) if args.osm else 'from the GTFS shapes'}; elevation: {nb.elevation})")
    ok = nb.trips[nb.trips["status"] == "ok"]
    if len(ok):
        print(f"trips mapped: {len(ok)} of {len(nb.trips)} patterns; route / shape length "
              f"{ok['length_ratio'].min():.3f} .. {ok['length_ratio'].max():.3f}")
    buses = scen.blocks["bus"].nunique()
    extra = f" as {len(scen.blocks)} SUMO vehicles (deadheads without a road)" if len(scen.blocks) > buses else ""
    print(f"{args.date}: {len(scen.trips)} trips in {buses} buses{extra}; {len(scen.stops)} bus stops")
    print(scen.fleet.rename(columns={"blocks": "buses"}).to_string(index=False))
    print(f"\nscenario -> {scen.folder}/  (sumo -c {scen.sumocfg.name}; sumo-gui opens it as is)")
    if args.run:
        from ebussim.schedule.scenario import stops_reached
        from ebussim.simulation.session import run_day

        day = run_day(scen.sumocfg, progress=True)
        r = stops_reached(scen.folder)
        print(f"whole day in libsumo: {int(r['stops_reached'].sum())} of {int(r['stops'].sum())} stops reached, "
              f"{(r['stops_reached'] < r['stops']).sum()} trips short; {day.teleports} teleports; "
              f"{day.steps:,} steps in {day.wall_s:.1f} s")
    return 0


def cmd_simulate(args) -> int:
    """A whole day in traffic with the energy plugin, charging, tables and the SOC figures."""
    from ebussim.day import simulate_day
    from ebussim.report.day_figure import write_soc_figures
    from ebussim.simulation.coupled import read_series

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = simulate_day(args.scenario, args.out, chargers=args.chargers, traffic=args.traffic, traffic_seed=args.traffic_seed,
                         vehicle_id=args.vehicle, soc_start=args.soc_start, reserve_soc=args.reserve_soc, seed=args.seed,
                         ambient_c=args.ambient_c, progress=not args.quiet, end_s=args.end_s)
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    s = r.summary
    figs = []
    if not args.no_figures:
        series = read_series(r.folder)
        figs = write_soc_figures(series, Path(r.folder) / "figures", trips=r.trips, overnight=r.overnight_soc,
                                 reserve_soc=args.reserve_soc, stranded=r.stranded if len(r.stranded) else None)
    print(f"{s['buses']} buses, {s['trips_complete']} of {s['trips']} trips complete, {s['steps']:,} steps "
          f"in {s['wall_s']:.1f} s (energy plugin {s['plugin_s']:.1f} s); traffic: {s['traffic']}; {s['teleports']} teleports")
    print(f"revenue trips: {s['revenue_km']:.1f} km, {s['revenue_kwh']:.1f} kWh, {s['revenue_kwh_per_km']:.3f} kWh/km; "
          f"regen share of braking {100 * s['regen_share']:.0f} %; mean delay at the last stop {s['mean_delay_s']:.0f} s")
    if s["revenue_unmet_kwh"] > 0:
        print(f"empty batteries: {s['revenue_unmet_kwh']:.1f} kWh more were needed on revenue trips "
              f"({(s['revenue_kwh'] + s['revenue_unmet_kwh']) / s['revenue_km']:.3f} kWh/km with them)")
    print(f"min SOC {100 * s['soc_min']:.1f} %; {s['stranded']} stranded below {100 * s['reserve_soc']:.0f} %; "
          f"opportunity charging {s['opportunity_kwh']:.1f} kWh; overnight {s['overnight_kwh']:.1f} kWh, "
          f"longest {s['overnight_h_max']:.2f} h")
    cols = ["bus", "trips", "distance_km", "energy_kwh", "kwh_per_km", "charged_kwh", "soc_min", "soc_end", "stranded",
            "overnight_h"]
    print(r.blocks[[c for c in cols if c in r.blocks]].to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    print(r.chargers[["charger", "power_kw", "points", "sessions", "energy_dc_kwh", "plugged_h", "buses_waited",
                      "left_uncharged"]].to_string(index=False, float_format=lambda x: f"{x:.2f}"))
    print(f"\ntables, series and summary.json -> {r.folder}/" + (f"; {len(figs)} SOC figures in figures/" if figs else ""))
    return 0


def cmd_demo(args) -> int:
    """The Table 2 bus, fully loaded, on the standard bus cycles; then the case study's day in SUMO."""
    import pandas as pd

    from ebussim.cycle import run_cycle
    from ebussim.trace import load_cycle
    from ebussim.vehicle import get_vehicle

    vehicle = get_vehicle("solaris_urbino12_platon")
    rows = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for name in ("SORT1", "SORT2", "SORT3", "MANHATTAN", "OCC", "VECTO_URBAN_13M"):
            s = run_cycle(load_cycle(name), vehicle).summary
            rows.append(
                {
                    "cycle": name, "km": round(s.distance_km, 3), "kWh": round(s.energy_kwh, 3),
                    "kWh/km": round(s.kwh_per_km, 3), "regen %": round(100 * s.regen_share_of_braking, 1),
                    "min SOC %": round(100 * s.min_soc, 2), "KI 1/km": round(s.kinetic_intensity_per_km, 3),
                }
            )
    print(f"{vehicle.name}, fully loaded ({vehicle.mass_kg():,.0f} kg), 20 degC, start SOC 90 %\n")
    print(pd.DataFrame(rows).to_string(index=False))
    print("\nReference (PLATON D4.2, 5.7): 1.18 kWh/km; published 12 m e-buses: 1.0-1.35 kWh/km.")
    if not args.no_day:
        _demo_day(args.out)
    print("Next: `ebussim cycle SORT2 --vehicle solaris_urbino12_platon --out sort2.parquet`, "
          "`ebussim simulate sumo_networks/terre_haute_shapes --out th/`")
    return 0


def _demo_day(out) -> None:
    """The reference case study's whole day in SUMO, next to the reference's results."""
    import tempfile

    from ebussim.day.reference import CASE_STUDY, run_case_study

    if not (CASE_STUDY / "scenario.sumocfg").is_file():
        print(f"\n(the case-study scenario is in the source tree's sumo_networks/, not found at {CASE_STUDY}; "
              "install with `pip install -e .` from a checkout to run it)")
        return
    print("\nThe reference case study's full day in SUMO (sumo_networks/platon_case_study: 5 buses, "
          "18 round trips each, 120 kW at terminal 1, 30 kW overnight):")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(out) if out else Path(tmp) / "case_study"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            table, r = run_case_study(folder)
        if out:
            from ebussim.report.day_figure import write_soc_figures
            from ebussim.simulation.coupled import read_series

            write_soc_figures(read_series(folder), folder / "figures", trips=r.trips, overnight=r.overnight_soc)
    s = r.summary
    print(f"{s['trips_complete']} of {s['trips']} trips, {s['revenue_km']:.0f} km, {s['stranded']} stranded; "
          f"{s['steps']:,} SUMO steps with the energy core on every bus in {s['wall_s']:.1f} s")
    print(table.to_string(float_format=lambda x: f"{x:.3f}"))
    if out:
        print(f"tables, series and SOC figures (the reference's Figure 6) -> {out}/")


def _add_run_options(p) -> None:
    """Options shared by the commands that run one vehicle on one trace."""
    p.add_argument("--vehicle", required=True, help="vehicle id (see `ebussim vehicles`)")
    p.add_argument("--vehicle-file", action="append", metavar="CSV", help="add vehicles from a CSV")
    p.add_argument("--column", help="speed column of a trace file with several")
    p.add_argument("--passengers", type=float, default=None, help="passengers on board (default: fully loaded)")
    p.add_argument("--ambient-c", type=float, default=20.0, help="ambient temperature for HVAC [degC] (default 20)")
    p.add_argument("--headwind-mps", type=float, default=0.0, help="constant headwind [m/s] (default 0)")
    p.add_argument("--soc-start", type=float, default=0.9, help="initial state of charge (default 0.9)")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="ebussim", description="Electric bus energy, battery and charging simulation")
    p.add_argument("--version", action="version", version=f"ebussim {__import__('ebussim').__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    d = sub.add_parser("demo", help="run the shipped examples: the reference bus on the standard cycles and "
                                    "the reference case study's full day in SUMO")
    d.add_argument("--out", help="keep the case-study day's tables, series and SOC figures here")
    d.add_argument("--no-day", action="store_true", help="the cycles only, no SUMO run")
    d.set_defaults(func=cmd_demo)

    v = sub.add_parser("vehicles", help="list the vehicle catalogue")
    v.add_argument("--show", metavar="ID", help="every parameter of one vehicle with its source")
    v.add_argument("--vehicle-file", action="append", metavar="CSV", help="add vehicles from a CSV (vehicle,parameter,value,unit,source)")
    v.set_defaults(func=cmd_vehicles)

    c = sub.add_parser("cycle", help="energy of a vehicle on a speed trace")
    c.add_argument("trace", help="a shipped cycle (SORT1..3, MANHATTAN, OCC, VECTO_URBAN_13M, ...), a CSV file, or FILE:COLUMN")
    _add_run_options(c)
    c.add_argument("--speed-dependent-rolling", action="store_true", help="rolling resistance from eq. 1.2 instead of constant")
    c.add_argument("--out", help="write the per-step table (.parquet or .csv) and a summary CSV beside it")
    c.add_argument("--plot", metavar="PNG", help="write a figure: speed, power, battery current, SOC")
    c.set_defaults(func=cmd_cycle)

    dr = sub.add_parser("drive", help="drive a speed trace or GPS track with the PI driver model, then its energy")
    dr.add_argument("trace", help="a shipped cycle, a trace CSV, a GPX file or a CSV with time, lat, lon [, elevation]")
    _add_run_options(dr)
    dr.add_argument("--kp", type=float, default=0.15, help="proportional gain [1 per m/s] (default 0.15, the reference's)")
    dr.add_argument("--ki", type=float, default=0.01, help="integral gain [1 per m] (default 0.01, the reference's)")
    dr.add_argument("--no-feedforward", action="store_true", help="the reference's pure PI, without the anticipating pedal")
    dr.add_argument("--brake-decel-mps2", type=float, default=1.0, help="full-brake deceleration (default 1.0, SORT comfort)")
    dr.add_argument("--dt", type=float, default=None, help="step length [s] (default: the trace's; GPS tracks 1 s)")
    dr.add_argument("--elevation", metavar="CSV", help="GPS tracks: elevation from a CSV of lat,lon,elevation_m points")
    dr.add_argument("--out", help="write the per-step table (.parquet or .csv) and a summary CSV beside it")
    dr.add_argument("--plot", metavar="PNG", help="the reference's Figure 5: speeds, omega and torque, current, SOC")
    dr.set_defaults(func=cmd_drive)

    pr = sub.add_parser("profile", help="synthetic desired-speed profile of a GTFS trip from its timetable")
    pr.add_argument("feed", help="GTFS feed: a .zip or a folder of .txt files")
    pr.add_argument("--trip", required=True, help="trip_id")
    pr.add_argument("--max-speed-kmh", type=float, default=50.0, help="speed limit on the route (default 50)")
    pr.add_argument("--accel-mps2", type=float, default=1.0, help="comfort acceleration (default 1.0)")
    pr.add_argument("--decel-mps2", type=float, default=1.0, help="comfort deceleration (default 1.0)")
    pr.add_argument("--dwell-s", type=float, default=20.0, help="dwell where the timetable gives none (default 20)")
    pr.add_argument("--extra-stops-per-km", type=float, default=0.0, help="random extra stops (signals, congestion) per km")
    pr.add_argument("--extra-stop-s", type=float, default=15.0, help="mean duration of an extra stop [s] (default 15)")
    pr.add_argument("--seed", type=int, default=0, help="seed of the extra stops (default 0)")
    pr.add_argument("--vehicle", help="also drive the profile with this vehicle and report its energy")
    pr.add_argument("--vehicle-file", action="append", metavar="CSV", help="add vehicles from a CSV")
    pr.add_argument("--out", help="write the profile as a trace (.csv or .parquet)")
    pr.add_argument("--plot", metavar="PNG", help="figure of the profile (with --vehicle: the drive's four panels)")
    pr.set_defaults(func=cmd_profile)

    op = sub.add_parser("optimise", help="cheapest charging infrastructure: Monte-Carlo search and exact optimum")
    op.add_argument("network", help="virtual[:SEED] (a Figure 13-like grid), a network .json, or a GTFS feed (.zip or folder)")
    op.add_argument("--out", required=True, help="folder for tables, figures and summary.json")
    op.add_argument("--variants", type=int, default=1_000_000, help="Monte-Carlo variants (default 1,000,000)")
    op.add_argument("--seed", type=int, default=0, help="random seed (default 0); same seed, same result")
    op.add_argument("--chunk", type=int, default=100_000, help="variants per chunk (default 100,000)")
    op.add_argument("--workers", type=int, default=None, help="local processes (default: all CPUs; 1 = this process)")
    op.add_argument("--scheduler", help="Dask scheduler address (tcp://host:8786): run the chunks on that cluster")
    op.add_argument("--exact", action="store_true", help="also solve the exact optimum (MILP with HiGHS) and report the gap")
    op.add_argument("--exact-time-limit-s", type=float, default=120.0, help="time limit of each MILP (default 120 s)")
    op.add_argument("--vary", action="store_true", help="let variants choose DoD and charging time from a grid")
    op.add_argument("--dod", type=float, default=0.3, help="depth of discharge without --vary (default 0.3)")
    op.add_argument("--charge-time-s", type=float, default=300.0, help="charging time per stop without --vary (default 300)")
    op.add_argument("--max-pole-power-kw", type=float, default=600.0, help="largest pole power (default 600 kW)")
    op.add_argument("--max-battery-kwh", type=float, default=500.0, help="largest battery a bus can carry (default 500 kWh)")
    op.add_argument("--vehicle", help="consumption from this catalogue bus (default: the Table 2 bus; a .json keeps its own)")
    op.add_argument("--cycle", default="SORT2", help="cycle for the consumption (default SORT2)")
    op.add_argument("--no-mass-feedback", action="store_true", help="battery mass does not raise the consumption")
    op.add_argument("--routes", nargs="+", help="GTFS: only these route ids")
    op.add_argument("--quiet", action="store_true", help="no progress bar")
    op.set_defaults(func=cmd_optimise)

    gt = sub.add_parser("gtfs", help="GTFS feeds: inspect them, build SUMO scenarios from them")
    gsub = gt.add_subparsers(dest="gtfs_command", required=True)
    gi = gsub.add_parser("inspect", help="routes, service days, trips per day, shape coverage and every problem")
    gi.add_argument("feed", help="GTFS feed: a .zip or a folder of .txt files")
    gi.add_argument("--max-routes", type=int, default=40, help="routes listed (default 40)")
    gi.add_argument("--max-problems", type=int, default=25, help="problems listed (default 25)")
    gi.set_defaults(func=cmd_gtfs_inspect)
    gb = gsub.add_parser("build", help="a SUMO scenario for one service day: network, bus stops, buses in blocks, traffic")
    gb.add_argument("feed", help="GTFS feed: a .zip or a folder of .txt files")
    gb.add_argument("--date", required=True, help="service day, YYYY-MM-DD")
    gb.add_argument("--out", required=True, help="scenario folder")
    gb.add_argument("--routes", nargs="+", help="only these route ids (or short names)")
    gb.add_argument("--osm", help="OpenStreetMap extract (.osm.xml[.gz]) to build the network from, instead of the shapes")
    gb.add_argument("--dem", help="elevation: a GeoTIFF, a CSV of lat,lon,elevation_m points or a GPX track (default: flat, with a notice)")
    gb.add_argument("--depot", help="depot location LAT,LON (default: each bus starts at its first terminal)")
    gb.add_argument("--traffic", default="none", help="background traffic: none, light, heavy or vehicles per hour (default none)")
    gb.add_argument("--seed", type=int, default=0, help="seed of the background traffic (default 0)")
    gb.add_argument("--min-layover-s", type=float, default=300.0, help="shortest layover between two trips of a bus (default 300)")
    gb.add_argument("--max-deadhead-m", type=float, default=1000.0,
                    help="a bus may start its next trip at another stop this close to where it ended (default 1000 m)")
    gb.add_argument("--name", default="scenario", help="file name stem (default scenario)")
    gb.add_argument("--lanes", type=int, default=1, help="networks from shapes: lanes per direction (default 1)")
    gb.add_argument("--speed-kmh", type=float, default=50.0, help="networks from shapes: speed limit (default 50)")
    gb.add_argument("--tls", help="networks from shapes: signalised junctions LAT,LON;LAT,LON (default: junctions of 4+ arms)")
    gb.add_argument("--vehicle", default="solaris_urbino12_platon", help="catalogue bus of the fleet (default: the Table 2 bus)")
    gb.add_argument("--run", action="store_true", help="then run the day in libsumo and count the stops reached and teleports")
    gb.set_defaults(func=cmd_gtfs_build)

    sm = sub.add_parser("simulate", help="a whole day in SUMO traffic: energy every step, charging, stranded buses, tables")
    sm.add_argument("scenario", help="scenario folder of `ebussim gtfs build` (or its .sumocfg)")
    sm.add_argument("--out", required=True, help="folder for the series (Parquet), tables, summary.json and figures")
    sm.add_argument("--traffic", help="background traffic: none, light, heavy or vehicles per hour (default: as built)")
    sm.add_argument("--traffic-seed", type=int, default=None, help="seed of regenerated traffic (default: --seed)")
    sm.add_argument("--chargers", metavar="JSON", help="chargers at stops and the depot (default: none at stops; "
                    "a 50 kW depot point per bus)")
    sm.add_argument("--vehicle", help="catalogue bus for every bus (default: the scenario's vType)")
    sm.add_argument("--soc-start", type=float, default=1.0, help="SOC at pull-out (default 1.0)")
    sm.add_argument("--reserve-soc", type=float, default=0.2, help="a bus below this SOC is reported stranded (default 0.2)")
    sm.add_argument("--ambient-c", type=float, default=20.0, help="ambient temperature for HVAC [degC] (default 20)")
    sm.add_argument("--seed", type=int, default=42, help="SUMO's random seed (default 42); same seed, same result")
    sm.add_argument("--end-s", type=float, default=None, help="stop at this simulation time [s] (default: all buses home)")
    sm.add_argument("--no-figures", action="store_true", help="skip the SOC-over-the-day PNGs")
    sm.add_argument("--quiet", action="store_true", help="no progress bar")
    sm.set_defaults(func=cmd_simulate)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except EbussimError as e:
        print(f"ebussim: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
