"""``simulate --battery-kwh / --vehicle-file / --passengers``: DayConfig fields that change the fleet.

Runs use the shipped Israel example (one bus, one 5.2 km trip, about 3 s a day).
"""

import json
from pathlib import Path

import pytest

from ebussim.cli import main
from ebussim.day import DayConfig, simulate_day
from ebussim.day.fleet import PACK_KG_PER_KWH, resized_vehicle
from ebussim.day.record import rerun
from ebussim.errors import ParameterError, VehicleError
from ebussim.vehicle import bus_parameters, get_vehicle, load_catalogue

ROOT = Path(__file__).resolve().parents[1]
ISRAEL = ROOT / "sumo_networks" / "israel_2126_shapes"
BUS = "solaris_urbino12_platon"  # the example's vType


def _vehicle_file(path: Path, vid: str = "my_bus") -> Path:
    """The catalogue's Table 2 bus under another id: the same numbers, read from a user file."""
    rows = [line for line in (ROOT / "src/ebussim/data/vehicles.csv").read_text().splitlines()[1:] if line.startswith(BUS + ",")]
    assert len(rows) > 5
    path.write_text("vehicle,parameter,value,unit,source\n" + "\n".join(vid + r[len(BUS):] for r in rows) + "\n")
    return path


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("opts")
    vf = _vehicle_file(tmp / "my_bus.csv")
    return {
        "base": simulate_day(ISRAEL, tmp / "base", closure=False),
        "big": simulate_day(ISRAEL, tmp / "big", closure=False, battery_kwh=480.0),
        "empty": simulate_day(ISRAEL, tmp / "empty", closure=False, vehicle_id="my_bus", vehicle_files=(str(vf),),
                              passengers=0),
        "file": vf,
    }


def test_a_bigger_battery_lowers_the_soc_drop_by_the_capacity_ratio(runs):
    base, big = runs["base"].blocks.iloc[0], runs["big"].blocks.iloc[0]
    veh = get_vehicle(BUS)
    c0 = veh.values["battery_capacity_kwh"]
    assert c0 == 240.0
    drop0, drop1 = base["soc_start"] - base["soc_end"], big["soc_start"] - big["soc_end"]
    assert drop0 > 0.02  # a drop well above the SOC's rounding
    # Hand check: the same energy from twice the capacity is half the SOC drop. The bigger pack
    # weighs (480 - 240) kWh x 7 kg/kWh more, which can raise the energy at most in proportion to
    # the bus's mass (traction and regen scale with mass, the auxiliaries not at all), and halves the
    # internal resistance, which lowers it by at most the 1C resistive loss share (3 %).
    full_mass = veh.mass_kg(None)
    extra = (480.0 - c0) * PACK_KG_PER_KWH / full_mass
    ratio = drop1 / drop0
    assert c0 / 480.0 * (1 - veh.values["internal_resistance_loss_at_1c"]) <= ratio <= c0 / 480.0 * (1 + extra), (ratio, extra)
    # and tighter: the SOC drop times the capacity is the energy each run drew, in the same ratio
    assert drop1 * 480.0 / (drop0 * c0) == pytest.approx(big["needed_kwh"] / base["needed_kwh"], rel=0.02)
    assert big["needed_kwh"] > base["needed_kwh"]  # the heavier pack


def test_the_record_holds_the_options_and_the_resized_vehicle(runs):
    rec = json.loads((runs["big"].folder / "run.json").read_text())
    assert rec["config"]["battery_kwh"] == 480.0 and rec["config"]["passengers"] is None
    p = rec["vehicles"][BUS]["parameters"]
    assert p["battery_capacity_kwh"] == 480.0 and p["battery_voltage_v"] == get_vehicle(BUS).values["battery_voltage_v"]
    assert p["empty_mass_kg"] == pytest.approx(get_vehicle(BUS).values["empty_mass_kg"] + 240.0 * PACK_KG_PER_KWH)


def test_no_passengers_lower_the_kwh_per_km(runs):
    base, empty = runs["base"].trips.iloc[0], runs["empty"].trips.iloc[0]
    assert empty["needed_kwh_per_km"] < base["needed_kwh_per_km"]
    # a full Table 2 bus carries 75 x 68 kg = 5.1 t on 13.8 t: the load is a quarter of the mass,
    # so the energy falls by less than that and by more than a few percent
    assert 0.7 < empty["needed_kwh_per_km"] / base["needed_kwh_per_km"] < 0.97


def test_a_vehicle_files_bus_runs_and_is_copied_and_hashed(runs, tmp_path):
    r = runs["empty"]
    assert r.trips.iloc[0]["complete"]
    rec = json.loads((r.folder / "run.json").read_text())
    [rel] = rec["config"]["vehicle_files"]
    assert rel.startswith("inputs/vehicles/") and rel in rec["inputs"]
    assert (r.folder / rel).read_bytes() == runs["file"].read_bytes()
    assert rec["user_vehicle_files"][0]["source"] == str(runs["file"])
    assert rec["vehicles"]["my_bus"]["passengers"] == 0.0
    assert rec["config"]["passengers"] == 0.0
    assert DayConfig.from_dict(json.loads(json.dumps(DayConfig(battery_kwh=300, vehicle_files=("a.csv",),
                                                                  passengers=12).to_dict()))) == \
        DayConfig(battery_kwh=300.0, vehicle_files=("a.csv",), passengers=12.0)


def test_rerun_uses_the_copied_vehicle_file(runs, tmp_path):
    again = rerun(runs["empty"].folder, tmp_path / "again")
    assert again.trips.iloc[0]["needed_kwh"] == runs["empty"].trips.iloc[0]["needed_kwh"]
    rec = json.loads((again.folder / "run.json").read_text())
    assert rec["config"]["vehicle_files"][0].startswith("inputs/vehicles/")


def test_resizing_keeps_voltage_and_scales_charge_power_and_resistance():
    veh = get_vehicle(BUS)
    big = resized_vehicle(veh, 480.0)
    p0, p1 = bus_parameters([veh]), bus_parameters([big])
    assert float(p1.battery_capacity_as[0]) == pytest.approx(2 * float(p0.battery_capacity_as[0]))
    assert float(p1.internal_resistance_ohm[0]) == pytest.approx(float(p0.internal_resistance_ohm[0]) / 2)
    assert float(p1.max_charge_power_w[0]) == pytest.approx(2 * float(p0.max_charge_power_w[0]))
    assert big.values["battery_voltage_v"] == veh.values["battery_voltage_v"]
    assert veh.values["battery_capacity_kwh"] == 240.0  # the catalogue's vehicle is left as it was


@pytest.mark.parametrize("kw, match", [
    ({"battery_kwh": 0}, "battery_kwh = 0"), ({"battery_kwh": float("nan")}, "battery_kwh"),
    ({"battery_kwh": 2500}, "battery_kwh = 2500"), ({"passengers": -1}, "passengers = -1"),
    ({"passengers": True}, "passengers = True"), ({"vehicle_files": 5}, "vehicle_files = 5"),
])
def test_bad_config_values_are_named(kw, match):
    with pytest.raises(ParameterError, match=match):
        DayConfig(**kw)


def test_params_and_fleet_options_together_are_refused():
    params = bus_parameters([get_vehicle(BUS)])
    with pytest.raises(ParameterError, match="either params or"):
        DayConfig(params=params, battery_kwh=300.0)


@pytest.mark.parametrize("argv, match", [
    (["--battery-kwh", "0"], "--battery-kwh"), (["--passengers", "x"], "--passengers"),
    (["--passengers", "76"], "exceeds the capacity of 75"),
    (["--vehicle-file", "{tmp}/nope.csv"], "not found"),
])
def test_cli_bad_values_are_one_line(argv, match, tmp_path, capsys):
    argv = [a.format(tmp=tmp_path) for a in argv]
    rc = main(["simulate", str(ISRAEL), "--out", str(tmp_path / "day"), "--quiet", "--no-figures", *argv])
    err = capsys.readouterr().err
    assert rc == 2 and match in err and "Traceback" not in err
    lines = [x for x in err.splitlines() if x.strip() and not x.startswith("warning")]
    assert len(lines) <= 2, err  # argparse: usage + the error; ours: one line


def test_a_vehicle_file_bus_is_in_the_catalogue(tmp_path):
    vf = _vehicle_file(tmp_path / "v.csv", "other_bus")
    assert load_catalogue([vf]).get("other_bus").values["battery_capacity_kwh"] == 240.0
    with pytest.raises(VehicleError):
        get_vehicle("other_bus")
