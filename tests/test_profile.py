"""Desired-speed profiles from timetables: hand checks, extra stops, bad input, real trips."""

import doctest
import warnings
from pathlib import Path

import numpy as np
import pytest

import ebussim.profile as profile_module
from ebussim.errors import ParameterError, TraceError
from ebussim.gtfs import read_feed
from ebussim.gtfs.feed import haversine_m
from ebussim.profile import (
    MEASURED_CRUISE_SPREAD,
    MIN_CRUISE_SPEED_MPS,
    CruiseSpread,
    ExtraStops,
    timetable_profile,
    trip_profile,
)
from ebussim.trace import Trace

DATA = Path(__file__).resolve().parent / "data" / "gtfs"
SHARED = Path(__file__).resolve().parents[2] / "shared" / "data" / "gtfs"
CAIRNS = SHARED / "cairns_gtfs.zip"
TERRE_HAUTE = DATA / "terre-haute-gtfs.zip"  # copied from shared/data (tests/data/README.md)


def integral_m(p):
    return float(np.trapezoid(p.speed_mps, p.time_s))


def test_docstring_examples():
    result = doctest.testmod(profile_module)
    assert result.attempted > 0 and result.failed == 0


def test_one_leg_by_hand():
    # 1000 = 100 v - v^2 (a = b = 1): v = (100 - sqrt(6000)) / 2 = 11.2702 m/s.
    p = timetable_profile([0.0, 1000.0], [0.0, 100.0], [0.0, 100.0])
    v = (100 - np.sqrt(6000)) / 2
    assert p.cruise_speed_mps[0] == pytest.approx(v, rel=1e-12)
    assert round(v, 2) == 11.27
    assert integral_m(p) == pytest.approx(1000.0, rel=1e-9)
    assert p.distance_m[-1] == pytest.approx(1000.0, rel=1e-9)
    assert p.duration_s == 100.0 and p.time_s[-1] == 100.0 and np.all(np.diff(p.time_s) == 1.0)
    assert p.late_legs == ()
    # Accelerating at 1 m/s^2 for v seconds, cruising, braking: samples follow the trapezoid.
    assert p.speed_mps[5] == pytest.approx(5.0, rel=1e-3)
    assert p.speed_mps[50] == pytest.approx(v, rel=1e-3)
    assert p.speed_mps[0] == 0 and p.speed_mps[-1] == 0
    trace = p.to_trace()
    assert isinstance(trace, Trace) and trace.distance_m == pytest.approx(1000.0, rel=1e-9)


def test_unequal_accel_and_decel():
    # a = 1, b = 2: 1000 = 100 v - 0.75 v^2 -> v = (100 - sqrt(10000 - 3000)) / 1.5.
    p = timetable_profile([0.0, 1000.0], [0.0, 100.0], [0.0, 100.0], decel_mps2=2.0)
    assert p.cruise_speed_mps[0] == pytest.approx((100 - np.sqrt(7000)) / 1.5, rel=1e-12)
    assert integral_m(p) == pytest.approx(1000.0, rel=1e-9)


def test_odd_sample_step_keeps_the_distance():
    p = timetable_profile([0.0, 730.0, 1500.0], [0.0, 77.3, 171.0], [0.0, 91.9, 171.0], dt_s=0.7)
    assert integral_m(p) == pytest.approx(1500.0, rel=1e-9)
    assert p.stop_time_s[-1] == pytest.approx(171.0)


def test_scheduled_dwell_appears():
    p = timetable_profile([0, 1000, 2000], [0, 100, 230], [0, 130, 230])
    np.testing.assert_allclose(p.stop_time_s, [0, 100, 230])
    np.testing.assert_allclose(p.departure_time_s, [0, 130, 230])
    standing = (p.time_s >= 100) & (p.time_s <= 130)
    assert np.all(p.speed_mps[standing] == 0) and standing.sum() == 31
    assert np.all(p.speed_mps[(p.time_s > 0) & (p.time_s < 100)] > 0)
    assert integral_m(p) == pytest.approx(2000.0, rel=1e-9)
    assert p.default_dwell_stops.size == 0


def test_default_dwell_is_taken_from_the_next_leg():
    # Zero timetable dwell at stop 1: the bus stands 20 s and the second leg keeps 130 - 20 s:
    # 1000 = 110 v - v^2 -> v = 10 m/s exactly.
    p = timetable_profile([0, 1000, 2000], [0, 100, 230], [0, 100, 230])
    np.testing.assert_allclose(p.departure_time_s, [0, 120, 230])
    assert p.cruise_speed_mps[1] == pytest.approx(10.0, rel=1e-12)
    assert p.default_dwell_stops.tolist() == [1]
    assert np.all(p.speed_mps[(p.time_s >= 100) & (p.time_s <= 120)] == 0)
    assert p.late_legs == ()


def test_too_short_leg_is_driven_at_max_speed_and_reported():
    # 1000 m in 60 s: fastest at 13.89 m/s is 1000 / 13.89 + 13.89 = 85.9 s.
    vmax = 50 / 3.6
    p = timetable_profile([0, 1000], [0, 60], [0, 60])
    (leg,) = p.late_legs
    assert leg.leg == 0 and "shorter than the fastest run" in leg.reason
    assert leg.late_s == pytest.approx(1000 / vmax + vmax - 60)
    assert p.speed_mps.max() == pytest.approx(vmax, rel=1e-3)
    assert integral_m(p) == pytest.approx(1000.0, rel=1e-9)
    # A leg too short to reach the limit is a triangle: 100 m -> 2 sqrt(100) = 20 s, peak 10 m/s.
    p = timetable_profile([0, 100], [0, 5], [0, 5])
    assert p.stop_time_s[-1] == pytest.approx(20.0) and p.late_legs[0].late_s == pytest.approx(15.0)
    assert p.cruise_speed_mps[0] == pytest.approx(10.0)


def test_zero_run_time_is_made_up_on_the_next_leg():
    # GTFS minute resolution: stops 1 and 2 both at 60 s; the bus reaches stop 3 on time.
    p = timetable_profile([0, 500, 800, 2000], [0, 60, 60, 240], [0, 60, 60, 240], default_dwell_s=0.0)
    (leg,) = p.late_legs
    assert leg.leg == 1 and "no scheduled run time" in leg.reason
    assert p.stop_time_s[2] > 60
    assert p.stop_time_s[-1] == pytest.approx(240.0)
    assert p.end_late_s == 0.0
    assert integral_m(p) == pytest.approx(2000.0, rel=1e-9)


def test_extra_stops_are_seeded_and_the_leg_time_is_met():
    # 5 m/s solves this leg: without the minimum cruise, so that the solver's speed is what drives it
    kw = dict(extra_stops=ExtraStops(rate_per_km=1.0, mean_duration_s=15.0, seed=7), min_cruise_speed_mps=0.0)
    a = timetable_profile([0, 3000], [0, 600], [0, 600], **kw)
    b = timetable_profile([0, 3000], [0, 600], [0, 600], **kw)
    np.testing.assert_array_equal(a.speed_mps, b.speed_mps)
    np.testing.assert_array_equal(a.extra_stop_distance_m, b.extra_stop_distance_m)
    assert a.extra_stop_distance_m.size >= 2  # seed 7 draws stops: the test below means something
    c = timetable_profile([0, 3000], [0, 600], [0, 600], extra_stops=ExtraStops(1.0, 15.0, seed=8), min_cruise_speed_mps=0.0)
    assert not np.array_equal(a.extra_stop_distance_m, c.extra_stop_distance_m)
    plain = timetable_profile([0, 3000], [0, 600], [0, 600], min_cruise_speed_mps=0.0)
    assert a.late_legs == () and a.stop_time_s[-1] == pytest.approx(600.0)
    assert a.cruise_speed_mps[0] > plain.cruise_speed_mps[0]  # faster to make up the stops
    assert integral_m(a) == pytest.approx(3000.0, rel=1e-9)
    # The bus stands at each extra stop lasting over two samples.
    for pos_m, dur_s in zip(a.extra_stop_distance_m, a.extra_stop_duration_s):
        if dur_s > 2.0:
            at = np.abs(a.distance_m - pos_m) < 1e-6
            assert at.any() and np.all(a.speed_mps[at] == 0)
    # Time budget: driving + extra stops = 600 s.
    assert a.extra_stop_duration_s.sum() > 0


def test_extra_stops_that_cannot_be_made_up_are_reported():
    p = timetable_profile([0, 1000], [0, 100], [0, 100], extra_stops=ExtraStops(5.0, 30.0, seed=1, distribution="fixed"))
    assert p.extra_stop_duration_s.size > 0 and np.all(p.extra_stop_duration_s == 30.0)
    assert p.late_legs[0].reason == "extra stops leave too little time"


@pytest.mark.parametrize(
    "args, error, match",
    [
        (([0, 500, 400], [0, 60, 120], [0, 60, 120]), TraceError, r"distance_m decreases at stop 2 \(500 m -> 400 m\)"),
        (([0, 500, 900], [0, 60, 50], [0, 60, 50]), TraceError, "arrival_s 50 s at stop 2 is before the departure 60 s from stop 1"),
        (([0, 500, 900], [0, 60, 120], [0, 50, 120]), TraceError, "departure_s 50 s is before arrival_s 60 s at stop 1"),
        (([0, np.nan, 900], [0, 60, 120], [0, 60, 120]), TraceError, "distance_m is nan at stop 1"),
        (([0, 500, 900], [0, 60], [0, 60, 120]), TraceError, "arrival_s: 2 values, distance_m has 3"),
        (([0], [0], [0]), TraceError, "at least 2 stops"),
    ],
)
def test_bad_stop_lists_name_the_stop(args, error, match):
    with pytest.raises(error, match=match):
        timetable_profile(*args)


@pytest.mark.parametrize(
    "kw, match",
    [
        (dict(accel_mps2=-1.0), "accel_mps2 is -1.0"),
        (dict(decel_mps2=0.0), "decel_mps2 is 0.0"),
        (dict(max_speed_mps=float("nan")), "max_speed_mps is nan"),
        (dict(dt_s=0), "dt_s is 0"),
        (dict(default_dwell_s=-5), "default_dwell_s is -5"),
    ],
)
def test_bad_parameters(kw, match):
    with pytest.raises(ParameterError, match=match):
        timetable_profile([0, 1000], [0, 100], [0, 100], **kw)
    with pytest.raises(ParameterError, match="rate_per_km is -1"):
        ExtraStops(rate_per_km=-1, mean_duration_s=10)


def check_trip(feed, trip_id, **kw):
    """Profile of a real trip: returns (scheduled, achieved duration [s], profile distance, stop span [m])."""
    stops = feed.trip_stops(trip_id)
    p = trip_profile(feed, trip_id, **kw)
    scheduled_s = stops["arrival_s"].iloc[-1] - stops["departure_s"].iloc[0]
    span_m = stops["distance_m"].iloc[-1] - stops["distance_m"].iloc[0]
    # The sampled speed integrates to the stop-to-stop distance (0.1 % asked; exact here).
    assert integral_m(p) == pytest.approx(span_m, rel=1e-6)
    assert p.to_trace().distance_m == pytest.approx(span_m, rel=1e-6)
    assert p.start_s == stops["departure_s"].iloc[0] and p.name == trip_id
    return scheduled_s, p.duration_s, integral_m(p), span_m


def test_israel_trip_meets_its_timetable():
    feed = read_feed(DATA / "israel_route_2126")
    scheduled_s, achieved_s, dist_m, _ = check_trip(feed, "435227_230218")
    assert scheduled_s == 1134.0  # 05:10:00 -> 05:28:54
    assert abs(achieved_s / scheduled_s - 1) < 0.05  # measured: 1134.0 s, on time
    # The shape (5,186 m) starts 71 m before the first stop and ends 23 m after the last, so
    # the stop-to-stop distance (5,092.8 m) is 1.8 % shorter; with those ends it is within 1 %.
    stops = feed.trip_stops("435227_230218")
    shape = feed.shapes
    ends_m = haversine_m(shape["lat_deg"].iloc[0], shape["lon_deg"].iloc[0], stops["lat_deg"].iloc[0], stops["lon_deg"].iloc[0])
    ends_m += haversine_m(shape["lat_deg"].iloc[-1], shape["lon_deg"].iloc[-1], stops["lat_deg"].iloc[-1], stops["lon_deg"].iloc[-1])
    length_m = feed.shape_length_m("93890")
    assert abs((dist_m + ends_m) / length_m - 1) < 0.01
    assert abs(dist_m / length_m - 1) < 0.02


@pytest.mark.skipif(not TERRE_HAUTE.is_file(), reason="shared/data/gtfs not beside the checkout")
def test_terre_haute_trip_meets_its_timetable():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # 942 blank times; interpolated
        feed = read_feed(TERRE_HAUTE)
        scheduled_s, achieved_s, dist_m, _ = check_trip(feed, "t_76524_b_236_tn_9")
    assert scheduled_s == 2700.0
    assert abs(achieved_s / scheduled_s - 1) < 0.05  # measured: 2700.0 s
    assert abs(dist_m / feed.trip_shape_length_m("t_76524_b_236_tn_9") - 1) < 0.01  # 29,535 m


@pytest.mark.skipif(not CAIRNS.is_file(), reason="shared/data/gtfs not beside the checkout")
def test_cairns_trip_past_midnight_meets_its_timetable():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # 65 blank times elsewhere in the feed
        feed = read_feed(CAIRNS)
    trip_id = "CNS2014-CNS_MUL-Weekday-00-4165936"  # route 110 City - Palm Cove, 23:10 -> 24:02
    # Its 10.5 km leg along the Captain Cook Highway is timed at 53 km/h on average: at
    # 50 km/h top speed the trip ends 8.8 % late (measured 3,395 s of 3,120 s); the
    # highway's 80 km/h limit makes it.
    scheduled_s, achieved_s, dist_m, _ = check_trip(feed, trip_id, max_speed_mps=80 / 3.6)
    assert scheduled_s == 3120.0
    assert abs(achieved_s / scheduled_s - 1) < 0.05
    assert abs(dist_m / feed.trip_shape_length_m(trip_id) - 1) < 0.01  # 31,772 m
    p = trip_profile(feed, trip_id)
    assert p.duration_s / scheduled_s - 1 == pytest.approx(0.088, abs=0.005)
    assert p.late_legs and p.end_late_s > 0


def test_slack_becomes_standing_at_the_stop_above_the_minimum_cruise():
    # 3,000 m then 1,000 m, each leg with 600 s: the crawl would be about 5 m/s and 1.7 m/s
    args = ([0, 3000, 4000], [0, 600, 1200], [0, 600, 1200])
    crawl = timetable_profile(*args, min_cruise_speed_mps=0.0)
    p = timetable_profile(*args)
    assert crawl.cruise_speed_mps.max() < MIN_CRUISE_SPEED_MPS
    assert p.solved_speed_mps[0] == pytest.approx(crawl.cruise_speed_mps[0])
    # the crawl takes its 20 s default dwell out of the second leg; the early bus dwells while it waits
    assert p.solved_speed_mps[1] < crawl.cruise_speed_mps[1]
    np.testing.assert_allclose(p.cruise_speed_mps, MIN_CRUISE_SPEED_MPS)
    # at 6.3 m/s and 1 m/s^2 a leg takes d / v + v: it arrives early and waits for 600 s there
    assert p.stop_time_s[1] == pytest.approx(3000 / MIN_CRUISE_SPEED_MPS + MIN_CRUISE_SPEED_MPS)
    assert p.departure_time_s[1] == pytest.approx(600.0)
    assert p.stop_time_s[2] == pytest.approx(600 + 1000 / MIN_CRUISE_SPEED_MPS + MIN_CRUISE_SPEED_MPS)
    assert p.late_legs == () and p.end_late_s == 0.0
    assert integral_m(p) == pytest.approx(4000.0, rel=1e-9)
    # the speed limit caps the minimum
    slow = timetable_profile(*args, max_speed_mps=4.0)
    assert slow.cruise_speed_mps.max() <= 4.0 + 1e-9


def test_cruise_spread_is_seeded_and_bounded():
    d = np.arange(0, 8001, 500.0)
    t = np.arange(len(d)) * 75.0  # 500 m in 75 s: about 7.7 m/s solved on every leg
    kw = dict(cruise_spread=CruiseSpread(sigma=MEASURED_CRUISE_SPREAD, seed=3), default_dwell_s=0.0)
    a, b = timetable_profile(d, t, t, **kw), timetable_profile(d, t, t, **kw)
    np.testing.assert_array_equal(a.cruise_speed_mps, b.cruise_speed_mps)
    c = timetable_profile(d, t, t, cruise_spread=CruiseSpread(seed=4), default_dwell_s=0.0)
    assert not np.array_equal(a.cruise_speed_mps, c.cruise_speed_mps)
    plain = timetable_profile(d, t, t, default_dwell_s=0.0)
    assert np.ptp(plain.cruise_speed_mps) < 1e-6 and np.ptp(a.cruise_speed_mps) > 0.5
    assert a.cruise_speed_mps.min() >= MIN_CRUISE_SPEED_MPS - 1e-9 and a.cruise_speed_mps.max() <= 50 / 3.6 + 1e-9
    assert integral_m(a) == pytest.approx(8000.0, rel=1e-9)
    with pytest.raises(ParameterError, match="sigma"):
        CruiseSpread(sigma=-0.1)


def test_the_cli_defaults_are_the_profile_s_and_its_parser_loads_no_numpy():
    """The profile command's defaults, written out in the CLI, agree with ebussim.profile's; and
    building the parser (every command's start, `ebussim --help`) imports neither numpy nor pandas."""
    import subprocess
    import sys

    from ebussim import cli
    from ebussim.profile import MEASURED_CRUISE_SPREAD, MIN_CRUISE_SPEED_MPS

    prof = cli.build_parser()._subparsers._group_actions[0].choices["profile"]
    defaults = {a.dest: a for a in prof._actions}
    assert defaults["min_cruise_kmh"].default == round(MIN_CRUISE_SPEED_MPS * 3.6, 2)
    assert f"measured cycles {MEASURED_CRUISE_SPREAD})" in defaults["cruise_spread"].help
    code = "import sys, ebussim.cli as c; c.build_parser(); print(sorted(m for m in ('numpy', 'pandas') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[]"
