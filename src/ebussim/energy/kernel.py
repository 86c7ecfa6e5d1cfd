"""The vectorised energy kernel: one call advances N buses by one time step.

Two stages, both pure numpy:

* :func:`demand` (elementwise, so it takes arrays of shape (N,) for one step or (T, N) for a
  whole trace): road-load forces, wheel power, drivetrain limits and efficiency,
  regenerative braking, auxiliaries.
* :func:`ebussim.energy.battery.battery_step` (sequential in time): equivalent circuit, SOC,
  C-rate limits, charging.

:func:`step` chains them for one step (the path a traffic simulation calls every step);
:func:`run_trace` evaluates the first stage for a whole known trace at once and loops only
the battery. A test checks that both give the same numbers. :func:`run_trace` runs the compiled
twin of this module (:mod:`ebussim.energy.compiled`, numba) when it is available, chosen by
``EBUSSIM_KERNEL`` (:func:`kernel_name`); this numpy code is its reference.

Time discretisation: a step goes from speed ``v0`` to ``v1`` in ``dt`` with constant
acceleration ``a = (v1 - v0)/dt``. The inertial power uses the step-mean speed, so the kinetic
energy change is exact; the resistances are evaluated at the step-mean speed (midpoint rule)
or, with ``resistance_speed="end"``, at ``v1`` as SUMO's Energy model does (Euler).
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass, field, fields
from typing import Literal

import numpy as np

from ebussim.constants import AIR_DENSITY_KG_PER_M3, GRAVITY_MPS2
from ebussim.energy.auxiliary import auxiliary_power_w
from ebussim.energy.battery import (
    BatteryConstants,
    BatteryStep,
    battery_advance,
    battery_constants,
    battery_soc_path,
    battery_temperature_c,
    resistance_temperature_factor,
    soc_floor_is_zero,
)
from ebussim.energy.drivetrain import DriveConstants, EfficiencyMap, drive, drive_constants, limits_shared
from ebussim.energy.forces import RoadLoadConstants, road_load, road_load_constants
from ebussim.errors import ParameterError

# (lower, upper, lower inclusive, upper inclusive) bounds of each per-bus parameter.
_BOUNDS = {
    "mass_kg": (0.0, np.inf, False, False),
    "rotating_mass_kg": (0.0, np.inf, True, False),
    "frontal_area_m2": (0.0, np.inf, True, False),
    "drag_coefficient": (0.0, np.inf, True, False),
    "rolling_coefficient": (0.0, 1.0, True, True),
    "wheel_radius_m": (0.0, np.inf, False, False),
    "gear_ratio": (0.0, np.inf, False, False),
    "motor_max_torque_nm": (0.0, np.inf, False, True),
    "motor_max_power_w": (0.0, np.inf, False, True),
    "regen_max_torque_nm": (0.0, np.inf, True, True),
    "regen_max_power_w": (0.0, np.inf, True, True),
    "drivetrain_efficiency": (0.0, 1.0, False, True),
    "regen_efficiency": (0.0, 1.0, True, True),
    "regen_share": (0.0, 1.0, True, True),
    "regen_min_speed_mps": (0.0, np.inf, True, False),
    "auxiliary_power_w": (0.0, np.inf, True, False),
    "hvac_ua_w_per_k": (0.0, np.inf, True, False),
    "hvac_internal_gain_w": (0.0, np.inf, True, False),
    "hvac_economiser_w_per_k": (0.0, np.inf, True, False),
    "heating_setpoint_c": (-np.inf, np.inf, False, False),
    "cooling_setpoint_c": (-np.inf, np.inf, False, False),
    "hvac_max_thermal_power_w": (0.0, np.inf, True, False),
    "heat_pump_carnot_fraction": (0.0, 1.0, True, True),
    "heat_pump_max_cop": (0.0, np.inf, False, False),
    "heat_pump_min_ambient_c": (-np.inf, np.inf, False, False),
    "heater_efficiency": (0.0, 1.0, False, True),
    "cooling_cop": (0.0, np.inf, False, False),
    "battery_capacity_as": (0.0, np.inf, False, False),
    "internal_resistance_ohm": (0.0, np.inf, True, False),
    "max_discharge_power_w": (0.0, np.inf, False, True),
    "max_charge_power_w": (0.0, np.inf, True, True),
    "charge_efficiency": (0.0, 1.0, False, True),
    "cv_start_soc": (0.0, np.inf, True, False),
    "soc_min": (0.0, 1.0, True, True),
    "soc_max": (0.0, 1.0, True, True),
    "battery_resistance_activation_j_per_mol": (0.0, np.inf, True, False),
    "battery_resistance_reference_c": (-100.0, 100.0, True, True),
    "battery_managed_min_c": (-100.0, 100.0, True, True),
    "battery_managed_max_c": (-100.0, 100.0, True, True),
}

#: Per-bus parameters :meth:`BusParameters.from_values` fills when they are not given: the
#: resistance's temperature dependence switched off (a hand-built fleet keeps a constant R).
_OPTIONAL_VALUES = {
    "battery_resistance_activation_j_per_mol": 0.0,
    "battery_resistance_reference_c": 20.0,
    "battery_managed_min_c": 20.0,
    "battery_managed_max_c": 40.0,
}


@dataclass(frozen=True)
class BusParameters:
    """Per-bus parameters as arrays of shape (N,). Build with :meth:`from_values`.

    Names carry their unit. ``ocv_table_v`` has shape (N, K) on a uniform SOC grid 0..1.

    Immutable, arrays included: the kernel derives per-bus constants from it once (cached on
    the instance) instead of on every step, so every array is the instance's own read-only
    copy and an in-place edit (``p.mass_kg[0] *= 2``) raises numpy's ``ValueError:
    assignment destination is read-only`` instead of going unseen by the cache. To change a
    value build a new one (``dataclasses.replace(p, mass_kg=...)``, :meth:`select`,
    :meth:`from_values`): a new instance starts with no cached constants (a :meth:`select`ion
    takes its buses' rows of the ones derived already).
    """

    mass_kg: np.ndarray
    rotating_mass_kg: np.ndarray
    frontal_area_m2: np.ndarray
    drag_coefficient: np.ndarray
    rolling_coefficient: np.ndarray
    wheel_radius_m: np.ndarray
    gear_ratio: np.ndarray
    motor_max_torque_nm: np.ndarray
    motor_max_power_w: np.ndarray
    regen_max_torque_nm: np.ndarray
    regen_max_power_w: np.ndarray
    drivetrain_efficiency: np.ndarray
    regen_efficiency: np.ndarray
    regen_share: np.ndarray
    regen_min_speed_mps: np.ndarray
    auxiliary_power_w: np.ndarray
    hvac_ua_w_per_k: np.ndarray
    hvac_internal_gain_w: np.ndarray
    hvac_economiser_w_per_k: np.ndarray
    heating_setpoint_c: np.ndarray
    cooling_setpoint_c: np.ndarray
    hvac_max_thermal_power_w: np.ndarray
    heat_pump_carnot_fraction: np.ndarray
    heat_pump_max_cop: np.ndarray
    heat_pump_min_ambient_c: np.ndarray
    heater_efficiency: np.ndarray
    cooling_cop: np.ndarray
    battery_capacity_as: np.ndarray
    ocv_table_v: np.ndarray
    internal_resistance_ohm: np.ndarray
    max_discharge_power_w: np.ndarray
    max_charge_power_w: np.ndarray
    charge_efficiency: np.ndarray
    cv_start_soc: np.ndarray
    soc_min: np.ndarray
    soc_max: np.ndarray
    battery_resistance_activation_j_per_mol: np.ndarray  # Arrhenius R(T), 0: R does not follow T
    battery_resistance_reference_c: np.ndarray  # pack temperature internal_resistance_ohm is given at
    battery_managed_min_c: np.ndarray  # thermal management band the pack temperature is held in
    battery_managed_max_c: np.ndarray
    efficiency_map: EfficiencyMap | None = field(default=None)

    def __post_init__(self):
        # Own read-only copies: the caller's arrays (or views of them) cannot change the set
        # behind the kernel's cached constants.
        for f in fields(self):
            if f.name == "efficiency_map":
                continue
            arr = np.array(getattr(self, f.name), dtype=float)
            arr.setflags(write=False)
            object.__setattr__(self, f.name, arr)

    def __reduce__(self):
        # Through __init__ on unpickling (the simulation child gets its parameters pickled), so
        # the arrays are read-only there too and no cached constants travel along.
        return (type(self), tuple(getattr(self, f.name) for f in fields(self)))

    @property
    def n_buses(self) -> int:
        return int(self.mass_kg.shape[0])

    @classmethod
    def from_values(cls, n_buses: int | None = None, efficiency_map: EfficiencyMap | None = None, **values):
        """Broadcast scalars or per-bus sequences to arrays of length ``n_buses`` and validate them.

        Raises
        ------
        ParameterError
            naming the parameter, the bus index and the value when one is missing, NaN or out
            of range.
        """
        names = [f.name for f in fields(cls) if f.name != "efficiency_map"]
        values = {**_OPTIONAL_VALUES, **values}
        missing = [n for n in names if n not in values]
        unknown = [k for k in values if k not in names]
        if missing:
            raise ParameterError(f"BusParameters: missing {', '.join(missing)}")
        if unknown:
            raise ParameterError(f"BusParameters: unknown parameter(s) {', '.join(unknown)}; known: {', '.join(names)}")
        if n_buses is None:
            sizes = [np.size(values[n]) for n in names if n != "ocv_table_v" and np.ndim(values[n]) > 0]
            n_buses = max(sizes) if sizes else 1
        arrays = {}
        for name in names:
            raw = np.asarray(values[name], dtype=float)
            if name == "ocv_table_v":
                if raw.ndim == 1:
                    raw = np.broadcast_to(raw, (n_buses, raw.shape[0]))
                if raw.ndim != 2 or raw.shape[0] != n_buses or raw.shape[1] < 2:
                    raise ParameterError(
                        f"BusParameters.ocv_table_v: shape {raw.shape}, expected ({n_buses}, K>=2) on a uniform SOC grid"
                    )
                if not np.all(np.isfinite(raw)) or np.any(raw <= 0):
                    raise ParameterError("BusParameters.ocv_table_v: voltages must be finite and > 0 V")
                arrays[name] = np.ascontiguousarray(raw)
                continue
            try:
                arr = np.broadcast_to(raw, (n_buses,)).copy()
            except ValueError:
                raise ParameterError(
                    f"BusParameters.{name}: {raw.size} values given for {n_buses} buses; give one value or one per bus"
                ) from None
            lo, hi, lo_inc, hi_inc = _BOUNDS[name]
            ok = ~np.isnan(arr)
            ok &= (arr >= lo) if lo_inc else (arr > lo)
            ok &= (arr <= hi) if hi_inc else (arr < hi)
            if not np.all(ok):
                i = int(np.flatnonzero(~ok)[0])
                lo_s = ("[" if lo_inc else "(") + f"{lo:g}, {hi:g}" + ("]" if hi_inc else ")")
                raise ParameterError(f"BusParameters.{name}[{i}] = {float(arr[i])!r}: must be in {lo_s}")
            arrays[name] = arr
        if np.any(arrays["soc_min"] >= arrays["soc_max"]):
            i = int(np.flatnonzero(arrays["soc_min"] >= arrays["soc_max"])[0])
            raise ParameterError(
                f"BusParameters: soc_min[{i}] = {arrays['soc_min'][i]} must be below soc_max[{i}] = {arrays['soc_max'][i]}"
            )
        low, high = arrays["battery_managed_min_c"], arrays["battery_managed_max_c"]
        if np.any(low > high):
            i = int(np.flatnonzero(low > high)[0])
            raise ParameterError(
                f"BusParameters: battery_managed_min_c[{i}] = {low[i]} degC is above battery_managed_max_c[{i}] = "
                f"{high[i]} degC; give the thermal management band low to high"
            )
        return cls(efficiency_map=efficiency_map, **arrays)

    def select(self, index) -> "BusParameters":
        """Parameters of a subset of buses (index array or boolean mask).

        The kernel's per-bus constants already derived for these parameters come along, taken for
        the subset (:meth:`_Derived.take`: the same numbers its own derivation gives), so a subset
        costs no new derivation: the energy plugin selects the buses on the road at every change of
        that set (about 250 us a derivation for 20 buses, every 15 steps on Bologna)."""
        kw = {f.name: getattr(self, f.name)[index] for f in fields(self) if f.name != "efficiency_map"}
        sub = BusParameters(efficiency_map=self.efficiency_map, **kw)
        cache = self.__dict__.get("_derived_cache")
        if cache:
            rows = np.arange(self.n_buses)[index]  # a mask as the indices it selects
            object.__setattr__(sub, "_derived_cache", {key: d.take(rows, sub) for key, d in cache.items()})
        return sub


@dataclass(frozen=True)
class KernelOptions:
    """Modelling choices of the kernel (not vehicle data).

    resistance_speed : "mean" (midpoint rule, default) or "end" (SUMO's Euler update).
    speed_dependent_rolling : use eq. 1.2 instead of the constant rolling coefficient.
    charging : "linear" (eq. 1.12) or "cccv" (taper above ``cv_start_soc``).
    unlimited_powertrain : ignore motor torque/power limits and regen limits (verification).
    """

    resistance_speed: Literal["mean", "end"] = "mean"
    speed_dependent_rolling: bool = False
    charging: Literal["linear", "cccv"] = "cccv"
    unlimited_powertrain: bool = False
    air_density_kg_per_m3: float = AIR_DENSITY_KG_PER_M3
    gravity_mps2: float = GRAVITY_MPS2

    def __post_init__(self):
        if self.resistance_speed not in ("mean", "end"):
            raise ParameterError(f"KernelOptions.resistance_speed = {self.resistance_speed!r}: use 'mean' or 'end'")
        if self.charging not in ("linear", "cccv"):
            raise ParameterError(f"KernelOptions.charging = {self.charging!r}: use 'linear' or 'cccv'")
        if not self.air_density_kg_per_m3 > 0:
            raise ParameterError(f"KernelOptions.air_density_kg_per_m3 = {self.air_density_kg_per_m3}: must be > 0")


class _Derived:
    """Per-bus constants derived from a :class:`BusParameters` for one set of options.

    Computed once and cached on the instance: the per-step path would otherwise redo these
    products (and the argument handling around them) for every bus on every step.
    """

    __slots__ = ("road", "drive", "battery", "aux_last", "r_factor_last", "r_follows_t", "block")

    def __init__(self, params: "BusParameters", options: "KernelOptions"):
        p = params
        self.road: RoadLoadConstants = road_load_constants(
            mass_kg=p.mass_kg,
            rotating_mass_kg=p.rotating_mass_kg,
            drag_coefficient=p.drag_coefficient,
            frontal_area_m2=p.frontal_area_m2,
            rolling_coefficient=p.rolling_coefficient,
            air_density_kg_per_m3=options.air_density_kg_per_m3,
            gravity_mps2=options.gravity_mps2,
        )
        self.drive: DriveConstants = drive_constants(
            gear_ratio=p.gear_ratio,
            wheel_radius_m=p.wheel_radius_m,
            motor_max_torque_nm=p.motor_max_torque_nm,
            motor_max_power_w=p.motor_max_power_w,
            regen_max_torque_nm=p.regen_max_torque_nm,
            regen_max_power_w=p.regen_max_power_w,
            drivetrain_efficiency=p.drivetrain_efficiency,
            regen_efficiency=p.regen_efficiency,
            regen_share=p.regen_share,
            regen_min_speed_mps=p.regen_min_speed_mps,
        )
        self.battery: BatteryConstants = battery_constants(
            capacity_as=p.battery_capacity_as,
            ocv_table_v=p.ocv_table_v,
            internal_resistance_ohm=p.internal_resistance_ohm,
            max_discharge_power_w=p.max_discharge_power_w,
            max_charge_power_w=p.max_charge_power_w,
            cv_start_soc=p.cv_start_soc if options.charging == "cccv" else p.soc_max,
            soc_min=p.soc_min,
            soc_max=p.soc_max,
        )
        self.aux_last = None  # (ambient_c, auxiliary power) of the last scalar ambient temperature
        self.r_factor_last = None  # (ambient_c, resistance factor or None) of the last scalar ambient temperature
        self.r_follows_t = _follows_temperature(p)
        self.block = None  # the compiled kernel's (rows, N) array of these constants, built on its first use

    def take(self, rows, params: "BusParameters") -> "_Derived":
        """These constants for the buses ``rows`` (indices) of the fleet; ``params`` is that subset.

        Every constant is per bus, so taking its entries gives the subset's own derivation, bit for bit
        (``tests/test_kernel_subset.py``), except the OCV table: the subset keeps the fleet's table
        (all rows in one array) with its buses' row offsets, so the same voltages are looked up, and
        where only some of the fleet's curves are flat it looks up the subset's flat ones too (lo + 0 f
        = lo exactly). The flags that say something of all buses are derived afresh from the subset."""
        pick = lambda x: x[rows] if np.ndim(x) else x  # noqa: E731
        d = object.__new__(type(self))
        d.road = type(self.road)(*map(pick, self.road))
        drive = type(self.drive)(*map(pick, self.drive))
        d.drive = drive._replace(shared_limits=limits_shared(
            regen_max_torque_nm=drive.regen_max_torque_nm, motor_max_torque_nm=drive.motor_max_torque_nm,
            regen_max_power_w=drive.regen_max_power_w, motor_max_power_w=drive.motor_max_power_w))
        b = self.battery
        ocv = b.ocv._replace(row_offset=pick(b.ocv.row_offset),
                             constant_v=None if b.ocv.constant_v is None else b.ocv.constant_v[rows])
        soc_min = pick(b.soc_min)
        d.battery = b._replace(
            ocv=ocv, half_ocv_v=None if b.half_ocv_v is None else b.half_ocv_v[rows],
            **{k: pick(getattr(b, k)) for k in ("capacity_as", "internal_resistance_ohm", "inverse_r",
                                                "max_discharge_power_w", "max_charge_power_w", "charge_limit_per_soc",
                                                "soc_max")},
            soc_min=soc_min, soc_min_is_zero=soc_floor_is_zero(soc_min), per_dt=[None])
        d.aux_last = None if self.aux_last is None else (self.aux_last[0], _read_only(pick(self.aux_last[1])))
        d.r_follows_t = _follows_temperature(params)
        d.r_factor_last = None
        if d.r_follows_t and self.r_factor_last is not None:
            f = self.r_factor_last[1]
            f = None if f is None or np.all(f[rows] == 1.0) else _read_only(f[rows])
            d.r_factor_last = (self.r_factor_last[0], f)
        d.block = None if self.block is None else self.block[:, rows]
        return d


def _follows_temperature(params) -> bool:
    """Some bus's pack resistance follows its temperature (:attr:`_Derived.r_follows_t`)."""
    return bool(np.any(params.battery_resistance_activation_j_per_mol > 0))


def _read_only(a):
    """``a`` as an array nobody may change (it is handed out on every step)."""
    a = np.asarray(a)
    if type(a) is np.ndarray:
        a.flags.writeable = False
    return a


def _derived(params: BusParameters, options: KernelOptions) -> _Derived:
    cache = params.__dict__.get("_derived_cache")
    if cache is None:
        cache = {}
        object.__setattr__(params, "_derived_cache", cache)  # frozen dataclass: not a field
    key = (options.air_density_kg_per_m3, options.gravity_mps2, options.charging)
    d = cache.get(key)
    if d is None:
        d = cache[key] = _Derived(params, options)
    return d


def _auxiliary(params: BusParameters, d: _Derived, ambient_c):
    """Auxiliary power per bus; (read-only, cached) when the ambient temperature is one number."""
    scalar = isinstance(ambient_c, (float, int))
    if scalar and d.aux_last is not None and d.aux_last[0] == ambient_c:
        return d.aux_last[1]
    aux = auxiliary_power_w(ambient_c, base_power_w=params.auxiliary_power_w, **hvac_keywords(params))
    if scalar and type(aux) is np.ndarray:
        aux.flags.writeable = False  # handed out on every step: nobody may change it
        d.aux_last = (ambient_c, aux)
    return aux


def _resistance_factor(params: BusParameters, d: _Derived, ambient_c):
    """R(T)/R of each bus's pack at the ambient temperature (:func:`battery_temperature_c`,
    :func:`resistance_temperature_factor`), or None where it is 1 for every bus (then the
    battery runs on its constants' own arrays, bit for bit as without temperature)."""
    if not d.r_follows_t:
        return None
    scalar = isinstance(ambient_c, (float, int))
    if scalar and d.r_factor_last is not None and d.r_factor_last[0] == ambient_c:
        return d.r_factor_last[1]
    t = battery_temperature_c(ambient_c, min_c=params.battery_managed_min_c, max_c=params.battery_managed_max_c)
    f = resistance_temperature_factor(t, activation_energy_j_per_mol=params.battery_resistance_activation_j_per_mol,
                                      reference_c=params.battery_resistance_reference_c)
    if np.all(f == 1.0):
        f = None
    elif scalar:
        f.flags.writeable = False  # handed out on every step
    if scalar:
        d.r_factor_last = (ambient_c, f)
    return f


def hvac_keywords(params) -> dict:
    """The HVAC parameters of ``params`` (a :class:`BusParameters` or a dict of its fields) as the
    keywords of :func:`ebussim.energy.auxiliary.hvac_electric_power_w`."""
    g = params.get if isinstance(params, dict) else lambda k: getattr(params, k)
    return {
        "ua_w_per_k": g("hvac_ua_w_per_k"),
        "internal_gain_w": g("hvac_internal_gain_w"),
        "heating_setpoint_c": g("heating_setpoint_c"),
        "cooling_setpoint_c": g("cooling_setpoint_c"),
        "economiser_w_per_k": g("hvac_economiser_w_per_k"),
        "max_thermal_power_w": g("hvac_max_thermal_power_w"),
        "heat_pump_carnot_fraction": g("heat_pump_carnot_fraction"),
        "heat_pump_max_cop": g("heat_pump_max_cop"),
        "heat_pump_min_ambient_c": g("heat_pump_min_ambient_c"),
        "heater_efficiency": g("heater_efficiency"),
        "cooling_cop": g("cooling_cop"),
    }


_HALF = np.array(0.5)  # 0-d array operand: cheaper for numpy than converting a Python float
_HALF.flags.writeable = False


def demand(
    params: BusParameters,
    speed_start_mps,
    speed_end_mps,
    dt_s,
    slope_rad=0.0,
    headwind_mps=0.0,
    ambient_c=20.0,
    options: KernelOptions = KernelOptions(),
) -> dict:
    """Everything up to the battery terminals, elementwise over buses (and time).

    Returns a dict of arrays: forces [N], wheel power [W], motor speed [rad/s] and torque
    [N m], traction/regen/friction powers [W], auxiliary power [W], speeds [m/s] and
    acceleration [m/s^2].
    """
    d = _derived(params, options)
    v0 = np.asarray(speed_start_mps, dtype=float)
    v1 = np.asarray(speed_end_mps, dtype=float)
    accel = (v1 - v0) / dt_s
    v_mean = _HALF * (v0 + v1)
    v_res = np.asarray(v_mean if options.resistance_speed == "mean" else v1)
    f = road_load(v_res, accel, slope_rad, headwind_mps, d.road, options.speed_dependent_rolling)
    wheel_power = f.inertial_n * v_mean + (f.grade_n + f.rolling_n + f.aero_n) * v_res
    dr = drive(
        np.asarray(wheel_power), np.asarray(v_mean), d.drive, params.efficiency_map, options.unlimited_powertrain,
        with_efficiency=False,
    )
    aux = _auxiliary(params, d, ambient_c)
    shape = wheel_power.shape
    if not (aux.shape == shape and not aux.flags.writeable):
        aux = np.broadcast_to(aux, shape)  # a read-only view, as the cached array is
    return {
        "speed_mps": v_mean,
        "accel_mps2": accel,
        "inertial_force_n": f.inertial_n,
        "grade_force_n": f.grade_n,
        "rolling_force_n": f.rolling_n,
        "aero_force_n": f.aero_n,
        "wheel_power_w": wheel_power,
        "motor_speed_radps": dr.motor_speed_radps,
        "motor_torque_nm": dr.motor_torque_nm,
        "traction_power_w": dr.traction_power_w,
        "traction_shortfall_w": dr.traction_shortfall_w,
        "regen_mech_power_w": dr.regen_mech_power_w,
        "friction_brake_power_w": dr.friction_brake_power_w,
        "traction_electric_w": dr.traction_electric_w,
        "regen_electric_w": dr.regen_electric_w,
        "auxiliary_power_w": aux,
    }


def _battery(params: BusParameters, soc, dem, charger_power_w, dt_s, options: KernelOptions, ambient_c=20.0) -> BatteryStep:
    charger_dc = np.asarray(charger_power_w, dtype=float) * params.charge_efficiency
    d = _derived(params, options)
    return battery_advance(
        soc,
        dem["traction_electric_w"] + dem["auxiliary_power_w"],
        dem["regen_electric_w"],
        charger_dc,
        dt_s,
        d.battery,
        _resistance_factor(params, d, ambient_c),
    )


def step(
    params: BusParameters,
    soc,
    speed_start_mps,
    speed_end_mps,
    dt_s,
    slope_rad=0.0,
    headwind_mps=0.0,
    ambient_c=20.0,
    charger_power_w=0.0,
    options: KernelOptions = KernelOptions(),
) -> dict:
    """Advance N buses by one step; returns :func:`demand`'s dict plus the battery quantities.

    ``soc`` is not modified; the new SOC is ``result["soc"]``. ``charger_power_w`` is the
    grid-side power a charger offers to each bus (0 when not plugged in).
    """
    dem = demand(params, speed_start_mps, speed_end_mps, dt_s, slope_rad, headwind_mps, ambient_c, options)
    b = _battery(params, soc, dem, charger_power_w, dt_s, options, ambient_c)
    dem.update(zip(b._fields, b))
    return dem


def run_trace(
    params: BusParameters,
    speed_mps,
    dt_s,
    slope_rad=0.0,
    headwind_mps=0.0,
    ambient_c=20.0,
    charger_power_w=0.0,
    soc_start=1.0,
    options: KernelOptions = KernelOptions(),
) -> dict:
    """Whole traces at once: ``speed_mps`` has shape (T+1, N) at the sample points.

    The other inputs broadcast to (T, N) (values per step) and ``dt_s`` to (T,) or (T, N).
    Returns a dict of (T, N) arrays; ``soc`` is the SOC at the end of each step.
    """
    v = np.asarray(speed_mps, dtype=float)
    if v.ndim == 1:
        v = v[:, None]
    n_steps = v.shape[0] - 1
    n = params.n_buses
    dt = np.asarray(dt_s, dtype=float)
    if dt.ndim == 1:
        dt = dt[:, None]
    compiled = _compiled_soc_path(n_steps, n)
    if params.efficiency_map is None and compiled is not None:
        return _run_trace_compiled(params, v, dt, slope_rad, headwind_mps, ambient_c, charger_power_w, soc_start, options)
    dem = demand(params, v[:-1], v[1:], dt, slope_rad, headwind_mps, ambient_c, options)
    shape = (n_steps, n)
    # Own, writeable (T, N) arrays; broadcast (and copy) only what is not one already
    # (per-bus constants, scalar inputs).
    dem = {k: a if (a.shape == shape and a.flags.writeable) else np.array(np.broadcast_to(a, shape)) for k, a in dem.items()}
    dt = np.broadcast_to(dt, shape)
    charger = np.broadcast_to(np.asarray(charger_power_w, dtype=float), shape)
    d = _derived(params, options)
    battery = d.battery
    r_factor = _resistance_factor(params, d, ambient_c)  # (N,) or, for a profile, (T, N); None: 1
    charger_dc = charger * params.charge_efficiency
    load = dem["traction_electric_w"] + dem["auxiliary_power_w"]
    regen = dem["regen_electric_w"]
    soc0 = np.broadcast_to(np.asarray(soc_start, dtype=float), (n,))
    # Only the SOC recursion needs the time loop; the rest follows from the SOC path at once.
    request = load - regen - charger_dc
    if compiled is None:
        soc_path, _ = battery_soc_path(soc0, request, dt, battery, r_factor)
    else:
        # the same recursion compiled (ebussim.energy.compiled); the divisions as battery_soc_path does them
        capacity = np.broadcast_to(battery.capacity_as, shape)
        soc_path, _ = compiled(soc0, request, capacity / dt, dt / capacity, battery, r_factor)
    out = battery_advance(soc_path, load, regen, charger_dc, dt, battery, r_factor)._asdict()
    dem.update(out)
    return dem


def _run_trace_compiled(params, v, dt, slope_rad, headwind_mps, ambient_c, charger_power_w, soc_start, options):
    """:func:`run_trace` through the fused compiled kernel (:mod:`ebussim.energy.compiled`): the
    same operations per step and bus as the numpy path, in one pass (no efficiency map)."""
    from ebussim.energy import compiled

    n = params.n_buses
    if v.shape[1] != n:
        raise ParameterError(f"run_trace: speed_mps has {v.shape[1]} column(s) for {n} bus(es); give one column per bus")
    d = _derived(params, options)
    if d.block is None:
        d.block = compiled.bus_block(d.road, d.drive, d.battery, params.charge_efficiency)
    return compiled.run_trace(
        v, dt, slope_rad, headwind_mps, _auxiliary(params, d, ambient_c), charger_power_w,
        _resistance_factor(params, d, ambient_c), soc_start, d.block, d.battery.ocv,
        resistance_at_end=options.resistance_speed == "end", speed_dependent_rolling=options.speed_dependent_rolling,
        unlimited=options.unlimited_powertrain, shared_limits=d.drive.shared_limits,
    )


#: Implementations of the SOC recursion :func:`run_trace` can run (``EBUSSIM_KERNEL``).
KERNELS = ("compiled", "numpy")
_COMPILED = {}  # "module": ebussim.energy.compiled's soc_path, or None when numba does not import; "warned"


#: Unset EBUSSIM_KERNEL, a single bus's trace shorter than this runs the numpy twin until the
#: compiled module is loaded: numba's import and cache load cost about 0.5 s once a process,
#: while the numpy twin solves one bus's SOC path mostly in chunks (battery._soc_path_one_bus).
#: Measured, run_trace of one bus on MANHATTAN laps from a fresh process, numpy / compiled:
#: 200,000 steps 0.25 / 0.60 s, 400,000 0.31 / 0.71 s, 600,000 0.83 / 1.03 s (0.86 / 0.77 s
#: with the LFP curve of byd_k9). The figure is chosen from those, not tuned.
ONE_BUS_NUMPY_STEPS = 500_000


def kernel_name(n_steps: int | None = None, n_buses: int | None = None) -> str:
    """The kernel :func:`run_trace` runs (for a trace of ``n_steps`` x ``n_buses``, if given):
    ``EBUSSIM_KERNEL`` = ``compiled`` or ``numpy``.

    Unset, it is ``compiled`` when numba imports and ``numpy`` otherwise, silently, except that a
    single bus's trace of fewer than :data:`ONE_BUS_NUMPY_STEPS` steps runs numpy until the
    compiled module is loaded (numba's start would cost more than it saves: ``ebussim cycle``).
    Asked for ``compiled`` without numba, it is ``numpy`` with a warning (once a process). Both
    give the same numbers (a test compares them to 1e-9); ``numpy`` is the reference,
    :func:`ebussim.energy.battery.battery_soc_path`.

    Raises
    ------
    ParameterError
        for any other value of ``EBUSSIM_KERNEL``.
    """
    return "numpy" if _compiled_soc_path(n_steps, n_buses) is None else "compiled"


def _compiled_soc_path(n_steps=None, n_buses=None):
    asked = os.environ.get("EBUSSIM_KERNEL", "").strip().lower()
    if asked not in ("", *KERNELS):
        raise ParameterError(f"EBUSSIM_KERNEL = {os.environ['EBUSSIM_KERNEL']!r}: use one of {', '.join(KERNELS)} "
                             "(or leave it unset: compiled when numba is installed)")
    if asked == "numpy":
        return None
    if (not asked and "module" not in _COMPILED and n_buses == 1 and n_steps is not None
            and n_steps < ONE_BUS_NUMPY_STEPS):
        return None  # a short one-bus trace: not worth numba's start
    if "module" not in _COMPILED:
        try:
            from ebussim.energy.compiled import soc_path
        except Exception as e:  # numba missing or broken (ImportError; RuntimeError when it has nowhere to cache):
            # the numpy twin gives the same numbers
            soc_path = None
            _COMPILED["reason"] = f"{type(e).__name__}: {e}"
        _COMPILED["module"] = soc_path
    if _COMPILED["module"] is None and asked == "compiled" and not _COMPILED.get("warned"):
        _COMPILED["warned"] = True
        warnings.warn(f"EBUSSIM_KERNEL=compiled: numba does not import ({_COMPILED['reason']}); running the numpy "
                      "kernel (the same numbers, slower). Install numba (pip install numba) or set EBUSSIM_KERNEL=numpy",
                      stacklevel=3)
    return _COMPILED["module"]


def refused_regen_to_friction(out: dict) -> dict:
    """The braking of a kernel result (:func:`run_trace` or :func:`step`) with the regeneration the
    battery refused (``regen_curtailed_w``) booked where it goes: to the friction brakes.

    Returns ``regen_electric_w`` (accepted by the battery), ``regen_mech_power_w`` (taken by the
    motor for it) and ``friction_brake_power_w`` (the rest of the braking at the wheels,
    ``regen_curtailed_w / eta_regen`` of it refused regeneration), new arrays; per step
    regen_mech + friction is the braking power at the wheels as before. The one definition the
    cycle table and the day's series share.
    """
    mech = np.asarray(out["regen_mech_power_w"], dtype=float)
    elec = np.asarray(out["regen_electric_w"], dtype=float)
    cut = np.asarray(out["regen_curtailed_w"], dtype=float)
    eta = np.divide(elec, mech, out=np.ones_like(elec), where=mech > 0)  # the step's regeneration efficiency
    cut_mech = np.divide(cut, eta, out=np.zeros_like(cut), where=eta > 0)
    return {"regen_electric_w": elec - cut, "regen_mech_power_w": mech - cut_mech,
            "friction_brake_power_w": np.asarray(out["friction_brake_power_w"], dtype=float) + cut_mech}
