"""Cycle runner: one bus on one speed trace -> per-step table and summary.

``run_cycle`` evaluates the vectorised kernel over the whole trace (the elementwise stage at
once, the battery step by step) and books every energy flow, so that the summary closes:

    chemical_energy_kwh = terminal_energy_kwh + battery_loss_kwh
    terminal_energy_kwh = traction + auxiliaries - regen accepted - charger (- unmet)

(the names as defined once in :mod:`ebussim.simulation.series`; regeneration the battery
refused is in ``friction_brake_kwh``, as in the day's series).
"""

from __future__ import annotations

import csv
import dataclasses
import numbers
import warnings
from pathlib import Path

import numpy as np

from ebussim.constants import J_PER_KWH
from ebussim.dutycycle import duty_cycle_metrics
from ebussim.energy import KernelOptions, run_trace
from ebussim.energy.auxiliary import check_ambient_c, hvac_notices
from ebussim.energy.kernel import hvac_keywords, refused_regen_to_friction
from ebussim.errors import ParameterError
from ebussim.trace import Trace
from ebussim.vehicle import Vehicle

_STEP_COLUMNS = [
    "time_s", "dt_s", "speed_mps", "accel_mps2", "slope_rad", "distance_m",
    "inertial_force_n", "grade_force_n", "rolling_force_n", "aero_force_n", "wheel_power_w",
    "motor_speed_radps", "motor_torque_nm", "traction_power_w", "traction_shortfall_w",
    "regen_mech_power_w", "friction_brake_power_w", "traction_electric_w", "regen_electric_w",
    "regen_curtailed_w", "auxiliary_power_w", "terminal_power_w", "current_a", "ocv_v",
    "terminal_voltage_v", "loss_w", "unmet_power_w", "soc",
]


class CycleResult:
    """One cycle's result. ``steps``: one row per time step (a pandas DataFrame); ``summary``: the
    cycle's totals (a pandas Series); ``warnings``: the notes :func:`run_cycle` warned.

    The same numbers without pandas: ``columns`` (the per-step arrays, the columns of ``steps``)
    and ``summary_values`` (a dict). ``steps`` and ``summary`` are built from them on first use,
    so a caller that only prints the totals (``ebussim cycle``) never imports pandas (its import
    costs more than a bus-day's energy).
    """

    def __init__(self, columns: dict, summary_values: dict, warnings=()):
        self.columns = columns
        self.summary_values = summary_values
        self.warnings = list(warnings)
        self._steps = None
        self._summary = None

    @property
    def steps(self):
        if self._steps is None:
            import pandas as pd

            self._steps = pd.DataFrame(self.columns)
        return self._steps

    @property
    def summary(self):
        if self._summary is None:
            import pandas as pd

            self._summary = pd.Series(self.summary_values)
        return self._summary

    def write(self, out) -> Path:
        """The per-step table to ``out`` (``.parquet`` or ``.csv``) and the totals beside it,
        ``<stem>_summary.csv`` (a row per total, as ``summary.to_frame("value").to_csv``
        writes it); returns the summary's path.

        Written by pyarrow from :attr:`columns`, without pandas: on a 65,149-step day pandas'
        import and its CSV writer took 0.32 s and 1.23 s, pyarrow's 0.13 s and 0.16 s (the values
        read back bit for bit the same; a float with no fraction is written without ``.0``).
        """
        import pyarrow as pa

        out = Path(out)
        suffix = out.suffix.lower()
        if suffix not in (".parquet", ".csv"):
            raise ParameterError(f"{out}: use a .parquet or .csv file name for the per-step table")
        out.parent.mkdir(parents=True, exist_ok=True)
        table = pa.Table.from_arrays([_arrow_array(v) for v in self.columns.values()], names=list(self.columns))
        if suffix == ".parquet":
            import pyarrow.parquet as pq

            pq.write_table(table, out)
        else:
            import pyarrow.csv as pa_csv

            pa_csv.write_csv(table, out, pa_csv.WriteOptions(quoting_header="none"))
        summary_path = out.with_name(out.stem + "_summary.csv")
        with open(summary_path, "w", newline="", encoding="utf-8") as f:
            rows = csv.writer(f, lineterminator="\n")
            rows.writerow(["", "value"])
            for name, value in self.summary_values.items():
                rows.writerow([name, _csv_field(value)])
        return summary_path


def _arrow_array(values):
    """A float64 column as an Arrow array over the same memory. ``pa.array`` would do, but it
    imports pandas to check whether it was given pandas data (0.3 s)."""
    import pyarrow as pa

    a = np.asarray(values)
    if a.dtype != np.float64 or a.ndim != 1:
        return pa.array(a)
    a = np.ascontiguousarray(a)
    return pa.Array.from_buffers(pa.float64(), len(a), [None, pa.py_buffer(a)])


def _csv_field(value) -> str:
    """A total as pandas' CSV writer gives it: str(), and nothing for a missing value."""
    if value is None or (isinstance(value, numbers.Real) and not isinstance(value, numbers.Integral) and value != value):
        return ""
    return str(value)


#: Largest headwind taken [m/s]. Chosen: hurricane force starts at 32.7 m/s (Beaufort 12).
MAX_HEADWIND_MPS = 40.0


def check_operating_point(*, soc_start=0.9, ambient_c=20.0, headwind_mps=0.0) -> None:
    """Refuse a start SOC outside (0, 1], an ambient temperature outside
    :data:`~ebussim.energy.auxiliary.AMBIENT_RANGE_C` or a headwind beyond
    :data:`MAX_HEADWIND_MPS` (either way), with a :class:`ParameterError` naming the value."""
    if not (isinstance(soc_start, numbers.Real) and 0.0 < soc_start <= 1.0):
        raise ParameterError(f"soc_start = {soc_start!r}: must be in (0, 1], the state of charge as a fraction (0.9 = 90 %)")
    check_ambient_c(ambient_c)
    wind = np.asarray(headwind_mps, dtype=float) if isinstance(headwind_mps, (numbers.Real, np.ndarray)) else np.nan
    if not np.all(np.abs(wind) <= MAX_HEADWIND_MPS):  # NaN fails too
        raise ParameterError(
            f"headwind_mps = {headwind_mps!r}: give a wind speed in [-{MAX_HEADWIND_MPS:g}, {MAX_HEADWIND_MPS:g}] m/s "
            "(> 0 against the bus)"
        )


def run_cycle(
    trace: Trace,
    vehicle: Vehicle,
    *,
    passengers: float | str | None = None,
    ambient_c: float = 20.0,
    headwind_mps: float = 0.0,
    soc_start: float = 0.9,
    options: KernelOptions = KernelOptions(),
    efficiency_map=None,
    speed_dependent_rolling: bool | None = None,
) -> CycleResult:
    """Energy of ``vehicle`` driving ``trace``.

    Parameters
    ----------
    passengers : the load (:mod:`ebussim.load`): ``None`` the average occupancy, ``"full"`` the
        vehicle's full load (the reference's case), or a number of passengers.
    ambient_c : ambient temperature [degC] for the HVAC load.
    headwind_mps : constant wind against the direction of travel [m/s].
    soc_start : SOC at the start [-]. The default 0.9 leaves room for regeneration; a full
        battery (1.0) refuses it and the friction brakes take all braking.
    speed_dependent_rolling : if given, overrides ``options.speed_dependent_rolling`` (rolling
        resistance from eq. 1.2 instead of constant), so a caller needs no kernel options.
    """
    check_operating_point(soc_start=soc_start, ambient_c=ambient_c, headwind_mps=headwind_mps)
    if speed_dependent_rolling is not None:
        options = dataclasses.replace(options, speed_dependent_rolling=bool(speed_dependent_rolling))
    params = vehicle.bus_parameters(passengers, efficiency_map=efficiency_map)
    slope = trace.step_slope_rad()
    dt = trace.dt_s
    r = run_trace(
        params, trace.speed_mps, dt[:, None], slope_rad=slope[:, None], headwind_mps=headwind_mps,
        ambient_c=ambient_c, soc_start=soc_start, options=options,
    )
    cols = {k: r[k][:, 0] for k in r if k in _STEP_COLUMNS}
    cols["time_s"] = trace.time_s[1:]
    cols["dt_s"] = dt
    cols["slope_rad"] = slope
    cols["distance_m"] = np.cumsum(r["speed_mps"][:, 0] * dt)
    # Regeneration the battery refused is dissipated by the friction brakes (as in the day's series).
    cols.update(refused_regen_to_friction(cols))
    columns = {k: cols[k] for k in _STEP_COLUMNS if k != "regen_curtailed_w"}

    summary, notes = summary_values(columns, trace, vehicle, soc_start=soc_start, mass_kg=float(params.mass_kg[0]))
    notes = hvac_notices(ambient_c, [vehicle.vehicle_id], **hvac_keywords(params)) + notes
    for n in notes:
        warnings.warn(n)
    return CycleResult(columns, summary, notes)


#: The standard bus cycles of ``ebussim demo``.
DEMO_CYCLES = ("SORT1", "SORT2", "SORT3", "MANHATTAN", "OCC", "VECTO_URBAN_13M")


def cycle_table(vehicle: Vehicle, cycles=DEMO_CYCLES, **kw) -> "pd.DataFrame":
    """One row per shipped cycle (by name) that ``vehicle`` drives with :func:`run_cycle` (``kw``
    passed on): distance, battery energy, consumption, regeneration share of braking [%], minimum
    SOC [%] and kinetic intensity."""
    import pandas as pd

    from ebussim.trace import load_cycle

    rows = []
    for name in cycles:
        s = run_cycle(load_cycle(name), vehicle, **kw).summary
        rows.append({
            "cycle": name, "distance_km": s.distance_km, "chemical_energy_kwh": s.chemical_energy_kwh,
            "chemical_kwh_per_km": s.chemical_kwh_per_km, "terminal_kwh_per_km": s.terminal_kwh_per_km,
            "regen_share_pct": 100 * s.regen_share_of_braking, "min_soc_pct": 100 * s.min_soc,
            "kinetic_intensity_per_km": s.kinetic_intensity_per_km,
        })
    return pd.DataFrame(rows)


def summarise(steps, trace: Trace, vehicle: Vehicle, soc_start: float = 1.0, mass_kg: float = np.nan):
    """Totals of a per-step table (a DataFrame or a dict of arrays); returns the summary Series and warning texts."""
    import pandas as pd

    s, notes = summary_values(steps, trace, vehicle, soc_start=soc_start, mass_kg=mass_kg)
    return s, notes


def summary_values(steps, trace: Trace, vehicle: Vehicle, soc_start: float = 1.0, mass_kg: float = np.nan):
    """:func:`summarise` as a dict (no pandas): (totals, warning texts)."""
    col = {k: np.asarray(steps[k], dtype=float) for k in ("dt_s", "distance_m", "ocv_v", "current_a", "wheel_power_w",
                                                         "soc", "traction_shortfall_w")}
    dt = col["dt_s"]

    def kwh(name):
        return float(np.sum(np.asarray(steps[name], dtype=float) * dt) / J_PER_KWH)

    n_steps = len(dt)
    distance_km = float(col["distance_m"][-1] / 1000.0) if n_steps else 0.0
    chemical_kwh = float(np.sum(col["ocv_v"] * col["current_a"] * dt) / J_PER_KWH)
    terminal_kwh = kwh("terminal_power_w")
    braking_kwh = float(np.sum(np.maximum(-col["wheel_power_w"], 0.0) * dt) / J_PER_KWH)
    regen_kwh = kwh("regen_electric_w")
    regen_mech_kwh = kwh("regen_mech_power_w")
    metrics = duty_cycle_metrics(trace.time_s, trace.speed_mps, trace.elevation_m, trace.grade)
    s = {
        "cycle": trace.name,
        "vehicle": vehicle.vehicle_id,
        "mass_kg": mass_kg,
        "duration_s": trace.duration_s,
        "distance_km": distance_km,
        "chemical_energy_kwh": chemical_kwh,
        "chemical_kwh_per_km": chemical_kwh / distance_km if distance_km > 0 else np.nan,
        "terminal_energy_kwh": terminal_kwh,
        "terminal_kwh_per_km": terminal_kwh / distance_km if distance_km > 0 else np.nan,
        "traction_kwh": kwh("traction_electric_w"),
        "auxiliary_kwh": kwh("auxiliary_power_w"),
        "regen_kwh": regen_kwh,
        "battery_loss_kwh": kwh("loss_w"),
        "wheel_traction_kwh": kwh("traction_power_w"),
        "braking_kwh": braking_kwh,
        "friction_brake_kwh": kwh("friction_brake_power_w"),
        "regen_share_of_braking": regen_kwh / braking_kwh if braking_kwh > 0 else 0.0,
        "regen_mech_share_of_braking": regen_mech_kwh / braking_kwh if braking_kwh > 0 else 0.0,
        "soc_start": soc_start,
        "soc_end": float(col["soc"][-1]),
        "min_soc": float(min(soc_start, col["soc"].min())),
        "max_current_a": float(col["current_a"].max()),
        "min_current_a": float(col["current_a"].min()),
        "traction_shortfall_kwh": kwh("traction_shortfall_w"),
        "unmet_kwh": kwh("unmet_power_w"),
        "limited_steps": int(np.sum(col["traction_shortfall_w"] > 1e-6)),
        **metrics,
    }
    notes = []
    if s["limited_steps"]:
        notes.append(
            f"{trace.name}: the trace asks more than {vehicle.vehicle_id}'s motor can give in {s['limited_steps']} steps "
            f"({s['traction_shortfall_kwh']:.3f} kWh at the wheels not delivered); use the driver model to follow it within limits"
        )
    if s["unmet_kwh"] > 0:
        notes.append(
            f"{trace.name}: the battery could not deliver {s['unmet_kwh']:.3f} kWh (empty or over its C-rate); "
            f"SOC held at {s['min_soc']:.3f}"
        )
    return s, notes
