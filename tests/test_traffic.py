"""Background traffic: seeded random trips, intensity, gridlock guard, teleport count."""

import re
from pathlib import Path
import subprocess

import pytest

from ebussim.errors import ParameterError, SumoError
from ebussim.schedule.traffic import background_traffic, lane_km, teleports_from_log
from ebussim.sumo import sumo_binary


@pytest.fixture(scope="module")
def grid(grid_net):
    return grid_net(4)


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


# --- capacity-sized levels ---------------------------------------------------------------------


class _Link:
    """A stand-in for a sumolib Connection: what the link-share rule reads."""

    def __init__(self, state="M", tls="", index=-1):
        self.state, self.tls, self.index = state, tls, index

    def getTLSID(self):
        return self.tls

    def getTLLinkIndex(self):
        return self.index

    def getState(self):
        return self.state


def test_a_link_may_go_for_its_green_share_or_its_priority():
    from ebussim.schedule import traffic as t

    phases = {"j": (60.0, [(27.0, "Gg"), (3.0, "yy"), (30.0, "rr")])}  # 60 s cycle, 27 s green
    assert t._link_share(_Link(tls="j", index=0), phases) == pytest.approx(27 / 60)
    assert t._link_share(_Link(tls="j", index=1), phases) == pytest.approx(27 / 60 * t.PERMISSIVE_GREEN_SHARE)
    assert t._link_share(_Link("M"), phases) == 1.0
    assert t._link_share(_Link("m"), phases) == t.MINOR_LINK_SHARE
    assert t._link_share(_Link("s"), phases) == t.STOP_LINK_SHARE


def test_an_edge_serves_its_movements_at_their_flow_weighted_harmonic_mean():
    from ebussim.schedule.traffic import SATURATION_FLOW_VPH_PER_LANE as S, edge_capacities

    shares = {"a": (1, {"b": 1.0, "c": 0.25}), "d": (2, {}), "b": (1, {"x": 0.5})}
    turns = {"_by_edge": {"a": {"b": 100.0, "c": 100.0}}}
    cap = edge_capacities(shares, turns)
    assert cap["a"] == pytest.approx(S * 200 / (100 / 1.0 + 100 / 0.25))  # c_SH = sum v / sum(v / c)
    assert cap["d"] == pytest.approx(2 * S)  # a dead end: both lanes at the saturation flow
    assert cap["b"] == pytest.approx(0.5 * S)  # no flows: the movements weigh the same
    no_flow = edge_capacities(shares)["a"]
    assert no_flow == pytest.approx(S * 2 / (1 / 1.0 + 1 / 0.25))


def test_volume_to_capacity_takes_the_loaded_edges_and_names_the_bottleneck():
    from ebussim.schedule.traffic import volume_to_capacity

    r = volume_to_capacity({"a": 300.0, "b": 100.0, "walk": 50.0}, {"a": 1000.0, "b": 200.0, "c": 900.0})
    assert r["vc_max"] == pytest.approx(0.5) and r["bottleneck_edge"] == "b" and r["loaded_edges"] == 2
    assert volume_to_capacity({}, {"a": 1.0})["vc_max"] == 0.0


def test_light_and_heavy_meet_their_target_vc_seeded(grid, tmp_path):
    from ebussim.schedule.traffic import LEVELS, VC_TOLERANCE, capacity_traffic

    kw = dict(begin_s=0, end_s=1800)
    light = capacity_traffic(grid, tmp_path / "l.rou.xml", target_vc=LEVELS["light"], seed=2, **kw)
    again = capacity_traffic(grid, tmp_path / "l2.rou.xml", target_vc=LEVELS["light"], seed=2, **kw)
    heavy = capacity_traffic(grid, tmp_path / "h.rou.xml", target_vc=LEVELS["heavy"], seed=2, **kw)
    for s, level in ((light, "light"), (heavy, "heavy")):
        assert s["vc_max"] == pytest.approx(LEVELS[level], rel=VC_TOLERANCE)
        assert 1 <= s["routings"] <= 4 and s["bottleneck_edge"] and not s["capped"]
    assert again["vehicles"] == light["vehicles"] and again["rounds"] == light["rounds"]
    assert heavy["vehicles"] > 1.5 * light["vehicles"]


def test_a_density_cap_still_caps_a_sizing_and_none_is_no_traffic(grid, tmp_path):
    from ebussim.schedule.traffic import capacity_traffic, day_traffic, lane_km

    kw = dict(first_departure_s=600, last_arrival_s=2400)
    s = capacity_traffic(grid, tmp_path / "l.rou.xml", target_vc=0.3, begin_s=0, end_s=1800, seed=2,
                         max_vehicles_per_lane_km_h=2.0)  # v/c 0.3 needs ~2,400 veh/h here
    cap = 2.0 * lane_km(grid)
    assert s["capped"] and s["vehicles_per_hour"] == pytest.approx(cap, rel=0.1) and s["vc_max"] < 0.3
    assert s["routings"] == 1 and s["limited_by"] == "density cap"  # the first guess is the cap: no routing beyond it
    assert day_traffic(grid, tmp_path / "n.rou.xml", "none", **kw) is None


def test_a_number_stays_vehicles_per_hour_and_warns_over_capacity(tmp_path):
    from ebussim.schedule.traffic import day_traffic

    net = tmp_path / "long.net.xml"  # 3 km blocks: many lane-km (the density guard passes), few roads
    subprocess.run([str(sumo_binary("netgenerate")), "--grid", "--grid.number", "3", "--grid.length", "3000",
                    "--default.lanenumber", "1", "-o", str(net)], check=True, capture_output=True)
    kw = dict(first_departure_s=600, last_arrival_s=1200)
    with pytest.warns(UserWarning, match=r"loads edge .* \(v/c > 1"):
        s = day_traffic(net, tmp_path / "x.rou.xml", 8000, **kw)  # 112 per lane-km and hour
    assert s["period_s"] == pytest.approx(0.45) and s["vc_max"] > 1.0


def test_the_day_repeats_the_sized_sample_with_new_ids_in_departure_order(tmp_path):
    from lxml import etree

    from ebussim.schedule.traffic import _repeat_routes

    vehicles = [etree.fromstring(f'<vehicle id="car{i}" depart="{d}"><route edges="a b"/></vehicle>')
                for i, d in enumerate((100.0, 1500.0, 3000.0))]
    n = _repeat_routes(vehicles, [etree.fromstring('<vType id="t"/>')], tmp_path / "d.rou.xml",
                       begin_s=0.0, end_s=8000.0, every_s=3600.0)
    root = etree.parse(str(tmp_path / "d.rou.xml")).getroot()
    got = [(v.get("id"), float(v.get("depart"))) for v in root.iter("vehicle")]
    assert n == len(got) == 7 and root[0].tag == "vType"
    assert got == [("car0", 100), ("car1", 1500), ("car2", 3000), ("car0.1", 3700), ("car1.1", 5100),
                   ("car2.1", 6600), ("car0.2", 7300)]


# --- the jam check ---------------------------------------------------------------------------------


def _check(cars, **kw):
    c = {"cars": cars, "teleports": 0, "unfinished": 0, "delay_ratio": 0.3, "delay_first_s": 20.0, "delay_last_s": 22.0}
    c.update(kw)
    return c


def test_a_check_jams_on_teleports_cars_left_over_delay_or_a_growing_queue_and_says_which():
    from ebussim.schedule import traffic as t

    assert t.judge_check(_check(1000)) == []
    assert t.judge_check(_check(1000, teleports=5)) == []  # 0.5 %: a few odd ones on a city are not a jam
    assert t.judge_check(_check(1000, teleports=6))[0].startswith("teleports 6 > 0.5% of 1000")
    assert t.judge_check(_check(1000, unfinished=10)) == []
    assert t.judge_check(_check(1000, unfinished=11))[0].startswith("not arrived 11 > 1% of 1000")
    assert t.judge_check(_check(1000, delay_ratio=1.2)) == ["delay ratio 1.20 > 1"]
    assert t.judge_check(_check(1000, delay_first_s=40.0, delay_last_s=65.0)) == []  # x1.6 but only 25 s more
    assert t.judge_check(_check(1000, delay_first_s=40.0, delay_last_s=75.0)) == ["delay grows 40 -> 75 s"]


@pytest.fixture(scope="module")
def small_grid(grid_net):
    return grid_net(3)


def test_the_jam_check_thins_a_jamming_sample_until_it_passes_seeded(small_grid, tmp_path):
    from ebussim.schedule.traffic import capacity_traffic

    kw = dict(target_vc=1.4, begin_s=0, end_s=1200, sample_s=300, check=True, max_checks=3)  # far over capacity
    a = capacity_traffic(small_grid, tmp_path / "a.rou.xml", seed=5, **kw)
    checks = a["checks"]
    assert checks[0]["jam"] and checks[0]["reasons"] and a["limited_by"] == "jam check"
    assert checks[1]["cars_per_h"] < checks[0]["cars_per_h"]  # thinned after the jam
    kept = [c for c in checks if not c["jam"]]
    assert kept, f"no check passed: {a['jam_checks']}"
    short = [c for c in kept if not c.get("over_the_day")]
    day = [c for c in checks if c.get("over_the_day")]  # the confirmations over the whole window (1,200 s here)
    assert day and not day[-1]["jam"] and day[0]["cars_per_h"] == max(c["cars_per_h"] for c in short)
    assert a["vehicles_per_hour"] == pytest.approx(day[-1]["cars_per_h"], abs=0.1)  # the highest confirmed pass
    assert a["vc_max"] < a["sized_vc"] and a["sized_vc"] == pytest.approx(1.4, rel=0.1)
    b = capacity_traffic(small_grid, tmp_path / "b.rou.xml", seed=5, **kw)
    def numbers(cs):  # all but the sumo process's CPU time
        return [{k: v for k, v in c.items() if k != "cpu_s"} for c in cs]

    assert numbers(b["checks"]) == numbers(checks) and b["vehicles"] == a["vehicles"]  # deterministic with the seed


def test_the_kept_sample_is_confirmed_over_the_day_and_a_jam_there_keeps_the_next_lower_pass(small_grid, tmp_path,
                                                                                             monkeypatch):
    """The checks stand in (hand-made verdicts on the cars per hour, relative to the first, sized
    sample X): a short check passes up to 0.65 X, one over the whole window only up to 0.55 X (a
    rare block the short ones miss). The short checks go X, X/2, 0.71 X, 0.59 X."""
    from ebussim.schedule import traffic as t

    runs = []

    def verdict(net_file, vehicles, others, work_dir, *, begin_s, window_s, repeats=None, **kw):
        cars_per_h = len(vehicles) / (window_s / 3600.0)
        day = (repeats or t.CHECK_REPEATS) > t.CHECK_REPEATS
        first = runs[0][0] if runs else cars_per_h
        runs.append((cars_per_h, day))
        jam = cars_per_h > (0.55 if day else 0.65) * first
        return {"cars": len(vehicles), "teleports": 0, "unfinished": 0, "delay_ratio": 0.1, "delay_first_s": 1.0,
                "delay_last_s": 1.0, "stuck_max": 20 if jam else 0, "reasons": ["stand-in"] if jam else [], "jam": jam}

    monkeypatch.setattr(t, "jam_check", verdict)
    kw = dict(target_vc=1.0, begin_s=0, sample_s=300, check=True, max_checks=4, seed=5)
    a = t.capacity_traffic(small_grid, tmp_path / "a.rou.xml", end_s=3000, **kw)  # 10 windows: confirmed
    x = runs[0][0]
    short = [c for c, d in runs if not d]
    day = [c for c, d in runs if d]
    passes = sorted(c for c in short if c <= 0.65 * x)
    assert len(short) == 4 and len(passes) == 2, runs
    # the highest short pass jams over the day, the next lower one passes there and is kept
    assert day == [passes[1], passes[0]] and passes[1] > 0.55 * x >= passes[0], runs
    assert a["vehicles_per_hour"] == pytest.approx(passes[0]) and a["limited_by"] == "jam check"
    assert [c.get("over_the_day", False) for c in a["checks"]] == [False] * 4 + [True, True]
    runs.clear()  # a window no longer than the checks' own hours: nothing to confirm
    b = t.capacity_traffic(small_grid, tmp_path / "b.rou.xml", end_s=600, **kw)
    assert len(runs) == 4 and not any(d for _, d in runs) and b["vehicles_per_hour"] == pytest.approx(passes[1])


def test_bus_stops_later_than_without_cars_or_stops_not_made_is_a_jam():
    from ebussim.schedule import traffic as t

    base = {"bus_stops": 200, "bus_delay_max_s": 30.0}
    # the 95th percentile of the stops' delay over the buses-alone run is judged, not the one worst stop
    assert t.judge_check(_check(1000, bus_stops=200, bus_delay_p95_s=120.0, bus_delay_increase_max_s=900.0,
                                bus_base=base)) == []  # 120 s: the bound; one stop 15 min late alone is no jam
    assert t.judge_check(_check(1000, bus_stops=200, bus_delay_p95_s=121.0, bus_base=base)) == \
        ["bus stops 121 s later than without cars (95th percentile)"]
    assert t.judge_check(_check(1000, bus_stops=189, bus_delay_p95_s=0.0, bus_base=base)) == \
        ["buses made 189 of their 200 stops"]


def test_vehicles_standing_still_at_once_as_the_day_s_watch_counts_them_are_a_jam():
    from ebussim.schedule import traffic as t
    from ebussim.simulation import jam

    # the check looks as the watch does (every 60 s, standing over 180 s)
    assert (t.CHECK_LOOK_S, t.CHECK_STUCK_S) == (jam.EVERY_S, jam.STUCK_S)
    import inspect

    watch = inspect.signature(jam.JamWatch).parameters
    n = t.JAM_STUCK_VEHICLES
    assert 1 < n < watch["min_stuck"].default  # below the watch's (a margin), above an odd deadlock
    assert t.judge_check(_check(1000, stuck_max=n - 1, stuck_edge="e0")) == []
    assert t.judge_check(_check(1000, stuck_max=n, stuck_edge="e0")) == \
        [f"{n} vehicles stood still over 180 s at once (edge e0)"]
    # teleports: a share of a short check's cars, and in all at the watch's own kind of count (its 25)
    k = t.JAM_TELEPORTS
    assert 1 < k < watch["min_teleports"].default and k - 1 < t.JAM_TELEPORT_SHARE * 30000
    assert t.judge_check(_check(30000, teleports=k - 1)) == []  # a day's odd lane-change deadlocks
    assert t.judge_check(_check(30000, teleports=k)) == [f"teleports {k} >= {k}"]


def test_the_check_window_is_the_busiest_bus_window_and_loads_the_buses_on_the_road_then(tmp_path):
    from ebussim.schedule.traffic import bus_window

    def bus(vid, depart, trips):
        stops = "".join(f'<stop busStop="s{i}" until="{u}" tripId="{trip}"/>' for trip, us in trips for i, u in enumerate(us))
        return f'<vehicle id="{vid}" depart="{depart}"><route edges="a"/>{stops}</vehicle>'

    f = tmp_path / "b.rou.xml"
    f.write_text("<routes>" + bus("early", 0, [("t1", (100, 1000))])  # one trip early
                 + bus("all_day", 50, [("t2", (7000, 9000)), ("t3", (9000, 10800))])  # 7000-10800
                 + bus("late", 6500, [("t4", (7200, 10000))]) + bus("untimed", "triggered", [("t5", (0, 99999))])
                 + "</routes>")
    w = bus_window([f], earliest_s=0.0, latest_s=20000.0, length_s=3600.0)
    # from 7000 s: 2000 + 1600 s of all_day's trips and 2800 s of late's; every start up to 7200 holds
    # the same 6400 s, none more; the earliest on the 60 s grid from 0 is taken (6960 holds 6360 s)
    assert w["start_s"] == 7020.0 and w["trip_s"] == 6400.0
    assert w["load_s"] == 50.0  # all_day is on the road at 7200 and left at 50; "early" is home by then
    assert bus_window([f], earliest_s=0.0, latest_s=8000.0, length_s=3600.0)["start_s"] == 4380.0  # latest start 4400
    (tmp_path / "none.rou.xml").write_text('<routes><vehicle id="v" depart="0"><route edges="a"/></vehicle></routes>')
    assert bus_window([tmp_path / "none.rou.xml"], earliest_s=30.0, latest_s=9000.0, length_s=3600.0) == \
        {"start_s": 30.0, "load_s": None, "trip_s": 0.0}


def test_a_level_s_routes_are_reused_from_the_build_cache_for_the_same_inputs(tmp_path, monkeypatch):
    from ebussim.schedule import traffic as t

    monkeypatch.setenv("EBUSSIM_BUILD_CACHE", str(tmp_path / "cache"))
    net, bus = tmp_path / "n.net.xml", tmp_path / "b.rou.xml"
    net.write_text("<net/>")
    bus.write_text("<routes/>")
    calls = []

    def sized(net_file, out_file, **kw):  # stands in for the sizing and its checks
        calls.append(kw)
        Path(out_file).write_text(f"<routes><!-- {len(calls)} --></routes>")
        return {"vehicles": 7, "limited_by": "jam check", "checks": [{"jam": True}]}

    monkeypatch.setattr(t, "capacity_traffic", sized)
    kw = dict(first_departure_s=600, last_arrival_s=4000, seed=1, bus_routes=[bus])
    a = t.day_traffic(net, tmp_path / "a.rou.xml", "heavy", **kw)
    b = t.day_traffic(net, tmp_path / "b2.rou.xml", "heavy", **kw)
    assert len(calls) == 1 and a["traffic_cache"] == "made" and b["traffic_cache"] == "reused"
    assert (tmp_path / "b2.rou.xml").read_text() == (tmp_path / "a.rou.xml").read_text() and b["checks"] == [{"jam": True}]
    assert calls[0]["check"] and calls[0]["target_vc"] == t.LEVELS["heavy"] and calls[0]["bus_routes"] == [bus]
    bus.write_text("<routes><vehicle/></routes>")  # other buses: sized again
    t.day_traffic(net, tmp_path / "c.rou.xml", "heavy", **kw)
    t.day_traffic(net, tmp_path / "d.rou.xml", "heavy", **{**kw, "seed": 2})
    assert len(calls) == 3
