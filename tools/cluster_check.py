"""Many runs of one scenario on the process pool and on a Dask LocalCluster with a worker killed:
same seeds, same table?

    PYTHONPATH=src python tools/cluster_check.py --scenario DIR --runs 8 --workers 2 --kill-after 20 \
        [--config-keys buses=vclass=bus 'line_pattern=bus_(\\d+)_' end_s=1800] [--kill cluster|pool|both] [--out DIR]

Runs ``--runs`` traffic seeds (``DayConfig.seed`` = 1..N: SUMO's seed, which varies a published
scenario's own demand, its departures' lanes and speeds and its drivers' imperfection; with
``traffic`` set in ``--config-keys`` the regenerated traffic takes the same seed, since
``traffic_seed`` defaults to ``seed``; with traffic "as built" ``traffic_seed`` does nothing) through
:func:`ebussim.day.batch.run_many` twice: on a pool of ``--workers`` processes and on
``scheduler="local:N"`` (a LocalCluster of as many worker processes). ``--kill-after S`` seconds into
the chosen batch (default: the cluster's) a thread SIGKILLs the worker of a running day (the Dask
worker: the parent of the job's process; on the pool the worker itself), the first one whose day
has started SUMO at or after S.

Prints both tables' key columns side by side, the verdict (the tables equal without the time and
place columns, :data:`~ebussim.day.batch.TIME_COLUMNS` and :data:`~ebussim.day.batch.PLACE_COLUMNS`),
the retries, and both batches' wall times with their ratio (the same machine, one after the other:
the ratio is this run's, not a benchmark). Exit code 0 when the tables are equal and the killed
worker's job was run again, 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import tempfile
import threading
import time
from pathlib import Path

import pandas as pd

from ebussim.day import DayConfig
from ebussim.day.batch import PLACE_COLUMNS, TIME_COLUMNS, Job, run_many, running_jobs
from ebussim.errors import EbussimError

#: The columns shown side by side (when the table has them).
KEY_COLUMNS = ("status", "revenue_kwh_per_km", "soc_min", "day_unmet_kwh", "opportunity_kwh", "mean_delay_s",
               "trips_complete", "teleports")


def _value(text: str):
    """A --config-keys value: JSON when it parses (numbers, true, null, lists), else the text."""
    try:
        return json.loads(text)
    except ValueError:
        return text


def config_keys(items) -> dict:
    out = {}
    for item in items or ():
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise SystemExit(f"cluster_check: --config-keys {item!r}: give KEY=VALUE (a DayConfig field), e.g. end_s=1800")
        out[key] = _value(value)
    return out


def _parent(pid: int) -> int:
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])


class Killer(threading.Thread):
    """After ``after_s``, SIGKILLs the worker of the first running day (see the module docs)."""

    def __init__(self, root: Path, after_s: float, dask: bool):
        super().__init__(daemon=True)
        self.root, self.after_s, self.dask = root, after_s, dask
        self.killed = None  # (job, pid killed, seconds into the batch)
        self.done = threading.Event()

    def run(self):
        t0 = time.monotonic()
        while not self.done.wait(0.05):
            if time.monotonic() - t0 < self.after_s:
                continue
            for name, pid in running_jobs(self.root).items():
                try:
                    victim = _parent(pid) if self.dask else pid
                    os.kill(victim, signal.SIGKILL)
                except (OSError, ValueError):  # it ended between the look and the kill
                    continue
                self.killed = (name, victim, time.monotonic() - t0)
                print(f"cluster_check: killed the {'Dask worker' if self.dask else 'pool worker'} (pid {victim}) "
                      f"running {name}, {self.killed[2]:.1f} s into the batch", file=sys.stderr)
                return


def import_once(scenario, config: DayConfig):
    """A SUMO scenario ebussim did not build is imported once here, before the runs (each run
    would import it through the build cache, and two imports finishing at once replace each
    other's cache entry under a running day). Nothing to do for ebussim's own scenario folders,
    or where this ebussim has no importer."""
    try:
        from ebussim.schedule.foreign import cached_import
    except ImportError:
        return None
    from ebussim.schedule.folder import read_scenario

    scen = read_scenario(scenario)
    if "trips" not in scen.absent_tables:
        return None
    info = cached_import(scen.sumocfg, config.import_config())
    print(f"cluster_check: imported {scen.sumocfg} once ({'reused' if info.reused else 'new'}: {info.folder})",
          file=sys.stderr)
    return info


def batch(jobs, root: Path, *, workers: int, dask: bool, kill_after_s: float | None):
    killer = Killer(root, kill_after_s, dask) if kill_after_s is not None else None
    if killer:
        killer.start()
    try:
        r = run_many(jobs, root, workers=workers, scheduler=f"local:{workers}" if dask else None)
    finally:
        if killer:
            killer.done.set()
            killer.join()
    return r, (killer.killed if killer else None)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", required=True, help="scenario folder or sumocfg (ebussim's, or a foreign SUMO one)")
    ap.add_argument("--runs", type=int, default=8, help="traffic seeds 1..N (default 8)")
    ap.add_argument("--workers", type=int, default=2, help="pool processes and LocalCluster workers (default 2)")
    ap.add_argument("--kill-after", type=float, default=20.0, metavar="S",
                    help="kill a worker running a day this many seconds into the batch (default 20)")
    ap.add_argument("--kill", choices=("cluster", "pool", "both"), default="cluster",
                    help="which batch loses a worker (default: the cluster's; the pool's is the reference)")
    ap.add_argument("--config-keys", nargs="*", default=(), metavar="KEY=VALUE",
                    help="DayConfig fields for every run (JSON values or text), e.g. end_s=1800 traffic=light")
    ap.add_argument("--out", help="folder for the two batches (pool/, cluster/); default: a new folder in /tmp")
    args = ap.parse_args(argv)
    if args.runs < 1 or args.workers < 1 or args.kill_after < 0:
        ap.error("--runs and --workers >= 1, --kill-after >= 0")
    out = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="cluster_check-"))
    try:
        base = config_keys(args.config_keys)
        jobs = [Job(f"seed{s}", args.scenario, DayConfig(**{**base, "seed": s})) for s in range(1, args.runs + 1)]
    except TypeError as e:
        print(f"cluster_check: --config-keys: {e}", file=sys.stderr)
        return 2
    except EbussimError as e:
        print(f"cluster_check: {e}", file=sys.stderr)
        return 2
    try:
        import_once(args.scenario, jobs[0].config)
    except EbussimError as e:
        print(f"cluster_check: {e}", file=sys.stderr)
        return 2
    print(f"cluster_check: {args.runs} runs of {args.scenario} (seed 1..{args.runs}"
          + (f"; {', '.join(args.config_keys)}" if args.config_keys else "") + f") into {out}", file=sys.stderr)
    pool, pool_kill = batch(jobs, out / "pool", workers=args.workers, dask=False,
                            kill_after_s=args.kill_after if args.kill in ("pool", "both") else None)
    dask, dask_kill = batch(jobs, out / "cluster", workers=args.workers, dask=True,
                            kill_after_s=args.kill_after if args.kill in ("cluster", "both") else None)

    p, d = pool.table.set_index("name"), dask.table.set_index("name")
    cols = [c for c in KEY_COLUMNS if c in p.columns]
    side = pd.concat({"pool": p[cols + ["retries"]], "cluster": d[cols + ["retries"]]}, axis=1)
    side = side.swaplevel(axis=1)[[(c, w) for c in cols + ["retries"] for w in ("pool", "cluster")]]
    with pd.option_context("display.width", 250, "display.max_columns", 40):
        print(side.to_string(float_format=lambda x: f"{x:.6g}"))
    drop = [*TIME_COLUMNS, *PLACE_COLUMNS]
    a, b = pool.table.drop(columns=drop).reset_index(drop=True), dask.table.drop(columns=drop).reset_index(drop=True)
    try:
        pd.testing.assert_frame_equal(a, b)
        equal, why = True, ""
    except AssertionError as e:
        equal, why = False, str(e).splitlines()[0]
    print(f"\ntables (without {', '.join(drop)}): {'EQUAL' if equal else 'DIFFERENT: ' + why}")
    ok = equal
    for label, r, k in (("pool", pool, pool_kill), ("cluster", dask, dask_kill)):
        retried = {n: int(v) for n, v in zip(r.table["name"], r.table["retries"]) if v}
        kill = (f"killed the worker running {k[0]} at {k[2]:.1f} s" if k else
                "no worker killed" if (label == "pool" and args.kill == "cluster") or
                (label == "cluster" and args.kill == "pool") else "NO WORKER KILLED (the batch ended first?)")
        print(f"{label}: {len(r.simulated)} simulated, {len(r.failed)} failed; {kill}; retries {retried or 'none'}; "
              f"wall {r.wall_s:.1f} s")
        wanted = (label == "pool" and args.kill in ("pool", "both")) or (label == "cluster" and args.kill in ("cluster", "both"))
        if wanted and (k is None or retried.get(k[0], 0) < 1):
            ok = False
    print(f"wall time cluster / pool: {dask.wall_s / pool.wall_s:.2f}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
