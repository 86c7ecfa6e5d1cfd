"""Build ``sumo_networks/most_monaco/``: MoST (Monaco) with its network rebuilt and its routes repaired.

MoST publishes its OSM extract, netconvert options, demand, stops and vTypes, but the stored copy
lacks the built ``most.net.xml``. This tool rebuilds it so that the published routes and stops fit:

1. the extract's ways renumbered as MoST's merge tool numbered them (way k of the file, from 0,
   gets 152132 + k; nodes with equal latitude, longitude and elevation merged), see
   ``shared/data/sumo_scenarios/README.md``;
2. netconvert (SUMO 1.28) on MoST's own ``tools/most.netcfg`` and type maps, unchanged;
3. every route checked on the new net for the classes of the vehicles that drive it (unknown
   edges, edges closed to the class, edges without a connection); broken ones reconnected by
   duarouter through all their known edges (``ebussim.network.rebuild``), checked again, and the
   ones still broken dropped; every repair and drop listed in ``repairs.csv``;
4. every busStop, train stop and parkingArea checked on the lanes of the new net;
5. the net gzipped, written with the vTypes, stops, parking areas,
   licence, citation and ``most.sumocfg`` (MoST's own name for it; 0.5 s steps, 04:00-15:00); MoST's trains are left out
   (see ``ROUTES``);
6. with ``--run``: the sumocfg run in ``sumo`` on a scratch copy (tripinfo, summary, statistics)
   and the numbers put in the README.

The README is written from the build's numbers; a section that starts with the line
``## Measured with ebussim`` is kept from the README already there (it is measured by hand with
the ebussim commands it names).

Run: ``python tools/build_most.py [--shared ../shared] [--out sumo_networks/most_monaco] [--run]``
"""

from __future__ import annotations

import argparse
import csv
import gzip
import math
import shutil
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

from lxml import etree

from ebussim.network.rebuild import RouteCheck, RouteToRepair, netconvert_config, renumber_osm_ways, repair_routes
from ebussim.sumo import run_tool

ROOT = Path(__file__).resolve().parents[1]
SOURCE = Path("data/sumo_scenarios/most_monaco")
#: MoST's merge tool numbered every way with one counter starting here (found from the route files:
#: their 839 distinct way ids are exactly 152132..153656, the 1,525 ways of network.osm in file order).
FIRST_WAY_ID = 152132
#: The net is stored gzipped (SUMO 1.28 reads .net.xml.gz; 14.4 MB -> 2.6 MB). Route files are not:
#: ebussim's importer (schedule/foreign.py) reads them as plain XML (a .rou.xml.gz failed: "Start tag
#: expected"), and the largest, most.commercial.rou.xml, is 2.0 MB.
GZIP_ROUTES = False
#: The scenario's period: 04:00 is MoST's begin (its bus flows start at 14,405 s); 15:00 is chosen so
#: that the last buses of the flows (depart up to 50,600 s) finish their lines.
BEGIN_S, END_S = 14400, 54000
#: MoST's vTypes drive with tau = 0.5 s, which SUMO needs at least one step long: with 1 s steps the hour
#: 18000-21600 s had 109 collisions (each a teleport), with 0.5 s none (measured, sumo 1.28, same files;
#: 55 vs 67 s wall). MoST itself runs 0.25 s.
STEP_LENGTH_S = 0.5
#: The configuration keeps MoST's own name (scenario/most.sumocfg there); ``scenario.sumocfg`` is the name
#: of the scenarios ebussim builds, with their tables (tests/test_scenario_folder.py reads those).
SUMOCFG = "most.sumocfg"
#: Not taken: MoST's trains (most.trains.flows.xml, most.trainstops.add.xml). They share no road with the
#: buses, and on the one rail edge of the rebuilt net 14 of their 60 vehicles got in over the day, 45
#: still waiting at 15:00 (measured on the build with them).
ADDITIONALS = ("basic.vType.xml", "most.busstops.add.xml", "most.parking.allvisible.add.xml")
ROUTES = ("most.buses.flows.xml", "most.commercial.rou.xml", "most.special.rou.xml", "most.highway.flows.xml")
STOP_TAGS = ("busStop", "trainStop", "parkingArea", "containerStop", "chargingStation")
KEEP_MARK = "## Measured with ebussim"


def vclasses_of_types(*roots) -> dict:
    """vType or vTypeDistribution id -> the set of vClasses a vehicle of it can have."""
    out = {}
    for root in roots:
        for dist in root.iter("vTypeDistribution"):
            out[dist.get("id")] = {vt.get("vClass", "passenger") for vt in dist.iter("vType")}
        for vt in root.iter("vType"):
            out.setdefault(vt.get("id"), {vt.get("vClass", "passenger")})
    return out


def stop_edges(additional_roots) -> dict:
    """(tag, id) -> edge id of every stopping place."""
    out = {}
    for root in additional_roots:
        for el in root.iter(*STOP_TAGS):
            out[(el.tag, el.get("id"))] = el.get("lane").rsplit("_", 1)[0]
    return out


def stops_in_order(edges, stops, where) -> bool:
    i = 0
    for s in stops:
        try:
            i = list(edges).index(where[s], i)
        except (ValueError, KeyError):
            return False
    return True


def stops_of(*elements):
    out = []
    for el in elements:
        for s in el.findall("stop"):
            for kind in STOP_TAGS:
                if s.get(kind):
                    out.append((kind, s.get(kind)))
    return tuple(out)


def repair_file(path: Path, check: RouteCheck, types: dict, where: dict, additionals, workdir: Path, log: list):
    """Check and repair the routes of one route file in place (an lxml tree); returns the tree."""
    tree = etree.parse(str(path))
    root = tree.getroot()
    types = {**types, **vclasses_of_types(root)}
    users: dict[str, list] = {}
    for el in root:
        if isinstance(el.tag, str) and el.get("route"):
            users.setdefault(el.get("route"), []).append(el)
    todo = {}  # key -> (route element, owners to drop with it, classes, stops)
    for route in root.iter("route"):
        parent = route.getparent()
        if parent is root:
            owners = users.get(route.get("id"), [])
            key, stops = route.get("id"), stops_of(route)
        else:
            owners = [parent]
            key, stops = parent.get("id"), stops_of(route, parent)
        vtype = owners[0].get("type", "DEFAULT_VEHTYPE") if owners else "DEFAULT_VEHTYPE"
        classes = set().union(*(types.get(o.get("type", "DEFAULT_VEHTYPE"), {"passenger"}) for o in owners))
        classes = classes or {"passenger"}
        edges = route.get("edges").split()
        problems = check.problems(edges, classes)
        if problems:
            todo[key] = (route, owners, classes, stops, vtype, edges, problems)
    # flows and trips between two edges: SUMO routes them itself; their edges must exist
    for el in root:
        if isinstance(el.tag, str) and (el.get("from") or el.get("to")):
            missing = [e for e in (el.get("from"), el.get("to")) if e and not check.net.hasEdge(e)]
            if missing:
                log.append(dict(file=path.name, route=el.get("id"), vehicles=1, status="dropped",
                                problems=f"edge {missing[0]} is not in the net", n_problems=len(missing),
                                length_before_m="", length_after_m=""))
                root.remove(el)
    if not todo:
        return tree
    repaired = repair_routes(check, [RouteToRepair(k, v[4], tuple(v[5]), v[3]) for k, v in todo.items()],
                             additional_files=additionals, workdir=workdir / path.stem)
    for key, (route, owners, classes, stops, vtype, edges, problems) in todo.items():
        new = repaired.get(key)
        ok = new is not None and not check.problems(new, classes) and stops_in_order(new, stops, where)
        log.append(dict(file=path.name, route=key, vehicles=len(owners), status="repaired" if ok else "dropped",
                        problems=problems[0], n_problems=len(problems), length_before_m=round(check.length_m(edges), 1),
                        length_after_m=round(check.length_m(new), 1) if ok else ""))
        if ok:
            route.set("edges", " ".join(new))
        else:
            for o in owners:
                o.getparent().remove(o)
            if route.getparent() is root:
                root.remove(route)
    return tree


def check_stops(check: RouteCheck, additionals: dict) -> dict:
    """Per file and stopping-place tag: how many, how many on a lane of the net, how many within the
    lane's length (the others SUMO moves onto the lane: MoST's stops say ``friendlyPos``), and the
    ids of those."""
    lanes = check.lane_ids()
    out = {}
    for name, root in additionals.items():
        for el in root.iter(*STOP_TAGS):
            row = out.setdefault((name, el.tag), Counter())
            row["total"] += 1
            lane = el.get("lane")
            if lane not in lanes:
                continue
            row["on_lane"] += 1
            length = check.lane_length_m(lane)
            start = float(el.get("startPos", 0))
            end = float(el.get("endPos", length))
            start, end = (start + length if start < 0 else start), (end + length if end < 0 else end)
            if 0 <= start < end <= length + 1e-6:
                row["within_lane"] += 1
            else:
                row[f"beyond: {el.get('id')} ({start:.1f}-{end:.1f} m on {length:.1f} m)"] += 1
    return out


def write_xml(tree, path: Path, note: str) -> Path:
    tree.getroot().insert(0, etree.Comment(f" {note} "))
    data = etree.tostring(tree, xml_declaration=True, encoding="UTF-8")
    if GZIP_ROUTES:
        path = path.with_name(path.name + ".gz")
        with gzip.GzipFile(path, "wb", compresslevel=9, mtime=0) as fh:
            fh.write(data)
    else:
        path.write_bytes(data)
    return path


def write_sumocfg(path: Path, net: str, routes, additionals):
    cfg = etree.Element("configuration")
    inp = etree.SubElement(cfg, "input")
    etree.SubElement(inp, "net-file", value=net)
    etree.SubElement(inp, "route-files", value=",".join(routes))
    etree.SubElement(inp, "additional-files", value=",".join(additionals))
    t = etree.SubElement(cfg, "time")
    etree.SubElement(t, "begin", value=str(BEGIN_S))
    etree.SubElement(t, "end", value=str(END_S))
    etree.SubElement(t, "step-length", value=str(STEP_LENGTH_S))
    proc = etree.SubElement(cfg, "processing")
    etree.SubElement(proc, "time-to-teleport", value="300")
    etree.SubElement(proc, "ignore-route-errors", value="true")
    out = etree.SubElement(cfg, "output")
    etree.SubElement(out, "tripinfo-output", value="tripinfo.out.xml")
    rep = etree.SubElement(cfg, "report")
    etree.SubElement(rep, "no-step-log", value="true")
    etree.ElementTree(cfg).write(str(path), xml_declaration=True, encoding="UTF-8", pretty_print=True)


def net_facts(net_file: Path) -> dict:
    edges = lanes = 0
    three_d = False
    for _, el in etree.iterparse(str(net_file), tag="edge"):
        if el.get("function") is None:
            edges += 1
            for lane in el.iter("lane"):
                lanes += 1
                if not three_d and len(lane.get("shape", "").split()[0].split(",")) == 3:
                    three_d = True
        el.clear()
    return dict(edges=edges, lanes=lanes, three_d=three_d)


def max_overlap(intervals) -> int:
    """Most intervals ``(start, end)`` open at one time."""
    events = sorted([(a, 1) for a, _ in intervals] + [(b, -1) for _, b in intervals], key=lambda e: (e[0], e[1]))
    most = now = 0
    for _, d in events:
        now += d
        most = max(most, now)
    return most


def run_day(folder: Path, scratch: Path) -> dict:
    """Run the scenario's sumocfg in ``sumo`` on a copy; bus trips, vehicles and teleports from its outputs."""
    copy = Path(shutil.copytree(folder, scratch / "run"))
    t0 = time.perf_counter()
    run_tool("sumo", ["-c", SUMOCFG, "--summary-output", "summary.out.xml",
                      "--statistic-output", "statistics.out.xml", "--stop-output", "stops.out.xml",
                      "--duration-log.statistics", "true"], cwd=copy, timeout_s=3600, what="MoST day")
    wall_s = time.perf_counter() - t0
    bus_times = []
    flows = etree.parse(str(copy / "most.buses.flows.xml")).getroot()
    bus_flows = {f.get("id") for f in flows.iter("flow") if f.get("type") == "bus"}
    arrived = Counter()
    for _, el in etree.iterparse(str(copy / "tripinfo.out.xml"), tag="tripinfo"):
        flow = el.get("id").rsplit(".", 1)[0]
        if flow in bus_flows:
            arrived["bus"] += 1
            bus_times.append((float(el.get("depart")), float(el.get("arrival"))))
        arrived["all"] += 1
        el.clear()
    stops = Counter()
    for _, el in etree.iterparse(str(copy / "stops.out.xml"), tag="stopinfo"):
        if el.get("id").rsplit(".", 1)[0] in bus_flows:
            stops["bus"] += 1
        el.clear()
    running = [int(s.get("running")) for s in etree.parse(str(copy / "summary.out.xml")).getroot().iter("step")]
    stats = etree.parse(str(copy / "statistics.out.xml")).getroot()
    veh = stats.find("vehicles")
    tele = stats.find("teleports")
    safety = stats.find("safety")
    # bus vehicles due (a flow's vehicles at begin + k period, before its end: exclusive) and their stops
    route_stops = {r.get("id"): len(r.findall("stop")) for r in flows.iter("route")}
    inserted_bus = planned = 0
    for f in flows.iter("flow"):
        if f.get("id") in bus_flows:
            b, e, p = float(f.get("begin")), min(float(f.get("end")), END_S), float(f.get("period"))
            n = max(0, math.ceil((e - b) / p))
            inserted_bus += n
            planned += route_stops[f.get("route")] * n
    return dict(wall_s=wall_s, loaded=int(veh.get("loaded")), inserted=int(veh.get("inserted")),
                running_max=max(running), bus_running_max=max_overlap(bus_times), bus_planned=inserted_bus,
                bus_arrived=arrived["bus"],
                arrived=arrived["all"], bus_stops_reached=stops["bus"], bus_stops_planned=planned,
                teleports=int(tele.get("total")), jam=int(tele.get("jam")), collisions=int(safety.get("collisions")),
                waiting=int(veh.get("waiting")))


README = """# MoST, Monaco: the Monaco SUMO Traffic scenario with its network rebuilt (SUMO 1.28)

MoST's 24 bus lines as flows (one vehicle every 900 s on each line, 04:00-14:00), its commercial,
special (emergency, authority) and highway demand, bus stops, parking areas and vTypes, on its road
network rebuilt by netconvert from MoST's OSM extract and options. Not included: MoST's persons'
demand (most of its cars), which the stored copy of the repository lacks, and its two train lines
(no shared road with the buses; on the rebuilt net's one rail edge 14 of their 60 trains got in).

- Source: repository lcodeca/MoSTScenario, commit b29b2f65f1096a9c69a601ec62a724815cb4a43f
  (2022-09-24), via `shared/data/sumo_scenarios/most_monaco/`. Licence: GPL-3.0 (`LICENSE.md`); cite as in
  `cite.bib` (L. Codecá, J. Härri, "Monaco SUMO Traffic (MoST) Scenario: A 3D Mobility Scenario for
  Cooperative ITS", SUMO 2018). OSM data © OpenStreetMap contributors, ODbL.
- Built by `python tools/build_most.py --run` (ebussim {version}, SUMO {sumo}).

## The build
- Ways renumbered: {osm.ways} ways of `tools/data/network.osm` in file order got ids {osm.first_way_id}..{osm.last_way_id};
  {osm.nodes_merged} nodes merged (equal latitude, longitude and elevation), {osm.nodes} nodes, {osm.relations} relations.
- netconvert on MoST's `most.netcfg` and type maps, unchanged: {net_s:.1f} s, {net[edges]:,} edges, {net[lanes]:,} lanes,
  {three_d} network. `most.net.xml.gz`: {net_gz_mb:.2f} MB ({net_mb:.1f} MB unpacked).
- Routes checked for every vClass of the vehicles that drive them (unknown edges, edges closed to the
  class, missing connections) and broken ones reconnected by duarouter through all their known edges
  (`ebussim.network.rebuild`), then checked again; every one is listed in `repairs.csv`:

| file | routes | broken | repaired | dropped | vehicles dropped | length change of the repaired (median / max) |
|---|---|---|---|---|---|---|
{route_rows}

- Stopping places on lanes of the rebuilt net (lane exists / whole stop within the lane's length):

| file, element | total | on an existing lane | within the lane |
|---|---|---|---|
{stop_rows}

  The 24 bus lines stop at {bus_stops_used} distinct bus stops, all of them among these.
  (`shared/data/sumo_scenarios/README.md` and issue 16 say "127 bus stops and 181 parking areas": the
  files hold it the other way round, 181 busStops and 127 parkingAreas, and all of both lie on lanes.)

## The files
{files}

`{sumocfg}`: 04:00-15:00 ({begin}-{end} s), {step} s steps (MoST's vTypes drive with tau = 0.5 s,
which SUMO needs at least a step long: 1 s steps gave 109 collisions in the hour 18000-21600 s, 0.5 s none;
MoST runs 0.25 s), `time-to-teleport` 300 s, route errors ignored.

## A run in `sumo`
{run}
"""


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shared", type=Path, default=ROOT.parent / "shared", help="the shared data checkout")
    ap.add_argument("--out", type=Path, default=ROOT / "sumo_networks" / "most_monaco")
    ap.add_argument("--run", action="store_true", help="also run the day in sumo and record it in the README")
    a = ap.parse_args(argv)
    src = a.shared / SOURCE
    if not (src / "tools" / "most.netcfg").is_file():
        print(f"{src}: MoST's files are not there; give --shared (the folder holding data/sumo_scenarios)", file=sys.stderr)
        return 2
    from importlib.metadata import version

    import ebussim

    kept = ""
    if (a.out / "README.md").is_file():
        text = (a.out / "README.md").read_text(encoding="utf-8")
        if KEEP_MARK in text:
            kept = text[text.index(KEEP_MARK):]
    with tempfile.TemporaryDirectory(prefix="build_most_") as tmp:
        tmp = Path(tmp)
        build = tmp / "build"
        build.mkdir()
        shutil.copy(src / "tools" / "most.netcfg", build / "most.netcfg")
        shutil.copytree(src / "tools" / "typemap", build / "typemap")
        osm = renumber_osm_ways(src / "tools" / "data" / "network.osm.gz", build / "most.raw.osm",
                                first_way_id=FIRST_WAY_ID)
        net_s = netconvert_config(build / "most.netcfg", what="MoST from most.netcfg")
        net_file = build / "most.net.xml"
        net = net_facts(net_file)
        net_mb = net_file.stat().st_size / 1e6
        check = RouteCheck(net_file)
        inp = src / "scenario" / "in"
        add_paths = [inp / "add" / n for n in ADDITIONALS]
        add_roots = [etree.parse(str(p)).getroot() for p in add_paths]
        types = vclasses_of_types(*add_roots)
        where = stop_edges(add_roots)
        log: list = []
        counts = {}
        trees = {}
        for name in ROUTES:
            path = inp / "route" / name
            before = len(log)
            tree = repair_file(path, check, types, where, add_paths, tmp / "repair", log)
            trees[name] = tree
            n_routes = sum(1 for _ in etree.parse(str(path)).getroot().iter("route"))
            counts[name] = (n_routes, log[before:])
        stops = check_stops(check, {p.name: r for p, r in zip(add_paths, add_roots)})

        a.out.mkdir(parents=True, exist_ok=True)
        for old in a.out.iterdir():
            if old.is_file() and old.name != "README.md" and not old.name.endswith(".toml"):
                old.unlink()
        with gzip.GzipFile(a.out / "most.net.xml.gz", "wb", compresslevel=9, mtime=0) as fh:
            fh.write(net_file.read_bytes())
        route_names = []
        for name in ROUTES:
            note = (f"MoST's {name}, routes checked on the rebuilt net by tools/build_most.py: "
                    f"{sum(r['status'] == 'repaired' for r in counts[name][1])} repaired, "
                    f"{sum(r['status'] == 'dropped' for r in counts[name][1])} dropped (repairs.csv)")
            route_names.append(write_xml(trees[name], a.out / name, note).name)
        for p in add_paths:
            shutil.copy(p, a.out / p.name)
        shutil.copy(src / "LICENSE.md", a.out / "LICENSE.md")
        shutil.copy(src / "cite.bib", a.out / "cite.bib")
        with open(a.out / "repairs.csv", "w", newline="", encoding="utf-8") as fh:
            w = csv.DictWriter(fh, ["file", "route", "vehicles", "status", "n_problems", "problems", "length_before_m",
                                    "length_after_m"])
            w.writeheader()
            w.writerows(log)
        write_sumocfg(a.out / SUMOCFG, "most.net.xml.gz", route_names, ADDITIONALS)
        run = None
        if a.run:
            run = run_day(a.out, tmp)

    route_rows = []
    for name in ROUTES:
        n_routes, rows = counts[name]
        rep = [r for r in rows if r["status"] == "repaired"]
        drop = [r for r in rows if r["status"] == "dropped"]
        ratios = sorted(r["length_after_m"] / r["length_before_m"] for r in rep if r["length_before_m"])
        change = (f"{ratios[len(ratios) // 2]:.3f} / {ratios[-1]:.3f}" if ratios else "-")
        route_rows.append(f"| `{name}` | {n_routes:,} | {len(rows)} | {len(rep)} | {len(drop)} | "
                          f"{sum(r['vehicles'] for r in drop)} | {change} |")
    stop_rows = [f"| `{name}` {tag} | {c['total']} | {c['on_lane']} | {c['within_lane']}"
                 + "".join(f"; {k[len('beyond: '):]}" for k in c if k.startswith("beyond: ")) + " |"
                 for (name, tag), c in stops.items()]
    bus_flows = trees["most.buses.flows.xml"].getroot()
    bus_stops_used = len({s.get("busStop") for s in bus_flows.iter("stop")})
    files = "\n".join(f"- `{p.name}`: {p.stat().st_size / 1e6:.2f} MB" for p in sorted(a.out.iterdir())
                      if p.is_file() and p.name != "README.md")
    if run:
        run_text = (f"`python tools/build_most.py --run` ran `sumo -c {SUMOCFG}` on a scratch copy: "
                    f"{run['wall_s']:.0f} s wall, {run['loaded']:,} vehicles loaded, {run['inserted']:,} inserted, "
                    f"{run['arrived']:,} arrived, at most {run['running_max']:,} vehicles and {run['bus_running_max']} buses "
                    f"on the road at once; "
                    f"{run['teleports']} teleports ({run['jam']} jams), {run['collisions']} collisions, {run['waiting']} vehicles "
                    f"still waiting to get in at the end.\n"
                    f"Bus trips (one flow vehicle = one trip of its line): {run['bus_arrived']} of {run['bus_planned']} "
                    f"completed; bus stops reached {run['bus_stops_reached']:,} of {run['bus_stops_planned']:,} planned.")
    else:
        run_text = "Not run in this build (`--run` runs it)."
    text = README.format(
        version=ebussim.__version__, sumo=version("eclipse-sumo"), osm=osm, net_s=net_s, net=net,
        three_d="3-D" if net["three_d"] else "flat", net_gz_mb=(a.out / "most.net.xml.gz").stat().st_size / 1e6,
        net_mb=net_mb, route_rows="\n".join(route_rows),
        stop_rows="\n".join(stop_rows), bus_stops_used=bus_stops_used, files=files, begin=BEGIN_S, end=END_S,
        step=STEP_LENGTH_S, sumocfg=SUMOCFG, run=run_text,
    )
    (a.out / "README.md").write_text(text + ("\n" + kept if kept else ""), encoding="utf-8")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
