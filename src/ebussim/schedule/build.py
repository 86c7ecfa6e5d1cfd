"""GTFS feed + service date -> a SUMO scenario folder (network, stops, buses in blocks, traffic).

The whole pipeline of ``ebussim gtfs build``: read the feed cut to the date and routes, expand
the day's trips (frequencies included), build the network from the shapes or from an OSM
extract (with elevation when given), chain the trips into blocks, add depot pull-out and
pull-in, optional background traffic, and write the files with
:func:`ebussim.schedule.scenario.write_scenario`.
"""

from __future__ import annotations

import dataclasses
import warnings
from pathlib import Path

import pandas as pd

from ebussim.errors import ParameterError
from ebussim.progress import Progress
from ebussim.schedule.blocks import chain_trips, check_blocks
from ebussim.schedule.config import BuildConfig
from ebussim.schedule.scenario import Scenario, write_scenario
from ebussim.schedule.traffic import day_traffic


def _elevation(dem):
    from ebussim.network import GeoTiffElevation, PointsElevation  # noqa: F401 (TrackElevation below)

    if dem is None:
        return None
    p = Path(dem)
    if p.suffix.lower() in (".tif", ".tiff"):
        return GeoTiffElevation(p)
    if p.suffix.lower() == ".csv":
        return PointsElevation(p)
    if p.suffix.lower() == ".gpx":
        from ebussim.gps import read_track
        from ebussim.network import TrackElevation

        return TrackElevation([read_track(p)])
    raise ParameterError(f"--dem {dem}: give a GeoTIFF (.tif), a CSV of lat,lon,elevation_m points or a GPX track with heights")


def day_trips(feed, date, routes=None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The date's trips (frequencies expanded) with first/last stop and position, and their stop times."""
    trips = feed.trips_on(date, routes)
    if trips.empty:
        raise ParameterError(f"{feed}: no trips on {date}; `ebussim gtfs inspect` lists the service days")
    st = feed.stop_times_of(trips).sort_values(["trip_id", "stop_sequence"])
    stops = feed.stops.set_index("stop_id")
    first = st.groupby("trip_id").first()
    last = st.groupby("trip_id").last()
    t = trips.set_index("trip_id")
    t["first_stop_id"] = first["stop_id"]
    t["last_stop_id"] = last["stop_id"]
    t["start_s"] = first["departure_s"].fillna(t["first_departure_s"])
    t["end_s"] = last["arrival_s"].fillna(t["last_arrival_s"])
    for end, col in (("first", "first_stop_id"), ("last", "last_stop_id")):
        t[f"{end}_lat"] = stops.loc[t[col], "lat_deg"].to_numpy()
        t[f"{end}_lon"] = stops.loc[t[col], "lon_deg"].to_numpy()
    return t.reset_index(), st


def build_gtfs_scenario(feed_path, out_dir, config: BuildConfig | None = None, **options) -> tuple[Scenario, object]:
    """Build the scenario; returns (Scenario, NetworkBuild).

    config : a :class:`~ebussim.schedule.config.BuildConfig` (the date and every option);
        instead, its fields may be given as keywords (``build_gtfs_scenario(feed, out,
        date="2018-03-04")``), not both.
    traffic : ``none``, ``light``, ``heavy`` (a target volume-to-capacity ratio of the most
        loaded edge, see :data:`ebussim.schedule.traffic.LEVELS`) or a number of vehicles per hour.
    traffic_counts : a traffic counts file: the traffic sampled by SUMO's routeSampler to match it
        (:func:`ebussim.schedule.counts.day_counts_traffic`) instead.
    depot_lonlat : (lon, lat) of the depot; default: each block starts and ends at its first
        terminal (no pull-out distance).
    lanes, speed_kmh, tls_lonlat : networks from shapes: lanes per direction, speed limit, and
        junctions to signalise as (lon, lat) pairs (default: guessed).
    extra_roads : networks from shapes: two-way roads no trip drives, as polylines of (lon, lat)
        points, e.g. the road from the depot to a terminal (the depot must lie on a bus road;
        see :func:`ebussim.network.network_from_shapes`). An OSM network has its own roads.
    vehicle : catalogue bus of the fleet: its vType carries SUMO's Energy-model parameters mapped
        from the catalogue (:func:`ebussim.schedule.vtype.sumo_compatible`) and its length.
    max_deadhead_m : a bus may end one trip and start the next at another stop this close (as
        the crow flies; opposite sides of a terminal often have two stop ids), driving empty
        between them on the network.
    """
    from ebussim.gtfs import read_feed
    from ebussim.network import network_from_osm, network_from_shapes

    if config is None:
        config = BuildConfig(**options)
    elif options:
        raise TypeError(f"build_gtfs_scenario: give a BuildConfig or its fields as keywords, not both ({', '.join(options)})")
    c = config
    date, routes, osm, dem, depot_lonlat, traffic, seed = c.date, c.routes, c.osm, c.dem, c.depot_lonlat, c.traffic, c.seed
    min_layover_s, max_deadhead_m, vehicle, lanes, speed_kmh = (c.min_layover_s, c.max_deadhead_m, c.vehicle, c.lanes,
                                                                c.speed_kmh)
    tls_lonlat, extra_roads, name = c.tls_lonlat, c.extra_roads, c.name
    out = Path(out_dir)
    if c.traffic_counts is not None:  # the counts checked before the network is built
        from ebussim.schedule.counts import read_counts

        read_counts(c.traffic_counts)
    with Progress("gtfs feed", note=f"{Path(feed_path).name}, {date}"):
        feed = read_feed(feed_path, routes=routes, date=date)
        trips, stop_times = day_trips(feed, date, routes)
    base = sorted(trips["base_trip_id"].astype(str).unique())
    elevation = _elevation(dem)
    work = out / "network"
    if osm is not None:
        if extra_roads:
            raise ParameterError("extra_roads: only for networks from shapes; an OSM extract has its own roads")
        with Progress("network", note=f"from OpenStreetMap ({Path(osm).name}), {len(base)} trips"):
            nb = network_from_osm(osm, feed, work, trip_ids=base, elevation=elevation, name=name)
    else:
        with Progress("network", note=f"from the feed's shapes, {len(base)} trips"):
            nb = network_from_shapes(feed, work, trip_ids=base, elevation=elevation, name=name, lanes=lanes,
                                     speed_kmh=speed_kmh, tls_nodes=tls_lonlat, tls_guess=tls_lonlat is None,
                                     extra_roads=extra_roads)
    # Frequency-expanded trips drive their template's route and stops.
    route_edges = {}
    stop_rows = []
    for tid, b in zip(trips["trip_id"].astype(str), trips["base_trip_id"].astype(str)):
        if b in nb.route_edges:
            route_edges[tid] = nb.route_edges[b]
            s = nb.stops[nb.stops["trip_id"] == b].copy()
            s["trip_id"] = tid
            stop_rows.append(s)
    mapped = dataclasses.replace(
        nb, route_edges=route_edges, stops=pd.concat(stop_rows, ignore_index=True) if stop_rows else nb.stops.iloc[:0]
    )
    with Progress("blocks", note=f"{len(route_edges)} trips"):
        blocks = chain_trips(trips[trips["trip_id"].astype(str).isin(route_edges)], min_layover_s=min_layover_s,
                             max_deadhead_m=max_deadhead_m)
    problems = check_blocks(blocks, min_layover_s)
    if problems:
        warnings.warn("blocks: " + "; ".join(problems))
    traffic_file = None
    if c.traffic_counts is not None:
        from ebussim.schedule.counts import day_counts_traffic

        traffic_file = out / "network" / "traffic.rou.xml"
        day_counts_traffic(nb.net_file, traffic_file, c.traffic_counts, first_departure_s=blocks["start_s"].min(),
                           last_arrival_s=blocks["end_s"].max(), seed=seed)
    elif traffic is not None:
        traffic_path = out / "network" / "traffic.rou.xml"

        def traffic_file(buses_file, stops_file):
            # Sized once the scenario's buses and stops are written: a level's jam check runs them with
            # the cars, as `simulate` does (a bus pulling out of a stop into the car stream, a U-turn).
            s = day_traffic(nb.net_file, traffic_path, traffic, first_departure_s=blocks["start_s"].min(),
                            last_arrival_s=blocks["end_s"].max(), seed=seed, bus_routes=[buses_file],
                            additional_files=[stops_file])
            return None if s is None else traffic_path
    depot_xy = None
    if depot_lonlat is not None:
        from ebussim.network import NetProjection

        # Our own projection of the net's geo reference (pyproj on the net's proj string, like sumolib's).
        x, y = NetProjection.from_net(nb.net()).to_xy(float(depot_lonlat[0]), float(depot_lonlat[1]))
        depot_xy = (float(x), float(y))
    from ebussim.load import FULL
    from ebussim.schedule.vtype import sumo_compatible
    from ebussim.vehicle import get_vehicle

    veh = get_vehicle(vehicle)
    # SUMO's vType mass is the bus fully loaded, as the scenarios have always carried it: SUMO's
    # traffic does not use it and ebussim books its own energy at the run's load; the SUMO
    # cross-check (validation.sumo_energy.with_sumo_battery) sets the mass it compares at.
    vtype = sumo_compatible(veh, FULL, vtype_id=veh.vehicle_id).vtype.find("vType")
    length = float(veh.values.get("length_m", 12.0))
    with Progress("scenario files", note=str(out)):
        scen = write_scenario(mapped, trips, stop_times, blocks, out, name=name, depot_xy=depot_xy, traffic_file=traffic_file,
                              vtype=vtype, bus_length_m=length, feed_stops=feed.stops)
    return scen, nb
