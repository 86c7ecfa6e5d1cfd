"""One progress style for every long phase (OSM import, netconvert, traffic, simulation, optimiser).

A phase says what it is, how far it is (done/total in its unit, or simulated time) and how long
it has run, on stderr::

    with Progress("optimising", total=1_000_000, unit="variants") as p:
        for done in ...:
            p.update(done, note="best 41,200 EUR/yr")

On a terminal the line is redrawn in place (``\\r``, at most 10 times a second); when stderr is
not a terminal (CI logs, pipes, files) a plain line is written at most every ``interval_s`` so
logs stay short. Every phase that completes ends with one final line (``done in``), so a log
shows which phases ran and how long each took; a phase ended by an exception writes nothing
more (on a terminal its line is erased), so the error that follows stays the one line a user
reads (``ebussim: error: ...``, or the stop message). A phase without
counts (``total=None``, e.g. one netconvert run) still shows its elapsed time: a background
ticker redraws it while the caller blocks. Nested phases print their own lines; the outer
phase redraws after the inner one ends.

``quiet`` switches one phase off; :func:`set_quiet` (or ``EBUSSIM_QUIET=1``) all of them, e.g.
for a ``--quiet`` option. Output only: a phase never changes what the work computes.
"""

from __future__ import annotations

import os
import sys
import threading
import time

__all__ = ["Progress", "set_quiet", "format_duration"]

#: Seconds between plain lines when stderr is not a terminal.
PLAIN_INTERVAL_S = 5.0
#: Seconds between redraws on a terminal.
TTY_INTERVAL_S = 0.1

_quiet = os.environ.get("EBUSSIM_QUIET", "") not in ("", "0")
_lock = threading.RLock()
_active: list["Progress"] = []


def _after_fork_in_child() -> None:
    """A forked worker (process pool, simulation child) starts with no phase and a free lock: the
    parent's phases are the parent's, and a lock a ticker thread held at the fork would never be released."""
    global _lock
    _lock = threading.RLock()
    _active.clear()


if hasattr(os, "register_at_fork"):
    os.register_at_fork(after_in_child=_after_fork_in_child)


def set_quiet(quiet: bool = True) -> None:
    """Switch every phase's progress off (``True``) or back on."""
    global _quiet
    _quiet = bool(quiet)


def format_duration(seconds: float) -> str:
    """``4.2 s``, ``3 min 05 s``, ``1 h 02 min``: wall time for people."""
    s = max(float(seconds), 0.0)
    if s < 60.0:
        return f"{s:.1f} s"
    if s < 3600.0:
        return f"{int(s // 60)} min {int(s % 60):02d} s"
    return f"{int(s // 3600)} h {int(s % 3600 // 60):02d} min"


def clock_hms(seconds: float) -> str:
    """Simulated time of day as hh:mm:ss (hours past 24 kept, like GTFS)."""
    s = int(round(seconds))
    return f"{s // 3600:02d}:{s % 3600 // 60:02d}:{s % 60:02d}"


def _amount(value: float, unit: str) -> str:
    if unit == "s":  # simulated seconds read as a clock
        return clock_hms(value)
    if float(value).is_integer():
        return f"{int(value):,}"
    return f"{value:,.1f}"


class Progress:
    """One phase's progress on stderr (see the module docstring).

    phase : what runs, e.g. ``"netconvert"``, ``"traffic"`` (shown first on every line).
    total : amount at the end (``None``: unknown; elapsed time only).
    unit : unit of done/total (``"s"`` is simulated time, shown as hh:mm:ss); empty for counts.
    note : shown after the amount (what is being done); :meth:`update` may change it.
    quiet : nothing is written for this phase.
    interval_s : seconds between plain (non-terminal) lines; default :data:`PLAIN_INTERVAL_S`.
    """

    def __init__(self, phase: str, total: float | None = None, unit: str = "", *, note: str = "", quiet: bool = False,
                 interval_s: float | None = None):
        self.phase = str(phase)
        self.total = None if total is None else float(total)
        self.unit = str(unit)
        self.quiet = bool(quiet)
        self.interval_s = PLAIN_INTERVAL_S if interval_s is None else float(interval_s)
        self.done: float | None = None
        self.note = str(note)
        self._t0 = None
        self._t_end = None
        self._last_write = -1e9
        self._ticker = None
        self._stop = threading.Event()

    # --- the caller's API ---------------------------------------------------------------------

    def __enter__(self) -> "Progress":
        return self.start()

    def start(self, t0: float | None = None) -> "Progress":
        """Begin the phase (what ``with`` does); ``t0``: its ``time.perf_counter()`` start if earlier."""
        now = time.perf_counter()
        self._t0 = now if t0 is None else float(t0)
        self._last_write = now
        self._tty = self._is_tty()
        with _lock:
            _active.append(self)
        if self._on:
            self._write(force=self._tty)  # a log gets its first line only after interval_s (short phases: the final line)
            if self.total is None:  # nothing will call update() while the caller blocks
                self._ticker = threading.Thread(target=self._tick, name=f"progress {self.phase}", daemon=True)
                self._ticker.start()
        return self

    def update(self, done: float, note: str | None = None) -> None:
        """Record how far the phase is (in ``unit``) and redraw if it is time to."""
        self.done = float(done)
        if note is not None:
            self.note = str(note)
        if self._on:
            self._write()

    def __exit__(self, exc_type, exc, tb) -> None:
        self.close("done" if exc_type is None else None)

    def close(self, outcome: str | None = "done") -> None:
        """End the phase: its final line ``<outcome> in <elapsed>``, or (``None``: ended by an error) no line, the
        terminal's line erased. A second call does nothing."""
        self._stop.set()
        if self._ticker is not None:
            self._ticker.join()
            self._ticker = None
        with _lock:
            if self not in _active:
                return
            _active.remove(self)
            self._t_end = time.perf_counter()
            if self._on and outcome is not None:
                self._emit(self._line(final=outcome), final=True)
            elif self._on and self._tty:
                self._emit("", final=False)
            if _active and _active[-1]._on and self._tty:  # the outer phase takes the terminal line back
                _active[-1]._write(force=True)

    @property
    def elapsed_s(self) -> float:
        """Wall time of the phase so far [s] (frozen once it ended)."""
        if self._t0 is None:
            return 0.0
        return (time.perf_counter() if self._t_end is None else self._t_end) - self._t0

    # --- rendering ----------------------------------------------------------------------------

    @property
    def _on(self) -> bool:
        return not (self.quiet or _quiet)

    @staticmethod
    def _is_tty() -> bool:
        try:
            return sys.stderr.isatty()
        except (AttributeError, ValueError):
            return False

    def _line(self, final: str | None = None) -> str:
        parts = [f"ebussim: {self.phase}"]
        if self.done is not None:
            amount = _amount(self.done, self.unit)
            if self.total is not None:
                amount += f"/{_amount(self.total, self.unit)}"
            if self.unit and self.unit != "s":
                amount += f" {self.unit}"
            if self.total is not None and self.total > 0 and self.unit != "s":
                amount += f" ({100.0 * self.done / self.total:.0f} %)"
            parts.append(amount)
        if self.note:
            parts.append(self.note)
        parts.append(f"{final} in {format_duration(self.elapsed_s)}" if final else format_duration(self.elapsed_s))
        return " | ".join(parts)

    def _write(self, force: bool = False) -> None:
        now = time.perf_counter()
        with _lock:
            if _active and _active[-1] is not self:  # an inner phase owns the line
                return
            if not force and now - self._last_write < (TTY_INTERVAL_S if self._tty else self.interval_s):
                return
            self._last_write = now
            self._emit(self._line(), final=False)

    def _emit(self, text: str, final: bool) -> None:
        stream = sys.stderr  # looked up each time: pytest's capture and redirections replace it
        try:
            if self._tty:
                stream.write("\r\x1b[K" + text + ("\n" if final else ""))
            else:
                stream.write(text + "\n")
            stream.flush()
        except (OSError, ValueError):  # a closed or broken stderr must not stop the work
            pass

    def _tick(self) -> None:
        while not self._stop.wait(TTY_INTERVAL_S * 10 if self._tty else self.interval_s):
            self._write(force=True)
