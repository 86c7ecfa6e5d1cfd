"""Auxiliary loads: constant inventory consumers (eq. 1.13) plus HVAC driven by ambient temperature.

Default HVAC curve (documented in ``data/class_defaults.csv``): the cabin loses or gains heat
in proportion to the difference between ambient and set-point,
``Q = UA * max(0, T_heat - T_amb)`` for heating and ``Q = UA * max(0, T_amb - T_cool)`` for
cooling, with no load in the dead band between the set-points. A heat pump turns the
thermal load into electric power by its coefficient of performance, and the installed
thermal capacity caps it.
"""

from __future__ import annotations

import numpy as np


def hvac_thermal_load_w(ambient_c, *, ua_w_per_k, heating_setpoint_c, cooling_setpoint_c, max_thermal_power_w):
    """Thermal HVAC load [W]: positive heating, negative cooling, 0 in the dead band.

    Examples
    --------
    >>> float(hvac_thermal_load_w(0.0, ua_w_per_k=600.0, heating_setpoint_c=18.0,
    ...                           cooling_setpoint_c=24.0, max_thermal_power_w=18000.0))
    10800.0
    """
    t = np.asarray(ambient_c, dtype=float)
    heat = np.minimum(ua_w_per_k * np.maximum(heating_setpoint_c - t, 0.0), max_thermal_power_w)
    cool = np.minimum(ua_w_per_k * np.maximum(t - cooling_setpoint_c, 0.0), max_thermal_power_w)
    return heat - cool


def auxiliary_power_w(
    ambient_c,
    *,
    base_power_w,
    ua_w_per_k,
    heating_setpoint_c,
    cooling_setpoint_c,
    max_thermal_power_w,
    heating_cop,
    cooling_cop,
):
    """Electric auxiliary power [W] = inventory loads + HVAC electric power.

    Parameters
    ----------
    ambient_c : array_like
        Ambient temperature [degC].
    base_power_w : array_like
        Constant inventory consumers (lights, doors, displays, compressor, steering) [W], eq. 1.13.
    ua_w_per_k : array_like
        Cabin heat-transfer coefficient including ventilation and door openings [W/K].
    heating_setpoint_c, cooling_setpoint_c : array_like
        Heating below / cooling above these ambient temperatures [degC].
    max_thermal_power_w : array_like
        Installed HVAC thermal capacity [W]; 0 switches HVAC off (e.g. when ``base_power_w``
        already includes it, as in the reference's 5 kW).
    heating_cop, cooling_cop : array_like
        Heat-pump coefficients of performance [-].

    Examples
    --------
    >>> float(auxiliary_power_w(20.0, base_power_w=5000.0, ua_w_per_k=600.0, heating_setpoint_c=18.0,
    ...       cooling_setpoint_c=24.0, max_thermal_power_w=18000.0, heating_cop=2.3, cooling_cop=1.3))
    5000.0
    """
    q = hvac_thermal_load_w(
        ambient_c,
        ua_w_per_k=ua_w_per_k,
        heating_setpoint_c=heating_setpoint_c,
        cooling_setpoint_c=cooling_setpoint_c,
        max_thermal_power_w=max_thermal_power_w,
    )
    hvac = np.where(q >= 0.0, q / heating_cop, -q / cooling_cop)
    return base_power_w + hvac


#: Air temperatures the HVAC model takes [degC]. Chosen, not taken from a standard: it spans
#: the weather buses run in (the coldest cities with buses, e.g. Yakutsk, seldom fall below
#: -55 degC; the hottest inhabited places reach about 54 degC) and refuses values in a wrong
#: unit such as kelvin (293). A plausible value in degF (68) still passes: the check catches
#: the impossible, not every mistake.
AMBIENT_RANGE_C = (-60.0, 60.0)


def check_ambient_c(ambient_c, where: str = "ambient_c") -> float:
    """``ambient_c`` as a float if it is a finite air temperature in :data:`AMBIENT_RANGE_C`.

    Raises :class:`~ebussim.errors.ParameterError` naming ``where``, the value and the range;
    every entry point that takes an ambient temperature (cycles, the driver, the day) calls it.
    """
    from ebussim.errors import ParameterError

    lo, hi = AMBIENT_RANGE_C
    try:
        t = float(ambient_c)
    except (TypeError, ValueError):
        raise ParameterError(f"{where} = {ambient_c!r}: give an air temperature in degC, in [{lo:g}, {hi:g}]") from None
    if not (np.isfinite(t) and lo <= t <= hi):
        raise ParameterError(f"{where} = {ambient_c!r} degC: give an air temperature in [{lo:g}, {hi:g}]")
    return t
