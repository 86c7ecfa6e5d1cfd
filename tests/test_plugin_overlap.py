"""A bus on the road twice: its next trip's SUMO vehicle departs while its previous vehicle is still
on the road (the previous trip ran late, as a foreign scenario's chained per-trip vehicles can).
Both vehicles' energy comes out of the one battery, and one warning per bus says so (the plugin
driven with a stand-in for libsumo: no SUMO)."""

from types import SimpleNamespace

import numpy as np
import pytest

from ebussim.energy.kernel import KernelOptions
from ebussim.simulation.plugin import EnergyPlugin, PluginConfig
from ebussim.simulation.series import read_series
from ebussim.vehicle import bus_parameters


class _Sumo:
    """The libsumo calls the plugin makes, for vehicles that drive at a constant speed (no stops)."""

    def __init__(self, speed_mps: float):
        self.departed, self.t = [], 0.0
        none = lambda: []  # noqa: E731
        self.simulation = SimpleNamespace(getDepartedIDList=lambda: self.departed, getStartingTeleportIDList=none,
                                          getStopEndingVehiclesIDList=none, getStopStartingVehiclesIDList=none,
                                          getTime=lambda: self.t)
        self.vehicle = SimpleNamespace(getSpeed=lambda v: speed_mps, getPosition3D=lambda v: (0.0, 0.0, 0.0),
                                       getElectricityConsumption=lambda v: 0.0, getStops=lambda v, n: [])

    def run(self, plugin, t, departed=(), arrived=()):
        self.t, self.departed = t, list(departed)
        plugin.step(t, list(arrived))


def _day(tmp_path, table2, later_departs_s: float):
    """Bus "a" drives as bus_a (1..20 s) and then bus_a.1 (from ``later_departs_s`` to 40 s); bus "b" as
    bus_b (1..40 s), for comparison. Every vehicle drives at 8 m/s."""
    params = bus_parameters([table2, table2])
    cfg = PluginConfig(bus_names=("a", "b"), bus_of_vehicle={"bus_a": 0, "bus_a.1": 0, "bus_b": 1}, params=params,
                       options=KernelOptions(), soc_start=0.9, batch_steps=7)
    ls = _Sumo(8.0)
    p = EnergyPlugin(ls, cfg, tmp_path, dt_s=1.0)
    for t in range(1, 41):
        dep = (["bus_a", "bus_b"] if t == 1 else []) + (["bus_a.1"] if t == later_departs_s else [])
        arr = (["bus_a"] if t == 20 else []) + (["bus_a.1", "bus_b"] if t == 40 else [])
        ls.run(p, float(t), departed=dep, arrived=arr)
    p.finish(40.0, 0.0)
    buses, _, _ = p.result()
    return p, buses.set_index("bus"), read_series(tmp_path), params


def _closure(buses, params, i, bus):
    """SOC drop against the charge the series booked for the bus (the battery counts coulombs)."""
    drop = 0.9 - buses.loc[bus, "soc_end"]
    return drop, buses.loc[bus, "charge_ah"] * 3600.0 / float(params.battery_capacity_as[i])


def test_both_vehicles_energy_comes_out_of_the_one_battery_and_a_warning_says_so(tmp_path, table2):
    p, buses, series, params = _day(tmp_path / "overlap", table2, later_departs_s=10)
    drop, booked = _closure(buses, params, 0, "a")
    assert drop == pytest.approx(booked, rel=1e-9)  # closure: every booked coulomb left the one battery
    # The bus drove two vehicles for 10 s (10..20 s): it spent more than "b" (one vehicle, the same 40 s)
    # by about what one vehicle spends in 10 of those 40 s.
    b_drop = 0.9 - buses.loc["b", "soc_end"]
    assert drop > b_drop * 1.15
    rows = series[series["bus"] == "a"]
    per_step = rows.groupby("time_s").size()
    assert (per_step.loc[10.0:19.0] == 2).all() and (per_step.drop(np.arange(10.0, 20.0)) == 1).all()  # both on the road
    assert len(p.notices) == 1
    note = p.notices[0]
    for word in ("bus a:", "bus_a.1 departed at 00:00:10", "vehicle bus_a of the same bus", "for 10 s",
                 "until bus_a arrived at 00:00:20"):
        assert word in note, (word, note)


def test_a_bus_whose_vehicles_follow_each_other_is_unchanged_and_not_warned(tmp_path, table2):
    p, buses, _, params = _day(tmp_path / "chained", table2, later_departs_s=25)
    drop, booked = _closure(buses, params, 0, "a")
    assert drop == pytest.approx(booked, rel=1e-9)
    assert p.notices == []
    assert np.isfinite(buses["soc_end"]).all()


def test_in_sumo_two_vehicles_of_one_bus_on_the_road_at_once_warn_and_share_the_battery(tmp_path):
    """The shipped Cairns network with bus C003's first vehicle twice, the copy departing 120 s
    later: a libsumo run warns once for the bus (the overlap still open when the run ends) and
    the bus's SOC drop is the charge both vehicles drew."""
    import copy
    import shutil
    from pathlib import Path

    from lxml import etree

    from ebussim.simulation.coupled import run_coupled

    src = Path(__file__).resolve().parents[1] / "sumo_networks" / "cairns_shapes"
    for f in ("scenario.net.xml", "stops.add.xml"):
        shutil.copy(src / f, tmp_path / f)
    root = etree.parse(str(src / "buses.rou.xml")).getroot()
    veh = root.find("vehicle[@id='bus_C003']")
    out = etree.Element("routes")
    out.append(copy.deepcopy(root.find("vType")))
    depart_s = float(veh.get("depart"))
    for k, later_s in enumerate((0.0, 120.0)):
        v = copy.deepcopy(veh)
        v.set("id", f"bus_C003.{k}")
        v.set("depart", f"{depart_s + later_s:.0f}")
        out.append(v)
    etree.ElementTree(out).write(str(tmp_path / "buses.rou.xml"), xml_declaration=True, encoding="UTF-8")
    cfg = tmp_path / "scenario.sumocfg"
    cfg.write_text((src / "scenario.sumocfg").read_text().replace("buses.rou.xml,traffic.rou.xml", "buses.rou.xml"))
    with pytest.warns(UserWarning, match=r"bus C003: vehicle bus_C003\.1 departed at .* while vehicle bus_C003\.0 "
                                         r"of the same bus was still on the road .* for \d+ s, until the run ended") as got:
        r = run_coupled(cfg, tmp_path / "run", end_s=depart_s + 400.0)
    assert sum("of the same bus" in str(w.message) for w in got) == 1
    bus = r.buses.set_index("bus").loc["C003"]
    capacity_as = float(r.params.battery_capacity_as[0])
    assert 1.0 - bus["soc_end"] == pytest.approx(bus["charge_ah"] * 3600.0 / capacity_as, rel=1e-9)
    series = read_series(tmp_path / "run")
    assert series.groupby("time_s").size().max() == 2  # both vehicles booked on the bus
