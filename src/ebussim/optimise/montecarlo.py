"""Monte-Carlo search over charging variants, in seeded chunks, locally or on a Dask cluster.

The reference document (ch. 6) draws 10^6 random variants and keeps the cheapest. Here the
variants come in chunks; chunk ``i`` draws from ``numpy.random.default_rng(SeedSequence(seed)
.spawn(n)[i])``, so the result depends only on ``seed``, ``n_variants`` and ``chunk`` — not on
whether the chunks run in this process, a local process pool or a Dask cluster, nor in which
order they finish.

A variant draws its own station density ``p ~ U(0, max_density)`` and then builds each
candidate station with probability ``p`` (a fixed 50 % would almost never try the sparse
layouts that win), and draws its DoD and charging time uniformly from the search space.
"""

from __future__ import annotations

import math
import os
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from ebussim.errors import ParameterError, RunStopped
from ebussim.optimise.model import REASONS, Model
from ebussim.progress import Progress


@dataclass
class MonteCarloResult:
    """The best ``keep`` variants, sorted by cost, and what the search saw."""

    cost_eur_per_year: np.ndarray  # (K,) ascending, feasible only
    built: np.ndarray  # (K, S) bool
    dod_index: np.ndarray  # (K,)
    time_index: np.ndarray  # (K,)
    n_variants: int
    n_feasible: int
    reason_counts: dict  # reason text -> variants (a variant may have several)
    best_so_far: np.ndarray  # (M, 2): variants evaluated, best cost so far
    seed: int
    chunk: int
    wall_s: float = 0.0
    chunk_wall_s: list = field(default_factory=list)

    @property
    def best_cost_eur_per_year(self) -> float:
        return float(self.cost_eur_per_year[0]) if len(self.cost_eur_per_year) else math.inf


def _chunk(model: Model, seed_seq, n: int, keep: int, max_density: float):
    """One chunk: draw n variants, evaluate, return the best `keep` and the statistics."""
    t0 = time.perf_counter()
    rng = np.random.default_rng(seed_seq)
    s = model.n_stations
    density = rng.uniform(0.0, max_density, size=(n, 1))
    built = rng.random((n, s)) < density
    d = rng.integers(0, model.space.n_dod, size=n)
    t = rng.integers(0, model.space.n_time, size=n)
    cost, reason = model.evaluate(built, d, t)
    feasible = reason == 0
    counts = {b: int(np.count_nonzero(reason & b)) for b in REASONS}
    # Best so far inside the chunk at log-spaced counts (for the convergence curve).
    marks = np.unique(np.geomspace(1, n, num=min(n, 60)).astype(int)) - 1
    running = np.minimum.accumulate(cost)[marks]
    k = min(keep, int(feasible.sum()))
    if k:
        idx = np.argpartition(cost, k - 1)[:k] if k < n else np.arange(n)
        idx = idx[np.isfinite(cost[idx])]
        order = np.argsort(cost[idx], kind="stable")
        idx = idx[order]
    else:
        idx = np.zeros(0, np.intp)
    return {
        "cost": cost[idx], "built": np.packbits(built[idx], axis=1), "d": d[idx], "t": t[idx],
        "n": n, "feasible": int(feasible.sum()), "counts": counts, "marks": marks + 1, "running": running,
        "wall_s": time.perf_counter() - t0,
    }


_bar = None  # the running search's progress (one search at a time per process)


def _progress(done, total, t0, stream=sys.stderr):
    """The search's progress in ebussim's one style (:mod:`ebussim.progress`); ``stream=None``: quiet.

    Called after every chunk; the first call of a search starts the phase (its clock from ``t0``),
    the call with ``done == total`` ends it.
    """
    global _bar
    if stream is None:
        return
    if _bar is not None and (_bar.total != total or (_bar.done is not None and done <= _bar.done)):
        _bar.close(None)  # an earlier search that never reached its total (its error was reported)
        _bar = None
    if _bar is None:
        _bar = Progress("Monte-Carlo", total=total, unit="variants").start(t0)
    _bar.update(done, note=f"{done / max(time.perf_counter() - t0, 1e-9):,.0f} variants/s")
    if done >= total:
        _bar.close()
        _bar = None


def monte_carlo(
    model: Model,
    n_variants: int = 1_000_000,
    *,
    seed: int = 0,
    chunk: int = 100_000,
    keep: int = 100_000,
    max_density: float = 0.4,
    workers: int | None = None,
    scheduler=None,
    progress: bool = True,
) -> MonteCarloResult:
    """Evaluate ``n_variants`` random variants of ``model`` and keep the ``keep`` best.

    workers : processes of the local pool (default: the machine's CPUs; 1 = in this process).
    scheduler : a Dask scheduler address (``"tcp://host:8786"``) or a ``distributed.Client``;
        then the chunks run on that cluster instead.
    """
    if not isinstance(n_variants, (int, np.integer)) or n_variants < 1:
        raise ParameterError(f"n_variants = {n_variants!r}: give a whole number >= 1")
    if not isinstance(chunk, (int, np.integer)) or chunk < 1:
        raise ParameterError(f"chunk = {chunk!r}: give a whole number >= 1")
    if not (0 < max_density <= 1):
        raise ParameterError(f"max_density = {max_density!r}: must be in (0, 1]")
    if model.n_stations == 0:
        raise ParameterError("the model has no candidate stations")
    sizes = [min(chunk, n_variants - a) for a in range(0, n_variants, chunk)]
    seeds = np.random.SeedSequence(seed).spawn(len(sizes))
    keep = int(min(keep, n_variants))
    stream = sys.stderr if progress else None
    t0 = time.perf_counter()
    results = [None] * len(sizes)
    done = 0
    if scheduler is not None:
        from dask.distributed import Client, as_completed

        client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
        try:
            model_f = client.scatter(model, broadcast=True)
            futures = [client.submit(_chunk, model_f, s, n, keep, max_density, pure=False) for s, n in zip(seeds, sizes)]
            index = {f.key: i for i, f in enumerate(futures)}
            for f in as_completed(futures):
                i = index[f.key]
                results[i] = f.result()
                done += sizes[i]
                _progress(done, n_variants, t0, stream)
        finally:
            if not isinstance(scheduler, Client):
                client.close()
    else:
        workers = workers or os.cpu_count() or 1
        try:
            if workers <= 1 or len(sizes) == 1:
                for i, (s, n) in enumerate(zip(seeds, sizes)):
                    results[i] = _chunk(model, s, n, keep, max_density)
                    done += n
                    _progress(done, n_variants, t0, stream)
            else:
                chunks = _pool_chunks(model, seeds, sizes, keep, max_density, min(workers, len(sizes)))
                try:
                    for i, r in chunks:
                        results[i] = r
                        done += sizes[i]
                        _progress(done, n_variants, t0, stream)
                finally:
                    chunks.close()  # an interrupt between two chunks stops the pool here, not at garbage collection
        except KeyboardInterrupt:  # SIGINT, or SIGTERM under ebussim.runfolder.stop_signals: the pool is gone by now
            if stream is not None:
                stream.write("\n")
            raise RunStopped(f"Monte-Carlo search stopped after {done:,} of {n_variants:,} variants; "
                             "no result written") from None
    return _merge(model, results, keep, seed, chunk, time.perf_counter() - t0)


def _pool_chunks(model, seeds, sizes, keep, max_density, workers):
    """(index, result) of every chunk as it completes on a local process pool (forked where the
    platform can); interrupted, the pool is stopped before the interrupt goes on
    (:func:`ebussim.runfolder.on_pool`): no worker outlives the search."""
    import multiprocessing as mp

    from ebussim.runfolder import on_pool

    ctx = mp.get_context("fork") if "fork" in mp.get_all_start_methods() else None
    args = [(model, s, n, keep, max_density) for s, n in zip(seeds, sizes)]
    yield from on_pool(_chunk, args, lambda i, f: (i, f.result()), workers=workers, mp_context=ctx, join_s=5.0)


def _merge(model, results, keep, seed, chunk, wall_s) -> MonteCarloResult:
    cost = np.concatenate([r["cost"] for r in results])
    built = np.concatenate([r["built"] for r in results])
    d = np.concatenate([r["d"] for r in results])
    t = np.concatenate([r["t"] for r in results])
    order = np.argsort(cost, kind="stable")[:keep]  # chunk order breaks ties: deterministic
    counts = {REASONS[b]: sum(r["counts"][b] for r in results) for b in REASONS}
    curve = []
    offset = 0
    best = math.inf
    for r in results:
        for m, c in zip(r["marks"], r["running"]):
            best = min(best, float(c))
            curve.append((offset + int(m), best))
        offset += r["n"]
    s = model.n_stations
    return MonteCarloResult(
        cost[order], np.unpackbits(built[order], axis=1, count=s).astype(bool), d[order], t[order],
        offset, sum(r["feasible"] for r in results), counts, np.array(curve), seed, chunk, wall_s,
        [r["wall_s"] for r in results],
    )
