"""Chargers at bus stops and at the depot, and who is plugged in where.

A charger stands at one or more busStops of a scenario (or at the depot) and has

* ``power_kw``: its DC output per point (what arrives at the bus; the reference's "120 kW with
  a charging current of 200 A"),
* ``efficiency``: grid to DC; the grid draws ``output / efficiency``,
* ``points``: how many buses it charges at once,
* ``max_session_s`` (optional): unplug after this long (the reference charges 300 s at
  terminal 1), and ``connect_s``: seconds from stopping to current flowing (pantograph),
* ``target_soc`` (optional): the dwell policy. A bus plugged in below it stays at the stop
  until it could have charged to ``target_soc`` at the charger's (or its battery's) full power,
  at most ``max_extension_s`` (default 1,800 s) past its timetabled departure; SUMO then runs it
  late and the delay propagates (the trip table's delays show it).

A bus charges while it stands at the charger's stop (SUMO's stop-start and stop-end events),
within the charger's power and the battery's own limits (C-rate, CC-CV taper, full battery:
the energy kernel applies them). A busy charger puts the next bus in a queue; it is plugged
in when a point frees while it still stands there, or it leaves uncharged. Both are counted.

The chargers file (JSON)::

    {"chargers": [
      {"id": "terminal_1", "stop_ids": ["T1"], "power_kw": 120, "efficiency": 0.95, "points": 1},
      {"id": "depot", "depot": true, "power_kw": 30, "efficiency": 0.95, "points": 5}
    ]}

``stop_ids`` are GTFS stop ids (every busStop of that stop, both sides of the road, gets the
charger); ``bus_stops`` names SUMO busStop ids directly. The depot charger charges overnight
after the last pull-in (:mod:`ebussim.day`).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from ebussim.errors import ParameterError
from ebussim.userfile import read_text

DEFAULT_DEPOT_POWER_KW = 50.0
DEFAULT_EFFICIENCY = 0.95


@dataclass(frozen=True)
class Charger:
    id: str
    power_w: float
    efficiency: float = DEFAULT_EFFICIENCY
    points: int = 1
    bus_stops: tuple = ()
    depot: bool = False
    max_session_s: float = math.inf
    connect_s: float = 0.0
    target_soc: float | None = None
    max_extension_s: float = 1800.0

    def __post_init__(self):
        where = f"charger {self.id!r}"
        if not (self.power_w > 0 and math.isfinite(self.power_w)):
            raise ParameterError(f"{where}: power_kw = {self.power_w / 1000:g}; give a power > 0 kW")
        if not 0 < self.efficiency <= 1:
            raise ParameterError(f"{where}: efficiency = {self.efficiency}; give a value in (0, 1], e.g. 0.95")
        if not (isinstance(self.points, int) and self.points >= 1):
            raise ParameterError(f"{where}: points = {self.points!r}; give a whole number >= 1")
        if not self.max_session_s > 0:
            raise ParameterError(f"{where}: max_session_s = {self.max_session_s}; give a duration > 0 s or leave it out")
        if not self.connect_s >= 0:
            raise ParameterError(f"{where}: connect_s = {self.connect_s}; give a duration >= 0 s")
        if self.target_soc is not None and not 0.0 < self.target_soc <= 1.0:
            raise ParameterError(f"{where}: target_soc = {self.target_soc}; give a state of charge in (0, 1], e.g. 0.9")
        if not self.max_extension_s >= 0:
            raise ParameterError(f"{where}: max_extension_s = {self.max_extension_s}; give a duration >= 0 s")
        if not self.depot and not self.bus_stops:
            raise ParameterError(f"{where}: stands nowhere; give stop_ids or bus_stops, or \"depot\": true")


def default_depot(n_buses: int, power_kw: float = DEFAULT_DEPOT_POWER_KW) -> Charger:
    """A depot charger with one point per bus (used when the chargers file names no depot)."""
    return Charger("depot", power_kw * 1000.0, points=max(1, int(n_buses)), depot=True)


def read_chargers(path, stops: pd.DataFrame | None = None) -> list[Charger]:
    """Chargers from a JSON file; ``stops`` (the scenario's stops.csv) resolves GTFS ``stop_ids``.

    Raises ParameterError naming the file, the charger and the value for anything unusable
    (unknown stop, missing power, a busStop claimed by two chargers, ...).
    """
    path = Path(path)
    if not path.exists():
        raise ParameterError(f"{path}: no such chargers file")
    try:
        doc = json.loads(read_text(path, "chargers file", ParameterError, encoding="utf-8"))
    except json.JSONDecodeError as e:
        raise ParameterError(f"{path}: not valid JSON (line {e.lineno}, column {e.colno}: {e.msg})") from None
    items = doc.get("chargers") if isinstance(doc, dict) else None
    if not isinstance(items, list):
        raise ParameterError(f"{path}: expected {{\"chargers\": [ ... ]}} at the top level")
    return chargers_from_records(items, stops, source=str(path))


_KEYS = {"id", "stop_ids", "bus_stops", "power_kw", "efficiency", "points", "depot", "max_session_s", "connect_s",
         "target_soc", "max_extension_s"}


def chargers_from_records(items, stops: pd.DataFrame | None = None, source: str = "chargers") -> list[Charger]:
    by_stop: dict[str, list[str]] = {}
    known_bus_stops: set[str] = set()
    if stops is not None and len(stops):
        for sid, bs in zip(stops["stop_id"].astype(str), stops["bus_stop"].astype(str)):
            by_stop.setdefault(sid, []).append(bs)
            known_bus_stops.add(bs)
    out: list[Charger] = []
    owner: dict[str, str] = {}
    for k, item in enumerate(items):
        if not isinstance(item, dict):
            raise ParameterError(f"{source}: charger #{k + 1} is {type(item).__name__}, expected an object")
        cid = str(item.get("id", f"charger_{k + 1}"))
        where = f"{source}: charger {cid!r}"
        unknown = sorted(set(item) - _KEYS)
        if unknown:
            raise ParameterError(f"{where}: unknown key(s) {', '.join(unknown)}; known: {', '.join(sorted(_KEYS))}")
        if "power_kw" not in item:
            raise ParameterError(f"{where}: no power_kw; give the DC output per point in kW")
        try:
            power_kw = float(item["power_kw"])
            eff = float(item.get("efficiency", DEFAULT_EFFICIENCY))
            max_s = float(item.get("max_session_s", math.inf))
            connect = float(item.get("connect_s", 0.0))
            target = None if item.get("target_soc") is None else float(item["target_soc"])
            max_ext = float(item.get("max_extension_s", 1800.0))
        except (TypeError, ValueError):
            raise ParameterError(f"{where}: power_kw, efficiency, max_session_s, connect_s, target_soc and "
                                 "max_extension_s must be numbers") from None
        points = item.get("points", 1)
        if isinstance(points, float) and points.is_integer():
            points = int(points)
        depot = bool(item.get("depot", False))
        bus_stops = [str(s) for s in item.get("bus_stops", [])]
        for sid in item.get("stop_ids", []):
            sid = str(sid)
            if stops is None:
                raise ParameterError(f"{where}: stop_ids need the scenario's stops.csv to find their busStops")
            if sid not in by_stop:
                sample = ", ".join(sorted(by_stop)[:8])
                raise ParameterError(f"{where}: stop_id {sid!r} is not a stop of this scenario (stops.csv has e.g. {sample})")
            bus_stops.extend(by_stop[sid])
        if known_bus_stops:
            for bs in bus_stops:
                if bs not in known_bus_stops:
                    raise ParameterError(f"{where}: busStop {bs!r} is not in the scenario's stops.csv")
        bus_stops = tuple(dict.fromkeys(bus_stops))
        for bs in bus_stops:
            if bs in owner:
                raise ParameterError(f"{where}: busStop {bs!r} already has charger {owner[bs]!r}; one charger per stop")
            owner[bs] = cid
        out.append(Charger(cid, power_kw * 1000.0, eff, points, bus_stops, depot, max_s, connect, target, max_ext))
    if sum(c.depot for c in out) > 1:
        raise ParameterError(f"{source}: more than one depot charger; give one (with as many points as needed)")
    ids = [c.id for c in out]
    if len(set(ids)) != len(ids):
        raise ParameterError(f"{source}: charger ids repeat: {sorted({i for i in ids if ids.count(i) > 1})}")
    return out


@dataclass
class _Session:
    start_s: float  # plugged in (current flows from start_s + connect_s)
    energy_start_ws: float
    bus_stop: str = ""


@dataclass
class ChargerState:
    """Who is plugged in and who waits at one charger; the counts for the charger table."""

    charger: Charger
    plugged: dict = field(default_factory=dict)  # bus -> _Session
    queue: list = field(default_factory=list)  # (bus, since_s), first come first served
    sessions: int = 0
    plugged_s: float = 0.0
    energy_dc_ws: float = 0.0
    waited: int = 0  # buses that found every point busy
    wait_s: float = 0.0
    left_uncharged: int = 0  # of those, left before a point freed


class ChargerBank:
    """The stop chargers of a run, driven by stop events; pure Python (no SUMO), so testable alone.

    ``arrive(bus, bus_stop, t, energy_ws)``, ``depart(bus, t, energy_ws, energy_of)`` and
    ``tick(t, energy_of)`` return the buses whose offered charger power changes, as
    ``{bus: power_w}`` (0 = unplugged); ``energy_of(bus)`` gives any bus's counter.
    ``energy_ws`` is the bus's charged-energy counter (DC, W s), so each session's energy is
    the counter's difference between unplug and plug. Every session (plug to unplug) is kept in
    :attr:`sessions_log` (:meth:`session_table`).
    """

    def __init__(self, chargers):
        self.states = {c.id: ChargerState(c) for c in chargers if not c.depot}
        self.at_stop = {bs: self.states[c.id] for c in chargers if not c.depot for bs in c.bus_stops}
        self.where: dict[int, ChargerState] = {}  # bus -> charger it stands at (plugged, queued or done)
        self.stop_of: dict[int, str] = {}  # bus -> the busStop it stands at (a queued bus is plugged in there)
        self.timers: list = []  # (t, "on" | "off", bus): connection delays ending, session limits
        self.sessions_log: list[dict] = []

    def arrive(self, bus: int, bus_stop: str, t: float, energy_ws: float) -> dict:
        st = self.at_stop.get(bus_stop)
        if st is None:
            return {}
        self.where[bus] = st
        self.stop_of[bus] = bus_stop
        if len(st.plugged) < st.charger.points:
            return self._plug(st, bus, t, energy_ws)
        st.waited += 1
        st.queue.append((bus, t))
        return {}

    def _plug(self, st: ChargerState, bus: int, t: float, energy_ws: float) -> dict:
        st.plugged[bus] = _Session(t, energy_ws, self.stop_of.get(bus, ""))
        st.sessions += 1
        c = st.charger
        if math.isfinite(c.max_session_s):
            self.timers.append((t + c.connect_s + c.max_session_s, "off", bus))
        if c.connect_s > 0:
            self.timers.append((t + c.connect_s, "on", bus))
            return {}
        return {bus: c.power_w}

    def tick(self, t: float, energy_of) -> dict:
        """Power changes due at time ``t``: connection delays elapsed, session limits reached."""
        if not self.timers or min(x[0] for x in self.timers) > t:
            return {}
        due = sorted((x for x in self.timers if x[0] <= t), key=lambda x: (x[0], x[1] == "off"))
        self.timers = [x for x in self.timers if x[0] > t]
        changes = {}
        for _, kind, bus in due:
            st = self.where.get(bus)
            if st is None or bus not in st.plugged:
                continue
            if kind == "on":
                changes[bus] = st.charger.power_w
            else:  # the session limit: unplug; the bus stays at the stop, a waiting bus gets the point
                changes.update(self._unplug(st, bus, t, energy_of(bus)))
                changes.update(self._next(st, t, energy_of))
        return changes

    def _unplug(self, st: ChargerState, bus: int, t: float, energy_ws: float) -> dict:
        s = st.plugged.pop(bus)
        st.plugged_s += t - s.start_s
        st.energy_dc_ws += energy_ws - s.energy_start_ws
        self.sessions_log.append({"bus": bus, "charger": st.charger.id, "bus_stop": s.bus_stop, "start_s": s.start_s,
                                  "end_s": t, "energy_dc_ws": energy_ws - s.energy_start_ws})
        self.timers = [x for x in self.timers if x[2] != bus]
        return {bus: 0.0}

    def _next(self, st: ChargerState, t: float, energy_of) -> dict:
        if not st.queue or len(st.plugged) >= st.charger.points:
            return {}
        nxt, since = st.queue.pop(0)
        st.wait_s += t - since
        return self._plug(st, nxt, t, energy_of(nxt))

    def depart(self, bus: int, t: float, energy_ws: float, energy_of) -> dict:
        """The bus leaves the stop it stands at (plugged, queued, or done charging)."""
        st = self.where.pop(bus, None)
        if st is None:
            return {}
        if bus in st.plugged:
            changes = self._unplug(st, bus, t, energy_ws)
            changes.update(self._next(st, t, energy_of))
            return changes
        for k, (b, since) in enumerate(st.queue):
            if b == bus:
                st.queue.pop(k)
                st.wait_s += t - since
                st.left_uncharged += 1
                break
        return {}

    def close(self, t: float, energy_of) -> None:
        """End of the run: close open sessions and queues."""
        for st in self.states.values():
            for bus in list(st.plugged):
                self._unplug(st, bus, t, energy_of(bus))
            for _, since in st.queue:
                st.wait_s += t - since
            st.queue.clear()

    def table(self, span_s: float) -> pd.DataFrame:
        rows = []
        for st in self.states.values():
            c = st.charger
            rows.append({
                "charger": c.id, "bus_stops": " ".join(c.bus_stops), "power_kw": c.power_w / 1000.0, "points": c.points,
                "efficiency": c.efficiency, "sessions": st.sessions, "energy_dc_kwh": st.energy_dc_ws / 3.6e6,
                "energy_grid_kwh": st.energy_dc_ws / 3.6e6 / c.efficiency, "plugged_h": st.plugged_s / 3600.0,
                "occupancy": st.plugged_s / (c.points * span_s) if span_s > 0 else 0.0,
                "buses_waited": st.waited, "wait_h": st.wait_s / 3600.0, "left_uncharged": st.left_uncharged,
            })
        return pd.DataFrame(rows, columns=["charger", "bus_stops", "power_kw", "points", "efficiency", "sessions",
                                           "energy_dc_kwh", "energy_grid_kwh", "plugged_h", "occupancy", "buses_waited",
                                           "wait_h", "left_uncharged"])

    def session_table(self, names) -> pd.DataFrame:
        """Every session, in the order they ended: bus (``names[bus]``), charger, bus_stop, start_s
        (plugged in), end_s (unplugged), energy_dc_kwh (DC into the bus) and mean_kw over the session."""
        rows = []
        for s in self.sessions_log:
            span_s = s["end_s"] - s["start_s"]
            kwh = s["energy_dc_ws"] / 3.6e6
            rows.append({"bus": names[s["bus"]], "charger": s["charger"], "bus_stop": s["bus_stop"],
                         "start_s": s["start_s"], "end_s": s["end_s"], "energy_dc_kwh": kwh,
                         "mean_kw": kwh / (span_s / 3600.0) if span_s > 0 else 0.0})
        return pd.DataFrame(rows, columns=SESSION_COLUMNS)


#: The columns of a charger-session table (stop chargers here, the depot's in :mod:`ebussim.day`).
SESSION_COLUMNS = ["bus", "charger", "bus_stop", "start_s", "end_s", "energy_dc_kwh", "mean_kw"]
