"""Electric drivetrain: motor speed and torque, torque/power limits, efficiency, regenerative braking.

Everything here is at the wheel-to-DC-bus boundary: mechanical wheel power in, electric power
at the battery terminals (before the battery's own losses) out. The drivetrain efficiency
lumps inverter, motor and gearbox (reference eq. 1.7/1.11 use one engine efficiency).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from ebussim.errors import ParameterError


def motor_speed_radps(speed_mps, *, gear_ratio, wheel_radius_m):
    """Motor shaft speed ``omega = v G / r_w`` [rad/s].

    Examples
    --------
    >>> round(float(motor_speed_radps(10.0, gear_ratio=22.6, wheel_radius_m=0.478)), 3)
    472.803
    """
    return np.asarray(speed_mps, dtype=float) * gear_ratio / wheel_radius_m


@dataclass(frozen=True)
class EfficiencyMap:
    """Drivetrain efficiency as a function of motor torque and speed, bilinearly interpolated.

    Parameters
    ----------
    torque_nm : 1-D array, increasing
        Absolute motor torque grid [N m] (the map is used for motoring and generating).
    speed_radps : 1-D array, increasing
        Motor speed grid [rad/s].
    efficiency : 2-D array, shape (len(torque_nm), len(speed_radps))
        Battery-to-wheel efficiency in (0, 1]. Points outside the grid take the nearest edge.
    """

    torque_nm: np.ndarray
    speed_radps: np.ndarray
    efficiency: np.ndarray

    def __post_init__(self):
        t = np.asarray(self.torque_nm, dtype=float)
        w = np.asarray(self.speed_radps, dtype=float)
        e = np.asarray(self.efficiency, dtype=float)
        if t.ndim != 1 or w.ndim != 1 or len(t) < 2 or len(w) < 2:
            raise ParameterError("EfficiencyMap: torque_nm and speed_radps must be 1-D with at least 2 points each")
        if np.any(np.diff(t) <= 0) or np.any(np.diff(w) <= 0):
            raise ParameterError("EfficiencyMap: torque_nm and speed_radps must be strictly increasing")
        if e.shape != (len(t), len(w)):
            raise ParameterError(
                f"EfficiencyMap: efficiency has shape {e.shape}, expected {(len(t), len(w))} (torque x speed)"
            )
        if not np.all((e > 0) & (e <= 1)):
            bad = e[~((e > 0) & (e <= 1))][0]
            raise ParameterError(f"EfficiencyMap: efficiency value {bad} outside (0, 1]; give fractions, not percent")
        for name, arr in (("torque_nm", t), ("speed_radps", w), ("efficiency", e)):
            arr = arr.copy()  # its own, read-only: a map is shared by parameter sets
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    def __call__(self, torque_nm, speed_radps):
        """Efficiency at ``(|torque|, speed)``."""
        t = np.clip(np.abs(torque_nm), self.torque_nm[0], self.torque_nm[-1])
        w = np.clip(np.abs(speed_radps), self.speed_radps[0], self.speed_radps[-1])
        i = np.clip(np.searchsorted(self.torque_nm, t) - 1, 0, len(self.torque_nm) - 2)
        j = np.clip(np.searchsorted(self.speed_radps, w) - 1, 0, len(self.speed_radps) - 2)
        t0, t1 = self.torque_nm[i], self.torque_nm[i + 1]
        w0, w1 = self.speed_radps[j], self.speed_radps[j + 1]
        ft = (t - t0) / (t1 - t0)
        fw = (w - w0) / (w1 - w0)
        e = self.efficiency
        return (
            e[i, j] * (1 - ft) * (1 - fw)
            + e[i + 1, j] * ft * (1 - fw)
            + e[i, j + 1] * (1 - ft) * fw
            + e[i + 1, j + 1] * ft * fw
        )

    @classmethod
    def from_loss_model(
        cls,
        *,
        max_torque_nm,
        max_speed_radps,
        copper_loss_coefficient_w_per_nm2=0.01,
        iron_loss_coefficient_w_per_radps=2.0,
        windage_loss_coefficient_w_per_radps3=1e-6,
        constant_loss_w=300.0,
        gearbox_efficiency=0.97,
        points=21,
        floor=0.5,
    ):
        """Map from a textbook loss model of a permanent-magnet motor and inverter.

        ``P_loss = k_c T^2 + k_i omega + k_w omega^3 + C``, efficiency
        ``eta = gearbox * P_mech / (P_mech + P_loss)`` (Larminie & Lowry, *Electric Vehicle
        Technology Explained*, ch. 7), floored at ``floor`` near zero power. The default
        coefficients are illustrative, not fitted to a motor; use a measured map when you have one.
        """
        t = np.linspace(0.0, max_torque_nm, points)
        w = np.linspace(0.0, max_speed_radps, points)
        tt, ww = np.meshgrid(t, w, indexing="ij")
        p_mech = tt * ww
        loss = (
            copper_loss_coefficient_w_per_nm2 * tt**2
            + iron_loss_coefficient_w_per_radps * ww
            + windage_loss_coefficient_w_per_radps3 * ww**3
            + constant_loss_w
        )
        with np.errstate(invalid="ignore", divide="ignore"):
            eta = gearbox_efficiency * np.where(p_mech > 0, p_mech / (p_mech + loss), 0.0)
        return cls(t, w, np.clip(eta, floor, 1.0))


class Drive(NamedTuple):
    """Per-step drivetrain result. Powers are >= 0 except ``motor_torque_nm`` (signed)."""

    motor_speed_radps: np.ndarray
    motor_torque_nm: np.ndarray  # > 0 motoring, < 0 generating (regenerative braking)
    traction_power_w: np.ndarray  # mechanical power the motor delivers to the wheels
    traction_shortfall_w: np.ndarray  # demanded wheel power beyond the motor's limits
    regen_mech_power_w: np.ndarray  # braking power taken by the motor as generator
    friction_brake_power_w: np.ndarray  # braking power dissipated by the friction brakes
    traction_electric_w: np.ndarray  # electric power drawn for traction
    regen_electric_w: np.ndarray  # electric power returned by regeneration
    efficiency: np.ndarray  # drivetrain efficiency used this step


def drivetrain(
    wheel_power_w,
    speed_mps,
    *,
    gear_ratio,
    wheel_radius_m,
    motor_max_torque_nm,
    motor_max_power_w,
    regen_max_torque_nm,
    regen_max_power_w,
    drivetrain_efficiency,
    regen_efficiency,
    regen_share,
    regen_min_speed_mps,
    efficiency_map: EfficiencyMap | None = None,
    unlimited=False,
) -> Drive:
    """Turn wheel power into motor torque and electric power, with limits and regeneration.

    Parameters
    ----------
    wheel_power_w : array_like
        Mechanical power the wheels need to follow the trace [W]; negative while braking.
    speed_mps : array_like
        Vehicle speed over the step [m/s] (the step mean).
    motor_max_torque_nm, motor_max_power_w : array_like
        Motoring limits at the motor shaft; available power is ``min(P_max, T_max omega)``.
    regen_max_torque_nm, regen_max_power_w : array_like
        Generating limits; braking power above them goes to the friction brakes.
    drivetrain_efficiency : array_like
        Battery-to-wheel efficiency while motoring [-]; replaced by ``efficiency_map`` if given.
    regen_efficiency : array_like
        Wheel-to-battery efficiency while generating [-]; replaced by ``efficiency_map`` if given.
    regen_share : array_like
        Share of the braking power the brake blending asks of the motor [-], in [0, 1].
    regen_min_speed_mps : array_like
        Below this speed the motor does not regenerate (friction brakes stop the bus).
    unlimited : bool
        Ignore torque and power limits (ideal powertrain, for verification).

    Returns
    -------
    Drive
        Recovered electric energy is ``regen_share * eta * braking power`` at most, so it can
        never exceed the braking energy the road-load model releases.
    """
    c = drive_constants(
        gear_ratio=gear_ratio,
        wheel_radius_m=wheel_radius_m,
        motor_max_torque_nm=motor_max_torque_nm,
        motor_max_power_w=motor_max_power_w,
        regen_max_torque_nm=regen_max_torque_nm,
        regen_max_power_w=regen_max_power_w,
        drivetrain_efficiency=drivetrain_efficiency,
        regen_efficiency=regen_efficiency,
        regen_share=regen_share,
        regen_min_speed_mps=regen_min_speed_mps,
    )
    p = np.asarray(wheel_power_w, dtype=float)
    v = np.asarray(speed_mps, dtype=float)
    return drive(p, v, c, efficiency_map, unlimited)


class DriveConstants(NamedTuple):
    """Per-vehicle drivetrain data for :func:`drive`; the kernel builds it once per fleet (internal)."""

    motor_speed_per_speed: np.ndarray  # G / r_w [rad/m]
    motor_max_torque_nm: np.ndarray
    motor_max_power_w: np.ndarray
    regen_max_torque_nm: np.ndarray
    regen_max_power_w: np.ndarray
    drivetrain_efficiency: np.ndarray
    regen_efficiency: np.ndarray
    regen_share: np.ndarray
    regen_min_speed_mps: np.ndarray
    shared_limits: bool  # generating limits equal the motoring limits for every bus (the class default)


def drive_constants(
    *, gear_ratio, wheel_radius_m, motor_max_torque_nm, motor_max_power_w, regen_max_torque_nm, regen_max_power_w,
    drivetrain_efficiency, regen_efficiency, regen_share, regen_min_speed_mps,
) -> DriveConstants:
    shared = limits_shared(regen_max_torque_nm=regen_max_torque_nm, motor_max_torque_nm=motor_max_torque_nm,
                           regen_max_power_w=regen_max_power_w, motor_max_power_w=motor_max_power_w)
    return DriveConstants(
        gear_ratio / wheel_radius_m, motor_max_torque_nm, motor_max_power_w, regen_max_torque_nm, regen_max_power_w,
        drivetrain_efficiency, regen_efficiency, regen_share, regen_min_speed_mps, shared,
    )


def limits_shared(*, regen_max_torque_nm, motor_max_torque_nm, regen_max_power_w, motor_max_power_w) -> bool:
    """Every bus's generating limits equal its motoring limits (:attr:`DriveConstants.shared_limits`)."""
    return bool(np.all(regen_max_torque_nm == motor_max_torque_nm) and np.all(regen_max_power_w == motor_max_power_w))


# 0-d array operands: numpy converts a Python float operand on every call, which costs about
# half as much again as the operation itself on a hundred buses.
_ZERO = np.array(0.0)
_MIN_MOTOR_SPEED = np.array(1e-9)  # [rad/s]; below it the motor counts as stopped
for _c in (_ZERO, _MIN_MOTOR_SPEED):
    _c.flags.writeable = False


def drive(p, v, c: DriveConstants, efficiency_map: EfficiencyMap | None = None, unlimited=False, with_efficiency=True) -> Drive:
    """:func:`drivetrain` with precomputed constants; ``p`` and ``v`` must be float ndarrays.

    ``with_efficiency=False`` leaves ``Drive.efficiency`` as None when no map is given (the
    kernel does not report it).
    """
    omega = v * c.motor_speed_per_speed
    # Wheel force -> motor torque via the mean speed; at standstill there is no torque demand.
    moving = omega > _MIN_MOTOR_SPEED
    # Divisor for the torques; where the motor stands the quotient is replaced by 0 below.
    safe_omega = np.maximum(omega, _MIN_MOTOR_SPEED)

    drive_p = np.maximum(p, _ZERO)
    brake_p = np.maximum(-p, _ZERO)
    if unlimited:
        traction = drive_p
        regen_cap = brake_p
    else:
        motor_limit = np.minimum(c.motor_max_power_w, c.motor_max_torque_nm * omega)
        traction = np.minimum(drive_p, motor_limit)
        if c.shared_limits:
            regen_cap = motor_limit
        else:
            regen_cap = np.minimum(c.regen_max_power_w, c.regen_max_torque_nm * omega)
    shortfall = drive_p - traction
    regen_mech = np.where(v >= c.regen_min_speed_mps, np.minimum(brake_p * c.regen_share, regen_cap), _ZERO)
    friction = brake_p - regen_mech

    motor_torque = np.where(moving, (traction - regen_mech) / safe_omega, _ZERO)
    if efficiency_map is not None:
        demand_torque = np.where(moving, p / safe_omega, _ZERO)
        eta = efficiency_map(demand_torque, omega)
        eta_drive = eta
        eta_regen = eta
    else:
        eta_drive = c.drivetrain_efficiency
        eta_regen = c.regen_efficiency
        eta = np.where(p >= 0.0, eta_drive, eta_regen) * np.ones_like(p) if with_efficiency else None
    if type(omega) is np.ndarray and omega.shape == p.shape:
        motor_speed = omega  # already one value per bus (and step): no broadcast copy needed
    else:
        motor_speed = omega * np.ones_like(p)
    return Drive(
        motor_speed_radps=motor_speed,
        motor_torque_nm=motor_torque,
        traction_power_w=traction,
        traction_shortfall_w=shortfall,
        regen_mech_power_w=regen_mech,
        friction_brake_power_w=friction,
        traction_electric_w=traction / eta_drive,
        regen_electric_w=regen_mech * eta_regen,
        efficiency=eta,
    )
