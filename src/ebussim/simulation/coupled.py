"""The energy plugin in the traffic simulation: every SUMO step of every bus on the road goes through the energy kernel.

libsumo runs the scenario in a child process (one simulation per process; see
:mod:`ebussim.simulation.session`). Buses are the vehicles with a ``bus`` parameter, as
``ebussim gtfs build`` writes them; everything else is background traffic and costs the
plugin nothing. Per step:

1. buses that departed join the active set, buses that arrived leave it; state moves between
   the per-bus arrays and the compact arrays of the buses on the road only when that set
   changes;
2. the speed (and, on networks with heights, the height) of every active bus that is not
   standing at a stop is read with libsumo's getters (cheaper for SUMO than subscriptions);
   the slope is Δz/Δs between consecutive positions (SUMO's own ``getSlope`` is unreliable on
   junction lanes); a teleporting bus (SUMO's invalid values) counts as standing and its jump
   is not booked;
3. the energy kernel advances all active buses from the speed of the last step to the speed
   now, with the charger power each one is offered. It runs on blocks of buffered steps
   (:func:`ebussim.energy.run_trace`, bit-identical to one :func:`ebussim.energy.step` call
   per step); a block ends at ``batch_steps`` or whenever a bus joins or leaves the road or a
   charger's offer changes, so each step is advanced with exactly its own inputs;
4. stop events (SUMO's stop-starting / stop-ending lists) are recorded (busStop, trip,
   arrival, departure: the trip table sums the series between them) and plug buses into the
   chargers of :mod:`ebussim.simulation.chargers`, whose target-SOC policy may extend the stop;
5. a bus whose SOC falls below ``reserve_soc`` is recorded as stranded (time, SOC, trip, last
   stop, and where it is when its block is evaluated) and drives on.

SOC and the energy counters are per *bus*, so a bus that continues as a second SUMO vehicle
keeps its battery. The per-step series is flushed to Parquet every ``chunk_steps`` steps into
``series/part-NNNNNN.parquet`` (one schema, so ``pd.read_parquet("RUN/series")`` reads the
folder as one dataset; each file is written whole under a hidden name, which dataset readers
skip, then renamed into place, so a killed run leaves only readable chunks).

Sign convention (as everywhere in ebussim): battery power and current > 0 is discharge.
"""

from __future__ import annotations

import math
import multiprocessing as mp
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from lxml import etree

from ebussim.errors import ParameterError, RunStopped, SumoError
from ebussim.simulation.session import child_failure, child_start, clock, raise_child_failure, start_child
from ebussim.simulation.session import wait_for_child as _wait

INVALID = -1073741824.0
J_PER_KWH = 3.6e6

#: The run folder's subfolder of series chunks (``part-NNNNNN.parquet``, read as one dataset).
SERIES_DIR = "series"

#: Columns of the per-step series (one row per bus on the road per step). A row at ``time_s``
#: books the step that ends at ``time_s``; powers are step means [W], battery power > 0 is
#: discharge. ``charger_power_w`` is what the battery accepted from a charger (DC);
#: ``regen_power_w`` the regeneration it accepted; ``wheel_power_w`` < 0 is braking.
SERIES = ("time_s", "bus", "speed_start_mps", "speed_mps", "slope_rad", "soc", "terminal_power_w", "current_a", "ocv_v",
          "charger_power_w", "traction_power_w", "regen_power_w", "auxiliary_power_w", "loss_w", "unmet_power_w",
          "wheel_power_w", "friction_brake_power_w")
_FLOAT64 = {"time_s", "soc"}
# series column <- energy-kernel output
_SERIES_FROM_KERNEL = (("terminal_power_w", "terminal_power_w"), ("current_a", "current_a"), ("ocv_v", "ocv_v"),
                       ("charger_power_w", "charger_used_w"), ("traction_power_w", "traction_electric_w"),
                       ("auxiliary_power_w", "auxiliary_power_w"), ("loss_w", "loss_w"),
                       ("unmet_power_w", "unmet_power_w"), ("wheel_power_w", "wheel_power_w"),
                       ("friction_brake_power_w", "friction_brake_power_w"))  # the rest is stored as float32 (7 digits; sums are taken in float64)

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


def scenario_buses(sumocfg) -> pd.DataFrame:
    """The buses of a scenario, read from its route files: one row per SUMO vehicle with a
    ``bus`` parameter (vehicle, bus, vType, depart), in order of departure."""
    cfg = Path(sumocfg)
    root = etree.parse(str(cfg)).getroot()
    el = root.find("input/route-files")
    if el is None:
        raise SumoError(f"{cfg}: no <route-files> in the configuration")
    rows = []
    for name in el.get("value", "").split(","):
        name = name.strip()
        if not name:
            continue
        path = cfg.parent / name
        if not path.is_file():
            raise SumoError(f"{cfg}: route file {name} is missing")
        for _, veh in etree.iterparse(str(path), tag="vehicle"):
            bus = next((p.get("value") for p in veh.iterfind("param") if p.get("key") == "bus"), None)
            if bus is not None:
                rows.append({"vehicle": veh.get("id"), "bus": bus, "vtype": veh.get("type", "DEFAULT_VEHTYPE"),
                             "depart_s": float(veh.get("depart", "0"))})
            veh.clear()
    df = pd.DataFrame(rows, columns=["vehicle", "bus", "vtype", "depart_s"])
    return df.sort_values("depart_s", kind="stable").reset_index(drop=True)


class _Plugin:
    """The per-step state and work of the energy plugin inside the child process.

    Per step it only reads SUMO, calls the kernel and keeps references to the kernel's output
    arrays; sums, tables and minima are taken per chunk, vectorised over thousands of steps.
    """

    def __init__(self, ls, cfg: dict, out: Path):
        from ebussim.energy import run_trace
        from ebussim.simulation.chargers import ChargerBank

        self.ls = ls
        self.out = out
        self.names = cfg["bus_names"]
        self.bus_of_vehicle = cfg["bus_of_vehicle"]
        self.params = cfg["params"]
        self.options = cfg["options"]
        self.ambient_c = cfg["ambient_c"]
        self.reserve = cfg["reserve_soc"]
        self.chunk_steps = cfg["chunk_steps"]
        self.sumo_energy = cfg["sumo_energy"]
        self.run_trace = run_trace
        self.elevation = cfg["elevation"]
        self.batch = int(cfg["batch_steps"])
        self.p_v: list = []  # buffered steps of the current active set: speeds, times, height changes
        self.p_t: list = []
        self.p_dz: list = []
        self.p_sumo: list = []
        n = len(self.names)
        self.n = n
        self.soc = np.full(n, float(cfg["soc_start"]))
        self.charged_ws = np.zeros(n)  # DC energy from chargers, per bus (for the charger sessions)
        self.offer_dc = np.zeros(n)  # DC power a charger offers [W]
        self.teleports = np.zeros(n, dtype=int)
        self.first_depart = np.full(n, np.nan)
        self.last_arrive = np.full(n, np.nan)
        self.stranded_flag = np.zeros(n, dtype=bool)
        self.vehicles_left = np.bincount(list(self.bus_of_vehicle.values()), minlength=n)  # still to arrive
        self.totals: dict = {}  # per bus, the sums of step_amounts over the series
        self.soc_min = self.soc.copy()
        self.active: list[str] = []  # SUMO vehicle ids on the road, in the order of the compact arrays
        self.last: dict = {}  # SUMO vehicle -> (speed, z, valid) at its last step
        # Values are read with libsumo's direct getters, not subscriptions: subscribed values
        # cost SUMO time inside every step, a getter only when called. A bus standing at a stop
        # has speed 0 until the stop ends and is not read meanwhile, except for the SUMO
        # cross-check, which reads SUMO's own energy every step.
        self.get_speed = ls.vehicle.getSpeed
        self.get_z = lambda v, _p=ls.vehicle.getPosition3D: _p(v)[-1]  # [-1]: a teleporting bus gets (x, y)
        self.get_energy = ls.vehicle.getElectricityConsumption
        self.skip_standing = not self.sumo_energy
        self.parked: set = set()
        self.read_dirty = True
        self.open_stop: dict[str, dict] = {}
        self.events: list[dict] = []
        self.stranded: list[dict] = []
        self.cols = {k: [] for k in SERIES[2:]}
        self.col_sumo: list = []
        self.col_bus: list = []
        self.col_t: list = []
        self.col_m: list = []
        self.series_files: list[str] = []
        self.fresh = False
        self.read_only = False
        self.bank = ChargerBank(cfg["chargers"])
        self._gather()

    # -- moving state between the per-bus arrays and the compact arrays of the active buses --
    def _scatter(self):
        if len(self.a_idx):
            self.soc[self.a_idx] = self.a_soc
            self.charged_ws[self.a_idx] = self.a_charged
        for j, v in enumerate(self.active):
            self.last[v] = (float(self.a_v[j]), float(self.a_z[j]), bool(self.a_ok[j]))

    def _gather(self):
        i = np.array([self.bus_of_vehicle[v] for v in self.active], dtype=np.intp)
        self.a_idx = i
        self.a_soc = self.soc[i]
        self.a_charged = self.charged_ws[i]
        last = [self.last[v] for v in self.active]
        self.a_v = np.array([x[0] for x in last], dtype=float)
        self.a_z = np.array([x[1] for x in last], dtype=float)
        self.a_ok = np.array([x[2] for x in last], dtype=bool)
        self.fresh = not self.a_ok.all()
        self.p = self.params.select(i)
        self.a_offer = self.offer_dc[i] / self.p.charge_efficiency  # the kernel applies the bus's efficiency
        self.slot = {v: j for j, v in enumerate(self.active)}
        self.read_dirty = True

    def _set_offer(self, changes: dict):
        for b, p in changes.items():
            self.offer_dc[b] = p
        if changes and len(self.a_idx):
            self.a_offer = self.offer_dc[self.a_idx] / self.p.charge_efficiency
        for b, p in changes.items():
            st = self.bank.where.get(b)
            if p > 0 and st is not None and st.charger.target_soc is not None:
                self._extend_dwell(b, st.charger)

    def _extend_dwell(self, b: int, charger):
        """The dwell policy: keep the bus at the stop until it could reach the charger's target
        SOC at full power (at most ``max_extension_s`` past its timetabled departure)."""
        hits = np.flatnonzero(self.a_idx == b)
        if not len(hits):
            return
        j = int(hits[0])
        v = self.active[j]
        ev = self.open_stop.get(v)
        soc = float(self.a_soc[j])
        if ev is None or soc >= charger.target_soc:
            return
        p = self.p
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

    def _charged(self, b: int) -> float:
        hits = np.flatnonzero(self.a_idx == b)
        return float(self.a_charged[hits[0]] if len(hits) else self.charged_ws[b])

    # -- the step --
    def step(self, t: float, arrived) -> None:
        ls = self.ls
        dep = ls.simulation.getDepartedIDList()
        if dep:
            dep = [v for v in dep if v in self.bus_of_vehicle]  # cars cost nothing
        if arrived:
            arrived = [v for v in arrived if v in self.slot]
        if dep or arrived:
            self._evaluate()  # the buffered steps belong to the old set of buses on the road
            self._scatter()
            for v in arrived:
                self.parked.discard(v)
                if v in self.open_stop:  # arrived while standing at its last stop
                    self._stop_end(v, t)
                self.active.remove(v)
                self.last_arrive[self.bus_of_vehicle[v]] = t
                self.vehicles_left[self.bus_of_vehicle[v]] -= 1
                self.last.pop(v, None)
            for v in dep:
                self.active.append(v)
                b = self.bus_of_vehicle[v]
                if math.isnan(self.first_depart[b]):
                    self.first_depart[b] = t
                self.last[v] = (0.0, 0.0, False)
            self._gather()
        for v in ls.simulation.getStartingTeleportIDList():
            if v in self.bus_of_vehicle:
                self.teleports[self.bus_of_vehicle[v]] += 1
        # A stop that ended in this step unplugs before the kernel books the step (the bus is
        # moving off); a stop that started plugs in after it (the bus was still braking in).
        for v in ls.simulation.getStopEndingVehiclesIDList():
            if v in self.open_stop:
                self._stop_end(v, t)
        if self.active:
            self._energy(t, len(self.active))
        for v in ls.simulation.getStopStartingVehiclesIDList():
            if v in self.slot:
                self._stop_start(v, t)
        if self.bank.timers and min(x[0] for x in self.bank.timers) <= t:
            self._evaluate()
            self._set_offer(self.bank.tick(t, self._charged))

    def _energy(self, t: float, m: int):
        """Read the active buses' speed (and height) for this step; the kernel runs on the
        buffered steps in :meth:`_evaluate`."""
        if self.read_dirty:  # the buses on the road that are not standing at a stop
            self.read_j = np.array([j for j, v in enumerate(self.active) if v not in self.parked], dtype=np.intp)
            self.read_v = [self.active[j] for j in self.read_j]
            self.read_all = len(self.read_j) == m
            self.read_dirty = False
        k = len(self.read_j)
        gs = self.get_speed
        if self.read_all:
            v1 = np.fromiter([gs(v) for v in self.read_v], float, m)
        else:
            v1 = np.zeros(m)
            v1[self.read_j] = np.fromiter([gs(v) for v in self.read_v], float, k)
        if self.elevation:
            z1 = self.a_z.copy()  # standing buses keep their height
            gz = self.get_z
            z1[self.read_j] = np.fromiter([gz(v) for v in self.read_v], float, k)
        else:
            z1 = self.a_z
        if v1.min() < -1.0 or self.fresh:  # SUMO's invalid values (teleport), or buses new on the road
            ok = v1 > -1.0
            v1[~ok] = 0.0
            if self.elevation:
                z1[~ok] = self.a_z[~ok]
                fresh = ~(ok & self.a_ok)
                self.a_z[fresh] = z1[fresh]  # no height change across a jump or at the first step
            self.a_ok = ok
            self.fresh = not ok.all()
        self.p_v.append(v1)
        self.p_t.append(t)
        if self.elevation:
            self.p_dz.append(z1 - self.a_z)
            self.a_z = z1
        if self.sumo_energy:
            ge = self.get_energy
            e = np.fromiter([ge(v) for v in self.active], float, m)
            self.p_sumo.append(np.where(e > -1e9, e, 0.0) * (3600.0 / self.dt))  # Wh a step -> W
        if len(self.p_v) >= self.batch:
            self._evaluate()

    def _evaluate(self):
        """Run the energy kernel over the buffered steps of the current active set.

        :func:`ebussim.energy.run_trace` on the block of steps gives the same numbers, bit for
        bit, as :func:`ebussim.energy.step` called once per step (a test of the energy core
        checks this); a block ends whenever the set of buses on the road or a charger's offer
        changes, so every step sees the SOC, speed and charger it would see step by step.
        """
        n_steps = len(self.p_v)
        if not n_steps:
            return
        if self.read_only:  # the benchmark's floor: read, book nothing
            self.a_v = self.p_v[-1]
            for buf in (self.p_v, self.p_t, self.p_dz, self.p_sumo):
                buf.clear()
            return
        m = len(self.a_idx)
        dt = self.dt
        speed = np.empty((n_steps + 1, m))
        speed[0] = self.a_v
        speed[1:] = self.p_v
        if self.elevation:
            # Slope from the height change over SUMO's (Euler) position update v1 dt.
            grade = np.asarray(self.p_dz) / np.maximum(speed[1:] * dt, 1e-3)
            np.clip(grade, -0.5, 0.5, out=grade)
            slope = np.arcsin(grade)
        else:
            slope = np.zeros((n_steps, m))
        r = self.run_trace(self.p, speed, dt, slope_rad=slope, ambient_c=self.ambient_c, charger_power_w=self.a_offer,
                           soc_start=self.a_soc, options=self.options)
        soc = r["soc"]
        c = self.cols
        c["speed_start_mps"].append(speed[:-1])
        c["speed_mps"].append(speed[1:])
        c["slope_rad"].append(slope)
        c["soc"].append(soc)
        for col, key in _SERIES_FROM_KERNEL:
            c[col].append(r[key])
        c["regen_power_w"].append(r["regen_electric_w"] - r["regen_curtailed_w"])
        if self.sumo_energy:
            self.col_sumo.append(np.asarray(self.p_sumo))
        self.col_t.extend(self.p_t)
        self.col_m.extend([m] * n_steps)
        self.col_bus.extend([self.a_idx] * n_steps)
        if self.bank.at_stop:
            self.a_charged += r["charger_used_w"].sum(axis=0) * dt
        self.a_soc = soc[-1].copy()
        self.a_v = speed[-1].copy()
        if soc.min() < self.reserve:
            self._strand(soc)
        self.p_v.clear()
        self.p_t.clear()
        self.p_dz.clear()
        self.p_sumo.clear()

    def _stop_start(self, v: str, t: float):
        stops = self.ls.vehicle.getStops(v, 1)
        if not stops:
            return
        sd = stops[0]
        b = self.bus_of_vehicle[v]
        ev = {"bus": self.names[b], "vehicle": v, "bus_stop": sd.stoppingPlaceID, "trip_id": sd.tripId,
              "arrive_s": t, "depart_s": np.nan, "until_s": sd.until if sd.until > -1e9 else np.nan}
        self.open_stop[v] = ev
        self.events.append(ev)
        if self.skip_standing:
            self.parked.add(v)
            self.read_dirty = True
        if sd.stoppingPlaceID in self.bank.at_stop:
            self._evaluate()  # the charger books energy up to now
            self._set_offer(self.bank.arrive(b, sd.stoppingPlaceID, t, self._charged(b)))

    def _stop_end(self, v: str, t: float):
        ev = self.open_stop.pop(v)
        if v in self.parked:
            self.parked.discard(v)
            self.read_dirty = True
        ev["depart_s"] = t
        b = self.bus_of_vehicle[v]
        if b in self.bank.where:
            self._evaluate()
            self._set_offer(self.bank.depart(b, t, self._charged(b), self._charged))

    def _strand(self, soc):
        """Buses whose SOC fell below the reserve in the evaluated steps ``soc`` (steps x buses).

        ``time_s``, ``soc``, ``trip_id`` and ``last_stop`` are those of the step it happened;
        the position (edge, x/y, lon/lat) is read when the block is evaluated, ``placed_s``
        (at most ``batch_steps`` later)."""
        low = (soc < self.reserve) & ~self.stranded_flag[self.a_idx]
        ls = self.ls
        for j in np.flatnonzero(low.any(axis=0)):
            k = int(np.argmax(low[:, j]))
            b = int(self.a_idx[j])
            v = self.active[j]
            self.stranded_flag[b] = True
            x, y = ls.vehicle.getPosition(v)
            try:
                lon, lat = ls.simulation.convertGeo(x, y)
            except Exception:  # a network without a projection
                lon, lat = np.nan, np.nan
            last = next((e for e in reversed(self.events) if e["vehicle"] == v and e["arrive_s"] <= self.p_t[k]), {})
            self.stranded.append({"bus": self.names[b], "vehicle": v, "time_s": self.p_t[k], "soc": float(soc[k, j]),
                                  "trip_id": last.get("trip_id", ""), "last_stop": last.get("bus_stop", ""),
                                  "edge": ls.vehicle.getRoadID(v),
                                  "lane_pos_m": ls.vehicle.getLanePosition(v), "x_m": x, "y_m": y, "lon": lon, "lat": lat,
                                  "placed_s": self.p_t[-1]})

    # -- output --
    def flush(self):
        self._evaluate()
        if not self.col_t:
            return
        m = np.array(self.col_m)
        codes = np.concatenate(self.col_bus)
        data = {k: np.concatenate([a.ravel() for a in v]) for k, v in self.cols.items()}
        if self.sumo_energy:
            data["sumo_power_w"] = np.concatenate([a.ravel() for a in self.col_sumo])
        self._add_totals(codes, data)
        df = pd.DataFrame({
            "time_s": np.repeat(np.array(self.col_t), m),
            "bus": pd.Categorical.from_codes(codes, categories=self.names),
            **{k: (v if k in _FLOAT64 else v.astype(np.float32)) for k, v in data.items()},
        })
        for v in (*self.cols.values(), self.col_sumo, self.col_t, self.col_m, self.col_bus):
            v.clear()
        folder = self.out / SERIES_DIR
        folder.mkdir(exist_ok=True)
        path = folder / f"part-{len(self.series_files):06d}.parquet"
        tmp = folder / f".{path.name}.tmp"  # hidden: pyarrow's dataset discovery skips it
        df.to_parquet(tmp, index=False)
        os.replace(tmp, path)  # whole files only: a killed run leaves no half-written chunk
        self.series_files.append(str(path))

    def _add_totals(self, codes, d):
        for k, x in step_amounts(d, self.dt, self.options.gravity_mps2).items():
            add = np.bincount(codes, weights=x, minlength=self.n)
            self.totals[k] = self.totals[k] + add if k in self.totals else add
        np.minimum.at(self.soc_min, codes, d["soc"])

    def result(self):
        self._scatter()
        zero = np.zeros(self.n)
        tot = {k: self.totals.get(k, zero) for k in (*_ENERGY_J, "charge_as", "distance_m", "v3_dt", "ke_pos_j_per_kg",
                                                     "halts", "moving_s")}
        kwh = lambda k: tot[k] / J_PER_KWH  # noqa: E731
        buses = pd.DataFrame({
            "bus": self.names, "terminal_kwh": kwh("terminal"), "traction_kwh": kwh("traction"),
            "regen_kwh": kwh("regen"), "auxiliary_kwh": kwh("auxiliary"), "loss_kwh": kwh("loss"),
            "charged_kwh": kwh("charged"), "chemical_kwh": kwh("chemical"), "unmet_kwh": kwh("unmet"),
            "braking_kwh": kwh("braking"), "friction_kwh": kwh("friction"),
            "charge_ah": tot["charge_as"] / 3600.0, "distance_km": tot["distance_m"] / 1000.0, "v3_dt": tot["v3_dt"],
            "ke_pos_j_per_kg": tot["ke_pos_j_per_kg"], "halts": tot["halts"].astype(int), "moving_s": tot["moving_s"],
            "sumo_kwh": kwh("sumo"), "soc_min": self.soc_min, "soc_end": self.soc,
            "teleports": self.teleports, "first_depart_s": self.first_depart, "last_arrive_s": self.last_arrive,
            "stranded": self.stranded_flag, "home": self.vehicles_left == 0,
        })
        events = pd.DataFrame(self.events, columns=["bus", "vehicle", "bus_stop", "trip_id", "arrive_s", "depart_s", "until_s",
                                                    "extended_s"])
        events["extended_s"] = events["extended_s"].fillna(0.0)
        stranded = pd.DataFrame(self.stranded, columns=["bus", "vehicle", "time_s", "soc", "trip_id", "last_stop", "edge",
                                                        "lane_pos_m", "x_m", "y_m", "lon", "lat", "placed_s"])
        return buses, events, stranded


#: The energies among :func:`step_amounts` [J] (the bus table gives them in kWh).
_ENERGY_J = ("terminal", "traction", "regen", "auxiliary", "loss", "charged", "unmet", "friction", "braking",
             "chemical", "sumo")


def step_amounts(d, dt_s: float, gravity_mps2: float) -> dict:
    """What each row of the per-step series adds up to, in SI (J, A s, m, s, counts).

    ``d`` maps series columns to arrays. The one definition behind the run's per-bus totals
    and the trip table's sums between two times: energies [J] (battery terminals, traction,
    accepted regen, auxiliaries, internal loss, charger DC, unmet, friction brakes, braking at
    the wheels, chemical OCV x I, SUMO's own where the series has it), charge [A s], distance
    (SUMO's Euler update v1 dt) [m], v^3 dt and positive kinetic + potential work per kg (for
    kinetic intensity), halts (speed through 0.1 m/s) and seconds moving.
    """
    v0, v1 = d["speed_start_mps"], d["speed_mps"]
    vm = 0.5 * (v0 + v1)
    out = {
        "terminal": d["terminal_power_w"] * dt_s, "traction": d["traction_power_w"] * dt_s,
        "regen": d["regen_power_w"] * dt_s, "auxiliary": d["auxiliary_power_w"] * dt_s, "loss": d["loss_w"] * dt_s,
        "charged": d["charger_power_w"] * dt_s, "unmet": d["unmet_power_w"] * dt_s,
        "friction": d["friction_brake_power_w"] * dt_s, "braking": np.maximum(-d["wheel_power_w"], 0.0) * dt_s,
        "chemical": d["ocv_v"] * d["current_a"] * dt_s, "charge_as": d["current_a"] * dt_s,
        "distance_m": v1 * dt_s, "v3_dt": vm ** 3 * dt_s,
        "ke_pos_j_per_kg": positive_work_j_per_kg(v0, v1, d["slope_rad"], dt_s, gravity_mps2),
        "halts": ((v0 > 0.1) & (v1 <= 0.1)).astype(float), "moving_s": (v1 > 0.1) * dt_s,
    }
    if "sumo_power_w" in d:
        out["sumo"] = d["sumo_power_w"] * dt_s
    return out


def positive_work_j_per_kg(v0, v1, slope_rad, dt_s, gravity_mps2):
    """Per step, the positive part of the kinetic plus potential energy change per kg
    (``dv^2/2 + g dh``, dh = sin(slope) v1 dt): the numerator of the characteristic acceleration."""
    return np.maximum(0.5 * (v1 * v1 - v0 * v0) + gravity_mps2 * np.sin(slope_rad) * v1 * dt_s, 0.0)


def _progress(t: float, begin: float, end: float, on_road: int, soc_min: float, stranded: int):
    frac = 0.0 if end <= begin else min(1.0, max(0.0, (t - begin) / (end - begin)))
    bar = "#" * int(frac * 30)
    hh = lambda s: f"{int(s // 3600):02d}:{int(s % 3600 // 60):02d}"  # noqa: E731
    sys.stderr.write(f"\r[{bar:<30}] {100 * frac:3.0f} %  {hh(t)} of {hh(end)}  {on_road:3d} buses on the road  "
                     f"min SOC {100 * soc_min:5.1f} %  {stranded} stranded ")
    sys.stderr.flush()


def _child(cfg: dict, queue):
    stop = child_start(cfg["parent_pid"])  # SIGINT ignored, SIGTERM sets the flag read every step
    plugin = None
    try:
        from ebussim.simulation.jam import JamWatch
        from ebussim.simulation.session import start_libsumo

        out = Path(cfg["out_dir"])
        out.mkdir(parents=True, exist_ok=True)
        # SUMO's own messages (loading, statistics) go to sumo.log; stderr keeps the progress bar.
        log = os.open(str(out / "sumo.log"), os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        sys.stdout.flush()
        os.dup2(log, 1)
        args = ["-c", cfg["sumocfg"], "--no-warnings", "true", "--no-step-log", "true"]
        # SUMO's own outputs into the output folder, never into the scenario (a shipped example).
        args += ["--stop-output", str(out / "stops.out.xml"), "--tripinfo-output", str(out / "tripinfo.out.xml")]
        if cfg["seed"] is not None:
            args += ["--seed", str(int(cfg["seed"]))]
        for k, v in cfg.get("sumo_options", {}).items():
            args += [f"--{k}", str(v)]
        ls = start_libsumo(args)
        dt = ls.simulation.getDeltaT()
        begin = ls.simulation.getTime()
        end_s = cfg["end_s"]
        plugin = _Plugin(ls, cfg, out) if cfg["plugin"] else None
        if cfg["plugin"] == "read":
            plugin.read_only = True
        if plugin is not None:
            plugin.dt = dt
        bus_vehicles = set(cfg["bus_of_vehicle"])
        watch = None
        if cfg["jam_watch"] is not None:
            names = cfg["bus_names"]
            watch = JamWatch(ls, {v: names[b] for v, b in cfg["bus_of_vehicle"].items()}, **cfg["jam_watch"])
        teleports = 0
        left = len(bus_vehicles)
        steps = 0
        kernel_s = 0.0
        last_print = 0.0
        progress_end = cfg["progress_end_s"] or begin + 1.0
        t0 = time.perf_counter()
        t = begin
        sumo_s = 0.0
        while left > 0 and ls.simulation.getMinExpectedNumber() > 0 and (end_s is None or t < end_s):
            s0 = time.perf_counter()
            ls.simulationStep()
            sumo_s += time.perf_counter() - s0
            steps += 1
            t = ls.simulation.getTime()
            arr = ls.simulation.getArrivedIDList()  # the run ends when every bus is home
            if arr:
                left -= sum(1 for v in arr if v in bus_vehicles)
            if stop.set or (steps % 50 == 0 and stop.check_parent()):
                break
            if watch is not None:
                teleports += ls.simulation.getStartingTeleportNumber()
                if t >= watch.next_s:
                    w = watch.check(t, teleports)
                    if w:
                        queue.put(("warning", w))
            if plugin is None:
                continue
            k0 = time.perf_counter()
            plugin.step(t, arr)
            if steps % plugin.chunk_steps == 0:
                plugin.flush()
            if cfg["progress"] and k0 - last_print > 0.5:
                last_print = k0
                low = float(min(plugin.soc.min(), plugin.a_soc.min() if len(plugin.a_soc) else 1.0))
                _progress(t, begin, progress_end, len(plugin.active), low, len(plugin.stranded))
            kernel_s += time.perf_counter() - k0
        wall = time.perf_counter() - t0
        if stop.set:  # asked to stop (or the parent died): keep what is computed, then say where it stopped
            if plugin is not None:
                plugin.flush()
            ls.close()
            if cfg["progress"]:
                sys.stderr.write("\n")
            if stop.parent_gone:
                queue.cancel_join_thread()  # nobody reads any more: exit now
                return
            queue.put(("stopped", {"time_s": t, "chunks": len(plugin.series_files) if plugin else 0}))
            return
        ls.close()
        if plugin is None:
            queue.put(("ok", (None, None, None, None, [], steps, begin, t, wall, 0.0, dt, sumo_s, None)))
            return
        plugin.flush()
        if cfg["progress"]:
            _progress(t, begin, t, 0, float(plugin.soc.min()), len(plugin.stranded))
            sys.stderr.write("\n")
        plugin.bank.close(t, plugin._charged)
        buses, events, stranded = plugin.result()
        chargers = plugin.bank.table(t - begin)
        sessions = plugin.bank.session_table(plugin.names)
        queue.put(("ok", (buses, events, chargers, stranded, plugin.series_files, steps, begin, t, wall, kernel_s, dt,
                          sumo_s, sessions)))
    except Exception as e:  # handed to the parent: the same input error, or an InternalError with the traceback
        if isinstance(e, SumoError) and plugin is not None:  # the jam watch gave up: keep what is computed
            try:
                plugin.flush()
            except Exception:
                pass
        if cfg["progress"]:
            sys.stderr.write("\n")
        queue.put(child_failure(e))


def run_coupled(sumocfg, out_dir, *, vehicle_id: str | None = None, params=None, options=None, chargers=(),
                soc_start: float = 1.0, reserve_soc: float = 0.2, seed: int | None = 42, ambient_c: float = 20.0,
                sumo_energy: bool = False, chunk_steps: int = 3600, plugin: bool | str = True, end_s: float | None = None,
                progress: bool = False, sumo_options: dict | None = None, batch_steps: int = 60,
                timeout_s: float = 7200.0, jam_watch: bool | dict = True) -> CoupledRun:
    """Run a scenario with the energy plugin on every bus every step.

    vehicle_id : catalogue bus for every bus; default: the bus's SUMO vType id if the catalogue
        has it (``ebussim gtfs build`` names the vType after the catalogue bus).
    params : a :class:`~ebussim.energy.kernel.BusParameters` with one row per bus of
        :func:`scenario_buses` (in order of first departure), instead of the catalogue.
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

    SIGINT/SIGTERM in this process (see :func:`ebussim.runfolder.stop_signals`) stop the child
    too: it flushes its series, and :class:`~ebussim.errors.RunStopped` says where it stopped.
    A failure inside the child that is not an input error is an InternalError whose log
    (``out_dir/error.log``) keeps the child's traceback.
    """
    from ebussim.energy.kernel import BusParameters, KernelOptions

    cfg = Path(sumocfg).resolve()
    if not cfg.is_file():
        raise SumoError(f"{cfg}: no such SUMO configuration")
    if not 0.0 <= soc_start <= 1.0:
        raise ParameterError(f"soc_start = {soc_start}: give a state of charge in [0, 1]")
    if not 0.0 <= reserve_soc < 1.0:
        raise ParameterError(f"reserve_soc = {reserve_soc}: give a state of charge in [0, 1)")
    if not (isinstance(batch_steps, int) and batch_steps >= 1):
        raise ParameterError(f"batch_steps = {batch_steps!r}: give a whole number of steps >= 1")
    if not (isinstance(chunk_steps, int) and chunk_steps >= 1):
        raise ParameterError(f"chunk_steps = {chunk_steps!r}: give a whole number of steps >= 1")
    vehicles = scenario_buses(cfg)
    if vehicles.empty:
        raise SumoError(f"{cfg}: no vehicle has a 'bus' parameter; build the scenario with ebussim gtfs build")
    first = vehicles.drop_duplicates("bus")
    names = list(first["bus"])
    bus_index = {b: i for i, b in enumerate(names)}
    if params is None:
        params = catalogue_params(first, vehicle_id)
    elif not isinstance(params, BusParameters) or params.n_buses != len(names):
        raise ParameterError(f"params: give BusParameters for the {len(names)} buses of {cfg.name} "
                             "(in the order of ebussim.simulation.coupled.scenario_buses)")
    if plugin is not True and jam_watch is True:
        jam_watch = False  # the benchmark's baseline and floor measure SUMO and the reading alone
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for old in _old_chunks(out):
        old.unlink()  # a rerun into the same folder must not mix in another run's chunks
    progress_end = None
    tm = etree.parse(str(cfg)).getroot().find("time/end")
    if tm is not None:
        progress_end = float(tm.get("value"))
    child_cfg = dict(
        sumocfg=str(cfg), out_dir=str(out), bus_names=names,
        bus_of_vehicle={v: bus_index[b] for v, b in zip(vehicles["vehicle"], vehicles["bus"])},
        params=params, options=options or KernelOptions(), chargers=list(chargers), soc_start=float(soc_start),
        reserve_soc=float(reserve_soc), seed=seed, ambient_c=float(ambient_c), sumo_energy=bool(sumo_energy),
        chunk_steps=chunk_steps, plugin=plugin if plugin == "read" else bool(plugin), end_s=end_s, progress=bool(progress), progress_end_s=progress_end,
        sumo_options=dict(sumo_options or {}), batch_steps=batch_steps, elevation=net_has_elevation(cfg),
        parent_pid=os.getpid(), jam_watch=None if jam_watch is False else dict(jam_watch if isinstance(jam_watch, dict) else {}),
    )
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    proc = start_child(ctx, _child, (child_cfg, q))
    try:
        status, payload = _wait(q, proc, timeout_s, cfg)
    except SumoError as e:
        done = series_chunks(out)
        raise SumoError(f"{e}; {len(done)} series chunk(s) in {out} are complete and readable "
                        "(ebussim.simulation.coupled.read_series)") from None
    proc.join(timeout=30)
    if status == "stopped":
        n = payload.get("chunks")  # the child's own count; a child killed while stopping sent none
        n = len(list(out.glob("series_*.parquet"))) if n is None else n
        raise RunStopped(f"simulation stopped at {clock(payload.get('time_s'))} simulated; {n} series chunks kept in {out}")
    if status != "ok":
        raise_child_failure(payload, cfg, out)
    buses, events, chargers_t, stranded, series, steps, begin, end, wall, kernel_s, dt, sumo_s, sessions = payload
    if buses is not None:
        buses.insert(1, "soc_start", float(soc_start))
    return CoupledRun(out, buses, events, chargers_t, stranded, [Path(s) for s in series], steps, begin, end, wall,
                      kernel_s, bool(sumo_energy), dt, sumo_s, params, sessions)


def net_has_elevation(sumocfg) -> bool:
    """Whether the scenario's network has heights (3-D lane shapes); on a flat one the plugin
    reads speeds only (every value read costs time in every step)."""
    import gzip
    import re

    cfg = Path(sumocfg)
    el = etree.parse(str(cfg)).getroot().find("input/net-file")
    if el is None:
        raise SumoError(f"{cfg}: no <net-file> in the configuration")
    net = cfg.parent / el.get("value")
    opener = gzip.open if net.suffix == ".gz" else open
    three_d = re.compile(rb'shape="[-0-9.e]+,[-0-9.e]+,[-0-9.e]+[ "]')
    with opener(net, "rb") as f:
        tail = b""
        while chunk := f.read(1 << 22):
            if three_d.search(tail + chunk):
                return True
            tail = chunk[-200:]
    return False


def catalogue_params(first: pd.DataFrame, vehicle_id=None):
    """Kernel parameters for the buses of :func:`scenario_buses` (one row per bus): each bus's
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


def series_chunks(out_dir) -> list[Path]:
    """The complete series chunks of a run folder in order: ``series/part-*.parquet``, or the
    ``series_NNNN.parquet`` beside the tables that run folders of earlier releases hold."""
    out = Path(out_dir)
    files = sorted((out / SERIES_DIR).glob("part-*.parquet"))
    return files if files else sorted(out.glob("series_*.parquet"))


def _old_chunks(out: Path) -> list[Path]:
    """Every series file of an earlier run in ``out`` (both layouts, half-written ones included)."""
    d = out / SERIES_DIR
    return [*d.glob("part-*.parquet"), *d.glob(".part-*.tmp"), *out.glob("series_*.parquet"), *out.glob("series_*.part")]


def read_series(out_dir) -> pd.DataFrame:
    """The per-step series of a coupled run (all complete chunks, also of a run that was killed).

    The same table as ``pd.read_parquet(out_dir / "series")``; also reads the earlier layout
    (``series_NNNN.parquet`` in the run folder itself).
    """
    files = series_chunks(out_dir)
    if not files:
        raise SumoError(f"{out_dir}: no series chunks ({SERIES_DIR}/part-*.parquet); run `ebussim simulate` into it first")
    return pd.concat([pd.read_parquet(f) for f in files], ignore_index=True)
