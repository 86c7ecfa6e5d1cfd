"""Shared fixtures, the ``sumo`` and ``slow`` markers, and skip reasons that say how to get what is missing.

Markers (registered in pyproject.toml) are given here, not in each test file, from two tables:

- ``sumo``: the test starts SUMO, libsumo, netconvert or another SUMO tool. :data:`SUMO_USES` names, per
  module, the tests that do and the fixtures that do (a test using such a fixture, even through another
  fixture, is marked too); ``"*"`` marks the whole module. Found by running the suite with a probe on
  ``subprocess.Popen`` and ``multiprocessing`` starts (which test, or which of its fixtures, started a SUMO
  binary or the libsumo child).
- ``slow``: the test takes over ~3 s on its own, or through a module fixture it needs (whichever test
  comes first pays a module fixture, so the fixture is listed). :data:`SLOW` comes from
  ``pytest --durations=0`` (setup and call), re-measure when tests change.

Fast subset: ``pytest -m "not slow and not sumo"``. Skips caused by a missing ``../shared`` (the public
data checkout beside this one) get the fix appended to their reason (:func:`pytest_runtest_makereport`),
so ``-ra``'s skip list says what is missing and how to get it.
"""

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from ebussim.vehicle import get_vehicle

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"

#: module -> tests and fixtures that start SUMO / libsumo / netconvert ("*": every test of the module).
SUMO_USES = {
    "test_batch.py": {"test_pool_and_dask_give_the_same_table", "test_a_killed_batch_resumes_with_exactly_the_remaining_runs",
                      "test_a_failing_job_is_a_row_and_the_others_run", "test_a_stopped_batch_keeps_its_finished_runs_and_resumes",
                      "test_a_dask_job_stops_when_the_batch_stops"},
    "test_batch_retry.py": {"test_a_killed_worker_s_jobs_run_again_and_the_pool_and_the_cluster_agree"},
    "test_cairns_example.py": {"test_sumo_loads_the_config"},
    "test_case_study_scenario.py": {"test_tool_reproduces_the_shipped_trips", "test_without_the_depot_road_the_depot_is_off_the_network"},
    "test_counts.py": {"grid", "test_round_trip_counts_of_known_routes_are_matched_and_seeded",
                       "test_user_routes_as_candidates_and_a_poor_fit_warns",
                       "test_a_day_from_counts_records_them_and_reruns_the_same_traffic",
                       "test_gtfs_build_samples_the_traffic_from_counts"},
    "test_cli.py": {"test_demo_runs", "test_gtfs_build_and_run", "test_gtfs_build_network_overrides"},
    "test_closed_loop.py": {"case_base", "test_verification_finds_a_failing_plan_failing_and_a_passing_plan_passing",
                            "test_the_loop_feeds_the_shortfall_back_and_a_later_round_passes",
                            "test_optimise_run_on_the_case_study_answers_with_a_plan_that_passes_in_traffic",
                            "test_verification_on_dask_gives_the_pools_tables"},
    "test_compare.py": {"pair"},
    "test_coupled.py": {"test_coupled_run_on_the_israel_example"},
    "test_day.py": {"th_morning", "th_traffic", "test_reserve_reached_is_reported_and_the_run_goes_on",
                    "test_per_trip_energy_matches_sumos_battery_device",
                    "test_a_parameter_changed_on_our_side_breaks_the_sumo_agreement",
                    "test_killing_the_simulation_is_a_clear_error_and_flushed_chunks_stay_readable",
                    "test_cli_simulate_writes_tables_and_the_soc_figures", "test_the_reference_case_study_day_next_to_the_reference",
                    "test_slopes_come_from_the_heights_on_a_graded_network",
                    "test_a_second_libsumo_start_in_one_process_is_an_error_not_a_silent_restart",
                    "test_the_benchmarks_reading_only_floor_reads_and_books_nothing",
                    "test_a_target_soc_policy_holds_buses_at_the_charger_and_the_delay_propagates"},
    "test_network_elevation.py": {"test_geotiff_is_read_bilinear_and_agrees_with_netconvert",
                                  "test_uniform_three_percent_grade_gives_three_percent_slopes_in_sumo"},
    "test_network_osm.py": {"build_and_progress", "test_elevation_reaches_the_osm_nodes"},
    "test_network_shapes.py": {"israel_build", "th_build", "cross", "test_flat_network_is_noted", "staggered",
                               "test_no_road_between_junctions_shorter_than_a_car"},
    "test_optimise_day_input.py": {"case_run", "th_run", "crate_run"},
    "test_report_browser.py": {"report"},
    "test_report_html.py": {"day", "queue_run", "test_a_run_stopped_before_any_trip_set_off_still_reports"},
    "test_run_record.py": {"runs", "test_a_scenario_naming_files_outside_its_folder_is_copied_whole"},
    "test_scenario_build.py": {"terre_haute", "test_frequencies_and_no_shapes", "test_background_traffic_and_bad_input",
                               "test_a_level_is_sized_with_the_buses_and_stops_the_build_has_written",
                               "test_shipped_examples_open_and_run", "test_cairns_whole_weekday_in_libsumo"},
    "test_scenario_folder.py": {"built_007", "test_a_trip_id_007_survives_a_day"},
    "test_session.py": {"test_a_session_answers_with_a_typed_result_and_stops_at_its_end_time",
                        "test_a_failing_tool_names_itself_its_exit_code_and_its_stderr"},
    "test_simulate_options.py": {"runs", "test_rerun_uses_the_copied_vehicle_file"},
    "test_sumo_crosscheck.py": {"*"},
    "test_run_spec.py": {"*"},
    "test_traffic.py": {"grid", "small_grid", "test_a_number_stays_vehicles_per_hour_and_warns_over_capacity"},
    "test_weather.py": {"test_a_day_with_an_hourly_profile_heats_in_its_cold_hours_only"},
    "test_passenger_load.py": {"counted"},
    "test_terminal_links.py": {"test_two_lines_meeting_at_terminals_are_one_vehicle_per_bus"},
    "test_pacing.py": {"test_a_schedule_bus_arrives_near_its_until_and_a_limit_bus_early", "test_the_limit_driver_is_todays_sumo",
                       "test_the_route_distance_is_sumos_driving_distance"},
    "test_plugin_overlap.py": {"test_in_sumo_two_vehicles_of_one_bus_on_the_road_at_once_warn_and_share_the_battery"},
    "test_plugin_measure.py": {"test_measure_from_times_only_the_later_steps_and_changes_no_result"},
    "test_foreign_scenario.py": {"test_sumo_runs_the_imported_folder_as_it_runs_the_source",
                                 "test_a_battery_carries_across_two_chained_trips"},
    "test_city_examples.py": {"test_a_broken_route_is_reconnected_through_its_known_edges",  # duarouter
                              "test_a_short_libsumo_run_completes_bus_trips"},
}

#: module -> tests and module fixtures over ~3 s (pytest --durations=0, 2 cores, 2026-12-17).
SLOW = {
    # 10 s with numba's cache cold (the machine code of the SOC recursion compiled on first use), 0.1 s warm
    "test_kernel_parity.py": {"test_efficiency_map_runs_the_compiled_soc_recursion"},
    "test_batch.py": {"dask_client",  # 3 s (a two-worker LocalCluster)
                      "test_pool_and_dask_give_the_same_table",  # 24-42 s (8 days on the pool, 8 on Dask)
                      "test_a_dask_job_stops_when_the_batch_stops",  # 2.7 s (+ the cluster)
                      "test_a_killed_batch_resumes_with_exactly_the_remaining_runs",  # 14-23 s
                      "test_a_stopped_batch_keeps_its_finished_runs_and_resumes"},  # 11-30 s
    "test_batch_retry.py": {"test_a_killed_worker_s_jobs_run_again_and_the_pool_and_the_cluster_agree"},  # 46-67 s at load 5-7 (pool and a LocalCluster, a worker killed in each)
    "test_closed_loop.py": {"case_base",  # 6 s (the case study's day)
                            "test_verification_finds_a_failing_plan_failing_and_a_passing_plan_passing",  # ~10-30 s (2 days)
                            "test_the_loop_feeds_the_shortfall_back_and_a_later_round_passes",  # ~30 s (2 rounds)
                            "test_optimise_run_on_the_case_study_answers_with_a_plan_that_passes_in_traffic",  # ~20 s
                            "test_verification_on_dask_gives_the_pools_tables"},  # ~60 s (4 days, a cluster)
    "test_cli.py": {"test_demo_runs"},  # 45 s (the cycles, the case study run, the second layout, the comparison)
    "test_run_spec.py": {"test_the_case_study_file_runs_and_an_unchanged_build_is_reused",  # 12 s
                         "test_two_files_that_differ_in_one_value_differ_in_exactly_that_input",  # 13 s
                         "test_a_killed_sweep_rerun_simulates_exactly_the_remaining_runs",  # 16 s
                         "test_a_sweep_of_eight_on_dask_gives_the_pool_s_table",  # 40-60 s
                         "test_a_script_without_a_main_guard_runs",  # 10 s
                         "test_cli_run_prints_the_day_refuses_an_earlier_run_and_overwrites_it",  # 8-16 s (two runs, their reports)
                         "test_optimise_hands_the_day_to_the_optimiser",
                         "test_a_sweep_killed_by_a_signal_resumes_with_exactly_the_unfinished_runs"},  # 10 s  # 8 s; 29 s with the optimiser
    "test_compare.py": {"pair"},  # 6.2 s (two mornings of the case study)
    "test_day.py": {"th_traffic",  # 17.3 s
                    "test_the_reference_case_study_day_next_to_the_reference",  # 4.2 s
                    "test_a_target_soc_policy_holds_buses_at_the_charger_and_the_delay_propagates"},  # 4.0 s
    "test_gtfs_fuzz.py": {"test_corrupted_feeds_give_a_feed_or_a_typed_error"},  # 25-33 s (150 hypothesis cases)
    "test_install.py": {"test_wheel_and_sdist_ship_the_examples"},  # 8-10 s (builds an sdist and a wheel)
    "test_network_osm.py": {"build_and_progress",  # 11.8 s
                            "test_osm_net_is_cropped_keeps_car_roads_and_loads_in_sumo",  # 6.5 s
                            "test_elevation_reaches_the_osm_nodes"},  # 4.3-4.6 s
    "test_optimise.py": {"test_exact_optimum_is_never_worse_than_monte_carlo"},  # 4.0 s
    "test_optimise_day_input.py": {"case_run",  # 8.2 s
                                   "th_run",  # 11.7 s
                                   "crate_run"},  # 9 s
    "test_optimise_exact.py": {"default_case"},  # 3.5 s
    "test_report_browser.py": {"*"},  # the case study's day (6-11 s) and headless Chromium (1-2 s a page)
    "test_report_html.py": {"day",  # 11 s (the case study's day through `ebussim simulate`, with its report)
                            "queue_run",  # 6 s (the case study's day with queues at its chargers)
                            "test_a_run_stopped_before_any_trip_set_off_still_reports",  # 4-8 s (a SUMO start, a report)
                            "test_cli_report",  # 4.0 s (the report again, twice)
                            "test_the_cost_section_says_none_or_shows_the_optimiser_result"},  # 3.0 s
    "test_scenario_build.py": {"terre_haute",  # 14.6 s
                               "test_cairns_whole_weekday_in_libsumo"},  # 17.4 s
    "test_scenario_folder.py": {"test_a_trip_id_007_survives_a_day"},  # 3.2 s (+1.6 s building its scenario)
    "test_traffic.py": {"test_light_and_heavy_meet_their_target_vc_seeded",  # 17 s (3 sizings, 2-3 routings each)
                        "test_the_jam_check_thins_a_jamming_sample_until_it_passes_seeded",  # 20 s (2 sizings, 3 sumo checks + 2 over the window each)
                        "test_the_kept_sample_is_confirmed_over_the_day_and_a_jam_there_keeps_the_next_lower_pass"},  # 5 s (2 sizings, stand-in checks)
    "test_counts.py": {"test_round_trip_counts_of_known_routes_are_matched_and_seeded",  # 11-12 s (3 randomTrips + routeSampler runs)
                       "test_a_day_from_counts_records_them_and_reruns_the_same_traffic",  # 12.7 s (two case-study mornings)
                       "test_gtfs_build_samples_the_traffic_from_counts"},  # 7.8 s (the case study's build)
    "test_simulate_options.py": {"runs",  # three Israel days, 9-14 s
                                 "test_rerun_uses_the_copied_vehicle_file"},  # one Israel day, ~3 s
    "test_weather.py": {"test_a_day_with_an_hourly_profile_heats_in_its_cold_hours_only"},  # the case study to 09:30, ~8 s
    "test_passenger_load.py": {"counted"},  # three mornings of the case study, ~8 s
    "test_terminal_links.py": {"test_two_lines_meeting_at_terminals_are_one_vehicle_per_bus"},  # 7 s (two builds, two one-bus days)
    "test_pacing.py": {"test_a_schedule_bus_arrives_near_its_until_and_a_limit_bus_early",  # 3 short case-study runs
                       "test_the_limit_driver_is_todays_sumo",  # the case study's day
                       "test_the_route_distance_is_sumos_driving_distance"},  # 6-16 s each (libsumo in a subprocess, loaded machine)
    "test_plugin_overlap.py": {"test_in_sumo_two_vehicles_of_one_bus_on_the_road_at_once_warn_and_share_the_battery"},  # 3.7 s (loaded machine)
    "test_plugin_measure.py": {"test_measure_from_times_only_the_later_steps_and_changes_no_result"},  # 3 short libsumo runs, 10-25 s (loaded)
    "test_city_examples.py": {"test_bologna_imports_176_trips_of_20_lines",  # 0.4-2.1 s (the import)
                              "test_most_imports_960_trips_into_42_buses",  # 1.4-3.7 s (the import)
                              "test_a_short_libsumo_run_completes_bus_trips"},  # 5-24 s each (import, libsumo: Bologna to 600 s, MoST 04:00-04:40)
}

#: Appended to the reason of a skip that a missing ../shared caused.
SHARED_HINT = (f"; get it: the project's public data checkout (data/gtfs, data/cycles, data/README.md) at {SHARED}, "
               "e.g. ln -s /path/to/shared ../shared")


def _listed(item, table) -> bool:
    names = table.get(Path(str(item.fspath)).name, set())
    func = getattr(item, "originalname", None) or item.name.split("[")[0]
    return "*" in names or func in names or not names.isdisjoint(getattr(item, "fixturenames", ()))


def pytest_collection_modifyitems(config, items):
    for item in items:
        if _listed(item, SUMO_USES):
            item.add_marker(pytest.mark.sumo)
        if _listed(item, SLOW):
            item.add_marker(pytest.mark.slow)


def with_shared_hint(longrepr):
    """A skip's (path, line, reason) with :data:`SHARED_HINT` appended when ../shared is what it lacks."""
    if isinstance(longrepr, tuple) and len(longrepr) == 3:
        path, line, reason = longrepr
        if ("beside the checkout" in reason or "shared/data" in reason) and SHARED_HINT not in reason:
            return path, line, reason + SHARED_HINT
    return longrepr


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    rep = outcome.get_result()
    if rep.skipped:
        rep.longrepr = with_shared_hint(rep.longrepr)



@pytest.fixture(scope="session", autouse=True)
def build_cache_of_the_session(tmp_path_factory):
    """Scenario-file builds (ebussim.spec.build_cache) go into this session's temporary folder, not the
    user's ~/.cache: every test session starts with an empty cache, as a fresh CI machine does."""
    import os

    before = os.environ.get("EBUSSIM_BUILD_CACHE")
    os.environ["EBUSSIM_BUILD_CACHE"] = str(tmp_path_factory.mktemp("build_cache"))
    yield
    if before is None:
        os.environ.pop("EBUSSIM_BUILD_CACHE", None)
    else:
        os.environ["EBUSSIM_BUILD_CACHE"] = before


@pytest.fixture(scope="session")
def grid_net(tmp_path_factory):
    """``grid_net(number)``: a netgenerate grid of ``number`` x ``number`` junctions 200 m apart, one
    lane a road (made once per size in the session; the traffic and counts tests' network)."""
    import subprocess

    from ebussim.sumo import sumo_binary

    made = {}

    def make(number: int) -> Path:
        if number not in made:
            net = tmp_path_factory.mktemp(f"grid{number}") / f"grid{number}.net.xml"
            subprocess.run([str(sumo_binary("netgenerate")), "--grid", "--grid.number", str(number), "--grid.length", "200",
                            "--default.lanenumber", "1", "-o", str(net)], check=True, capture_output=True)
            made[number] = net
        return made[number]

    return make


@pytest.fixture(scope="session")
def table2():
    """The reference document's Table 2 bus."""
    return get_vehicle("solaris_urbino12_platon")


def ideal(params, **over):
    """Kernel parameters with a lossless battery and no limits in the way (for hand checks)."""
    n = params.n_buses
    base = dict(
        internal_resistance_ohm=np.zeros(n),
        max_discharge_power_w=np.full(n, 1e9),
        max_charge_power_w=np.full(n, 1e9),
        regen_min_speed_mps=np.zeros(n),
    )
    base.update({k: np.broadcast_to(np.asarray(v, dtype=float), (n,) if k != "ocv_table_v" else np.shape(v)).copy() for k, v in over.items()})
    return dataclasses.replace(params, **base)
