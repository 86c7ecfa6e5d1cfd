"""The shipped benchmark scenario ``sumo_networks/cairns_shapes/``: >= 50 buses and >= 500 cars.

The folder is built by ``python tools/build_sumo_networks.py --only cairns_shapes`` (Cairns,
2014-06-10, network from the GTFS shapes, seeded background traffic). These checks only read
its files and let SUMO load the configuration for ten simulated seconds, so they stay fast.
"""

import gzip
import re
import subprocess
from pathlib import Path

import pytest
from lxml import etree

from ebussim.sumo import sumo_binary, tool_env

FOLDER = Path(__file__).resolve().parents[1] / "sumo_networks" / "cairns_shapes"
CFG = FOLDER / "scenario.sumocfg"

pytestmark = pytest.mark.skipif(not CFG.is_file(), reason=f"{FOLDER} not built (tools/build_sumo_networks.py --only cairns_shapes)")


def _cfg_value(tag):
    return etree.parse(str(CFG)).getroot().find(f".//{tag}").get("value")


def _route_files():
    return [f.strip() for f in _cfg_value("route-files").split(",")]


def _traffic_file():
    traffic = [f for f in _route_files() if Path(f).name.startswith("traffic.rou.xml")]
    assert len(traffic) == 1, f"route-files {_route_files()} should list one traffic.rou.xml[.gz]"
    return FOLDER / traffic[0]


def test_at_least_50_buses():
    text = (FOLDER / "buses.rou.xml").read_text()
    buses = set(re.findall(r'<param key="bus" value="([^"]+)"', text))
    assert len(buses) >= 50, f"{len(buses)} buses"


def test_at_least_500_cars_in_the_traffic_file():
    path = _traffic_file()
    assert path.is_file(), f"{path} listed in the sumocfg but missing"
    opener = gzip.open if path.suffix == ".gz" else open
    with opener(path, "rt", encoding="utf-8") as f:
        cars = len(re.findall(r"<vehicle ", f.read()))
    assert cars >= 500, f"{cars} cars in {path.name}"


def test_sumocfg_lists_buses_and_traffic_and_every_file_exists():
    routes = _route_files()
    assert "buses.rou.xml" in routes
    for name in routes + [_cfg_value("net-file"), _cfg_value("additional-files")]:
        assert (FOLDER / name).is_file(), f"{name} listed in the sumocfg but not in the folder"


def test_sumo_loads_the_config(tmp_path):
    """SUMO reads every file of the config (net, stops, all buses and cars: ``--route-steps 0``
    loads the route files whole instead of incrementally) and runs ten seconds (< 1 s)."""
    begin = float(_cfg_value("begin"))
    p = subprocess.run(
        [str(sumo_binary("sumo")), "-c", str(CFG), "--end", f"{begin + 10:g}", "--route-steps", "0",
         # outputs to the temp folder, not beside the shipped config
         "--stop-output", str(tmp_path / "stops.out.xml"), "--tripinfo-output", str(tmp_path / "tripinfo.out.xml"),
         "--duration-log.statistics", "true", "--no-step-log", "true"],
        capture_output=True, text=True, timeout=60, env=tool_env(),
    )
    assert p.returncode == 0, p.stderr[-2000:]
    log = p.stdout + p.stderr
    assert "Error" not in log, log[-2000:]
    m = re.search(r"Inserted:\s*(\d+) \(Loaded:\s*(\d+)\)", log)
    assert m, log[-2000:]
    inserted, loaded = int(m.group(1)), int(m.group(2))
    assert inserted >= 1 and loaded >= 50 + 500, log[-2000:]
    assert not list(FOLDER.glob("*.out.xml"))
