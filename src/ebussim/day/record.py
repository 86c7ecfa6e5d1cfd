"""The run record: what a day's run folder keeps so the run can be known and run again.

:func:`ebussim.day.simulate_day` writes, before the simulation starts,

* ``inputs/scenario/``: a copy of the scenario's files (its sumocfg and every file it names,
  and the tables ``trips.csv``, ``blocks.csv``, ``stops.csv``, ``fleet.csv``), and
  ``inputs/chargers.json``: the chargers as given, and ``inputs/vehicles/N_NAME.csv``: the
  user's vehicle files (``DayConfig.vehicle_files``), ``inputs/passenger_counts.csv``: the counts file,
  ``inputs/traffic_counts.csv`` (or ``.xml``): the traffic counts (``DayConfig.traffic_counts``). ``run.sumocfg`` names them by paths
  relative to the run folder, so a folder moved to another machine runs the same files;
* ``run.json``: the resolved config (:class:`~ebussim.day.config.DayConfig`, chargers as
  ``inputs/chargers.json``, vehicle files as their copies), the chargers file's content, the
  vehicles and their values as used (resized by ``battery_kwh``, with ``passengers``), the driver (and its
  pacing parameters, :mod:`ebussim.simulation.pacing`), the software versions, and the SHA-256 of every file under ``inputs/``.
  The run's status lives in one place, ``run_status.json`` (:mod:`ebussim.runfolder`), which
  ``run.json`` names (``status_file``).

:func:`rerun` runs a run folder again from its record alone (``ebussim rerun RUN``).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

from ebussim.errors import ParameterError
from ebussim.runfolder import RECORD, RECORD_FORMAT, file_sha256, plain

INPUTS = "inputs"
SCENARIO_COPY = f"{INPUTS}/scenario"
CHARGERS_COPY = f"{INPUTS}/chargers.json"


def copy_inputs(scen, out: Path, chargers) -> tuple:
    """Copy the scenario's files into ``out/inputs/scenario`` (same relative layout; a file the
    sumocfg names outside its folder goes to ``external/`` and the copied sumocfg names it there)
    and the chargers file to ``out/inputs/chargers.json``; returns (the copy as a Scenario, the
    copied chargers file or None, the chargers' content as parsed)."""
    from ebussim.day.config import charger_record
    from ebussim.schedule.folder import TABLES, config_for_copy, copy_places, read_scenario

    dest = out / SCENARIO_COPY
    dest.mkdir(parents=True)
    folder = scen.folder.resolve()
    places = copy_places(scen)
    for p, rel in places.items():
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(p, dest / rel)
    # the reader's tables, as it names them, and an imported folder's record (ebussim.schedule.foreign)
    for name in (*(file for file, *_ in TABLES.values()), "import.json"):
        if (folder / name).is_file():
            shutil.copyfile(folder / name, dest / name)
    if not all(p.is_relative_to(folder) for p in places):
        # files from outside the folder: the copy's sumocfg names them where they now are
        from lxml import etree

        etree.ElementTree(config_for_copy(scen, places)).write(str(dest / scen.sumocfg.name), pretty_print=True,
                                                               xml_declaration=True, encoding="UTF-8")
    else:
        shutil.copyfile(scen.sumocfg, dest / scen.sumocfg.name)
    local = read_scenario(dest / scen.sumocfg.name)
    if chargers is None:
        return local, None, None
    target = out / CHARGERS_COPY
    if isinstance(chargers, (str, Path)):
        src = Path(chargers)
        if not src.is_file():
            raise ParameterError(f"{src}: no such chargers file")
        shutil.copyfile(src, target)
        try:
            content = json.loads(target.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            content = None  # read_chargers gives the error naming the file
        return local, target, content
    content = {"chargers": [charger_record(c) for c in chargers]}
    target.write_text(json.dumps(content, indent=1))
    return local, target, content


VEHICLES_COPY = f"{INPUTS}/vehicles"


def copy_vehicle_files(out: Path, config):
    """Copy ``config.vehicle_files`` into ``out/inputs/vehicles/`` (``N_name.csv``, in order) and
    return (the config naming the copies, so the run and its record read them; the paths as given).
    A missing file is a VehicleError naming it."""
    from ebussim.errors import VehicleError

    if not config.vehicle_files:
        return config, ()
    dest = out / VEHICLES_COPY
    dest.mkdir(parents=True, exist_ok=True)
    copies = []
    for i, f in enumerate(config.vehicle_files):
        src = Path(f)
        if not src.is_file():
            raise VehicleError(f"vehicle file {src}: not found; give the path of a CSV with columns "
                               "vehicle,parameter,value,unit,source")
        target = dest / f"{i}_{src.name}"
        shutil.copyfile(src, target)
        copies.append(str(target))
    return config.replace(vehicle_files=tuple(copies)), tuple(config.vehicle_files)


COUNTS_COPY = f"{INPUTS}/passenger_counts.csv"


def copy_counts_file(out: Path, config):
    """Copy ``config.passenger_counts`` to ``out/inputs/passenger_counts.csv`` and return the config
    naming the copy (the run and its record read it; ``run.json`` keeps the path as given too)."""
    if config.passenger_counts is None:
        return config
    target = out / COUNTS_COPY
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(config.passenger_counts, target)
    return config.replace(passenger_counts=str(target))


def vehicles_used(scen, config) -> dict:
    """The catalogue buses the run takes (``vehicle_id``, else each bus's vType) with their values;
    ``{"params": "given"}`` when the config gives BusParameters (they are in the config itself).
    A vType the catalogue lacks is left to the run to refuse (with its own message)."""
    from ebussim.day.fleet import resized_vehicle
    from ebussim.errors import VehicleError
    from ebussim.load import passengers_on_board
    from ebussim.vehicle import load_catalogue

    if config.params is not None:
        return {"given": "params (see config.params, one value per bus)"}
    first = scen.buses.drop_duplicates("bus")
    keys = [config.vehicle_id or vt for vt in first["vtype"]]
    try:
        catalogue = load_catalogue(config.vehicle_files)
    except VehicleError:
        return {}  # the run refuses the vehicle file with its own message
    out = {}
    for key in dict.fromkeys(keys):
        try:
            v = catalogue.get(key)
            if config.battery_kwh is not None:
                v = resized_vehicle(v, config.battery_kwh)
        except VehicleError:
            continue
        out[key] = {"buses": keys.count(key), "parameters": plain(dict(v.values))}
        # the load as resolved (ebussim.load): the average's number when unset, the capacity when "full"
        pax = passengers_on_board(config.passengers, v.values["passenger_capacity"])
        out[key]["passengers"] = float(v.values["passenger_capacity"]) if pax is None else pax
        if config.passenger_counts is not None or config.occupancy_by_hour is not None:
            out[key]["passengers"] = "per trip (trips.csv passengers; empty between trips)"
    return out


def driver_used(driver: str) -> dict:
    """How SUMO's buses drove: the driver and, for ``schedule``, the pacing parameters as used."""
    import dataclasses

    from ebussim.simulation.pacing import PacingConfig

    return {"name": driver, **({"pacing": dataclasses.asdict(PacingConfig())} if driver == "schedule" else {})}


def _vehicle_files() -> dict:
    from ebussim.userfile import PACKAGE_DATA

    return {f"ebussim/data/{name}": file_sha256(PACKAGE_DATA / name) for name in ("vehicles.csv", "class_defaults.csv")}


#: The traffic counts' copy, its suffix kept (``.csv`` reads as CSV, anything else as edgeData XML).
TRAFFIC_COUNTS_COPY = f"{INPUTS}/traffic_counts"


def copy_traffic_counts_file(out: Path, config):
    """Copy ``config.traffic_counts`` to ``out/inputs/traffic_counts.<its suffix>`` and return the
    config naming the copy, so a re-run from the folder samples the same traffic."""
    if config.traffic_counts is None:
        return config
    src = Path(config.traffic_counts)
    if not src.is_file():
        raise ParameterError(f"traffic counts {src}: file not found; give an edgeData XML or a CSV "
                             "edge_id,begin_s,end_s,count")
    target = out / (TRAFFIC_COUNTS_COPY + (src.suffix.lower() if src.suffix.lower() == ".csv" else ".xml"))
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(src, target)
    return config.replace(traffic_counts=str(target))


def write_record(rf, source, local, config, chargers_source, chargers_content, vehicle_sources=()) -> dict:
    """``run.json`` of a day's run folder ``rf`` (:class:`~ebussim.runfolder.RunFolder`; see the module docs).
    ``config.vehicle_files`` name the copies in ``inputs/vehicles/`` (:func:`copy_vehicle_files`),
    ``vehicle_sources`` the files as the user gave them."""
    out = rf.path
    cfg = config.to_dict()
    if config.chargers is not None:
        cfg["chargers"] = CHARGERS_COPY
    cfg["vehicle_files"] = [Path(f).resolve().relative_to(out.resolve()).as_posix() for f in config.vehicle_files]
    if config.passenger_counts is not None:
        cfg["passenger_counts"] = Path(config.passenger_counts).resolve().relative_to(out.resolve()).as_posix()
    if config.traffic_counts is not None:
        cfg["traffic_counts"] = Path(config.traffic_counts).resolve().relative_to(out.resolve()).as_posix()
    inputs = {p.relative_to(out).as_posix(): file_sha256(p) for p in sorted((out / INPUTS).rglob("*")) if p.is_file()}
    return rf.write_record({
        "scenario": {"source": str(Path(source).resolve()), "copy": SCENARIO_COPY, "sumocfg": f"{SCENARIO_COPY}/{local.sumocfg.name}"},
        "config": cfg,
        "chargers": None if config.chargers is None else {
            "file": CHARGERS_COPY,
            "source": str(chargers_source) if isinstance(chargers_source, (str, Path)) else "given as a list",
            "content": chargers_content},
        "vehicles": vehicles_used(local, config),
        "driver": driver_used(config.driver),
        "inputs": inputs,
        "vehicle_files": _vehicle_files(),
        "user_vehicle_files": [{"file": rel, "source": str(src)} for rel, src in zip(cfg["vehicle_files"], vehicle_sources)],
    })


def read_record(run_dir) -> dict:
    """A run folder's ``run.json``; ParameterError naming the folder when it has none or it is unreadable."""
    run = Path(run_dir)
    p = run / RECORD
    if not run.is_dir():
        raise ParameterError(f"{run}: no such run folder; give a folder written by `ebussim simulate`")
    if not p.is_file():
        raise ParameterError(f"{run}: holds no {RECORD}, so it is not a run folder of `ebussim simulate` that can be "
                             "re-run (runs of earlier releases have no record)")
    try:
        rec = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise ParameterError(f"{p}: not readable as JSON ({e}); the record is damaged") from None
    if not isinstance(rec, dict) or rec.get("format") != RECORD_FORMAT or rec.get("command") != "simulate":
        raise ParameterError(f"{p}: not a run record of `ebussim simulate` (format {RECORD_FORMAT})")
    return rec


def check_inputs(run_dir, rec: dict) -> None:
    """Every input the record names is there with its recorded SHA-256 (else ParameterError naming it)."""
    run = Path(run_dir)
    for rel, digest in rec.get("inputs", {}).items():
        p = run / rel
        if not p.is_file():
            raise ParameterError(f"{run}: input {rel} is missing; the run folder is incomplete and cannot be re-run")
        if file_sha256(p) != digest:
            raise ParameterError(f"{run}: input {rel} changed since the run (SHA-256 differs from run.json); "
                                 "a re-run would not be the same run")


def default_rerun_folder(run_dir) -> Path:
    run = Path(run_dir)
    return run.parent / f"{run.name}-rerun"


def rerun(run_dir, out_dir=None, *, overwrite: bool = False, progress: bool = False):
    """Run a run folder's day again from its record alone: the copied scenario and chargers, the
    recorded config (inputs checked against their hashes first). ``out_dir`` default: ``RUN-rerun``
    beside it. Returns the :class:`~ebussim.day.DayResult`."""
    from ebussim.day.config import DayConfig
    from ebussim.day.run import simulate_day

    run = Path(run_dir)
    rec = read_record(run)
    check_inputs(run, rec)
    cfg = dict(rec["config"])
    if cfg.get("chargers") is not None:
        cfg["chargers"] = str(run / cfg["chargers"])
    if cfg.get("vehicle_files"):
        cfg["vehicle_files"] = [str(run / f) for f in cfg["vehicle_files"]]
    if cfg.get("passenger_counts"):
        cfg["passenger_counts"] = str(run / cfg["passenger_counts"])
    if cfg.get("traffic_counts"):
        cfg["traffic_counts"] = str(run / cfg["traffic_counts"])
    config = DayConfig.from_dict(cfg)
    out = default_rerun_folder(run) if out_dir is None else Path(out_dir)
    return simulate_day(run / rec["scenario"]["copy"], out, config, overwrite=overwrite, progress=progress)


__all__ = ["copy_counts_file", "copy_traffic_counts_file", "copy_inputs", "copy_vehicle_files", "write_record", "read_record", "check_inputs", "rerun", "default_rerun_folder"]
