"""A small TOML writer for the plain types a resolved scenario file holds.

``run.toml`` (the resolved scenario, every default written out) needs a writer, and the standard
library only reads TOML (``tomllib``). The types here are few: tables of strings, numbers,
booleans, lists of those, lists of inline tables and nested tables; a value of ``None`` (an unset
option whose default is "not given") has no TOML form, so it is written as a comment naming the
key and what the default means. Written here rather than taken as a dependency (``tomli-w``) for
these flat types; ``tests/test_scenario_file.py`` checks the round trip through ``tomllib``.
"""

from __future__ import annotations

import json
import math
import re

_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k) -> str:
    k = str(k)
    return k if _BARE.match(k) else json.dumps(k, ensure_ascii=False)


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        # JSON's escapes (\" \\ \n \t \uXXXX) are all valid in a TOML basic string; JSON leaves DEL
        # raw, which TOML forbids there
        return json.dumps(v, ensure_ascii=False).replace("\x7f", "\\u007f")
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items() if x is not None) + "}"
    if isinstance(v, (list, tuple)):
        if any(x is None for x in v):
            raise ValueError(f"TOML has no null: cannot write the list {v!r}")
        return "[" + ", ".join(_value(x) for x in v) + "]"
    raise ValueError(f"cannot write {type(v).__name__} {v!r} as TOML")


def dumps(doc: dict, *, notes: dict | None = None, header: str = "") -> str:
    """``doc`` (top-level scalars, then tables of scalars/lists/inline tables, one level of
    sub-tables) as TOML text. ``None`` values become ``# key: <note>`` comments, the note from
    ``notes[(table, key)]`` or ``not set``."""
    notes = notes or {}
    lines = [f"# {ln}" if ln else "#" for ln in header.splitlines()]
    if lines:
        lines.append("")

    def body(path: tuple, table: dict):
        out, subs = [], []
        for k, v in table.items():
            if isinstance(v, dict):
                subs.append((k, v))
                continue
            if v is None:
                out.append(f"# {_key(k)}: {notes.get((*path, k), 'not set')}")
            else:
                out.append(f"{_key(k)} = {_value(v)}")
        return out, subs

    top, tables = body((), doc)
    lines += top
    if top:
        lines.append("")

    def emit(path: tuple, table: dict):
        own, subs = body(path, table)
        lines.append("[" + ".".join(_key(p) for p in path) + "]")
        lines.extend(own)
        lines.append("")
        for k, v in subs:
            emit((*path, k), v)

    for k, v in tables:
        emit((k,), v)
    return "\n".join(lines).rstrip() + "\n"


__all__ = ["dumps"]
