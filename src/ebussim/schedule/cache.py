"""Where scenario folders that ebussim makes from inputs are kept: :func:`cache_root`.

The GTFS builds (:mod:`ebussim.spec.build_cache`) and the imports of foreign SUMO scenarios
(:func:`ebussim.schedule.foreign.cached_import`) share one cache: ``$EBUSSIM_BUILD_CACHE``, else
``$XDG_CACHE_HOME/ebussim/builds``, else ``~/.cache/ebussim/builds``. It lives in the schedule
layer so that the day layer's import of a foreign scenario can use it (``spec`` comes after ``day``).
"""

from __future__ import annotations

import os
from pathlib import Path


def cache_root(root=None) -> Path:
    """Where builds are kept (see the module docs); ``root`` overrides."""
    if root is not None:
        return Path(root)
    env = os.environ.get("EBUSSIM_BUILD_CACHE")
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "ebussim" / "builds"
