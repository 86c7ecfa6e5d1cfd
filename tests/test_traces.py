"""Every shipped driving cycle loads, with the duration and distance its source states."""

import hashlib
import warnings
from pathlib import Path

import numpy as np
import pytest

from ebussim.dutycycle import duty_cycle_metrics
from ebussim.trace import CYCLES, cycle_path, load_cycle, read_trace, resolve_trace

SHARED = Path(__file__).resolve().parents[2] / "shared" / "data" / "cycles"

# Durations and distances as stated by shared/data/README.md (the sources' own figures).
STATED = {
    "SORT1": (152, 518.6),
    "SORT2": (182, 938.1),
    "SORT3": (225, 1456.9),
    "MANHATTAN": (1089, 3320),
    "NEWYORKBUS": (600, 990),
    "OCC": (1909, 10530),
    "CBD": (None, 3230),
    "VECTO_URBAN_13M": (8130, 39550),
}


@pytest.mark.parametrize("name", list(CYCLES))
def test_shipped_cycle_loads(name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        t = load_cycle(name)
    assert len(t.time_s) > 100 and np.all(t.speed_mps >= 0)
    if name in STATED:
        dur, dist = STATED[name]
        if dur is not None:
            assert t.duration_s == pytest.approx(dur, abs=1)
        assert t.distance_m == pytest.approx(dist, rel=0.006)


def test_vecto_gradient_is_aligned():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        t = load_cycle("VECTO_URBAN_13M")
    assert t.grade is not None and len(t.grade) == len(t.time_s)
    assert t.grade[0] == pytest.approx(-0.07)


@pytest.mark.skipif(not SHARED.is_dir(), reason="shared/data not beside the checkout")
def test_shipped_copies_equal_the_shared_originals():
    for f in sorted(SHARED.glob("*.csv")):
        shipped = cycle_path(f.name)
        assert shipped.is_file(), f"{f.name} is not shipped in the package"
        assert hashlib.sha256(shipped.read_bytes()).digest() == hashlib.sha256(f.read_bytes()).digest()


@pytest.mark.skipif(not SHARED.is_dir(), reason="shared/data not beside the checkout")
def test_every_file_in_shared_cycles_loads():
    for f in sorted(SHARED.glob("*.csv")):
        if f.name == "vecto_bus_gradient.csv":
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            if f.name == "sort_1_2_3.csv":
                traces = [read_trace(f, column=c) for c in ("SORT1_kmh", "SORT2_kmh", "SORT3_kmh")]
            elif f.name == "vecto_bus_cycles.csv":
                traces = [read_trace(f, column="Urban, 13m", grade_file=SHARED / "vecto_bus_gradient.csv")]
            else:
                traces = [read_trace(f)]
        for t in traces:
            assert t.distance_m > 0


def test_resolve_trace_accepts_names_files_and_columns(tmp_path):
    assert resolve_trace("sort2").name == "SORT2"
    p = tmp_path / "two.csv"
    p.write_text("time_s,a_kmh,b_mps\n0,0,0\n1,36,1\n")
    assert resolve_trace(f"{p}:b_mps").speed_mps[1] == 1.0
    assert resolve_trace(str(p), column="a_kmh").speed_mps[1] == pytest.approx(10.0)


def test_elevation_and_grade_columns(tmp_path):
    p = tmp_path / "hill.csv"
    p.write_text("time_s,speed_mps,elevation_m\n0,5,0\n1,5,0.1\n2,5,0.2\n")
    t = read_trace(p)
    np.testing.assert_allclose(t.step_slope_rad(), np.arctan(0.02))
    q = tmp_path / "g.csv"
    q.write_text("time_s,speed_mps,grade_pct\n0,5,2\n1,5,2\n")
    np.testing.assert_allclose(read_trace(q).step_slope_rad(), np.arctan(0.02))


def test_duty_cycle_metrics_hand_check():
    # 0 -> 10 m/s in 10 s, 80 s cruise, 10 s braking: KE per kg 50 J over 900 m.
    t = np.arange(101.0)
    v = np.clip(np.minimum(t, 100 - t), 0, 10)
    m = duty_cycle_metrics(t, v)
    assert m["characteristic_accel_mps2"] == pytest.approx(50.0 / 900.0)
    v_mid = 0.5 * (v[1:] + v[:-1])
    assert m["aerodynamic_speed_mps"] == pytest.approx(np.sqrt(np.sum(v_mid**3) / 900.0))
    assert m["kinetic_intensity_per_km"] == pytest.approx(1000 * (50 / 900) / (np.sum(v_mid**3) / 900.0))
    # climbing counts as potential energy: 10 m/s for 100 s while rising 10 m is g*10 J/kg over 1 km
    m2 = duty_cycle_metrics(t, np.full(101, 10.0), elevation_m=np.linspace(0, 10, 101))
    assert m2["characteristic_accel_mps2"] == pytest.approx(9.80665 * 10 / 1000.0)


def test_kinetic_intensity_orders_the_cycles():
    # Stop-and-go Manhattan is more kinetically intense than suburban SORT 3 and highway-like UDDS.
    ki = {n: duty_cycle_metrics(load_cycle(n).time_s, load_cycle(n).speed_mps)["kinetic_intensity_per_km"] for n in ("MANHATTAN", "SORT3", "UDDSHDV")}
    assert ki["MANHATTAN"] > ki["SORT3"] > ki["UDDSHDV"]


def test_a_plain_numeric_csv_reads_through_numpy_as_through_the_rows(tmp_path, monkeypatch):
    """The fast path (numpy's loadtxt on a comma-separated table of numbers) gives the same trace,
    bit for bit, as the row-by-row reader; a blank inside is still refused, naming its sample."""
    import numpy as np

    import ebussim.trace as trace_mod
    from ebussim.errors import TraceError

    rng = np.random.default_rng(0)
    t = np.arange(500.0)
    v = np.round(rng.uniform(0, 15, 500), 6)
    z = np.round(rng.uniform(0, 30, 500), 3)
    path = tmp_path / "t.csv"
    path.write_text("\n" + "time_s,speed_kmh,elevation_m\n"
                    + "\n".join(f"{a:g},{float(b)!r}, {float(c)!r} " for a, b, c in zip(t, v, z)) + "\n\n")
    fast = trace_mod.read_trace(path)
    assert isinstance(trace_mod._read_table(path)[1], np.ndarray)  # the fast path took it, blank lines and blanks in lines included
    crlf = tmp_path / "crlf.csv"
    crlf.write_bytes(path.read_text().rstrip("\n").replace("\n", "\r\n").encode())  # CR LF, no line end after the last row
    assert isinstance(trace_mod._read_table(crlf)[1], np.ndarray)
    assert np.array_equal(trace_mod.read_trace(crlf).speed_mps, fast.speed_mps)
    calls = []
    real = trace_mod.np.loadtxt

    def refused(*a, **k):
        calls.append(a)
        raise ValueError("off")

    monkeypatch.setattr(trace_mod.np, "loadtxt", refused)
    rows = trace_mod.read_trace(path)
    monkeypatch.setattr(trace_mod.np, "loadtxt", real)
    assert calls  # the second read took the rows
    for name in ("time_s", "speed_mps", "elevation_m"):
        assert np.array_equal(getattr(fast, name), getattr(rows, name)), name
    assert np.allclose(fast.speed_mps, v / 3.6)
    bad = tmp_path / "bad.csv"
    bad.write_text("time_s,speed_mps\n0,1\n1,\n2,3\n")
    with pytest.raises(TraceError, match=r"speed is nan at sample 1"):
        trace_mod.read_trace(bad)
