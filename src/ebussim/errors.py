"""Typed errors for bad user input.

Every error names the object (file, row, field), the offending value and the fix, so a
planner can correct the input without reading a traceback. They subclass ``ValueError``
so generic callers that already catch it keep working.
"""

from __future__ import annotations


class EbussimError(ValueError):
    """Base class of all input errors raised by ebussim."""


class TraceError(EbussimError):
    """A speed trace (file or arrays) is malformed."""


class VehicleError(EbussimError):
    """A vehicle is unknown or one of its parameters is invalid."""


class ParameterError(EbussimError):
    """A model parameter or option is out of its valid range."""


class SumoError(EbussimError):
    """SUMO is missing or one of its tools failed."""


class TrackError(EbussimError):
    """A GPS track (GPX or CSV) is malformed beyond repair."""


class GtfsError(EbussimError):
    """A GTFS feed is missing a file or column, or holds a value that cannot be used."""


class NetworkError(EbussimError):
    """A bus network for the charging optimiser is inconsistent (a line without stops, a bad headway...)."""


class InternalError(RuntimeError):
    """A failure that is ebussim's fault, not the input's (a bug, a crashed simulation child).

    The command line exits 1 for it (2 is bad input) and names ``log_path``, the file that
    keeps the full traceback (in the run folder where there is one), instead of printing it.
    """

    def __init__(self, message: str, log_path=None):
        super().__init__(message)
        self.log_path = log_path


class RunStopped(Exception):
    """A run was stopped by a signal (SIGINT, SIGTERM) and says so; what was computed is flushed.

    Not an input error and not a bug: the command line prints its message on one line and
    exits 130.
    """


class ScenarioError(EbussimError):
    """A scenario folder (its sumocfg, net, route or additional files, or a table) is missing or unreadable."""
