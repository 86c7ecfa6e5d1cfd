"""The command line: demo, vehicles, cycle with Parquet output."""

import pandas as pd
import pytest

from ebussim.cli import main


def test_demo_runs(capsys, tmp_path):
    assert main(["demo", "--out", str(tmp_path / "day")]) == 0
    out = capsys.readouterr().out
    assert "SORT2" in out and "kWh/km" in out and "1.18 kWh/km" in out
    # and the reference case study's day in SUMO, next to the reference
    assert "180 of 180 trips" in out and "min_soc_pct" in out and "67.000" in out
    # and says what its numbers are: the bus and its load, the driver, what the kWh/km is made of, the load's effect
    assert "Bus solaris_urbino12_platon" in out and "fully loaded (75 passengers" in out and "driver schedule" in out
    assert "auxiliaries" in out and "more than the empty bus" in out and "default average load" in out
    assert (tmp_path / "day" / "case_study" / "figures" / "soc_B1.png").is_file()
    # the scenario file ran end to end, the two layouts were compared, and the reports are named
    assert (tmp_path / "day" / "case_study" / "run.toml").is_file() and "report of the case study" in out
    assert (tmp_path / "day" / "comparison.html").is_file() and "layout_terminal_2" in out
    assert "the energy per km hardly changes" in out  # the two layouts differ in their charger only (load, driver alike)
    assert main(["demo", "--no-day"]) == 0
    assert "180 of 180" not in capsys.readouterr().out


def test_vehicles_lists_and_shows(capsys):
    assert main(["vehicles"]) == 0
    assert "solaris_urbino12_platon" in capsys.readouterr().out
    assert main(["vehicles", "--show", "byd_k9"]) == 0
    out = capsys.readouterr().out
    assert "drag_coefficient" in out and "default" in out and "carculator" in out


def test_cycle_writes_parquet_and_summary(tmp_path, capsys):
    out = tmp_path / "sort2.parquet"
    assert main(["cycle", "SORT2", "--vehicle", "solaris_urbino12_platon", "--passengers", "40", "--ambient-c", "0", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "consumption" in text and "kinetic intensity" in text
    steps = pd.read_parquet(out)
    assert len(steps) == 182
    for col in ("inertial_force_n", "grade_force_n", "rolling_force_n", "aero_force_n", "motor_torque_nm",
                "motor_speed_radps", "current_a", "terminal_voltage_v", "soc", "traction_power_w"):
        assert col in steps.columns
    summary = pd.read_csv(tmp_path / "sort2_summary.csv", index_col=0)["value"]
    assert float(summary["mass_kg"]) == pytest.approx(13790 + 40 * 68)


def test_cycle_tables_are_what_pandas_writes_and_need_no_pandas(tmp_path):
    """The per-step table (CSV, Parquet) reads back bit for bit as ``result.steps``, the summary
    file is byte for byte ``summary.to_frame("value").to_csv()``, and the process writing them
    never imports pandas."""
    import subprocess
    import sys

    import numpy as np

    from ebussim.cycle import CycleResult, run_cycle
    from ebussim.trace import load_cycle
    from ebussim.vehicle import get_vehicle

    result = run_cycle(load_cycle("SORT2"), get_vehicle("byd_k9"), ambient_c=-5.0)
    for name in ("steps.csv", "steps.parquet"):
        summary = result.write(tmp_path / name)
        back = pd.read_csv(tmp_path / name, dtype=float) if name.endswith(".csv") else pd.read_parquet(tmp_path / name)
        assert list(back.columns) == list(result.steps.columns)
        for col in back:
            assert np.array_equal(back[col].to_numpy(), result.steps[col].to_numpy(), equal_nan=True), (name, col)
        assert summary.read_text() == result.summary.to_frame("value").to_csv()
    odd = CycleResult({"time_s": np.array([1.0])}, {"cycle": "x", "a": np.nan, "b": None, "c": np.float64(2.5), "d": 3, "e": True})
    assert odd.write(tmp_path / "odd.csv").read_text() == odd.summary.to_frame("value").to_csv()
    code = ("import sys; from ebussim.cli import main; "
            f"r = main(['cycle', 'SORT2', '--vehicle', 'byd_k9', '--out', {str(tmp_path / 'p.parquet')!r}]); "
            "print(r, 'pandas' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.stdout.strip().splitlines()[-1] == "0 False", done.stdout + done.stderr


def test_cycle_from_a_user_csv(tmp_path, capsys):
    f = tmp_path / "mine.csv"
    f.write_text("time_s,speed_kmh\n0,0\n10,36\n20,36\n30,0\n")
    assert main(["cycle", str(f), "--vehicle", "byd_k9"]) == 0
    assert "mine.csv" in capsys.readouterr().out


def test_cycle_plot_writes_a_png(tmp_path, capsys):
    png = tmp_path / "fig" / "sort1.png"
    assert main(["cycle", "SORT1", "--vehicle", "byd_k9", "--plot", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000


def test_drive_writes_table_and_figure(tmp_path, capsys):
    out, png = tmp_path / "d.parquet", tmp_path / "d.png"
    assert main(["drive", "SORT2", "--vehicle", "solaris_urbino12_platon", "--out", str(out), "--plot", str(png)]) == 0
    text = capsys.readouterr().out
    assert "RMS / max speed error" in text
    steps = pd.read_parquet(out)
    assert {"desired_speed_mps", "pedal", "speed_mps", "current_a", "soc"} <= set(steps.columns)
    assert png.stat().st_size > 10_000


def test_drive_pure_pi_reports_larger_error(capsys):
    assert main(["drive", "SORT2", "--vehicle", "solaris_urbino12_platon", "--no-feedforward"]) == 0
    line = [ln for ln in capsys.readouterr().out.splitlines() if ln.startswith("RMS / max")][0]
    assert float(line.split()[-4]) > 1.0


def test_profile_of_a_gtfs_trip_then_drive(tmp_path, capsys):
    from pathlib import Path

    feed = Path(__file__).parent / "data" / "gtfs" / "israel_route_2126"
    out = tmp_path / "trip.csv"
    assert main(["profile", str(feed), "--trip", "435227_230218", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "18 stops" in text and "profile 18.9 min (+0.0 %)" in text
    prof = pd.read_csv(out)
    assert {"time_s", "speed_mps"} <= set(prof.columns)
    # the written profile is a trace the driver takes as it is
    assert main(["drive", str(out), "--vehicle", "solaris_urbino12_platon"]) == 0
    assert "RMS / max speed error" in capsys.readouterr().out


def test_profile_unknown_trip_is_a_clear_error(capsys):
    from pathlib import Path

    feed = Path(__file__).parent / "data" / "gtfs" / "israel_route_2126"
    assert main(["profile", str(feed), "--trip", "nope"]) == 2
    assert "unknown trip_id 'nope'" in capsys.readouterr().err


def test_drive_a_gps_track_with_comparison_figure(tmp_path, capsys):
    import numpy as np

    from ebussim.trace import load_cycle

    c = load_cycle("SORT2")
    d = np.concatenate([[0.0], np.cumsum(0.5 * (c.speed_mps[1:] + c.speed_mps[:-1]) * c.dt_s)])
    f = tmp_path / "track.csv"
    rows = [f"{t:g},{50.0 + x / 111_195.0:.8f},8.0,{100 + 0.01 * x:.2f}" for t, x in zip(c.time_s, d)]
    f.write_text("time_s,lat,lon,elevation_m\n" + "\n".join(rows) + "\n")
    png = tmp_path / "g.png"
    assert main(["drive", str(f), "--vehicle", "solaris_urbino12_platon", "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    km = float([ln for ln in out.splitlines() if ln.startswith("distance")][0].split()[1])
    assert km == pytest.approx(d[-1] / 1000, rel=0.01)
    assert png.is_file() and (tmp_path / "g_speed.png").is_file()


def test_gtfs_inspect(capsys):
    from pathlib import Path

    feed = Path(__file__).parent / "data" / "gtfs" / "terre-haute-gtfs.zip"
    assert main(["gtfs", "inspect", str(feed)]) == 0
    out = capsys.readouterr().out
    assert "Service days" in out and "busiest day" in out and "Problems:" in out


def test_gtfs_build_and_run(tmp_path, capsys):
    from pathlib import Path

    feed = Path(__file__).parent / "data" / "gtfs" / "israel_route_2126"
    assert main(["gtfs", "build", str(feed), "--date", "2018-03-04", "--out", str(tmp_path / "s"), "--run"]) == 0
    out = capsys.readouterr().out
    assert "1 trips in 1 buses" in out and "18 of 18 stops reached" in out
    assert (tmp_path / "s" / "scenario.sumocfg").is_file()
    assert main(["gtfs", "build", str(feed), "--date", "2018-03-04", "--out", str(tmp_path / "t"), "--depot", "nowhere"]) == 2
    assert "LAT,LON" in capsys.readouterr().err


def test_gtfs_build_network_overrides(tmp_path, capsys):
    from pathlib import Path

    feed = Path(__file__).parent / "data" / "gtfs" / "terre-haute-gtfs.zip"
    out = tmp_path / "s"
    args = ["gtfs", "build", str(feed), "--date", "2017-06-07", "--out", str(out), "--lanes", "2", "--speed-kmh", "40",
            "--tls", "39.467498,-87.414047"]
    assert main(args) == 0
    net = (out / "scenario.net.xml").read_text()
    assert net.count("<tlLogic") == 1  # only the junction asked for
    assert 'index="1" speed="11.11"' in net  # two lanes at 40 km/h
