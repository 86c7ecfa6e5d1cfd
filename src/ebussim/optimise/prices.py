"""Prices from a file: :func:`read_prices` turns a TOML or JSON file into :class:`CostAssumptions`.

The file's keys are :class:`~ebussim.optimise.cost.CostAssumptions` field names; a key it does
not give keeps the reference's value. A TOML file may put them at the top level or under a
``[prices]`` table; a JSON file is one object (optionally ``{"prices": {...}}``)::

    # prices.toml: a pole at a tenth of the reference's price, cheaper electricity
    pole_cost_eur_per_kw = 500.0
    electricity_eur_per_kwh = 0.10
    battery_cost_c_rate_points = [0.5, 1, 2, 4, 6, 10]
    battery_cost_eur_per_kwh_points = [250, 260, 290, 350, 420, 570]

An unknown key is refused with the nearest known name (a typo must not silently price with the
default); a bad value is refused by ``CostAssumptions`` itself, all problems at once.
"""

from __future__ import annotations

import difflib
import json
from dataclasses import fields, replace
from pathlib import Path

from ebussim.errors import ParameterError
from ebussim.optimise.cost import DEFAULT_ASSUMPTIONS, CostAssumptions

PRICE_KEYS = tuple(f.name for f in fields(CostAssumptions))


def read_prices(path, base: CostAssumptions = DEFAULT_ASSUMPTIONS) -> CostAssumptions:
    """``base`` with the values of the prices file ``path`` (``.toml`` or ``.json``); see the module docs."""
    path = Path(path)
    if not path.is_file():
        raise ParameterError(f"prices file {path}: not found; give a TOML or JSON file of CostAssumptions fields")
    text = path.read_text(encoding="utf-8")
    suffix = path.suffix.lower()
    try:
        if suffix == ".toml":
            import tomllib

            data = tomllib.loads(text)
        elif suffix == ".json":
            data = json.loads(text)
        else:
            raise ParameterError(f"prices file {path}: unknown type {path.suffix!r}; give a .toml or .json file")
    except (ValueError, TypeError) as exc:  # tomllib.TOMLDecodeError and json.JSONDecodeError are ValueErrors
        raise ParameterError(f"prices file {path}: not valid {suffix[1:].upper()}: {exc}") from None
    return prices_from_mapping(data, base, where=f"prices file {path}")


def prices_from_mapping(data, base: CostAssumptions = DEFAULT_ASSUMPTIONS, *, where: str = "prices") -> CostAssumptions:
    """``base`` with the values of a mapping of CostAssumptions field names (see :func:`read_prices`)."""
    if isinstance(data, dict) and set(data) == {"prices"} and isinstance(data["prices"], dict):
        data = data["prices"]
    if not isinstance(data, dict):
        raise ParameterError(f"{where}: holds a {type(data).__name__}; give a table of CostAssumptions fields")
    unknown = [k for k in data if k not in PRICE_KEYS]
    if unknown:
        hints = []
        for k in unknown:
            near = difflib.get_close_matches(str(k), PRICE_KEYS, n=1, cutoff=0.0)
            hints.append(f"{k!r} (did you mean {near[0]!r}?)" if near else repr(k))
        raise ParameterError(f"{where}: unknown key{'s' if len(unknown) > 1 else ''} {', '.join(hints)}; "
                             f"the keys are CostAssumptions fields: {', '.join(PRICE_KEYS)}")
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in data.items()}
    try:
        return replace(base, **values)
    except ParameterError as exc:
        raise ParameterError(f"{where}: {exc}") from None
