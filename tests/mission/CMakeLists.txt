# tests/mission -- the mission loop's consumers (host_sim/mission_record.h):
# the statistics over the scenario's windows, the filter input stream text,
# and consumers added by a caller of mission_run.
igi_add_unity_test(NAME test_mission_consumers SOURCES test_mission_consumers.c
                   LIBS igi_sim_core LABELS mission
                   COMPILE_DEFINITIONS MISSION_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
