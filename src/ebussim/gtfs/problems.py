"""Problems found in a GTFS feed, and the one place that decides what happens to them.

The same checks serve two callers: :func:`~ebussim.gtfs.read_feed`, which runs every check,
turns each kind of warning into one ``UserWarning`` and at the end raises one
:class:`~ebussim.errors.GtfsError` naming every error (:meth:`Checker.raise_errors`), and
:func:`~ebussim.gtfs.validate_feed`, which collects every problem of every row and goes on.
A :class:`Checker` in one of the two modes is passed to the checks.
"""

from __future__ import annotations

import sys
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ebussim.errors import GtfsError


@dataclass(frozen=True)
class Problem:
    """One problem of a feed.

    Attributes
    ----------
    severity : str
        ``"error"`` (:func:`~ebussim.gtfs.read_feed` refuses the feed) or ``"warning"``
        (it reads the feed, repairs or ignores the rows and warns).
    table : str
        File name, e.g. ``"stop_times.txt"``.
    row : int or None
        Line in the file, 1-based, the header being line 1 (``None`` for a missing file).
    column : str or None
        Column name (``None`` when the problem concerns the whole file or row).
    value : str or None
        The offending value as written in the file.
    message : str
        What is wrong and the fix.
    """

    severity: str
    table: str
    row: int | None
    column: str | None
    value: str | None
    message: str

    def __str__(self) -> str:
        where = self.table
        if self.row is not None:
            where += f" line {self.row}"
        if self.column is not None:
            where += f", column {self.column!r}"
        value = f"{self.value!r} " if self.value is not None else ""
        return f"{self.severity}: {where}: {value}{self.message}"

    @property
    def text(self) -> str:
        """The problem on one line without its severity (``str`` without the ``error: `` prefix)."""
        return str(self).split(": ", 1)[1]


def _text(label, row, column, value, what, fix, more=""):
    where = label
    if row is not None:
        where += f" line {row}"
    if column is not None:
        where += f", column {column!r}"
    value = f"{value!r} " if value is not None else ""
    return f"{where}: {value}{what}{more}; {fix}"


#: An error that names several problems lists at most this many, then where to see them all.
MAX_LISTED = 20


class Checker:
    """Receives the problems of the checks.

    ``collect=True`` (validation): every problem of every row is kept, nothing is raised or
    warned. ``collect=False`` (reading): every error of every row is kept, to be raised at the
    end as one :class:`~ebussim.errors.GtfsError` by :meth:`raise_errors`; each kind of
    warning is warned once, naming its first row and how many rows are like it.
    """

    def __init__(self, collect: bool = False):
        self.collect = collect
        self.problems: list[Problem] = []
        self._texts: list[str] = []  # reading: each error as its own GtfsError would say it

    @property
    def n_errors(self) -> int:
        return sum(p.severity == "error" for p in self.problems)

    def add(self, severity, table, label, row, column, value, what, fix, *, count=1, text=None):
        """One problem; when reading, an error is kept for :meth:`raise_errors` and a warning warns.

        ``count``: rows like it (said in the warning); ``text``: the error's message alone,
        when it should not read ``label line N, column C: value what; fix``.
        """
        row = None if row is None else int(row)
        p = Problem(severity, table, row, column, value, f"{what}; {fix}")
        self.problems.append(p)
        if self.collect:
            return
        if severity == "error":
            self._texts.append(text or _text(label, row, column, value, what, fix))
            return
        more = f" ({count} rows like it)" if count > 1 else ""
        warnings.warn(_text(label, row, column, value, what, fix, more), UserWarning, stacklevel=user_stacklevel())

    def raise_errors(self, feed) -> None:
        """Reading: raise the errors found so far as one GtfsError (nothing when there are none).

        One error: its own message. Several: a headline with the count, one line per error
        (at most :data:`MAX_LISTED`, then ``... and N more`` with the command that lists them
        all). ``err.problem`` is the first :class:`Problem`, ``err.problems`` all of them.
        """
        errors = [p for p in self.problems if p.severity == "error"]
        if errors:
            raise feed_error(feed, errors, self._texts[0])

    def rows(self, df, mask, table, label, column, what, fix, *, severity="error", values=None, whats=None):
        """The rows of ``df`` where ``mask`` holds: each kept, or (a warning when reading) the first warned.

        ``values`` (default: ``df[column]``) and ``whats`` (default: ``what`` for all) may be
        given per row, aligned with ``df``.
        """
        mask = np.asarray(mask, dtype=bool)
        if not mask.any():
            return
        idx = np.flatnonzero(mask)
        vals = df[column].to_numpy() if values is None else np.asarray(values, dtype=object)
        lines = df.index.to_numpy()
        if not self.collect and severity == "warning":
            i = int(idx[0])
            w = what if whats is None else whats[i]
            self.add(severity, table, label, lines[i], column, _plain(vals[i]), w, fix, count=len(idx))
            return
        for i in idx:
            w = what if whats is None else whats[i]
            self.add(severity, table, label, lines[i], column, _plain(vals[i]), w, fix)


def feed_error(feed, errors: list[Problem], single: str | None = None) -> GtfsError:
    """One GtfsError for the errors of a feed (see :meth:`Checker.raise_errors`).

    ``single``: the message when there is one error (default: the feed, then the problem).
    """
    if len(errors) == 1:
        p = errors[0]
        msg = single or (p.text if p.table == str(feed) else f"{feed}: {p.text}")
    else:
        lines = [f"  {p.text}" for p in errors[:MAX_LISTED]]
        if len(errors) > MAX_LISTED:
            lines.append(f"  ... and {len(errors) - MAX_LISTED} more; `ebussim gtfs inspect {feed}` lists them all")
        msg = "\n".join([f"{feed}: {len(errors)} errors in the feed; fix them and read it again:", *lines])
    err = GtfsError(msg)
    err.problem, err.problems = errors[0], errors
    return err


_PACKAGE_DIR = str(Path(__file__).resolve().parent)


def user_stacklevel() -> int:
    """``stacklevel`` for ``warnings.warn`` pointing at the first caller outside this package."""
    frame, level = sys._getframe(1), 1
    while frame is not None and str(Path(frame.f_code.co_filename).resolve().parent) == _PACKAGE_DIR:
        frame, level = frame.f_back, level + 1
    return level


def _plain(v):
    return None if v is None else str(v)
