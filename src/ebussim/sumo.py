"""Locating SUMO and running its command-line tools.

``eclipse-sumo`` (PyPI) ships the binaries (``sumo``, ``netconvert``, ``emissionsDrivingCycle``...).
The venv's ``bin/<tool>`` entries are Python wrappers that cost ~60 ms a call, so tools are run
from ``$SUMO_HOME/bin``. ``import libsumo`` points ``SUMO_HOME`` at a data-only folder without
binaries, so the ``eclipse-sumo`` package's home is preferred over the environment variable.
:func:`run_tool` sets ``PROJ_LIB`` to SUMO's own PROJ data (else netconvert warns "Cannot find
proj.db") and ``SUMO_HOME`` for the child process.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from ebussim.errors import SumoError

_FIX = "pip install eclipse-sumo"
#: Characters of a failed tool's stderr quoted in the error.
STDERR_TAIL_CHARS = 2000


def _exe(name: str) -> str:
    return name + ".exe" if sys.platform.startswith("win") else name


def sumo_home() -> Path:
    """The SUMO installation to use: the ``eclipse-sumo`` package's home, else ``$SUMO_HOME``.

    A home only counts if it holds ``bin/emissionsDrivingCycle`` (``import libsumo`` points
    ``SUMO_HOME`` at a data-only folder without binaries).

    Raises
    ------
    SumoError
        when no usable SUMO is found, naming the fix (``pip install eclipse-sumo``).
    """
    tried = []
    try:
        import sumo  # the eclipse-sumo wheel
    except ImportError:
        sumo = None
        tried.append("the Python package 'eclipse-sumo' is not installed")
    if sumo is not None:
        home = Path(sumo.SUMO_HOME)
        if (home / "bin" / _exe("emissionsDrivingCycle")).is_file():
            return home
        tried.append(f"eclipse-sumo's SUMO_HOME {home} has no bin/{_exe('emissionsDrivingCycle')}")
    env = os.environ.get("SUMO_HOME")
    if env:
        home = Path(env)
        if (home / "bin" / _exe("emissionsDrivingCycle")).is_file():
            return home
        tried.append(f"$SUMO_HOME={env} has no bin/{_exe('emissionsDrivingCycle')}")
    else:
        tried.append("$SUMO_HOME is not set")
    raise SumoError(
        "SUMO not found (" + "; ".join(tried) + f"). Fix: {_FIX} (it ships emissionsDrivingCycle), "
        "or set SUMO_HOME to a SUMO installation that has bin/emissionsDrivingCycle"
    )


def sumo_binary(name: str) -> Path:
    """Path of a SUMO binary (``$SUMO_HOME/bin/<name>``), not the venv's slower Python wrapper."""
    path = sumo_home() / "bin" / _exe(name)
    if not path.is_file():
        raise SumoError(f"SUMO binary {path} not found; reinstall with {_FIX}")
    return path


#: Variables that must not reach SUMO's tools. Dask's LocalCluster sets MALLOC_TRIM_THRESHOLD_=65536
#: in its parent's own os.environ (glibc malloc tuning for its workers), and netconvert 1.28 reading
#: a GeoTIFF (--heightmap.geotiff) then dies with SIGSEGV (measured: every run with it, none without).
TOOL_ENV_DROP = ("MALLOC_TRIM_THRESHOLD_",)


def tool_env() -> dict:
    """Environment for SUMO tools: ``SUMO_HOME`` and ``PROJ_LIB`` pointing into the installation,
    without :data:`TOOL_ENV_DROP`."""
    home = sumo_home()
    env = {k: v for k, v in os.environ.items() if k not in TOOL_ENV_DROP}
    env["SUMO_HOME"] = str(home)
    proj = home / "data" / "proj"
    if proj.is_dir():
        env["PROJ_LIB"] = str(proj)
        env["PROJ_DATA"] = str(proj)
    return env


def run_tool(name: str, args, cwd=None, *, timeout_s: float | None = 600.0, what: str = "") -> subprocess.CompletedProcess:
    """Run a SUMO tool with ``args``; return the finished process (text output). The one way
    ebussim runs SUMO's command-line tools (libsumo runs go through :mod:`ebussim.simulation.session`).

    Parameters
    ----------
    name : str
        A binary in ``$SUMO_HOME/bin`` (``"netconvert"``, ``"sumo"``, ``"emissionsDrivingCycle"``),
        or a Python script in ``$SUMO_HOME/tools`` (``"randomTrips.py"``, run with this Python).
    args : sequence of str or Path
        Command-line arguments.
    cwd : str or Path, optional
        Working directory (relative paths in ``args`` are resolved there).
    timeout_s : float, optional
        Kill the tool after this long (None: no limit).
    what : str, optional
        What the tool works on, for the error (``"trace X"``).

    Raises
    ------
    SumoError
        when SUMO or the tool is missing, the tool times out or exits non-zero; the message names
        the tool, the exit code, the command and the tail of the tool's stderr.
    """
    if name.endswith(".py"):
        script = sumo_home() / "tools" / name
        if not script.is_file():
            raise SumoError(f"SUMO tool {script} not found; reinstall with {_FIX}")
        cmd = [sys.executable, str(script)]
    else:
        cmd = [str(sumo_binary(name))]
    cmd += [str(a) for a in args]
    env = tool_env()
    env["PATH"] = f"{sumo_home() / 'bin'}{os.pathsep}{env.get('PATH', '')}"  # tools call SUMO binaries by name
    on = f" on {what}" if what else ""
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, env=env, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        raise SumoError(f"{name} did not finish within {timeout_s:g} s{on}: {' '.join(cmd)}") from None
    if proc.returncode != 0:
        tail = (proc.stderr or proc.stdout or "").strip()[-STDERR_TAIL_CHARS:]
        raise SumoError(f"{name} failed{on} (exit code {proc.returncode}): {' '.join(cmd)}\n{tail}")
    return proc
