"""The energy plugin inside libsumo: per-bus energy, SOC, series on disk, a dead child is an error."""

import shutil
from pathlib import Path

import pandas as pd
import pytest

from ebussim.errors import SumoError
from ebussim.simulation.coupled import run_coupled

EXAMPLES = Path(__file__).resolve().parents[1] / "sumo_networks"


def test_coupled_run_on_the_israel_example(tmp_path):
    scen = tmp_path / "s"
    shutil.copytree(EXAMPLES / "israel_2126_shapes", scen)
    r = run_coupled(scen / "scenario.sumocfg", tmp_path / "out", soc_start=0.9)
    b = r.buses.iloc[0]
    kwh_per_km = b["terminal_kwh"] / b["distance_km"]
    print(f"Israel 2126 in SUMO: {b['distance_km']:.2f} km, {kwh_per_km:.3f} kWh/km, SOC {b['soc_start']:.3f} -> {b['soc_end']:.4f}")
    assert 4.5 < b["distance_km"] < 6.0  # the 5.1 km trip on the network
    assert 0.8 < kwh_per_km < 2.0  # Table 2 bus, fully loaded, in city driving
    assert b["soc_end"] < b["soc_start"] and b["soc_min"] <= b["soc_end"]
    # the battery's terminal energy is what traction and auxiliaries took, less the regen it accepted
    assert b["terminal_kwh"] == pytest.approx(b["traction_kwh"] + b["auxiliary_kwh"] - b["regen_kwh"], rel=1e-9)
    series = pd.concat(pd.read_parquet(p) for p in r.series)
    assert series["soc"].iloc[-1] == pytest.approx(b["soc_end"])
    assert (series["time_s"].diff().dropna() >= 0).all()


def test_missing_config_is_a_clear_error(tmp_path):
    with pytest.raises(SumoError, match="no such SUMO configuration"):
        run_coupled(tmp_path / "nope.sumocfg", tmp_path / "out")


def test_importing_libsumo_here_drops_its_pyarrow_version_notice_and_nothing_else():
    """``import libsumo`` prints a notice when pyarrow's version differs from the libarrow it was
    built with (a print, not a warning); ebussim's import filters that text only."""
    import subprocess
    import sys

    src = str(Path(__file__).resolve().parents[1] / "src")
    code = ("import sys; sys.path.insert(0, %r); print('before')\n"
            "from ebussim.simulation.session import import_libsumo; m = import_libsumo(); print('after', m.__name__)") % src
    ours = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert ours.stdout.splitlines() == ["before", "after libsumo"] and "pyarrow" not in ours.stderr
    plain = subprocess.run([sys.executable, "-c", "import libsumo"], capture_output=True, text=True, check=True)
    assert all(ln.startswith(("Warning! pyarrow", " Try to uninstall pyarrow")) for ln in plain.stdout.splitlines())
