"""One bus-day as a whole process: ``ebussim cycle`` against SUMO's ``emissionsDrivingCycle``.

The day is ``--steps`` one-second steps (default 65,149 s) of MANHATTAN laps, each followed by a
``--dwell`` s layover (default 300 s), the bus-day of ``tools/bench_energy.py``. It is written
once as a trace CSV (``time_s,speed_mps``) for ebussim and as a ``time;speed`` driving-cycle
file for SUMO, with a vType of the same bus (:func:`ebussim.validation.sumo_compatible`, the
mapping the SUMO cross-check test uses). Then, alternated ``--repeats`` times, each command runs
as a whole process (wall clock from start to exit, start-up and output included):

* ``ebussim cycle TRACE --vehicle V`` (prints the summary; ``--with-out`` adds a run that also
  writes the per-step table with ``--out steps.csv``);
* ``emissionsDrivingCycle -t day.dri --vtype ebus --additional-files vtype.add.xml --compute-a -o out.csv``
  (SUMO writes its per-step table; it has no summary-only mode);
* ``python -c pass`` and ``python -c "import ebussim.cli"``, the interpreter's and the package's
  floor.

Prints each command's median and spread and the ratio ebussim / SUMO per repeat (its median). The
kernel is chosen with ``--kernel`` (EBUSSIM_KERNEL) for the ebussim runs; the first ebussim run
is a warm-up (numba's on-disk cache filled) and not counted.

Run: ``python tools/bench_cycle_process.py [--repeats 7] [--kernel compiled|numpy] [--with-out]``
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_energy import day_traces  # noqa: E402  (the same bus-day as the energy benchmark)


def write_inputs(folder: Path, n_steps: int, dwell_s: int, vehicle_id: str):
    """The day as ebussim's trace CSV and SUMO's .dri, and the bus's vType file."""
    from lxml import etree

    from ebussim.validation import sumo_compatible
    from ebussim.vehicle import get_vehicle

    speed, _, info = day_traces(n_steps, 1, "MANHATTAN", dwell_s, 0.0)
    v = speed[:, 0]
    t = np.arange(len(v), dtype=float)
    trace = folder / "day.csv"
    np.savetxt(trace, np.column_stack([t, v]), delimiter=",", header="time_s,speed_mps", comments="", fmt="%.10g")
    dri = folder / "day.dri"
    np.savetxt(dri, np.column_stack([t, v]), delimiter=";", fmt="%.10g")
    sc = sumo_compatible(get_vehicle(vehicle_id))
    vt = folder / "vtype.add.xml"
    vt.write_bytes(etree.tostring(sc.vtype, xml_declaration=True, encoding="UTF-8"))
    return trace, dri, vt, sc.vtype_id, info


def wall(cmd, env, cwd) -> float:
    t0 = time.perf_counter()
    r = subprocess.run(cmd, env=env, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    s = time.perf_counter() - t0
    if r.returncode != 0:
        raise SystemExit(f"failed ({r.returncode}): {' '.join(map(str, cmd))}\n{r.stderr[-2000:]}")
    return s


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=65149, help="one-second steps of the day (default 65149)")
    ap.add_argument("--dwell", type=int, default=300, help="layover after each lap [s] (default 300)")
    ap.add_argument("--vehicle", default="solaris_urbino12_platon", help="catalogue vehicle (default the reference's)")
    ap.add_argument("--repeats", type=int, default=7, help="alternated rounds (default 7)")
    ap.add_argument("--kernel", choices=("compiled", "numpy"), default=None, help="EBUSSIM_KERNEL for the ebussim runs")
    ap.add_argument("--with-out", action="store_true", help="also time ebussim cycle --out steps.csv")
    args = ap.parse_args(argv)

    from ebussim.sumo import sumo_binary

    edc = sumo_binary("emissionsDrivingCycle")
    env = dict(os.environ)
    if env.get("PYTHONPATH"):  # the children run in a temporary folder: relative entries would point elsewhere
        env["PYTHONPATH"] = os.pathsep.join(str(Path(p).resolve()) for p in env["PYTHONPATH"].split(os.pathsep) if p)
    if args.kernel:
        env["EBUSSIM_KERNEL"] = args.kernel
    # As an installed package runs (pip compiles the bytecode at install): the warm-up writes it.
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    with tempfile.TemporaryDirectory(prefix="bench_cycle_") as tmp:
        tmp = Path(tmp)
        trace, dri, vt, vid, info = write_inputs(tmp, args.steps, args.dwell, args.vehicle)
        py = sys.executable
        cmds = {
            "python -c pass": [py, "-c", "pass"],
            "import ebussim.cli": [py, "-c", "import ebussim.cli"],
            "ebussim cycle": [py, "-m", "ebussim", "cycle", str(trace), "--vehicle", args.vehicle],
            "ebussim cycle (numba)": [py, "-m", "ebussim", "cycle", str(trace), "--vehicle", args.vehicle],
            "emissionsDrivingCycle": [str(edc), "-t", str(dri), "--vtype", vid, "--additional-files", str(vt),
                                      "--compute-a", "-o", str(tmp / "sumo_out.csv")],
        }
        if args.with_out:
            cmds["ebussim cycle --out"] = cmds["ebussim cycle"] + ["--out", str(tmp / "steps.csv")]
        print(f"bus-day: {args.steps:,} s of {info['cycle']} laps + {args.dwell} s layovers ({info['km']:.0f} km), "
              f"vehicle {args.vehicle}; EBUSSIM_KERNEL={env.get('EBUSSIM_KERNEL', '(unset)')}; "
              f"{os.cpu_count()} cpu(s), load average {os.getloadavg()[0]:.1f}")
        env_numba = {**env, "EBUSSIM_KERNEL": "compiled"}
        for c in ("ebussim cycle", "ebussim cycle (numba)", "emissionsDrivingCycle"):
            wall(cmds[c], env_numba if "numba" in c else env, tmp)  # warm-up: file caches, numba's cache
        times = {k: [] for k in cmds}
        for _ in range(args.repeats):
            for k, cmd in cmds.items():
                times[k].append(wall(cmd, env_numba if k == "ebussim cycle (numba)" else env, tmp))
        print(f"whole-process wall time, {args.repeats} alternated rounds:")
        for k, ts in times.items():
            print(f"  {k:<24} median {statistics.median(ts):.3f} s  (min {min(ts):.3f}, max {max(ts):.3f})")
        ratios = [a / b for a, b in zip(times["ebussim cycle"], times["emissionsDrivingCycle"])]
        med = statistics.median(ratios)
        print(f"ebussim cycle / emissionsDrivingCycle, per round: median {med:.2f} "
              f"({', '.join(f'{r:.2f}' for r in ratios)}) -> {'PASS' if med <= 1.0 else 'MISS'} (target <= 1)")
        if args.with_out:
            r2 = [a / b for a, b in zip(times["ebussim cycle --out"], times["emissionsDrivingCycle"])]
            print(f"ebussim cycle --out steps.csv / emissionsDrivingCycle: median {statistics.median(r2):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
