# tests/cli -- the igi-sim command line.
# Host only: they run the igi-sim executable.  Each case of test_cli.py is one
# CTest test (cli_<case>); the scenario is the 60-s tests/cli/data/short_mission.yaml.
if(CMAKE_CROSSCOMPILING OR NOT TARGET igi-sim)
  return()
endif()

set(_cli_work "${CMAKE_CURRENT_BINARY_DIR}/work")

if(IGI_PYTHON)
  set(_cli_cases
    unknown_option bad_option_values help
    design_none design_all design_lists designs_share_truth filter_keys_checked_by_the_filter
    same_seed_identical different_seeds_differ overwrites_on_success plots_and_report
    malformed_unknown_key malformed_missing_field malformed_non_numeric
    malformed_negative_duration malformed_bank_90_deg malformed_altitude_below_1000ft
    malformed_epoch_few_satellites malformed_jamming_outside_mission malformed_yaml_syntax
    malformed_constellation_planes malformed_constellation_sats_per_plane
    malformed_constellation_period malformed_duration_shorter_than_step
    malformed_rate_beyond_filter_step malformed_flight_beyond_filter_longitude
    malformed_baro_noise_negative malformed_filter_sigma_baro_negative
    malformed_filter_tilt_floor_negative malformed_design_d_zero_correlation
    malformed_design_d_unknown_key
    seed_is_decimal_only output_in_the_way_refused_before_flying duplicate_output_paths
    scenario_path_too_long crash_at_every_commit_step stale_debris_removed output_is_an_input
    deep_new_out_directories command_line_as_strict_as_the_file
    unfinishable_journal_stops_the_run hostile_journal_refused locked_directory_refused
    option_value_starting_with_dashes scenario_json_values scenario_json_refuses
    report_follows_statistics_windows set_flies_as_the_edited_file set_with_dump_scenario_json
    set_order_rule set_errors set_myers_butler_variant)
  foreach(_c IN LISTS _cli_cases)
    add_test(NAME cli_${_c}
      COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py
              --exe $<TARGET_FILE:igi-sim> --work ${_cli_work} ${_c}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set(_labels host ${IGI_PRECISION} cli python)
    if(IGI_PRESET)
      list(APPEND _labels ${IGI_PRESET})
    endif()
    set_tests_properties(cli_${_c} PROPERTIES LABELS "${_labels}" TIMEOUT 300
                         SKIP_RETURN_CODE 77)
  endforeach()
endif()

# Replay: the stream igi-sim dumps reproduces the estimates it wrote.
set(_replay_dir "${CMAKE_CURRENT_BINARY_DIR}/replay")
add_test(NAME cli_replay_run
  COMMAND $<TARGET_FILE:igi-sim> --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/short_mission.yaml
          --design all --linearization best_estimate --gate off --quiet
          --dump-inputs ${_replay_dir}/stream.txt --out ${_replay_dir}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_replay_run PROPERTIES FIXTURES_SETUP cli_replay
  LABELS "host;${IGI_PRECISION};cli" TIMEOUT 120)

igi_add_unity_test(NAME test_cli_replay SOURCES test_cli_replay.c
  LIBS igi_firmware igi_stream LABELS cli)
target_compile_definitions(test_cli_replay PRIVATE CLI_REPLAY_DIR="${_replay_dir}")
set_tests_properties(test_cli_replay PROPERTIES FIXTURES_REQUIRED cli_replay)

# The all-or-nothing output set itself (host_sim/output.c): refused commits, a kill
# at every commit step and the recovery, debris, outputs that are inputs or other
# outputs, directories of any depth.  Scratch files under the build tree.
igi_add_unity_test(NAME test_output SOURCES test_output.c LIBS igi_sim_core LABELS cli
  COMPILE_DEFINITIONS OUTPUT_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/output_work")

# The JSON form of a loaded scenario (host_sim/scenario_json.c): refused
# arguments, a stream that cannot be written, the values in the text.
igi_add_unity_test(NAME test_scenario_json SOURCES test_scenario_json.c LIBS igi_sim_core
  LABELS cli scenario
  COMPILE_DEFINITIONS SCENARIO_JSON_FILE="${PROJECT_SOURCE_DIR}/tools/scenarios/f4_mission.yaml")
