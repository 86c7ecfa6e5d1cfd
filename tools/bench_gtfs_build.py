"""Benchmark: a whole service day of a GTFS feed (default Cairns, all routes) from zip to runnable SUMO scenario.

Prints the wall time of the whole build (`ebussim gtfs build`'s work) next to a baseline measured
in the same run (reading the zip alone), the network build's share, and the peak resident
memory of the process.

Run: ``python tools/bench_gtfs_build.py [--feed ../shared/data/gtfs/cairns_gtfs.zip] [--date 2014-06-10]``
"""

from __future__ import annotations

import argparse
import resource
import sys
import tempfile
import time
import warnings
from pathlib import Path

from ebussim.gtfs import read_feed
from ebussim.schedule.build import build_gtfs_scenario

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--feed", default=str(ROOT.parent / "shared" / "data" / "gtfs" / "cairns_gtfs.zip"))
    ap.add_argument("--date", default="2014-06-10")
    ap.add_argument("--osm", default=None)
    args = ap.parse_args(argv)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        t0 = time.perf_counter()
        read_feed(args.feed)
        read_s = time.perf_counter() - t0
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            scen, nb = build_gtfs_scenario(args.feed, tmp, date=args.date, osm=args.osm)
            total_s = time.perf_counter() - t0
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"{args.feed} on {args.date}: {len(scen.trips)} trips, {scen.blocks['bus'].nunique()} buses "
          f"({len(scen.blocks)} SUMO vehicles), {len(scen.stops)} bus stops; network {nb.n_nodes} junctions, {nb.n_edges} edges")
    print(f"baseline, reading the zip:        {read_s:7.2f} s")
    print(f"network build (netconvert {nb.netconvert_s:.1f} s): {nb.build_time_s:7.2f} s")
    print(f"zip -> runnable scenario, total:  {total_s:7.2f} s  ({total_s / read_s:.0f}x the read)")
    print(f"peak resident memory:             {peak_mb:7.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
