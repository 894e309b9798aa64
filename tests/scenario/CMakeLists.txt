# tests/scenario -- the scenario file (host_sim/scenario.c); what Python reads of it is
# igi-sim --dump-scenario-json (tests/cli, cli_scenario_json_*).
igi_add_unity_test(NAME test_scenario SOURCES test_scenario.c LIBS igi_sim_core
                   LABELS scenario
                   COMPILE_DEFINITIONS SCN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/variants")

# scenario_load_with: the overrides (KEY=VALUE, igi-sim --set).
igi_add_unity_test(NAME test_scenario_sets SOURCES test_scenario_sets.c LIBS igi_sim_core
                   LABELS scenario
                   COMPILE_DEFINITIONS SCN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/sets_work")

# The driver's checks that need the flight path (host_sim/mission.c): flights the
# navigation filter would refuse, a mission shorter than one step, duplicate outputs.
igi_add_unity_test(NAME test_mission_checks SOURCES test_mission_checks.c LIBS igi_sim_core
                   LABELS scenario
                   COMPILE_DEFINITIONS MISSION_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/mission_work")

# igi-sim on scenarios the reader refuses for a derived value or a number:
# exit 2 with "FILE:LINE: field '...'" and the output directory as it was
# (cli_scenario_error.cmake).  Each case is FILE|LINE|FIELD.
if(NOT CMAKE_CROSSCOMPILING AND TARGET igi-sim)
  set(_scn_cli_cases
    "derived_eq_2_17.yaml|13|error_sources.dh.x0"
    "derived_rw_density_overflow.yaml|11|error_sources.tu.rw_ft_per_sqrt_s"
    "number_subnormal.yaml|2|start.gps_epoch_s")
  foreach(_case IN LISTS _scn_cli_cases)
    string(REPLACE "|" ";" _parts "${_case}")
    list(GET _parts 0 _file)
    list(GET _parts 1 _line)
    list(GET _parts 2 _field)
    string(REGEX REPLACE "\\.yaml$" "" _name "${_file}")
    add_test(NAME scenario_cli_${_name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:igi-sim>
              -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/data/${_file} -DLINE=${_line}
              -DFIELD=${_field} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_${_name}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_scenario_error.cmake)
    set(_labels host ${IGI_PRECISION} scenario cli)
    if(IGI_PRESET)
      list(APPEND _labels ${IGI_PRESET})
    endif()
    set_tests_properties(scenario_cli_${_name} PROPERTIES LABELS "${_labels}" TIMEOUT 60)
  endforeach()
  # A scenario value the filter's igi_filter_config_check refuses, worded at
  # its key (cli_scenario_error.cmake).
  add_test(NAME scenario_cli_filter_k2_above_bound
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:igi-sim>
            -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/data/filter_k2_above_bound.yaml
            "-DEXPECT=36: vertical_channel.k2_per_s2 = 0.05: above its upper bound 0.03 (filter field k2_ps2)"
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_filter_k2_above_bound
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_scenario_error.cmake)
  set_tests_properties(scenario_cli_filter_k2_above_bound PROPERTIES LABELS "${_labels}" TIMEOUT 60)
  # A flight the filter's igi_filter_nav_check refuses (an INS-indicated velocity
  # component past IGI_FILTER_MAX_ABS_VEL_FPS), worded at the maneuver in force
  # before anything is written.
  add_test(NAME scenario_cli_filter_ins_velocity
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:igi-sim>
            -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/data/filter_ins_velocity.yaml
            "-DEXPECT=27: field 'maneuvers[0]': the INS-indicated east velocity reaches 10319.0000 ft/s at t = 0.0 s: above its upper bound 10000.0000 ft/s (navigation filter input v_enu_fps[0], igi_filter_nav_check)"
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_filter_ins_velocity
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_scenario_error.cmake)
  set_tests_properties(scenario_cli_filter_ins_velocity PROPERTIES LABELS "${_labels}" TIMEOUT 60)
endif()
