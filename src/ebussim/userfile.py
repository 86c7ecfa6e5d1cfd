"""Reading a file the user named: one clear typed error for every way it can be unusable.

Readers of user input (traces, GPS tracks, elevation points, vehicle files, chargers) take
their text from :func:`read_text`, so a missing file, a folder, a file that cannot be read and
a binary file all name the path, what was expected and the fix, instead of a traceback.
"""

from __future__ import annotations

import os
from pathlib import Path

#: The package's data folder (the vehicle catalogue, the shipped cycles). ebussim installs
#: unpacked (a wheel), so these are plain files; ``importlib.resources`` would import zipfile
#: and threading on the way, about 5 ms of every command's start.
PACKAGE_DATA = Path(__file__).resolve().parent / "data"


def check_readable(path, what: str, error: type[Exception], hint: str = "") -> Path:
    """``path`` as a :class:`Path` if it is an existing regular file, else ``error`` naming it.

    ``what`` names the file's role ("trace file", "elevation points file"); ``hint`` says
    what to give instead (appended after a semicolon).
    """
    p = Path(path)
    tail = f"; {hint}" if hint else ""
    if p.is_dir():
        raise error(f"{p}: is a folder, not a {what}{tail}")
    if not p.exists():
        raise error(f"{p}: {what} not found{tail}")
    if not p.is_file():
        raise error(f"{p}: not a regular file (a device or a pipe?); give a {what}{tail}")
    if not os.access(p, os.R_OK):
        raise error(f"{p}: the {what} cannot be read (permission denied); check its permissions")
    return p


def read_text(path, what: str, error: type[Exception], hint: str = "", encoding: str = "utf-8-sig") -> str:
    """The text of a user's file; ``error`` (an EbussimError subclass) for anything unusable.

    A file that is not UTF-8 (a binary file, a spreadsheet, a zip given by mistake) is named
    with the first offending byte and its offset.
    """
    p = check_readable(path, what, error, hint)
    try:
        return p.read_text(encoding=encoding)
    except UnicodeDecodeError as e:
        byte = e.object[e.start:e.start + 1].hex()
        raise error(
            f"{p}: not a text file (byte 0x{byte} at offset {e.start} is not UTF-8); give the {what} as UTF-8 text "
            "(save a spreadsheet as CSV first)"
        ) from None
    except OSError as e:
        raise error(f"{p}: cannot read the {what} ({e.strerror or e}); check the path and its permissions") from None
