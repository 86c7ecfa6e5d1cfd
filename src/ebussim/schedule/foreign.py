"""A SUMO scenario ebussim did not build, imported as a scenario folder: :func:`import_scenario`.

Users bring a calibrated SUMO model of their city: a sumocfg, its net, its routes (cars and
buses), its busStops. ebussim needs to know which SUMO vehicles are buses, which bus (block) a
vehicle belongs to, and its trips, stops and timetable (the tables of
:mod:`ebussim.schedule.folder`). :func:`import_scenario` writes that as a scenario folder that
:func:`~ebussim.schedule.folder.read_scenario` (the one reader) reads like a built one:

* every file the sumocfg names is copied into the folder (same relative layout; files outside the
  source folder go to ``external/``). Copied, not referenced: the folder is then one complete
  input, its hashes are its content, and a run's record (:mod:`ebussim.day.record`) copies the
  folder's files into every run anyway;
* route files without a selected bus are copied byte for byte; route files with one are rewritten
  with every element as it was except the selected buses: each carries ``<param key="bus"
  value=BUS>`` (its block), the deadhead from its bus's previous trip as ``unroaded_deadhead_m``
  (below), every stop a ``tripId``; a bus ``flow`` is expanded into the vehicles SUMO makes of
  it (``FLOWID.N`` departing at ``begin + N x period``; ``number`` alone gives ``period =
  (end - begin) / number``, ``vehsPerHour`` ``3600 / vehsPerHour``; ``end`` exclusive; measured
  with SUMO 1.28's own ``sumo`` on the test fixture ``tests/data/foreign/flows``). A bus whose
  stops come from a shared ``<route id=...>`` gets its own copy of the route's edges and stops,
  with the stops' ``until``/``arrival`` made absolute as SUMO does (``MSBaseVehicle::addStops``:
  a named route's stops are offset by the vehicle's depart, a flow's own stops, also those inside
  its embedded ``<route>``, by ``N x period``, a vehicle's own not at all; measured with ``sumo``);
* ``trips.csv``, ``blocks.csv`` (one row per SUMO vehicle of a bus, as the reader defines it),
  ``stops.csv`` (every busStop of the additional files), ``fleet.csv`` and ``import.json`` (what
  was selected, made into buses, dropped and why, and the options).

What a trip, a line and a block are (the three conventions):

* **trip**: one SUMO bus vehicle's run: a per-trip vehicle (Bologna's ``bus_<line>_<n>``), each
  vehicle of a bus flow (MoST), each vehicle of ``gtfs2pt.py`` (``<tripId>.<day>``). Its id is
  the vehicle id; where the vehicle's stops carry ``tripId``s (gtfs2pt ``--join-blocks``) each
  run of stops with one tripId is a trip of its own.
* **line**: ``line_pattern`` (a regular expression whose first group, or whole match, taken from
  the vehicle id, is the line: ``bus_(\\d+)_`` for Bologna) when given; else the ``gtfs.route_name``
  parameter (gtfs2pt's route_short_name: one line for both directions, where its ``line``
  attribute differs per stop sequence); else the ``line`` attribute; else the flow id; else
  the vehicle's sequence of busStops.
* **block** (one bus's day; the ``bus`` parameter): trips chained by line and terminal
  (:func:`chain_vehicles`): a trip follows the earlier trip of the same line that ends within
  ``terminal_m`` (straight line from the end of its last edge to the start of the next trip's
  first edge) and whose expected end is ``min_layover_s`` to ``max_layover_s`` before the next
  trip departs; greedy, the bus waiting longest first, deterministic. Or from a blocks file (CSV
  ``vehicle,block``). A pattern that gives every vehicle one line (``(bus)``) chains by
  terminal alone.

Expected times without a timetable: SUMO is not run here (only the simulation layer starts it).
A stop is reached after the free-flow time along the route (edge lengths over the lanes' speed
limits) times :data:`FREE_FLOW_FACTOR`, and left after its ``duration`` or at its ``until``,
whichever is later (SUMO's rule); trips.csv ``start_s``/``end_s`` are the departure from the first
stop and the arrival at the last, so a day's ``delay_s`` on a scenario without ``until`` is
against this estimate.

The deadhead between two chained trips (from where one vehicle ends to where the next starts,
within ``terminal_m``) is no road SUMO drives: SUMO ends one vehicle and inserts the next. It is
booked as ``unroaded_deadhead_m`` on the next vehicle (the straight line x
:data:`~ebussim.schedule.scenario.DETOUR_FACTOR`, :mod:`ebussim.simulation.deadhead`), as a
built scenario books a deadhead its network has no road for: a bus does drive it, so its energy
belongs on the battery. The scenario has no depot: ``pull_out_m``/``pull_in_m`` are 0.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import os
import re
import shutil
import time
import uuid
import warnings
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
from lxml import etree

from ebussim.errors import ParameterError, ScenarioError
from ebussim.schedule.folder import (Scenario, _gzipped, _open_net, _seconds, _xml_source, config_for_copy, copy_places,
                                     find_sumocfg, read_scenario)

__all__ = ["ImportConfig", "ImportInfo", "cached_import", "chain_vehicles", "import_scenario", "FREE_FLOW_FACTOR"]

#: Expected running time over the free-flow time (edge lengths over speed limits). *Chosen*: 1.5,
#: i.e. a mean speed of 2/3 of the limit between stops (acceleration, braking, signals, traffic);
#: used only where a scenario gives no ``until``, to chain trips and to date its trips.
FREE_FLOW_FACTOR = 1.5
#: Default bounds of chaining. *Chosen*: a terminal is the stops within 300 m of each other (both
#: sides of a street, a loop round a block); a layover of 0 to 30 min (a bus waits at most half an
#: hour at a terminal for its next trip before it would rather pull in).
TERMINAL_M = 300.0
MIN_LAYOVER_S = 0.0
MAX_LAYOVER_S = 1800.0
#: SUMO's default vClass of a vType that names none.
DEFAULT_VCLASS = "passenger"
#: SUMO's built-in vTypes and their vClass (``SUMOVTypeParameter`` defaults).
BUILTIN_VTYPES = {"DEFAULT_VEHTYPE": "passenger", "DEFAULT_PEDTYPE": "pedestrian", "DEFAULT_BIKETYPE": "bicycle",
                  "DEFAULT_TAXITYPE": "taxi", "DEFAULT_RAILTYPE": "rail", "DEFAULT_CONTAINERTYPE": "ignoring"}
IMPORT_RECORD = "import.json"
SUMOCFG_NAME = "scenario.sumocfg"
_DEPARTING = ("vehicle", "flow", "trip")


@dataclass(frozen=True)
class ImportConfig:
    """The options of :func:`import_scenario` as data (what ``import.json`` and a run record keep).

    buses : which vehicles are buses: ``vclass=bus`` (their vType's vClass), ``vtype=ID[,ID]``, or
        ``line=REGEX`` (the ``line`` attribute, or the flow id of a flow without one, matched whole).
    line_pattern : a regular expression searched in each bus vehicle's id; its first group (or the
        whole match) is the vehicle's line (see the module docs); None: the attribute's.
    blocks_file : a CSV ``vehicle,block`` giving every listed bus vehicle its block (unlisted ones
        are chained); None: all chained.
    terminal_m, min_layover_s, max_layover_s : the chaining's bounds (:func:`chain_vehicles`).
    free_flow_factor : expected over free-flow running time where no ``until`` dates a stop.
    """

    buses: str = "vclass=bus"
    line_pattern: str | None = None
    blocks_file: str | None = None
    terminal_m: float = TERMINAL_M
    min_layover_s: float = MIN_LAYOVER_S
    max_layover_s: float = MAX_LAYOVER_S
    free_flow_factor: float = FREE_FLOW_FACTOR

    def __post_init__(self):
        kind, _ = _selector(self.buses)
        if self.line_pattern is not None:
            _compile(self.line_pattern, "line_pattern")
        if self.blocks_file is not None:
            object.__setattr__(self, "blocks_file", str(self.blocks_file))
        for name, lo in (("terminal_m", 0.0), ("min_layover_s", 0.0), ("max_layover_s", 0.0), ("free_flow_factor", 1e-9)):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v >= lo):
                raise ParameterError(f"{name} = {v!r}: give a number >= {lo:g}")
            object.__setattr__(self, name, float(v))
        if self.max_layover_s < self.min_layover_s:
            raise ParameterError(f"max_layover_s = {self.max_layover_s:g} is below min_layover_s = "
                                 f"{self.min_layover_s:g}; give a maximum layover at least the minimum")

    def to_dict(self) -> dict:
        return asdict(self)


def _selector(text):
    if not isinstance(text, str) or "=" not in text:
        raise ParameterError(f"buses = {text!r}: give vclass=CLASS (e.g. vclass=bus), vtype=ID[,ID] or line=REGEX")
    kind, _, value = text.partition("=")
    kind, value = kind.strip().lower(), value.strip()
    if kind not in ("vclass", "vtype", "line") or not value:
        raise ParameterError(f"buses = {text!r}: give vclass=CLASS (e.g. vclass=bus), vtype=ID[,ID] or line=REGEX")
    if kind == "line":
        _compile(value, "buses line=")
    return kind, value


def _compile(pattern: str, what: str):
    try:
        return re.compile(pattern)
    except re.error as e:
        raise ParameterError(f"{what} {pattern!r}: not a regular expression ({e})") from None


# -- the source's pieces ------------------------------------------------------------------
@dataclass
class _Stop:
    element: object  # the <stop> as written (a copy, to edit)
    bus_stop: str | None
    lane: str | None
    end_pos_m: float | None
    duration_s: float
    until_s: float | None  # absolute
    arrival_s: float | None  # absolute
    trip_id: str | None


@dataclass
class _Bus:
    """A selected SUMO vehicle (a plain one, or one of a flow's)."""

    vid: str
    file_index: int
    element: object  # the vehicle element to write (a copy)
    vtype: str
    depart_s: float
    edges: list
    stops: list
    line_attr: str | None
    flow_id: str | None
    route_name: str | None
    params: dict = field(default_factory=dict)


def _vtypes(files) -> tuple[dict, dict]:
    """vType id -> vClass, and vTypeDistribution id -> member vType ids, from route and additional files."""
    vclass, dists = dict(BUILTIN_VTYPES), {}
    for path in files:
        try:
            for _, el in etree.iterparse(_xml_source(path), events=("end",), tag=("vType", "vTypeDistribution")):
                if el.tag == "vType" and el.get("id"):
                    vclass[el.get("id")] = el.get("vClass", DEFAULT_VCLASS)
                elif el.tag == "vTypeDistribution" and el.get("id"):
                    members = [v.get("id") for v in el.iterfind("vType")] + (el.get("vTypes") or "").split()
                    dists[el.get("id")] = [m for m in members if m]
        except (etree.XMLSyntaxError, OSError) as e:
            raise ScenarioError(f"{path}: not a readable SUMO file ({e}); fix it") from None
    return vclass, dists


def _flow_departs(el, path) -> list[float]:
    """The departures SUMO makes of a ``<flow>`` (see the module docs); random flows are refused."""
    fid = el.get("id")
    fix = "give the flow a period, a number or vehsPerHour, or select it out of the buses"
    if el.get("probability") is not None or str(el.get("period", "")).startswith("exp"):
        raise ParameterError(f"{path}: bus flow {fid!r} departs at random (probability / exp period); its vehicles "
                             f"cannot be known before SUMO runs; {fix}")
    begin = _seconds(el.get("begin", "0"))
    end_txt = el.get("end")
    number = el.get("number")
    end = _seconds(end_txt) if end_txt is not None else None
    if begin is None or (end_txt is not None and end is None):
        raise ParameterError(f"{path}: bus flow {fid!r}: begin {el.get('begin')!r} / end {end_txt!r} are not times; {fix}")
    n = int(number) if number is not None else None
    if el.get("period") is not None:
        period = _seconds(el.get("period"))
    elif el.get("vehsPerHour") is not None:
        period = 3600.0 / float(el.get("vehsPerHour"))
    elif n is not None and end is not None:
        period = (end - begin) / n
    else:
        raise ParameterError(f"{path}: bus flow {fid!r} has no period, vehsPerHour or number with end; {fix}")
    if period is None or not period > 0:
        raise ParameterError(f"{path}: bus flow {fid!r}: period {el.get('period')!r} is not a time > 0; {fix}")
    period_ms = int(period * 1000 + 0.5)  # SUMO's TIME2STEPS: milliseconds, rounded
    if end is None and n is None:
        end = 3600.0  # SUMO's default end of a flow
    out = []
    i = 0
    while True:
        t_ms = int(begin * 1000 + 0.5) + i * period_ms
        if (n is not None and i >= n) or (end is not None and t_ms >= int(end * 1000 + 0.5)):
            break
        out.append(t_ms / 1000.0)
        i += 1
        if i > 1_000_000:
            raise ParameterError(f"{path}: bus flow {fid!r} makes over a million vehicles; {fix}")
    return out


def _stop_of(st, offset_s: float, path, vid) -> _Stop:
    """A stop element made absolute by ``offset_s`` (SUMO's until offset of where it was written)."""
    st = copy.deepcopy(st)
    for attr in ("until", "arrival"):
        if st.get(attr) is not None:
            t = _seconds(st.get(attr))
            if t is None:
                raise ScenarioError(f"{path}: a stop of bus {vid!r} has {attr}={st.get(attr)!r}; give a time in seconds")
            if offset_s:
                st.set(attr, _fmt(t + offset_s))
    dur = _seconds(st.get("duration", "0"))
    until = _seconds(st.get("until")) if st.get("until") is not None else None
    arrival = _seconds(st.get("arrival")) if st.get("arrival") is not None else None
    end_pos = st.get("endPos")
    return _Stop(st, st.get("busStop"), st.get("lane"), float(end_pos) if end_pos is not None else None,
                 float(dur or 0.0), until, arrival, st.get("tripId"))


def _fmt(t: float) -> str:
    return f"{t:.3f}".rstrip("0").rstrip(".")


def _named_routes(files) -> dict:
    """Top-level ``<route id=...>`` of additional files (SUMO loads them before the route files)."""
    out = {}
    for path in files:
        try:
            for _, el in etree.iterparse(_xml_source(path), events=("end",), tag="route"):
                parent = el.getparent()
                if el.get("id") and parent is not None and parent.getparent() is None:
                    out[el.get("id")] = copy.deepcopy(el)
        except (etree.XMLSyntaxError, OSError) as e:
            raise ScenarioError(f"{path}: not a readable SUMO file ({e}); fix it") from None
    return out


def _read_buses(route_files, kind: str, value: str, vclass: dict, dists: dict, named: dict | None = None):
    """The selected buses of the route files (flows expanded), the parsed trees of the files that have one, notes.
    ``named``: routes defined before the route files (the additional files'); each route file adds its own."""
    notes, buses, trees, seen_types, seen_lines = [], [], {}, set(), set()
    named = dict(named or {})
    if kind == "vtype":
        wanted = {v.strip() for v in value.split(",") if v.strip()}
        unknown = sorted(wanted - set(vclass) - set(dists))
        if unknown:
            raise ParameterError(f"buses = vtype={value}: no vType {', '.join(map(repr, unknown))} in the scenario; "
                                 f"its vTypes: {', '.join(sorted(set(vclass) - set(BUILTIN_VTYPES) | set(dists))[:30])}")
    line_re = _compile(value, "buses line=") if kind == "line" else None

    def type_class(t):
        if t in dists:
            classes = {vclass.get(m, DEFAULT_VCLASS) for m in dists[t]}
            return classes.pop() if len(classes) == 1 else "(mixed)"
        return vclass.get(t, DEFAULT_VCLASS)

    def selected(el, vtype):
        if kind == "vclass":
            return type_class(vtype) == value
        if kind == "vtype":
            return vtype in wanted
        line = el.get("line") or (el.get("id") if el.tag == "flow" else None)
        return line is not None and line_re.fullmatch(line) is not None

    ignored_trips = []
    for fi, path in enumerate(route_files):
        try:
            tree = etree.parse(str(path), etree.XMLParser(huge_tree=True, remove_blank_text=False))
        except (etree.XMLSyntaxError, OSError) as e:
            raise ScenarioError(f"{path}: not a readable SUMO route file ({e}); fix it") from None
        root = tree.getroot()
        named.update({el.get("id"): el for el in root.iterfind("route") if el.get("id")})
        mine = False
        for el in root:
            if not isinstance(el.tag, str) or el.tag not in _DEPARTING:
                continue
            vtype = el.get("type", "DEFAULT_VEHTYPE")
            seen_types.add(vtype)
            if el.get("line"):
                seen_lines.add(el.get("line"))
            if not selected(el, vtype):
                continue
            if el.tag == "trip":
                ignored_trips.append(el.get("id"))
                continue
            mine = True
            params = {p.get("key"): p.get("value") for p in el.iterfind("param")}
            child_route = el.find("route")
            embedded_stops = []
            route_stops = []  # a named route's: offset by each vehicle's depart
            if child_route is not None:  # an embedded route's stops count as the vehicle's own
                edges = (child_route.get("edges") or "").split()
                embedded_stops = list(child_route.iterfind("stop"))
            else:
                ref = named.get(el.get("route"))
                if ref is None:
                    raise ScenarioError(f"{path}: bus {el.get('id')!r} names route {el.get('route')!r}, which no route "
                                        "or additional file of the scenario defines (a routeDistribution cannot be "
                                        "imported); give the bus its route")
                edges = (ref.get("edges") or "").split()
                route_stops = list(ref.iterfind("stop"))
            own_stops = embedded_stops + list(el.iterfind("stop"))
            if el.tag == "flow":
                departs = _flow_departs(el, path)
                period = departs[1] - departs[0] if len(departs) > 1 else 0.0
                items = [(f"{el.get('id')}.{i}", t, i * period) for i, t in enumerate(departs)]
            else:
                depart = _seconds(el.get("depart", "0"))
                if depart is None:
                    notes.append(f"bus {el.get('id')!r} departs {el.get('depart')!r} (not a time): left as it is, not a bus")
                    continue
                items = [(el.get("id"), depart, 0.0)]
            for vid, depart, own_offset in items:
                stops = [_stop_of(s, depart, path, vid) for s in route_stops] + \
                        [_stop_of(s, own_offset, path, vid) for s in own_stops]
                buses.append(_Bus(vid, fi, el, vtype, float(depart), edges, stops, el.get("line"),
                                  el.get("id") if el.tag == "flow" else None, params.get("gtfs.route_name"), params))
        if mine:
            trees[fi] = tree
    if ignored_trips:
        notes.append(f"{len(ignored_trips)} selected <trip>s have no route before SUMO routes them and are left as "
                     f"they are, not buses ({ignored_trips[0]!r}, ...)")
    if not buses:
        what = {"vclass": f"a vType of vClass {value!r}", "vtype": f"vType {value!r}", "line": f"a line matching {value!r}"}[kind]
        types = ", ".join(f"{t} ({type_class(t)})" for t in sorted(seen_types)[:20]) or "none"
        lines = ", ".join(sorted(seen_lines)[:20]) or "none"
        raise ParameterError(f"buses = {kind}={value}: no vehicle or flow in the route files has {what}; the vehicles' "
                             f"vTypes (vClass): {types}; their lines: {lines}")
    return buses, trees, notes


# -- the net: lengths, speeds, positions ----------------------------------------------------
def _net_geometry(net_file: Path, edges_wanted: set):
    """edge id -> (length [m], speed [m/s], from (x, y), to (x, y)) for the wanted edges."""
    junction_xy, edge_nodes, lane0 = {}, {}, {}
    try:
        with _open_net(net_file) as f:
            for _, el in etree.iterparse(f, events=("end",), tag=("edge", "junction"), huge_tree=True):
                if el.tag == "junction":
                    if el.get("x") is not None:
                        junction_xy[el.get("id")] = (float(el.get("x")), float(el.get("y")))
                elif el.get("id") in edges_wanted and el.get("function") != "internal":
                    lane = el.find("lane")
                    edge_nodes[el.get("id")] = (el.get("from"), el.get("to"))
                    if lane is not None:
                        shape = [tuple(float(v) for v in p.split(",")[:2]) for p in (lane.get("shape") or "").split()]
                        lane0[el.get("id")] = (float(lane.get("length", "nan")), float(lane.get("speed", "13.89")),
                                               shape[0] if shape else None, shape[-1] if shape else None)
                el.clear()
    except (etree.XMLSyntaxError, OSError, EOFError, ValueError) as e:
        raise ScenarioError(f"{net_file}: not a readable SUMO network ({type(e).__name__}: {e})") from None
    out = {}
    for e, (a, b) in edge_nodes.items():
        length, speed, s0, s1 = lane0.get(e, (math.nan, 13.89, None, None))
        out[e] = (length, speed, s0 or junction_xy.get(a, (math.nan, math.nan)), s1 or junction_xy.get(b, (math.nan, math.nan)))
    return out


def _timing(bus: _Bus, geo: dict, lane_edge: dict, factor: float):
    """Per stop (scheduled arrival, expected departure) and the vehicle's expected end [s] (module docs: free flow x factor)."""
    t = bus.depart_s
    pos_edge, pos_m = 0, 0.0  # where the bus is: index into edges, metres along it
    times = []

    def run(to_edge: int, to_m: float) -> float:
        s = 0.0
        for k in range(pos_edge, to_edge + 1):
            length, speed, *_ = geo.get(bus.edges[k], (0.0, 13.89, None, None))
            a = pos_m if k == pos_edge else 0.0
            b = to_m if k == to_edge else length
            if math.isfinite(length):
                s += max(b - a, 0.0) / max(speed, 0.1)
        return factor * s

    for st in bus.stops:
        edge = lane_edge.get(st.bus_stop, (None, None))[0] if st.bus_stop else (st.lane.rsplit("_", 1)[0] if st.lane else None)
        at_m = lane_edge.get(st.bus_stop, (None, None))[1] if st.bus_stop else st.end_pos_m
        k = pos_edge
        while k < len(bus.edges) and bus.edges[k] != edge:
            k += 1
        if k == len(bus.edges):  # a stop off the route: SUMO will complain; time it where the bus is
            k, at_m = pos_edge, pos_m
        at_m = float(at_m if at_m is not None else geo.get(bus.edges[k], (0.0,))[0])
        arrive = t + run(k, at_m)
        leave = max(arrive + st.duration_s, st.until_s if st.until_s is not None else -math.inf)
        # the timetable's arrival where the stop has one: its arrival, else until - duration (gtfs2pt's rule)
        if st.arrival_s is not None:
            scheduled = st.arrival_s
        elif st.until_s is not None:
            scheduled = st.until_s - st.duration_s
        else:
            scheduled = arrive
        times.append((scheduled, leave))
        t, pos_edge, pos_m = leave, k, at_m
    end = t + run(len(bus.edges) - 1, geo.get(bus.edges[-1], (0.0,))[0]) if bus.edges else t
    return times, end


# -- chaining -------------------------------------------------------------------------------
def chain_vehicles(trips: pd.DataFrame, *, terminal_m: float = TERMINAL_M, min_layover_s: float = MIN_LAYOVER_S,
                   max_layover_s: float = MAX_LAYOVER_S) -> pd.Series:
    """Chain trips (one SUMO vehicle each) into blocks: the block index of each row.

    trips : columns ``vehicle``, ``line``, ``depart_s`` (its departure), ``end_s`` (its expected
        end), ``start_x_m``, ``start_y_m`` (where it starts), ``end_x_m``, ``end_y_m`` (where it
        ends), in net coordinates [m].

    In order of departure (then vehicle id), a trip follows the open block of its line whose last
    trip ends within ``terminal_m`` of where this one starts and ``min_layover_s`` to
    ``max_layover_s`` [s] before this one departs; of several, the one that ended first (the bus
    that has waited longest); else it starts a block. Blocks are numbered in order of their first
    departure. Deterministic: the same table gives the same blocks.

    >>> t = pd.DataFrame({"vehicle": ["a", "b", "c"], "line": ["1", "1", "1"], "depart_s": [0.0, 700.0, 100.0],
    ...                   "end_s": [600.0, 1300.0, 700.0], "start_x_m": [0.0, 1000.0, 0.0], "start_y_m": [0.0] * 3,
    ...                   "end_x_m": [1000.0, 0.0, 1000.0], "end_y_m": [0.0] * 3})
    >>> chain_vehicles(t).tolist()  # b leaves where a (and c) ended, 100 s after a's end
    [0, 0, 1]
    """
    order = trips.sort_values(["depart_s", "vehicle"], kind="stable").index
    block = pd.Series(-1, index=trips.index, dtype=int)
    open_blocks: dict = {}  # line -> list of [block, end_s, end_x, end_y]
    n = 0
    for i in order:
        r = trips.loc[i]
        best = None
        for cand in open_blocks.get(r["line"], []):
            b, end_s, ex, ey = cand
            gap = r["depart_s"] - end_s
            if not (min_layover_s <= gap <= max_layover_s):
                continue
            if math.hypot(r["start_x_m"] - ex, r["start_y_m"] - ey) > terminal_m:
                continue
            if best is None or (end_s, b) < (best[1], best[0]):
                best = cand
        if best is None:
            best = [n, None, None, None]
            open_blocks.setdefault(r["line"], []).append(best)
            n += 1
        block[i] = best[0]
        best[1:] = [float(r["end_s"]), float(r["end_x_m"]), float(r["end_y_m"])]
    return block


def _read_blocks_file(path, vehicles: set) -> dict:
    """vehicle -> block from a CSV ``vehicle,block`` (every row checked, errors name the row)."""
    import csv
    import io

    from ebussim.userfile import read_text

    p = Path(path)
    what = "give a CSV with a header vehicle,block and one row per bus vehicle"
    if not p.is_file():
        raise ParameterError(f"blocks file {p}: not found; {what}")
    rows = list(csv.DictReader(io.StringIO(read_text(p, "blocks file", ParameterError, what, encoding="utf-8"))))
    cols = set(rows[0]) if rows else set()
    if not {"vehicle", "block"} <= cols:
        raise ParameterError(f"blocks file {p}: columns {sorted(cols)}; {what}")
    out = {}
    for lineno, row in enumerate(rows, start=2):
        v, b = (row["vehicle"] or "").strip(), (row["block"] or "").strip()
        if not v or not b:
            raise ParameterError(f"blocks file {p} line {lineno}: vehicle {v!r}, block {b!r}: both must be given; {what}")
        if v not in vehicles:
            near = ", ".join(sorted(vehicles)[:5])
            raise ParameterError(f"blocks file {p} line {lineno}: vehicle {v!r} is not a bus of the scenario (they are "
                                 f"e.g. {near}; flows' vehicles are FLOWID.N); fix the row or the bus selection")
        if v in out:
            raise ParameterError(f"blocks file {p} line {lineno}: vehicle {v!r} is given a block twice; give it once")
        out[v] = b
    return out


# -- the import -----------------------------------------------------------------------------
def import_scenario(sumocfg, out_dir, *, buses: str = "vclass=bus", line_pattern: str | None = None,
                    blocks_file=None, max_layover_s: float = MAX_LAYOVER_S, min_layover_s: float = MIN_LAYOVER_S,
                    terminal_m: float = TERMINAL_M, free_flow_factor: float = FREE_FLOW_FACTOR,
                    config: ImportConfig | None = None) -> Scenario:
    """Import a SUMO scenario (its ``.sumocfg``, or a folder holding one) as a scenario folder ``out_dir``.

    See the module docs for what is written and what a trip, line and block are. The options are
    those of :class:`ImportConfig` (or give ``config``). Returns the folder as
    :func:`~ebussim.schedule.folder.read_scenario` reads it (its notes say what was done).
    ``out_dir`` must be empty or absent.
    """
    if config is None:
        config = ImportConfig(buses=buses, line_pattern=line_pattern, blocks_file=blocks_file, terminal_m=terminal_m,
                              min_layover_s=min_layover_s, max_layover_s=max_layover_s, free_flow_factor=free_flow_factor)
    src = read_scenario(sumocfg)
    out = Path(out_dir)
    if out.exists() and any(out.iterdir()):
        raise ParameterError(f"{out}: not empty; give a new folder for the imported scenario")
    if out.resolve() == src.folder.resolve():
        raise ParameterError(f"{out}: is the source scenario's folder; give another folder")
    kind, value = _selector(config.buses)
    vclass, dists = _vtypes([*src.route_files, *src.additional_files])
    found, trees, notes = _read_buses(src.route_files, kind, value, vclass, dists, _named_routes(src.additional_files))

    # line of each bus vehicle
    pat = _compile(config.line_pattern, "line_pattern") if config.line_pattern else None
    unmatched = []
    lines = []
    for b in found:
        line = None
        if pat is not None:
            m = pat.search(b.vid)
            if m:
                line = m.group(1) if m.groups() else m.group(0)
            else:
                unmatched.append(b.vid)
        line = line or b.route_name or b.line_attr or b.flow_id or " ".join(s.bus_stop or s.lane or "" for s in b.stops)
        lines.append(line)
    if unmatched:
        notes.append(f"line_pattern {config.line_pattern!r} matches no part of {len(unmatched)} bus id(s) "
                     f"({unmatched[0]!r}, ...): their line is their line attribute / flow id / stops")

    # geometry and expected times
    bus_stops = src.bus_stops
    lane_edge = {r.bus_stop: (r.lane_id.rsplit("_", 1)[0], 0.5 * (r.start_pos_m + r.end_pos_m))
                 for r in bus_stops.itertuples()}
    unknown_stops = sorted({s.bus_stop for b in found for s in b.stops if s.bus_stop and s.bus_stop not in lane_edge})
    if unknown_stops:
        raise ScenarioError(f"{src.sumocfg}: bus stops at busStop(s) {', '.join(unknown_stops[:5])}, which no additional "
                            "file defines; add the file with the busStops to the sumocfg's additional-files")
    geo = _net_geometry(src.net_file, {e for b in found for e in b.edges})
    no_route = [b for b in found if not b.edges or any(e not in geo for e in b.edges)]
    if no_route:
        if len(no_route) == len(found):
            raise ScenarioError(f"{src.sumocfg}: every bus drives edges the network {src.net_file.name} does not have "
                                f"(e.g. {no_route[0].vid!r}); repair the routes (e.g. duarouter --repair) or give the net "
                                "they were made for")
        missing = next(e for e in no_route[0].edges if e not in geo) if no_route[0].edges else "(no edges)"
        notes.append(f"{len(no_route)} bus vehicle(s) drive edges the network {src.net_file.name} does not have and are "
                     f"dropped from the scenario, as SUMO would refuse them (e.g. {no_route[0].vid!r}: edge {missing!r}); "
                     "repair their routes (e.g. duarouter --repair) to keep them")
        off = {id(b) for b in no_route}
        keep = [i for i, b in enumerate(found) if id(b) not in off]
        found, lines = [found[i] for i in keep], [lines[i] for i in keep]
    dropped_elements = {id(b.element) for b in no_route}
    rows = []
    timing = {}
    for b, line in zip(found, lines):
        times, end_s = _timing(b, geo, lane_edge, config.free_flow_factor)
        timing[b.vid] = (times, end_s)
        rows.append({"vehicle": b.vid, "line": line, "vtype": b.vtype, "depart_s": b.depart_s, "end_s": end_s,
                     "start_x_m": geo[b.edges[0]][2][0], "start_y_m": geo[b.edges[0]][2][1],
                     "end_x_m": geo[b.edges[-1]][3][0], "end_y_m": geo[b.edges[-1]][3][1]})
    vt = pd.DataFrame(rows)
    if vt["vehicle"].duplicated().any():
        raise ScenarioError(f"{src.sumocfg}: bus vehicle id {vt['vehicle'][vt['vehicle'].duplicated()].iloc[0]!r} is "
                            "used twice; SUMO needs unique ids")

    # blocks
    given = _read_blocks_file(config.blocks_file, set(vt["vehicle"])) if config.blocks_file else {}
    free = ~vt["vehicle"].isin(list(given))
    vt["bus"] = ""
    if free.any():
        chained = chain_vehicles(vt[free], terminal_m=config.terminal_m, min_layover_s=config.min_layover_s,
                                 max_layover_s=config.max_layover_s)
        first_line = vt[free].groupby(chained)["line"].first()  # blocks in order of first departure
        number, per_line = {}, {}
        for k, line in first_line.items():
            number[k] = per_line[line] = per_line.get(line, 0) + 1
        vt.loc[free, "bus"] = [f"{_safe(first_line[k])}-{number[k]}" for k in chained]
    if given:
        vt.loc[~free, "bus"] = vt.loc[~free, "vehicle"].map(given)
        if free.any():
            notes.append(f"{int(free.sum())} bus vehicle(s) not in the blocks file were chained by line and terminal")
        clash = set(vt.loc[~free, "bus"]) & set(vt.loc[free, "bus"])
        if clash:
            raise ParameterError(f"blocks file {config.blocks_file}: block {sorted(clash)[0]!r} is also the name of a chained "
                                 "block; rename it in the file")
    vt = vt.sort_values(["bus", "depart_s", "vehicle"], kind="stable").reset_index(drop=True)
    # the deadhead from the previous trip's end to this one's start (same bus), as the crow flies x DETOUR_FACTOR
    from ebussim.schedule.scenario import DETOUR_FACTOR

    prev = vt.groupby("bus")[["end_x_m", "end_y_m"]].shift(1)
    gap_m = np.hypot(vt["start_x_m"] - prev["end_x_m"], vt["start_y_m"] - prev["end_y_m"]).fillna(0.0)
    vt["unroaded_deadhead_m"] = np.round(DETOUR_FACTOR * gap_m.to_numpy(), 1)
    far = vt[gap_m > config.terminal_m]
    if len(far):  # only a blocks file chains so
        notes.append(f"{len(far)} trip(s) of the blocks file start more than terminal_m = {config.terminal_m:g} m from "
                     f"their bus's previous trip's end (e.g. {far['vehicle'].iloc[0]}: {gap_m[far.index[0]]:.0f} m); "
                     f"the deadhead is booked as {DETOUR_FACTOR:g} x the straight line")

    # trips: per vehicle, its runs of stops with one tripId (the vehicle id where none)
    bus_of = dict(zip(vt["vehicle"], vt["bus"]))
    unroaded_of = dict(zip(vt["vehicle"], vt["unroaded_deadhead_m"]))
    line_of = dict(zip(vt["vehicle"], vt["line"]))
    trip_rows, trip_of_stop = [], {}
    used_ids = set()
    for b in found:
        times, _ = timing[b.vid]
        runs = []
        current = None
        for k, st in enumerate(b.stops):
            tid = st.trip_id or current or b.vid
            if tid != current:
                runs.append([tid, []])
                current = tid
            runs[-1][1].append(k)
        for tid, ks in runs:
            uid = tid if tid not in used_ids else f"{b.vid}/{tid}"
            used_ids.add(uid)
            for k in ks:
                trip_of_stop[(b.vid, k)] = uid
            trip_rows.append({"trip_id": uid, "block": b.vid, "bus": bus_of[b.vid], "route_id": line_of[b.vid],
                              "start_s": times[ks[0]][1], "end_s": times[ks[-1]][0], "stops": len(ks)})
    no_stops = [b.vid for b in found if not b.stops]
    if no_stops:
        notes.append(f"{len(no_stops)} bus vehicle(s) have no stop and so no trip ({no_stops[0]!r}, ...); they drive "
                     "and use energy in their bus's day")

    out_tmp = out.parent / f".import-{out.name}-{uuid.uuid4().hex[:8]}"
    out_tmp.mkdir(parents=True)
    try:
        _write(src, out_tmp, found, trees, bus_of, unroaded_of, trip_of_stop, dropped_elements)
        trips = pd.DataFrame(trip_rows, columns=["trip_id", "block", "bus", "route_id", "start_s", "end_s", "stops"])
        trips = trips.sort_values(["bus", "start_s"], kind="stable").reset_index(drop=True)
        blocks = vt.assign(block=vt["vehicle"], trips=vt["vehicle"].map(trips.groupby("block").size()).fillna(0).astype(int),
                           first_departure_s=vt["vehicle"].map(trips.groupby("block")["start_s"].min()),
                           last_arrival_s=vt["vehicle"].map(trips.groupby("block")["end_s"].max()),
                           pull_out_m=0.0, pull_in_m=0.0,
                           route_edges=vt["vehicle"].map({b.vid: len(b.edges) for b in found}))
        blocks = blocks[["block", "bus", "trips", "depart_s", "first_departure_s", "last_arrival_s", "pull_out_m",
                         "pull_in_m", "route_edges", "unroaded_deadhead_m"]]
        stops_table = bus_stops[["bus_stop", "stop_id", "lane_id", "start_pos_m", "end_pos_m", "name"]]
        from ebussim.schedule.blocks import fleet_report

        fleet = fleet_report(trips.assign(block=trips["bus"]))
        trips.to_csv(out_tmp / "trips.csv", index=False)
        blocks.to_csv(out_tmp / "blocks.csv", index=False)
        stops_table.to_csv(out_tmp / "stops.csv", index=False)
        fleet.to_csv(out_tmp / "fleet.csv", index=False)
        n_flows = len({b.flow_id for b in found if b.flow_id})
        counts = {"vehicles": len(found), "from_flows": int(sum(b.flow_id is not None for b in found)), "flows": n_flows,
                  "buses": int(vt["bus"].nunique()), "trips": len(trips), "lines": int(vt["line"].nunique()),
                  "bus_stops": len(bus_stops), "bus_stops_served": len({s.bus_stop for b in found for s in b.stops if s.bus_stop}),
                  "chained_deadheads": int((vt["unroaded_deadhead_m"] > 0).sum()),
                  "vtypes": sorted(set(vt["vtype"]))}
        summary = (f"{counts['vehicles']} vehicles"
                   + (f" ({counts['from_flows']} from {n_flows} flows)" if n_flows else "")
                   + f" -> {counts['buses']} buses (blocks), {counts['trips']} trips, {counts['lines']} lines, "
                   f"{counts['bus_stops']} busStops ({counts['bus_stops_served']} served)")
        notes.insert(0, summary)
        record = {"source": str(Path(src.sumocfg).resolve()), "options": config.to_dict(), "counts": counts,
                  "notes": notes, "buses": {k: list(g["vehicle"]) for k, g in vt.groupby("bus", sort=True)}}
        (out_tmp / IMPORT_RECORD).write_text(json.dumps(record, indent=1))
        if out.exists():
            out.rmdir()
        os.replace(out_tmp, out)
    finally:
        if out_tmp.exists():
            shutil.rmtree(out_tmp, ignore_errors=True)
    for n in notes[1:]:
        warnings.warn(n, stacklevel=2)
    return read_scenario(out / SUMOCFG_NAME, notes=notes)


def _safe(line: str) -> str:
    """A line as part of a bus id (no spaces)."""
    return re.sub(r"\s+", "_", str(line))[:40] or "line"


def _write(src: Scenario, out: Path, found, trees, bus_of, unroaded_of, trip_of_stop, dropped=frozenset()) -> None:
    """Copy the source's files into ``out`` and rewrite the route files that hold buses."""
    places = copy_places(src)

    def place(p) -> Path:
        dest = out / places[Path(p).resolve()]
        dest.parent.mkdir(parents=True, exist_ok=True)
        return dest

    for p in (src.net_file, *src.additional_files):
        shutil.copyfile(p, place(p))
    by_file = {}
    for b in found:
        by_file.setdefault(b.file_index, []).append(b)
    for fi, p in enumerate(src.route_files):
        dest = place(p)
        if fi not in trees:
            shutil.copyfile(p, dest)
            continue
        _rewrite(trees[fi], by_file.get(fi, []), bus_of, unroaded_of, trip_of_stop, dropped).write(
            str(dest), xml_declaration=True, encoding="UTF-8", compression=9 if _gzipped(p) else 0)  # gzipped stays gzipped
    root = config_for_copy(src, places)
    etree.ElementTree(root).write(str(out / SUMOCFG_NAME), pretty_print=True, xml_declaration=True, encoding="UTF-8")


def _rewrite(tree, buses, bus_of, unroaded_of, trip_of_stop, dropped=frozenset()):
    """The route file with its buses made ebussim's (module docs); other elements as they were,
    departures in order (SUMO reads a route file in order of departure)."""
    root = tree.getroot()
    by_element = {}
    for b in buses:
        by_element.setdefault(id(b.element), []).append(b)
    children = list(root)
    new_children = []
    for el in children:
        group = by_element.get(id(el))
        if group is None:
            if id(el) not in dropped:  # a dropped bus (no route on the net) goes
                new_children.append(el)
            continue
        for b in group:
            new_children.append(_bus_element(b, bus_of[b.vid], unroaded_of[b.vid], trip_of_stop))
    for el in children:
        root.remove(el)
    # definitions and non-departing elements keep their place before the departures; departures sorted stably
    def depart_of(el):
        if not isinstance(el.tag, str) or el.tag not in _DEPARTING + ("person", "personFlow", "container", "containerFlow"):
            return None
        t = _seconds(el.get("depart", el.get("begin", "0")))
        return t

    keyed = [(depart_of(el), i, el) for i, el in enumerate(new_children)]
    fixed = [x for x in keyed if x[0] is None]
    moving = sorted((x for x in keyed if x[0] is not None), key=lambda x: (x[0], x[1]))
    for _, _, el in fixed:
        root.append(el)
    for _, _, el in moving:
        root.append(el)
    return tree


def _bus_element(b: _Bus, bus: str, unroaded_m: float, trip_of_stop) -> object:
    """The ``<vehicle>`` of one selected bus: the source's attributes and children, its own route and stops."""
    src = b.element
    veh = etree.Element("vehicle")
    for k, v in src.attrib.items():
        if src.tag == "flow" and k in ("begin", "end", "period", "number", "vehsPerHour", "probability", "id"):
            continue
        if k in ("route",):
            continue
        veh.set(k, v)
    veh.set("id", b.vid)
    veh.set("depart", _fmt(b.depart_s))
    veh.tail = "\n    "
    for child in src:
        if isinstance(child.tag, str) and child.tag in ("route", "stop"):
            continue
        if isinstance(child.tag, str) and child.tag == "param" and child.get("key") in ("bus", "unroaded_deadhead_m"):
            continue
        veh.append(copy.deepcopy(child))
    etree.SubElement(veh, "param", key="bus", value=str(bus))
    if unroaded_m > 0:
        etree.SubElement(veh, "param", key="unroaded_deadhead_m", value=f"{unroaded_m:.1f}")
    etree.SubElement(veh, "route", edges=" ".join(b.edges))
    for k, st in enumerate(b.stops):
        el = copy.deepcopy(st.element)
        el.tail = None
        el.set("tripId", trip_of_stop[(b.vid, k)])
        veh.append(el)
    etree.indent(veh, space="    ", level=1)
    veh.tail = "\n    "
    return veh


# -- the import cache ---------------------------------------------------------------------
@dataclass(frozen=True)
class ImportInfo:
    """An imported scenario folder from the cache: ``reused`` or imported now (in ``built_s``)."""

    folder: Path
    key: str
    reused: bool
    built_s: float
    source: str

    @property
    def summary(self) -> str:
        """What the import made ("176 vehicles -> 134 buses (blocks), ..."), from its ``import.json``."""
        try:
            return json.loads((self.folder / IMPORT_RECORD).read_text())["notes"][0]
        except (OSError, ValueError, KeyError, IndexError):
            return ""

    def describe(self) -> str:
        what = "import reused" if self.reused else "imported"
        made = f"{self.summary}; " if self.summary else ""
        return f"{what} ({made}hash {self.key[:12]}…, imported in {self.built_s:.1f} s) -> {self.folder}"


def import_inputs(sumocfg, config: ImportConfig) -> dict:
    """What an import depends on: the SHA-256 of the sumocfg and every file it names, the blocks
    file's, the options and the ebussim version."""
    import ebussim
    from ebussim.runfolder import file_sha256

    src = read_scenario(sumocfg)
    files = {"sumocfg": file_sha256(src.sumocfg)}
    for p in (src.net_file, *src.route_files, *src.additional_files):
        files[os.path.relpath(Path(p).resolve(), src.folder.resolve())] = file_sha256(p)
    cfg = config.to_dict()
    if cfg.get("blocks_file"):
        bf = Path(cfg["blocks_file"])
        if not bf.is_file():
            raise ParameterError(f"blocks file {bf}: not found; give a CSV with a header vehicle,block")
        cfg["blocks_file"] = f"sha256:{file_sha256(bf)}"
    return {"files": files, "config": cfg, "ebussim": ebussim.__version__, "kind": "sumo import"}


def cached_import(sumocfg, config: ImportConfig, *, root=None) -> ImportInfo:
    """The imported folder of ``sumocfg`` with ``config``: from the build cache when the inputs'
    key matches (``import reused``), else imported now and kept (the cache of
    :mod:`ebussim.spec.build_cache`: ``$EBUSSIM_BUILD_CACHE``, ...; entry ``import-<key>``)."""
    from datetime import datetime, timezone

    from ebussim.schedule.cache import cache_root

    cfg_path = find_sumocfg(sumocfg)
    inputs = import_inputs(cfg_path, config)
    key = hashlib.sha256(json.dumps(inputs, sort_keys=True).encode()).hexdigest()
    base = cache_root(root)
    entry = base / f"import-{key[:16]}"
    rec_path = entry / "cache.json"
    try:
        rec = json.loads(rec_path.read_text())
    except (OSError, ValueError):
        rec = None
    if rec is not None and rec.get("key") == key:
        try:  # the import's notes again (dropped buses, unmatched ids, ...): they hold for every run of it
            notes = json.loads((entry / IMPORT_RECORD).read_text()).get("notes", [])[1:]
        except (OSError, ValueError):
            notes = []
        for n in notes:
            warnings.warn(f"{n} (import {key[:12]}…)", stacklevel=2)
        return ImportInfo(entry, key, True, float(rec.get("built_s", math.nan)), str(cfg_path))
    try:
        base.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise ParameterError(f"build cache {base}: cannot create it ({e.strerror}); give a writable folder "
                             "(EBUSSIM_BUILD_CACHE)") from None
    tmp = base / f".importing-{key[:16]}-{uuid.uuid4().hex[:8]}"
    t0 = time.perf_counter()
    try:
        import_scenario(cfg_path, tmp, config=config)
        built_s = time.perf_counter() - t0
        (tmp / "cache.json").write_text(json.dumps({"key": key, "inputs": inputs, "source": str(Path(cfg_path).resolve()),
                                                    "built_s": round(built_s, 3),
                                                    "built_utc": datetime.now(timezone.utc).isoformat(timespec="seconds")}, indent=1))
        def complete() -> bool:  # the entry holds a finished import of this key (written whole, then renamed)
            try:
                return json.loads(rec_path.read_text()).get("key") == key
            except (OSError, ValueError):
                return False

        if entry.exists():  # an incomplete leftover, or another process's import of the same key (keep that one)
            if complete():
                shutil.rmtree(tmp)
                return ImportInfo(entry, key, False, built_s, str(cfg_path))
            shutil.rmtree(entry, ignore_errors=True)
        try:
            os.replace(tmp, entry)
        except OSError:  # another process renamed its import of the same key into place first: keep that one
            if not complete():
                raise
            shutil.rmtree(tmp, ignore_errors=True)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return ImportInfo(entry, key, False, built_s, str(cfg_path))
