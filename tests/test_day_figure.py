"""SOC over the day (the reference's Figure 6): figures written, minimum exact, decimation lossless at the extremes."""

import doctest

import numpy as np
import pandas as pd
import pytest
from matplotlib.image import imread
from matplotlib.text import Annotation

from ebussim.errors import ParameterError
from ebussim.report import day_figure
from ebussim.report.day_figure import (
    charging_intervals_s,
    decimate_minmax,
    plot_soc_day,
    plot_soc_fleet,
    soc_minimum,
    write_soc_figures,
)

CHARGER_W = 120e3


def block(bus, start_s, soc0, legs, *, gap_after=None, gap_s=0):
    """One bus's 1 s rows: ``legs`` of (seconds, SOC change, charging?) driven one after the other.

    SOC moves linearly within a leg; ``gap_after`` leg index: the bus leaves the simulation
    for ``gap_s`` seconds after that leg.
    """
    times, socs, power = [], [], []
    t, soc = float(start_s), soc0
    for k, (dur, dsoc, charging) in enumerate(legs):
        steps = np.arange(1, dur + 1)
        times.append(t + steps)
        socs.append(soc + dsoc * steps / dur)
        power.append(np.full(dur, CHARGER_W if charging else 0.0))
        t, soc = t + dur, soc + dsoc
        if k == gap_after:
            t += gap_s
    n = sum(len(x) for x in times)
    soc = np.concatenate(socs)
    return pd.DataFrame({
        "time_s": np.concatenate(times), "bus": bus, "soc": soc,
        "speed_mps": np.where(np.concatenate(power) > 0, 0.0, 8.0),
        "terminal_power_w": np.full(n, 40e3), "charger_power_w": np.concatenate(power),
    })


@pytest.fixture(scope="module")
def day():
    """Three blocks with a known SOC path, interleaved by time as the simulation writes them.

    A: from 06:00, 100 % -> 70 % in 3000 s, a 300 s charge to 75 %, 1800 s down to 55 % (the
    minimum, at 07:25), then up 1 % by regeneration. B/2: a one-sample dip to 40 % inside a
    long flat stretch (a decimation trap). C: leaves the simulation for 20 min and runs past 24:00.
    """
    a = block("A", 21_600, 1.0, [(3000, -0.30, False), (300, 0.05, True), (1800, -0.20, False), (600, 0.01, False)])
    b = block("B/2", 25_000, 0.9, [(4000, -0.10, False), (600, 0.05, True), (4000, -0.05, False)])
    b.loc[b.index[5_777], "soc"] = 0.40
    c = block("C", 85_000, 0.8, [(1200, -0.10, False), (1200, -0.10, False)], gap_after=0, gap_s=1200)  # past 24:00
    series = pd.concat([a, b, c], ignore_index=True).sort_values("time_s", kind="stable", ignore_index=True)
    trips = pd.DataFrame({"bus": ["A", "A", "B/2"], "trip_id": ["a1", "a2", "b1"],
                          "depart_s": [21_700.0, 25_000.0, 25_100.0], "arrive_s": [24_500.0, 27_000.0, 28_000.0]})
    overnight = pd.DataFrame({"bus": "A", "time_s": 28_000 + 60.0 * np.arange(60),
                              "soc": np.minimum(1.0, 0.56 + 0.01 * np.arange(60))})
    stranded = pd.DataFrame({"bus": ["C"], "time_s": [88_600.0], "soc": [0.6]})
    return series, trips, overnight, stranded


def annotation(fig):
    found = [a for a in fig.axes[0].texts if isinstance(a, Annotation) and a.get_gid() == "soc_minimum"]
    assert len(found) == 1
    return found[0]


def test_minimum_of_a_known_path(day):
    series, *_ = day
    m = soc_minimum(series, "A")
    assert m.soc == pytest.approx(0.55, abs=1e-12)
    assert m.time_s == 21_600 + 3000 + 300 + 1800
    assert soc_minimum(series, "B/2").soc == 0.40  # the one-sample dip
    assert soc_minimum(series, "B/2").soc == series.loc[series.bus == "B/2", "soc"].min()


def test_annotated_minimum_is_the_series_minimum(day):
    series, trips, overnight, stranded = day
    for bus in ("A", "B/2"):
        fig = plot_soc_day(series, bus=bus, trips=trips, overnight=overnight, reserve_soc=0.3)
        rows = series[series.bus == bus]
        i = rows.soc.to_numpy().argmin()
        ann = annotation(fig)
        assert ann.xy == (rows.time_s.iloc[i] / 3600.0, rows.soc.iloc[i] * 100.0)
        assert f"{rows.soc.min() * 100:.1f} %" in ann.get_text()
        # the drawn line holds the minimum too (decimation keeps it)
        day_line = next(line for line in fig.axes[0].lines if line.get_label() == "SOC in service")
        assert np.nanmin(day_line.get_ydata()) == rows.soc.min() * 100.0
        assert len(day_line.get_ydata()) <= 4100


def test_layers_of_the_day_figure(day):
    series, trips, overnight, stranded = day
    fig = plot_soc_day(series, bus="A", trips=trips, overnight=overnight, reserve_soc=0.3, stranded=stranded)
    labels = [h.get_label() for h in fig.axes[0].get_legend_handles_labels()[0]]
    assert "overnight depot charge" in labels and "reserve 30 %" in labels
    assert "charging (1x, 5 min)" in labels and "revenue trips (2)" in labels
    assert "stranded" not in labels  # C's, not A's
    fig = plot_soc_day(series, bus="C", stranded=stranded)
    labels = fig.axes[0].get_legend_handles_labels()[1]
    assert "stranded" in labels and not any(label.startswith("charging") for label in labels)
    line = next(line for line in fig.axes[0].lines if line.get_label() == "SOC in service")
    assert np.isnan(line.get_ydata()).sum() == 1  # the 20 min out of the simulation is not bridged
    assert fig.axes[0].get_xlim()[1] > 24.0  # past midnight stays on one axis (24:xx)


def test_charging_periods_from_charger_power(day):
    series, *_ = day
    rows = series[series.bus == "A"]
    iv = charging_intervals_s(rows.time_s.to_numpy(), rows.charger_power_w.to_numpy())
    np.testing.assert_array_equal(iv, [[21_600 + 3001, 21_600 + 3301]])  # 300 one-second steps


def slow_decimate(v, max_points):
    """Oracle: the same buckets walked one by one."""
    n = len(v)
    if n <= max_points:
        return np.arange(n)
    buckets = max_points // 2 - 1
    size = -(-n // buckets)
    keep = {0, n - 1}
    for s in range(0, n, size):
        chunk = v[s : s + size]
        keep |= {s + int(np.argmin(chunk)), s + int(np.argmax(chunk))}
    return np.array(sorted(keep))


@pytest.mark.parametrize("n, max_points", [(10, 20), (1000, 100), (65_149, 4000), (12_345, 7), (4001, 4000)])
def test_decimation_keeps_the_exact_extremes(n, max_points):
    rng = np.random.default_rng(n)
    v = np.cumsum(rng.normal(size=n))
    v[rng.integers(n)] = v.min() - 5.0  # a one-sample spike each way
    v[rng.integers(n)] = v.max() + 5.0
    idx = decimate_minmax(v, max_points=max_points)
    assert len(idx) <= max(max_points, n if n <= max_points else 0)
    assert v[idx].min() == v.min() and v[idx].max() == v.max()
    assert idx[0] == 0 and idx[-1] == n - 1 and np.all(np.diff(idx) > 0)
    np.testing.assert_array_equal(idx, slow_decimate(v, max_points))


def test_fleet_figure_and_envelope(day):
    series, _, overnight, _ = day
    fig = plot_soc_fleet(series, overnight=overnight, reserve_soc=0.3)
    i = series.soc.to_numpy().argmin()
    assert annotation(fig).xy == (series.time_s.iloc[i] / 3600.0, series.soc.iloc[i] * 100.0)
    env = next(line for line in fig.axes[0].lines if line.get_label().startswith("fleet minimum"))
    assert np.nanmin(env.get_ydata()) == series.soc.min() * 100.0
    fig = plot_soc_fleet(series, max_lines=2)
    assert "SOC of 2 blocks (of 3, lowest minima)" in fig.axes[0].get_legend_handles_labels()[1]


def test_writes_one_png_per_bus_and_the_fleet(day, tmp_path):
    series, trips, overnight, stranded = day
    paths = write_soc_figures(series, tmp_path / "fig", trips=trips, overnight=overnight, reserve_soc=0.2, stranded=stranded)
    assert [p.name for p in paths] == ["soc_A.png", "soc_B_2.png", "soc_C.png", "soc_fleet.png"]
    for p in paths:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 20_000
        img = imread(p)
        assert img.shape[0] > 400 and img.shape[1] > 1000
        assert img[..., :3].std() > 0.05  # not a blank canvas
        colours = np.unique((img[::4, ::4, :3] * 255).astype(np.uint8).reshape(-1, 3), axis=0)
        assert len(colours) > 50


def test_file_names_are_safe_and_unique(tmp_path):
    rows = pd.concat([block(bus, 0, 0.9, [(200, -0.1, False)]) for bus in ("a/b", "a_b", "fleet")], ignore_index=True)
    names = [p.name for p in write_soc_figures(rows, tmp_path)]
    assert names == ["soc_a_b.png", "soc_a_b-2.png", "soc_fleet-2.png", "soc_fleet.png"]


def test_rows_in_any_order(day):
    series, *_ = day
    shuffled = series.sample(frac=1.0, random_state=3)
    assert soc_minimum(shuffled, "A") == soc_minimum(series, "A")
    a = annotation(plot_soc_day(shuffled, bus="A")).xy
    assert a == annotation(plot_soc_day(series, bus="A")).xy


def test_categorical_bus_column_as_the_simulation_writes_it(day):
    series, *_ = day
    cat = series.assign(bus=pd.Categorical(series.bus, categories=["A", "B/2", "C", "never_ran"]))
    assert soc_minimum(cat, "A") == soc_minimum(series, "A")
    with pytest.raises(ParameterError, match="'never_ran' is not in series"):
        soc_minimum(cat, "never_ran")  # a category without rows has no figure


def test_missing_column_is_named(day, tmp_path):
    series, trips, overnight, _ = day
    with pytest.raises(ParameterError, match=r"series is missing column 'soc' .*needs time_s"):
        plot_soc_day(series.drop(columns="soc"), bus="A")
    with pytest.raises(ParameterError, match=r"trips is missing column 'arrive_s'"):
        plot_soc_day(series, bus="A", trips=trips.drop(columns="arrive_s"))
    with pytest.raises(ParameterError, match=r"overnight is missing column 'time_s'"):
        write_soc_figures(series, tmp_path, overnight=overnight.drop(columns="time_s"))


def test_unknown_bus_is_named(day):
    series, *_ = day
    with pytest.raises(ParameterError, match=r"bus 'Z' is not in series \(it has A, B/2, C\); pass one of"):
        plot_soc_day(series, bus="Z")
    with pytest.raises(ParameterError, match="bus 'Z' is not in series"):
        soc_minimum(series, "Z")


def test_bad_values_are_refused(day):
    series, *_ = day
    with pytest.raises(ParameterError, match=r"series\['soc'\] must be a fraction in \[0, 1\].*percent: divide by 100"):
        plot_soc_fleet(series.assign(soc=series.soc * 100))
    with pytest.raises(ParameterError, match=r"reserve_soc must be a fraction .*percent"):
        plot_soc_day(series, bus="A", reserve_soc=20)
    with pytest.raises(ParameterError, match=r"series\['time_s'\] has 1 missing"):
        plot_soc_day(series.assign(time_s=series.time_s.where(series.index != 5)), bus="A")
    with pytest.raises(ParameterError, match="no rows"):
        plot_soc_fleet(series.iloc[:0])


def test_docstring_examples():
    result = doctest.testmod(day_figure, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0 and result.failed == 0
