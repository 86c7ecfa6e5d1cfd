"""The energy plugin: every SUMO step of every bus on the road goes through the energy kernel.

It runs inside the simulation child (:mod:`ebussim.simulation.session` calls :meth:`EnergyPlugin.step`
after every SUMO step). Buses are the vehicles with a ``bus`` parameter, as ``ebussim gtfs build``
writes them; everything else is background traffic and costs the plugin nothing. Per step:

1. buses that departed join the set on the road, buses that arrived leave it; state moves between
   the per-bus arrays and the compact ``road_*`` arrays of the buses on the road only when that set
   changes;
2. the speed (and, on networks with heights, the height) of every bus on the road that is not
   standing at a stop is read with libsumo's getters (cheaper for SUMO than subscriptions);
   the slope is dz/ds between consecutive positions (SUMO's own ``getSlope`` is unreliable on
   junction lanes); a teleporting bus (SUMO's invalid values) counts as standing and its jump
   is not booked;
3. the energy kernel advances all buses on the road from the speed of the last step to the speed
   now, with the charger power each one is offered. It runs on blocks of buffered steps
   (:func:`ebussim.energy.run_trace`, bit-identical to one :func:`ebussim.energy.step` call
   per step); a block ends at ``batch_steps`` or whenever a bus joins or leaves the road or a
   charger's offer changes, so each step is advanced with exactly its own inputs;
4. stop events (SUMO's stop-starting / stop-ending lists) are recorded (busStop, trip,
   arrival, departure: the trip table sums the series between them) and plug buses into the
   chargers of :mod:`ebussim.simulation.chargers`, whose target-SOC policy may extend the stop;
5. a bus whose SOC falls below ``reserve_soc`` is recorded as stranded (time, SOC, trip, last
   stop, and where it is when its block is evaluated) and drives on;
6. a vehicle that continues its bus after a deadhead the network has no road for books that
   deadhead on the bus's battery when it departs (:mod:`ebussim.simulation.deadhead`);
7. under the ``schedule`` driver (``pacing``), a bus that departs, leaves a stop or moves off
   after a halt gets its pace to the next stop (:class:`~ebussim.simulation.pacing.Pacer`);
   without it SUMO drives the buses at the limit.

SOC and the energy counters are per *bus*, so a bus that continues as a second SUMO vehicle
keeps its battery. If its next vehicle departs while the previous one is still on the road (the
previous trip ran late), both draw from the one battery: each starts from the bus's SOC when the
set on the road last changed and the bus's SOC then goes down by the sum of their drops (charger
energy likewise); one warning per bus (:attr:`EnergyPlugin.notices`, which the session passes on)
names the bus, both vehicles, when and for how long. The evaluated steps go to a
:class:`~ebussim.simulation.series.SeriesWriter` (written as a chunk every ``chunk_steps`` steps);
per-bus totals are summed per chunk there.

Sign convention (as everywhere in ebussim): battery power and current > 0 is discharge.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field, replace
from itertools import chain
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.constants import J_PER_KWH
from ebussim.energy.auxiliary import ambient_at
from ebussim.progress import clock_hms
from ebussim.simulation.deadhead import deadhead_times, unroaded_steps
from ebussim.simulation.series import ENERGY_TERMS, SERIES_FROM_KERNEL, SeriesWriter, step_amounts
from ebussim.simulation.stops import StopPlan

#: Columns of the stop-event and stranded tables (:meth:`EnergyPlugin.result`).
EVENT_COLUMNS = ["bus", "vehicle", "bus_stop", "trip_id", "arrive_s", "depart_s", "until_s", "extended_s"]
STRANDED_COLUMNS = ["bus", "vehicle", "time_s", "soc", "trip_id", "last_stop", "edge", "lane_pos_m", "x_m", "y_m", "lon",
                    "lat", "placed_s"]


@dataclass(frozen=True)
class PluginConfig:
    """What the energy plugin needs, pickled into the simulation child.

    bus_names : the buses, in the order of every per-bus array (and of ``params``' rows).
    bus_of_vehicle : SUMO vehicle id -> index into ``bus_names`` (a bus may be several vehicles).
    params, options : the kernel's BusParameters (one row per bus) and KernelOptions.
    chargers : stop chargers (:class:`~ebussim.simulation.chargers.Charger`).
    elevation : the net has heights (read z and book slopes); False: speeds only.
    sumo_energy : also book SUMO's own electricity every step (the cross-check).
    chunk_steps : steps per series chunk; batch_steps : at most this many steps per kernel call.
    trip_mass_kg : {trip id: the bus's mass on that trip [kg]} (a load over the day); the bus
        takes it when it reaches the trip's first stop and goes back to its ``params`` mass (the
        mass between trips) at the trip's last, the ``trip_stops[trip]``-th stop of that trip.
        Empty: every bus keeps its ``params`` mass all day.
    pacing : the ``schedule`` driver's :class:`~ebussim.simulation.pacing.PacingConfig`; None: the ``limit`` driver.
    """

    bus_names: tuple
    bus_of_vehicle: dict
    params: object
    options: object
    chargers: tuple = ()
    soc_start: float = 1.0
    reserve_soc: float = 0.2
    ambient_c: float | tuple = 20.0  # one value, or 24 hourly values (the hour's value every step)
    elevation: bool = False
    sumo_energy: bool = False
    chunk_steps: int = 3600
    batch_steps: int = 60
    read_only: bool = field(default=False)  # the benchmark's floor: read SUMO and handle stops, book no energy
    trip_mass_kg: dict = field(default_factory=dict)
    trip_stops: dict = field(default_factory=dict)
    #: SUMO vehicle -> the estimated distance [m] of the deadhead with no road before it, booked
    #: when it departs (:mod:`ebussim.simulation.deadhead`).
    unroaded_m: dict = field(default_factory=dict)
    pacing: object = None  # the schedule driver's PacingConfig (ebussim.simulation.pacing); None: SUMO drives at the limit


class EnergyPlugin:
    """The per-step state and work of the energy plugin inside the simulation child.

    Per step it only reads SUMO, calls the kernel and keeps references to the kernel's output
    arrays; sums, tables and minima are taken per chunk, vectorised over thousands of steps.
    ``ls`` is the running libsumo module, ``dt_s`` its step length, ``out_dir`` the run folder
    (series chunks go to ``out_dir/series``).
    """

    def __init__(self, ls, config: PluginConfig, out_dir, dt_s: float):
        from ebussim.energy import run_trace
        from ebussim.energy.kernel import refused_regen_to_friction
        from ebussim.simulation.chargers import ChargerBank

        cfg = config
        self.ls = ls
        self.out_dir = Path(out_dir)
        self.dt_s = float(dt_s)
        self.read_only = bool(cfg.read_only)
        self.bus_names = list(cfg.bus_names)
        self.bus_of_vehicle = dict(cfg.bus_of_vehicle)
        self.params = cfg.params
        self.options = cfg.options
        self.ambient_c = cfg.ambient_c if isinstance(cfg.ambient_c, tuple) else float(cfg.ambient_c)
        self.reserve_soc = float(cfg.reserve_soc)
        self.chunk_steps = int(cfg.chunk_steps)
        self.sumo_energy = bool(cfg.sumo_energy)
        self.elevation = bool(cfg.elevation)
        self.batch_steps = int(cfg.batch_steps)
        self.run_trace = run_trace
        self.refused_regen_to_friction = refused_regen_to_friction
        # buffered steps of the current set on the road (one kernel block): speeds, times, heights, SUMO's power.
        # Speeds are kept as SUMO gave them, plain lists (one a step) of the buses read; a step that read only
        # some (the others stand at stops) has its selection in ``buf_sel`` {step in the block: the moving_j
        # list}, a step not in it is a whole row. The block's array is built once in _evaluate (a numpy array
        # a step cost more than reading the buses).
        self.buf_speed_mps: list = []
        self.buf_sel: dict = {}
        self.buf_time_s: list = []
        self.buf_z_m: list = []  # with heights: the heights read, as the speeds
        self.buf_sumo_power_w: list = []
        n = len(self.bus_names)
        self.n_buses = n
        self.soc = np.full(n, float(cfg.soc_start))
        self.charged_j = np.zeros(n)  # DC energy from chargers, per bus (for the charger sessions)
        self.offer_dc_w = np.zeros(n)  # DC power a charger offers
        self.teleports = np.zeros(n, dtype=int)
        self.first_depart_s = np.full(n, np.nan)
        self.last_arrive_s = np.full(n, np.nan)
        self.stranded_flag = np.zeros(n, dtype=bool)
        self.vehicles_left = np.bincount(list(self.bus_of_vehicle.values()), minlength=n)  # still to arrive
        self.totals: dict = {}  # per bus, the sums of step_amounts over the series
        self.unroaded_m = dict(cfg.unroaded_m)
        self.unroaded = np.zeros((n, 3))  # per bus: unroaded deadheads booked, their distance [m] and needed energy [J]
        self.soc_min = self.soc.copy()
        self.on_road: list[str] = []  # SUMO vehicle ids on the road, in the order of the road_* arrays
        self.last_state: dict = {}  # SUMO vehicle -> (speed [m/s], height [m], valid) at its last step
        # Values are read with libsumo's direct getters, not subscriptions: subscribed values
        # cost SUMO time inside every step, a getter only when called. A bus standing at a stop
        # has speed 0 until the stop ends and is not read meanwhile, except for the SUMO
        # cross-check, which reads SUMO's own energy every step.
        # libsumo's own C functions where the module has them (its Python wrappers add ~0.3 us a call);
        # a stand-in for libsumo (the tests) gives its getters.
        raw = getattr(ls, "_libsumo", None)
        self.get_speed = getattr(raw, "vehicle_getSpeed", None) or ls.vehicle.getSpeed
        self.get_position3d = getattr(raw, "vehicle_getPosition3D", None) or ls.vehicle.getPosition3D  # height: [-1]
        self.get_energy = ls.vehicle.getElectricityConsumption
        # A bus on the road as two SUMO vehicles at once (its next trip's vehicle departed before the
        # previous one arrived): SOC at gather, per slot, so both vehicles' drops come off the one battery.
        self.gather_soc = np.zeros(0)
        self.gather_charged_j = np.zeros(0)
        self.road_shared = False  # some bus is on the road twice
        self.overlap: dict = {}  # bus -> [earlier vehicle, later vehicle, since [s]] of its first overlap, until warned
        self.overlap_warned: set = set()
        self.notices: list[str] = []  # warnings for the parent (the session forwards them)
        self.bus_steps = 0  # steps booked, summed over the buses on the road
        self.skip_standing = not self.sumo_energy
        self.at_stop: set = set()  # vehicles standing at a stop (not read)
        # The buses read each step: their slots in the road_* arrays (ascending, a plain list) and ids. A stop
        # starting or ending edits them (a new list each time: ``buf_sel`` keeps the old one for the buffered
        # steps); a change of the set on the road rebuilds them (``moving_dirty``). Rebuilding at every stop
        # event (0.4 a step) cost 8 us a step on Cairns, a sixth of the reading-only floor.
        self.moving_dirty = True
        self.moving_j: list = []
        self.moving_vehicles: list = []
        self.moving_all = True
        self.open_stop: dict[str, dict] = {}
        self.events: list[dict] = []
        self.stranded: list[dict] = []
        self.series = SeriesWriter(self.out_dir, self.bus_names, sumo_energy=self.sumo_energy)
        self.road_fresh = False  # some bus on the road has no valid last position (new, or teleported)
        self.bank = ChargerBank(list(cfg.chargers))
        self.stops = StopPlan(ls)  # each bus vehicle's stops, read when it departs
        self.pacer = None
        if cfg.pacing is not None:
            from ebussim.simulation.pacing import Pacer

            self.pacer = Pacer(ls, cfg.pacing, self.stops)
        # the compact arrays of the buses on the road (set by _gather)
        self.road_bus = np.zeros(0, dtype=np.intp)
        self.road_soc = np.zeros(0)
        self.road_charged_j = np.zeros(0)
        self.road_speed_mps = np.zeros(0)
        self.road_height_m = np.zeros(0)
        self.road_offer_w = np.zeros(0)
        self.road_valid = np.zeros(0, dtype=bool)
        self.road_params = None
        self.road_slot: dict = {}
        # A load over the day: each bus's mass now, its trip and the stops of that trip it reached
        self.trip_mass_kg = dict(cfg.trip_mass_kg)
        self.trip_stops = dict(cfg.trip_stops)
        self.mass_kg = np.array(self.params.mass_kg, dtype=float)  # writable: the params' own are read-only
        self.bus_trip: list = [None] * n
        self.bus_trip_stops = np.zeros(n, dtype=int)
        self._gather()
        if n and not self.read_only:
            # The kernel's one-time start (a compiled kernel loads its machine code on the first call of a
            # process, per kind of input) belongs to the run's start, not to its first block: one one-step call on
            # the whole fleet with the inputs _evaluate gives (arrays of slope, charger offer and SOC; the air as
            # there). It also derives the fleet's per-bus constants once, which every selection of the buses on
            # the road then takes its rows of (BusParameters.select) instead of deriving its own.
            air = self.ambient_c if isinstance(self.ambient_c, float) else ambient_at(self.ambient_c, np.zeros(1))[:, None]
            self.run_trace(self.params, np.zeros((2, n)), self.dt_s, slope_rad=np.zeros((1, n)), ambient_c=air,
                           charger_power_w=np.zeros(n), soc_start=np.full(n, 0.5), options=self.options)

    @property
    def series_files(self) -> list:
        """The series chunks written so far (paths as strings)."""
        return self.series.files

    def lowest_soc(self) -> float:
        """The lowest SOC of any bus now (for the progress line)."""
        return float(min(self.soc.min(), self.road_soc.min() if len(self.road_soc) else 1.0))

    # -- moving state between the per-bus arrays and the compact arrays of the active buses --
    def _scatter(self):
        """Write the road_* arrays back into the per-bus arrays (before the set on the road changes)."""
        if self.road_shared:  # a bus on the road twice: every vehicle's drop comes off the one battery
            self.soc[self.road_bus] = self.gather_soc
            np.subtract.at(self.soc, self.road_bus, self.gather_soc - self.road_soc)
            self.charged_j[self.road_bus] = self.gather_charged_j
            np.add.at(self.charged_j, self.road_bus, self.road_charged_j - self.gather_charged_j)
        elif len(self.road_bus):
            self.soc[self.road_bus] = self.road_soc
            self.charged_j[self.road_bus] = self.road_charged_j
        for j, v in enumerate(self.on_road):
            self.last_state[v] = (float(self.road_speed_mps[j]), float(self.road_height_m[j]), bool(self.road_valid[j]))

    def _gather(self):
        """Build the road_* arrays of the buses on the road now (after the set changed)."""
        i = np.array([self.bus_of_vehicle[v] for v in self.on_road], dtype=np.intp)
        self.road_bus = i
        self.road_soc = self.soc[i]
        self.road_charged_j = self.charged_j[i]
        self.road_shared = len(i) > 0 and bool((np.bincount(i, minlength=self.n_buses)[i] > 1).any())
        if self.road_shared:  # copies: road_charged_j is added to in place
            self.gather_soc = self.road_soc.copy()
            self.gather_charged_j = self.road_charged_j.copy()
        last = [self.last_state[v] for v in self.on_road]
        self.road_speed_mps = np.array([x[0] for x in last], dtype=float)
        self.road_height_m = np.array([x[1] for x in last], dtype=float)
        self.road_valid = np.array([x[2] for x in last], dtype=bool)
        self.road_fresh = not self.road_valid.all()
        self.road_params = self.params.select(i)
        if self.trip_mass_kg:
            self.road_params = replace(self.road_params, mass_kg=self.mass_kg[i])
        self.road_offer_w = self.offer_dc_w[i] / self.road_params.charge_efficiency  # the kernel applies the bus's efficiency
        self.road_slot = {v: j for j, v in enumerate(self.on_road)}
        self.moving_dirty = True

    def _set_offer(self, changes: dict):
        """Apply the charger bank's new DC offers {bus: W}; a target-SOC charger may extend the stop."""
        for b, p in changes.items():
            self.offer_dc_w[b] = p
        if changes and len(self.road_bus):
            self.road_offer_w = self.offer_dc_w[self.road_bus] / self.road_params.charge_efficiency
        for b, p in changes.items():
            st = self.bank.where.get(b)
            if p > 0 and st is not None and st.charger.target_soc is not None:
                self._extend_dwell(b, st.charger)

    def _extend_dwell(self, b: int, charger):
        """The dwell policy: keep the bus at the stop until it could reach the charger's target
        SOC at full power (at most ``max_extension_s`` past its timetabled departure)."""
        hits = np.flatnonzero(self.road_bus == b)
        if not len(hits):
            return
        j = int(next((k for k in hits if self.on_road[k] in self.open_stop), hits[0]))  # a bus on the road twice: the one at the stop
        v = self.on_road[j]
        ev = self.open_stop.get(v)
        soc = float(self.road_soc[j])
        if ev is None or soc >= charger.target_soc:
            return
        p = self.road_params
        energy_j = (charger.target_soc - soc) * float(p.battery_capacity_as[j] * p.ocv_table_v[j].mean())
        power_w = min(charger.power_w, float(p.max_charge_power_w[j]))
        t_now = self.ls.simulation.getTime()
        until = ev["until_s"] if np.isfinite(ev["until_s"]) else t_now
        new_end = min(t_now + charger.connect_s + energy_j / power_w, until + charger.max_extension_s)
        if new_end <= until:
            return
        # SUMO ends a stop at max(arrival + duration, until): both move.
        self.ls.vehicle.setStopParameter(v, 0, "duration", f"{new_end - ev['arrive_s']:.0f}")
        self.ls.vehicle.setStopParameter(v, 0, "until", f"{new_end:.0f}")
        ev["extended_s"] = new_end - until

    def _trip_stop(self, b: int, trip_id: str) -> None:
        """Bus ``b`` reached a stop of trip ``trip_id``: its first takes the trip's mass, its last
        (the ``trip_stops``-th) gives the bus its mass between trips back. Each change evaluates
        the buffered steps first (they were driven with the old mass) and builds new road
        parameters, so the kernel's cached per-bus constants are derived afresh."""
        if trip_id != self.bus_trip[b]:
            self.bus_trip[b] = trip_id
            self.bus_trip_stops[b] = 0
            if trip_id in self.trip_mass_kg:
                self._set_mass(b, self.trip_mass_kg[trip_id])
        self.bus_trip_stops[b] += 1
        if self.bus_trip_stops[b] >= self.trip_stops.get(trip_id, math.inf):
            self._set_mass(b, float(self.params.mass_kg[b]))

    def _set_mass(self, b: int, mass_kg: float) -> None:
        if self.mass_kg[b] == mass_kg:
            return
        self._evaluate()
        self.mass_kg[b] = mass_kg
        if len(self.road_bus) and (self.road_bus == b).any():
            self.road_params = replace(self.road_params, mass_kg=self.mass_kg[self.road_bus])

    def _charged(self, b: int) -> float:
        """DC energy bus ``b`` has taken from chargers so far [J] (what the charger sessions count)."""
        hits = np.flatnonzero(self.road_bus == b)
        return float(self.road_charged_j[hits[0]] if len(hits) else self.charged_j[b])

    # -- the step --
    def step(self, t: float, arrived) -> None:
        """Book the SUMO step that ended at ``t`` (``arrived``: SUMO's arrived vehicles of this step)."""
        ls = self.ls
        dep = ls.simulation.getDepartedIDList()
        if dep:
            dep = [v for v in dep if v in self.bus_of_vehicle]  # cars cost nothing
        if arrived:
            arrived = [v for v in arrived if v in self.road_slot]
        if dep or arrived:
            self._evaluate()  # the buffered steps belong to the old set of buses on the road
            self._scatter()
            for v in arrived:
                ov = self.overlap.get(self.bus_of_vehicle[v])
                if ov is not None and v in ov[:2]:
                    self._overlap_notice(self.bus_of_vehicle[v], t, v)
                self.at_stop.discard(v)
                if v in self.open_stop:  # arrived while standing at its last stop
                    self._stop_end(v, t)
                self.on_road.remove(v)
                self.last_arrive_s[self.bus_of_vehicle[v]] = t
                self.vehicles_left[self.bus_of_vehicle[v]] -= 1
                self.last_state.pop(v, None)
                self.stops.arrive(v)
                if self.pacer is not None:
                    self.pacer.arrive(v)
            for v in dep:
                b = self.bus_of_vehicle[v]
                other = next((u for u in self.on_road if self.bus_of_vehicle[u] == b), None)
                if other is not None and b not in self.overlap and b not in self.overlap_warned:
                    self.overlap[b] = [other, v, t]
                if v in self.unroaded_m and not self.read_only:
                    self._book_unroaded(v, t)
                self.on_road.append(v)
                if math.isnan(self.first_depart_s[b]):
                    self.first_depart_s[b] = t
                self.last_state[v] = (0.0, 0.0, False)
                self.stops.depart(v)
                if self.pacer is not None:
                    self.pacer.depart(v, t)
            self._gather()
        for v in ls.simulation.getStartingTeleportIDList():
            if v in self.bus_of_vehicle:
                self.teleports[self.bus_of_vehicle[v]] += 1
        # A stop that ended in this step unplugs before the kernel books the step (the bus is
        # moving off); a stop that started plugs in after it (the bus was still braking in).
        for v in ls.simulation.getStopEndingVehiclesIDList():
            if v in self.open_stop:
                self._stop_end(v, t)
                if self.pacer is not None:
                    self.pacer.leave(v, t)
        if self.on_road:
            self.bus_steps += len(self.on_road)
            self._energy(t, len(self.on_road))
        for v in ls.simulation.getStopStartingVehiclesIDList():
            if v in self.road_slot:
                self._stop_start(v, t)
        if self.bank.timers and min(x[0] for x in self.bank.timers) <= t:
            self._evaluate()
            self._set_offer(self.bank.tick(t, self._charged))

    def _energy(self, t: float, m: int):
        """Read the active buses' speed (and height) for this step; the kernel runs on the
        buffered steps in :meth:`_evaluate`.

        Speeds and heights stay plain lists (one a step, of the buses read) until the block is
        evaluated; the block's arrays, SUMO's invalid values of a teleporting bus and the heights
        of the buses not read are handled there, for all its steps at once (per-step numpy
        handling of the heights cost 30-100 us of a 220-280 us plugin step on MoST's morning).
        SUMO's own energy (the cross-check) is one array a step."""
        if self.moving_dirty:  # the buses on the road that are not standing at a stop
            at_stop = self.at_stop
            self.moving_j = [j for j, v in enumerate(self.on_road) if v not in at_stop]
            self.moving_vehicles = [self.on_road[j] for j in self.moving_j]
            self.moving_all = len(self.moving_j) == m
            self.moving_dirty = False
        sp = list(map(self.get_speed, self.moving_vehicles))
        if not self.moving_all:
            self.buf_sel[len(self.buf_time_s)] = self.moving_j
        self.buf_speed_mps.append(sp)
        if self.elevation:
            self.buf_z_m.append([p[-1] for p in map(self.get_position3d, self.moving_vehicles)])
        if self.sumo_energy:
            e = np.fromiter(map(self.get_energy, self.on_road), float, m)
            self.buf_sumo_power_w.append(np.where(e > -1e9, e, 0.0) * (3600.0 / self.dt_s))  # Wh a step -> W
        self.buf_time_s.append(t)
        if self.pacer is not None and t >= self.pacer.next_check_s:  # buses moving off after a halt between stops
            self.pacer.starts(sp, self.moving_vehicles, t, self.road_bus)
        if len(self.buf_time_s) >= self.batch_steps:
            self._evaluate()

    def _block_index(self):
        """Where the buffered values go in a block's array: (row, column) index arrays of every value
        read, in the order the lists hold them (row 0 is the value before the block), or None when
        every step read every bus. One pair for the speeds and the heights: the fancy assignment a run
        of steps with the same selection made before cost more than the kernel on MoST, whose stop
        events change the selection every few steps."""
        if not self.buf_sel:
            return None
        n_steps = len(self.buf_time_s)
        every = range(len(self.road_bus))
        sels = [self.buf_sel.get(k, every) for k in range(n_steps)]
        lengths = np.fromiter(map(len, sels), np.intp, n_steps)
        cols = np.fromiter(chain.from_iterable(sels), np.intp, int(lengths.sum()))
        return np.repeat(np.arange(1, n_steps + 1), lengths), cols

    def _block(self, values: list, first, fill: float, index):
        """The buffered steps' ``values`` (a list a step, of the buses read then) as one
        (steps + 1) x m array, row 0 ``first`` (the value before the block), ``fill`` where a bus was
        not read; ``index`` from :meth:`_block_index`."""
        n_steps, m = len(values), len(first)
        out = np.full((n_steps + 1, m), fill)
        out[0] = first
        if index is None:
            out[1:] = np.fromiter(chain.from_iterable(values), float, n_steps * m).reshape(n_steps, m)
        else:
            out[index] = np.fromiter(chain.from_iterable(values), float, len(index[1]))
        return out

    def _height_change(self, invalid, index):
        """The buffered steps' height changes [m] (steps x m) from the heights read, and the road
        arrays' heights and validity moved to the block's end.

        A bus not read (standing at a stop) or with SUMO's invalid values (``invalid``: teleporting)
        keeps its last height; a step with no valid position before it (a bus new on the road, or
        back from a teleport) books no height change (its jump is not a slope)."""
        z = self._block(self.buf_z_m, self.road_height_m, np.nan, index)
        z[1:][invalid] = np.nan
        rows = np.where(np.isnan(z), 0, np.arange(len(z))[:, None])  # row 0 (the height before) is never NaN
        np.maximum.accumulate(rows, axis=0, out=rows)
        z = np.take_along_axis(z, rows, axis=0)  # each NaN takes the last height before it
        valid = ~invalid
        booked = valid.copy()
        booked[0] &= self.road_valid
        booked[1:] &= valid[:-1]
        dz = np.where(booked, z[1:] - z[:-1], 0.0)
        self.road_height_m = z[-1].copy()
        self.road_valid = valid[-1].copy()
        self.road_fresh = not self.road_valid.all()
        return dz

    def _evaluate(self):
        """Run the energy kernel over the buffered steps of the current active set.

        :func:`ebussim.energy.run_trace` on the block of steps gives the same numbers, bit for
        bit, as :func:`ebussim.energy.step` called once per step (a test of the energy core
        checks this); a block ends whenever the set of buses on the road or a charger's offer
        changes, so every step sees the SOC, speed and charger it would see step by step.
        """
        n_steps = len(self.buf_time_s)
        if not n_steps:
            return
        m = len(self.road_bus)
        if self.read_only:  # the benchmark's floor: read, book nothing
            self._clear()
            return
        dt = self.dt_s
        index = self._block_index()
        speed = self._block(self.buf_speed_mps, self.road_speed_mps, 0.0, index)
        invalid = speed[1:] < -1.0  # SUMO's invalid values (a teleporting bus): standing
        speed[1:][invalid] = 0.0
        if self.elevation:
            # Slope from the height change over SUMO's (Euler) position update v1 dt.
            grade = self._height_change(invalid, index) / np.maximum(speed[1:] * dt, 1e-3)
            np.clip(grade, -0.5, 0.5, out=grade)
            slope = np.arcsin(grade)
        else:
            slope = np.zeros((n_steps, m))
        r = self.run_trace(self.road_params, speed, dt, slope_rad=slope, ambient_c=self.step_ambient_c(),
                           charger_power_w=self.road_offer_w,
                           soc_start=self.road_soc, options=self.options)
        soc = r["soc"]
        braking = self.refused_regen_to_friction(r)  # refused regeneration goes to the friction brakes, as in the cycle table
        columns = {"speed_start_mps": speed[:-1], "speed_mps": speed[1:], "slope_rad": slope, "soc": soc,
                   **{col: r[key] for col, key in SERIES_FROM_KERNEL},
                   "regen_power_w": braking["regen_electric_w"], "friction_brake_power_w": braking["friction_brake_power_w"]}
        self.series.add(self.buf_time_s, self.road_bus, columns,
                        np.asarray(self.buf_sumo_power_w) if self.sumo_energy else None)
        if self.bank.at_stop:
            self.road_charged_j += r["charger_used_w"].sum(axis=0) * dt
        self.road_soc = soc[-1].copy()
        self.road_speed_mps = speed[-1].copy()
        if soc.min() < self.reserve_soc:
            self._strand(soc)
        self._clear()

    def _clear(self):
        for buf in (self.buf_speed_mps, self.buf_sel, self.buf_time_s, self.buf_z_m, self.buf_sumo_power_w):
            buf.clear()

    def _stop_start(self, v: str, t: float):
        """Vehicle ``v`` started a stop: record the event, stop reading it, plug it in at a charger."""
        sd = self.stops.reached(v)  # the stop from the plan read at departure (checked against SUMO's busStop id)
        if sd is None:
            return
        b = self.bus_of_vehicle[v]
        ev = {"bus": self.bus_names[b], "vehicle": v, "bus_stop": sd.bus_stop, "trip_id": sd.trip_id,
              "arrive_s": t, "depart_s": np.nan, "until_s": sd.until_s if sd.until_s > -1e9 else np.nan}
        self.open_stop[v] = ev
        self.events.append(ev)
        if self.trip_mass_kg:
            self._trip_stop(b, sd.trip_id)
        if self.skip_standing:
            self.at_stop.add(v)
            self._moving_edit(v, False)
        if sd.bus_stop in self.bank.at_stop:
            self._evaluate()  # the charger books energy up to now
            self._set_offer(self.bank.arrive(b, sd.bus_stop, t, self._charged(b)))

    def _moving_edit(self, v: str, read: bool) -> None:
        """Vehicle ``v`` (on the road) is read again (``read``) or no more: edit the moving selection."""
        if self.moving_dirty:  # rebuilt at the next step anyway
            return
        j = self.road_slot[v]
        mj = self.moving_j
        i = bisect.bisect_left(mj, j)
        there = i < len(mj) and mj[i] == j
        if read and not there:
            self.moving_j = mj[:i] + [j] + mj[i:]
            self.moving_vehicles = self.moving_vehicles[:i] + [v] + self.moving_vehicles[i:]
        elif there and not read:
            self.moving_j = mj[:i] + mj[i + 1:]
            self.moving_vehicles = self.moving_vehicles[:i] + self.moving_vehicles[i + 1:]
        self.moving_all = len(self.moving_j) == len(self.on_road)

    def _stop_end(self, v: str, t: float):
        """Vehicle ``v`` left its stop: close the event, read it again, unplug it."""
        ev = self.open_stop.pop(v)
        if v in self.at_stop:
            self.at_stop.discard(v)
            self._moving_edit(v, True)
        ev["depart_s"] = t
        b = self.bus_of_vehicle[v]
        if b in self.bank.where:
            self._evaluate()
            self._set_offer(self.bank.depart(b, t, self._charged(b), self._charged))

    def step_ambient_c(self):
        """The ambient temperature of the buffered steps: the one value, or the hour's value of
        the profile at each step's time (shape (steps, 1), the same for every bus)."""
        if isinstance(self.ambient_c, float):
            return self.ambient_c
        return ambient_at(self.ambient_c, np.asarray(self.buf_time_s, dtype=float))[:, None]

    def _strand(self, soc):
        """Buses whose SOC fell below the reserve in the evaluated steps ``soc`` (steps x buses).

        ``time_s``, ``soc``, ``trip_id`` and ``last_stop`` are those of the step it happened;
        the position (edge, x/y, lon/lat) is read when the block is evaluated, ``placed_s``
        (at most ``batch_steps`` later)."""
        low = (soc < self.reserve_soc) & ~self.stranded_flag[self.road_bus]
        ls = self.ls
        for j in np.flatnonzero(low.any(axis=0)):
            k = int(np.argmax(low[:, j]))
            b = int(self.road_bus[j])
            v = self.on_road[j]
            self.stranded_flag[b] = True
            try:
                x, y = ls.vehicle.getPosition(v)
                edge, lane_pos_m = ls.vehicle.getRoadID(v), ls.vehicle.getLanePosition(v)
            except Exception:  # it left the network in the step that evaluates it (arrived): no position any more
                x = y = lane_pos_m = np.nan
                edge = ""
            try:
                lon, lat = ls.simulation.convertGeo(x, y) if np.isfinite(x) else (np.nan, np.nan)
            except Exception:  # a network without a projection
                lon, lat = np.nan, np.nan
            last = next((e for e in reversed(self.events) if e["vehicle"] == v and e["arrive_s"] <= self.buf_time_s[k]), {})
            self.stranded.append({"bus": self.bus_names[b], "vehicle": v, "time_s": self.buf_time_s[k], "soc": float(soc[k, j]),
                                  "trip_id": last.get("trip_id", ""), "last_stop": last.get("bus_stop", ""),
                                  "edge": edge, "lane_pos_m": lane_pos_m, "x_m": x, "y_m": y, "lon": lon, "lat": lat,
                                  "placed_s": self.buf_time_s[-1]})

    def _book_unroaded(self, v: str, t: float):
        """Vehicle ``v`` departs after a deadhead the network has no road for: drive it through the
        kernel on its bus's battery (per-bus arrays: called between ``_scatter`` and ``_gather``)."""
        b = self.bus_of_vehicle[v]
        # the bus's mass and the hour's air as they are when it sets off (a load over the day, an hourly profile)
        params = replace(self.params.select(np.array([b], dtype=np.intp)), mass_kg=self.mass_kg[[b]])
        ambient_c = float(ambient_at(self.ambient_c, t))
        cols = unroaded_steps(self.run_trace, params, float(self.soc[b]), float(self.unroaded_m[v]), self.dt_s,
                              ambient_c, self.options)
        n = len(cols["soc"])
        times = deadhead_times(n, self.dt_s, t, self.last_arrive_s[b])
        self.series.add(list(times), np.array([b], dtype=np.intp), cols, np.zeros((n, 1)) if self.sumo_energy else None)
        soc = cols["soc"][:, 0]
        self.soc[b] = float(soc[-1])
        needed_w = cols["traction_power_w"] + cols["auxiliary_power_w"] - cols["regen_power_w"]
        self.unroaded[b] += (1.0, float(cols["speed_mps"].sum()) * self.dt_s, float(needed_w.sum()) * self.dt_s)
        low = np.flatnonzero(soc < self.reserve_soc)
        if len(low) and not self.stranded_flag[b]:
            k = int(low[0])
            self.stranded_flag[b] = True
            self.stranded.append({"bus": self.bus_names[b], "vehicle": v, "time_s": float(times[k]), "soc": float(soc[k]),
                                  "trip_id": "", "last_stop": "(unroaded deadhead)", "edge": "", "lane_pos_m": np.nan,
                                  "x_m": np.nan, "y_m": np.nan, "lon": np.nan, "lat": np.nan, "placed_s": t})

    def _overlap_notice(self, b: int, t: float, arrived: str | None) -> None:
        """Bus ``b``'s first overlap (two of its vehicles on the road at once) ended at ``t``
        (``arrived`` left the network; None: the run ended first): one warning for the bus."""
        earlier, later, since = self.overlap.pop(b)
        self.overlap_warned.add(b)
        until = f"until {arrived} arrived at {clock_hms(t)}" if arrived else f"until the run ended at {clock_hms(t)}"
        self.notices.append(
            f"bus {self.bus_names[b]}: vehicle {later} departed at {clock_hms(since)} while vehicle {earlier} of the same bus "
            f"was still on the road (its trip ran late); both drew from the one battery for {t - since:.0f} s, {until}. "
            "Both vehicles' energy is booked on the bus (its series has two rows a step meanwhile); give the bus more "
            "layover or another bus for the later trip (further overlaps of this bus are not reported)")

    # -- output --
    def flush(self):
        """Evaluate the buffered steps and write the series since the last flush as one chunk."""
        self._evaluate()
        self.series.flush(on_rows=self._add_totals)

    def _add_totals(self, codes, d):
        """Add a chunk's rows (bus codes, series columns) to the per-bus totals and SOC minima."""
        for k, x in step_amounts(d, self.dt_s, self.options.gravity_mps2).items():
            add = np.bincount(codes, weights=x, minlength=self.n_buses)
            self.totals[k] = self.totals[k] + add if k in self.totals else add
        np.minimum.at(self.soc_min, codes, d["soc"])

    def finish(self, t_s: float, begin_s: float):
        """End of the run at ``t_s``: the last chunk written, the charger sessions closed. Returns
        (buses, events, stranded, chargers, sessions): :meth:`result`, the charger bank's table and
        every charger session."""
        self.flush()
        for b in list(self.overlap):
            self._overlap_notice(b, t_s, None)
        self.bank.close(t_s, self._charged)
        buses, events, stranded = self.result()
        return buses, events, stranded, self.bank.table(t_s - begin_s), self.bank.session_table(self.bus_names)

    def result(self):
        """The run's tables: per bus (energies [kWh], distance, SOC, counters), the stop events, the stranded."""
        self._scatter()
        zero = np.zeros(self.n_buses)
        tot = {k: self.totals.get(k, zero) for k in (*ENERGY_TERMS, "charge_as", "distance_m", "v3_dt", "ke_pos_j_per_kg",
                                                     "halts", "moving_s")}
        kwh = lambda k: tot[k] / J_PER_KWH  # noqa: E731
        buses = pd.DataFrame({
            "bus": self.bus_names, "terminal_energy_kwh": kwh("terminal"), "traction_kwh": kwh("traction"),
            "regen_kwh": kwh("regen"), "auxiliary_kwh": kwh("auxiliary"), "loss_kwh": kwh("loss"),
            "charged_kwh": kwh("charged"), "chemical_energy_kwh": kwh("chemical"), "unmet_kwh": kwh("unmet"),
            "braking_kwh": kwh("braking"), "friction_kwh": kwh("friction"),
            "charge_ah": tot["charge_as"] / 3600.0, "distance_km": tot["distance_m"] / 1000.0, "v3_dt": tot["v3_dt"],
            "ke_pos_j_per_kg": tot["ke_pos_j_per_kg"], "halts": tot["halts"].astype(int), "moving_s": tot["moving_s"],
            "sumo_kwh": kwh("sumo"), "soc_min": self.soc_min, "soc_end": self.soc,
            "teleports": self.teleports, "first_depart_s": self.first_depart_s, "last_arrive_s": self.last_arrive_s,
            "stranded": self.stranded_flag, "home": self.vehicles_left == 0,
            "unroaded_deadheads": self.unroaded[:, 0].astype(int), "unroaded_deadhead_km": self.unroaded[:, 1] / 1000.0,
            "unroaded_deadhead_kwh": self.unroaded[:, 2] / J_PER_KWH,
        })
        events = pd.DataFrame(self.events, columns=EVENT_COLUMNS)
        events["extended_s"] = events["extended_s"].fillna(0.0)
        stranded = pd.DataFrame(self.stranded, columns=STRANDED_COLUMNS)
        return buses, events, stranded
