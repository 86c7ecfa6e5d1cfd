"""Rebuild the example scenarios in ``sumo_networks/`` from the GTFS feeds in ``shared/data/gtfs``.

Each example is built with :func:`ebussim.schedule.build.build_gtfs_scenario` (what
``ebussim gtfs build`` runs), copied without the intermediate ``network/`` folder, large
networks and background-traffic route files gzipped (SUMO 1.28 reads ``.net.xml.gz`` and
``.rou.xml.gz`` named in the sumocfg), then run in ``sumo`` for the whole day to record the
stops reached and teleports (and, with background traffic, the cars and the peak number of
vehicles on the road) in the example's README.

Run: ``python tools/build_sumo_networks.py [--shared ../shared] [--only NAME ...]``
"""

from __future__ import annotations

import argparse
import gzip
import re
import shutil
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

import pandas as pd

from ebussim.schedule.build import build_gtfs_scenario
from ebussim.schedule.scenario import stops_reached
from ebussim.schedule.traffic import teleports_from_log
from ebussim.sumo import sumo_binary

ROOT = Path(__file__).resolve().parents[1]
#: Files above this size are stored gzipped (networks, background traffic).
GZIP_ABOVE_BYTES = 2_000_000

EXAMPLES = {
    "israel_2126_shapes": dict(
        feed="gtfs/israel_route_2126", date="2018-03-04", source="Israel route 2126 (remix/partridge test fixture, MIT)",
        how="network from the feed's GTFS shape (no map data)", kwargs={},
    ),
    "terre_haute_shapes": dict(
        feed="gtfs/terre_haute/terre-haute-gtfs.zip", date="2017-06-07",
        source="Terre Haute Transit, Indiana (Trillium feed via conveyal/r5, MIT)",
        how="network from the feed's 12 GTFS shapes (no map data); depot at 39.4667 N, 87.4139 W",
        kwargs=dict(depot_lonlat=(-87.4139, 39.4667)),
    ),
    # All routes of the day on the OSM roads buses and cars use (edges open to buses or cars, the
    # crop is all routes' bounding box + 500 m). No traffic file is shipped: `--traffic light`
    # sizes it at simulate time (41,938 cars over the day, 4 min 19 s of routing, measured), and
    # its routes would add 3.3 MB gzipped to the 4.6 MB network.
    "terre_haute_osm": dict(
        feed="gtfs/terre_haute/terre-haute-gtfs.zip", date="2017-06-07",
        source="Terre Haute Transit GTFS + the OpenStreetMap extract terre-haute.osm.xml.gz (data (c) OpenStreetMap contributors, ODbL)",
        how="network from OpenStreetMap (the roads open to buses or cars) cropped around all routes of the day, GTFS "
            "map-matched onto the bus roads; depot at 39.4667 N, 87.4139 W",
        kwargs=dict(osm="gtfs/terre_haute/terre-haute.osm.xml.gz", depot_lonlat=(-87.4139, 39.4667)),
    ),
    # The benchmark network of the coupled run: >= 50 buses and >= 500 cars. Depot on the two-way
    # road past The Pier, ~150 m from the city terminus (The Pier Cairns - Terminus, stops A-E,
    # where most trips start); the terminus's own edges are the shapes' dead ends. Traffic: a
    # fixed 200 cars/h, not "light" (the benchmark's load). Light is sized to v/c 0.3 on the most
    # loaded edge, capped at the old 2 cars/h per lane-km (732 cars/h on these 366 lane-km). On
    # main's network before the junction joining (network/shapes.py, join_close_junctions) light
    # jammed it at junctions a few metres apart (roads of 0.1-4.9 m between them, a 13.4 m road
    # between two signals in counter-phase; sumo_networks/README.md, "Junctions closer than a
    # car"): `ebussim simulate sumo_networks/cairns_shapes --traffic light` stopped at 08:11 (bus
    # C020 61 min behind). On this network it runs the day: 622 of 622 trips complete, 0 teleports,
    # no jam warning, 1.044 kWh/km on revenue trips (seed 42, 178 s of simulation).
    "cairns_shapes": dict(
        feed="gtfs/cairns_gtfs.zip", date="2014-06-10",
        source="Sunbus Cairns (TransLink Queensland feed via mrcagney/gtfs_kit, MIT)",
        how="network from the feed's GTFS shapes (no map data); depot at 16.9215 S, 145.7801 E (by The Pier city terminus)",
        kwargs=dict(depot_lonlat=(145.7801, -16.9215), traffic=200.0, seed=0),
        traffic_how="200 cars/h, seed 0; `--traffic light` sizes 732 cars/h on this network, and runs the day without a jam",
    ),
}


def build_one(name, spec, shared: Path):
    dest = ROOT / "sumo_networks" / name
    kw = dict(spec["kwargs"])
    if "osm" in kw:
        kw["osm"] = shared / "data" / kw["osm"]
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp, warnings.catch_warnings():
        warnings.simplefilter("ignore")
        scen, nb = build_gtfs_scenario(shared / "data" / spec["feed"], tmp, date=spec["date"], **kw)
        build_s = time.perf_counter() - t0
        if dest.exists():
            shutil.rmtree(dest)
        dest.mkdir(parents=True)
        for f in Path(tmp).iterdir():
            if f.is_file():
                shutil.copy2(f, dest / f.name)
    # The scenario reads its tables on first use: read them from the copy (the build's temp folder is gone).
    from ebussim.schedule.folder import read_scenario

    notes = scen.notes
    cfg = dest / "scenario.sumocfg"
    net = dest / "scenario.net.xml"
    if net.stat().st_size > GZIP_ABOVE_BYTES:
        _gzip(net)
        cfg.write_text(cfg.read_text().replace("scenario.net.xml", "scenario.net.xml.gz"))
    traffic = dest / "traffic.rou.xml"
    cars = None
    if traffic.is_file():
        # randomTrips/duarouter name the temporary build folder in their header comments.
        text = traffic.read_text()
        traffic.write_text(text.replace(str(Path(tmp).resolve()) + "/", "").replace(str(Path(tmp)) + "/", ""))
        cars = len(re.findall(r"<vehicle ", text))
        if traffic.stat().st_size > GZIP_ABOVE_BYTES:
            _gzip(traffic)
            cfg.write_text(re.sub(r"\btraffic\.rou\.xml\b(?!\.gz)", "traffic.rou.xml.gz", cfg.read_text()))
    # Paths in the sumocfg relative to its folder, so the example opens wherever it is.
    text = cfg.read_text()
    cfg.write_text(text.replace(str(Path(tmp).resolve()) + "/", "").replace(str(Path(tmp)) + "/", ""))
    cmd = [str(sumo_binary("sumo")), "-c", cfg.name]
    if cars is not None:
        cmd += ["--summary-output", "summary.out.xml"]  # vehicles on the road, step by step
    t1 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=dest)
    run_s = time.perf_counter() - t1
    if p.returncode != 0:
        raise SystemExit(f"{name}: sumo failed:\n{p.stderr[-2000:]}")
    r = stops_reached(dest)
    scen = read_scenario(dest, notes=notes)
    peak = _peak_running(dest / "summary.out.xml") if cars is not None else None
    for out in ("stops.out.xml", "tripinfo.out.xml", "summary.out.xml"):
        (dest / out).unlink(missing_ok=True)
    teleports = teleports_from_log(p.stdout + p.stderr)
    unfinished = _still_running(p.stdout + p.stderr)
    ok = nb.trips[nb.trips["status"] == "ok"]
    fleet = pd.read_csv(dest / "fleet.csv")
    files = sorted(f.name for f in dest.iterdir())
    buses = scen.blocks["bus"].nunique()
    vehicles = (f", driven as {len(scen.blocks)} SUMO vehicles (a bus continues as a new vehicle where the network has no road "
                "for its deadhead)" if len(scen.blocks) != buses else "")
    rows = [
        f"| network | {nb.n_nodes} junctions, {nb.n_edges} edges, {nb.length_stats['total_m'] / 1000:.1f} km; elevation: {nb.elevation} |",
        f"| trips mapped | {len(ok)} of {len(nb.trips)} patterns, route / shape length {ok['length_ratio'].min():.3f} .. {ok['length_ratio'].max():.3f} |",
        f"| day | {len(scen.trips)} trips in {buses} buses (peak {int(fleet.iloc[-1]['peak_simultaneous_trips'])} "
        f"simultaneous trips){vehicles}; {len(scen.stops)} bus stops |",
    ]
    no_out = sum("no path from the depot" in n for n in scen.notes)
    no_in = sum("no path back to the depot" in n for n in scen.notes)
    if "depot_lonlat" in kw and (no_out or no_in):
        rows.append(f"| depot | pull-out from the depot for {buses - no_out} of {buses} buses, pull-in for {buses - no_in} of {buses}; "
                    "the others start or end at their terminus (a dead end of the network from shapes, no road to or from the depot) |")
    if cars is not None:
        rows.append(f"| background traffic | {cars} cars over the day ({spec.get('traffic_how', kw.get('traffic'))}), in "
                    f"`{'traffic.rou.xml.gz' if (dest / 'traffic.rou.xml.gz').is_file() else 'traffic.rou.xml'}`; peak "
                    f"{peak[0]} vehicles on the road at once (buses and cars) at {_hhmm(peak[1])} |")
    end_note = (f"; {unfinished} vehicle{'s' if unfinished != 1 else ''} still on the road at the end"
                if cars is not None and unfinished else "")
    rows.append(f"| whole day in sumo | {int(r['stops_reached'].sum())} of {int(r['stops'].sum())} stops reached; {teleports} teleports"
                f"{end_note}; {run_s:.1f} s wall |")
    rows.append(f"| build | {build_s:.1f} s |")
    if cars is None:
        traffic_text = "No background\ntraffic is included (add it with `ebussim gtfs build ... --traffic light`)."
    else:
        traffic_text = ("The background\ntraffic (cars from SUMO's `randomTrips.py`, routed by `duarouter`) is listed in the "
                        "sumocfg's route-files next to the buses.")
    table = "\n".join(rows)
    readme = f"""# {name}

{spec['source']}; service day {spec['date']}; {spec['how']}.

Built by `python tools/build_sumo_networks.py --only {name}` (that is `ebussim gtfs build`
with the options in `EXAMPLES` there) from `shared/data/{spec['feed']}`{' and the OSM extract' if 'osm' in kw else ''}.
Open with `sumo-gui -c scenario.sumocfg`, run with `sumo -c scenario.sumocfg`.

| | |
|---|---|
{table}

Files: {', '.join(f'`{f}`' for f in files)}. `trips.csv`, `blocks.csv`, `stops.csv` and `fleet.csv` are the tables of the
trips, the buses (blocks) with their pull-out and pull-in, the bus stops on lanes, and the fleet per route. {traffic_text}
"""
    (dest / "README.md").write_text(readme)
    extra = f", {cars} cars, peak {peak[0]} vehicles at {_hhmm(peak[1])}" if cars is not None else ""
    print(f"{name}: {len(scen.trips)} trips, {buses} buses ({len(scen.blocks)} SUMO vehicles){extra}, stops "
          f"{int(r['stops_reached'].sum())}/{int(r['stops'].sum())}, {teleports} teleports; build {build_s:.1f} s, "
          f"sumo {run_s:.1f} s -> {dest}")


def _gzip(path: Path):
    """Replace ``path`` by ``path.gz`` (no timestamp in the header, so a rebuild gives the same bytes)."""
    with open(path, "rb") as a, open(str(path) + ".gz", "wb") as raw, \
            gzip.GzipFile(filename="", fileobj=raw, mode="wb", compresslevel=9, mtime=0) as b:
        shutil.copyfileobj(a, b)
    path.unlink()


def _peak_running(summary: Path) -> tuple[int, float]:
    """Most vehicles on the road at once in a run's ``--summary-output``, and when."""
    from lxml import etree

    best = (0, 0.0)
    for _, el in etree.iterparse(str(summary), tag="step"):
        n = int(el.get("running"))
        if n > best[0]:
            best = (n, float(el.get("time")))
        el.clear()
    return best


def _still_running(log: str) -> int:
    """Vehicles on the road when the run ended (SUMO's 'Running: N' statistic)."""
    m = re.search(r"Running:\s*(\d+)", log)
    return int(m.group(1)) if m else 0


def _hhmm(t_s: float) -> str:
    return f"{int(t_s // 3600):02d}:{int(t_s % 3600 // 60):02d}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--shared", default=str(ROOT.parent / "shared"), help="the shared/ folder with data/gtfs")
    ap.add_argument("--only", nargs="+", choices=sorted(EXAMPLES), help="build only these")
    args = ap.parse_args(argv)
    shared = Path(args.shared)
    if not (shared / "data" / "gtfs").is_dir():
        raise SystemExit(f"{shared}/data/gtfs not found; give --shared")
    for name in args.only or EXAMPLES:
        build_one(name, EXAMPLES[name], shared)
    return 0


if __name__ == "__main__":
    sys.exit(main())
