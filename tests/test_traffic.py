"""Background traffic: seeded random trips, intensity, gridlock guard, teleport count."""

import re
import subprocess

import pytest

from ebussim.errors import ParameterError, SumoError
from ebussim.schedule.traffic import background_traffic, lane_km, teleports_from_log
from ebussim.sumo import sumo_binary


@pytest.fixture(scope="module")
def grid(tmp_path_factory):
    d = tmp_path_factory.mktemp("grid")
    net = d / "grid.net.xml"
    subprocess.run([str(sumo_binary("netgenerate")), "--grid", "--grid.number", "4", "--grid.length", "200",
                    "--default.lanenumber", "1", "-o", str(net)], check=True, capture_output=True)
    return net


def test_intensity_and_seed(grid, tmp_path):
    a = background_traffic(grid, tmp_path / "a.rou.xml", vehicles_per_hour=600, begin_s=0, end_s=600, seed=3)
    b = background_traffic(grid, tmp_path / "b.rou.xml", vehicles_per_hour=600, begin_s=0, end_s=600, seed=3)
    c = background_traffic(grid, tmp_path / "c.rou.xml", vehicles_per_hour=600, begin_s=0, end_s=600, seed=4)
    assert 80 <= a["vehicles"] <= 100  # 600 veh/h for 10 min; --validate drops unroutable pairs
    def body(name):  # without the generator's header comment, which carries the time of day
        return re.sub(r"<!--.*?-->", "", (tmp_path / name).read_text(), flags=re.S)

    assert body("a.rou.xml") == body("b.rou.xml")
    assert body("a.rou.xml") != body("c.rou.xml")
    assert a["lane_km"] == pytest.approx(lane_km(grid))


def test_gridlock_guard_and_none(grid, tmp_path):
    km = lane_km(grid)
    with pytest.raises(ParameterError, match="gridlock guard"):
        background_traffic(grid, tmp_path / "x.rou.xml", vehicles_per_hour=200 * km, begin_s=0, end_s=60)
    r = background_traffic(grid, tmp_path / "n.rou.xml", vehicles_per_hour=0, begin_s=0, end_s=60)
    assert r["vehicles"] == 0 and "<routes" in (tmp_path / "n.rou.xml").read_text()


def test_a_failing_random_trips_names_the_tool_the_net_and_its_error(grid, tmp_path):
    with pytest.raises(SumoError) as e:
        background_traffic(grid, tmp_path / "x.rou.xml", vehicles_per_hour=600, begin_s=0, end_s=60,
                           extra_args=["--no-such-option"])
    head, tail = str(e.value).split("\n", 1)
    assert head.startswith(f"randomTrips.py failed on {grid} (exit code ") and "(exit code 0)" not in head
    assert "unrecognized arguments: --no-such-option" in tail  # randomTrips' own stderr


def test_teleports_from_log():
    assert teleports_from_log("Statistics (avg of 12):\n Teleports: 7 (Collisions: 1, Jam: 6)") == 7
    assert teleports_from_log("Warning: Teleporting vehicle 'a'; ...\nWarning: Teleporting vehicle 'b'") == 2
    assert teleports_from_log("nothing") == 0


def test_traffic_levels_names_numbers_and_text():
    from ebussim.schedule.traffic import traffic_level

    assert traffic_level("light") == "light" and traffic_level("none") == "none"
    assert traffic_level("450") == 450.0 and traffic_level(200) == 200.0
    with pytest.raises(ParameterError, match="traffic = 'medium': give none, light, heavy or a number"):
        traffic_level("medium")
