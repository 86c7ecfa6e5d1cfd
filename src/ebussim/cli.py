"""Command line: ``ebussim demo | examples | vehicles | cycle | drive | profile | optimise | gtfs``.

The argparse Namespace stops here: commands call the library with plain arguments.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import errno
import gc
import math
import os
import re
import sys
import time
import traceback
import warnings
from pathlib import Path

from ebussim.errors import EbussimError, InternalError, ParameterError, RunStopped

#: Seeds are whole numbers SUMO (a C int) and numpy both take.
MAX_SEED = 2**31 - 1


class _Parser(argparse.ArgumentParser):
    """argparse with its usage errors on one line, like every other error of the command line."""

    def error(self, message):
        self.exit(2, f"ebussim: error: {message} (see `{self.prog} --help`)\n")


def _number(lo=None, hi=None, *, lo_open=False, hi_open=False, integer=False, unit=""):
    """An argparse type: a finite number (a whole one with ``integer``) in the range given.

    The error names the value and the range; argparse adds the option's name.
    """
    def fmt(x):
        return str(int(x)) if float(x).is_integer() else f"{x:g}"

    left = "(" if lo_open else "["
    right = ")" if hi_open else "]"
    if lo is not None and hi is not None:
        span = f"{left}{fmt(lo)}, {fmt(hi)}{right}"
    elif lo is not None:
        span = f"{'>' if lo_open else '>='} {fmt(lo)}"
    else:
        span = f"{'<' if hi_open else '<='} {fmt(hi)}"
    kind = "a whole number" if integer else "a number"

    def parse(text):
        try:
            x = int(text) if integer else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {kind}; give {kind} {span}{unit}") from None
        ok = math.isfinite(x)
        ok = ok and (lo is None or (x > lo if lo_open else x >= lo)) and (hi is None or (x < hi if hi_open else x <= hi))
        if not ok:
            raise argparse.ArgumentTypeError(f"{text} is out of range; give {kind} {span}{unit}")
        return x

    parse.__name__ = "whole number" if integer else "number"
    return parse


def _passengers(hi=None):
    """An argparse type for ``--passengers``: a number of passengers >= 0 (at most ``hi``) or ``full``."""
    number = _number(0, hi)

    def parse(text):
        if text.strip().lower() == "full":
            return "full"
        try:
            return number(text)
        except argparse.ArgumentTypeError as e:
            raise argparse.ArgumentTypeError(f"{e}, or 'full' (the reference's fully loaded bus)") from None

    parse.__name__ = "passengers"
    return parse


def _checked(check):
    """An argparse type from a library check ``check(float) -> None`` that raises ParameterError."""

    def parse(text):
        try:
            x = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
        try:
            check(x)
        except ParameterError as e:
            raise argparse.ArgumentTypeError(str(e)) from None
        return x

    return parse


def _soc_start(x):
    from ebussim.cycle import check_operating_point

    check_operating_point(soc_start=x)


def _ambient_c(x):
    from ebussim.cycle import check_operating_point

    check_operating_point(ambient_c=x)


def _ambient_day(text):
    """--ambient-c of a day: one temperature, or an hourly profile from a CSV file hour,ambient_c."""
    from ebussim.day.config import ambient_value

    try:
        return ambient_value(text)
    except ParameterError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def _headwind(x):
    from ebussim.cycle import check_operating_point

    check_operating_point(headwind_mps=x)


_SEED = _number(0, MAX_SEED, integer=True)


def _lat_lon(option: str, text: str) -> tuple[float, float]:
    """``LAT,LON`` in WGS84 degrees -> ``(lon, lat)``, range-checked."""
    example = "e.g. 39.4667,-87.4139 or -16.92,145.78"
    parts = text.split(",")
    try:
        lat, lon = (float(x) for x in parts)
    except ValueError:
        raise ParameterError(f"{option} {text!r}: give LAT,LON in degrees, {example}") from None
    if not (math.isfinite(lat) and -90 <= lat <= 90):
        swapped = " (latitude comes first: did you mean {lon:g},{lat:g}?)" if -90 <= lon <= 90 and -180 <= lat <= 180 else ""
        raise ParameterError(f"{option} {text!r}: latitude {lat:g} is outside [-90, 90]{swapped.format(lon=lon, lat=lat)}; "
                             f"give LAT,LON in degrees, {example}")
    if not (math.isfinite(lon) and -180 <= lon <= 180):
        raise ParameterError(f"{option} {text!r}: longitude {lon:g} is outside [-180, 180]; give LAT,LON in degrees, {example}")
    return lon, lat


# --- output paths: checked before any computing starts ------------------------------------


def _check_writable(option: str, target: Path, folder: Path) -> None:
    """The nearest existing folder of ``folder`` (itself or an ancestor) must take new files."""
    near = folder
    while not near.exists() and near != near.parent:
        near = near.parent
    if near.exists() and not near.is_dir():
        raise ParameterError(f"{option} {target}: {near} is a file, not a folder; choose a path in a folder")
    try:
        import tempfile  # here, not at the top: with shutil, bz2 and lzma it is 5 ms of every command's start

        with tempfile.NamedTemporaryFile(dir=near, prefix=".ebussim-write-test-"):
            pass
    except OSError as e:
        raise ParameterError(
            f"{option} {target}: cannot write in {near} ({e.strerror or e}); choose a folder you can write"
        ) from None


def _check_out_file(option: str, path, suffixes=(".parquet", ".csv"), what="file") -> Path:
    """An output file: the right suffix, not an existing folder, in a folder that can be written."""
    p = Path(path)
    if suffixes and p.suffix.lower() not in suffixes:
        raise ParameterError(f"{option} {p}: use a {' or '.join(suffixes)} file name for the {what}")
    if p.is_dir():
        raise ParameterError(f"{option} {p}: is a folder; give a file name, e.g. {p / ('out' + (suffixes or ('.png',))[0])}")
    if p.exists() and not os.access(p, os.W_OK):
        raise ParameterError(f"{option} {p}: exists and cannot be overwritten (permission denied); choose another name")
    _check_writable(option, p, p.parent)
    return p


def _not_an_input(option: str, out: Path, inputs, given=None) -> None:
    """Refuse an output that would overwrite one of the command's own input files."""
    for name in inputs:
        if name and Path(name).exists() and out.resolve() == Path(name).resolve():
            what = f"{given}: its summary {out}" if given else f"{out}:"
            raise ParameterError(f"{option} {what} is the input {name} itself; writing would overwrite it: give another name")


def _check_out_folder(option: str, path) -> Path:
    """An output folder: not an existing file, and writable (or creatable where it will be)."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise ParameterError(f"{option} {p}: is a file, not a folder; give a folder (it is created if missing)")
    _check_writable(option, p, p)
    return p


def _check_osm(path) -> None:
    """An OSM extract must be XML or gzip: anything else would only fail inside netconvert, minutes later."""
    from ebussim.userfile import check_readable

    hint = "give an OpenStreetMap XML extract (.osm, .osm.xml, optionally .gz)"
    p = check_readable(path, "OSM file", ParameterError, hint)
    with open(p, "rb") as f:
        head = f.read(512)
    if not head.strip():
        raise ParameterError(f"--osm {p}: empty file; {hint}")
    if head[:2] == b"\x1f\x8b" or head.lstrip(b"\xef\xbb\xbf \t\r\n").startswith(b"<"):
        return
    pbf = " (a .pbf: convert it with `osmium cat FILE.osm.pbf -o FILE.osm.gz`)" if b"OSMHeader" in head else ""
    raise ParameterError(f"--osm {p}: not OSM XML (it starts neither with '<' nor as gzip){pbf}; {hint}")


#: A Dask scheduler address: [tcp://]host:port (tls://, ws://, ucx://... alike; host may be [IPv6]).
_SCHEDULER = re.compile(r"^([a-z][a-z0-9+]*://)?(\[[0-9a-fA-F:.]+\]|[^\s:/\[\]]+):\d{1,5}$")


#: A Dask LocalCluster started for the runs (ebussim.day.batch.local_workers checks N): local or local:N.
_LOCAL_CLUSTER = re.compile(r"^local(:\d+)?$")


#: A scenario's file name stem: it names files inside --out, so no folders and no leading dot.
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


def _check_outputs_spare_inputs(args, inputs) -> None:
    """--out (and the summary CSV beside it) and --plot of a one-trace command are none of its inputs."""
    if args.out:
        out = Path(args.out)
        _not_an_input("--out", out, inputs)
        _not_an_input("--out", out.with_name(out.stem + "_summary.csv"), inputs, given=out)
    if args.plot:
        _not_an_input("--plot", Path(args.plot), inputs)


def _check_vehicle(vehicle_id, vehicle_files=()):
    """Resolve a vehicle early, so an unknown id is named before anything runs."""
    if vehicle_id:
        from ebussim.vehicle import get_vehicle

        return get_vehicle(vehicle_id, vehicle_files or ())
    return None


def _fmt_summary(s) -> str:
    rows = [
        ("cycle", s["cycle"], ""),
        ("vehicle", s["vehicle"], ""),
        ("mass", f"{s['mass_kg']:,.0f}", "kg"),
        ("duration", f"{s['duration_s']:,.0f}", "s"),
        ("distance", f"{s['distance_km']:.3f}", "km"),
        ("chemical energy (out of the cells)", f"{s['chemical_energy_kwh']:.3f}", "kWh"),
        ("consumption, chemical", f"{s['chemical_kwh_per_km']:.3f}", "kWh/km"),
        ("terminal energy (at the battery terminals)", f"{s['terminal_energy_kwh']:.3f}", "kWh"),
        ("consumption, terminal", f"{s['terminal_kwh_per_km']:.3f}", "kWh/km"),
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
    from ebussim.trace import resolve_trace
    from ebussim.vehicle import get_vehicle

    out = _check_out_file("--out", args.out, what="per-step table") if args.out else None
    if args.plot:
        _check_out_file("--plot", args.plot, suffixes=(), what="figure")
    _check_outputs_spare_inputs(args, [args.trace, *(args.vehicle_file or ())])
    vehicle = get_vehicle(args.vehicle, args.vehicle_file or ())
    trace = resolve_trace(args.trace, column=args.column)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = run_cycle(
            trace, vehicle, passengers=args.passengers, ambient_c=args.ambient_c,
            headwind_mps=args.headwind_mps, soc_start=args.soc_start, speed_dependent_rolling=args.speed_dependent_rolling,
        )
    print(_fmt_summary(result.summary_values))  # the totals as a dict: no pandas unless a table is written
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    if out:
        with _writing(out):
            summary_path = result.write(out)
        print(f"\nper-step table ({len(result.columns['time_s'])} rows) -> {out}; summary -> {summary_path}")
    if args.plot:
        from ebussim.report.cycle_figure import plot_cycle

        with _writing(args.plot):
            print(f"figure -> {plot_cycle(result, args.plot)}")
    return 0


def _is_gps(path: str) -> bool:
    """A .gpx file, or a CSV whose header has latitude and longitude columns."""
    p = Path(path)
    if p.suffix.lower() == ".gpx":
        return True
    if p.suffix.lower() != ".csv" or not p.is_file():
        return False
    try:
        with open(p, encoding="utf-8-sig") as f:
            header = {h.strip().lower() for h in f.readline().split(",")}
    except (OSError, UnicodeDecodeError):
        return False  # not readable as text: the trace reader names the problem
    return bool(header & {"lat", "latitude"}) and bool(header & {"lon", "lng", "longitude"})


@contextlib.contextmanager
def _writing(path):
    """Name ``path`` in an OSError that does not (pyarrow's and matplotlib's often do not), so
    the user sees which output failed, not an internal error."""
    try:
        yield
    except OSError as e:
        if e.filename is None:
            raise OSError(e.errno, e.strerror or str(e), str(path)) from e
        raise


def _write_table(df, out: Path, what: str) -> None:
    with _writing(out):
        out.parent.mkdir(parents=True, exist_ok=True)
        if out.suffix.lower() == ".parquet":
            df.to_parquet(out, index=False)
        elif out.suffix.lower() == ".csv":
            df.to_csv(out, index=False)
        else:
            raise EbussimError(f"--out {out}: use a .parquet or .csv file name for the {what}")


def cmd_drive(args) -> int:
    from ebussim.driver import DriverSettings, drive_trace
    from ebussim.trace import resolve_trace
    from ebussim.vehicle import get_vehicle

    out = _check_out_file("--out", args.out, what="per-step table") if args.out else None
    if args.plot:
        _check_out_file("--plot", args.plot, suffixes=(), what="figure")
    _check_outputs_spare_inputs(args, [args.trace, args.elevation, *(args.vehicle_file or ())])
    vehicle = get_vehicle(args.vehicle, args.vehicle_file or ())
    is_gps = _is_gps(args.trace)
    if args.elevation and not is_gps:
        raise ParameterError(f"--elevation {args.elevation}: only GPS tracks (.gpx, or a CSV with lat and lon) take it; "
                             "a speed trace carries its own elevation_m or grade column")
    settings = DriverSettings(kp=args.kp, ki=args.ki, feedforward=not args.no_feedforward, brake_decel_mps2=args.brake_decel_mps2)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        gps = None
        if is_gps:
            from ebussim.gps import read_track

            gps = read_track(args.trace, elevation=args.elevation)
            trace = gps.to_trace(dt_s=args.dt or 1.0)
            label = "GPS"
        else:
            trace = resolve_trace(args.trace, column=args.column)
            label = "planned"
        result = drive_trace(
            trace, vehicle, passengers=args.passengers, ambient_c=args.ambient_c, headwind_mps=args.headwind_mps,
            soc_start=args.soc_start, settings=settings, dt_s=args.dt if gps is None else None,
        )
    s = result.summary
    print(_fmt_summary(s))
    print(f"{'desired distance':<27}  {s['desired_distance_km']:>16.3f} km")
    print(f"{'RMS / max speed error':<27}  {s['rms_speed_error_mps']:>7.3f} / {s['max_speed_error_mps']:.2f} m/s")
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    if out:
        _write_table(result.steps, out, "per-step table")
        summary_path = out.with_name(out.stem + "_summary.csv")
        s.to_frame("value").to_csv(summary_path)
        print(f"\nper-step table ({len(result.steps)} rows) -> {out}; summary -> {summary_path}")
    if args.plot:
        from ebussim.report.drive_figure import plot_drive, plot_speed_comparison

        with _writing(args.plot):
            print(f"figure -> {plot_drive(result, args.plot, planned_label=label)}")
        if gps is not None:
            st = result.steps
            cmp_path = Path(args.plot).with_name(Path(args.plot).stem + "_speed.png")
            with _writing(cmp_path):
                plot_speed_comparison(st["time_s"], st["desired_speed_mps"], st["speed_mps"], cmp_path, reference_label="GPS")
            print(f"figure -> {cmp_path}")
    return 0


def cmd_profile(args) -> int:
    from ebussim.gtfs import read_feed
    from ebussim.profile import CruiseSpread, ExtraStops, trip_profile

    out = _check_out_file("--out", args.out, what="profile") if args.out else None
    if args.plot:
        _check_out_file("--plot", args.plot, suffixes=(), what="figure")
    _check_outputs_spare_inputs(args, [args.feed, *(args.vehicle_file or ())])
    _check_vehicle(args.vehicle, args.vehicle_file)
    if args.vehicle_file and not args.vehicle:
        from ebussim.vehicle import load_catalogue

        load_catalogue(args.vehicle_file)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        feed = read_feed(args.feed)
        extra = None
        if args.extra_stops_per_km:
            extra = ExtraStops(rate_per_km=args.extra_stops_per_km, mean_duration_s=args.extra_stop_s, seed=args.seed)
        spread = CruiseSpread(sigma=args.cruise_spread, seed=args.seed) if args.cruise_spread else None
        prof = trip_profile(
            feed, args.trip, max_speed_mps=args.max_speed_kmh / 3.6, accel_mps2=args.accel_mps2, decel_mps2=args.decel_mps2,
            default_dwell_s=args.dwell_s, extra_stops=extra, min_cruise_speed_mps=args.min_cruise_kmh / 3.6,
            cruise_spread=spread,
        )
    print(f"trip {args.trip}: {len(prof.stop_distance_m)} stops, {prof.length_km:.3f} km, scheduled {prof.scheduled_s / 60:.1f} min, "
          f"profile {prof.duration_s / 60:.1f} min ({100 * prof.duration_vs_schedule:+.1f} %)")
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
    if out:
        import pandas as pd

        _write_table(pd.DataFrame({"time_s": trace.time_s, "speed_mps": trace.speed_mps, "distance_m": prof.distance_m}), out, "profile")
        print(f"profile ({len(trace.time_s)} samples) -> {out}; drive it with `ebussim drive {out} --vehicle ...`")
    if args.vehicle:
        from ebussim.driver import drive_trace
        from ebussim.vehicle import get_vehicle

        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            result = drive_trace(trace, get_vehicle(args.vehicle, args.vehicle_file or ()), ambient_c=args.ambient_c,
                                 passengers=args.passengers)
        s = result.summary
        print(f"{args.vehicle}: {s['chemical_energy_kwh']:.2f} kWh, {s['chemical_kwh_per_km']:.3f} kWh/km chemical, RMS speed error "
              f"{s['rms_speed_error_mps']:.2f} m/s, SOC {100 * s['soc_start']:.1f} -> {100 * s['soc_end']:.1f} %")
        for w in caught:
            print(f"warning: {w.message}", file=sys.stderr)
        if args.plot:
            from ebussim.report.drive_figure import plot_drive

            with _writing(args.plot):
                print(f"figure -> {plot_drive(result, args.plot, planned_label='timetable profile')}")
    elif args.plot:
        from ebussim.report.drive_figure import plot_profile

        with _writing(args.plot):
            plot_profile(prof, args.plot, args.trip)
        print(f"figure -> {args.plot}")
    return 0


def _optimise_settings(args):
    """``ebussim optimise``'s options as :class:`~ebussim.optimise.study.OptimiseSettings`."""
    from ebussim.optimise.study import OptimiseSettings

    return OptimiseSettings(
        variants=1_000_000 if args.variants is None else args.variants, seed=args.seed, chunk=args.chunk,
        workers=args.workers, scheduler=args.scheduler, exact=args.exact,
        exact_time_limit_s=120.0 if args.exact_time_limit_s is None else args.exact_time_limit_s, vary=args.vary, dod=args.dod,
        charge_time_s=args.charge_time_s, max_pole_power_kw=args.max_pole_power_kw, max_battery_kwh=args.max_battery_kwh,
        vehicle=args.vehicle, cycle=args.cycle, mass_feedback=not args.no_mass_feedback,
        routes=tuple(args.routes) if args.routes else None, progress=not args.quiet,
    )


def _print_optimise_stage(stage: str, r) -> None:
    """What ``ebussim optimise`` prints as each stage of the study ends (numbers from the study only)."""
    net, space, mc = r.network, r.space, r.mc
    if stage == "model":
        per_kwh = net.energy_kwh_per_km_per_kwh
        print(f"{net.name}: {len(net.lines)} lines, {r.model.n_stations} candidate stations, consumption {net.energy_kwh_per_km:.3f} kWh/km"
              f"{f' + {per_kwh * 1000:.2f} Wh/km per kWh of battery' if per_kwh else ''}; "
              f"DoD {list(space.dod_options)}, charging {list(space.charge_time_s_options)} s")
    elif stage == "montecarlo":
        print(f"Monte-Carlo: {mc.n_variants:,} variants in {mc.wall_s:.2f} s ({r.s_per_1e5_variants:.3f} s per 100,000), "
              f"{mc.n_feasible:,} feasible; seed {r.settings.seed}")
        for reason, n in mc.reason_counts.items():
            if n:
                print(f"  infeasible: {n:,} variants: {reason}")
        if r.feasible:
            print(f"best variant: {mc.best_cost_eur_per_year:,.0f} EUR/year, {int(r.best_built.sum())} stations "
                  f"{r.summary['mc_best_stations']}, DoD {r.best_dod:.0%}, {r.best_charge_time_s:.0f} s charging")
    elif stage == "exact":
        s = r.summary
        if s.get("exact_eur_per_year") is None:
            print(f"exact optimum (MILP, HiGHS): {s['exact_status']}: {s['exact_message']}")
            return
        proof = ("" if s["exact_proven_optimal"] else
                 f"; {s['exact_status']}: lower bound {s['exact_lower_bound_eur_per_year']:,.0f} EUR/year, "
                 f"gap {100 * s['exact_mip_gap']:.2f} %")
        print(f"exact optimum (MILP, HiGHS): {s['exact_eur_per_year']:,.0f} EUR/year, stations {s['exact_stations']}, "
              f"DoD {s['exact_dod']:.0%}, {s['exact_charge_time_s']:.0f} s ({s['exact_wall_s']:.1f} s){proof}; "
              f"Monte-Carlo best is {100 * s['mc_gap_to_exact']:.2f} % above it")


def cmd_optimise(args) -> int:
    from ebussim.optimise.study import RESULT_FILES, optimise_network
    from ebussim.report.optimise_figures import write_optimise_figures

    if _is_run_folder(args.network[0]):
        return cmd_optimise_day(args)
    _refuse_day_options(args)
    if len(args.network) > 1:
        raise ParameterError(f"optimise {' '.join(args.network)}: several inputs are run folders of `ebussim simulate` "
                             f"only; {args.network[0]} is none (no run.json): give one network, feed or .json")
    args.network = args.network[0]
    _check_vehicle(args.vehicle)
    if args.scheduler and not _SCHEDULER.match(args.scheduler):
        raise ParameterError(f"--scheduler {args.scheduler!r}: give a Dask scheduler address [PROTOCOL://]HOST:PORT, "
                             "e.g. tcp://10.0.0.5:8786")
    from ebussim.schedule.folder import is_scenario

    scenario = Path(args.network).is_dir() and is_scenario(args.network)
    if args.routes and (args.network.startswith("virtual") or args.network.lower().endswith(".json") or scenario):
        raise ParameterError(f"--routes {' '.join(args.routes)}: only a GTFS feed has route ids to choose from; "
                             f"{args.network} is taken whole")
    from ebussim.runfolder import RunFolder

    settings = _optimise_settings(args)
    rf = RunFolder.claim(args.out, "optimise", overwrite=args.overwrite)
    with rf.running():
        rf.write_record({"network": args.network, "settings": dataclasses.asdict(settings)})
        return _optimise(args, rf.path, settings)


def _optimise(args, out: Path, settings) -> int:
    from ebussim.optimise.study import RESULT_FILES, optimise_network
    from ebussim.report.optimise_figures import write_optimise_figures

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")  # every problem of the network, each once

        def flush():
            for w in caught:
                print(f"warning: {w.message}", file=sys.stderr)
            caught.clear()

        def report(stage, r):
            flush()
            _print_optimise_stage(stage, r)

        try:
            r = optimise_network(args.network, settings, out, on_stage=report)
        finally:
            flush()
    if not r.feasible:
        print("no feasible variant: raise --max-battery-kwh / --max-pole-power-kw, or --vary DoD and charging time")
        return 1
    print(r.lines[["line", "buses", "charging_stops", "battery_kwh", "power_kw", "c_rate", "battery_life_years",
                   "cost_eur_per_year"]].round(2).to_string(index=False))
    write_optimise_figures(r, out)
    print(f"results -> {out}/ ({', '.join(RESULT_FILES)})")
    return 0


# --- optimise RUN [RUN ...]: the closed loop on simulated days (ebussim.optimise.closed_loop) ---------------

#: Options of the per-line study only, with their defaults (given with a run folder they are refused).
_PER_LINE_OPTIONS = {"vary": False, "routes": None, "dod": 0.3, "charge_time_s": 300.0, "vehicle": None,
                     "cycle": "SORT2", "no_mass_feedback": False, "chunk": 100_000, "max_pole_power_kw": 600.0}
#: Options of the day-based path only (None: not given).
_DAY_OPTIONS = ("verify", "rounds", "seeds", "battery_kwh", "power_kw", "prices", "quantile", "no_exact")


def _is_run_folder(path: str) -> bool:
    """A folder with run.json or run_status.json: a run of ``simulate`` (read_run says if it is not one)."""
    p = Path(path)
    return p.is_dir() and ((p / "run.json").is_file() or (p / "run_status.json").is_file())


def _option(name: str) -> str:
    return "--" + name.replace("_", "-")


def _refuse_day_options(args) -> None:
    given = [_option(k) for k in _DAY_OPTIONS if getattr(args, k) not in (None, False)]
    if given:
        raise ParameterError(f"{', '.join(given)}: only with run folders of `ebussim simulate` (the day-based "
                             f"optimiser); {args.network[0]} is a network, feed or .json")


def _closed_loop_settings(args):
    """``ebussim optimise RUN``'s options as :class:`~ebussim.optimise.closed_loop.ClosedLoopSettings`."""
    from ebussim.optimise.closed_loop import ClosedLoopSettings

    d = ClosedLoopSettings()
    return ClosedLoopSettings(
        verify=d.verify if args.verify is None else args.verify, rounds=d.rounds if args.rounds is None else args.rounds,
        seeds=d.seeds if args.seeds is None else args.seeds,
        battery_kwh_options=tuple(args.battery_kwh) if args.battery_kwh else None,
        power_kw_options=tuple(args.power_kw) if args.power_kw else None, prices=args.prices,
        variants=args.variants, seed=args.seed, exact=False if args.no_exact else (True if args.exact else None),
        exact_time_limit_s=args.exact_time_limit_s, quantile=args.quantile,
        max_battery_kwh=None if args.max_battery_kwh == 500.0 else args.max_battery_kwh,
        workers=args.workers, scheduler=args.scheduler, progress=not args.quiet)


def _print_round(row: dict) -> None:
    """One line per round of the closed loop (numbers from the loop's rounds table only)."""
    head = f"round {row['round']}: model on {row['demand_runs']} day(s)"
    if row.get("buses_with_margin"):
        head += f", reserve margin on {row['buses_with_margin']} buses (up to {100 * row['margin_max']:.1f} pp)"
    if not row.get("verified"):
        print(f"{head}: {row['note']}")
        return
    below = row["cheapest_buses_below_reserve"]
    print(f"{head}: {row['verified']} plans simulated, {row['passing']} pass; cheapest {row['cheapest']} "
          f"{row['cheapest_cost_eur_per_year']:,.0f} EUR/year (investment {row['cheapest_investment_eur']:,.0f} EUR; "
          f"stations {row['cheapest_stations']}; battery {row['cheapest_battery_kwh']:g} kWh): "
          f"{below} buses below the reserve in traffic"
          + (f", shortfall {row['cheapest_shortfall_kwh']:.1f} kWh" if below else "")
          + f"; model min SOC error {row['cheapest_model_error_pp_mean_abs']:.2f} pp mean |e|, "
          f"{row['cheapest_model_error_pp_max']:+.2f} pp most optimistic")
    if not row["passing"]:
        print(f"  feedback: {row['note']}")


def cmd_optimise_day(args) -> int:
    """The closed loop on simulated days: plan, verify in traffic, feed back, report the answer."""
    from ebussim.optimise.closed_loop import RESULT_FILES, optimise_day

    given = [_option(k) for k, v in _PER_LINE_OPTIONS.items() if getattr(args, k) != v]
    if given:
        raise ParameterError(f"{', '.join(given)}: options of the per-line optimiser (a network, feed or .json); "
                             f"with run folders the model takes energies, dwells and blocks from the simulated days")
    if args.exact and args.no_exact:
        raise ParameterError("--exact and --no-exact: give one of them (default: the block model's, exact)")
    if args.scheduler and not _SCHEDULER.match(args.scheduler):
        raise ParameterError(f"--scheduler {args.scheduler!r}: give a Dask scheduler address [PROTOCOL://]HOST:PORT, "
                             "e.g. tcp://10.0.0.5:8786")
    settings = _closed_loop_settings(args)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")

        def on_round(row):
            for w in caught:
                print(f"warning: {w.message}", file=sys.stderr)
            caught.clear()
            _print_round(row)

        try:
            r = optimise_day(args.network, settings, args.out, overwrite=args.overwrite, on_round=on_round)
        finally:
            for w in caught:
                print(f"warning: {w.message}", file=sys.stderr)
    s = r.summary
    if r.answer is None:
        print(f"no plan passes in traffic after {s['rounds']} round(s): the failing blocks are in {r.out}/failing.csv")
        if r.failing is not None and len(r.failing) and "bus" in r.failing:
            cols = [c for c in ("bus", "sim_soc_min", "soc_min", "shortfall_kwh", "stranded_trip", "stop_id", "hint")
                    if c in r.failing]
            print(r.failing[cols].head(20).to_string(index=False, float_format=lambda x: f"{x:.3f}"))
        return 1
    a = s["answer"]
    print(f"answer: {a['plan']} (round {a['round']}): {a['n_stations']} stations, {a['points']} points, battery "
          f"{a['battery_kwh']:g} kWh; investment {a['investment_eur']:,.0f} EUR, {a['cost_eur_per_year']:,.0f} EUR/year; "
          f"in traffic {a['buses_below_reserve']} buses below the reserve ({a['share_text']}), min SOC "
          f"{100 * a['soc_min']:.1f} % (margin {100 * a['margin']:.1f} pp), P95 block energy {a['block_energy_p95_kwh']:.0f} kWh")
    fr = s.get("first_round") or {}
    if fr.get("cheapest") and fr["cheapest"] != a["plan"]:
        print(f"first-round model answer {fr['cheapest']}: {fr['cheapest_cost_eur_per_year']:,.0f} EUR/year, "
              f"{fr['cheapest_buses_below_reserve']} buses below the reserve in traffic")
    shown = r.stations[["stop_id", "name", "lat_deg", "lon_deg", "power_kw", "points", "investment_eur",
                        "cost_eur_per_year"]]
    money = {"investment_eur": lambda x: f"{x:,.0f}", "cost_eur_per_year": lambda x: f"{x:,.0f}",
             "lat_deg": lambda x: f"{x:.5f}", "lon_deg": lambda x: f"{x:.5f}", "power_kw": lambda x: f"{x:g}"}
    print(shown.to_string(index=False, formatters=money))
    print(f"loop: {s['wall_s']:.0f} s ({s['plan_wall_s']:.0f} s planning, {s['simulation_wall_s']:.0f} s simulating)")
    print(f"results -> {r.out}/ ({', '.join(RESULT_FILES)}; the days in runs/)")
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
    from ebussim.schedule.config import BuildConfig

    _check_out_folder("--out", args.out)
    feed = Path(args.feed)
    if feed.is_dir() and Path(args.out).resolve() == feed.resolve():
        raise ParameterError(f"--out {args.out}: is the GTFS feed's own folder; give a separate scenario folder")
    if not _NAME.match(args.name):
        raise ParameterError(f"--name {args.name!r}: give a plain file name stem (letters, digits, _ . -), e.g. scenario")
    if args.osm:
        _check_osm(args.osm)
    _check_vehicle(args.vehicle)
    depot = _lat_lon("--depot", args.depot) if args.depot else None
    tls = None
    if args.tls:
        tls = [_lat_lon("--tls", p.strip()) for p in args.tls.split(";") if p.strip()]
        if not tls:
            raise ParameterError(f"--tls {args.tls!r}: give LAT,LON;LAT,LON;... of the junctions to signalise")
    config = BuildConfig(date=args.date, routes=args.routes, osm=args.osm, dem=args.dem, depot_lonlat=depot,
                         traffic=args.traffic, seed=args.seed, traffic_counts=args.traffic_counts,
                         min_layover_s=args.min_layover_s,
                         max_deadhead_m=args.max_deadhead_m, vehicle=args.vehicle, lanes=args.lanes,
                         speed_kmh=args.speed_kmh, tls_lonlat=tls, name=args.name)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        scen, nb = build_gtfs_scenario(args.feed, args.out, config)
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
        from ebussim.day.dry_run import dry_run

        day = dry_run(scen.sumocfg, progress=True)
        print(f"whole day in libsumo: {day.stops_reached} of {day.stops} stops reached, "
              f"{day.trips_short} trips short; {day.teleports} teleports; "
              f"{day.steps:,} steps in {day.wall_s:.1f} s")
    return 0


def _import_arguments(p, prefix: str) -> None:
    """The import options (ebussim.schedule.foreign.ImportConfig); unset ones take its defaults."""
    p.add_argument("--buses", metavar="SELECT", help=prefix + "which vehicles are buses: vclass=CLASS, vtype=ID[,ID] "
                   "or line=REGEX (the line attribute or flow id, matched whole) (default vclass=bus)")
    p.add_argument("--line-pattern", metavar="REGEX", help=prefix + "each bus's line from its vehicle id: the regex's "
                   "first group (e.g. 'bus_(\\d+)_'); default: the line attribute, else the flow id, else its stops")
    p.add_argument("--blocks", metavar="CSV", help=prefix + "blocks from a CSV vehicle,block (default: trips chained "
                   "by line and terminal)")
    p.add_argument("--min-layover-min", type=_number(0, 1440, unit=" min"), default=None,
                   help=prefix + "shortest layover between chained trips [min] (default 0)")
    p.add_argument("--max-layover-min", type=_number(0, 1440, unit=" min"), default=None,
                   help=prefix + "longest layover between chained trips [min] (default 30)")
    p.add_argument("--terminal-m", type=_number(0, 10000, unit=" m"), default=None,
                   help=prefix + "a trip chains to one that ended within this distance [m] (default 300)")


def _day_config(args):
    """``ebussim simulate``'s options as :class:`~ebussim.day.config.DayConfig`."""
    from ebussim.day.config import DayConfig

    return DayConfig(chargers=args.chargers, traffic=args.traffic, traffic_seed=args.traffic_seed,
                     traffic_counts=args.traffic_counts,
                     vehicle_id=args.vehicle, soc_start=args.soc_start, reserve_soc=args.reserve_soc, seed=args.seed,
                     ambient_c=args.ambient_c, end_s=args.end_s, battery_kwh=args.battery_kwh,
                     vehicle_files=tuple(args.vehicle_file or ()), passengers=args.passengers,
                     passenger_counts=args.passenger_counts, occupancy_by_hour=args.occupancy_by_hour, driver=args.driver,
                     **_import_options(args))


def _import_options(args) -> dict:
    """The import options of ``simulate`` / ``import-sumo`` that were given (DayConfig / ImportConfig fields)."""
    given = {"buses": args.buses, "line_pattern": args.line_pattern, "blocks_file": args.blocks,
             "min_layover_s": None if args.min_layover_min is None else 60.0 * args.min_layover_min,
             "max_layover_s": None if args.max_layover_min is None else 60.0 * args.max_layover_min,
             "terminal_m": args.terminal_m}
    return {k: v for k, v in given.items() if v is not None}


def cmd_import_sumo(args) -> int:
    """A SUMO scenario ebussim did not build, as a scenario folder (ebussim.schedule.foreign.import_scenario)."""
    from ebussim.schedule.foreign import import_scenario

    _check_out_folder("--out", args.out)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        scen = import_scenario(args.sumocfg, args.out, **_import_options(args))
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    print(scen.notes[0])
    print(scen.fleet.rename(columns={"route_id": "line", "blocks": "buses"}).to_string(index=False))
    print(f"\nscenario -> {scen.folder}/  (import.json says what was done; "
          f"`ebussim simulate {scen.folder} --vehicle ID --out RUN` runs it)")
    return 0


def cmd_simulate(args) -> int:
    """A whole day in traffic with the energy plugin, charging, tables and the SOC figures."""
    from ebussim.day import simulate_day

    # an unknown --vehicle is named as such, not as the scenario's vType; a bad vehicle file before any work
    _check_vehicle(args.vehicle, args.vehicle_file)
    if args.vehicle_file and not args.vehicle:
        from ebussim.vehicle import load_catalogue

        load_catalogue(args.vehicle_file)
    if args.reserve_soc >= args.soc_start:
        raise ParameterError(f"--reserve-soc {args.reserve_soc:g} is not below --soc-start {args.soc_start:g}: "
                             "every bus would start stranded; give a reserve below the SOC at pull-out")
    config = _day_config(args)
    return _run_day(lambda: simulate_day(args.scenario, args.out, config, overwrite=args.overwrite,
                                         progress=not args.quiet), args.no_figures)


def cmd_rerun(args) -> int:
    """A run folder's day again, from its record alone (run.json and inputs/)."""
    from ebussim.day.record import default_rerun_folder, rerun

    out = args.out if args.out is not None else default_rerun_folder(args.run)
    return _run_day(lambda: rerun(args.run, out, overwrite=args.overwrite, progress=not args.quiet), args.no_figures)


def _run_day(run, no_figures: bool) -> int:
    """Run a day (``run()`` returns its DayResult), write its SOC figures and report, print what it gave."""
    from ebussim.report.html import write_day_report

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            r = run()
        finally:  # a stopped or failed run's warnings (a jam) still reach the user
            for w in caught:
                print(f"warning: {w.message}", file=sys.stderr)
    s = r.summary
    figs, report = [], None
    if not no_figures:
        from ebussim.runfolder import stop_signals

        try:
            with stop_signals():  # the run is complete; a signal now only leaves figures/ unfinished
                figs, report = write_day_report(r, reserve_soc=s["reserve_soc"])
        except KeyboardInterrupt:
            raise RunStopped(f"stopped while writing the SOC figures and the report: the run in {r.folder} is complete, "
                             "its figures/ and report.html are not") from None
    if "import" in s:
        print(s["import"]["described"])
    print(f"{s['buses']} buses, {s['trips_complete']} of {s['trips']} trips complete, {s['steps']:,} steps "
          f"in {s['wall_s']:.1f} s (energy plugin {s['plugin_s']:.1f} s); traffic: {s['traffic']}; {s['teleports']} teleports")
    if s.get("traffic") == "counts":
        print(f"traffic from counts: {s['traffic_vehicles']:,} cars; {s['sampled_on_counted']:,.0f} of {s['counted_vehicles']:,.0f} "
              f"counted on {s['count_locations']} counts; GEH < {s['geh_ok']:g} for {100 * s['geh_ok_share']:.0f} % "
              f"(max {s['geh_max']:.1f}); {s['dropped_counts']} counts dropped")
    print(f"revenue trips: {s['revenue_km']:.1f} km, {s['revenue_needed_kwh']:.1f} kWh needed, "
          f"{s['revenue_kwh_per_km']:.3f} kWh/km needed ({s['revenue_chemical_kwh_per_km']:.3f} chemical); "
          f"regen share of braking {100 * s['regen_share']:.0f} %; "
          f"mean delay at the last stop {s['mean_delay_s']:.0f} s")
    if s["revenue_unmet_kwh"] > 0:
        print(f"empty batteries ({s['buses_with_unmet']} buses): of the {s['revenue_needed_kwh']:.1f} kWh needed on revenue "
              f"trips {s['revenue_delivered_kwh']:.1f} kWh delivered ({s['revenue_delivered_kwh_per_km']:.3f} kWh/km), "
              f"{s['revenue_unmet_kwh']:.1f} kWh unmet")
    print(f"min SOC {100 * s['soc_min']:.1f} %; {s['stranded']} stranded below {100 * s['reserve_soc']:.0f} %; "
          f"opportunity charging {s['opportunity_kwh']:.1f} kWh; overnight {s['overnight_kwh']:.1f} kWh, "
          f"longest {s['overnight_h_max']:.2f} h")
    cols = ["bus", "trips", "distance_km", "needed_kwh", "needed_kwh_per_km", "unmet_kwh", "charged_kwh", "soc_min",
            "soc_end", "stranded", "overnight_h"]
    print(r.blocks[[c for c in cols if c in r.blocks]].to_string(index=False, float_format=lambda x: f"{x:.3f}"))
    print(r.chargers[["charger", "power_kw", "points", "sessions", "energy_dc_kwh", "plugged_h", "buses_waited",
                      "left_uncharged"]].to_string(index=False, float_format=lambda x: f"{x:.2f}"))
    print(f"\ntables, series, summary.json and the run's record (run.json, inputs/) -> {r.folder}/"
          + (f"; {len(figs)} SOC figures in figures/" if figs else ""))
    if report is not None:
        print(f"report: {report}")
    return 0


def cmd_run(args) -> int:
    """A scenario file end to end (ebussim.spec.run): build or reuse the network, simulate, tables,
    figures, run.toml, report; a [sweep] runs every combination on a pool or Dask."""
    from ebussim.progress import set_quiet
    from ebussim.spec import RunSpec, run

    if args.quiet:
        set_quiet(True)  # the build's phases too, not only the simulation's
    spec = RunSpec.from_toml(args.scenario)
    _check_out_folder("--out", args.out)
    if args.scheduler and not (_SCHEDULER.match(args.scheduler) or _LOCAL_CLUSTER.match(args.scheduler)):
        raise ParameterError(f"--scheduler {args.scheduler!r}: give a Dask scheduler address, e.g. tcp://host:8786, "
                             "or local:N for a LocalCluster of N workers started for the sweep")
    r = run(spec, args.out, overwrite=args.overwrite, workers=args.workers, scheduler=args.scheduler,
            progress=not args.quiet, notify=print)
    _print_run(r)
    return 0


def _print_run(r) -> None:
    """What `ebussim run` (and the demo) say about a RunResult."""
    if r.sweep:
        b = r.batch
        t = r.summary
        cols = [c for c in t.columns if c not in ("message", "start_utc", "end_utc", "wall_s", "trips", "trips_complete",
                                                    "teleports", "buses_with_unmet", "overnight_kwh", "mean_delay_s",
                                                    "host")
                and not (c == "retries" and not t[c].any())]  # retries shown when a lost worker made one
        print(t[cols].to_string(index=False, float_format=lambda x: f"{x:.3f}"))
        print(f"\n{len(t)} runs: {len(b.simulated)} simulated, {len(b.reused)} reused, {len(b.failed)} failed, in "
              f"{b.wall_s:.1f} s; table -> {r.folder / 'runs.parquet'} (and runs.csv); each run's folder has its "
              f"run.toml" + (f"; {len(r.figures)} figures (batch_*.png)" if r.figures else ""))
        return
    s = r.summary.iloc[0]
    print(f"{s['buses']} buses, {s['trips_complete']} of {s['trips']} trips complete; "
          f"{s['revenue_kwh_per_km']:.3f} kWh/km needed on revenue trips; min SOC {100 * s['soc_min']:.1f} %; "
          f"{s['stranded']} stranded below {100 * s['reserve_soc']:.0f} %; opportunity charging "
          f"{s['opportunity_kwh']:.1f} kWh, overnight {s['overnight_kwh']:.1f} kWh")
    for note in r.notes:
        print(note)
    print(f"run folder -> {r.folder}/ (run.toml: the resolved scenario; run.json, tables, series, figures/)")
    if r.report is not None:
        print(f"report -> {r.report}")


def cmd_demo(args) -> int:
    """The Table 2 bus, fully loaded, on the standard bus cycles; then the case study's day in SUMO."""
    from ebussim.cycle import cycle_table
    from ebussim.vehicle import get_vehicle

    if args.out:
        _check_out_folder("--out", args.out)
    vehicle = get_vehicle("solaris_urbino12_platon")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        table = cycle_table(vehicle, passengers="full")  # the reference's fully loaded bus, to compare with it
    shown = {"distance_km": ("km", 3), "chemical_energy_kwh": ("chemical kWh", 3), "chemical_kwh_per_km": ("chemical kWh/km", 3),
             "terminal_kwh_per_km": ("terminal kWh/km", 3), "regen_share_pct": ("regen %", 1),
             "min_soc_pct": ("min SOC %", 2), "kinetic_intensity_per_km": ("KI 1/km", 3)}
    table = table.round({k: digits for k, (_, digits) in shown.items()}).rename(columns={k: name for k, (name, _) in shown.items()})
    print(f"{vehicle.name}, fully loaded as in the reference ({vehicle.mass_kg('full'):,.0f} kg; ebussim's default is the "
          f"average occupancy, {vehicle.mass_kg():,.0f} kg), 20 degC, start SOC 90 %\n")
    print(table.to_string(index=False))
    print("\nReference (PLATON D4.2, 5.7): 1.18 kWh/km; published 12 m e-buses: 1.0-1.35 kWh/km.")
    if not args.no_day:
        _demo_day(args.out)
    print("Next: `ebussim cycle SORT2 --vehicle solaris_urbino12_platon --out sort2.parquet`, "
          "`ebussim examples --out sumo_networks` (a copy of the shipped scenarios), "
          "`ebussim run sumo_networks/platon_case_study/case_study.toml --out case/` (a scenario file), "
          "`ebussim simulate sumo_networks/terre_haute_shapes --out th/`")
    return 0


def _demo_day(out) -> None:
    """The reference case study's scenario file end to end (next to the reference's results), then
    the same day with the charger at terminal 2 instead, compared; names the reports it wrote."""
    from ebussim.day.reference import case_study_folder, compare, explain
    from ebussim.spec import run
    from ebussim.spec.comparison import comparison

    # The shipped copy, installed or in the checkout; a missing one is an install fault and fails the demo.
    shipped = case_study_folder()
    case, other = shipped / "case_study.toml", shipped / "layout_terminal_2.toml"
    root = Path(out) if out else Path("ebussim-demo")
    print(f"\nThe reference case study's full day in SUMO ({case}: 5 buses, "
          "18 round trips each, 120 kW at terminal 1, 30 kW overnight):")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = run(case, root / "case_study", overwrite=True, progress=False, notify=print)
    s = r.summary.iloc[0]
    print(f"{s['trips_complete']} of {s['trips']} trips, {s['revenue_km']:.0f} km, {s['stranded']} stranded; "
          f"{s['steps']:,} SUMO steps with the energy core on every bus in {s['wall_s']:.1f} s")
    print(compare(r.day).to_string(float_format=lambda x: f"{x:.3f}"))
    for line in explain(r.day):
        print(line)
    print(f"\nTwo charger layouts: the same day with the 120 kW charger at terminal 2 (160 s layover) instead of "
          f"terminal 1 (300 s) ({other.name}):")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        c = comparison([case, other], root, progress=False, notify=print)  # the runs in root/<stem>/, the page in root
    rows = ["revenue_kwh_per_km", "soc_min", "stranded_buses", "opportunity_kwh", "stop_charger_sessions",
            "overnight_kwh"]
    print(c.results.loc[[k for k in rows if k in c.results.index]].to_string(float_format=lambda x: f"{x:.3f}"))
    res = c.results
    if {"soc_min", "opportunity_kwh"} <= set(res.index):
        a, b = res.columns[:2]
        fewer = "less" if res.at["opportunity_kwh", b] < res.at["opportunity_kwh", a] else "more"
        kwh_a, kwh_b = res.at["revenue_kwh_per_km", a], res.at["revenue_kwh_per_km", b]
        same = abs(kwh_b / kwh_a - 1) < 0.03  # within 3 %: the layouts drive and load the buses alike
        print(f"At terminal 2 the buses charge {fewer} at the stop ({res.at['opportunity_kwh', b]:.0f} vs "
              f"{res.at['opportunity_kwh', a]:.0f} kWh) and the day's lowest SOC is {100 * res.at['soc_min', b]:.1f} % "
              f"instead of {100 * res.at['soc_min', a]:.1f} %; the energy per km "
              + (f"hardly changes ({kwh_b:.3f} vs {kwh_a:.3f} kWh/km): where a charger stands decides whether the "
                 "batteries last, not what the buses use." if same else f"is {kwh_b:.3f} vs {kwh_a:.3f} kWh/km."))
    print(f"\nreport of the case study (open this first): {r.report}")
    print(f"comparison of the two layouts: {root / 'comparison.html'}; run folders, tables, series "
          f"and SOC figures (the reference's Figure 6) -> {root}/")


def cmd_examples(args) -> int:
    """List the shipped example scenarios, or copy them (all, or the named ones) into ``--out``."""
    from ebussim.examples import copy_examples, examples_root, list_examples

    if args.out is None:
        if args.names:
            from ebussim.errors import ParameterError

            raise ParameterError(f"examples {' '.join(args.names)}: naming examples copies them; give --out DIR")
        print(f"shipped example scenarios (in {examples_root()}):")
        for ex in list_examples():
            print(f"  {ex.name:<20} {ex.title}")
        print("copy them out with `ebussim examples --out sumo_networks` (or name some), then "
              "`ebussim simulate sumo_networks/NAME --out run/`")
        return 0
    folders = copy_examples(args.out, args.names)
    for f in folders:
        print(f"{f}/")
    print(f"{len(folders)} example scenario(s) copied from {examples_root()} to {args.out}/")
    return 0


def cmd_compare(args) -> int:
    """Run folders or scenario files side by side: the inputs that differ, the results; CSV, figures and
    comparison.html (scenario files are run first into OUT/<stem>/, or their earlier run there reused)."""
    from ebussim.spec.comparison import comparison

    if args.out:
        _check_out_folder("--out", args.out)
    cmp = comparison(args.runs, args.out, progress=not args.quiet, notify=print)
    with _wide_tables():
        print("inputs that differ:" if len(cmp.inputs) else "inputs that differ: none (the runs had the same inputs)")
        if len(cmp.inputs):
            print(cmp.inputs.to_string())
        print("\nresults:")
        print(cmp.results.to_string(float_format=lambda x: f"{x:.3f}"))
    if args.out:
        print(f"\ncomparison.csv, inputs.csv, figures/ and comparison.html -> {args.out}/")
    return 0


def cmd_report(args) -> int:
    """The HTML report of a run folder of `simulate` (report.html in it, or --out FILE)."""
    from ebussim.report.html import write_run_report

    if args.out:
        _check_out_file("--out", args.out, suffixes=(".html", ".htm"), what="report")
    print(f"report: {write_run_report(args.run, args.out)}")
    return 0


def _wide_tables():
    """Wide tables print whole (pandas' options for the block)."""
    import pandas as pd

    return pd.option_context("display.width", 200, "display.max_columns", None, "display.max_rows", None,
                             "display.max_colwidth", 60)


def _add_run_options(p) -> None:
    """Options shared by the commands that run one vehicle on one trace."""
    p.add_argument("--vehicle", required=True, help="vehicle id (see `ebussim vehicles`)")
    p.add_argument("--vehicle-file", action="append", metavar="CSV", help="add vehicles from a CSV")
    p.add_argument("--column", help="speed column of a trace file with several")
    p.add_argument("--passengers", type=_passengers(), default=None,
                   help="passengers on board, or 'full' (the reference's fully loaded bus) (default: the average "
                   "occupancy, 15 %% of capacity, see ebussim.load)")
    p.add_argument("--ambient-c", type=_checked(_ambient_c), default=20.0, help="ambient temperature for HVAC [degC] (default 20)")
    p.add_argument("--headwind-mps", type=_checked(_headwind), default=0.0, help="constant headwind [m/s] (default 0)")
    p.add_argument("--soc-start", type=_checked(_soc_start), default=0.9, help="initial state of charge (default 0.9)")


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="ebussim", description="Electric bus energy, battery and charging simulation")
    p.add_argument("--version", action="version", version=f"ebussim {__import__('ebussim').__version__}")
    sub = p.add_subparsers(dest="command", required=True)

    d = sub.add_parser("demo", help="run the shipped examples: the reference bus on the standard cycles and "
                                    "the reference case study's full day in SUMO")
    d.add_argument("--out", help="folder for the case-study runs, their reports and the comparison "
                   "(default: ebussim-demo/ in the current folder)")
    d.add_argument("--no-day", action="store_true", help="the cycles only, no SUMO run")
    d.set_defaults(func=cmd_demo)

    ex = sub.add_parser("examples", help="list the shipped example scenarios, or copy them out of the install (--out)")
    ex.add_argument("names", nargs="*", metavar="NAME", help="copy only these (default: all)")
    ex.add_argument("--out", metavar="DIR", help="copy the scenarios into DIR/NAME/ (existing folders are not overwritten)")
    ex.set_defaults(func=cmd_examples)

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
    dr.add_argument("--kp", type=_number(0, 10), default=0.15, help="proportional gain [1 per m/s] (default 0.15, the reference's)")
    dr.add_argument("--ki", type=_number(0, 10), default=0.01, help="integral gain [1 per m] (default 0.01, the reference's)")
    dr.add_argument("--no-feedforward", action="store_true", help="the reference's pure PI, without the anticipating pedal")
    dr.add_argument("--brake-decel-mps2", type=_number(0, 10, lo_open=True, unit=" m/s2"), default=1.0, help="full-brake deceleration (default 1.0, SORT comfort)")
    dr.add_argument("--dt", type=_number(0.001, 60, unit=" s"), default=None, help="step length [s] (default: the trace's; GPS tracks 1 s)")
    dr.add_argument("--elevation", metavar="CSV", help="GPS tracks: elevation from a CSV of lat,lon,elevation_m points")
    dr.add_argument("--out", help="write the per-step table (.parquet or .csv) and a summary CSV beside it")
    dr.add_argument("--plot", metavar="PNG", help="the reference's Figure 5: speeds, omega and torque, current, SOC")
    dr.set_defaults(func=cmd_drive)

    # ebussim.profile's MIN_CRUISE_SPEED_MPS and MEASURED_CRUISE_SPREAD, written out: importing them loaded numpy
    # into every command's parser, `ebussim --help` included (tests/test_profile.py checks they agree)
    MIN_CRUISE_SPEED_MPS, MEASURED_CRUISE_SPREAD = 6.3, 0.22  # noqa: N806

    pr = sub.add_parser("profile", help="synthetic desired-speed profile of a GTFS trip from its timetable")
    pr.add_argument("feed", help="GTFS feed: a .zip or a folder of .txt files")
    pr.add_argument("--trip", required=True, help="trip_id")
    pr.add_argument("--max-speed-kmh", type=_number(0, 130, lo_open=True, unit=" km/h"), default=50.0, help="speed limit on the route (default 50)")
    pr.add_argument("--accel-mps2", type=_number(0, 5, lo_open=True, unit=" m/s2"), default=1.0, help="comfort acceleration (default 1.0)")
    pr.add_argument("--decel-mps2", type=_number(0, 10, lo_open=True, unit=" m/s2"), default=1.0, help="comfort deceleration (default 1.0)")
    pr.add_argument("--dwell-s", type=_number(0, 3600, unit=" s"), default=20.0, help="dwell where the timetable gives none (default 20)")
    pr.add_argument("--extra-stops-per-km", type=_number(0, 50), default=0.0, help="random extra stops (signals, congestion) per km")
    pr.add_argument("--extra-stop-s", type=_number(0, 3600, unit=" s"), default=15.0, help="mean duration of an extra stop [s] (default 15)")
    pr.add_argument("--min-cruise-kmh", type=_number(0, 130, unit=" km/h"), default=round(MIN_CRUISE_SPEED_MPS * 3.6, 2),
                    help=f"legs with slack are driven at least this fast and the bus waits at the stop (default "
                         f"{MIN_CRUISE_SPEED_MPS * 3.6:.2f}, the slowest leg of the measured bus cycles; 0: crawl to use the slack)")
    pr.add_argument("--cruise-spread", type=_number(0, 1), default=0.0,
                    help=f"draw each leg's cruise speed around the solved one, sigma of log speed (default 0: none; "
                         f"measured cycles {MEASURED_CRUISE_SPREAD}); seeded by --seed")
    pr.add_argument("--seed", type=_SEED, default=0, help="seed of the extra stops and the cruise spread (default 0)")
    pr.add_argument("--vehicle", help="also drive the profile with this vehicle and report its energy")
    pr.add_argument("--ambient-c", type=_checked(_ambient_c), default=20.0,
                    help="with --vehicle: ambient temperature for HVAC [degC] (default 20)")
    pr.add_argument("--vehicle-file", action="append", metavar="CSV", help="add vehicles from a CSV")
    pr.add_argument("--passengers", type=_passengers(), default=None,
                    help="with --vehicle: passengers on board, or 'full' (default: the average occupancy, 15 %% of capacity)")
    pr.add_argument("--out", help="write the profile as a trace (.csv or .parquet)")
    pr.add_argument("--plot", metavar="PNG", help="figure of the profile (with --vehicle: the drive's four panels)")
    pr.set_defaults(func=cmd_profile)

    op = sub.add_parser("optimise", help="cheapest charging infrastructure: Monte-Carlo search and exact optimum")
    op.add_argument("network", nargs="+", help="virtual[:SEED] (a Figure 13-like grid), a network .json, a GTFS feed (.zip or "
                    "folder), or run folders of `ebussim simulate` (RUN [RUN ...]: the day-based optimiser, verified in traffic)")
    op.add_argument("--out", required=True, help="folder for tables, figures and summary.json (new or empty)")
    op.add_argument("--overwrite", action="store_true", help="--out may hold an earlier run (run_status.json): clear it first")
    op.add_argument("--variants", type=_number(1, 10**10, integer=True), default=None,
                    help="Monte-Carlo variants (default 1,000,000; with run folders the block model's default)")
    op.add_argument("--seed", type=_SEED, default=0, help="random seed (default 0); same seed, same result")
    op.add_argument("--chunk", type=_number(1, 10**8, integer=True), default=100_000, help="variants per chunk (default 100,000)")
    op.add_argument("--workers", type=_number(1, 1024, integer=True), default=None, help="local processes (default: all CPUs; 1 = this process)")
    op.add_argument("--scheduler", help="Dask scheduler address (tcp://host:8786): run the chunks on that cluster")
    op.add_argument("--exact", action="store_true", help="also solve the exact optimum (MILP with HiGHS) and report the gap")
    op.add_argument("--exact-time-limit-s", type=_number(0, 86400, lo_open=True, unit=" s"), default=None,
                    help="time limit of each MILP (default 120 s; with run folders the block model's default)")
    op.add_argument("--vary", action="store_true", help="let variants choose DoD and charging time from a grid")
    op.add_argument("--dod", type=_number(0, 1, lo_open=True), default=0.3, help="depth of discharge without --vary (default 0.3)")
    op.add_argument("--charge-time-s", type=_number(0, 7200, lo_open=True, unit=" s"), default=300.0, help="charging time per stop without --vary (default 300)")
    op.add_argument("--max-pole-power-kw", type=_number(0, 10_000, lo_open=True, unit=" kW"), default=600.0, help="largest pole power (default 600 kW)")
    op.add_argument("--max-battery-kwh", type=_number(0, 5_000, lo_open=True, unit=" kWh"), default=500.0, help="largest battery a bus can carry (default 500 kWh)")
    op.add_argument("--vehicle", help="consumption from this catalogue bus (default: the Table 2 bus; a .json keeps its own)")
    op.add_argument("--cycle", default="SORT2", help="cycle for the consumption (default SORT2)")
    op.add_argument("--no-mass-feedback", action="store_true", help="battery mass does not raise the consumption")
    op.add_argument("--routes", nargs="+", help="GTFS: only these route ids")
    op.add_argument("--quiet", action="store_true", help="no progress bar")
    # run folders (the day-based optimiser, ebussim.optimise.closed_loop)
    op.add_argument("--verify", type=_number(1, 1000, integer=True), default=None, metavar="K",
                    help="run folders: simulate the K cheapest distinct plans in traffic per round (default 3)")
    op.add_argument("--rounds", type=_number(1, 1000, integer=True), default=None, metavar="R",
                    help="run folders: at most R rounds of re-planning with the observed shortfall (default 3)")
    op.add_argument("--seeds", type=_number(1, 1000, integer=True), default=None, metavar="N",
                    help="run folders: every plan (and the base run) over N seeds; the share of runs below the reserve "
                    "with its 95 %% interval (default 1)")
    op.add_argument("--battery-kwh", type=_number(0, 2000, lo_open=True, unit=" kWh"), nargs="+", default=None,
                    help="run folders: candidate battery sizes (default: the block model's grid up to --max-battery-kwh)")
    op.add_argument("--power-kw", type=_number(0, 10_000, lo_open=True, unit=" kW"), nargs="+", default=None,
                    help="run folders: candidate pole powers (default: the block model's)")
    op.add_argument("--prices", metavar="FILE", help="run folders: prices (TOML or JSON of cost fields; default: the reference's)")
    op.add_argument("--quantile", choices=("observed", "median", "high"), default=None,
                    help="run folders: segment energy the model plans with (default: the block model's, high = P95)")
    op.add_argument("--no-exact", action="store_true", help="run folders: Monte-Carlo only, no MILP")
    op.set_defaults(func=cmd_optimise)

    gt = sub.add_parser("gtfs", help="GTFS feeds: inspect them, build SUMO scenarios from them")
    gsub = gt.add_subparsers(dest="gtfs_command", required=True)
    gi = gsub.add_parser("inspect", help="routes, service days, trips per day, shape coverage and every problem")
    gi.add_argument("feed", help="GTFS feed: a .zip or a folder of .txt files")
    gi.add_argument("--max-routes", type=_number(0, integer=True), default=40, help="routes listed (default 40)")
    gi.add_argument("--max-problems", type=_number(0, integer=True), default=25, help="problems listed (default 25)")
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
    gb.add_argument("--seed", type=_SEED, default=0, help="seed of the background traffic (default 0)")
    gb.add_argument("--traffic-counts", metavar="FILE", help="background traffic sampled to match counts (SUMO edgeData "
                    "XML, or a CSV edge_id,begin_s,end_s,count) with SUMO's routeSampler, instead of --traffic")
    gb.add_argument("--min-layover-s", type=_number(0, 86400, unit=" s"), default=300.0, help="shortest layover between two trips of a bus (default 300)")
    gb.add_argument("--max-deadhead-m", type=_number(0, 100_000, unit=" m"), default=1000.0,
                    help="a bus may start its next trip at another stop this close to where it ended (default 1000 m)")
    gb.add_argument("--name", default="scenario", help="file name stem (default scenario)")
    gb.add_argument("--lanes", type=_number(1, 8, integer=True), default=1, help="networks from shapes: lanes per direction (default 1)")
    gb.add_argument("--speed-kmh", type=_number(0, 130, lo_open=True, unit=" km/h"), default=50.0, help="networks from shapes: speed limit (default 50)")
    gb.add_argument("--tls", help="networks from shapes: signalised junctions LAT,LON;LAT,LON (default: junctions of 4+ arms)")
    gb.add_argument("--vehicle", default="solaris_urbino12_platon", help="catalogue bus of the fleet (default: the Table 2 bus)")
    gb.add_argument("--run", action="store_true", help="then run the day in libsumo and count the stops reached and teleports")
    gb.set_defaults(func=cmd_gtfs_build)

    sm = sub.add_parser("simulate", help="a whole day in SUMO traffic: energy every step, charging, stranded buses, tables")
    sm.add_argument("scenario", help="scenario folder of `ebussim gtfs build` (or its .sumocfg), or any SUMO "
                    "scenario's .sumocfg with buses (imported first, see --buses; the import is cached)")
    sm.add_argument("--out", required=True, help="folder for the series (Parquet), tables, summary.json and figures "
                    "(new or empty)")
    sm.add_argument("--overwrite", action="store_true", help="--out may hold an earlier run (run_status.json): clear it first")
    sm.add_argument("--traffic", help="background traffic: none, light, heavy or vehicles per hour (default: as built)")
    sm.add_argument("--traffic-seed", type=_SEED, default=None, help="seed of regenerated traffic (default: --seed)")
    sm.add_argument("--traffic-counts", metavar="FILE", help="background traffic sampled to match counts (SUMO edgeData "
                    "XML, or a CSV edge_id,begin_s,end_s,count) with SUMO's routeSampler, instead of the built traffic "
                    "(not with --traffic); copied into the run's inputs/")
    sm.add_argument("--chargers", metavar="JSON", help="chargers at stops and the depot (default: none at stops; "
                    "a 50 kW depot point per bus)")
    sm.add_argument("--vehicle", help="catalogue bus for every bus (default: the scenario's vType)")
    sm.add_argument("--vehicle-file", action="append", metavar="CSV",
                    help="add vehicles from a CSV (vehicle,parameter,value,unit,source) for --vehicle and the scenario's vTypes; "
                    "repeatable; copied into the run's inputs/")
    sm.add_argument("--battery-kwh", type=_number(0, 2000, lo_open=True, unit=" kWh"), default=None,
                    help="every bus's battery capacity [kWh]: the catalogue pack with more or fewer parallel strings at the "
                    "same voltage, 7 kg/kWh of pack mass (default: the catalogue's)")
    sm.add_argument("--passengers", type=_passengers(400), default=None,
                    help="every bus's load in passengers (at most its capacity), or 'full' (the reference's fully loaded "
                    "bus) (default: the average occupancy, 15 %% of capacity, see ebussim.load)")
    sm.add_argument("--passenger-counts", metavar="CSV", default=None,
                    help="each trip's load from a counts file (trip_id,passengers); buses run empty between trips; "
                    "copied into the run's inputs/")
    sm.add_argument("--occupancy-by-hour", metavar="S0,...,S23", default=None,
                    help="24 occupancy shares (0..1 of capacity) by the hour of a trip's start, for trips without a count; "
                    "buses run empty between trips")
    # ebussim.simulation.pacing's DRIVERS and DEFAULT_DRIVER, written out: importing them would load numpy
    # and the simulation into every command's start (tests/test_pacing.py checks they agree)
    sm.add_argument("--driver", choices=("schedule", "limit"), default="schedule",
                    help="how SUMO's buses drive: schedule paces every leg to the timetable with measured bus "
                    "accelerations (default); limit drives at the speed limit, then waits at the stop")
    sm.add_argument("--soc-start", type=_checked(_soc_start), default=1.0, help="SOC at pull-out (default 1.0)")
    sm.add_argument("--reserve-soc", type=_number(0, 1, hi_open=True), default=0.2, help="a bus below this SOC is reported stranded (default 0.2)")
    sm.add_argument("--ambient-c", type=_ambient_day, default=20.0, metavar="DEGC|CSV",
                    help="ambient temperature for HVAC [degC] (default 20), or a CSV file with columns hour,ambient_c "
                    "(hours 0-23): each step takes its hour's value")
    sm.add_argument("--seed", type=_SEED, default=42, help="SUMO's random seed (default 42); same seed, same result")
    sm.add_argument("--end-s", type=_number(0, 7 * 86400, lo_open=True, unit=" s"), default=None, help="stop at this simulation time [s] (default: all buses home)")
    sm.add_argument("--no-figures", action="store_true", help="skip the SOC-over-the-day PNGs and report.html")
    sm.add_argument("--quiet", action="store_true", help="no progress bar")
    _import_arguments(sm, "a SUMO scenario without ebussim's tables: ")
    sm.set_defaults(func=cmd_simulate)

    im = sub.add_parser("import-sumo", help="a SUMO scenario ebussim did not build (its net, routes, busStops) as a "
                        "scenario folder: buses, trips chained into blocks, stops")
    im.add_argument("sumocfg", help="the scenario's .sumocfg (or a folder holding one)")
    im.add_argument("--out", required=True, help="folder for the scenario (new or empty)")
    _import_arguments(im, "")
    im.set_defaults(func=cmd_import_sumo)

    rr = sub.add_parser("rerun", help="run a run folder of `simulate` again from its record alone (run.json, inputs/)")
    rr.add_argument("run", help="run folder of `ebussim simulate` (it holds run.json and inputs/)")
    rr.add_argument("--out", help="folder for the new run (default: RUN-rerun beside RUN; new or empty)")
    rr.add_argument("--overwrite", action="store_true", help="--out may hold an earlier run (run_status.json): clear it first")
    rr.add_argument("--no-figures", action="store_true", help="skip the SOC-over-the-day PNGs and report.html")
    rr.add_argument("--quiet", action="store_true", help="no progress bar")
    rr.set_defaults(func=cmd_rerun)

    ru = sub.add_parser("run", help="a scenario file (TOML) end to end: build (or reuse) the network, simulate, tables, "
                                    "figures, report; a [sweep] runs every combination")
    ru.add_argument("scenario", help="scenario file (.toml; see the README's Scenario files)")
    ru.add_argument("--out", required=True, help="run folder (a sweep: the folder of its runs, runs.parquet and figures)")
    ru.add_argument("--overwrite", action="store_true", help="--out may hold an earlier run (run_status.json): clear it "
                    "first (a sweep reuses its unchanged runs and runs the rest again without it)")
    ru.add_argument("--workers", type=_number(1, 256, integer=True), default=None,
                    help="a sweep's local worker processes (default: one per CPU)")
    ru.add_argument("--scheduler", help="a sweep's runs on a Dask cluster: the scheduler's address (tcp://host:8786), "
                    "or local:N for a LocalCluster of N worker processes started for the sweep and closed after")
    ru.add_argument("--quiet", action="store_true", help="no progress bar")
    ru.set_defaults(func=cmd_run)

    cp = sub.add_parser("compare", help="run folders or scenario files side by side: the inputs that differ, the results (kWh/km, SOC, "
                        "stranded, charging per site, delay, cost); CSV, figures and an HTML page")
    cp.add_argument("runs", nargs="+", metavar="RUN", help="run folders of `ebussim simulate`/`run`, or scenario files "
                    "(.toml, run first into --out/<stem>/); two or more")
    cp.add_argument("--out", metavar="DIR", help="write comparison.csv, inputs.csv, figures/ and comparison.html here")
    cp.add_argument("--quiet", action="store_true", help="no progress bar")
    cp.set_defaults(func=cmd_compare)

    rp = sub.add_parser("report", help="the HTML report of a run folder of `simulate` (one self-contained page)")
    rp.add_argument("run", help="run folder of `ebussim simulate`")
    rp.add_argument("--out", metavar="FILE", help="where to write it (default: RUN/report.html)")
    rp.set_defaults(func=cmd_report)
    return p


#: A value that argparse would take for an option because it starts with '-': a negative
#: number or a coordinate list such as ``-16.92,145.78``.
_NEGATIVE_VALUE = re.compile(r"^-\.?\d")


def _one_value_options(parser) -> set[str]:
    """Option strings, of every subcommand, that take exactly one value."""
    found = set()
    for a in parser._actions:
        if isinstance(a, argparse._SubParsersAction):
            for sp in a.choices.values():
                found |= _one_value_options(sp)
        elif a.option_strings and a.nargs is None:
            found.update(a.option_strings)
    return found


def _attach_negative_values(argv: list[str], parser) -> list[str]:
    """``--depot -16.92,145.78`` -> ``--depot=-16.92,145.78``: argparse takes a value that starts
    with '-' (and is not a plain negative number) for an option and refuses it otherwise."""
    options = _one_value_options(parser)
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        if a in options and i + 1 < len(argv) and _NEGATIVE_VALUE.match(argv[i + 1]):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def _show_warning(message, category, filename, lineno, file=None, line=None):
    """Warnings reach the user as ``warning: ...`` lines, never with a source line."""
    print(f"warning: {message}", file=sys.stderr)


def _one_line(text: str) -> str:
    """A message as one headline plus indented lines: a file with several problems keeps one line per problem."""
    lines = [ln.rstrip() for ln in str(text).strip().splitlines() if ln.strip()] or [""]
    return "\n".join([lines[0]] + [ln if ln[:1].isspace() else "  " + ln for ln in lines[1:]])


#: What to do about an operating-system error on a path, by errno.
_OS_ADVICE = {
    errno.EACCES: "permission denied; choose a place you can write, or change its permissions",
    errno.EPERM: "operation not permitted; choose a place you can write",
    errno.EISDIR: "is a folder; give a file name",
    errno.ENOTDIR: "a part of the path is a file, not a folder; choose another path",
    errno.EEXIST: "exists already (a file where a folder is needed?); choose another path",
    errno.ENOSPC: "no space left on the device; free some space or write to another disk",
    errno.EDQUOT: "disk quota exceeded; free some space or write to another disk",
    errno.EROFS: "the file system is read-only; choose another place",
    errno.ENOENT: "no such file or folder; check the path (a folder of /proc or /sys cannot take files)",
    errno.ENAMETOOLONG: "the name is too long; choose a shorter path",
}


def _os_error_message(e: OSError) -> str:
    path = e.filename if e.filename2 is None else f"{e.filename} -> {e.filename2}"
    advice = _OS_ADVICE.get(e.errno, f"{e.strerror or e}; check the path and the disk")
    return f"{path}: {advice}"


def _log_folder(args) -> Path | None:
    out = getattr(args, "out", None)
    if out and Path(out).is_dir():
        return Path(out)
    return None


def _write_log(args, argv, exc: BaseException) -> Path | None:
    """Keep the full traceback in a log: in the command's --out folder if it is one, else in the temp dir."""
    import ebussim

    stamp = time.strftime("%Y%m%d-%H%M%S")
    name = f"ebussim-{stamp}-{os.getpid()}.log"
    text = (f"ebussim {ebussim.__version__}, python {sys.version.split()[0]}, {time.strftime('%Y-%m-%d %H:%M:%S %z')}\n"
            f"command: ebussim {' '.join(argv)}\n\n" + "".join(traceback.format_exception(type(exc), exc, exc.__traceback__)))
    import tempfile

    places = [d for d in (_log_folder(args), Path(tempfile.gettempdir())) if d is not None]
    for folder in places:
        try:
            path = folder / name
            path.write_text(text)
            return path
        except OSError:
            continue
    return None


def _describe(e: BaseException) -> str:
    return f"{type(e).__name__}: {e}" if str(e) else type(e).__name__


def _internal(args, argv, exc: BaseException, message: str) -> int:
    log = getattr(exc, "log_path", None) or _write_log(args, argv, exc)
    where = f" (full traceback in {log})" if log and str(log) not in message else ""
    print(f"ebussim: internal error: {_one_line(message).splitlines()[0]}{where}", file=sys.stderr)
    return 1


def entry() -> int:
    """The ``ebussim`` program (the console script, ``python -m ebussim``): :func:`main`, then the
    process's objects frozen out of the garbage collector, whose passes at the interpreter's exit
    would walk every object numpy and the command made, about 20 ms of every process (``import
    numpy`` as a whole process, 20 alternated runs: median 125 ms, 105 ms with ``gc.freeze()``
    before the exit). Exit handlers and finalizers still run. Not in :func:`main`, which tests
    and scripts call in a process that goes on."""
    code = main()
    gc.freeze()
    return code


def main(argv=None) -> int:
    """Run one command; every failure ends in one line on stderr and an exit code.

    2: bad input (an :class:`~ebussim.errors.EbussimError`, an unusable path, a usage error);
    1: an internal failure, its traceback kept in a log file the line names; 130: stopped.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    # No command does large linear algebra, and days and sweeps run a process a core: OpenBLAS's
    # worker threads, started at numpy's import, only cost start-up and exit (about 15 ms a
    # process, tools/bench_cycle_process.py) and contend for the cores. One thread unless the
    # user sets it, as dask's workers do (distributed.nanny.pre-spawn-environ).
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    parser = build_parser()
    try:
        args = parser.parse_args(_attach_negative_values(argv, parser))
    except SystemExit as e:  # --help / --version (0) or a usage error, already printed on one line
        return e.code if isinstance(e.code, int) else 0 if e.code is None else 2
    with warnings.catch_warnings():
        warnings.showwarning = _show_warning
        try:
            return args.func(args)
        except RunStopped as e:
            print(f"ebussim: {_one_line(e) if str(e) else 'stopped'}", file=sys.stderr)
            return 130
        except KeyboardInterrupt:
            print("ebussim: stopped", file=sys.stderr)
            return 130
        except EbussimError as e:
            print(f"ebussim: error: {_one_line(e)}", file=sys.stderr)
            return 2
        except InternalError as e:
            return _internal(args, argv, e, str(e))
        except BrokenPipeError:
            # stdout closed early (`ebussim ... | head`): nothing left to say; keep the interpreter's
            # final flush from raising again (the recipe of Python's signal documentation)
            try:
                os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            except (OSError, ValueError):
                pass
            return 1
        except OSError as e:
            if e.filename is None:
                return _internal(args, argv, e, _describe(e))
            print(f"ebussim: error: {_os_error_message(e)}", file=sys.stderr)
            return 2
        except Exception as e:  # a bug: one line for the user, the traceback in a log
            return _internal(args, argv, e, _describe(e))


if __name__ == "__main__":
    sys.exit(main())
