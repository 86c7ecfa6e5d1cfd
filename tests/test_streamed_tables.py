"""The day's tables from the series read chunk by chunk (StreamedSeriesIndex) equal the tables from
the whole series (SeriesIndex, energy_closure), on a run folder of several chunks: trips that span
chunks, buses missing from chunks, stops before a bus's first step and after the run's end."""

import numpy as np
import pandas as pd
import pytest

from ebussim.day.tables import (SeriesIndex, StreamedSeriesIndex, deadhead_table, energy_closure, record_queries,
                                stop_event_table, trip_table)
from ebussim.simulation.series import SERIES, SeriesWriter, iter_series, read_series
from ebussim.vehicle import bus_parameters, get_vehicle

DT_S = 1.0


def _run_folder(tmp_path, seed=0, n_steps=3000, chunk_steps=700):
    """A run folder written by the series writer: three buses, each on the road in some stretches."""
    rng = np.random.default_rng(seed)
    names = ["B1", "B2", "B3"]
    on_road = {"B1": (1, 2900), "B2": (450, 3000), "B3": (1300, 1800)}  # B3 absent from the first and last chunks
    writer = SeriesWriter(tmp_path, names)
    soc = {b: 0.9 - 0.1 * i for i, b in enumerate(names)}
    for c0 in range(1, n_steps + 1, chunk_steps):
        for t in range(c0, min(c0 + chunk_steps, n_steps + 1)):
            codes = [i for i, b in enumerate(names) if on_road[b][0] <= t <= on_road[b][1]]
            if not codes:
                continue
            m = len(codes)
            cols = {k: rng.uniform(0, 5e4, (1, m)) for k in SERIES[2:]}
            cols["speed_start_mps"] = rng.uniform(0, 15, (1, m))
            cols["speed_mps"] = rng.uniform(0, 15, (1, m))
            cols["slope_rad"] = rng.uniform(-0.03, 0.03, (1, m))
            cols["wheel_power_w"] = rng.uniform(-8e4, 8e4, (1, m))
            socs = []
            for i in codes:
                soc[names[i]] -= rng.uniform(-2e-4, 4e-4)
                socs.append(soc[names[i]])
            cols["soc"] = np.array([socs])
            writer.add([float(t)], np.array(codes), cols)
        writer.flush()
    events, trips = [], []
    k = 0
    for b, (a, e) in on_road.items():
        t = a - 40.0  # the first stop before the bus's first step
        while t < e + 200:
            n_stops = int(rng.integers(2, 5))
            tid = f"{b}-{k}"
            k += 1
            # at step times, as SUMO's stop events are (a row's time is the end of its step)
            times = np.sort(rng.choice(np.arange(np.floor(t), np.floor(t) + 500), n_stops, replace=False)).astype(float)
            for j, ta in enumerate(times):
                depart = ta + 20 if ta + 20 < 3000 else np.nan  # still standing when the run ended
                events.append({"bus": b, "vehicle": f"v{b}", "trip_id": tid, "bus_stop": f"s{j}", "arrive_s": ta,
                               "depart_s": depart, "until_s": ta + 20, "extended_s": 0.0})
            trips.append({"trip_id": tid, "bus": b, "block": b, "route_id": "r", "start_s": times[0],
                          "end_s": times[-1], "stops": n_stops})
            t = times[-1] + rng.uniform(30, 300)
    # untimetabled stops (no trip; one before B2's first step) and a trip that never ran
    events.append({"bus": "B1", "vehicle": "vB1", "trip_id": "", "bus_stop": "x", "arrive_s": 1500.5,
                   "depart_s": 1510.5, "until_s": np.nan, "extended_s": 0.0})
    events.append({"bus": "B2", "vehicle": "vB2", "trip_id": "", "bus_stop": "depot", "arrive_s": 100.0,
                   "depart_s": 120.0, "until_s": np.nan, "extended_s": 0.0})
    trips.append({"trip_id": "ghost", "bus": "B2", "block": "B2", "route_id": "r", "start_s": 10.0, "end_s": 20.0,
                  "stops": 3})
    return names, pd.DataFrame(events), pd.DataFrame(trips)


def _assert_tables_equal(a: pd.DataFrame, b: pd.DataFrame, what):
    assert list(a.columns) == list(b.columns), what
    assert len(a) == len(b), what
    for c in a.columns:
        x, y = a[c].to_numpy(), b[c].to_numpy()
        if x.dtype.kind in "fi" and y.dtype.kind in "fi":
            np.testing.assert_allclose(y.astype(float), x.astype(float), rtol=1e-9, atol=1e-9, err_msg=f"{what} {c}")
        else:
            assert list(x) == list(y), f"{what} {c}"


@pytest.mark.filterwarnings("ignore:.*regenerate more than they use")
@pytest.mark.parametrize("seed", [0, 1])
def test_streamed_tables_equal_the_whole_series_tables(tmp_path, seed):
    names, events, trips = _run_folder(tmp_path, seed)
    assert len(list((tmp_path / "series").glob("part-*.parquet"))) == 5
    params = bus_parameters([get_vehicle("solaris_urbino12_platon")] * 3)
    soc_start = {"B1": 0.9, "B2": 0.8, "B3": 0.7}

    series = read_series(tmp_path)
    whole = SeriesIndex(series, DT_S)
    closure_whole = energy_closure(series, soc_start, params, names, DT_S)

    streamed = StreamedSeriesIndex(iter_series(tmp_path), DT_S, record_queries(events, trips),
                                   closure=(soc_start, params, names))
    assert set(streamed.span) == set(whole.span)
    _assert_tables_equal(trip_table(events, trips, whole), trip_table(events, trips, streamed), "trips")
    _assert_tables_equal(stop_event_table(events, whole), stop_event_table(events, streamed), "stop events")
    _assert_tables_equal(deadhead_table(events, whole), deadhead_table(events, streamed), "deadheads")
    _assert_tables_equal(closure_whole, streamed.closure, "closure")
    # the trips did span chunks and the checks were not vacuous
    t = trip_table(events, trips, whole)
    assert t["complete"].sum() >= 10 and t["distance_km"].sum() > 0
    assert stop_event_table(events, whole)["soc_arrive"].isna().any()  # a stop before the bus's first step


def test_a_question_not_recorded_is_an_error_not_a_wrong_answer(tmp_path):
    names, events, trips = _run_folder(tmp_path, 3)
    streamed = StreamedSeriesIndex(iter_series(tmp_path), DT_S, record_queries(events, trips))
    with pytest.raises(KeyError):
        streamed.between("B1", 12.345, 678.9)
