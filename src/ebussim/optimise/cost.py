"""Yearly cost of a charging variant: bus batteries, charging stations, grid access, electricity.

This is the cost model of the reference document's Monte-Carlo optimiser (chapter 6): the
MathCAD routines ``TCO_Battery`` (Figure 11) and ``TCO_ChargingInfra`` (Figure 12), written as
plain numpy functions. Every function is elementwise and broadcasts, so one call prices 10^6
variants (V) x stations or lines (S) at once; no cost function loops in Python (only the optional
BLAST-Lite calibration, :func:`blast_cycle_life`, does).

Units: energy [kWh], power [kW], time [h], money [EUR], costs per year [EUR/year]; the C-rate
is power over capacity [1/h]. All costs are straight-line depreciation without interest, as in
the reference: capital cost / depreciation period.

Validation: the public functions check their inputs (typed :class:`~ebussim.errors.ParameterError`
naming the function, the argument, the first bad element and the fix) unless called with
``validate=False``; the checks are vectorised and cost a few passes over the arrays. Stations that
a variant does not build are priced through the ``used`` mask of
:func:`infrastructure_tco_eur_per_year` (cost 0, their power is not looked at) rather than by
passing a power of 0, which is refused.

References
----------
.. [1] PLATON D4.2, *Efficient simulation*, ch. 6 (``shared/reference/platon-d4.2-efficient-simulation.md``).
.. [2] P. A. Nelson, K. G. Gallagher, I. Bloom, D. W. Dees, *Modeling the Performance and Cost of
   Lithium-Ion Batteries for Electric-Drive Vehicles* (BatPaC), Argonne National Laboratory
   ANL-11/32, 2011.
.. [3] A. Hoke, A. Brissette, K. Smith, A. Pratt, D. Maksimovic, "Accounting for lithium-ion
   battery degradation in electric vehicle charging optimization", IEEE J. Emerg. Sel. Topics
   Power Electron. 2(3), 691-700, 2014.
.. [4] Eurostat, *Electricity price statistics* (Statistics Explained, nrg_pc_205), editions
   2018-2020: non-household prices excluding VAT between 0.06 and 0.18 EUR/kWh across the EU.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import NamedTuple

import numpy as np

from ebussim.errors import ParameterError

#: Hours in a (non-leap) calendar year; what the reference's ``Jahr`` stands for in ``t_use``.
HOURS_PER_YEAR = 8760.0


@dataclass(frozen=True)
class CostAssumptions:
    """Every constant of the cost model; the defaults are the reference's values [1]_.

    Values the reference does not give are marked *chosen* below; see the notes for why.

    Parameters
    ----------
    pole_cost_eur_per_kw, pole_reference_power_kw, pole_scale_exponent, pole_depreciation_years
        Charging pole (pantograph or contact): 5,000 EUR/kW at 400 kW, scaled with
        ``(P / 400 kW)^0.4``, depreciated over 20 years (reference Figure 12).
    transformer_cost_eur_per_kw, transformer_reference_power_kw
        Transformer: 1,600 EUR/kW at 100 kW (reference Figure 12) ...
    transformer_scale_exponent, transformer_depreciation_years
        ... scaled with ``(P / 100 kW)^0.5``, depreciated over 25 years.
    cable_cost_eur_per_m, cable_depreciation_years
        Cable from transformer to pole: 3,200 EUR/m over 25 years.
    terminal_cable_length_m, intermediate_cable_length_m
        10 m at a terminal stop, 20 m at an intermediate stop (one pole each direction).
    terminal_poles, intermediate_poles
        1 pole at a terminal, 2 at an intermediate stop (one per direction, one shared
        transformer).
    grid_fee_high_eur_per_kw_per_year, grid_fee_low_eur_per_kw_per_year, grid_fee_threshold_h_per_year
        Grid access: 70 EUR/(kW year) if the station is used more than 2,500 h/year, else 15.
    battery_integration_eur_per_kwh
        Fixed integration cost of the battery: 50 EUR/kWh.
    battery_calendar_life_years
        Calendar life that caps the cycle life: 10 years.
    battery_cost_c_rate_points, battery_cost_eur_per_kwh_points
        *Chosen*: table of specific battery cost [EUR/kWh] against C-rate [1/h], piecewise
        linear (reference Figure 9, after BatPaC [2]_; the figure's values are not in the text).
    battery_cost_floor_c_rate
        C-rate whose cost is the minimum (0.5 C): the reference prices a battery at
        ``max(specAkkuCost(C), specAkkuCost(0.5))``.
    cycle_life_at_full_dod, cycle_life_dod_exponent
        *Chosen*: ``N(DoD) = N_100 DoD^-k`` with ``N_100 = 3,000`` full cycles and ``k = 1.5``
        (reference Figure 8, after Hoke et al. [3]_).
    charging_loss_per_c_rate_h, charging_efficiency_min
        *Chosen*: ``eta(C) = max(1 - k_loss C, eta_min)`` with ``k_loss = 0.02 h`` and
        ``eta_min = 0.7``.
    electricity_eur_per_kwh
        *Chosen*: 0.15 EUR/kWh (the reference has ``p_el`` but no value).
    operating_hours_per_year
        *Chosen*: ``b_op`` = 18 h/day x 365 days = 6,570 h/year.
    operating_days_per_year
        *Chosen*: 365, the days a simulated day stands for when the block-based model
        (:mod:`ebussim.optimise.block_plan`) annualises its energy, cycles and station use (the
        same 365 days as ``b_op``).

    Notes
    -----
    Where the reference is silent:

    * **Battery cost table** (Figure 9 is only an image): 300, 310, 340, 400, 470, 620 EUR/kWh at
      0.5, 1, 2, 4, 6, 10 C. The shape follows BatPaC [2]_ (pack cost per kWh rises with the
      power-to-energy ratio, slowly for energy cells and steeply for power cells, because thinner
      electrodes need more current collector and separator per kWh); the level is a 2018-era
      traction pack. Above the last point the cost continues with the last segment's slope, so
      a faster battery never becomes cheaper.
    * **Cycle life** (Figure 8 is only an image): ``N(DoD) = 3,000 DoD^-1.5`` full cycles to end
      of life. A power law ("Woehler curve") is the usual reading of cycle-life-versus-DoD data
      such as Hoke et al.'s [3]_; ``N_100 = 3,000`` is a commercial LFP/NMC traction cell and
      ``k = 1.5`` gives ~95,000 cycles at 10 % DoD. With ``k > 1`` shallower cycling lengthens
      life more than it enlarges the battery, which is why the reference finds a low optimal DoD.
      NREL's BLAST-Lite cell models (:func:`blast_cycle_life` + :func:`fit_cycle_life_power_law`,
      1 C, 25 degC) give ``k`` = 1.0 for their 250 Ah LFP cell and about 2 for their NMC622 and
      NMC111 cells; 1.5 lies between. Calibrate to a chosen cell with those two functions.
    * **Charging efficiency** (the reference names Ohm's losses but no values): the loss of a
      battery with internal resistance ``R`` is ``I R / V`` of the power, and ``I`` is
      proportional to the C-rate, so ``eta = 1 - k_loss C``. ``k_loss = 0.02 h`` is a 2 %
      resistive drop at 1 C (e.g. 1 mOhm x 60 A on a 60 Ah, 3.3 V cell); the floor of 0.7 keeps
      the electricity bill finite for the extreme C-rates a Monte-Carlo draw can produce.
    * **Electricity price**: 0.15 EUR/kWh, the upper end of EU non-household prices excluding
      VAT in 2018-2020 (Eurostat [4]_). Those prices include network charges that the model
      also bills as grid access per kW; lower it to avoid counting them twice.
    * **Operating hours**: 18 h/day, the length of the full-day duty cycle in the reference's
      chapter 5 (Figure 6: 18.1 h), x 365 days.
    """

    pole_cost_eur_per_kw: float = 5000.0
    pole_reference_power_kw: float = 400.0
    pole_scale_exponent: float = 0.4
    pole_depreciation_years: float = 20.0
    transformer_cost_eur_per_kw: float = 1600.0
    transformer_reference_power_kw: float = 100.0
    transformer_scale_exponent: float = 0.5
    transformer_depreciation_years: float = 25.0
    cable_cost_eur_per_m: float = 3200.0
    cable_depreciation_years: float = 25.0
    terminal_cable_length_m: float = 10.0
    intermediate_cable_length_m: float = 20.0
    terminal_poles: int = 1
    intermediate_poles: int = 2
    grid_fee_high_eur_per_kw_per_year: float = 70.0
    grid_fee_low_eur_per_kw_per_year: float = 15.0
    grid_fee_threshold_h_per_year: float = 2500.0
    battery_integration_eur_per_kwh: float = 50.0
    battery_calendar_life_years: float = 10.0
    battery_cost_c_rate_points: tuple = (0.5, 1.0, 2.0, 4.0, 6.0, 10.0)
    battery_cost_eur_per_kwh_points: tuple = (300.0, 310.0, 340.0, 400.0, 470.0, 620.0)
    battery_cost_floor_c_rate: float = 0.5
    cycle_life_at_full_dod: float = 3000.0
    cycle_life_dod_exponent: float = 1.5
    charging_loss_per_c_rate_h: float = 0.02
    charging_efficiency_min: float = 0.7
    electricity_eur_per_kwh: float = 0.15
    operating_hours_per_year: float = 18.0 * 365.0
    operating_days_per_year: float = 365.0

    def __post_init__(self):
        problems = []
        for f in fields(self):
            if f.name.endswith("_points"):
                continue
            value = getattr(self, f.name)
            try:
                x = float(value)
            except (TypeError, ValueError):
                problems.append(f"{f.name} = {value!r}: give a single number")
                continue
            lo, lo_open, hi = _ASSUMPTION_BOUNDS.get(f.name, (0.0, False, math.inf))
            ok = math.isfinite(x) and (x > lo if lo_open else x >= lo) and x <= hi
            if f.name.endswith("_poles") and ok and (x != int(x) or x < 1):
                problems.append(f"{f.name} = {value!r}: give a whole number of poles >= 1")
                continue
            if not ok:
                interval = ("(" if lo_open else "[") + f"{lo:g}, " + ("inf)" if math.isinf(hi) else f"{hi:g}]")
                problems.append(f"{f.name} = {value!r}: must be finite and in {interval}")
                continue
            object.__setattr__(self, f.name, int(x) if f.name.endswith("_poles") else x)
        problems += self._check_cost_table()
        if problems:
            n = len(problems)
            raise ParameterError(f"CostAssumptions: {n} problem{'s' if n > 1 else ''}: " + "; ".join(problems))

    def _check_cost_table(self) -> list[str]:
        try:
            c = np.asarray(self.battery_cost_c_rate_points, dtype=float)
            cost = np.asarray(self.battery_cost_eur_per_kwh_points, dtype=float)
        except (TypeError, ValueError):
            return ["battery_cost_*_points: give two sequences of numbers"]
        if c.ndim != 1 or cost.shape != c.shape or c.size < 2:
            return [
                f"battery_cost_c_rate_points has {c.size} values and battery_cost_eur_per_kwh_points "
                f"{cost.size}: give two 1-D sequences of the same length, at least 2 points"
            ]
        problems = []
        if not (np.all(np.isfinite(c)) and c[0] >= 0 and np.all(np.diff(c) > 0)):
            problems.append(
                f"battery_cost_c_rate_points = {tuple(c.tolist())}: must be finite, >= 0 and strictly increasing"
            )
        if not (np.all(np.isfinite(cost)) and np.all(cost >= 0)):
            problems.append(f"battery_cost_eur_per_kwh_points = {tuple(cost.tolist())}: must be finite and >= 0")
        if not problems:
            # Stored as tuples so the frozen dataclass stays hashable and immutable.
            object.__setattr__(self, "battery_cost_c_rate_points", tuple(c.tolist()))
            object.__setattr__(self, "battery_cost_eur_per_kwh_points", tuple(cost.tolist()))
        return problems

    @property
    def pole_cost_at_reference_eur(self) -> float:
        """``cost_ch = 5,000 EUR/kW x 400 kW`` = 2,000,000 EUR for one 400 kW pole (reference, literally)."""
        return self.pole_cost_eur_per_kw * self.pole_reference_power_kw

    @property
    def transformer_cost_at_reference_eur(self) -> float:
        """``cost_trafo = 1,600 EUR/kW x 100 kW`` = 160,000 EUR for a 100 kW transformer."""
        return self.transformer_cost_eur_per_kw * self.transformer_reference_power_kw


# (lower bound, lower bound excluded, upper bound); fields not listed: [0, inf).
_ASSUMPTION_BOUNDS = {
    "pole_reference_power_kw": (0.0, True, math.inf),
    "transformer_reference_power_kw": (0.0, True, math.inf),
    "pole_depreciation_years": (0.0, True, math.inf),
    "transformer_depreciation_years": (0.0, True, math.inf),
    "cable_depreciation_years": (0.0, True, math.inf),
    "battery_calendar_life_years": (0.0, True, math.inf),
    "cycle_life_at_full_dod": (0.0, True, math.inf),
    "charging_efficiency_min": (0.0, True, 1.0),
    "operating_hours_per_year": (0.0, True, 8784.0),  # a leap year
    "operating_days_per_year": (0.0, True, 366.0),
}

DEFAULT_ASSUMPTIONS = CostAssumptions()


# --------------------------------------------------------------------------------------------
# Input checks
# --------------------------------------------------------------------------------------------


def _checked(func, name, value, *, lo=None, lo_open=False, hi=None, allow_inf=False, fix=""):
    """``value`` as a float array; ParameterError naming the first element out of range."""
    try:
        x = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(f"{func}: {name} = {value!r}: give a number or an array of numbers") from None
    bad = np.isnan(x) if allow_inf else ~np.isfinite(x)
    if lo is not None:
        bad |= (x <= lo) if lo_open else (x < lo)
    if hi is not None:
        bad |= x > hi
    if bad.any():
        idx = np.unravel_index(int(np.argmax(bad)), bad.shape) if bad.ndim else ()
        where = f"[{', '.join(str(int(i)) for i in idx)}]" if bad.ndim else ""
        n_bad = int(bad.sum())
        more = f" ({n_bad} bad values)" if n_bad > 1 else ""
        if lo is None:
            rule = f"must be <= {hi:g}"
        else:
            upper = f"{hi:g}]" if hi is not None else "inf)"
            rule = "must be in " + ("(" if lo_open else "[") + f"{lo:g}, " + upper
        raise ParameterError(f"{func}: {name}{where} = {float(x[idx])!r}{more}: {rule}; {fix}")
    return x


def _check_dod(func, dod):
    return _checked(func, "dod", dod, lo=0.0, lo_open=True, hi=1.0,
                    fix="give the depth of discharge as a fraction of the capacity (0.3 for 30 %)")


def _check_trip_energy(func, value):
    return _check_positive(func, "trip_energy_kwh", value, "the energy per trip in kWh")


def _check_charge_time(func, value):
    return _check_positive(func, "charge_time_h", value, "the time at the charger in hours")


def _check_tour_time(func, value):
    return _check_positive(func, "tour_time_h", value, "the time between two charges in hours")


def _check_c_rate(func, value):
    return _check_non_negative(func, "c_rate", value, "the C-rate in 1/h")


def _check_positive(func, name, value, what):
    return _checked(func, name, value, lo=0.0, lo_open=True, fix=f"give {what} > 0")


def _check_non_negative(func, name, value, what):
    return _checked(func, name, value, lo=0.0, fix=f"give {what} >= 0")


# --------------------------------------------------------------------------------------------
# Battery (reference Figure 11, TCO_Battery)
# --------------------------------------------------------------------------------------------


def charging_power_kw(trip_energy_kwh, charge_time_h, *, validate=True):
    """Charging power that puts back one trip's energy in the charging time [kW].

    ``P_lade = E_trip / t_lade`` (reference Figures 11 and 12): constant power over the dwell.

    Parameters
    ----------
    trip_energy_kwh : array_like
        Energy used between two charges [kWh], > 0.
    charge_time_h : array_like
        Time at the charger per charge [h], > 0.

    Examples
    --------
    10 kWh in 3 minutes:

    >>> float(charging_power_kw(10.0, 0.05))
    200.0
    """
    if validate:
        trip_energy_kwh = _check_trip_energy("charging_power_kw", trip_energy_kwh)
        charge_time_h = _check_charge_time("charging_power_kw", charge_time_h)
    return np.asarray(trip_energy_kwh, dtype=float) / charge_time_h


def battery_size_kwh(trip_energy_kwh, dod, *, validate=True):
    """Battery capacity for which one trip is a discharge of depth ``dod`` [kWh].

    ``E_bat = E_trip / DoD`` (reference Figure 11).

    Parameters
    ----------
    trip_energy_kwh : array_like
        Energy used between two charges [kWh], > 0.
    dod : array_like
        Depth of discharge per trip, a fraction in (0, 1].

    Examples
    --------
    >>> float(battery_size_kwh(30.0, 0.25))
    120.0
    """
    if validate:
        trip_energy_kwh = _check_trip_energy("battery_size_kwh", trip_energy_kwh)
        dod = _check_dod("battery_size_kwh", dod)
    return np.asarray(trip_energy_kwh, dtype=float) / dod


def c_rate(power_kw, battery_kwh, *, validate=True):
    """C-rate of charging: power over capacity [1/h].

    ``C_bat = P_lade / E_bat`` (reference Figure 11). The reference multiplies it by ``h`` before
    the cost look-up only to make it dimensionless; here the C-rate is a number in 1/h.

    Parameters
    ----------
    power_kw : array_like
        Charging power [kW], >= 0.
    battery_kwh : array_like
        Battery capacity [kWh], > 0.

    Examples
    --------
    >>> float(c_rate(200.0, 120.0))
    1.6666666666666667
    """
    f = "c_rate"
    p = _check_non_negative(f, "power_kw", power_kw, "the charging power in kW") if validate else power_kw
    b = _check_positive(f, "battery_kwh", battery_kwh, "the battery capacity in kWh") if validate else battery_kwh
    return np.asarray(p, dtype=float) / b


def cycle_life(dod, a: CostAssumptions = DEFAULT_ASSUMPTIONS, *, validate=True):
    """Number of cycles of depth ``dod`` to end of life [-].

    ``N(DoD) = N_100 DoD^-k`` (reference Figure 8 after Hoke et al. [3]_; ``N_100`` and ``k`` are
    chosen, see :class:`CostAssumptions`).

    Parameters
    ----------
    dod : array_like
        Depth of discharge per cycle, a fraction in (0, 1].

    Examples
    --------
    >>> float(cycle_life(1.0)), round(float(cycle_life(0.25)))
    (3000.0, 24000)
    """
    d = _check_dod("cycle_life", dod) if validate else np.asarray(dod, dtype=float)
    return a.cycle_life_at_full_dod * d ** -a.cycle_life_dod_exponent


def battery_life_years(dod, cycles_per_year, a: CostAssumptions = DEFAULT_ASSUMPTIONS, *, validate=True):
    """Service life of the battery: cycle life or calendar life, whichever ends first [year].

    ``life = min(N(DoD) / cycles_per_year, calendar_life)`` (reference ``lifespan_bat``, sec. 6.2:
    "the calendric lifespan (10 years was assumed) limits the number of cycles").

    Parameters
    ----------
    dod : array_like
        Depth of discharge per cycle, a fraction in (0, 1].
    cycles_per_year : array_like
        Charge cycles per year [1/year], >= 0; 0 gives the calendar life.

    Examples
    --------
    24,000 cycles at 25 % DoD, used 6,570 times a year, last 3.65 years; used 100 times a year,
    the calendar life of 10 years ends first:

    >>> [round(float(x), 3) for x in battery_life_years(0.25, [6570.0, 100.0])]
    [3.653, 10.0]
    """
    f = "battery_life_years"
    if validate:
        dod = _check_dod(f, dod)
        cycles_per_year = _check_non_negative(f, "cycles_per_year", cycles_per_year, "the charge cycles per year")
    n = cycle_life(dod, a, validate=False)
    cpy = np.asarray(cycles_per_year, dtype=float)
    with np.errstate(divide="ignore"):
        cycle_limited = n / cpy  # inf where the battery is never cycled: the calendar life rules
    return np.minimum(cycle_limited, a.battery_calendar_life_years)


def specific_battery_cost_eur_per_kwh(c_rate, a: CostAssumptions = DEFAULT_ASSUMPTIONS, *, validate=True):
    """Battery price per kWh for the C-rate it must take [EUR/kWh], without integration.

    ``max(spec(C), spec(C_floor))`` with ``C_floor`` = 0.5 C (reference Figure 11:
    ``max(specAkkuCost(C_bat h), specAkkuCost(0.5))``), where ``spec`` interpolates the table
    ``a.battery_cost_c_rate_points`` / ``a.battery_cost_eur_per_kwh_points`` linearly, is flat
    below its first point and continues with its last slope above its last point.

    Parameters
    ----------
    c_rate : array_like
        Charging C-rate [1/h], >= 0.

    Examples
    --------
    Flat at the 0.5 C price below 0.5 C, then along the table (chosen values, see
    :class:`CostAssumptions`):

    >>> specific_battery_cost_eur_per_kwh([0.1, 0.5, 1.5, 12.0]).tolist()
    [300.0, 300.0, 325.0, 695.0]
    """
    c = _check_c_rate("specific_battery_cost_eur_per_kwh", c_rate) if validate else np.asarray(c_rate, dtype=float)
    spec = _battery_cost_table(c, a)
    floor = _battery_cost_table(np.array(a.battery_cost_floor_c_rate), a)
    return np.maximum(spec, floor)


def _battery_cost_table(c, a):
    xs = np.asarray(a.battery_cost_c_rate_points)
    ys = np.asarray(a.battery_cost_eur_per_kwh_points)
    inside = np.interp(c, xs, ys)  # flat below the first point
    slope = (ys[-1] - ys[-2]) / (xs[-1] - xs[-2])
    return np.where(c > xs[-1], ys[-1] + slope * (c - xs[-1]), inside)


def charging_efficiency(c_rate, a: CostAssumptions = DEFAULT_ASSUMPTIONS, *, validate=True):
    """Share of the grid energy that ends up in the battery when charging at ``c_rate`` [-].

    ``eta(C) = max(1 - k_loss C, eta_min)``: the resistive loss ``I^2 R`` is a share ``I R / V`` of
    the power and the current is proportional to the C-rate (the reference's "charging losses
    depending on the C-rate (Ohm's losses)", sec. 6; ``k_loss`` and ``eta_min`` are chosen, see
    :class:`CostAssumptions`).

    Parameters
    ----------
    c_rate : array_like
        Charging C-rate [1/h], >= 0.

    Examples
    --------
    >>> charging_efficiency([0.0, 2.0, 100.0]).tolist()
    [1.0, 0.96, 0.7]
    """
    c = _check_c_rate("charging_efficiency", c_rate) if validate else np.asarray(c_rate, dtype=float)
    return np.maximum(1.0 - a.charging_loss_per_c_rate_h * c, a.charging_efficiency_min)


def buses_in_circulation(tour_time_h, headway_h, *, validate=True):
    """Buses needed to run a line at a headway: ``ceil(t_tour / t_head)`` [-].

    A helper for the ``n_buses`` argument of :func:`battery_tco_eur_per_year`. A ratio within
    1e-9 of a whole number is not rounded up, so 1 h / 10 min is 6 buses, not 7.

    Examples
    --------
    >>> buses_in_circulation([1.0, 1.05], 1 / 6).tolist()
    [6.0, 7.0]
    """
    f = "buses_in_circulation"
    if validate:
        tour_time_h = _check_tour_time(f, tour_time_h)
        headway_h = _check_positive(f, "headway_h", headway_h, "the headway in hours")
    return np.ceil(np.asarray(tour_time_h, dtype=float) / headway_h - 1e-9)


class BatteryTco(NamedTuple):
    """Result of :func:`battery_tco_eur_per_year`; the money is for all ``n_buses`` buses."""

    battery_kwh: np.ndarray  # capacity of one bus's battery
    power_kw: np.ndarray  # charging power
    c_rate: np.ndarray  # [1/h]
    life_years: np.ndarray  # service life of one battery
    battery_eur_per_year: np.ndarray  # depreciation of the batteries incl. integration
    electricity_eur_per_year: np.ndarray  # grid energy, charging losses included
    total_eur_per_year: np.ndarray  # battery + electricity


def battery_tco_eur_per_year(
    trip_energy_kwh,
    charge_time_h,
    dod,
    tour_time_h,
    n_buses=1,
    a: CostAssumptions = DEFAULT_ASSUMPTIONS,
    *,
    validate=True,
) -> BatteryTco:
    """Yearly cost of the batteries of the buses of a line and of the electricity they charge.

    Follows ``TCO_Battery`` (reference Figure 11)::

        E_bat = E_trip / DoD                       battery per bus [kWh]
        P     = E_trip / t_charge                  charging power [kW]
        C     = P / E_bat                          C-rate [1/h]
        n_cyc = b_op / t_tour                      charges per bus and year
        life  = min(N(DoD) / n_cyc, 10 years)
        battery     = n_buses (max(spec(C), spec(0.5 C)) + c_integr) E_bat / life
        electricity = n_buses p_el E_trip / eta(C) n_cyc
        total       = battery + electricity

    Parameters
    ----------
    trip_energy_kwh : array_like
        Energy used between two charges [kWh], > 0 (the reference's ``EnergyDemand``).
    charge_time_h : array_like
        Time at the charger per charge [h], > 0.
    dod : array_like
        Depth of discharge per trip, a fraction in (0, 1].
    tour_time_h : array_like
        Time from one charge to the next of the same bus [h], > 0 (the reference's ``t_tour``,
        "total trip time between the recharging stops", charging included).
    n_buses : array_like
        Buses sharing this charging regime [-], >= 0; usually
        :func:`buses_in_circulation` ``(tour_time_h, headway_h)``.
    a : CostAssumptions
        Constants; ``a.operating_hours_per_year`` is ``b_op``.

    Returns
    -------
    BatteryTco
        All fields broadcast to the common shape of the inputs.

    Notes
    -----
    *The number of buses.* The reference multiplies only the electricity term by
    ``ceil(h / t_head)``, and its ``cost_el = p_el E_trip / eta b_op`` has ``b_op`` (hours of
    operation per year) where a number of charges belongs. Read together, ``b_op ceil(h / t_head)``
    counts the departures per year of the line, i.e. its charges if every departure is preceded
    by one; that is the same as ``n_buses x b_op / t_tour`` with ``n_buses = t_tour / t_head``
    circulating buses. We therefore write the electricity per bus as ``p_el E_trip / eta x
    b_op / t_tour`` and multiply by an explicit ``n_buses``. Unlike the printed formula we also
    multiply the battery term by ``n_buses``: every circulating bus carries a battery, and sec. 6.3
    says "the total cost for all bus batteries had to be taken into account". With ``n_buses = 1``
    the result is the cost of one bus.

    *One cycle per charge.* Each charge refills one trip's energy, so a bus makes one cycle of
    depth ``DoD`` per tour; the cycle life is counted in such cycles.

    Examples
    --------
    A 30 kWh trip recharged in 6 min, DoD 0.25, 1 h tours, one bus: 120 kWh battery at 2.5 C,
    6,570 cycles a year, 24,000 cycles of life = 3.65 years; 355 + 50 EUR/kWh:

    >>> r = battery_tco_eur_per_year(30.0, 0.1, 0.25, 1.0)
    >>> float(r.c_rate), round(float(r.life_years), 3), round(float(r.battery_eur_per_year), 1)
    (2.5, 3.653, 13304.2)

    0.15 EUR/kWh x 30 kWh / (1 - 0.02 x 2.5) x 6,570 charges a year:

    >>> round(float(r.electricity_eur_per_year), 1)
    31121.1
    """
    f = "battery_tco_eur_per_year"
    if validate:
        trip_energy_kwh = _check_trip_energy(f, trip_energy_kwh)
        charge_time_h = _check_charge_time(f, charge_time_h)
        dod = _check_dod(f, dod)
        tour_time_h = _check_tour_time(f, tour_time_h)
        n_buses = _check_non_negative(f, "n_buses", n_buses, "the number of buses")
    e_trip = np.asarray(trip_energy_kwh, dtype=float)
    e_bat = e_trip / dod
    power = e_trip / charge_time_h
    c = power / e_bat
    cycles_per_year = a.operating_hours_per_year / np.asarray(tour_time_h, dtype=float)
    life = battery_life_years(dod, cycles_per_year, a, validate=False)
    spec = specific_battery_cost_eur_per_kwh(c, a, validate=False)
    battery_per_bus = (spec + a.battery_integration_eur_per_kwh) * e_bat / life
    eta = charging_efficiency(c, a, validate=False)
    electricity_per_bus = a.electricity_eur_per_kwh * e_trip / eta * cycles_per_year
    battery = n_buses * battery_per_bus
    electricity = n_buses * electricity_per_bus
    shape = np.broadcast_shapes(np.shape(battery), np.shape(electricity))
    return BatteryTco(
        battery_kwh=_full(e_bat, shape),
        power_kw=_full(power, shape),
        c_rate=_full(c, shape),
        life_years=_full(life, shape),
        battery_eur_per_year=_full(battery, shape),
        electricity_eur_per_year=_full(electricity, shape),
        total_eur_per_year=_full(battery + electricity, shape),
    )


def _full(x, shape):
    """``x`` as a float array of ``shape`` (a fresh array only when it has to be broadcast)."""
    x = np.asarray(x, dtype=float)
    return x if x.shape == shape else np.broadcast_to(x, shape).copy()


# --------------------------------------------------------------------------------------------
# Charging infrastructure (reference Figure 12, TCO_ChargingInfra)
# --------------------------------------------------------------------------------------------


def station_use_hours_per_year(
    charge_time_h, headway_h, a: CostAssumptions = DEFAULT_ASSUMPTIONS, *, axis=None, operating_hours_per_year=None,
    validate=True,
):
    """Hours per year a charging station is occupied, accumulated over the lines that use it [h/year].

    ``t_use = sum over lines (t_charge / t_head) b_op``: each line's buses occupy the charger
    ``t_charge`` once per headway during the ``b_op`` operating hours.

    Parameters
    ----------
    charge_time_h : array_like
        Each line's charging time at this station per departure [h], >= 0 (0: the line does not
        charge here).
    headway_h : array_like
        Each line's headway [h], > 0; ``inf`` for a line that does not run.
    axis : int or tuple of int, optional
        Axis (axes) along which the lines of one station are laid out; their use is summed. By
        default nothing is summed: one line per station.
    operating_hours_per_year : array_like, optional
        Operating hours per year of each line; default ``a.operating_hours_per_year``.

    Notes
    -----
    Two departures from the reference, both intended: (1) the reference computes
    ``t_use = t_lade / t_head x Jahr`` for one line only; sec. 6.4 lists "the use time of the
    station is not accumulated yet, taking more bus lines together" as an improvement, which the
    sum over ``axis`` provides. (2) The reference multiplies by a whole calendar year (8,760 h);
    buses only charge while they run, so we use the operating hours ``b_op``. Pass
    ``operating_hours_per_year=HOURS_PER_YEAR`` to reproduce the reference literally.

    Examples
    --------
    Two lines charging 6 min every 15 min, 6,570 h/year each: 2,628 h alone, 5,256 h together:

    >>> station_use_hours_per_year([0.1, 0.1], 0.25).tolist()
    [2628.0, 2628.0]
    >>> float(station_use_hours_per_year([0.1, 0.1], 0.25, axis=-1))
    5256.0
    """
    f = "station_use_hours_per_year"
    hours = a.operating_hours_per_year if operating_hours_per_year is None else operating_hours_per_year
    if validate:
        charge_time_h = _check_non_negative(
            f, "charge_time_h", charge_time_h, "the charging time in hours (0 if the line does not charge here)"
        )
        headway_h = _checked(f, "headway_h", headway_h, lo=0.0, lo_open=True, allow_inf=True,
                             fix="give the headway in hours (inf for a line that does not run)")
        hours = _checked(f, "operating_hours_per_year", hours, lo=0.0, hi=8784.0,
                         fix="give the hours of service per year")
    use = np.asarray(charge_time_h, dtype=float) / headway_h * hours
    return use if axis is None else np.sum(use, axis=axis)


class InfrastructureTco(NamedTuple):
    """Result of :func:`infrastructure_tco_eur_per_year`, per station [EUR/year]."""

    pole_eur_per_year: np.ndarray  # all poles of the station
    transformer_eur_per_year: np.ndarray  # one transformer per station
    cable_eur_per_year: np.ndarray
    grid_eur_per_year: np.ndarray  # grid access fee
    total_eur_per_year: np.ndarray


def infrastructure_tco_eur_per_year(
    power_kw,
    use_hours_per_year,
    terminal,
    a: CostAssumptions = DEFAULT_ASSUMPTIONS,
    n_poles=None,
    *,
    used=None,
    validate=True,
) -> InfrastructureTco:
    """Yearly cost of one charging station: poles, transformer, cable and grid access.

    Follows ``TCO_ChargingInfra`` (reference Figure 12)::

        pole        = n_poles cost_ch (P / P0_ch)^0.4 / 20 y        cost_ch    = 5,000 EUR/kW x 400 kW
        transformer = cost_trafo (P / P0_trafo)^0.5 / 25 y          cost_trafo = 1,600 EUR/kW x 100 kW
        cable       = 3,200 EUR/m x length / 25 y
        grid        = (70 if t_use > 2,500 h/year else 15) EUR/(kW year) x P

    with 1 pole and 10 m of cable at a terminal stop, 2 poles (one per direction, sharing the
    transformer) and 20 m at an intermediate stop.

    Parameters
    ----------
    power_kw : array_like
        Charging power of a pole [kW], > 0 where the station is used.
    use_hours_per_year : array_like
        Occupancy of the station [h/year], >= 0, from :func:`station_use_hours_per_year`.
    terminal : array_like of bool
        True for a terminal stop, False for an intermediate stop.
    a : CostAssumptions
        Constants.
    n_poles : array_like, optional
        Poles at the station (whole numbers >= 1), overriding the terminal/intermediate default.
    used : array_like of bool, optional
        False where the variant does not build the station: every cost is 0 there and its power
        is neither checked nor used, so a Monte-Carlo can price all candidate stations at once.

    Returns
    -------
    InfrastructureTco
        All fields broadcast to the common shape of the inputs.

    Notes
    -----
    Reproduced literally, with consequences worth knowing:

    * ``cost_ch`` is 5,000 EUR/kW x 400 kW, so one 400 kW pole costs 2,000,000 EUR and a 200 kW
      pole 1.5 MEUR; this dominates the infrastructure cost. Published prices of opportunity
      chargers are an order of magnitude lower, so ``5,000 EUR/kW`` may have been meant per pole
      rather than per kW; set ``pole_cost_eur_per_kw`` to change it.
    * The transformer and the grid fee are sized for one pole's power ``P`` even at an
      intermediate stop with two poles, as in the reference (buses of the two directions rarely
      charge at the same time).
    * The grid fee rises at strictly more than 2,500 h/year (``t_use > 2500 h``).

    Examples
    --------
    A 200 kW intermediate stop used 2,000 h/year: 2 x 2 MEUR x 0.5^0.4 / 20 + 160 kEUR x 2^0.5 / 25
    + 3,200 x 20 / 25 + 15 x 200:

    >>> r = infrastructure_tco_eur_per_year(200.0, 2000.0, False)
    >>> round(float(r.pole_eur_per_year), 1), round(float(r.transformer_eur_per_year), 1)
    (151571.7, 9051.0)
    >>> float(r.cable_eur_per_year), float(r.grid_eur_per_year)
    (2560.0, 3000.0)
    """
    f = "infrastructure_tco_eur_per_year"
    p = np.asarray(power_kw, dtype=float)
    if used is not None:
        used = _bool_array(f, "used", used)
        # Unused stations get a harmless placeholder power and are zeroed at the end.
        p = np.where(used, p, a.pole_reference_power_kw)
    is_terminal = _bool_array(f, "terminal", terminal)
    if validate:
        p = _checked(f, "power_kw", p, lo=0.0, lo_open=True,
                     fix="give the charging power in kW (mark stations that are not built with used=False)")
        use_hours_per_year = _check_non_negative(
            f, "use_hours_per_year", use_hours_per_year, "the station's hours of use per year"
        )
    if n_poles is None:
        poles = np.where(is_terminal, float(a.terminal_poles), float(a.intermediate_poles))
    else:
        poles = np.asarray(n_poles, dtype=float)
        if validate:
            poles = _checked(f, "n_poles", poles if used is None else np.where(used, poles, 1.0), lo=1.0,
                             fix="give a whole number of poles >= 1")
            if np.any(poles != np.round(poles)):
                bad = float(poles[poles != np.round(poles)][0])
                raise ParameterError(f"{f}: n_poles = {bad!r}: give a whole number of poles")
    cable_m = np.where(is_terminal, a.terminal_cable_length_m, a.intermediate_cable_length_m)

    pole_eur = a.pole_cost_at_reference_eur * (p / a.pole_reference_power_kw) ** a.pole_scale_exponent
    pole = poles * pole_eur / a.pole_depreciation_years
    transformer = (
        a.transformer_cost_at_reference_eur * (p / a.transformer_reference_power_kw) ** a.transformer_scale_exponent
    ) / a.transformer_depreciation_years
    cable = a.cable_cost_eur_per_m * cable_m / a.cable_depreciation_years
    fee = np.where(
        np.asarray(use_hours_per_year, dtype=float) > a.grid_fee_threshold_h_per_year,
        a.grid_fee_high_eur_per_kw_per_year,
        a.grid_fee_low_eur_per_kw_per_year,
    )
    grid = fee * p
    if used is not None:
        pole, transformer, cable, grid = (np.where(used, x, 0.0) for x in (pole, transformer, cable, grid))
    shape = np.broadcast_shapes(*(np.shape(x) for x in (pole, transformer, cable, grid)))
    parts = [_full(x, shape) for x in (pole, transformer, cable, grid)]
    return InfrastructureTco(*parts, total_eur_per_year=parts[0] + parts[1] + parts[2] + parts[3])


def _bool_array(func, name, value):
    x = np.asarray(value)
    if x.dtype == bool:
        return x
    if np.issubdtype(x.dtype, np.number) and np.all((x == 0) | (x == 1)):
        return x.astype(bool)
    raise ParameterError(f"{func}: {name} = {value!r}: give True/False (or 1/0) per station")


class StationInvestment(NamedTuple):
    """Result of :func:`station_investment_eur`: one-off cost per item of one station [EUR]."""

    pole_eur: np.ndarray  # all poles of the station
    transformer_eur: np.ndarray
    cable_eur: np.ndarray
    total_eur: np.ndarray


def station_investment_eur(power_kw, terminal, a: CostAssumptions = DEFAULT_ASSUMPTIONS, n_poles=None) -> StationInvestment:
    """One-off investment of a charging station: the capital costs that
    :func:`infrastructure_tco_eur_per_year` depreciates (grid access is a yearly fee, no investment).

    ``pole = n_poles cost_ch (P / P0_ch)^0.4``, ``transformer = cost_trafo (P / P0_trafo)^0.5``,
    ``cable = cost_per_m x length`` (reference Figure 12, before the division by the depreciation
    period), with the poles and cable length of :func:`infrastructure_tco_eur_per_year`.

    Parameters
    ----------
    power_kw : array_like
        Charging power of a pole [kW], > 0.
    terminal : array_like of bool
        True for a terminal stop (1 pole, 10 m of cable by default), False for an intermediate one.
    n_poles : array_like, optional
        Poles at the station, overriding the terminal/intermediate default.

    Examples
    --------
    One 400 kW pole at a terminal: 2 MEUR pole, 160 kEUR x 4^0.5 transformer, 10 m x 3,200 EUR/m:

    >>> r = station_investment_eur(400.0, True)
    >>> float(r.pole_eur), float(r.transformer_eur), float(r.cable_eur)
    (2000000.0, 320000.0, 32000.0)
    """
    f = "station_investment_eur"
    p = _checked(f, "power_kw", power_kw, lo=0.0, lo_open=True, fix="give the charging power in kW")
    is_terminal = _bool_array(f, "terminal", terminal)
    if n_poles is None:
        poles = np.where(is_terminal, float(a.terminal_poles), float(a.intermediate_poles))
    else:
        poles = _checked(f, "n_poles", n_poles, lo=1.0, fix="give a whole number of poles >= 1")
    cable_m = np.where(is_terminal, a.terminal_cable_length_m, a.intermediate_cable_length_m)
    pole = poles * a.pole_cost_at_reference_eur * (p / a.pole_reference_power_kw) ** a.pole_scale_exponent
    transformer = a.transformer_cost_at_reference_eur * (p / a.transformer_reference_power_kw) ** a.transformer_scale_exponent
    cable = a.cable_cost_eur_per_m * cable_m
    shape = np.broadcast_shapes(np.shape(pole), np.shape(transformer), np.shape(cable))
    parts = [_full(x, shape) for x in (pole, transformer, cable)]
    return StationInvestment(*parts, total_eur=parts[0] + parts[1] + parts[2])


def battery_investment_eur(battery_kwh, c_rate, a: CostAssumptions = DEFAULT_ASSUMPTIONS):
    """One-off cost of one battery [EUR]: ``(max(spec(C), spec(0.5 C)) + c_integr) E_bat``, what
    :func:`battery_tco_eur_per_year` depreciates over the battery's life (reference Figure 11).

    Examples
    --------
    A 300 kWh battery charged at 1 C: (310 + 50) EUR/kWh x 300 kWh:

    >>> float(battery_investment_eur(300.0, 1.0))
    108000.0
    """
    f = "battery_investment_eur"
    e = _check_positive(f, "battery_kwh", battery_kwh, "the battery capacity in kWh")
    c = _check_c_rate(f, c_rate)
    return (specific_battery_cost_eur_per_kwh(c, a, validate=False) + a.battery_integration_eur_per_kwh) * e


# --------------------------------------------------------------------------------------------
# Optimal depth of discharge (reference Figure 10)
# --------------------------------------------------------------------------------------------


class DodCurve(NamedTuple):
    """Result of :func:`optimal_dod_curve`; cost arrays have the scenarios' shape + (len(dod),)."""

    dod: np.ndarray  # the DoD grid, (D,)
    total_eur_per_year: np.ndarray
    battery_eur_per_year: np.ndarray
    electricity_eur_per_year: np.ndarray
    optimal_dod: np.ndarray  # DoD of least total cost, the scenarios' shape
    minimum_eur_per_year: np.ndarray  # least total cost


def optimal_dod_curve(
    trip_energy_kwh,
    charge_time_h,
    tour_time_h,
    dods=None,
    a: CostAssumptions = DEFAULT_ASSUMPTIONS,
    *,
    n_buses=1,
) -> DodCurve:
    """Battery and electricity cost against depth of discharge, and the DoD where it is least.

    The reference's Figure 10 ("optimal depth of discharge for two scenarios"): for each scenario
    :func:`battery_tco_eur_per_year` is evaluated on a grid of DoD values; the infrastructure
    cost does not depend on the DoD and is left out.

    Parameters
    ----------
    trip_energy_kwh, charge_time_h, tour_time_h : array_like
        Scenario(s), broadcast together (see :func:`battery_tco_eur_per_year`).
    dods : 1-D array_like, optional
        DoD grid, fractions in (0, 1]; default 0.02 to 1 in steps of 0.02. The optimum is the
        best grid point, so its resolution is the grid's.
    n_buses : array_like
        Buses per scenario.

    Examples
    --------
    Two scenarios: 10 kWh recharged in 1 min after a 0.5 h tour (intermediate fast charging) and
    30 kWh in 6 min after 1 h (terminal charging):

    >>> c = optimal_dod_curve([10.0, 30.0], [1 / 60, 0.1], [0.5, 1.0])
    >>> c.total_eur_per_year.shape, np.round(c.optimal_dod, 2).tolist()
    ((2, 50), [0.08, 0.12])

    The optimum sits near where the cycle life just lasts the 10-year calendar life,
    ``(3,000 / (10 x 13,140))^(1/1.5)`` = 0.081 and ``(3,000 / (10 x 6,570))^(1/1.5)`` = 0.128:
    deeper cycling wears the battery out sooner, shallower cycling only buys a bigger battery.
    """
    d = np.linspace(0.02, 1.0, 50) if dods is None else _check_dod("optimal_dod_curve", dods)
    if d.ndim != 1 or d.size == 0:
        raise ParameterError(f"optimal_dod_curve: dods has shape {d.shape}: give a 1-D grid of DoD values")
    f = "optimal_dod_curve"
    e = _check_trip_energy(f, trip_energy_kwh)[..., None]
    t = _check_charge_time(f, charge_time_h)[..., None]
    tour = _check_tour_time(f, tour_time_h)[..., None]
    n = _check_non_negative(f, "n_buses", n_buses, "the number of buses")[..., None]
    r = battery_tco_eur_per_year(e, t, d, tour, n, a, validate=False)
    best = np.argmin(r.total_eur_per_year, axis=-1)
    return DodCurve(
        dod=d,
        total_eur_per_year=r.total_eur_per_year,
        battery_eur_per_year=r.battery_eur_per_year,
        electricity_eur_per_year=r.electricity_eur_per_year,
        optimal_dod=d[best],
        minimum_eur_per_year=np.take_along_axis(r.total_eur_per_year, best[..., None], axis=-1)[..., 0],
    )


# --------------------------------------------------------------------------------------------
# Calibrating the cycle life (optional: NREL BLAST-Lite)
# --------------------------------------------------------------------------------------------


def fit_cycle_life_power_law(dod, cycles) -> tuple[float, float]:
    """Fit ``N(DoD) = N_100 DoD^-k`` to cycle-life data; returns ``(N_100, k)``.

    A least-squares line through ``log N = log N_100 - k log DoD``. Plug the result into the
    vectorised model with ``dataclasses.replace(a, cycle_life_at_full_dod=N_100,
    cycle_life_dod_exponent=k)``. Points with a non-finite cycle count (e.g. a cell that did not
    reach end of life in :func:`blast_cycle_life`) are left out.

    Parameters
    ----------
    dod : array_like
        Depths of discharge, fractions in (0, 1], at least two distinct values.
    cycles : array_like
        Cycles to end of life at each depth [-], > 0 (``inf`` is dropped).

    Examples
    --------
    >>> n_100, k = fit_cycle_life_power_law([0.1, 0.5, 1.0], [3000 * 0.1**-1.5, 3000 * 0.5**-1.5, 3000])
    >>> round(n_100, 6), round(k, 6)
    (3000.0, 1.5)
    """
    f = "fit_cycle_life_power_law"
    d = _check_dod(f, dod).ravel()
    n = _checked(f, "cycles", cycles, lo=0.0, lo_open=True, allow_inf=True,
                 fix="give cycles to end of life > 0").ravel()
    if d.shape != n.shape:
        raise ParameterError(f"{f}: {d.size} DoD values but {n.size} cycle counts: give one count per DoD")
    keep = np.isfinite(n)
    if np.unique(d[keep]).size < 2:
        raise ParameterError(
            f"{f}: {int(keep.sum())} finite point(s) at {np.unique(d[keep]).size} distinct DoD value(s): "
            "give cycle counts at two or more depths of discharge"
        )
    slope, intercept = np.polyfit(np.log(d[keep]), np.log(n[keep]), 1)
    return float(np.exp(intercept)), float(-slope)


def blast_cycle_life(
    dod,
    cell: str = "Lfp_Gr_250AhPrismatic",
    *,
    c_rate: float = 1.0,
    temperature_c: float = 25.0,
    mean_soc: float = 0.5,
    end_of_life_capacity: float = 0.8,
    max_years: float = 30.0,
):
    """Cycles to end of life of a commercial cell at each DoD, from NREL's BLAST-Lite models.

    Simulates a cycle-life test with BLAST-Lite (``pip install blast-lite``; an optional
    dependency imported here only): the cell is cycled continuously between ``mean_soc +/- DoD/2``
    at ``c_rate`` in both directions and constant ``temperature_c`` until its capacity falls to
    ``end_of_life_capacity``. Calendar fade during the test is included, as in a laboratory test.
    Energy throughput is conserved, so the swing deepens as the cell fades, as for a bus that
    needs the same energy per trip.

    This is a Python loop over the DoD values (about a millisecond to a second each), meant for
    calibrating the power law of the vectorised model with :func:`fit_cycle_life_power_law`, not
    for the Monte-Carlo loop.

    Parameters
    ----------
    dod : array_like
        Depths of discharge, fractions in (0, 1].
    cell : str
        A BLAST-Lite model class, e.g. ``"Lfp_Gr_250AhPrismatic"`` (LFP, 250 Ah prismatic),
        ``"Nmc622_Gr_DENSO50Ah_Battery"`` (NMC622, fitted on DoD 0.1-1) or
        ``"Nmc_Lto_10Ah_Battery"`` (NMC-LTO, the chemistry of many fast-charging buses);
        ``blast.models.available_models()`` lists them.
    c_rate : float
        Charge and discharge rate of the test [1/h], > 0.
    temperature_c : float
        Cell temperature [degC].
    mean_soc : float
        Centre of the SOC swing, in (0, 1); every ``dod`` must fit around it.
    end_of_life_capacity : float
        Remaining capacity that counts as end of life, a fraction in (0, 1).
    max_years : float
        Simulation stops after this time [year], > 0.

    Returns
    -------
    cycles : ndarray
        Cycles of depth ``dod`` to end of life, shape of ``dod``; ``inf`` where the cell is still
        above ``end_of_life_capacity`` after ``max_years``.

    Warns
    -----
    UserWarning
        For DoD values outside the range the chosen model was fitted on
        (``experimental_range["dod"]``; most BLAST-Lite cells were only aged at DoD 0.8-1, so
        low-DoD results are extrapolations).

    Raises
    ------
    ImportError
        If BLAST-Lite is not installed.
    """
    import warnings

    try:
        from blast import models as blast_models
    except ImportError as exc:
        raise ImportError(
            "blast_cycle_life needs NREL's BLAST-Lite, an optional dependency: pip install blast-lite"
        ) from exc

    f = "blast_cycle_life"
    d = _check_dod(f, dod)
    names = blast_models.available_models()
    if cell not in names:
        raise ParameterError(f"{f}: cell = {cell!r} is not a BLAST-Lite model; use one of {', '.join(names)}")
    c_rate = float(_check_positive(f, "c_rate", c_rate, "the test's C-rate in 1/h"))
    temperature_c = float(_checked(f, "temperature_c", temperature_c, lo=-40.0, hi=80.0,
                                   fix="give a cell temperature in degC"))
    mean_soc = float(_checked(f, "mean_soc", mean_soc, lo=0.0, lo_open=True, hi=1.0,
                              fix="give the centre of the SOC swing"))
    eol = float(_checked(f, "end_of_life_capacity", end_of_life_capacity, lo=0.0, lo_open=True, hi=1.0,
                         fix="give the remaining capacity at end of life as a fraction (0.8 for 80 %)"))
    max_years = float(_check_positive(f, "max_years", max_years, "the longest time to simulate in years"))
    half_swing_max = min(mean_soc, 1.0 - mean_soc)
    if np.any(d / 2 > half_swing_max + 1e-12):
        raise ParameterError(
            f"{f}: dod up to {float(d.max())!r} does not fit around mean_soc = {mean_soc}: "
            f"keep dod <= {2 * half_swing_max:g} or move mean_soc towards 0.5"
        )
    fitted = getattr(blast_models, cell)().experimental_range.get("dod") or [0.0, 1.0]
    fitted_lo, fitted_hi = min(fitted), max(fitted)
    outside = (d < fitted_lo) | (d > fitted_hi)
    if np.any(outside):
        warnings.warn(
            f"{f}: {cell} was fitted on DoD {fitted_lo}-{fitted_hi}; the results at DoD "
            f"{sorted(set(np.round(d[outside], 3).tolist()))} are extrapolations",
            UserWarning,
            stacklevel=2,
        )

    cycles = np.empty(d.shape)
    for idx, depth in np.ndenumerate(d):
        model = getattr(blast_models, cell)()  # a fresh cell for every depth
        cycles[idx] = _blast_cycles_to_eol(model, float(depth), c_rate, temperature_c, mean_soc, eol, max_years)
    return cycles


def _blast_cycles_to_eol(model, dod, c_rate, temperature_c, mean_soc, eol, max_years):
    period_h = 2.0 * dod / c_rate
    # Each repetition of the input is one degradation step: at least 5 equivalent full cycles or a
    # day, so that a long life needs few steps (BLAST-Lite's history grows by np.append).
    n_cycles = max(int(np.ceil(5.0 / dod)), int(np.ceil(24.0 / period_h)))
    t_s = np.arange(2 * n_cycles + 1) * (period_h / 2.0 * 3600.0)
    soc = np.where(np.arange(t_s.size) % 2 == 0, mean_soc + dod / 2.0, mean_soc - dod / 2.0)
    model.simulate_battery_life(
        {"Time_s": t_s, "SOC": soc, "Temperature_C": np.full(t_s.size, temperature_c)},
        threshold_capacity=eol,
        threshold_time=max_years,
        is_constant_input=True,
    )
    q = np.asarray(model.outputs["q"], dtype=float)
    efc = np.asarray(model.stressors["efc"], dtype=float)
    below = np.flatnonzero(q < eol)
    if below.size == 0:
        return np.inf
    i = int(below[0])
    # Interpolate the crossing within the last step rather than round up to a whole step.
    frac = (q[i - 1] - eol) / (q[i - 1] - q[i]) if i > 0 and q[i - 1] != q[i] else 1.0
    return float(efc[i - 1] + frac * (efc[i] - efc[i - 1])) / dod
