"""Heights on a network with elevation: the slope the plugin books, step by step, against the rule
written out per bus and step (the plugin buffers the heights as lists and handles a block at once).

The rule: a bus standing at a stop is not read and keeps its height; a step with SUMO's invalid
values (a teleporting bus: speed -2^30, a 2-D position) keeps the last height and counts as
standing; a step whose bus had no valid position the step before (new on the road, back from a
teleport) books no height change. The plugin is driven with a stand-in for libsumo (no SUMO), in
blocks shorter than the day and ending inside the stops and the teleport."""

from types import SimpleNamespace

import numpy as np

from ebussim.energy.kernel import KernelOptions
from ebussim.simulation.plugin import EnergyPlugin, PluginConfig
from ebussim.simulation.series import read_series
from ebussim.vehicle import bus_parameters

INVALID = -1073741824.0  # SUMO's invalid double (libsumo's INVALID_DOUBLE_VALUE)
STEPS = 40


def _script():
    """Per vehicle and step 1..STEPS: (speed [m/s], position) and the steps of its stop (start, end)."""
    rng = np.random.default_rng(7)
    out = {}
    for v in ("bus_a", "bus_b"):
        speed = rng.uniform(0.5, 12.0, STEPS + 1)
        z = np.cumsum(rng.normal(0.0, 0.3, STEPS + 1)) + 50.0
        out[v] = [(float(s), (1.0, 2.0, float(h))) for s, h in zip(speed, z)]
    for t in (17, 18, 19):  # bus_b teleports for three steps
        out["bus_b"][t] = (INVALID, (INVALID, INVALID))
    stops = {"bus_a": (9, 14), "bus_b": (30, 33)}  # the stop starts after step 9's reading, ends in step 14
    return out, stops


class _Sumo:
    def __init__(self, script, stops):
        self.script, self.stops, self.t = script, stops, 0
        self.departed = []
        step_of = lambda: int(self.t)  # noqa: E731
        self.simulation = SimpleNamespace(
            getDepartedIDList=lambda: self.departed, getStartingTeleportIDList=lambda: [],
            getStopEndingVehiclesIDList=lambda: [v for v, (a, e) in stops.items() if e == step_of()],
            getStopStartingVehiclesIDList=lambda: [v for v, (a, e) in stops.items() if a == step_of()],
            getTime=lambda: float(self.t))
        stop = SimpleNamespace(stoppingPlaceID="s1", tripId="t1", until=INVALID, lane="e_0", endPos=10.0, duration=5.0)
        self.vehicle = SimpleNamespace(
            getSpeed=lambda v: self._now(v)[0], getPosition3D=lambda v: self._now(v)[1],
            getElectricityConsumption=lambda v: 0.0, getStops=lambda v, n: [stop],
            getStopParameter=lambda v, k, key: "s1")

    def _now(self, v):
        a, e = self.stops[v]
        if a < self.t < e:
            raise AssertionError(f"{v} read while standing at its stop (step {self.t})")
        return self.script[v][self.t]


def _reference_slopes(script, stops, dt_s):
    """The rule, per bus and step: {(vehicle, step): slope [rad]}."""
    out = {}
    for v, rows in script.items():
        a, e = stops[v]
        height, valid_before = 0.0, False  # a bus new on the road has no position yet
        for t in range(1, STEPS + 1):
            if a < t < e:  # not read: standing at its stop (the stop ended in step e: read again from e on)
                speed, z, ok = 0.0, height, True
            else:
                speed, pos = rows[t]
                ok = speed > -1.0
                z = pos[-1] if ok else height
                speed = speed if ok else 0.0
            if not (ok and valid_before):
                height = z  # no height change across a jump or at the first step
            dz = z - height
            height, valid_before = z, ok
            grade = min(max(dz / max(speed * dt_s, 1e-3), -0.5), 0.5)
            out[(v, t)] = float(np.float32(np.arcsin(grade)))  # the series stores slopes as float32
    return out


def test_the_booked_slopes_follow_the_rule_across_stops_teleports_and_blocks(tmp_path, table2):
    script, stops = _script()
    cfg = PluginConfig(bus_names=("a", "b"), bus_of_vehicle={"bus_a": 0, "bus_b": 1},
                       params=bus_parameters([table2, table2]), options=KernelOptions(), elevation=True, batch_steps=6)
    ls = _Sumo(script, stops)
    p = EnergyPlugin(ls, cfg, tmp_path, dt_s=1.0)
    for t in range(1, STEPS + 1):
        ls.t, ls.departed = t, (["bus_a", "bus_b"] if t == 1 else [])
        p.step(float(t), [])
    p.finish(float(STEPS), 0.0)
    series = read_series(tmp_path)
    want = _reference_slopes(script, stops, 1.0)
    got = {(("bus_a", "bus_b")[["a", "b"].index(b)], int(t)): float(s)
           for b, t, s in zip(series["bus"], series["time_s"], series["slope_rad"])}
    assert set(got) == set(want)
    wrong = {k: (got[k], want[k]) for k in want if got[k] != want[k]}
    assert not wrong, wrong
    # the day has slopes to book at all, and none across the first step or the teleport
    assert sum(1 for s in want.values() if s != 0.0) > 40
    assert all(want[("bus_b", t)] == 0.0 for t in (1, 17, 18, 19, 20))
