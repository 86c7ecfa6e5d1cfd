"""The command line computes nothing: it imports neither the simulation nor the energy core, and
the optimiser's study, its summary and the day's figures are library calls."""

import ast
import json
import types
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import ebussim.cli as cli
from ebussim.optimise.study import OptimiseSettings, optimise_network

#: Packages cli.py must not import, directly or at any level of a function body.
FORBIDDEN = ("ebussim.simulation", "ebussim.energy")

#: summary.json keys that are wall times (the only ones two identical runs may differ in).
WALL_KEYS = {"mc_wall_s", "mc_s_per_1e5_variants", "exact_wall_s"}


def forbidden_imports(source: str, package: str = "ebussim") -> list[str]:
    """Modules of FORBIDDEN that ``source`` (a module of ``package``) imports, with their line numbers.

    Counts ``import a.b``, ``from a.b import c``, ``from a import b`` (b a forbidden subpackage),
    relative imports, and ``__import__("a.b")`` / ``importlib.import_module("a.b")`` with a literal name.
    """
    found = []

    def check(name, lineno):
        if any(name == f or name.startswith(f + ".") for f in FORBIDDEN):
            found.append(f"{lineno}: {name}")

    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            for a in node.names:
                check(a.name, node.lineno)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:  # relative to the module's package
                parent = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                base = ".".join([*parent, base] if base else parent)
            check(base, node.lineno)
            for a in node.names:
                check(f"{base}.{a.name}", node.lineno)
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else ""
            if name in ("__import__", "import_module") and isinstance(node.args[0].value, str):
                check(node.args[0].value, node.lineno)
    return found


@pytest.mark.parametrize("source", [
    "import ebussim.energy",
    "import ebussim.simulation.coupled as c",
    "from ebussim.energy import KernelOptions",
    "from ebussim.energy.auxiliary import check_ambient_c",
    "from ebussim import simulation",
    "from .simulation.coupled import read_series",
    "from . import energy",
    "def f():\n    if True:\n        from ebussim.simulation.session import run_day\n",
    "__import__('ebussim.energy')",
    "importlib.import_module('ebussim.simulation.coupled')",
])
def test_the_import_check_sees_every_form(source):
    assert forbidden_imports(source)


@pytest.mark.parametrize("source", ["from ebussim.day import simulate_day", "import ebussim.energetic",
                                    "from ebussim.report.day_figure import write_day_figures", "from . import cycle"])
def test_the_import_check_passes_other_modules(source):
    assert forbidden_imports(source) == []


def test_cli_imports_neither_simulation_nor_energy():
    source = Path(cli.__file__).read_text(encoding="utf-8")
    assert forbidden_imports(source) == []


def test_optimise_settings_defaults_are_the_cli_defaults():
    """The CLI's option defaults and the library's settings defaults are the same study."""
    args = cli.build_parser().parse_args(["optimise", "virtual", "--out", "unused"])
    built = cli._optimise_settings(args)
    assert built == OptimiseSettings()
    args = cli.build_parser().parse_args(["optimise", "virtual", "--out", "unused", "--vary", "--no-mass-feedback",
                                          "--routes", "1", "2", "--quiet", "--seed", "5"])
    built = cli._optimise_settings(args)
    assert (built.vary, built.mass_feedback, built.routes, built.progress, built.seed) == (True, False, ("1", "2"), False, 5)


@pytest.mark.parametrize("bad", [{"variants": 0}, {"chunk": 2.5}, {"seed": -1}, {"workers": 0}, {"exact_time_limit_s": 0.0},
                                 {"dod": 1.5}, {"max_battery_kwh": -1.0}])
def test_optimise_settings_refuse_bad_values(bad):
    from ebussim.errors import ParameterError

    with pytest.raises(ParameterError, match=next(iter(bad))):
        OptimiseSettings(**bad)


def test_optimise_network_gives_the_cli_summary(tmp_path, capsys):
    argv = ["optimise", "virtual:2", "--variants", "20000", "--chunk", "10000", "--workers", "1", "--quiet", "--exact"]
    assert cli.main([*argv, "--out", str(tmp_path / "cli")]) == 0
    printed = capsys.readouterr().out
    from_cli = json.loads((tmp_path / "cli" / "summary.json").read_text())

    stages = []
    settings = OptimiseSettings(variants=20_000, seed=0, chunk=10_000, workers=1, exact=True, progress=False)
    r = optimise_network("virtual:2", settings, tmp_path / "lib", on_stage=lambda stage, res: stages.append(stage))
    assert stages == ["model", "montecarlo", "exact"]
    assert set(r.summary) == set(from_cli)
    for key, value in from_cli.items():
        if key not in WALL_KEYS:
            assert r.summary[key] == value, key
    # what the CLI printed is the library's numbers
    assert f"{r.summary['mc_best_eur_per_year']:,.0f} EUR/year" in printed
    assert f"Monte-Carlo best is {100 * r.summary['mc_gap_to_exact']:.2f} % above it" in printed
    assert json.loads((tmp_path / "lib" / "summary.json").read_text()) == json.loads(json.dumps(r.summary, default=float))
    assert len(r.top) == len(r.mc.cost_eur_per_year) and (np.diff(r.top["cost_eur_per_year"]) >= 0).all()
    assert 1 <= len(r.dod_curves) <= 2
    for f in ("best_lines.csv", "best_stations.csv", "best_variants.parquet", "network.json"):
        assert (tmp_path / "lib" / f).is_file(), f
    assert not (tmp_path / "lib" / "sorted_costs.png").exists()  # figures are the report layer's


def test_optimise_network_without_a_feasible_variant(tmp_path):
    settings = OptimiseSettings(variants=2_000, workers=1, max_battery_kwh=5.0, progress=False)
    r = optimise_network("virtual", settings, tmp_path)
    assert not r.feasible and r.summary is None and r.mc.n_variants == 2_000
    assert sorted(p.name for p in tmp_path.iterdir()) == ["network.json"]


def test_write_day_figures_from_a_day_result(tmp_path):
    """The figures of ``ebussim simulate`` come from the day's result and its run folder alone."""
    from ebussim.report.day_figure import write_day_figures

    t = np.arange(21_600.0, 21_600.0 + 600)
    series = pd.concat([pd.DataFrame({"time_s": t, "bus": bus, "soc": np.linspace(0.9, soc_end, len(t)),
                                      "charger_power_w": 0.0}) for bus, soc_end in (("b1", 0.5), ("b/2", 0.7))],
                       ignore_index=True)
    (tmp_path / "series").mkdir()
    series.to_parquet(tmp_path / "series" / "part-000000.parquet", index=False)
    empty = pd.DataFrame({"bus": [], "time_s": [], "soc": []})
    result = types.SimpleNamespace(
        folder=tmp_path, stranded=empty,
        trips=pd.DataFrame({"bus": ["b1"], "trip_id": ["t1"], "depart_s": [21_700.0], "arrive_s": [22_000.0]}),
        overnight_soc=pd.DataFrame({"bus": ["b1"], "time_s": [23_000.0], "soc": [0.6]}),
    )
    paths = write_day_figures(result, reserve_soc=0.2)
    assert [p.name for p in paths] == ["soc_b1.png", "soc_b_2.png", "soc_fleet.png"]
    assert all(p.parent == tmp_path / "figures" and p.stat().st_size > 0 for p in paths)


def test_the_cli_asks_openblas_for_one_thread_unless_the_user_chose(monkeypatch, capsys):
    monkeypatch.delenv("OPENBLAS_NUM_THREADS", raising=False)
    assert cli.main(["--version"]) == 0
    assert cli.os.environ["OPENBLAS_NUM_THREADS"] == "1"
    monkeypatch.setenv("OPENBLAS_NUM_THREADS", "2")
    assert cli.main(["--version"]) == 0
    assert cli.os.environ["OPENBLAS_NUM_THREADS"] == "2"


def test_the_program_runs_main_then_freezes_the_objects_for_a_quick_exit(monkeypatch):
    calls = []
    monkeypatch.setattr(cli, "main", lambda: calls.append("main") or 3)
    monkeypatch.setattr(cli.gc, "freeze", lambda: calls.append("freeze"))
    assert cli.entry() == 3
    assert calls == ["main", "freeze"]
