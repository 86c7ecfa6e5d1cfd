"""A SUMO scenario of Terre Haute as a SUMO user makes one: SUMO's own ``gtfs2pt.py`` on the feed
and a full OSM road network, then a whole day in ``sumo``.

This is the third convention of foreign scenarios (issue 16): public-transport vehicles with a
``line`` attribute and stops with ``until`` (timetabled departures), routes and busStops mapped
by SUMO's tool, not by ebussim. It is the input to test ``ebussim simulate SUMOCFG --buses ...``
on; nothing here uses ebussim's own GTFS import.

Steps: (1) the network: a given ``--net`` (a ``.net.xml[.gz]``), else the full OSM build of
``ebussim gtfs build --osm`` on all routes of the day (the network only, in ``OUT/network``);
(2) the feed's empty stop times filled (:func:`fill_stop_times`: gtfs2pt.py fails on them), then
``gtfs2pt.py --network NET --gtfs FEED --date YYYYMMDD --modes bus`` in ``OUT`` (SUMO's
minimal call, tools/import/gtfs; it needs ``rtree`` and ``pyproj``: ``pip install rtree``);
(3) ``OUT/gtfs2pt.sumocfg`` with the net, vTypes, routes and stops; (4) the day in ``sumo``
with ``--stop-output``, counting the pt vehicles, their stops reached and the teleports.

Run: ``python tools/build_gtfs2pt_example.py [--shared ../shared] [--net NET] --out /tmp/th_gtfs2pt``
"""

from __future__ import annotations

import argparse
import re
import sys
import time
from pathlib import Path

from lxml import etree

from ebussim.schedule.traffic import teleports_from_log
from ebussim.sumo import run_tool

ROOT = Path(__file__).resolve().parents[1]
FEED = "data/gtfs/terre_haute/terre-haute-gtfs.zip"
OSM = "data/gtfs/terre_haute/terre-haute.osm.xml.gz"
#: The service day of the shipped Terre Haute examples (tools/build_sumo_networks.py).
DATE = "2017-06-07"


def build_net(shared: Path, out: Path) -> Path:
    """The full OSM network around all of the day's routes (ebussim's OSM import, network only)."""
    import warnings

    from ebussim.gtfs import read_feed
    from ebussim.network import network_from_osm

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        feed = read_feed(shared / FEED, date=DATE)
        nb = network_from_osm(shared / OSM, feed, out / "network", name="terre_haute")
    return nb.net_file


def fill_stop_times(feed: Path, out: Path) -> tuple[Path, int]:
    """A copy of the feed whose empty stop times are filled, as a SUMO user must do first.

    GTFS allows empty ``arrival_time``/``departure_time`` at stops that are no timepoint (Terre
    Haute leaves 942 of its rows empty); gtfs2pt.py 1.28 then fails (``time2sec``: 'float' object
    has no attribute 'split'). The empty times are interpolated linearly in ``shape_dist_traveled``
    between the trip's timed stops (by stop order where a distance is missing). An empty
    ``route_short_name`` (Terre Haute: all 12; GTFS asks for a short or a long name) fails too
    (``'float' object has no attribute 'replace'``): it becomes the route_id. Returns the copy
    (``out/gtfs_filled.zip``) and the number of values filled.
    """
    import zipfile

    import numpy as np
    import pandas as pd

    def secs(t):
        h, m, s_ = (int(x) for x in t.split(":"))
        return 3600 * h + 60 * m + s_

    def hms(x):
        x = int(round(x))
        return f"{x // 3600:02d}:{x % 3600 // 60:02d}:{x % 60:02d}"

    with zipfile.ZipFile(feed) as z:
        names = z.namelist()
        st = pd.read_csv(z.open("stop_times.txt"), dtype=str, keep_default_na=False)
        filled = 0
        parts = []
        st["_seq"] = st["stop_sequence"].astype(int)
        for _, g in st.sort_values(["trip_id", "_seq"]).groupby("trip_id", sort=False):
            g = g.copy()
            dist = pd.to_numeric(g["shape_dist_traveled"], errors="coerce").to_numpy(float)
            x = dist if np.isfinite(dist).all() else np.arange(len(g), dtype=float)
            for col in ("arrival_time", "departure_time"):
                other = "departure_time" if col == "arrival_time" else "arrival_time"
                v = g[col].where(g[col] != "", g[other])
                known = (v != "").to_numpy()
                if known.all():
                    g[col] = v
                    continue
                t = np.interp(x, x[known], [secs(a) for a in v[known]])
                filled += int((~known).sum())
                g[col] = [a if k else hms(b) for a, k, b in zip(v, known, t)]
            parts.append(g)
        st = pd.concat(parts).drop(columns="_seq")
        path = out / "gtfs_filled.zip"
        with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as w:
            for n in names:
                if n not in ("stop_times.txt", "routes.txt"):
                    w.writestr(n, z.read(n))
            w.writestr("stop_times.txt", st.to_csv(index=False))
            if "routes.txt" in names:  # gtfs2pt 1.28 needs route_short_name (GTFS: short or long name)
                r = pd.read_csv(z.open("routes.txt"), dtype=str, keep_default_na=False)
                empty = r["route_short_name"] == "" if "route_short_name" in r else pd.Series(True, index=r.index)
                r["route_short_name"] = r.get("route_short_name", "").where(~empty, r["route_id"])
                filled += int(empty.sum())
                w.writestr("routes.txt", r.to_csv(index=False))
    return path, filled


def run_gtfs2pt(net: Path, feed: Path, out: Path, date: str) -> dict:
    """SUMO's gtfs2pt.py in ``out``; returns its files and wall time."""
    t0 = time.perf_counter()
    args = ["--network", str(net.resolve()), "--gtfs", str(feed.resolve()), "--date", date.replace("-", ""),
            "--modes", "bus", "--route-output", "gtfs_pt.rou.xml", "--additional-output", "gtfs_pt.add.xml",
            "--vtype-output", "gtfs_vtypes.xml"]
    p = run_tool("import/gtfs/gtfs2pt.py", args, cwd=out, timeout_s=None, what=f"{feed.name} on {net.name}")
    (out / "gtfs2pt.log").write_text(p.stdout + "\n--- stderr ---\n" + p.stderr)
    return {"wall_s": time.perf_counter() - t0, "log": p.stdout + p.stderr}


def write_cfg(out: Path, net: Path) -> Path:
    """``gtfs2pt.sumocfg``: the net, the vTypes and pt routes, the stops; the day's span from the routes."""
    routes = etree.parse(str(out / "gtfs_pt.rou.xml")).getroot()
    departs = [float(v.get("depart")) for v in routes.iter("vehicle")]
    cfg = etree.Element("configuration")
    inp = etree.SubElement(cfg, "input")
    etree.SubElement(inp, "net-file", value=str(net.resolve()))
    etree.SubElement(inp, "route-files", value="gtfs_vtypes.xml,gtfs_pt.rou.xml")
    etree.SubElement(inp, "additional-files", value="gtfs_pt.add.xml")
    t = etree.SubElement(cfg, "time")
    etree.SubElement(t, "begin", value=f"{max(min(departs) - 600, 0):g}" if departs else "0")
    etree.SubElement(t, "end", value=f"{max(departs) + 4 * 3600:g}" if departs else "86400")  # chosen: a trip's length and more
    proc = etree.SubElement(cfg, "processing")
    etree.SubElement(proc, "time-to-teleport", value="300")
    etree.SubElement(proc, "ignore-route-errors", value="true")
    rep = etree.SubElement(cfg, "report")
    etree.SubElement(rep, "duration-log.statistics", value="true")
    etree.SubElement(rep, "no-step-log", value="true")
    path = out / "gtfs2pt.sumocfg"
    etree.ElementTree(cfg).write(str(path), pretty_print=True, xml_declaration=True, encoding="UTF-8")
    return path


def describe(out: Path) -> dict:
    """What gtfs2pt wrote: vehicles (with line), distinct lines, stops with until, busStops."""
    routes = etree.parse(str(out / "gtfs_pt.rou.xml")).getroot()
    veh = list(routes.iter("vehicle"))
    stops_until = sum(1 for s in routes.iter("stop") if s.get("until") is not None)
    bus_stops = sum(1 for _ in etree.parse(str(out / "gtfs_pt.add.xml")).getroot().iter("busStop"))
    return {"vehicles": len(veh), "with_line": sum(1 for v in veh if v.get("line")),
            "lines": len({v.get("line") for v in veh}), "stops_with_until": stops_until, "bus_stops": bus_stops,
            "routes": sum(1 for _ in routes.iter("route"))}


def run_day(cfg: Path) -> dict:
    """The day in sumo: stops reached (stop-output), teleports, vehicles still running at the end."""
    out = cfg.parent
    t0 = time.perf_counter()
    p = run_tool("sumo", ["-c", cfg.name, "--stop-output", "stops.out.xml", "--tripinfo-output", "tripinfo.out.xml"],
                 cwd=out, timeout_s=None, what=str(cfg))
    log = p.stdout + p.stderr
    (out / "sumo.log").write_text(log)
    reached = sum(1 for _ in etree.parse(str(out / "stops.out.xml")).getroot().iter("stopinfo"))
    arrived = sum(1 for _ in etree.parse(str(out / "tripinfo.out.xml")).getroot().iter("tripinfo"))
    m = re.search(r"Running:\s*(\d+)", log)
    return {"wall_s": time.perf_counter() - t0, "stops_reached": reached, "vehicles_arrived": arrived,
            "teleports": teleports_from_log(log), "running_at_end": int(m.group(1)) if m else 0}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--shared", default=str(ROOT.parent / "shared"), help="the shared/ folder with data/gtfs")
    ap.add_argument("--net", help="network to map onto (default: build the full OSM network of all routes)")
    ap.add_argument("--out", required=True, help="output folder (created)")
    ap.add_argument("--no-run", action="store_true", help="write the scenario, do not run the day")
    args = ap.parse_args(argv)
    shared, out = Path(args.shared), Path(args.out)
    if not (shared / FEED).is_file():
        raise SystemExit(f"{shared / FEED} not found; give --shared")
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    net = Path(args.net) if args.net else build_net(shared, out)
    print(f"network: {net} ({net.stat().st_size / 1e6:.1f} MB) in {time.perf_counter() - t0:.1f} s")
    feed, filled = fill_stop_times(shared / FEED, out)
    print(f"feed: {filled} empty stop times and route short names filled (gtfs2pt needs them) -> {feed}")
    g = run_gtfs2pt(net, feed, out, DATE)
    d = describe(out)
    print(f"gtfs2pt: {d['vehicles']} vehicles ({d['with_line']} with a line, {d['lines']} lines), {d['routes']} routes, "
          f"{d['stops_with_until']} stops with until, {d['bus_stops']} busStops; {g['wall_s']:.1f} s")
    cfg = write_cfg(out, net)
    print(f"scenario: {cfg}")
    if not args.no_run:
        r = run_day(cfg)
        print(f"sumo day: {r['vehicles_arrived']} of {d['vehicles']} vehicles arrived, {r['stops_reached']} of "
              f"{d['stops_with_until']} stops reached, {r['teleports']} teleports, {r['running_at_end']} still running; "
              f"{r['wall_s']:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
