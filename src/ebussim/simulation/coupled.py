"""A coupled run: the scenario in libsumo with the energy plugin on every bus every step.

This module only orchestrates: it reads the scenario (:func:`ebussim.schedule.folder.read_scenario`:
its buses, whether the net has heights, its end time), looks the buses up in the vehicle
catalogue (or takes the caller's parameters), clears an earlier run's series, runs the session
(:mod:`ebussim.simulation.session`, one child process, the one step loop) with the energy plugin
(:mod:`ebussim.simulation.plugin`) and returns a :class:`CoupledRun`. The per-step series and its
reader live in :mod:`ebussim.simulation.series` (re-exported here: ``read_series``, ``SERIES``,
``step_amounts``).

Sign convention (as everywhere in ebussim): battery power and current > 0 is discharge.
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from ebussim.errors import ParameterError, RunStopped, ScenarioError, SumoError
from ebussim.simulation.pacing import DEFAULT_DRIVER, PacingConfig, check_driver
from ebussim.simulation.plugin import PluginConfig
from ebussim.simulation.series import (  # noqa: F401  (re-exported: day/, report/, tools and tests read the series here)
    SERIES,
    SERIES_DIR,
    clear_series,
    read_series,
    series_chunks,
    step_amounts,
)
from ebussim.simulation.session import SessionSpec, clock, run_session


@dataclass
class CoupledRun:
    """What a coupled run gave. ``buses``: per bus the energy terms [kWh], distance, SOC start /
    min / end, halts, teleports, first departure and last arrival; ``events``: one row per stop
    (bus, vehicle, busStop, tripId, arrival, departure, timetable ``until``, counters at arrival
    and at departure, SOC minimum since the previous event); ``chargers``: per stop charger;
    ``stranded``: where and when buses reached the reserve."""

    folder: Path
    buses: pd.DataFrame
    events: pd.DataFrame
    chargers: pd.DataFrame
    stranded: pd.DataFrame
    series: list
    steps: int
    begin_s: float
    end_s: float
    wall_s: float
    kernel_s: float  # of which in the energy plugin (kernel + bookkeeping)
    sumo_energy: bool = False
    dt_s: float = 1.0
    sumo_s: float = 0.0  # of the wall time, inside libsumo's simulationStep
    params: object = None  # the BusParameters the buses ran with, one row per bus of ``buses``
    sessions: pd.DataFrame | None = None  # every stop-charger session (ChargerBank.session_table)
    sumo_cpu_s: float = 0.0  # CPU time inside SUMO's step (the step loop's thread)
    plugin_cpu_s: float = 0.0  # CPU time in the plugin (the step loop's thread), writing the series included
    vehicles_mean: float = 0.0  # vehicles on the road (mean over every 10th step)
    writer_s: float = 0.0  # the time writing the series chunks (part of kernel_s)
    writer_cpu_s: float = 0.0  # CPU time writing the series chunks (part of plugin_cpu_s)
    bus_steps: int = 0  # steps booked, summed over the buses on the road
    peak_rss_mb: float = 0.0  # the simulation process's peak resident memory [MB]
    # the steps and bus-steps the loop's times are of (all, or those from measure_from_s on)
    timed_steps: int = 0
    timed_bus_steps: int = 0


def run_coupled(sumocfg, out_dir, *, vehicle_id: str | None = None, params=None, options=None, chargers=(),
                soc_start: float = 1.0, reserve_soc: float = 0.2, seed: int | None = 42, ambient_c: float | tuple = 20.0,
                sumo_energy: bool = False, chunk_steps: int = 3600, plugin: bool | str = True, end_s: float | None = None,
                progress: bool = False, sumo_options: dict | None = None, batch_steps: int = 60,
                timeout_s: float = 7200.0, jam_watch: bool | dict = True, trip_mass_kg: dict | None = None,
                trip_stops: dict | None = None, driver: str = DEFAULT_DRIVER,
                pacing=None, measure_from_s: float | None = None) -> CoupledRun:
    """Run a scenario with the energy plugin on every bus every step.

    sumocfg : the scenario's (or a run folder's) ``.sumocfg``, or a :class:`~ebussim.schedule.folder.Scenario`.
    vehicle_id : catalogue bus for every bus; default: the bus's SUMO vType id if the catalogue
        has it (``ebussim gtfs build`` names the vType after the catalogue bus).
    params : a :class:`~ebussim.energy.kernel.BusParameters` with one row per bus of the
        scenario's ``buses`` (in order of first departure), instead of the catalogue.
    chargers : :class:`~ebussim.simulation.chargers.Charger` list; stop chargers act here.
    reserve_soc : a bus below this SOC is recorded as stranded (and drives on).
    seed : SUMO's random seed (``None``: the configuration's).
    sumo_energy : also book SUMO's own per-step electricity (the vType needs SUMO's Energy
        model; used by the cross-check).
    plugin : False steps the same scenario in libsumo with no plugin (the benchmark's baseline);
        ``"read"`` does all the plugin's SUMO reading and event handling but no energy (the
        benchmark's floor: what any plugin pays before computing anything; no series, no energy).
    batch_steps : the kernel runs on blocks of at most this many buffered steps (identical
        numbers; a block also ends when a bus joins or leaves the road or a charger's offer
        changes, and near the reserve SOC every step is its own block). 1 = a kernel call per step.
    jam_watch : watch for gridlock (:class:`~ebussim.simulation.jam.JamWatch`; a dict gives its
        bounds): warnings come here as Python warnings, a bus that cannot finish its block
        stops the run with a SumoError. False: no watch (the default for ``plugin`` False or
        ``"read"``, the benchmark's baseline and floor).
    trip_mass_kg : {trip id: mass [kg]}, a load over the day (:class:`~ebussim.simulation.plugin.PluginConfig`):
        a bus has that mass from the trip's first stop to its last and its ``params`` mass between trips.
    trip_stops : {trip id: its number of stops} (the scenario's trips.csv ``stops``; default: read
        from ``sumocfg``'s folder): the last stop of a trip ends its load.
    driver : ``"schedule"`` (every leg paced to the timetable, :mod:`ebussim.simulation.pacing`)
        or ``"limit"`` (SUMO as built: the speed limit, then wait at the stop); ``pacing`` a
        :class:`~ebussim.simulation.pacing.PacingConfig` for ``schedule`` (None: its sourced
        defaults). Pacing runs in the plugin: with ``plugin=False`` SUMO drives at the limit.
    measure_from_s : the run's times (``wall_s``, ``sumo_s``, ``kernel_s``, their CPU twins, the
        writer's) and ``vehicles_mean`` count only the steps from this simulation time on
        (``timed_steps``, ``timed_bus_steps``); the steps before run as ever (a benchmark's warm-up).

    SIGINT/SIGTERM in this process (see :func:`ebussim.runfolder.stop_signals`) stop the child
    too: it flushes its series, and :class:`~ebussim.errors.RunStopped` says where it stopped.
    A failure inside the child that is not an input error is an InternalError whose log
    (``out_dir/error.log``) keeps the child's traceback.
    """
    from ebussim.energy.kernel import BusParameters, KernelOptions
    from ebussim.schedule.folder import Scenario, read_scenario

    if not isinstance(sumocfg, Scenario):
        path = Path(sumocfg).resolve()
        if not path.is_file():
            raise SumoError(f"{path}: no such SUMO configuration")
        sumocfg = path
    if not 0.0 <= soc_start <= 1.0:
        raise ParameterError(f"soc_start = {soc_start}: give a state of charge in [0, 1]")
    if not 0.0 <= reserve_soc < 1.0:
        raise ParameterError(f"reserve_soc = {reserve_soc}: give a state of charge in [0, 1)")
    if not (isinstance(batch_steps, int) and batch_steps >= 1):
        raise ParameterError(f"batch_steps = {batch_steps!r}: give a whole number of steps >= 1")
    if not (isinstance(chunk_steps, int) and chunk_steps >= 1):
        raise ParameterError(f"chunk_steps = {chunk_steps!r}: give a whole number of steps >= 1")
    driver = check_driver(driver)
    if pacing is not None and not isinstance(pacing, PacingConfig):
        raise ParameterError(f"pacing = {pacing!r}: give a PacingConfig (ebussim.simulation.pacing) or None")
    scen = read_scenario(sumocfg)
    cfg = scen.sumocfg
    vehicles = scen.buses
    if vehicles.empty:
        raise ScenarioError(f"{cfg}: no vehicle has a 'bus' parameter; build the scenario with ebussim gtfs build")
    first = vehicles.drop_duplicates("bus")
    names = list(first["bus"])
    bus_index = {b: i for i, b in enumerate(names)}
    if params is None:
        params = catalogue_params(first, vehicle_id)
    elif not isinstance(params, BusParameters) or params.n_buses != len(names):
        raise ParameterError(f"params: give BusParameters for the {len(names)} buses of {cfg.name} "
                             "(in the order of the scenario's buses, ebussim.schedule.folder.read_scenario(...).buses)")
    if plugin is True:
        from ebussim.energy.auxiliary import hvac_notices
        from ebussim.energy.kernel import hvac_keywords

        labels = [vehicle_id or vt for vt in first["vtype"]] if "vtype" in first else [f"bus {n}" for n in names]
        for note in hvac_notices(ambient_c, labels, **hvac_keywords(params)):
            warnings.warn(note, stacklevel=2)
    if plugin is not True and jam_watch is True:
        jam_watch = False  # the benchmark's baseline and floor measure SUMO and the reading alone
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    clear_series(out)  # a rerun into the same folder must not mix in another run's chunks
    bus_of_vehicle = {v: bus_index[b] for v, b in zip(vehicles["vehicle"], vehicles["bus"])}
    plugin_config = None
    if plugin:
        plugin_config = PluginConfig(
            bus_names=tuple(names), bus_of_vehicle=bus_of_vehicle, params=params, options=options or KernelOptions(),
            chargers=tuple(chargers), soc_start=float(soc_start), reserve_soc=float(reserve_soc),
            ambient_c=tuple(ambient_c) if isinstance(ambient_c, (tuple, list)) else float(ambient_c), elevation=scen.has_elevation, sumo_energy=bool(sumo_energy),
            chunk_steps=chunk_steps, batch_steps=batch_steps, read_only=plugin == "read",
            trip_mass_kg=dict(trip_mass_kg or {}),
            trip_stops=dict(trip_stops) if trip_stops is not None else _trip_stops(scen) if trip_mass_kg else {},
            unroaded_m={v: float(m) for v, m in zip(vehicles["vehicle"], vehicles["unroaded_deadhead_m"]) if m > 0},
            pacing=(pacing or PacingConfig()) if driver == "schedule" else None)
    # SUMO's own outputs into the output folder, never into the scenario (a shipped example).
    args = ["-c", str(cfg), "--no-warnings", "true", "--no-step-log", "true",
            "--stop-output", str(out / "stops.out.xml"), "--tripinfo-output", str(out / "tripinfo.out.xml")]
    if seed is not None:
        args += ["--seed", str(int(seed))]
    for k, v in (sumo_options or {}).items():
        args += [f"--{k}", str(v)]
    spec = SessionSpec(
        sumocfg=str(cfg), sumo_args=tuple(args), parent_pid=os.getpid(), out_dir=str(out), sumo_log=str(out / "sumo.log"),
        end_s=end_s, buses={v: names[b] for v, b in bus_of_vehicle.items()},
        jam_watch=None if jam_watch is False else dict(jam_watch if isinstance(jam_watch, dict) else {}),
        plugin=plugin_config, progress=bool(progress), progress_end_s=scen.end_s,
        measure_from_s=None if measure_from_s is None else float(measure_from_s))

    def lost(e: SumoError) -> SumoError:
        done = series_chunks(out)
        return SumoError(f"{e}; {len(done)} series chunk(s) in {out} are complete and readable "
                         "(ebussim.simulation.coupled.read_series)")

    status, r = run_session(spec, timeout_s=timeout_s, log_dir=out, on_lost=lost)
    if status == "stopped":
        n = r.get("chunks")  # the child's own count; a child killed while stopping sent none
        n = len(series_chunks(out)) if n is None else n
        raise RunStopped(f"simulation stopped at {clock(r.get('time_s'))} simulated; {n} series chunks kept in {out}")
    if r.buses is not None:
        r.buses.insert(1, "soc_start", float(soc_start))
    return CoupledRun(out, r.buses, r.events, r.chargers, r.stranded, [Path(s) for s in r.series], r.steps, r.begin_s,
                      r.end_s, r.wall_s, r.plugin_s, bool(sumo_energy), r.dt_s, r.sumo_s, params, r.sessions,
                      r.sumo_cpu_s, r.plugin_cpu_s, r.vehicles_mean, r.writer_s, r.writer_cpu_s, r.bus_steps, r.peak_rss_mb,
                      r.timed_steps, r.timed_bus_steps)


def _trip_stops(scen) -> dict:
    """{trip id: number of stops} from the scenario's trips table."""
    scen.require("trips", purpose="a load per trip (trip_mass_kg)")
    return dict(zip(scen.trips["trip_id"].astype(str), scen.trips["stops"].astype(int)))


def catalogue_params(first: pd.DataFrame, vehicle_id=None):
    """Kernel parameters for the buses of the scenario's ``buses`` (one row per bus): each bus's
    vType looked up in the vehicle catalogue, or ``vehicle_id`` for all of them."""
    from ebussim.errors import VehicleError
    from ebussim.vehicle import bus_parameters, get_vehicle

    cache = {}
    chosen = []
    for vt in first["vtype"]:
        key = vehicle_id or vt
        if key not in cache:
            try:
                cache[key] = get_vehicle(key)
            except VehicleError:
                if vehicle_id:
                    raise  # the id asked for is unknown, not the scenario's vType
                raise VehicleError(f"bus vType {vt!r} is not in the vehicle catalogue; give vehicle_id (--vehicle) "
                                   "with a catalogue bus, see `ebussim vehicles`") from None
        chosen.append(cache[key])
    return bus_parameters(chosen)
