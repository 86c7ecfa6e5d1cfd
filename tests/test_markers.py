"""The ``sumo``/``slow`` marker tables and the skip hint of tests/conftest.py."""

import ast
from pathlib import Path
from types import SimpleNamespace

import pytest

import conftest

TESTS = Path(__file__).resolve().parent


@pytest.mark.parametrize("table", ["SUMO_USES", "SLOW"])
def test_marker_tables_name_tests_and_fixtures_that_exist(table):
    for module, names in getattr(conftest, table).items():
        tree = ast.parse((TESTS / module).read_text())
        defined = {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
        assert names - {"*"} <= defined, f"{table}[{module!r}] names {sorted(names - {'*'} - defined)}: gone or renamed"


def _item(module, name, fixtures=()):
    return SimpleNamespace(fspath=TESTS / module, originalname=name.split("[")[0], name=name, fixturenames=list(fixtures))


def test_a_test_is_marked_by_its_name_its_fixtures_or_its_module():
    table = {"test_a.py": {"test_direct", "net_fixture"}, "test_b.py": {"*"}}
    assert conftest._listed(_item("test_a.py", "test_direct[param]"), table)
    assert conftest._listed(_item("test_a.py", "test_other", ["tmp_path", "net_fixture"]), table)  # via a fixture
    assert not conftest._listed(_item("test_a.py", "test_other", ["tmp_path"]), table)
    assert conftest._listed(_item("test_b.py", "test_anything"), table)
    assert not conftest._listed(_item("test_c.py", "test_direct", ["net_fixture"]), table)  # names are per module


def test_a_skip_for_missing_shared_data_says_how_to_get_it():
    path, line, reason = conftest.with_shared_hint(("t.py", 3, "Skipped: shared/data/gtfs not beside the checkout"))
    assert reason.startswith("Skipped: shared/data/gtfs not beside the checkout; get it: the project's public data checkout")
    assert str(conftest.SHARED) in reason and "../shared" in reason
    assert conftest.with_shared_hint((path, line, reason)) == (path, line, reason)  # once
    assert conftest.with_shared_hint(("t.py", 3, "Skipped: no GPU")) == ("t.py", 3, "Skipped: no GPU")
