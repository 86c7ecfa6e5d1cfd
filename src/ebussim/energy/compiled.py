"""The compiled twin of :func:`ebussim.energy.run_trace` (numba); the numpy kernel stays the reference.

Two compiled functions, both doing the numpy twin's operations in its order (so the same numbers;
a test compares every output to 1e-9, and on the benchmark day they are the same bits):

* :func:`run_trace` (``_run_trace``): the whole kernel fused, demand (forces, drivetrain limits,
  regeneration), battery and SOC in one pass per step and bus, writing the 25 output arrays once.
  The numpy path makes about a hundred (T, N) temporaries and loops the SOC in Python; this is
  4-7x faster on 100 buses and 15x on one (tools/bench_energy.py).
* :func:`soc_path` (``_soc_path``): only the SOC recursion of
  :func:`ebussim.energy.battery.battery_soc_path`, for fleets with an efficiency map (whose
  bilinear lookup stays numpy).

Which kernel runs is chosen by ``EBUSSIM_KERNEL`` (:func:`ebussim.energy.kernel.kernel_name`):
``compiled`` (the default when numba imports), or ``numpy``. The machine code is cached on disk
(numba's ``cache=True``: ``NUMBA_CACHE_DIR`` if set, else ``__pycache__`` beside this file, else
the user-wide cache directory where the installed package is read-only), so only the first run on
a machine pays the compile (about 5 s); every process still pays numba's import and the cache load
(0.6-1.6 s measured), which is why a short one-bus trace runs numpy unless asked otherwise.

A pure leaf: it imports numpy and numba only.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def _soc_path(soc_start, request_w, charge_per_dt, dt_per_charge, factor, use_factor, lower_v, step_v, row_offset,
              intervals, last_interval, r_ohm, inverse_r, soc_min, soc_max, max_discharge_w, max_charge_w,
              charge_limit_per_soc, path, soc_end):
    n_steps, n_buses = request_w.shape
    soc = soc_start.copy()
    for t in range(n_steps):
        for b in range(n_buses):
            s = soc[b]
            path[t, b] = s
            # OCV: linear interpolation on the uniform grid (ocv_at); a flat curve gives lower_v exactly.
            x = min(max(s, 0.0), 1.0) * intervals
            i = min(int(x), last_interval)
            f = x - i
            j = i + row_offset[b]
            ocv = lower_v[j] + step_v[j] * f
            half_ocv = ocv * 0.5
            if use_factor:
                r = r_ohm[b] * factor[t, b]
                inv_r = inverse_r[b] / factor[t, b]
            else:
                r = r_ohm[b]
                inv_r = inverse_r[b]
            cpd = charge_per_dt[t, b]
            # discharge limit: C-rate, the charge left above soc_min, the circuit's OCV^2/4R
            i_avail = min(max(s - soc_min[b], 0.0) * cpd, half_ocv * inv_r)
            d_limit = min(max_discharge_w[b], i_avail * (ocv - r * i_avail))
            # charge limit: C-rate x CC-CV taper, the room left below soc_max
            room = max(soc_max[b] - s, 0.0)
            i_room = room * cpd
            tapered = min(room * charge_limit_per_soc[b], max_charge_w[b])
            c_limit = min(tapered, i_room * (ocv + r * i_room))
            power = min(max(request_w[t, b], -c_limit), d_limit)
            disc = max(half_ocv * half_ocv - r * power, 0.0)
            current = power / (half_ocv + np.sqrt(disc))
            soc[b] = min(max(s - current * dt_per_charge[t, b], 0.0), 1.0)
    soc_end[:] = soc


def soc_path(soc_start, request_w, charge_per_dt, dt_per_charge, c, resistance_factor=None):
    """:func:`ebussim.energy.battery.battery_soc_path`'s loop, compiled: (path (T, N), SOC at the end (N,)).

    ``request_w``, ``charge_per_dt`` (capacity / dt) and ``dt_per_charge`` (dt / capacity) are
    (T, N) arrays, ``resistance_factor`` None or (T, N); ``c`` is the fleet's
    :class:`~ebussim.energy.battery.BatteryConstants`.
    """
    request_w = _own(request_w)
    n_steps, n = request_w.shape
    t = c.ocv
    row_offset = np.broadcast_to(np.asarray(t.row_offset, dtype=np.int64), (n,)).copy()
    per_bus = lambda a: _own(np.broadcast_to(np.asarray(a, dtype=np.float64), (n,)))  # noqa: E731
    use_factor = resistance_factor is not None
    factor = _own(np.broadcast_to(np.asarray(resistance_factor, dtype=np.float64), (n_steps, n))) if use_factor else np.ones((1, 1))
    path = np.empty((n_steps, n))
    soc_end = np.empty(n)
    _soc_path(per_bus(soc_start), request_w,
              _own(np.broadcast_to(charge_per_dt, (n_steps, n))), _own(np.broadcast_to(dt_per_charge, (n_steps, n))),
              factor, use_factor,
              _own(t.lower_v), _own(t.step_v),
              row_offset, float(t.intervals), int(t.last_interval),
              per_bus(c.internal_resistance_ohm), per_bus(c.inverse_r), per_bus(c.soc_min), per_bus(c.soc_max),
              per_bus(c.max_discharge_power_w), per_bus(c.max_charge_power_w), per_bus(c.charge_limit_per_soc),
              path, soc_end)
    return path, soc_end


# Rows of the per-bus parameter block the fused kernel takes (one (len(_ROWS), N) array, built
# once per fleet by the kernel).
_ROWS = ("inertial_mass_kg", "weight_n", "rolling_coefficient", "aero_coefficient", "motor_speed_per_speed",
         "motor_max_torque_nm", "motor_max_power_w", "regen_max_torque_nm", "regen_max_power_w",
         "drivetrain_efficiency", "regen_efficiency", "regen_share", "regen_min_speed_mps", "charge_efficiency",
         "capacity_as", "internal_resistance_ohm", "inverse_r", "soc_min", "soc_max", "max_discharge_power_w",
         "max_charge_power_w", "charge_limit_per_soc", "row_offset")
(_M_IN, _W, _CRR, _AERO, _MSPD, _MT, _MP, _RT, _RP, _ETA_D, _ETA_R, _SHARE, _RMIN, _ETA_C, _CAP, _R, _INV_R,
 _SOC_MIN, _SOC_MAX, _DIS, _CHG, _CLIM, _ROW) = range(len(_ROWS))

#: Output arrays of :func:`run_trace`, in the order of the fused kernel's output block.
OUTPUTS = ("speed_mps", "accel_mps2", "inertial_force_n", "grade_force_n", "rolling_force_n", "aero_force_n",
           "wheel_power_w", "motor_speed_radps", "motor_torque_nm", "traction_power_w", "traction_shortfall_w",
           "regen_mech_power_w", "friction_brake_power_w", "traction_electric_w", "regen_electric_w",
           "auxiliary_power_w", "soc", "current_a", "ocv_v", "terminal_voltage_v", "terminal_power_w", "loss_w",
           "unmet_power_w", "charger_used_w", "regen_curtailed_w")


def bus_block(road, drive, battery, charge_efficiency) -> np.ndarray:
    """The fleet's per-bus constants as one (len(_ROWS), N) float array for :func:`_run_trace`."""
    n = np.shape(charge_efficiency)[0]
    rows = {**road._asdict(), **drive._asdict(), **battery._asdict(), "charge_efficiency": charge_efficiency,
            "row_offset": battery.ocv.row_offset}
    out = np.empty((len(_ROWS), n))
    for k, name in enumerate(_ROWS):
        out[k] = np.broadcast_to(np.asarray(rows[name], dtype=np.float64), (n,))
    return out


@njit(cache=True, nogil=True)
def _run_trace(v, dt, slope, headwind, aux, charger, factor, use_factor, soc_start, p, lower_v, step_v, intervals,
               last_interval, resistance_at_end, speed_dependent_rolling, unlimited, shared_limits, out):
    """The whole of run_trace for every step and bus, in the numpy twin's operations and order.

    ``v`` is (T+1, N); the other per-step inputs are 2-D arrays of shape (1 or T, 1 or N)
    (broadcast by indexing); ``p`` is :func:`bus_block`'s array; ``out`` (25, T, N) gets the
    results in the order of :data:`OUTPUTS`.
    """
    n_steps = v.shape[0] - 1
    n_buses = v.shape[1]
    soc = soc_start.copy()
    # 1 where an input has a row per step / a column per bus, 0 where it is broadcast
    dt_t, dt_b = int(dt.shape[0] > 1), int(dt.shape[1] > 1)
    sl_t, sl_b = int(slope.shape[0] > 1), int(slope.shape[1] > 1)
    w_t, w_b = int(headwind.shape[0] > 1), int(headwind.shape[1] > 1)
    a_t, a_b = int(aux.shape[0] > 1), int(aux.shape[1] > 1)
    c_t, c_b = int(charger.shape[0] > 1), int(charger.shape[1] > 1)
    f_t, f_b = int(factor.shape[0] > 1), int(factor.shape[1] > 1)
    for t in range(n_steps):
        for b in range(n_buses):
            dt_s = dt[t * dt_t, b * dt_b]
            sl = slope[t * sl_t, b * sl_b]
            wind = headwind[t * w_t, b * w_b]
            aux_w = aux[t * a_t, b * a_b]
            offer_w = charger[t * c_t, b * c_b]
            # --- demand (kernel.demand, forces.road_load, drivetrain.drive)
            v0 = v[t, b]
            v1 = v[t + 1, b]
            accel = (v1 - v0) / dt_s
            v_mean = 0.5 * (v0 + v1)
            v_res = v1 if resistance_at_end else v_mean
            weight = p[_W, b]
            inertial = p[_M_IN, b] * accel
            if sl == 0.0:  # flat (the common case): sin(+-0) = +-0 and cos(0) = 1 exactly
                sin_sl = sl
                cos_sl = 1.0
            else:
                sin_sl = np.sin(sl)
                cos_sl = np.cos(sl)
            grade = weight * sin_sl
            crr = 0.01 * (1.0 + 0.036 * v_res) if speed_dependent_rolling else p[_CRR, b]
            rolling = weight * cos_sl * crr if v_res > 0.0 else 0.0
            relative = v_res + wind
            aero = p[_AERO, b] * relative * abs(relative)
            wheel = inertial * v_mean + (grade + rolling + aero) * v_res
            omega = v_mean * p[_MSPD, b]
            drive_p = max(wheel, 0.0)
            brake_p = max(-wheel, 0.0)
            if unlimited:
                traction = drive_p
                regen_cap = brake_p
            else:
                motor_limit = min(p[_MP, b], p[_MT, b] * omega)
                traction = min(drive_p, motor_limit)
                regen_cap = motor_limit if shared_limits else min(p[_RP, b], p[_RT, b] * omega)
            shortfall = drive_p - traction
            regen_mech = min(brake_p * p[_SHARE, b], regen_cap) if v_mean >= p[_RMIN, b] else 0.0
            friction = brake_p - regen_mech
            torque = (traction - regen_mech) / max(omega, 1e-9) if omega > 1e-9 else 0.0
            traction_el = traction / p[_ETA_D, b]
            regen_el = regen_mech * p[_ETA_R, b]
            # --- battery (battery._limited_step, battery_advance)
            charger_w = offer_w * p[_ETA_C, b]
            load = traction_el + aux_w
            request = load - regen_el - charger_w
            cpd = p[_CAP, b] / dt_s
            dpc = dt_s / p[_CAP, b]
            s = soc[b]
            x = min(max(s, 0.0), 1.0) * intervals
            i = min(int(x), last_interval)
            j = i + int(p[_ROW, b])
            ocv = lower_v[j] + step_v[j] * (x - i)
            half_ocv = ocv * 0.5
            if use_factor:
                f = factor[t * f_t, b * f_b]
                r = p[_R, b] * f
                inv_r = p[_INV_R, b] / f
            else:
                r = p[_R, b]
                inv_r = p[_INV_R, b]
            i_avail = min(max(s - p[_SOC_MIN, b], 0.0) * cpd, half_ocv * inv_r)
            d_limit = min(p[_DIS, b], i_avail * (ocv - r * i_avail))
            room = max(p[_SOC_MAX, b] - s, 0.0)
            i_room = room * cpd
            c_limit = min(min(room * p[_CLIM, b], p[_CHG, b]), i_room * (ocv + r * i_room))
            power = min(max(request, -c_limit), d_limit)
            current = power / (half_ocv + np.sqrt(max(half_ocv * half_ocv - r * power, 0.0)))
            s = min(max(s - current * dpc, 0.0), 1.0)
            soc[b] = s
            refused = max(power - request, 0.0)
            charger_cut = min(charger_w, refused)
            drop = current * r
            out[0, t, b] = v_mean
            out[1, t, b] = accel
            out[2, t, b] = inertial
            out[3, t, b] = grade
            out[4, t, b] = rolling
            out[5, t, b] = aero
            out[6, t, b] = wheel
            out[7, t, b] = omega
            out[8, t, b] = torque
            out[9, t, b] = traction
            out[10, t, b] = shortfall
            out[11, t, b] = regen_mech
            out[12, t, b] = friction
            out[13, t, b] = traction_el
            out[14, t, b] = regen_el
            out[15, t, b] = aux_w
            out[16, t, b] = s
            out[17, t, b] = current
            out[18, t, b] = ocv
            out[19, t, b] = ocv - drop
            out[20, t, b] = power
            out[21, t, b] = current * drop
            out[22, t, b] = max(request - power, 0.0)
            out[23, t, b] = charger_w - charger_cut
            out[24, t, b] = min(regen_el, refused - charger_cut)


def as_2d(x, n_steps: int, n_buses: int) -> np.ndarray:
    """``x`` (scalar, (N,), (T, N), (T, 1), (1, N)) as a contiguous 2-D float array of shape
    (1 or T, 1 or N) that broadcasts to (T, N) the way numpy would."""
    a = np.asarray(x, dtype=np.float64)
    if a.ndim < 2:
        a = a.reshape((1,) * (2 - a.ndim) + a.shape)
    np.broadcast_shapes(a.shape, (n_steps, n_buses))  # ValueError as numpy would raise it
    rows = n_steps if a.shape[0] == n_steps else 1
    cols = n_buses if a.shape[1] == n_buses else 1
    return _own(a[:rows, :cols])


def _own(a) -> np.ndarray:
    """A C-contiguous, writeable float array (one machine-code signature per call pattern: numba
    compiles read-only and strided arrays separately)."""
    a = np.ascontiguousarray(a, dtype=np.float64)
    return a if a.flags.writeable else a.copy()


def run_trace(v, dt, slope, headwind, aux, charger, factor, soc_start, block, ocv, *, resistance_at_end,
              speed_dependent_rolling, unlimited, shared_limits) -> dict:
    """The fused kernel over a trace: the dict of (T, N) arrays :func:`ebussim.energy.run_trace` returns."""
    v = _own(v)
    n_steps, n = v.shape[0] - 1, v.shape[1]
    out = np.empty((len(OUTPUTS), n_steps, n))
    use_factor = factor is not None
    _run_trace(v, as_2d(dt, n_steps, n), as_2d(slope, n_steps, n), as_2d(headwind, n_steps, n),
               as_2d(aux, n_steps, n), as_2d(charger, n_steps, n),
               as_2d(factor, n_steps, n) if use_factor else np.ones((1, 1)), use_factor,
               _own(np.broadcast_to(np.asarray(soc_start, dtype=np.float64), (n,))), block,
               _own(ocv.lower_v), _own(ocv.step_v),
               float(ocv.intervals), int(ocv.last_interval), resistance_at_end, speed_dependent_rolling, unlimited,
               shared_limits, out)
    return dict(zip(OUTPUTS, out))
