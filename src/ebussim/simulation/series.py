"""The per-step series of a coupled run: its schema, the chunked writer and the reader.

One row per bus on the road per step. The plugin hands blocks of evaluated steps to a
:class:`SeriesWriter`, which writes them every ``chunk_steps`` steps into
``RUN/series/part-NNNNNN.parquet``: one schema, so ``pd.read_parquet("RUN/series")`` reads the
folder as one dataset; each file is written whole under a hidden name (which dataset readers
skip), then renamed into place, so a killed run leaves only readable chunks.
:func:`step_amounts` is the one definition of what a row adds up to (the run's per-bus totals
and the trip table's sums both use it).

The energy names, one meaning each, everywhere (``ebussim cycle``, trips.csv, blocks.csv,
summary.json, the optimiser's legs; battery power > 0 is discharge):

* ``chemical_energy_kwh``: what left the cells, OCV x current over time, the battery's internal
  loss included (net: what a charger put in counts against it);
* ``terminal_energy_kwh``: what passed the battery terminals, terminal power over time (net of
  charging); ``chemical = terminal + loss_kwh``;
* ``needed_kwh``: what the drive and the auxiliaries asked at the terminals, traction +
  auxiliaries - the regeneration the battery accepted, whatever the battery could give; per
  step needed = terminal + charger power used + unmet (:func:`ebussim.day.tables.energy_split`
  splits it into ``delivered_kwh`` and ``unmet_kwh``);
* ``needed_chemical_kwh`` (the optimiser's legs): needed + internal loss, what the drive would
  take out of the cells without a charger;
* ``friction_kwh``: braking at the wheels dissipated by the friction brakes, the regeneration
  the battery refused included (:func:`ebussim.energy.kernel.refused_regen_to_friction`), so
  braking = friction + the motor's regenerating share.

kWh/km figures carry the same prefix (``chemical_kwh_per_km``, ``terminal_kwh_per_km``,
``needed_kwh_per_km``); the day's headline ``revenue_kwh_per_km`` is needed energy.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pandas as pd

from ebussim.dutycycle import step_terms
from ebussim.errors import SumoError

#: The run folder's subfolder of series chunks (``part-NNNNNN.parquet``, read as one dataset).
SERIES_DIR = "series"

#: Columns of the per-step series (one row per bus on the road per step). A row at ``time_s``
#: books the step that ends at ``time_s``; powers are step means [W], battery power > 0 is
#: discharge. ``charger_power_w`` is what the battery accepted from a charger (DC);
#: ``regen_power_w`` the regeneration it accepted; ``wheel_power_w`` < 0 is braking,
#: ``friction_brake_power_w`` the friction brakes' share (refused regeneration included). A run with
#: SUMO's own energy booked (the cross-check) adds ``sumo_power_w``.
SERIES = ("time_s", "bus", "speed_start_mps", "speed_mps", "slope_rad", "soc", "terminal_power_w", "current_a", "ocv_v",
          "charger_power_w", "traction_power_w", "regen_power_w", "auxiliary_power_w", "loss_w", "unmet_power_w",
          "wheel_power_w", "friction_brake_power_w")
#: Stored as float64; the rest as float32 (7 digits; sums are taken in float64).
FLOAT64_COLUMNS = frozenset({"time_s", "soc"})
#: series column <- energy-kernel output (:func:`ebussim.energy.run_trace`), besides speeds,
#: slope, SOC and the accepted regen.
SERIES_FROM_KERNEL = (("terminal_power_w", "terminal_power_w"), ("current_a", "current_a"), ("ocv_v", "ocv_v"),
                      ("charger_power_w", "charger_used_w"), ("traction_power_w", "traction_electric_w"),
                      ("auxiliary_power_w", "auxiliary_power_w"), ("loss_w", "loss_w"),
                      ("unmet_power_w", "unmet_power_w"), ("wheel_power_w", "wheel_power_w"),
                      ("friction_brake_power_w", "friction_brake_power_w"))

#: The energies among :func:`step_amounts` [J] (the bus table gives them in kWh).
ENERGY_TERMS = ("terminal", "traction", "regen", "auxiliary", "loss", "charged", "unmet", "friction", "braking",
                "chemical", "sumo")


def step_amounts(d, dt_s: float, gravity_mps2: float) -> dict:
    """What each row of the per-step series adds up to, in SI (J, A s, m, s, counts).

    ``d`` maps series columns to arrays. The one definition behind the run's per-bus totals
    and the trip table's sums between two times: energies [J] (battery terminals, traction,
    accepted regen, auxiliaries, internal loss, charger DC, unmet, friction brakes, braking at
    the wheels, chemical OCV x I, SUMO's own where the series has it), charge [A s], distance
    (SUMO's Euler update v1 dt) [m], v^3 dt and positive kinetic + potential work per kg (for
    kinetic intensity: :func:`ebussim.dutycycle.step_terms`, the height gained sin(slope) v1 dt
    over SUMO's distance of the step), halts (speed through 0.1 m/s) and seconds moving.
    """
    v0, v1 = d["speed_start_mps"], d["speed_mps"]
    out = {
        "terminal": d["terminal_power_w"] * dt_s, "traction": d["traction_power_w"] * dt_s,
        "regen": d["regen_power_w"] * dt_s, "auxiliary": d["auxiliary_power_w"] * dt_s, "loss": d["loss_w"] * dt_s,
        "charged": d["charger_power_w"] * dt_s, "unmet": d["unmet_power_w"] * dt_s,
        "friction": d["friction_brake_power_w"] * dt_s, "braking": np.maximum(-d["wheel_power_w"], 0.0) * dt_s,
        "chemical": d["ocv_v"] * d["current_a"] * dt_s, "charge_as": d["current_a"] * dt_s,
        "distance_m": v1 * dt_s, **step_terms(v0, v1, dt_s, np.sin(d["slope_rad"]) * v1 * dt_s, gravity_mps2),
        "halts": ((v0 > 0.1) & (v1 <= 0.1)).astype(float), "moving_s": (v1 > 0.1) * dt_s,
    }
    if "sumo_power_w" in d:
        out["sumo"] = d["sumo_power_w"] * dt_s
    return out


class SeriesWriter:
    """Collects evaluated blocks of steps and writes them as one chunk per :meth:`flush`.

    ``add`` keeps references to the block's arrays (steps x buses on the road); ``flush``
    flattens what was added into rows, calls ``on_rows(bus_codes, columns)`` (the plugin's per-bus
    totals) and writes ``out_dir/series/part-NNNNNN.parquet``. Chunks are written in order, each
    whole under a hidden name and then renamed, so a killed run leaves only readable chunks; an
    error writing one is raised by its ``flush``.

    The chunk is written in the step loop's own thread. A writer thread beside the loop (the
    releases before this one) cost more than it saved: libsumo holds the GIL through SUMO's step,
    so the thread mostly waited for it (1.3-1.8 s of wall for 0.12-0.16 s of CPU on MoST's
    08:00-08:20), its writing took twice the CPU (Cairns 7-9 h: 0.43-0.44 s against 0.20-0.28 s),
    and SUMO's step was slower meanwhile: 2.2-2.5 ms against 1.7-1.9 ms in the loop (bare SUMO
    1.8-1.9) on MoST, 392-503 us against 254-419 us (bare 220-246) on Cairns. The whole run was
    slower threaded in all 7 alternated rounds (README, Benchmark).

    A chunk goes to Parquet as a pyarrow table built from the column arrays, with the schema (and
    pandas' metadata) that ``DataFrame.to_parquet`` wrote before, so it reads back as the same
    DataFrame: the DataFrame and pandas' conversion cost 2-3x the CPU of the rest of the write
    (90,000 rows x 30 columns: 50-90 ms against 26-31 ms).

    Floats are written without Parquet's dictionary encoding (only ``bus`` has it): a dictionary
    over continuous values costs ~8x the write time of plain encoding and saves nothing
    (130,000 rows x 17 columns: 165 ms -> 20 ms, 12.4 MB -> 8.5 MB; /tmp/h5/pq.py in the
    commit that made it). The schema is the same.
    """

    def __init__(self, out_dir, bus_names, *, sumo_energy: bool = False):
        self.folder = Path(out_dir) / SERIES_DIR
        self.bus_names = list(bus_names)
        self.sumo_energy = bool(sumo_energy)
        self._new_buffers()
        self.files: list[str] = []  # chunks on disk, in order
        self.n_chunks = 0  # chunks written (numbers the files)
        self.write_s = 0.0  # wall time spent writing the chunks (part of the plugin's own time)
        self.write_cpu_s = 0.0  # CPU time of that
        self._schema = None  # the chunks' Arrow schema, pandas' metadata included (built with the first chunk)

    def _new_buffers(self):
        self.columns: dict[str, list] = {k: [] for k in SERIES[2:]}
        self.sumo_power_w: list = []
        self.time_s: list = []  # per buffered step: its time, its number of buses, their codes
        self.buses_per_step: list = []
        self.bus_codes: list = []

    def add(self, times_s, bus_codes, columns: dict, sumo_power_w=None) -> None:
        """One block: ``times_s`` (steps), ``bus_codes`` (the buses' indices), ``columns`` (series
        column -> steps x buses array) and, with SUMO's energy booked, its power (steps x buses).
        The arrays are kept, not copied: the caller does not change them afterwards."""
        n_steps, m = len(times_s), len(bus_codes)
        for k, v in columns.items():
            self.columns[k].append(v)
        if self.sumo_energy:
            self.sumo_power_w.append(sumo_power_w)
        self.time_s.extend(times_s)
        self.buses_per_step.append((n_steps, m))
        self.bus_codes.append(bus_codes)

    def flush(self, on_rows=None) -> None:
        """Write what was added since the last flush as the next chunk (nothing if empty), after
        ``on_rows`` has seen its rows."""
        if self.time_s:
            number, added = self.n_chunks, (self.time_s, self.buses_per_step, self.bus_codes, self.columns, self.sumo_power_w)
            self.n_chunks += 1
            self._new_buffers()  # before writing: a chunk that cannot be written is not tried again
            self._write(number, *added, on_rows)

    def _write(self, number, time_s, shape, bus_codes, columns, sumo_power_w, on_rows) -> None:
        import time

        t0, c0 = time.perf_counter(), time.thread_time()
        m = np.concatenate([np.full(n, k, dtype=np.intp) for n, k in shape])
        codes = np.concatenate([np.tile(c, n) for (n, _), c in zip(shape, bus_codes)])
        data = {k: np.concatenate([a.ravel() for a in v]) for k, v in columns.items()}
        if self.sumo_energy:
            data["sumo_power_w"] = np.concatenate([a.ravel() for a in sumo_power_w])
        if on_rows is not None:
            on_rows(codes, data)
        import pyarrow as pa
        import pyarrow.parquet as pq

        arrays = {"time_s": np.repeat(np.array(time_s, dtype=float), m),
                  **{k: (v if k in FLOAT64_COLUMNS else v.astype(np.float32)) for k, v in data.items()}}
        if self._schema is None:  # the schema pandas' to_parquet wrote (its metadata: read back as the same DataFrame)
            like = pd.DataFrame({"time_s": arrays["time_s"][:0], "bus": pd.Categorical.from_codes([], categories=self.bus_names),
                                 **{k: v[:0] for k, v in arrays.items() if k != "time_s"}})
            self._schema = pa.Schema.from_pandas(like, preserve_index=False)
        bus_type = self._schema.field("bus").type  # dictionary: the bus names, indexed by the codes
        bus = pa.DictionaryArray.from_arrays(pa.array(codes, type=bus_type.index_type),
                                             pa.array(self.bus_names, type=bus_type.value_type))
        table = pa.Table.from_arrays([bus if name == "bus" else pa.array(arrays[name]) for name in self._schema.names],
                                     schema=self._schema)
        self.folder.mkdir(parents=True, exist_ok=True)
        path = self.folder / f"part-{number:06d}.parquet"
        tmp = self.folder / f".{path.name}.tmp"  # hidden: pyarrow's dataset discovery skips it
        pq.write_table(table, tmp, use_dictionary=["bus"])
        os.replace(tmp, path)  # whole files only: a killed run leaves no half-written chunk
        self.files.append(str(path))
        self.write_s += time.perf_counter() - t0
        self.write_cpu_s += time.thread_time() - c0


def series_chunks(out_dir) -> list[Path]:
    """The complete series chunks of a run folder in order: ``series/part-*.parquet``, or the
    ``series_NNNN.parquet`` beside the tables that run folders of earlier releases hold."""
    out = Path(out_dir)
    files = sorted((out / SERIES_DIR).glob("part-*.parquet"))
    return files if files else sorted(out.glob("series_*.parquet"))


def clear_series(out_dir) -> None:
    """Remove every series file of an earlier run in ``out_dir`` (both layouts, half-written ones
    included): a rerun into the same folder must not mix in another run's chunks."""
    out = Path(out_dir)
    d = out / SERIES_DIR
    for old in (*d.glob("part-*.parquet"), *d.glob(".part-*.tmp"), *out.glob("series_*.parquet"),
                *out.glob("series_*.part")):
        old.unlink()


def read_series(out_dir, columns=None) -> pd.DataFrame:
    """The per-step series of a coupled run (all complete chunks, also of a run that was killed).

    The same table as ``pd.read_parquet(out_dir / "series")``; also reads the earlier layout
    (``series_NNNN.parquet`` in the run folder itself). ``columns``: only these (None: all; a
    day's whole series is millions of rows, :func:`iter_series` reads it a chunk at a time).
    """
    return pd.concat(list(iter_series(out_dir, columns)), ignore_index=True)


def iter_series(out_dir, columns=None):
    """The per-step series of a run folder one chunk at a time (DataFrames in time order, the
    chunks :func:`read_series` concatenates), so a reader holds one chunk, not the period.

    ``columns``: read only these (None: all). Raises as :func:`read_series` when there are none.
    """
    files = series_chunks(out_dir)
    if not files:
        raise SumoError(f"{out_dir}: no series chunks ({SERIES_DIR}/part-*.parquet); run `ebussim simulate` into it first")
    for f in files:
        yield pd.read_parquet(f, columns=list(columns) if columns is not None else None)
