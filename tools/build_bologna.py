"""Build ``sumo_networks/bologna/``: DLR's Bologna scenario (Andrea Costa + Pasubio joined) as published.

The files are copied unchanged from ``shared/data/sumo_scenarios/bologna_joined/`` after their
SHA-256 hashes are checked against the ones recorded here (the published commit's files), with the
EPL-2.0 licence and the scenario's own ``run.sumocfg`` (which ``ebussim`` finds as the folder's only
sumocfg). The README is written from what the files hold: vehicles, buses, lines, bus stops and
whether every bus stop lies on a lane of the net. With ``--run`` the scenario is run in ``sumo`` on a
scratch copy and the run's numbers (vehicles on the road, bus trips completed, teleports) go in the
README too. A section that starts with the line ``## Measured with ebussim`` is kept from the
README already there (it is measured by hand with the ebussim commands it names).

Run: ``python tools/build_bologna.py [--shared ../shared] [--out sumo_networks/bologna] [--run]``
"""

from __future__ import annotations

import argparse
import hashlib
import re
import shutil
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

from lxml import etree

from ebussim.sumo import run_tool

ROOT = Path(__file__).resolve().parents[1]
SOURCE = Path("data/sumo_scenarios/bologna_joined")
#: The published files (DLR-TS/sumo-scenarios, bologna/joined/, commit 629e34cb444db1c7c48c852760af7b4349248837;
#: LICENSE from the repository's root) and their SHA-256, taken from the shared copy on 2026-12-17.
FILES = {
    "LICENSE": "721c2da257578bace3332b14d8ea06643d7d26753e7ef25a837b4e904edc0bf5",
    "joined.rou.xml": "e01e6d09c8566d8d5ac85540b187af47cccd33b722a9d2ba67d32f08eb18f9d7",
    "joined_bus_stops.add.xml": "9581b0e6be07eb085c5f56a0f4f354d3873b48c9a1cfcef67d60a13457072569",
    "joined_buslanes.net.xml": "9f75c393e1f45d2e7acdc29e5b70f7e4028a0434140abcc41e73ac512c09402d",
    "joined_busses.rou.xml": "3652c38183e566d0c574e293fbcc68b36ecf24a083f5f0dc42177e3792590d30",
    "joined_detectors.add.xml": "52f599f9c4762f803756b2df17a6af035d95feb0d12083a0e01bf29eb5686b94",
    "joined_tls.add.xml": "9d3bcbf4b98c71d3c667a93f00626bf9f3cec9fac2df74089116eb0abd85ffc6",
    "joined_vtypes.add.xml": "1a79105ad496c5696770e52c223d491f8cfbce4cf989395be125e9a9ff7b3470",
    "run.sumocfg": "13952021f42422862e4503359df0da30ab4537e8f93c6505d487f83350602be3",
}
#: How the scenario names its buses: vehicle ``bus_<line>_<depart s>`` of vType ``bus``.
BUS_ID = re.compile(r"bus_(\d+)_")
KEEP_MARK = "## Measured with ebussim"


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def facts(folder: Path) -> dict:
    """What the scenario's files hold: vehicles by type, buses and lines, bus stops on lanes."""
    lanes = {}
    for _, el in etree.iterparse(str(folder / "joined_buslanes.net.xml"), tag="edge"):
        if el.get("function") != "internal":
            for lane in el.iter("lane"):
                lanes[lane.get("id")] = float(lane.get("length"))
        el.clear()
    types = Counter()
    for name in ("joined.rou.xml", "joined_busses.rou.xml"):
        for _, el in etree.iterparse(str(folder / name), tag="vehicle"):
            types[el.get("type")] += 1
            el.clear()
    buses = [v for v in etree.parse(str(folder / "joined_busses.rou.xml")).getroot().iter("vehicle")]
    lines = Counter(BUS_ID.match(v.get("id")).group(1) for v in buses if BUS_ID.match(v.get("id")))
    departs = sorted(float(v.get("depart")) for v in buses)
    stops = list(etree.parse(str(folder / "joined_bus_stops.add.xml")).getroot().iter("busStop"))
    on_lane = [s for s in stops if s.get("lane") in lanes]
    within = [s for s in on_lane if 0 <= float(s.get("startPos", 0)) < float(s.get("endPos", lanes[s.get("lane")]))
              <= lanes[s.get("lane")] + 1e-6]
    planned_stops = sum(len(v.findall("stop")) for v in buses)
    return dict(types=types, buses=len(buses), bus_ids_matching=sum(lines.values()), lines=lines,
                first_bus_s=departs[0], last_bus_s=departs[-1], stops=len(stops), stops_on_lane=len(on_lane),
                stops_within=len(within), planned_stops=planned_stops, lanes=len(lanes))


def run_day(folder: Path, scratch: Path) -> dict:
    """``sumo -c run.sumocfg`` on a copy; vehicles, bus trips and teleports from its outputs."""
    copy = Path(shutil.copytree(folder, scratch / "run"))
    t0 = time.perf_counter()
    run_tool("sumo", ["-c", "run.sumocfg", "--summary-output", "summary.out.xml", "--statistic-output",
                      "statistics.out.xml", "--stop-output", "stops.out.xml"], cwd=copy, timeout_s=3600, what="Bologna")
    wall_s = time.perf_counter() - t0
    bus = Counter()
    times = []
    for _, el in etree.iterparse(str(copy / "tripinfos.xml"), tag="tripinfo"):
        if el.get("vType") == "bus":
            bus["arrived"] += 1
            times.append((float(el.get("depart")), float(el.get("arrival"))))
        el.clear()
    for _, el in etree.iterparse(str(copy / "stops.out.xml"), tag="stopinfo"):
        if el.get("id").startswith("bus_"):
            bus["stops"] += 1
        el.clear()
    summary = [s for s in etree.parse(str(copy / "summary.out.xml")).getroot().iter("step")]
    stats = etree.parse(str(copy / "statistics.out.xml")).getroot()
    veh, tele = stats.find("vehicles"), stats.find("teleports")
    events = sorted([(a, 1) for a, _ in times] + [(b, -1) for _, b in times])
    most = now = 0
    for _, d in events:
        now += d
        most = max(most, now)
    return dict(wall_s=wall_s, end_s=float(summary[-1].get("time")), loaded=int(veh.get("loaded")),
                inserted=int(veh.get("inserted")), running_max=max(int(s.get("running")) for s in summary),
                bus_arrived=bus["arrived"], bus_stops=bus["stops"], bus_running_max=most,
                teleports=int(tele.get("total")), jam=int(tele.get("jam")), yield_=int(tele.get("yield")),
                wrong_lane=int(tele.get("wrongLane")))


README = """# Bologna: the Andrea Costa and Pasubio districts joined (DLR's SUMO scenario, as published)

An hour of traffic in two districts of Bologna with its bus lines: {cars:,} cars and {buses} buses
(separate vehicles per trip: vType `bus`, ids `bus_<line>_<depart s>`, no `line` attribute), the network
with bus lanes, bus stops, traffic lights, detectors, and the scenario's own configuration `run.sumocfg`.

- Source: repository DLR-TS/sumo-scenarios, folder `bologna/joined/`, commit
  629e34cb444db1c7c48c852760af7b4349248837 (2025-07-03), via `shared/data/sumo_scenarios/bologna_joined/`.
  Licence: EPL-2.0 (`LICENSE`, from the repository's root). Files unchanged (SHA-256 checked by the builder).
- Built by `python tools/build_bologna.py --run` (ebussim {version}, SUMO {sumo}).

## What the files hold
- Vehicles by vType (distribution): {types}.
- Buses: {buses} vehicles departing {first_bus:.0f}-{last_bus:.0f} s, of {n_lines} lines (the number in the id):
  {lines}. Each bus vehicle drives one trip through the districts (the district's edge cuts the lines)
  with {planned_stops} stops in all (`duration` 20 s, no timetable).
- Bus stops: {stops}, {stops_on_lane} of them on an existing lane of the net, {stops_within} within the lane's length.
- `run.sumocfg` has no end time (SUMO runs until the last vehicle arrives) and writes `tripinfos.xml` and
  `sumo_log.txt` beside itself: copy the folder out (`ebussim examples --out DIR bologna`) before running it.

## A run in `sumo`
{run}
"""


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--shared", type=Path, default=ROOT.parent / "shared", help="the shared data checkout")
    ap.add_argument("--out", type=Path, default=ROOT / "sumo_networks" / "bologna")
    ap.add_argument("--run", action="store_true", help="also run the scenario in sumo and record it in the README")
    a = ap.parse_args(argv)
    src = a.shared / SOURCE
    bad = [n for n, h in FILES.items() if not (src / n).is_file() or sha256(src / n) != h]
    if bad:
        print(f"{src}: {', '.join(bad)} missing or not the published file (SHA-256 differs); give --shared "
              "(the folder holding data/sumo_scenarios) with the published copy", file=sys.stderr)
        return 2
    from importlib.metadata import version

    import ebussim

    kept = ""
    if (a.out / "README.md").is_file():
        text = (a.out / "README.md").read_text(encoding="utf-8")
        if KEEP_MARK in text:
            kept = text[text.index(KEEP_MARK):]
    a.out.mkdir(parents=True, exist_ok=True)
    for name in FILES:
        shutil.copyfile(src / name, a.out / name)
    f = facts(a.out)
    run_text = "Not run in this build (`--run` runs it)."
    if a.run:
        with tempfile.TemporaryDirectory(prefix="build_bologna_") as tmp:
            r = run_day(a.out, Path(tmp))
        run_text = (f"`python tools/build_bologna.py --run` ran `sumo -c run.sumocfg` on a scratch copy: {r['wall_s']:.0f} s "
                    f"wall for {r['end_s']:.0f} simulated s; {r['loaded']:,} vehicles loaded, {r['inserted']:,} inserted, "
                    f"at most {r['running_max']:,} vehicles and {r['bus_running_max']} buses on the road at once; "
                    f"bus trips completed {r['bus_arrived']} of {f['buses']}, bus stops reached {r['bus_stops']} of "
                    f"{f['planned_stops']}; {r['teleports']} teleports ({r['jam']} jam, {r['yield_']} yield, "
                    f"{r['wrong_lane']} wrong lane).")
    text = README.format(
        version=ebussim.__version__, sumo=version("eclipse-sumo"),
        cars=sum(n for t, n in f["types"].items() if t != "bus"), buses=f["buses"],
        types=", ".join(f"`{t}` {n:,}" for t, n in sorted(f["types"].items())), first_bus=f["first_bus_s"],
        last_bus=f["last_bus_s"], n_lines=len(f["lines"]),
        lines=", ".join(f"{k} ({n})" for k, n in sorted(f["lines"].items(), key=lambda kv: int(kv[0]))),
        planned_stops=f["planned_stops"], stops=f["stops"], stops_on_lane=f["stops_on_lane"],
        stops_within=f["stops_within"], run=run_text,
    )
    (a.out / "README.md").write_text(text + ("\n" + kept if kept else ""), encoding="utf-8")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
