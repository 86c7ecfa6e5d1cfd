"""The reference's cost model priced for the block-based charging model: :class:`BlockCost`.

A plan of :mod:`ebussim.optimise.block_plan` chooses one usable battery per vehicle type, one pole
power, one depth-of-discharge (DoD) limit and a number of charge points (0: none) at every
candidate station. Its yearly cost is, with :mod:`ebussim.optimise.cost`'s functions and
``CostAssumptions`` (the reference's Figures 11 and 12):

* **battery**, per bus: ``(max(spec(C), spec(0.5 C)) + c_integr) E_bat / life``, with the C-rate it
  is charged at ``C = min(P, C_max E_bat) / E_bat`` (the pole's power, limited by the battery's own
  C-rate from the fleet's vehicle) and ``life = min(N(DoD) / cycles_per_year, calendar life)``;
  the cycles per year count the bus's throughput in cycles of the plan's depth,
  ``E_day x days / (DoD E_bat)`` (the reference's one cycle of depth DoD per charge, as energy);
* **electricity**: ``p_el E_day x days / eta(C)`` per bus (all of the day's energy, the depot's
  overnight charge included, at the plan's charging efficiency);
* a plan **without stations** charges at the depot only, whatever its power option: its batteries
  are priced at ``battery_cost_floor_c_rate`` (0.5 C, the reference's floor; e.g. 120 kW into
  240 kWh) for cost and efficiency (:attr:`BlockCost.depot_only`);
* per built **station** with ``k`` points of power ``P``:
  :func:`~ebussim.optimise.cost.infrastructure_tco_eur_per_year` with ``n_poles = k`` (pole,
  transformer, cable, grid tier by the hours the current flows there per year); as in the
  reference the transformer and the grid access are sized for one pole's power.

``E_day`` is the block's energy of the simulated day at the model's quantile, averaged over the
runs; ``days`` is ``operating_days_per_year`` (365). Investment (one-off) per item is the capital
that the yearly cost depreciates (:func:`~ebussim.optimise.cost.station_investment_eur`,
:func:`~ebussim.optimise.cost.battery_investment_eur`); electricity and grid access have none.

Every cost is a table over the discrete choices, so a plan's cost is a sum of look-ups: the same
sum for the Monte-Carlo's variants (:meth:`BlockCost.total`), the MILP's objective and the one
plan's item table (:meth:`BlockCost.items`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ebussim.optimise import cost as C


@dataclass
class BlockCost:
    """Cost tables of one BlockTables and option grid (see the module docs).

    battery_kwh : (T, I) options per vehicle type; power_kw : (P,); dod : (D,).
    """

    battery_kwh: np.ndarray
    power_kw: np.ndarray
    dod: np.ndarray
    buses_per_type: np.ndarray  # (T,)
    c_rate: np.ndarray  # (T, I, P) the C-rate each battery is charged at
    battery_eur_per_year: np.ndarray  # (T, I, P, D) all buses of the type
    battery_invest_eur: np.ndarray  # (T, I, P) all buses of the type
    electricity_eur_per_year: np.ndarray  # (T, I, P)
    station_eur_per_year: np.ndarray  # (P, K + 1, S), k = 0: 0
    station_invest_eur: np.ndarray  # (P, K + 1, S)
    station_parts_per_year: dict  # item -> (P, K + 1, S)
    station_parts_invest: dict  # item -> (P, K + 1, S)
    terminal: np.ndarray  # (S,)
    use_h_per_year: np.ndarray  # (K + 1, S)
    assumptions: C.CostAssumptions

    @classmethod
    def build(cls, tables, battery_kwh, power_kw, dod, terminal, a: C.CostAssumptions) -> "BlockCost":
        bat = np.asarray(battery_kwh, float)
        if bat.ndim == 1:
            bat = np.broadcast_to(bat, (len(tables.types), bat.size)).copy()
        power = np.asarray(power_kw, float)
        dods = np.asarray(dod, float)
        days = a.operating_days_per_year
        blocks = tables.blocks.assign(energy=tables.energy_day_kwh, c_max=tables.c_max)
        per_bus = blocks.groupby(["type", "bus"]).agg(energy=("energy", "mean"), c_max=("c_max", "first")).reset_index()
        t_n = len(tables.types)
        # the fleet's cost per power, and last (index P) for a plan without stations: depot charging only
        n_p = power.size + 1
        c_rate = np.zeros((t_n, bat.shape[1], n_p))
        batt = np.zeros((t_n, bat.shape[1], n_p, dods.size))
        invest = np.zeros((t_n, bat.shape[1], n_p))
        elec = np.zeros((t_n, bat.shape[1], n_p))
        n_buses = np.zeros(t_n)
        for t in range(t_n):
            g = per_bus[per_bus["type"] == t]
            n_buses[t] = len(g)
            e_day = g["energy"].to_numpy()[:, None, None, None]  # (n, 1, 1, 1)
            cap = bat[t][None, :, None, None]
            c_max = g["c_max"].to_numpy()[:, None, None, None]
            c = np.minimum(power[None, None, :, None], c_max * cap) / cap  # (n, I, P, 1)
            depot = np.minimum(a.battery_cost_floor_c_rate, c_max) * np.ones_like(cap)  # (n, I, 1, 1)
            c = np.concatenate([np.broadcast_to(c, (len(g), bat.shape[1], power.size, 1)), depot], axis=2)
            cycles = e_day * days / (dods[None, None, None, :] * cap)
            life = C.battery_life_years(np.broadcast_to(dods, cycles.shape), cycles, a, validate=False)
            spec = C.specific_battery_cost_eur_per_kwh(c, a, validate=False) + a.battery_integration_eur_per_kwh
            batt[t] = (spec * cap / life).sum(axis=0)
            c_rate[t] = c[0, :, :, 0]  # (the C-rate limit is the vehicle's, the same for all its buses)
            invest[t] = (spec * cap).sum(axis=0)[:, :, 0]
            eta = C.charging_efficiency(c, a, validate=False)
            elec[t] = (a.electricity_eur_per_kwh * e_day * days / eta).sum(axis=0)[:, :, 0]
        s_n = tables.n_stations
        k_n = tables.max_points + 1
        use = tables.use_h_per_day * days
        names = ("pole", "transformer", "cable", "grid")
        per_year = {n: np.zeros((power.size, k_n, s_n)) for n in names}
        inv = {n: np.zeros((power.size, k_n, s_n)) for n in names}
        for k in range(1, k_n):
            p = power[:, None]
            tco = C.infrastructure_tco_eur_per_year(np.broadcast_to(p, (power.size, s_n)), np.broadcast_to(use[k], (power.size, s_n)),
                                                    np.broadcast_to(terminal, (power.size, s_n)), a,
                                                    n_poles=np.full((power.size, s_n), float(k)))
            iv = C.station_investment_eur(np.broadcast_to(p, (power.size, s_n)), np.broadcast_to(terminal, (power.size, s_n)), a,
                                          n_poles=np.full((power.size, s_n), float(k)))
            for n, x, y in zip(names, tco[:4], (iv.pole_eur, iv.transformer_eur, iv.cable_eur, None)):
                per_year[n][:, k] = x
                inv[n][:, k] = 0.0 if y is None else y
        total = sum(per_year.values())
        total_inv = sum(inv.values())
        return cls(bat, power, dods, n_buses, c_rate, batt, invest, elec, total, total_inv, per_year, inv,
                   np.asarray(terminal, bool), use, a)

    @property
    def depot_only(self) -> int:
        """The power index of a plan without stations (its batteries priced at the depot's C-rate)."""
        return self.power_kw.size

    def fleet_eur_per_year(self, bat_idx, p_idx, d_idx):
        """Batteries + electricity of V plans [EUR/year]; bat_idx (V, T), p_idx, d_idx (V,); p_idx =
        :attr:`depot_only` for a plan without stations."""
        bat_idx = np.asarray(bat_idx, np.intp)
        t = np.arange(bat_idx.shape[1])[None, :]
        p = np.asarray(p_idx, np.intp)[:, None]
        d = np.asarray(d_idx, np.intp)[:, None]
        return (self.battery_eur_per_year[t, bat_idx, p, d] + self.electricity_eur_per_year[t, bat_idx, p]).sum(axis=1)

    def total(self, bat_idx, p_idx, d_idx, points):
        """Total yearly cost of V plans [EUR/year]; points (V, S) int."""
        points = np.asarray(points, np.intp)
        s = np.arange(points.shape[1])[None, :]
        p = np.asarray(p_idx, np.intp)
        fleet = self.fleet_eur_per_year(bat_idx, np.where(points.any(axis=1), p, self.depot_only), d_idx)
        return fleet + self.station_eur_per_year[p[:, None], points, s].sum(axis=1)

    def items(self, tables, bat_idx, p_idx: int, d_idx: int, points) -> pd.DataFrame:
        """One plan's cost per item: item, station, vehicle_id, quantity, investment_eur, cost_eur_per_year."""
        rows = []
        pf = p_idx if np.any(np.asarray(points) > 0) else self.depot_only
        for t, vid in enumerate(tables.types):
            i = int(bat_idx[t])
            rows.append({"item": "battery", "station": "", "vehicle_id": vid, "quantity": int(self.buses_per_type[t]),
                         "detail": f"{self.battery_kwh[t, i]:g} kWh at {self.c_rate[t, i, pf]:.3g} C, DoD {self.dod[d_idx]:g}",
                         "investment_eur": float(self.battery_invest_eur[t, i, pf]),
                         "cost_eur_per_year": float(self.battery_eur_per_year[t, i, pf, d_idx])})
            rows.append({"item": "electricity", "station": "", "vehicle_id": vid, "quantity": int(self.buses_per_type[t]),
                         "detail": f"{self.assumptions.electricity_eur_per_kwh:g} EUR/kWh", "investment_eur": 0.0,
                         "cost_eur_per_year": float(self.electricity_eur_per_year[t, i, pf])})
        for s in np.flatnonzero(np.asarray(points) > 0):
            k = int(points[s])
            for n in ("pole", "transformer", "cable", "grid"):
                detail = {"pole": f"{k} x {self.power_kw[p_idx]:g} kW", "transformer": f"{self.power_kw[p_idx]:g} kW",
                          "cable": "terminal" if self.terminal[s] else "intermediate",
                          "grid": f"{self.use_h_per_year[k, s]:,.0f} h/year"}[n]
                rows.append({"item": n, "station": tables.stations[s], "vehicle_id": "", "quantity": k if n == "pole" else 1,
                             "detail": detail, "investment_eur": float(self.station_parts_invest[n][p_idx, k, s]),
                             "cost_eur_per_year": float(self.station_parts_per_year[n][p_idx, k, s])})
        return pd.DataFrame(rows, columns=["item", "station", "vehicle_id", "quantity", "detail", "investment_eur",
                                           "cost_eur_per_year"])
