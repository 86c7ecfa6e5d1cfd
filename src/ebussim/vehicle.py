"""Vehicle catalogue: buses with a source for every value, class defaults marked as such.

The catalogue is a long table (``data/vehicles.csv``: ``vehicle,parameter,value,unit,source``);
what a vehicle's sources do not give is filled from its size class in
``data/class_defaults.csv`` and flagged as a default. Users add their own vehicles with a
file in the same format (``load_catalogue(extra_files=[...])`` or ``--vehicle-file``); a user
row overrides a catalogue row of the same vehicle and parameter.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ebussim.constants import AIR_DENSITY_KG_PER_M3, J_PER_KWH
from ebussim.energy import BusParameters, EfficiencyMap, ocv_table_v
from ebussim.energy.battery import OCV_SHAPES
from ebussim.errors import VehicleError
from ebussim.userfile import PACKAGE_DATA, read_text

# parameter -> (unit, kind, lower bound, upper bound, description). kind: "float", "int" or "str".
PARAMETERS: dict[str, tuple[str, str, float | None, float | None, str]] = {
    "make": ("-", "str", None, None, "manufacturer"),
    "model": ("-", "str", None, None, "model name"),
    "size_class": ("-", "str", None, None, "size class whose defaults fill gaps, e.g. 12m"),
    "chemistry": ("-", "str", None, None, "cell chemistry (LFP, NMC, LTO)"),
    "length_m": ("m", "float", 0.0, 30.0, "vehicle length"),
    "empty_mass_kg": ("kg", "float", 0.0, 60000.0, "curb mass"),
    "max_load_kg": ("kg", "float", 0.0, 30000.0, "payload when full (default: capacity x passenger mass)"),
    "passenger_capacity": ("-", "int", 0, 400, "passengers when full"),
    "passenger_mass_kg": ("kg", "float", 0.0, 200.0, "mass per passenger"),
    "rotating_mass_factor": ("-", "float", 0.0, 0.5, "equivalent rotating mass / empty mass"),
    "frontal_area_m2": ("m2", "float", 0.0, 20.0, "frontal area"),
    "drag_coefficient": ("-", "float", 0.0, 2.0, "aerodynamic drag coefficient"),
    "rolling_coefficient": ("-", "float", 0.0, 0.05, "rolling resistance coefficient"),
    "wheel_radius_m": ("m", "float", 0.0, 1.5, "dynamic wheel radius"),
    "gear_ratio": ("-", "float", 0.0, 100.0, "final drive ratio, motor to wheel"),
    "motor_max_torque_nm": ("N m", "float", 0.0, 1e5, "maximum motor torque"),
    "motor_max_power_w": ("W", "float", 0.0, 2e6, "maximum motor power"),
    "regen_max_torque_nm": ("N m", "float", 0.0, 1e5, "maximum generating torque"),
    "regen_max_power_w": ("W", "float", 0.0, 2e6, "maximum generating power"),
    "drivetrain_efficiency": ("-", "float", 0.0, 1.0, "battery-to-wheel efficiency when motoring"),
    "regen_efficiency": ("-", "float", 0.0, 1.0, "wheel-to-battery efficiency when generating"),
    "regen_share": ("-", "float", 0.0, 1.0, "share of braking asked of the motor"),
    "regen_min_speed_mps": ("m/s", "float", 0.0, 20.0, "no regeneration below this speed"),
    "auxiliary_power_w": ("W", "float", 0.0, 1e5, "constant inventory loads (see hvac_reference_ambient_c)"),
    "hvac_reference_ambient_c": ("degC", "float", -60.0, 60.0,
                                 "if given, auxiliary_power_w is a measured total (HVAC included) at this ambient "
                                 "temperature; the HVAC model adds only the departure from it"),
    "hvac_max_thermal_power_w": ("W", "float", 0.0, 2e5, "installed HVAC thermal capacity (0: HVAC off)"),
    "body_ua_w_per_k": ("W/K", "float", 0.0, 1e4, "heat transfer through the body (walls, roof, floor, windows)"),
    "fresh_air_m3_per_h_per_passenger": ("m3/h", "float", 0.0, 200.0, "ventilation's outside air per passenger"),
    "door_air_m3_per_h": ("m3/h", "float", 0.0, 1e4, "outside air exchanged through opened doors at stops, mean"),
    "economiser_air_m3_per_h": ("m3/h", "float", 0.0, 1e5, "extra outside air for free cooling below the cooling set-point"),
    "passenger_heat_w": ("W", "float", 0.0, 300.0, "sensible heat given off by one passenger"),
    "heating_setpoint_c": ("degC", "float", -50.0, 50.0, "cabin air temperature held when heating"),
    "cooling_setpoint_c": ("degC", "float", -50.0, 60.0, "cabin air temperature held when cooling"),
    "heat_pump_carnot_fraction": ("-", "float", 0.0, 1.0, "heat-pump heating COP / Carnot COP (0: no heat pump)"),
    "heat_pump_max_cop": ("-", "float", 0.0, 20.0, "highest heating COP of the heat pump"),
    "heat_pump_min_ambient_c": ("degC", "float", -60.0, 60.0, "no heat pump below this ambient temperature"),
    "heater_efficiency": ("-", "float", 0.0, 1.0, "electric auxiliary heater, heat out / battery energy in"),
    "cooling_cop": ("-", "float", 0.0, 10.0, "air conditioning COP, cooling"),
    "battery_capacity_kwh": ("kWh", "float", 0.0, 2000.0, "nominal battery energy"),
    "battery_voltage_v": ("V", "float", 0.0, 2000.0, "nominal open-circuit voltage (at SOC 0.5)"),
    "ocv_curve": ("-", "str", None, None, "OCV shape: " + ", ".join(OCV_SHAPES)),
    "internal_resistance_ohm": ("Ohm", "float", 0.0, 10.0, "pack internal resistance"),
    "internal_resistance_loss_at_1c": ("-", "float", 0.0, 0.5, "share of power lost in R at 1C (derives R)"),
    "battery_resistance_activation_j_per_mol": ("J/mol", "float", 0.0, 200000.0,
                                                "Arrhenius activation energy of R(T) (0: R does not follow T)"),
    "battery_resistance_reference_c": ("degC", "float", -60.0, 80.0, "pack temperature the internal resistance is given at"),
    "battery_managed_min_c": ("degC", "float", -60.0, 80.0, "thermal management heats the pack up to this"),
    "battery_managed_max_c": ("degC", "float", -60.0, 80.0, "thermal management cools the pack down to this"),
    "max_discharge_c_rate": ("1/h", "float", 0.0, 50.0, "discharge power limit / capacity"),
    "max_charge_c_rate": ("1/h", "float", 0.0, 50.0, "charge power limit / capacity"),
    "charge_efficiency": ("-", "float", 0.0, 1.0, "charger efficiency, grid to DC"),
    "cv_start_soc": ("-", "float", 0.0, 1.0, "start of the CC-CV taper"),
    "soc_min": ("-", "float", 0.0, 1.0, "lowest SOC the battery may reach"),
    "soc_max": ("-", "float", 0.0, 1.0, "highest SOC the battery may reach"),
}

#: Parameters of earlier versions, with what replaced them (the cabin heat balance of ebussim.energy.auxiliary).
_REPLACED = {
    "heating_cop": "the heating COP is a curve now: give heat_pump_carnot_fraction, heat_pump_max_cop and "
                   "heat_pump_min_ambient_c (heater_efficiency below it)",
    "hvac_ua_w_per_k": "give body_ua_w_per_k (the body alone); ventilation (fresh_air_m3_per_h_per_passenger) and "
                       "doors (door_air_m3_per_h) are added to it",
}

#: Parameters a vehicle must end up with (after class defaults); the others are optional.
_OPTIONAL = {"max_load_kg", "internal_resistance_ohm", "chemistry", "length_m", "hvac_reference_ambient_c"}


@dataclass(frozen=True)
class Provenance:
    source: str
    is_default: bool
    file: str


@dataclass(frozen=True)
class Vehicle:
    """One bus type. ``values`` holds typed parameter values; ``provenance`` says where each came from."""

    vehicle_id: str
    values: dict = field(repr=False)
    provenance: dict = field(repr=False)

    def __getattr__(self, name):
        values = object.__getattribute__(self, "values")
        if name in values:
            return values[name]
        raise AttributeError(name)

    @property
    def name(self) -> str:
        return f"{self.values['make']} {self.values['model']}"

    @property
    def full_load_kg(self) -> float:
        if "max_load_kg" in self.values:
            return float(self.values["max_load_kg"])
        return self.values["passenger_capacity"] * self.values["passenger_mass_kg"]

    def mass_kg(self, passengers: float | str | None = None) -> float:
        """Empty mass plus the load: ``None`` the average occupancy
        (:data:`ebussim.load.DEFAULT_OCCUPANCY_SHARE` of the capacity), ``"full"`` fully loaded
        (:attr:`full_load_kg`, the reference's case), a number that many passengers."""
        from ebussim.load import FULL, default_passengers

        if passengers == FULL:
            return self.values["empty_mass_kg"] + self.full_load_kg
        if passengers is None:
            passengers = default_passengers(self.values["passenger_capacity"])
        if not (isinstance(passengers, (int, float)) and math.isfinite(passengers) and passengers >= 0):
            raise VehicleError(f"{self.vehicle_id}: passengers = {passengers!r}: give a number >= 0, 'full' or "
                               "nothing for the average occupancy")
        cap = self.values["passenger_capacity"]
        if passengers > cap:
            raise VehicleError(
                f"{self.vehicle_id}: passengers = {passengers} exceeds the capacity of {cap}; "
                "give at most the capacity or raise passenger_capacity in a vehicle file"
            )
        return self.values["empty_mass_kg"] + passengers * self.values["passenger_mass_kg"]

    @property
    def internal_resistance_ohm(self) -> float:
        if "internal_resistance_ohm" in self.values:
            return float(self.values["internal_resistance_ohm"])
        v = self.values["battery_voltage_v"]
        p_1c = self.values["battery_capacity_kwh"] * 1000.0
        return self.values["internal_resistance_loss_at_1c"] * v * v / p_1c

    def table(self):
        """The vehicle's parameters as a DataFrame: value, unit, source, default flag."""
        import pandas as pd

        rows = []
        for name, value in self.values.items():
            p = self.provenance[name]
            rows.append(
                {"parameter": name, "value": value, "unit": PARAMETERS[name][0], "source": p.source, "is_default": p.is_default}
            )
        return pd.DataFrame(rows)

    def bus_parameters(self, passengers: float | None = None, efficiency_map: EfficiencyMap | None = None) -> BusParameters:
        """Kernel parameters for one bus of this type."""
        return bus_parameters([self], [passengers], efficiency_map=efficiency_map)


#: Density of the air the ventilation moves [kg/m3]: the kernel's air density (dry air, 20 degC, 1013.25 hPa); its
#: change with temperature (about 15 % over -15..35 degC) is left out, so the air-exchange
#: conductance is one number per bus.
_AIR_DENSITY_KG_PER_M3 = AIR_DENSITY_KG_PER_M3


def cabin_hvac(vehicle: "Vehicle", passengers: float | str | None = None) -> dict:
    """The kernel's cabin terms of one bus with ``passengers`` on board (as :meth:`Vehicle.mass_kg`
    reads them: None the average occupancy, ``"full"`` the capacity, or a number).

    ``hvac_ua_w_per_k`` = body UA + rho c_p (fresh air of the passengers + door air) [W/K];
    ``hvac_internal_gain_w`` = passengers x their sensible heat [W]; ``auxiliary_power_w`` = the
    inventory load without HVAC [W]. For a vehicle with ``hvac_reference_ambient_c`` its
    ``auxiliary_power_w`` is a measured total with HVAC at that ambient temperature: the HVAC
    model's power there is taken off, so that the bus draws exactly its measured power at the
    reference and the model adds the departure from it (never less than the base left).
    """
    from ebussim.energy.auxiliary import AIR_HEAT_CAPACITY_J_PER_KG_K, hvac_electric_power_w

    from ebussim.load import passengers_on_board

    v = vehicle.values
    pax = passengers_on_board(passengers, v["passenger_capacity"])
    pax = float(v["passenger_capacity"] if pax is None else pax)
    air_m3ps = (pax * v["fresh_air_m3_per_h_per_passenger"] + v["door_air_m3_per_h"]) / 3600.0
    out = {
        "hvac_ua_w_per_k": v["body_ua_w_per_k"] + _AIR_DENSITY_KG_PER_M3 * AIR_HEAT_CAPACITY_J_PER_KG_K * air_m3ps,
        "hvac_internal_gain_w": pax * v["passenger_heat_w"],
        "hvac_economiser_w_per_k": _AIR_DENSITY_KG_PER_M3 * AIR_HEAT_CAPACITY_J_PER_KG_K * v["economiser_air_m3_per_h"] / 3600.0,
        "auxiliary_power_w": float(v["auxiliary_power_w"]),
    }
    t_ref = v.get("hvac_reference_ambient_c")
    if t_ref is not None:
        at_ref = float(hvac_electric_power_w(
            t_ref, ua_w_per_k=out["hvac_ua_w_per_k"], internal_gain_w=out["hvac_internal_gain_w"],
            economiser_w_per_k=out["hvac_economiser_w_per_k"],
            **{k: v[k] for k in ("heating_setpoint_c", "cooling_setpoint_c", "heat_pump_carnot_fraction",
                                 "heat_pump_max_cop", "heat_pump_min_ambient_c", "heater_efficiency", "cooling_cop")},
            max_thermal_power_w=v["hvac_max_thermal_power_w"]))
        base = out["auxiliary_power_w"] - at_ref
        if base < 0:
            raise VehicleError(
                f"{vehicle.vehicle_id}: the HVAC model draws {at_ref:.0f} W at hvac_reference_ambient_c = {t_ref:g} degC, "
                f"more than the measured auxiliary_power_w = {v['auxiliary_power_w']:g} W it is part of; "
                "check the HVAC parameters or the reference temperature")
        out["auxiliary_power_w"] = base
    return out


def bus_parameters(vehicles, passengers=None, efficiency_map=None) -> BusParameters:
    """Stack vehicles (one per bus) into kernel parameter arrays.

    ``passengers`` is one value per bus (``None``: the average occupancy, ``"full"``: fully
    loaded, a number; see :mod:`ebussim.load`) or ``None`` for the average on all.
    """
    vehicles = list(vehicles)
    if passengers is None:
        passengers = [None] * len(vehicles)
    passengers = list(passengers)
    if len(passengers) != len(vehicles):
        raise VehicleError(f"bus_parameters: {len(passengers)} passenger counts for {len(vehicles)} buses")
    cols: dict[str, list] = {}

    def put(k, x):
        cols.setdefault(k, []).append(x)

    for veh, pax in zip(vehicles, passengers):
        v = veh.values
        cap_as = v["battery_capacity_kwh"] * J_PER_KWH / v["battery_voltage_v"]
        p_1c = v["battery_capacity_kwh"] * 1000.0
        put("mass_kg", veh.mass_kg(pax))
        put("rotating_mass_kg", v["rotating_mass_factor"] * v["empty_mass_kg"])
        for k in (
            "frontal_area_m2", "drag_coefficient", "rolling_coefficient", "wheel_radius_m", "gear_ratio",
            "motor_max_torque_nm", "motor_max_power_w", "regen_max_torque_nm", "regen_max_power_w",
            "drivetrain_efficiency", "regen_efficiency", "regen_share", "regen_min_speed_mps",
            "hvac_max_thermal_power_w", "heating_setpoint_c", "cooling_setpoint_c", "heat_pump_carnot_fraction",
            "heat_pump_max_cop", "heat_pump_min_ambient_c", "heater_efficiency",
            "cooling_cop", "charge_efficiency", "cv_start_soc", "soc_min", "soc_max",
            "battery_resistance_activation_j_per_mol", "battery_resistance_reference_c", "battery_managed_min_c",
            "battery_managed_max_c",
        ):
            put(k, v[k])
        hvac = cabin_hvac(veh, pax)
        put("hvac_ua_w_per_k", hvac["hvac_ua_w_per_k"])
        put("hvac_internal_gain_w", hvac["hvac_internal_gain_w"])
        put("hvac_economiser_w_per_k", hvac["hvac_economiser_w_per_k"])
        put("auxiliary_power_w", hvac["auxiliary_power_w"])
        put("battery_capacity_as", cap_as)
        put("ocv_table_v", ocv_table_v(v["ocv_curve"], v["battery_voltage_v"]))
        put("internal_resistance_ohm", veh.internal_resistance_ohm)
        put("max_discharge_power_w", v["max_discharge_c_rate"] * p_1c)
        put("max_charge_power_w", v["max_charge_c_rate"] * p_1c)
    arrays = {k: np.array(x) for k, x in cols.items()}
    return BusParameters.from_values(n_buses=len(vehicles), efficiency_map=efficiency_map, **arrays)


def _read_rows(path, required):
    path = Path(path)
    if not path.exists():
        raise VehicleError(f"vehicle file {path}: not found; give the path of a CSV with columns {', '.join(required)}")
    text = read_text(path, "vehicle file", VehicleError, f"give a CSV with columns {', '.join(required)}", encoding="utf-8")
    with io.StringIO(text) as fh:
        reader = csv.DictReader(fh)
        cols = reader.fieldnames or []
        missing = [c for c in required if c not in cols]
        if missing:
            raise VehicleError(
                f"vehicle file {path}: missing column(s) {', '.join(missing)}; the header must be {','.join(required)}"
            )
        for lineno, row in enumerate(reader, start=2):
            yield lineno, row


def _parse(path, lineno, name, raw, unit):
    where = f"{path} line {lineno}, parameter {name}"
    if name in _REPLACED:
        raise VehicleError(f"{where}: no longer a parameter; {_REPLACED[name]}")
    if name not in PARAMETERS:
        raise VehicleError(f"{where}: unknown parameter; known parameters: {', '.join(PARAMETERS)}")
    exp_unit, kind, lo, hi, _ = PARAMETERS[name]
    if unit.strip() != exp_unit:
        raise VehicleError(f"{where}: unit {unit!r}, expected {exp_unit!r}; convert the value to {exp_unit}")
    raw = raw.strip()
    if raw in PARAMETERS:  # a reference to another parameter of the same vehicle
        return ("ref", raw)
    if kind == "str":
        if not raw:
            raise VehicleError(f"{where}: empty value")
        if name == "ocv_curve" and raw not in OCV_SHAPES:
            raise VehicleError(f"{where}: {raw!r} is not a known OCV shape; use one of {', '.join(OCV_SHAPES)}")
        return raw
    try:
        val = float(raw)
    except ValueError:
        raise VehicleError(f"{where}: value {raw!r} is not a number") from None
    if not math.isfinite(val) or (lo is not None and val < lo) or (hi is not None and val > hi):
        raise VehicleError(f"{where}: value {val:g} outside the plausible range [{lo:g}, {hi:g}] {exp_unit}")
    if name in ("empty_mass_kg", "battery_capacity_kwh", "battery_voltage_v", "wheel_radius_m", "gear_ratio",
                "motor_max_torque_nm", "motor_max_power_w", "drivetrain_efficiency", "heat_pump_max_cop", "cooling_cop",
                "charge_efficiency") and val <= 0:
        raise VehicleError(f"{where}: value {val:g} must be > 0")
    if kind == "int":
        if val != int(val):
            raise VehicleError(f"{where}: value {val:g} must be a whole number")
        return int(val)
    return val


class Catalogue:
    """All known vehicles, keyed by id."""

    def __init__(self, vehicles: dict[str, Vehicle]):
        self._vehicles = dict(vehicles)

    def __contains__(self, vehicle_id):
        return vehicle_id in self._vehicles

    def __iter__(self):
        return iter(self._vehicles.values())

    def __len__(self):
        return len(self._vehicles)

    @property
    def ids(self) -> list[str]:
        return list(self._vehicles)

    def get(self, vehicle_id: str) -> Vehicle:
        try:
            return self._vehicles[vehicle_id]
        except KeyError:
            import difflib

            close = difflib.get_close_matches(vehicle_id, self._vehicles, n=3)
            hint = f" Did you mean {', '.join(close)}?" if close else ""
            raise VehicleError(
                f"unknown vehicle {vehicle_id!r}.{hint} Known vehicles: {', '.join(self._vehicles)} "
                "(`ebussim vehicles` lists them; add your own with --vehicle-file)"
            ) from None

    def summary(self):
        """One row per vehicle: the headline parameters and how many values are class defaults."""
        import pandas as pd

        rows = []
        for v in self:
            rows.append(
                {
                    "vehicle": v.vehicle_id,
                    "name": v.name,
                    "empty_mass_kg": v.values["empty_mass_kg"],
                    "full_load_kg": v.full_load_kg,
                    "motor_max_power_kw": v.values["motor_max_power_w"] / 1000.0,
                    "battery_kwh": v.values["battery_capacity_kwh"],
                    "defaults": sum(p.is_default for p in v.provenance.values()),
                    "sourced": sum(not p.is_default for p in v.provenance.values()),
                }
            )
        return pd.DataFrame(rows)


def _packaged(name) -> Path:
    return PACKAGE_DATA / name


def load_catalogue(extra_files=()) -> Catalogue:
    """The shipped catalogue plus any user vehicle files (same CSV format)."""
    defaults: dict[str, dict[str, tuple]] = {}
    p = _packaged("class_defaults.csv")
    for lineno, row in _read_rows(p, ["size_class", "parameter", "value", "unit", "source"]):
        val = _parse(p, lineno, row["parameter"], row["value"], row["unit"])
        defaults.setdefault(row["size_class"], {})[row["parameter"]] = (val, row["source"], str(p))

    given: dict[str, dict[str, tuple]] = {}
    files = [_packaged("vehicles.csv")] + [Path(f) for f in extra_files]
    for path in files:
        for lineno, row in _read_rows(path, ["vehicle", "parameter", "value", "unit", "source"]):
            vid = row["vehicle"].strip()
            if not vid:
                raise VehicleError(f"{path} line {lineno}: empty vehicle id")
            if not (row.get("source") or "").strip():
                raise VehicleError(
                    f"{path} line {lineno}, vehicle {vid}, parameter {row['parameter']}: empty source; "
                    "say where the value comes from (a datasheet, a measurement, 'assumption')"
                )
            val = _parse(path, lineno, row["parameter"], row["value"], row["unit"])
            given.setdefault(vid, {})[row["parameter"]] = (val, row["source"], str(path))

    vehicles = {}
    for vid, params in given.items():
        size = params.get("size_class", ("12m",))[0]
        if size not in defaults:
            raise VehicleError(f"vehicle {vid}: size_class {size!r} has no class defaults; known: {', '.join(defaults)}")
        merged = {k: (v, s, f, False) for k, (v, s, f) in params.items()}
        for k, (v, s, f) in defaults[size].items():
            if k not in merged:
                merged[k] = (v, s, f, True)
        if "size_class" not in params:
            merged["size_class"] = ("12m", "no size_class given: 12m assumed", "", True)
        # Resolve references such as regen_max_power_w = motor_max_power_w.
        for k, (v, s, f, d) in list(merged.items()):
            if isinstance(v, tuple) and v[0] == "ref":
                target = merged.get(v[1])
                if target is None or isinstance(target[0], tuple):
                    raise VehicleError(f"vehicle {vid}: {k} refers to {v[1]}, which has no value")
                merged[k] = (target[0], f"{s} (= {v[1]})", f, d)
        missing = [k for k in PARAMETERS if k not in merged and k not in _OPTIONAL]
        if missing:
            raise VehicleError(f"vehicle {vid}: no value and no class default for {', '.join(missing)}")
        if merged["soc_min"][0] >= merged["soc_max"][0]:
            raise VehicleError(f"vehicle {vid}: soc_min {merged['soc_min'][0]} must be below soc_max {merged['soc_max'][0]}")
        values = {k: m[0] for k, m in merged.items()}
        prov = {k: Provenance(m[1], m[3], m[2]) for k, m in merged.items()}
        vehicles[vid] = Vehicle(vid, values, prov)
    return Catalogue(vehicles)


def get_vehicle(vehicle_id: str, extra_files=()) -> Vehicle:
    """Look up one vehicle of the catalogue (plus user files)."""
    return load_catalogue(extra_files).get(vehicle_id)
