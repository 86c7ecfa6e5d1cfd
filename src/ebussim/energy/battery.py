"""Equivalent-circuit battery: open-circuit voltage OCV(SOC) in series with an internal resistance.

Sign convention (stated once, used everywhere in ebussim): **battery power and current are
positive when the battery discharges** and negative when it charges.

Terminal power ``P = V_oc I - R I^2``; solved for the current with the root that is continuous
through zero, ``I = 2 P / (V_oc + sqrt(V_oc^2 - 4 R P))``. SOC is counted in charge,
``dSOC = -I dt / Q``. Discharge is limited by the C-rate, by the maximum power the circuit can
deliver (``V_oc^2 / 4R``) and by the charge left; charge by the C-rate, the optional CC-CV taper
and the room left. What cannot be delivered or accepted is returned, never dropped, so SOC
stays in [soc_min, soc_max] and the caller knows by how much the request was cut.

The resistance follows the pack's temperature (:func:`resistance_temperature_factor`, an
Arrhenius law) and the pack's temperature is the ambient held within its thermal management
band (:func:`battery_temperature_c`); the kernel passes the factor as ``resistance_factor``.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

#: SOC grid of the built-in OCV shapes.
OCV_SOC_GRID = np.linspace(0.0, 1.0, 11)

#: Built-in OCV shapes, normalised to 1 at SOC 0.5. Representative shapes of the two common
#: traction chemistries (cell OCV from about 2.9-3.45 V for LFP, 3.3-4.18 V for NMC, as in the
#: published curves of e.g. Plett, *Battery Management Systems* vol. 1, ch. 2); they are not
#: fitted to a particular cell. "constant" is the reference document's fixed 600 V.
OCV_SHAPES = {
    "constant": np.ones(11),
    "lfp": np.array([2.90, 3.15, 3.22, 3.25, 3.27, 3.28, 3.29, 3.31, 3.32, 3.33, 3.45]) / 3.28,
    "nmc": np.array([3.30, 3.45, 3.55, 3.61, 3.65, 3.70, 3.77, 3.85, 3.94, 4.05, 4.18]) / 3.70,
}


def ocv_table_v(curve: str, nominal_voltage_v: float) -> np.ndarray:
    """OCV at the points of ``OCV_SOC_GRID`` [V] for a named shape and nominal voltage."""
    return OCV_SHAPES[curve] * float(nominal_voltage_v)


def interpolate_ocv_v(soc, table_v):
    """Open-circuit voltage of each bus at its SOC [V].

    ``table_v`` has shape (N, K) on a uniform SOC grid from 0 to 1 (or (K,) for all buses).
    """
    return ocv_at(soc, ocv_table(table_v))


# 0-d array operands: numpy converts a Python float operand on every call, which costs about
# half as much again as the operation itself on a hundred buses.
_ZERO = np.array(0.0)
_HALF = np.array(0.5)
_ONE = np.array(1.0)
for _c in (_ZERO, _HALF, _ONE):
    _c.flags.writeable = False


class OcvTable(NamedTuple):
    """An OCV table prepared for :func:`ocv_at` (internal; built once per fleet by the kernel)."""

    intervals: np.ndarray  # K - 1 (0-d float), the SOC grid has K points from 0 to 1
    last_interval: np.ndarray  # K - 2 (0-d intp)
    lower_v: np.ndarray  # OCV at the lower end of each interval, rows flattened
    step_v: np.ndarray  # OCV rise over each interval (hi - lo), rows flattened
    row_offset: np.ndarray | int  # index of each bus's first interval in the flat arrays (0 for a (K,) table)
    constant_v: np.ndarray | None  # (N,) OCV when every row of an (N, K) table is flat, else None


def ocv_table(table_v) -> OcvTable:
    table_v = np.asarray(table_v, dtype=float)
    k = table_v.shape[-1] - 1
    lower = table_v[..., :-1]
    rise = table_v[..., 1:] - lower
    if table_v.ndim == 1:
        row_offset = 0
        constant = None
    else:
        row_offset = np.arange(table_v.shape[0]) * k
        # lo + 0 * f is lo exactly, so a flat curve (the reference's fixed voltage) needs no lookup.
        constant = np.ascontiguousarray(table_v[:, 0]) if not np.any(rise) else None
    return OcvTable(
        np.array(float(k)), np.array(k - 1, dtype=np.intp), lower.ravel(), rise.ravel(), row_offset, constant,
    )


def ocv_at(soc, t: OcvTable):
    """:func:`interpolate_ocv_v` on a prepared table."""
    if t.constant_v is not None and type(soc) is np.ndarray and soc.shape == t.constant_v.shape:
        return t.constant_v.copy()
    x = np.minimum(np.maximum(soc, _ZERO), _ONE) * t.intervals  # = np.clip(soc, 0, 1) * (K - 1)
    i = np.minimum(x.astype(np.intp), t.last_interval)
    f = x - i
    j = i + t.row_offset
    return t.lower_v.take(j) + t.step_v.take(j) * f


def current_for_power_a(power_w, ocv_v, resistance_ohm):
    """Battery current [A] that gives terminal power ``power_w`` (> 0 discharge).

    Examples
    --------
    >>> round(float(current_for_power_a(60000.0, 600.0, 0.05)), 4)
    100.8475
    """
    disc = np.maximum(ocv_v * ocv_v - 4.0 * resistance_ohm * power_w, 0.0)
    return 2.0 * power_w / (ocv_v + np.sqrt(disc))


#: Molar gas constant [J/(mol K)] (CODATA 2018, exact since the 2019 SI redefinition).
GAS_CONSTANT_J_PER_MOL_K = 8.314462618
_KELVIN = 273.15


def battery_temperature_c(ambient_c, *, min_c, max_c):
    """Pack temperature [degC]: the ambient held within the thermal management band [min_c, max_c].

    A steady-state stand-in for a managed pack (heated up to ``min_c`` in the cold, cooled down
    to ``max_c`` in the heat, following the air in between); the pack's own heat and thermal
    mass and the energy the management spends are not modelled.

    Examples
    --------
    >>> battery_temperature_c([-15.0, 25.0, 45.0], min_c=20.0, max_c=40.0).tolist()
    [20.0, 25.0, 40.0]
    """
    return np.minimum(np.maximum(np.asarray(ambient_c, dtype=float), min_c), max_c)


def resistance_temperature_factor(battery_temperature_c, *, activation_energy_j_per_mol, reference_c):
    """R(T) / R(T_ref) of the internal resistance, Arrhenius: ``exp(Ea / R_gas (1/T - 1/T_ref))``.

    1 at ``reference_c`` and everywhere for ``activation_energy_j_per_mol = 0``; above 1 in the
    colder, below 1 in the warmer. Elementwise.

    Examples
    --------
    35 kJ/mol, 35 degC against 20 degC: exp(35000 / 8.314462618 x (1/308.15 - 1/293.15)) = 0.4971

    >>> round(float(resistance_temperature_factor(35.0, activation_energy_j_per_mol=35000.0, reference_c=20.0)), 4)
    0.4971
    """
    t_k = np.asarray(battery_temperature_c, dtype=float) + _KELVIN
    t_ref_k = np.asarray(reference_c, dtype=float) + _KELVIN
    return np.exp(np.asarray(activation_energy_j_per_mol, dtype=float) / GAS_CONSTANT_J_PER_MOL_K * (1.0 / t_k - 1.0 / t_ref_k))


def charge_acceptance_taper(soc, *, cv_start_soc, soc_max=1.0):
    """CC-CV taper of the charging power limit [-]: 1 below ``cv_start_soc``, linear to 0 at ``soc_max``.

    Constant current up to ``cv_start_soc``, then the constant-voltage phase lets current
    decay; a linear taper in SOC is the usual first-order stand-in (SpiceEV and SUMO both
    use piecewise-linear charging curves). ``cv_start_soc >= soc_max`` disables the taper
    (eq. 1.12, linear charging).
    """
    span = np.maximum(soc_max - cv_start_soc, 1e-12)
    return np.clip((soc_max - soc) / span, 0.0, 1.0)


class BatteryStep(NamedTuple):
    soc: np.ndarray  # SOC after the step [-]
    current_a: np.ndarray  # > 0 discharge
    ocv_v: np.ndarray
    terminal_voltage_v: np.ndarray
    terminal_power_w: np.ndarray  # power actually exchanged at the terminals, > 0 discharge
    loss_w: np.ndarray  # I^2 R
    unmet_power_w: np.ndarray  # discharge request the battery could not deliver (>= 0)
    charger_used_w: np.ndarray  # charger power (DC side) the battery accepted (>= 0)
    regen_curtailed_w: np.ndarray  # regenerated power the battery refused; goes to friction brakes (>= 0)


def battery_step(
    soc,
    load_w,
    regen_w,
    charger_w,
    dt_s,
    *,
    capacity_as,
    ocv_table_v,
    internal_resistance_ohm,
    max_discharge_power_w,
    max_charge_power_w,
    cv_start_soc,
    soc_min=0.0,
    soc_max=1.0,
) -> BatteryStep:
    """Advance the battery by one step.

    Parameters
    ----------
    soc : ndarray
        State of charge at the start of the step [-].
    load_w : ndarray
        Power the bus draws at the battery terminals: traction + auxiliaries [W], >= 0.
    regen_w : ndarray
        Regenerated electric power offered to the battery [W], >= 0.
    charger_w : ndarray
        Charger power arriving at the DC bus, after charger efficiency [W], >= 0.
    dt_s : float or ndarray
        Step length [s].
    capacity_as : ndarray
        Charge capacity [A s] (= Ah x 3600).
    ocv_table_v : ndarray
        OCV on a uniform SOC grid, shape (N, K) or (K,) [V].
    internal_resistance_ohm : ndarray
        Series resistance [Ohm], >= 0.
    max_discharge_power_w, max_charge_power_w : ndarray
        C-rate limits at the terminals [W].
    cv_start_soc : ndarray
        Start of the CC-CV taper; >= soc_max for linear charging.
    """
    c = battery_constants(
        capacity_as=capacity_as,
        ocv_table_v=ocv_table_v,
        internal_resistance_ohm=internal_resistance_ohm,
        max_discharge_power_w=max_discharge_power_w,
        max_charge_power_w=max_charge_power_w,
        cv_start_soc=cv_start_soc,
        soc_min=soc_min,
        soc_max=soc_max,
    )
    return battery_advance(soc, load_w, regen_w, charger_w, dt_s, c)


class BatteryConstants(NamedTuple):
    """Per-bus battery data for :func:`battery_advance`; the kernel builds it once per fleet (internal)."""

    ocv: OcvTable
    half_ocv_v: np.ndarray | None  # OCV / 2 when the OCV curve is flat (then no lookup per step), else None
    capacity_as: np.ndarray
    internal_resistance_ohm: np.ndarray
    inverse_r: np.ndarray  # 1 / R (inf for R = 0)
    max_discharge_power_w: np.ndarray
    max_charge_power_w: np.ndarray
    charge_limit_per_soc: np.ndarray  # max_charge_power_w / taper span [W per unit SOC]
    soc_min: np.ndarray
    soc_min_is_zero: bool
    soc_max: np.ndarray
    per_dt: list  # [(dt, capacity / dt, dt / capacity)] for the last scalar step length


def battery_constants(
    *, capacity_as, ocv_table_v, internal_resistance_ohm, max_discharge_power_w, max_charge_power_w, cv_start_soc,
    soc_min=0.0, soc_max=1.0,
) -> BatteryConstants:
    table = ocv_table(ocv_table_v)
    with np.errstate(divide="ignore"):
        inverse_r = 1.0 / np.asarray(internal_resistance_ohm, dtype=float)
    taper_span = np.maximum(soc_max - cv_start_soc, 1e-12)  # as in charge_acceptance_taper
    return BatteryConstants(
        ocv=table,
        half_ocv_v=None if table.constant_v is None else table.constant_v * 0.5,
        capacity_as=capacity_as,
        internal_resistance_ohm=internal_resistance_ohm,
        inverse_r=inverse_r,
        max_discharge_power_w=max_discharge_power_w,
        max_charge_power_w=max_charge_power_w,
        charge_limit_per_soc=max_charge_power_w / taper_span,
        soc_min=soc_min,
        soc_min_is_zero=soc_floor_is_zero(soc_min),
        soc_max=soc_max,
        per_dt=[None],
    )


def soc_floor_is_zero(soc_min) -> bool:
    """Every bus's SOC floor is 0 (:attr:`BatteryConstants.soc_min_is_zero`)."""
    return bool(np.all(np.asarray(soc_min) == 0))


def _per_dt(c: BatteryConstants, dt_s):
    """(capacity / dt, dt / capacity), remembered for the last scalar dt (a simulation's step is fixed)."""
    scalar = isinstance(dt_s, (float, int))
    last = c.per_dt[0]
    if scalar and last is not None and last[0] == dt_s:
        return last[1], last[2]
    charge_per_dt = c.capacity_as / dt_s
    dt_per_charge = dt_s / c.capacity_as
    if scalar:
        c.per_dt[0] = (dt_s, charge_per_dt, dt_per_charge)
    return charge_per_dt, dt_per_charge


def _resistance(c: BatteryConstants, resistance_factor):
    """(R, 1/R) of each bus at the step's temperature: the constants' own arrays when the factor is None."""
    if resistance_factor is None:
        return c.internal_resistance_ohm, c.inverse_r
    return c.internal_resistance_ohm * resistance_factor, c.inverse_r / resistance_factor


def _limited_step(soc, request_w, c: BatteryConstants, charge_per_dt, dt_per_charge, resistance_factor=None):
    """The SOC recursion of one step: (ocv, power, current, new soc) for a terminal power request.

    Shared by :func:`battery_advance` and :func:`battery_soc_path`, so both give bit-identical
    numbers. ``charge_per_dt`` = capacity / dt, ``dt_per_charge`` = dt / capacity;
    ``resistance_factor`` (None: 1) scales the internal resistance (its temperature).
    """
    if c.half_ocv_v is not None and type(soc) is np.ndarray and soc.shape[-1:] == c.half_ocv_v.shape:
        ocv = c.ocv.constant_v  # flat OCV curve: nothing to look up (broadcasts over steps)
        half_ocv = c.half_ocv_v
    else:
        ocv = ocv_at(soc, c.ocv)
        half_ocv = ocv * _HALF
    r, inverse_r = _resistance(c, resistance_factor)

    # Discharge limit: C-rate, and the power of the charge left above soc_min, at most the
    # circuit's maximum OCV^2/4R: ocv*i - r*i^2 peaks at i = ocv/2r, more current gives less power.
    charge_left = soc if c.soc_min_is_zero else soc - c.soc_min
    i_avail = np.minimum(np.maximum(charge_left, _ZERO) * charge_per_dt, half_ocv * inverse_r)
    d_limit = np.minimum(c.max_discharge_power_w, i_avail * (ocv - r * i_avail))

    # Charge limit: C-rate x CC-CV taper (max_charge * clip(room / span, 0, 1), see
    # charge_acceptance_taper), and the power that fills the room left below soc_max.
    room = np.maximum(c.soc_max - soc, _ZERO)
    i_room = room * charge_per_dt
    tapered = np.minimum(room * c.charge_limit_per_soc, c.max_charge_power_w)
    c_limit = np.minimum(tapered, i_room * (ocv + r * i_room))

    power = np.minimum(np.maximum(request_w, -c_limit), d_limit)  # = np.clip(request, -c_limit, d_limit)
    # current_for_power_a(power, ocv, r) with numerator and denominator halved (exact scaling):
    # I = P / (ocv/2 + sqrt(ocv^2/4 - R P)).
    disc = np.maximum(half_ocv * half_ocv - r * power, _ZERO)
    current = power / (half_ocv + np.sqrt(disc))
    # The limits above keep SOC in [soc_min, soc_max]; the clip only removes rounding error.
    new_soc = np.minimum(np.maximum(soc - current * dt_per_charge, _ZERO), _ONE)
    return ocv, power, current, new_soc


def battery_advance(soc, load_w, regen_w, charger_w, dt_s, c: BatteryConstants, resistance_factor=None) -> BatteryStep:
    """:func:`battery_step` with precomputed constants.

    Elementwise: ``soc`` and the powers may also have shape (T, N) (all steps of a trace at
    once, as :func:`~ebussim.energy.run_trace` uses it once the SOC path is known).
    ``resistance_factor`` (None: 1; (N,) or (T, N)) scales each bus's internal resistance, see
    :func:`resistance_temperature_factor`.
    """
    charge_per_dt, dt_per_charge = _per_dt(c, dt_s)
    request = load_w - regen_w - charger_w
    ocv, power, current, new_soc = _limited_step(soc, request, c, charge_per_dt, dt_per_charge, resistance_factor)
    unmet = np.maximum(request - power, _ZERO)
    refused = np.maximum(power - request, _ZERO)  # charging power the battery could not take
    # The charger backs off first; regeneration is curtailed only beyond that.
    charger_cut = np.minimum(charger_w, refused)
    regen_cut = np.minimum(regen_w, refused - charger_cut)
    voltage_drop = current * _resistance(c, resistance_factor)[0]
    return BatteryStep(
        soc=new_soc,
        current_a=current,
        ocv_v=np.broadcast_to(ocv, np.shape(current)).copy(),
        terminal_voltage_v=ocv - voltage_drop,
        terminal_power_w=power,
        loss_w=current * voltage_drop,
        unmet_power_w=unmet,
        charger_used_w=charger_w - charger_cut,
        regen_curtailed_w=regen_cut,
    )


def battery_soc_path(soc_start, request_w, dt_s, c: BatteryConstants, resistance_factor=None):
    """SOC at the start of every step of a trace, shape (T, N), and the SOC at its end, (N,).

    ``request_w`` = load - regen - charger at the terminals, shape (T, N); ``dt_s`` and
    ``resistance_factor`` (None: 1) broadcast to (T, N). Only the SOC recursion runs in the time loop; everything else a step reports
    follows elementwise from the SOC path (the kernel calls :func:`battery_advance` on the whole
    (T, N) at once), with the same operations and therefore the same bits as stepping.
    """
    # Speculating on the whole path (guess, evaluate all steps at once, keep the steps that
    # reproduce the guess) was tried for fleets: exact, and 2x faster on a flat OCV far from
    # the limits, but one bus of a hundred in the CC-CV taper breaks every guess, so it was
    # slower on a real fleet's day. Fleets step; one bus speculates chunk by chunk
    # (_soc_path_one_bus), where a failed chunk costs that bus alone.
    request_w = np.asarray(request_w, dtype=float)
    n_steps = request_w.shape[0]
    dt = np.broadcast_to(np.asarray(dt_s, dtype=float), request_w.shape)
    capacity = np.broadcast_to(c.capacity_as, request_w.shape)
    charge_per_dt = capacity / dt
    dt_per_charge = dt / capacity
    factor = None if resistance_factor is None else np.broadcast_to(np.asarray(resistance_factor, dtype=float), request_w.shape)
    if request_w.ndim == 2 and request_w.shape[1] == 1:
        return _soc_path_one_bus(soc_start, request_w, charge_per_dt, dt_per_charge, c, factor)
    path = np.empty_like(request_w)
    soc = np.array(soc_start, dtype=float, copy=True)
    for t in range(n_steps):
        path[t] = soc
        soc = _limited_step(soc, request_w[t], c, charge_per_dt[t], dt_per_charge[t], None if factor is None else factor[t])[3]
    return path, soc


# The one-bus SOC path in chunks (see _soc_path_one_bus). Chosen from the runs of the cycle
# benchmark's day on four catalogue buses at -10/20/35 degC and three start SOCs (every path the
# same bits as stepping): chunks of 512-16,384 steps, at most 12 tries a chunk, given up once
# the verified part stops growing after the 4th; stepping then runs 64-8,192 steps on.
_CHUNK_STEPS = (512, 4096, 16384)  # smallest, first, largest chunk
_STEP_RUN = (64, 8192)  # first, longest stepping run after a chunk failed
_TRIES, _STALL_AFTER = 12, 3
# A shorter path is stepped: a try costs about 30 numpy calls of ~1 us, a step ~1 us (the
# simulation hands the kernel blocks of a few steps).
_STEP_ALL_BELOW = 256


def _soc_path_one_bus(soc_start, request_w, charge_per_dt, dt_per_charge, c: BatteryConstants, factor, stats=None):
    """:func:`battery_soc_path` for one bus (shape (T, 1)), the same bits as stepping it.

    The path of a chunk of steps is solved at once by fixed-point iteration: the SOC a guessed
    path gives, ``soc_start - cumsum(current(guess) * dt / capacity)`` (a sequential sum:
    ``a - b`` and ``a + (-b)`` are the same double), is the next guess. Where a guess
    reproduces itself bit for bit, every step in it is exactly the step :func:`_limited_step`
    would take (by induction over the steps), so that part is kept; the first step that differs,
    or would leave (0, 1] (the clip), ends it. A flat OCV far from the limits needs 2 tries a
    chunk. Where the chunk does not settle (an emptying battery, where the current is the charge
    left; the CC-CV taper), :func:`_stepper` steps on, on Python floats; an empty battery asked
    for power holds its SOC. ``stats`` (a dict), if given, gets the steps "solved" (in chunks or
    held) and "stepped".
    """
    n_steps = request_w.shape[0]
    path = np.empty((n_steps + 1, 1))
    soc = float(np.asarray(soc_start, dtype=float).reshape(-1)[0])
    path[0, 0] = soc
    if n_steps < _STEP_ALL_BELOW:
        path[1:, 0] = _stepper(request_w, charge_per_dt, dt_per_charge, c, factor)(soc, 0, n_steps)
        if stats is not None:
            stats.update(solved=0, stepped=n_steps)
        return path[:n_steps], path[n_steps]
    soc_min = _one_bus_value(c.soc_min)
    step_on = None
    chunk, run = _CHUNK_STEPS[1], _STEP_RUN[0]
    pos = solved = 0
    step_next = False
    while pos < n_steps:
        if soc - soc_min <= 0.0 and request_w[pos, 0] >= 0.0:
            # Empty and asked for power: no charge left gives no current, so the SOC stays as it
            # is, exactly (the OCV > 0), until the first step that charges (or is not a number).
            held = _held_until(request_w, pos)
            path[pos + 1:held + 1, 0] = soc
            solved += held - pos
            pos = held
            # What follows is mostly a little regeneration spent again at once, and held again:
            # stepped (the stepper holds too), in runs that grow.
            step_next = True
            continue
        if not step_next:
            end = min(pos + chunk, n_steps)
            kept = _settle_chunk(soc, pos, end, request_w, charge_per_dt, dt_per_charge, c, factor, path)
            pos += kept
            solved += kept
            soc = float(path[pos, 0])
            if pos == end:
                chunk, run = min(chunk * 2, _CHUNK_STEPS[2]), _STEP_RUN[0]
                continue
            chunk = max(chunk // 2, _CHUNK_STEPS[0])
            if kept and soc - soc_min <= 0.0:
                continue  # emptied: held above, or stepped on from there
        step_next = False
        if step_on is None:
            step_on = _stepper(request_w, charge_per_dt, dt_per_charge, c, factor)
        stepped = step_on(soc, pos, min(pos + run, n_steps))  # soc is path[pos] here
        path[pos + 1:pos + len(stepped) + 1, 0] = stepped
        pos += len(stepped)
        soc = float(path[pos, 0])
        run = min(run * 2, _STEP_RUN[1])
    if stats is not None:
        stats.update(solved=solved, stepped=n_steps - solved)
    return path[:n_steps], path[n_steps]


def _one_bus_value(a) -> float:
    """A per-bus battery constant of a one-bus fleet as a float."""
    return float(np.broadcast_to(np.asarray(a, dtype=float), (1,))[0])


def _held_until(request_w, start: int) -> int:
    """The first step from ``start`` on whose request is not >= 0 (a charge, NaN), or the end;
    searched in windows, so that a short hold costs no pass over the whole day."""
    n = request_w.shape[0]
    window = 256
    while start < n:
        part = request_w[start:start + window, 0]
        stop = np.flatnonzero(~(part >= 0.0))
        if len(stop):
            return start + int(stop[0])
        start += len(part)
        window *= 4
    return n


def _settle_chunk(soc, start, end, request_w, charge_per_dt, dt_per_charge, c, factor, path) -> int:
    """Steps ``start`` to ``end`` solved at once (see :func:`_soc_path_one_bus`): writes the SOC
    after each verified step to ``path[start + 1:]`` and returns how many steps were verified."""
    n = end - start
    req, k, d = request_w[start:end], charge_per_dt[start:end], dt_per_charge[start:end]
    f = None if factor is None else factor[start:end]
    guess = np.full((n, 1), soc)
    new = np.empty((n + 1, 1))
    before = 0
    for attempt in range(_TRIES):
        current = _limited_step(guess, req, c, k, d, f)[2]
        np.multiply(current, d, out=new[1:])
        np.negative(new[1:], out=new[1:])
        new[0, 0] = soc
        np.cumsum(new, axis=0, out=new)
        # new[0:kept + 1] are exact; kept grows by at least one a try (the exact steps of the
        # guess give exact steps, one more each time)
        same = new[:n, 0] == guess[:, 0]
        kept = n if same.all() else int(np.argmin(same))
        inside = (new[1:kept + 1, 0] > 0.0) & (new[1:kept + 1, 0] <= 1.0)  # where the clip does nothing
        if not inside.all():
            kept = int(np.argmin(inside))
            break
        if kept == n or (attempt >= _STALL_AFTER and kept <= before + 8):
            break
        before = kept
        guess = new[:n].copy()
    path[start + 1:start + kept + 1] = new[1:kept + 1]
    return kept


def _stepper(request_w, charge_per_dt, dt_per_charge, c: BatteryConstants, factor):
    """A function ``(soc, start, stop) -> [SOC after each step]`` that steps one bus:
    :func:`_limited_step`'s operations on Python floats, in its order (so the same bits: IEEE
    doubles either way, ``math.sqrt`` is correctly rounded as ``np.sqrt`` is). A numpy call on a
    one-element array costs about 1 us whatever it does, a float operation about 30 ns: a one-bus
    day of 65,149 steps took about 0.1 s stepped so against 1.1 s stepping numpy (measured,
    tools/bench_energy.py)."""
    table = c.ocv
    off = int(np.broadcast_to(np.asarray(table.row_offset), (1,))[0])
    lower = table.lower_v.tolist()
    rise = table.step_v.tolist()
    intervals = float(table.intervals)
    last = int(table.last_interval)
    one = _one_bus_value
    r0, inv_r0 = one(c.internal_resistance_ohm), one(c.inverse_r)
    soc_min, soc_max = one(c.soc_min), one(c.soc_max)
    max_dis, max_chg, per_soc = one(c.max_discharge_power_w), one(c.max_charge_power_w), one(c.charge_limit_per_soc)
    sqrt = math.sqrt

    def step_on(soc, start, stop):
        """The SOC after each step from ``start`` to ``stop``."""
        req = request_w[start:stop, 0].tolist()
        cpd = charge_per_dt[start:stop, 0].tolist()
        dpc = dt_per_charge[start:stop, 0].tolist()
        fac = None if factor is None else factor[start:stop, 0].tolist()
        out = [0.0] * (stop - start)
        # min(a, b) and max(a, b) written out as Python evaluates them (min: b if b < a else a; max:
        # b if b > a else a), a third of the time of the builtin calls.
        for t in range(stop - start):
            if soc - soc_min <= 0.0 and req[t] >= 0.0:  # empty, asked for power: held (see _soc_path_one_bus)
                out[t] = soc
                continue
            x = soc if soc > 0.0 else 0.0
            x = (1.0 if 1.0 < x else x) * intervals
            i = int(x)
            i = last if last < i else i
            j = i + off
            ocv = lower[j] + rise[j] * (x - i)
            half_ocv = ocv * 0.5
            if fac is None:
                r, inverse_r = r0, inv_r0
            else:
                r, inverse_r = r0 * fac[t], inv_r0 / fac[t]
            k = cpd[t]
            a = soc - soc_min
            a = (a if a > 0.0 else 0.0) * k
            b = half_ocv * inverse_r
            i_avail = b if b < a else a
            b = i_avail * (ocv - r * i_avail)
            d_limit = b if b < max_dis else max_dis
            room = soc_max - soc
            room = room if room > 0.0 else 0.0
            i_room = room * k
            a = room * per_soc
            a = max_chg if max_chg < a else a
            b = i_room * (ocv + r * i_room)
            c_limit = b if b < a else a
            a = req[t]
            b = -c_limit
            a = b if b > a else a
            power = d_limit if d_limit < a else a
            a = half_ocv * half_ocv - r * power
            current = power / (half_ocv + sqrt(a if a > 0.0 else 0.0))
            a = soc - current * dpc[t]
            a = a if a > 0.0 else 0.0
            soc = 1.0 if 1.0 < a else a
            out[t] = soc
        return out

    return step_on
