# tests/scenario -- the scenario file (host_sim/scenario.c) and its Python twin.
igi_add_unity_test(NAME test_scenario SOURCES test_scenario.c LIBS igi_sim_core
                   LABELS scenario
                   COMPILE_DEFINITIONS SCN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/variants")

# The driver's checks that need the flight path (host_sim/mission.c): flights the
# navigation filter would refuse, a mission shorter than one step, duplicate outputs.
igi_add_unity_test(NAME test_mission_checks SOURCES test_mission_checks.c LIBS igi_sim_core
                   LABELS scenario
                   COMPILE_DEFINITIONS MISSION_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/mission_work")

# tools/scenario.py must read the same values and refuse the same files with
# the same messages: scenario_dump prints what the C parser read, the Python
# side compares (python3 tools/scenario.py --compare-c EXE FILES...).
if(NOT CMAKE_CROSSCOMPILING)
  add_executable(scenario_dump scenario_dump.c)
  target_link_libraries(scenario_dump PRIVATE igi_sim_core igi_strict)
  file(GLOB _scn_bad CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/*.yaml")
  list(SORT _scn_bad)
  igi_add_python_test(NAME scenario_python_matches_c MODULES yaml LABELS scenario TIMEOUT 120
    COMMAND ${IGI_PYTHON} tools/scenario.py --compare-c $<TARGET_FILE:scenario_dump>
            tools/scenarios/f4_mission.yaml tools/scenarios/f4_mission_random.yaml
            ${_scn_bad})
endif()
