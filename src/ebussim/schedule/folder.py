"""The one reader of a scenario folder: :func:`read_scenario` returns a :class:`Scenario`.

A scenario folder is what ``ebussim gtfs build`` writes (:func:`ebussim.schedule.scenario.write_scenario`):
a ``.sumocfg`` naming the net, route and additional files, and the tables ``trips.csv``,
``blocks.csv``, ``stops.csv`` and ``fleet.csv``. A foreign SUMO scenario (a sumocfg, a net,
routes and additionals, no tables) reads too: its tables are empty with the right columns and
:meth:`Scenario.require` gives the error for a caller that needs one.

Identifiers (trip, route, bus, block, stop, busStop, lane, vehicle) are strings everywhere, so
a GTFS trip id ``007`` stays ``007`` and matches SUMO's ``tripId``. Reading is cheap: the sumocfg
is parsed and every file it names is checked at once (cheap checks fail eagerly); the tables,
the route files, the busStops and the net's heights are read on first use, once (the expensive
paths succeed lazily), and every table handed out is a copy, so a caller's edit cannot leak into
the next caller's view.
"""

from __future__ import annotations

import gzip
import math
import re
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pandas as pd
from lxml import etree

from ebussim.errors import ScenarioError

BUILD_HINT = "build one with `ebussim gtfs build FEED --date YYYY-MM-DD --out DIR`"
REBUILD_HINT = "rebuild the scenario with `ebussim gtfs build FEED --date YYYY-MM-DD --out DIR`"

#: The tables of a scenario folder: file, id columns (strings), numeric columns, optional columns.
TABLES = {
    "trips": ("trips.csv", ("trip_id", "block", "bus", "route_id"), ("start_s", "end_s", "stops"), {"route_id"}),
    "blocks": ("blocks.csv", ("block", "bus"), ("trips", "depart_s", "first_departure_s", "last_arrival_s",
                                                 "pull_out_m", "pull_in_m", "route_edges", "unroaded_deadhead_m"),
               {"unroaded_deadhead_m"}),
    "stops": ("stops.csv", ("bus_stop", "stop_id", "lane_id", "name"), ("start_pos_m", "end_pos_m", "gtfs_lat_deg",
                                                                          "gtfs_lon_deg"),
              {"name", "gtfs_lat_deg", "gtfs_lon_deg"}),
    "fleet": ("fleet.csv", ("route_id",), ("trips", "blocks", "peak_simultaneous_trips"), set()),
}

#: pandas' default missing-value strings, applied to numeric columns only: an id "NA" or "null" stays a string.
_NA = ["", "#N/A", "#N/A N/A", "#NA", "-1.#IND", "-1.#QNAN", "-NaN", "-nan", "1.#IND", "1.#QNAN", "<NA>", "N/A",
       "NA", "NULL", "NaN", "None", "n/a", "nan", "null"]

BUS_COLUMNS = ["vehicle", "bus", "vtype", "depart_s", "unroaded_deadhead_m"]
BUS_STOP_COLUMNS = ["bus_stop", "stop_id", "lane_id", "start_pos_m", "end_pos_m", "name", "lon_deg", "lat_deg"]
STOP_CALL_COLUMNS = ["vehicle", "bus", "bus_stop", "trip_id", "until_s"]


@dataclass(frozen=True, eq=False)
class Scenario:
    """A scenario folder, read by :func:`read_scenario`.

    Paths are the folder joined with what the sumocfg names (absolute where it names them so).
    ``begin_s``/``end_s`` are the sumocfg's ``<time>`` (SUMO's defaults: begin 0, no end: None).
    ``outputs`` maps the sumocfg's output options (``stop-output``, ...) to their paths.
    ``absent_tables`` names the tables whose CSV the folder does not hold (they read as empty).
    ``notes`` are the builder's notes (:func:`write_scenario`) and the reader's.

    Read on first use: :attr:`trips`, :attr:`blocks`, :attr:`stops` (the busStops per GTFS stop,
    ``stops.csv``), :attr:`fleet`, :attr:`buses`, :attr:`stop_calls`, :attr:`routes`,
    :attr:`bus_stops` and :attr:`has_elevation`.
    """

    folder: Path
    sumocfg: Path
    net_file: Path
    route_files: tuple = ()
    additional_files: tuple = ()
    begin_s: float = 0.0
    end_s: float | None = None
    outputs: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))
    absent_tables: tuple = ()
    notes: tuple = ()

    # -- tables (CSV) ---------------------------------------------------------------------
    @property
    def trips(self) -> pd.DataFrame:
        """Per timetabled trip: trip_id, block (SUMO vehicle), bus, route_id, start_s, end_s, stops."""
        return self._table("trips")

    @property
    def blocks(self) -> pd.DataFrame:
        """Per SUMO vehicle of a bus: block, bus, trips, depart_s, first_departure_s, last_arrival_s,
        pull_out_m, pull_in_m, route_edges."""
        return self._table("blocks")

    @property
    def stops(self) -> pd.DataFrame:
        """``stops.csv``: one busStop per GTFS stop and lane: bus_stop, stop_id, lane_id, start_pos_m, end_pos_m, name
        (the feed's stop_name), and where the build had the feed's stops gtfs_lat_deg, gtfs_lon_deg (the feed's
        stop_lat, stop_lon)."""
        return self._table("stops")

    @property
    def fleet(self) -> pd.DataFrame:
        """Buses per route next to the peak of simultaneous trips (route_id ``(all)``: the whole day)."""
        return self._table("fleet")

    def require(self, *tables: str, purpose: str = "this") -> None:
        """Raise :class:`ScenarioError` if the folder lacks one of these tables' CSV files."""
        unknown = sorted(set(tables) - set(TABLES))
        if unknown:
            raise ValueError(f"unknown table(s) {unknown}; known: {sorted(TABLES)}")
        missing = [TABLES[t][0] for t in tables if t in self.absent_tables]
        if missing:
            raise ScenarioError(f"{self.folder}: {', '.join(missing)} {'is' if len(missing) == 1 else 'are'} missing, "
                                f"which {purpose} needs; a scenario folder of `ebussim gtfs build` has them ({BUILD_HINT}), "
                                "and so has a SUMO scenario imported with `ebussim import-sumo SUMOCFG --out DIR`")

    def _table(self, name: str) -> pd.DataFrame:
        if name not in self._tables:  # each table read once, on first use; a bad one spoils only itself
            self._tables[name] = _read_table(self.folder, name, name in self.absent_tables)
        return self._tables[name].copy()

    @cached_property
    def _tables(self) -> dict:
        return {}

    # -- route files ----------------------------------------------------------------------
    @property
    def buses(self) -> pd.DataFrame:
        """The buses: one row per SUMO vehicle with a ``bus`` parameter (vehicle, bus, vtype,
        depart_s, unroaded_deadhead_m: the estimated distance of a deadhead before this vehicle
        that the network has no road for, 0 for none) in order of departure (stable: file order within one second), as the coupled
        run numbers them."""
        return self._routes[0].copy()

    @property
    def stop_calls(self) -> pd.DataFrame:
        """Every ``<stop>`` of every bus in route-file order: vehicle, bus, bus_stop, trip_id
        (the stop's ``tripId``), until_s (NaN where it has none)."""
        return self._routes[1].copy()

    @property
    def routes(self):
        """Vehicle id -> its route's edges (a tuple), for every bus (read-only mapping)."""
        return self._routes[2]

    @cached_property
    def _routes(self):
        return _read_routes(self.route_files, self.sumocfg)

    # -- additional files and the net -----------------------------------------------------
    @property
    def bus_stops(self) -> pd.DataFrame:
        """The ``<busStop>`` elements of the additional files: bus_stop (id), stop_id (the id
        before ``@``: the GTFS stop), lane_id, start_pos_m, end_pos_m (SUMO's defaults and
        negative positions resolved on the lane), name, and lon_deg/lat_deg of the stop's middle
        where the net has a geo projection (NaN otherwise)."""
        return self._bus_stops.copy()

    @cached_property
    def _bus_stops(self) -> pd.DataFrame:
        return _read_bus_stops(self.additional_files, self.net_file)

    @cached_property
    def has_elevation(self) -> bool:
        """Whether the net has heights (3-D lane shapes); on a flat one the plugin reads speeds only."""
        return _net_has_elevation(self.net_file)

    def config(self):
        """The sumocfg as a fresh lxml root element (a copy to edit, e.g. into a run's config)."""
        return _parse_xml(self.sumocfg, "SUMO configuration").getroot()

    def read_net(self, *, with_internal: bool = False):
        """The net as a ``sumolib`` net (seconds on a city network: read it only where needed)."""
        import sumolib

        try:
            return sumolib.net.readNet(str(self.net_file), withInternal=with_internal)
        except Exception as e:  # sumolib raises what its SAX parser raises
            raise ScenarioError(f"{self.net_file}: not a readable SUMO network ({type(e).__name__}: {e}); "
                                f"{REBUILD_HINT}") from None


def copy_places(scen: Scenario) -> dict:
    """Where each file the sumocfg names goes in a copy of the scenario folder: {resolved source path:
    path relative to the copy} (its place relative to the folder; a file outside it goes to
    ``external/<k>_<name>``, ``k`` its position among the net, route and additional files). The run
    record's copy and the import of a foreign scenario both lay their copies out so."""
    folder = scen.folder.resolve()
    places = {}
    for i, p in enumerate([scen.net_file, *scen.route_files, *scen.additional_files]):
        p = Path(p).resolve()
        try:
            rel = p.relative_to(folder)
        except ValueError:
            rel = Path("external") / f"{i}_{p.name}"
        places.setdefault(p, rel)
    return places


def config_for_copy(scen: Scenario, places: dict):
    """The sumocfg (a fresh lxml root) naming its input files where :func:`copy_places` put them."""
    root = scen.config()
    for tag, paths in (("net-file", [scen.net_file]), ("route-files", scen.route_files),
                       ("additional-files", scen.additional_files)):
        el = root.find(f"input/{tag}")
        if el is not None:
            el.set("value", ",".join(places[Path(q).resolve()].as_posix() for q in paths))
    return root


def find_sumocfg(path) -> Path:
    """The ``.sumocfg`` of a scenario folder (or the file itself); a folder's ``run.sumocfg``
    (a run's copy) counts only when it is the only one."""
    p = Path(path)
    if p.is_file():
        return p
    if not p.is_dir():
        raise ScenarioError(f"{p}: no such scenario folder; {BUILD_HINT}")
    cfgs = sorted(p.glob("*.sumocfg"))
    cfgs = [c for c in cfgs if c.name != "run.sumocfg"] or cfgs
    if not cfgs:
        raise ScenarioError(f"{p}: no .sumocfg in this folder, so it is not a scenario folder; {BUILD_HINT}")
    if len(cfgs) > 1:
        raise ScenarioError(f"{p}: {len(cfgs)} .sumocfg files ({', '.join(c.name for c in cfgs[:4])}); give the one to use")
    return cfgs[0]


def is_scenario(path) -> bool:
    """Whether ``path`` is a sumocfg or a folder holding one (without reading it)."""
    p = Path(path)
    return (p.is_file() and p.suffix == ".sumocfg") or (p.is_dir() and any(p.glob("*.sumocfg")))


def read_scenario(folder_or_sumocfg, *, notes=()) -> Scenario:
    """Read a scenario folder (or its ``.sumocfg``).

    Checks at once that the sumocfg parses, names a net file, and that every file it names
    exists (:class:`ScenarioError` naming the folder, the file and the fix); the rest is read on
    first use. ``notes`` are kept with the scenario (the builder's). A :class:`Scenario` is
    returned as it is (so a function can take either).
    """
    if isinstance(folder_or_sumocfg, Scenario):
        return folder_or_sumocfg
    cfg_path = find_sumocfg(folder_or_sumocfg)
    folder = cfg_path.parent
    root = _parse_xml(cfg_path, "SUMO configuration").getroot()

    def files(option: str) -> tuple:
        el = root.find(f"input/{option}")
        if el is None:
            return ()
        out = []
        for name in (el.get("value") or "").split(","):
            name = name.strip()
            if not name:
                continue
            p = folder / name
            if not p.is_file():
                raise ScenarioError(f"{cfg_path}: {option} {name} is missing ({p}); restore it or {REBUILD_HINT}")
            out.append(p)
        return tuple(out)

    nets = files("net-file")
    if len(nets) != 1:
        raise ScenarioError(f"{cfg_path}: {'no' if not nets else len(nets)} <net-file> in <input>; "
                            f"a SUMO configuration names one network; fix it or {REBUILD_HINT}")
    outputs = {}
    out_el = root.find("output")
    for el in out_el if out_el is not None else []:
        if isinstance(el.tag, str) and el.get("value"):
            outputs[el.tag] = folder / el.get("value")
    absent = tuple(name for name, (file, *_) in TABLES.items() if not (folder / file).is_file())
    own = []
    if "trips" in absent:
        own.append(f"{folder}: no trips.csv (not a scenario of `ebussim gtfs build`): its tables are empty")
    return Scenario(
        folder=folder, sumocfg=cfg_path, net_file=nets[0], route_files=files("route-files"),
        additional_files=files("additional-files"), begin_s=_cfg_time(root, "begin", cfg_path) or 0.0,
        end_s=_cfg_time(root, "end", cfg_path), outputs=MappingProxyType(outputs), absent_tables=absent,
        notes=tuple(notes) + tuple(own),
    )


# -- readers ------------------------------------------------------------------------------
def _parse_xml(path: Path, what: str):
    try:
        return etree.parse(str(path))
    except (etree.XMLSyntaxError, OSError) as e:
        raise ScenarioError(f"{path}: not a readable {what} ({e}); fix it or {REBUILD_HINT}") from None


def _seconds(text: str):
    """SUMO's time values: seconds, or [D:]HH:MM:SS; None if neither."""
    try:
        return float(text)
    except (TypeError, ValueError):
        pass
    parts = str(text).split(":")
    if 3 <= len(parts) <= 4:
        try:
            nums = [float(x) for x in parts]
        except ValueError:
            return None
        return sum(v * f for v, f in zip(reversed(nums), (1, 60, 3600, 86400)))
    return None


def _cfg_time(root, tag: str, cfg_path: Path):
    el = root.find(f"time/{tag}")
    if el is None:
        return None
    value = _seconds(el.get("value"))
    if value is None:
        raise ScenarioError(f"{cfg_path}: <time><{tag}> = {el.get('value')!r}; give seconds (e.g. 86400) or HH:MM:SS")
    return value


def _read_table(folder: Path, name: str, absent: bool) -> pd.DataFrame:
    file, ids, numeric, optional = TABLES[name]
    if absent:
        return pd.DataFrame({**{c: pd.Series(dtype=object) for c in ids}, **{c: pd.Series(dtype=float) for c in numeric}})
    path = folder / file
    fix = REBUILD_HINT
    try:
        header = list(pd.read_csv(path, nrows=0).columns)
        na = {c: ([] if c in ids else _NA) for c in header}
        df = pd.read_csv(path, dtype={c: str for c in ids if c in header}, keep_default_na=False, na_values=na)
    except pd.errors.EmptyDataError:
        raise ScenarioError(f"{path}: the file is empty; {fix}") from None
    except (pd.errors.ParserError, UnicodeDecodeError, ValueError) as e:
        raise ScenarioError(f"{path}: not a readable CSV table ({str(e).strip().splitlines()[-1]}); {fix}") from None
    except OSError as e:
        raise ScenarioError(f"{path}: cannot be read ({e.strerror or e}); check its permissions") from None
    missing = [c for c in ids + numeric if c not in df.columns and c not in optional]
    if missing:
        raise ScenarioError(f"{path}: no column(s) {', '.join(missing)} (it has {', '.join(map(str, df.columns[:10]))}); {fix}")
    for c in numeric:
        if c not in df.columns:  # an optional number (stops.csv's gtfs_lat_deg of a folder built without them)
            df[c] = np.nan
            continue
        if pd.api.types.is_numeric_dtype(df[c]):
            continue
        values = pd.to_numeric(df[c], errors="coerce")
        bad = values.isna() & df[c].notna()
        if bad.any():
            row = int(np.flatnonzero(bad.to_numpy())[0])
            raise ScenarioError(f"{path}: column {c}, row {row + 2}: {df[c].iloc[row]!r} is not a number; {fix}")
        df[c] = values.astype(float)  # a header-only table
    return df


def _read_routes(route_files, cfg_path):
    """One pass over the route files: the buses, their stops and their routes."""
    buses, calls, routes = [], [], {}
    named = {}  # top-level <route id=...>: edges, stops
    for path in route_files:
        try:
            for _, el in etree.iterparse(_xml_source(path), events=("end",), tag=("vehicle", "route")):
                if el.tag == "route":
                    if el.getparent() is not None and el.getparent().tag != "vehicle" and el.get("id"):
                        named[el.get("id")] = ((el.get("edges") or "").split(), _stops(el))
                        el.clear()
                    continue
                params = {p.get("key"): p.get("value") for p in el.iterfind("param")}
                bus = params.get("bus")
                if bus is not None:
                    vid = el.get("id")
                    depart = _seconds(el.get("depart", "0"))
                    if depart is None:
                        raise ScenarioError(f"{path}: vehicle {vid!r} departs at {el.get('depart')!r}; give a time in seconds")
                    buses.append((vid, bus, el.get("type", "DEFAULT_VEHTYPE"), depart,
                                  _unroaded_m(params.get("unroaded_deadhead_m"), path, vid)))
                    child = el.find("route")
                    if child is not None:
                        edges, stops = (child.get("edges") or "").split(), []
                    else:
                        edges, stops = named.get(el.get("route"), ([], []))
                    routes[vid] = tuple(edges)
                    calls.extend((vid, bus, *st) for st in stops + _stops(el))
                el.clear()
        except (etree.XMLSyntaxError, OSError) as e:
            raise ScenarioError(f"{path}: not a readable SUMO route file ({e}); fix it or {REBUILD_HINT}") from None
    df = pd.DataFrame(buses, columns=BUS_COLUMNS)
    df = df.sort_values("depart_s", kind="stable").reset_index(drop=True)
    return df, pd.DataFrame(calls, columns=STOP_CALL_COLUMNS), MappingProxyType(routes)


def _unroaded_m(value, path, vid) -> float:
    """A vehicle's ``unroaded_deadhead_m`` parameter (the deadhead before it that has no road) [m]; 0 without one."""
    if value is None:
        return 0.0
    try:
        m = float(value)
    except ValueError:
        m = math.nan
    if not (math.isfinite(m) and 0.0 <= m <= 1e6):
        raise ScenarioError(f"{path}: vehicle {vid!r} has unroaded_deadhead_m={value!r}; give a distance in metres "
                            f"(0..1e6) or remove the parameter")
    return m


def _stops(el) -> list:
    """(busStop, tripId, until [s] or NaN) of the <stop> elements under a vehicle or route."""
    out = []
    for st in el.iter("stop"):
        until = st.get("until")
        until_s = _seconds(until) if until is not None else None
        out.append((st.get("busStop"), st.get("tripId"), np.nan if until_s is None else until_s))
    return out


def _gzipped(path: Path) -> bool:
    """Whether a file is gzipped, told by its first bytes as SUMO tells it (not by its name)."""
    with open(path, "rb") as f:
        return f.read(2) == b"\x1f\x8b"


def _open_net(net_file: Path):
    return gzip.open(net_file, "rb") if _gzipped(net_file) else open(net_file, "rb")


def _xml_source(path: Path):
    """What lxml's iterparse reads for a SUMO XML file: its name when plain (libxml2 reads it), a
    decompressing file object when gzipped (iterparse of a ``.rou.xml.gz``'s name does not decompress;
    SUMO reads both)."""
    return gzip.open(path, "rb") if _gzipped(path) else str(path)


def _net_has_elevation(net_file: Path) -> bool:
    # A regex over the raw bytes (no XML parse): the first 3-D shape answers.
    three_d = re.compile(rb'shape="[-0-9.e]+,[-0-9.e]+,[-0-9.e]+[ "]')
    try:
        with _open_net(net_file) as f:
            tail = b""
            while chunk := f.read(1 << 22):
                if three_d.search(tail + chunk):
                    return True
                tail = chunk[-200:]
    except (OSError, EOFError) as e:  # a damaged .gz
        raise ScenarioError(f"{net_file}: not a readable SUMO network ({type(e).__name__}: {e}); {REBUILD_HINT}") from None
    return False


def _read_bus_stops(additional_files, net_file: Path) -> pd.DataFrame:
    rows = []
    for path in additional_files:
        try:
            for _, el in etree.iterparse(_xml_source(path), events=("end",), tag="busStop"):
                rows.append({"bus_stop": el.get("id"), "lane_id": el.get("lane"), "start": el.get("startPos"),
                             "end": el.get("endPos"), "name": el.get("name", ""), "file": path})
                el.clear()
        except (etree.XMLSyntaxError, OSError) as e:
            raise ScenarioError(f"{path}: not a readable SUMO additional file ({e}); fix it or {REBUILD_HINT}") from None
    if not rows:
        return pd.DataFrame({c: pd.Series(dtype=float if c.endswith(("_m", "_deg")) else object) for c in BUS_STOP_COLUMNS})
    lanes, location = _net_lanes(net_file, {r["lane_id"] for r in rows})
    out = []
    for r in rows:
        if r["lane_id"] not in lanes:
            raise ScenarioError(f"{r['file']}: busStop {r['bus_stop']!r} stands on lane {r['lane_id']!r}, which the network "
                                f"{net_file.name} does not have; fix the additional file or {REBUILD_HINT}")
        length_m, shape = lanes[r["lane_id"]]
        try:
            start = _position(r["start"], 0.0, length_m)
            end = _position(r["end"], length_m, length_m)
        except ValueError:
            raise ScenarioError(f"{r['file']}: busStop {r['bus_stop']!r}: startPos {r['start']!r} / endPos {r['end']!r} are not numbers "
                                "of metres along its lane; fix the additional file") from None
        out.append((r["bus_stop"], r["bus_stop"].rsplit("@", 1)[0], r["lane_id"], start, end, r["name"],
                    *_shape_xy(shape, 0.5 * (start + end))))
    df = pd.DataFrame(out, columns=["bus_stop", "stop_id", "lane_id", "start_pos_m", "end_pos_m", "name", "x", "y"])
    lon, lat = _to_lonlat(df["x"].to_numpy(float), df["y"].to_numpy(float), location)
    return df.drop(columns=["x", "y"]).assign(lon_deg=lon, lat_deg=lat)


def _position(text, default: float, length_m: float) -> float:
    """A busStop position: SUMO's default where absent, counted from the lane's end where negative."""
    if text is None:
        return float(default)
    v = float(text)
    return v + length_m if v < 0 else v


def _net_lanes(net_file: Path, wanted: set):
    """Lane id -> (length, shape as an (n, 2) array) for the wanted lanes, and the net's <location>."""
    lanes, location = {}, {}
    try:
        with _open_net(net_file) as f:
            for _, el in etree.iterparse(f, events=("end",), tag=("location", "lane"), huge_tree=True):
                if el.tag == "location":
                    location = dict(el.attrib)
                elif el.get("id") in wanted:
                    pts = np.array([[float(v) for v in p.split(",")[:2]] for p in el.get("shape", "").split()]).reshape(-1, 2)
                    lanes[el.get("id")] = (float(el.get("length", "nan")), pts)
                el.clear()
    except (etree.XMLSyntaxError, OSError, EOFError, ValueError) as e:  # gzip's errors are OSError / EOFError
        raise ScenarioError(f"{net_file}: not a readable SUMO network ({type(e).__name__}: {e}); {REBUILD_HINT}") from None
    return lanes, location


def _shape_xy(shape, offset_m: float):
    """The point ``offset_m`` along a polyline (sumolib's positionAtShapeOffset, clamped)."""
    if shape is None or len(shape) == 0 or not np.isfinite(offset_m):
        return np.nan, np.nan
    seg = np.hypot(*np.diff(shape, axis=0).T) if len(shape) > 1 else np.zeros(0)
    cum = np.concatenate([[0.0], np.cumsum(seg)])
    x = np.interp(offset_m, cum, shape[:, 0]) if len(shape) > 1 else shape[0, 0]
    y = np.interp(offset_m, cum, shape[:, 1]) if len(shape) > 1 else shape[0, 1]
    return float(x), float(y)


def _to_lonlat(x, y, location: dict):
    """Net x, y -> lon, lat through the net's projection (NaN when it has none)."""
    proj = location.get("projParameter", "!")
    nan = np.full(len(x), np.nan)
    if proj in ("", "!") or "netOffset" not in location:
        return nan, nan
    import pyproj

    ox, oy = (float(v) for v in location["netOffset"].split(","))
    try:
        tf = pyproj.Transformer.from_crs(pyproj.CRS(proj), "EPSG:4326", always_xy=True)
    except pyproj.exceptions.CRSError:
        return nan, nan
    lon, lat = tf.transform(x - ox, y - oy)
    return np.asarray(lon, dtype=float), np.asarray(lat, dtype=float)
