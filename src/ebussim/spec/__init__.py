"""Scenario files run end to end: the ``spec`` layer (after ``report``, before ``cli``).

A scenario file (TOML) says what to run: the network (a scenario folder, or a GTFS feed to build),
the fleet, the weather, traffic, chargers, the optimiser's settings and a sweep grid.
:class:`RunSpec` is the file validated; :func:`run` builds (reusing an earlier build whose
inputs match), simulates, tabulates and reports it into a run folder, or every run of its sweep
through :func:`ebussim.day.batch.run_many`; :func:`compare` runs scenario files (or takes run
folders) and sets them side by side.
"""

from ebussim.spec.file import RunSpec, SpecError

__all__ = ["RunSpec", "SpecError", "run", "RunResult", "compare"]


def __getattr__(name):
    # run/compare import the day and report layers: only when asked for
    if name in ("run", "RunResult"):
        from ebussim.spec import runner as _run

        return getattr(_run, name)
    if name == "compare":
        from ebussim.spec.comparison import compare

        return compare
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
