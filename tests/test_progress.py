"""ebussim.progress: one progress style for every long phase (lines, throttling, terminal redraws, quiet)."""

import io

import pytest

from ebussim import progress
from ebussim.errors import RunStopped
from ebussim.progress import Progress, format_duration


class Tty(io.StringIO):
    def isatty(self):
        return True


class _Err:
    """What the phases wrote to (pytest's captured, non-terminal) stderr so far."""

    def __init__(self, capsys):
        self.capsys, self.text = capsys, ""

    def getvalue(self):
        self.text += self.capsys.readouterr().err
        return self.text


@pytest.fixture
def err(capsys, monkeypatch):
    monkeypatch.setattr(progress, "_quiet", False)
    return _Err(capsys)


def test_a_log_gets_plain_lines_throttled_and_one_final_line(err):
    with Progress("optimising", total=1000, unit="variants", interval_s=1e9) as p:
        for done in range(0, 1001, 100):
            p.update(done, note="best 41,200 EUR/yr")
    assert err.getvalue().splitlines() == [
        f"ebussim: optimising | 1,000/1,000 variants (100 %) | best 41,200 EUR/yr | done in {format_duration(p.elapsed_s)}"
    ]


def test_without_throttling_every_update_is_a_line(err):
    with Progress("traffic", total=4, interval_s=0.0) as p:
        for done in (1, 2, 3, 4):
            p.update(done)
    lines = err.getvalue().splitlines()
    assert len(lines[0].split(" | ")) == 2  # the start: phase and elapsed time, nothing done yet
    assert [ln.split(" | ")[1] for ln in lines[1:]] == ["1/4 (25 %)", "2/4 (50 %)", "3/4 (75 %)", "4/4 (100 %)", "4/4 (100 %)"]
    assert " | done in " in lines[-1] and all(" | done in " not in ln for ln in lines[:-1])


def test_simulated_time_reads_as_a_clock(err):
    with Progress("simulating", total=25 * 3600.0, unit="s", interval_s=1e9) as p:
        p.update(6.5 * 3600 + 7, note="56 buses")
    assert err.getvalue().startswith("ebussim: simulating | 06:30:07/25:00:00 | 56 buses | done in ")


def test_a_terminal_line_is_redrawn_in_place_and_ended(monkeypatch):
    tty = Tty()
    monkeypatch.setattr("sys.stderr", tty)  # (set inside the test: pytest resets sys.stderr between phases)
    monkeypatch.setattr(progress, "_quiet", False)
    monkeypatch.setattr(progress, "TTY_INTERVAL_S", 0.0)
    with Progress("map matching", total=2, unit="shapes") as p:
        p.update(1)
        p.update(2)
    out = tty.getvalue()
    assert out.count("\r\x1b[K") == 4  # start, two updates, the final line
    assert out.endswith(" | done in " + format_duration(p.elapsed_s) + "\n") and out.count("\n") == 1


def test_a_phase_ended_by_an_error_leaves_the_error_the_only_line(err, monkeypatch):
    with pytest.raises(ValueError), Progress("netconvert"):
        raise ValueError("bad net")
    with pytest.raises(RunStopped), Progress("simulating", total=10, unit="s") as p:
        p.update(5)
        raise RunStopped("stopped by SIGTERM")
    assert err.getvalue() == ""
    assert progress._active == []  # nothing left owning the line
    tty = Tty()
    monkeypatch.setattr("sys.stderr", tty)
    with pytest.raises(KeyboardInterrupt), Progress("map matching", total=3, unit="shapes"):
        raise KeyboardInterrupt
    assert tty.getvalue().endswith("\r\x1b[K") and "\n" not in tty.getvalue()  # drawn, then erased


def test_nested_phases_each_end_with_their_own_line(err):
    with Progress("network", interval_s=1e9):
        with Progress("netconvert: network from shapes", interval_s=1e9):
            pass
        with Progress("elevation", note="49 points", interval_s=1e9):
            pass
    assert [ln.split(" | ")[0] for ln in err.getvalue().splitlines()] == [
        "ebussim: netconvert: network from shapes", "ebussim: elevation", "ebussim: network"]


def test_quiet_switches_one_phase_or_all_off(err):
    with Progress("traffic", quiet=True) as p:
        p.update(1)
    progress.set_quiet(True)
    try:
        with Progress("netconvert"):
            pass
    finally:
        progress.set_quiet(False)
    assert err.getvalue() == ""


def test_monte_carlo_progress_uses_the_style(err):
    from ebussim.optimise.model import SearchSpace, build_model
    from ebussim.optimise.montecarlo import monte_carlo
    from ebussim.optimise.network import virtual_network

    model = build_model(virtual_network(0), SearchSpace(dod_options=(0.3,), charge_time_s_options=(300.0,)))
    monte_carlo(model, 3000, seed=1, chunk=1000, keep=10, workers=1)
    monte_carlo(model, 2000, seed=1, chunk=1000, keep=10, workers=1, progress=False)
    final = [ln for ln in err.getvalue().splitlines() if " | done in " in ln]
    assert len(final) == 1 and final[0].startswith("ebussim: Monte-Carlo | 3,000/3,000 variants (100 %) | "), err.getvalue()


def test_durations_read_for_people():
    assert [format_duration(s) for s in (4.24, 185.0, 3720.0)] == ["4.2 s", "3 min 05 s", "1 h 02 min"]


def test_a_forked_child_starts_with_no_phase_of_its_parent(err):
    import multiprocessing as mp

    if "fork" not in mp.get_all_start_methods():
        pytest.skip("no fork on this platform: children do not inherit the parent's phases")
    ctx = mp.get_context("fork")
    with Progress("outer", interval_s=1e9):
        q = ctx.Queue()
        p = ctx.Process(target=_report_active, args=(q,))
        p.start()
        got = q.get(timeout=30)
        p.join(timeout=30)
    assert got == 0


def _report_active(q):
    q.put(len(progress._active))
