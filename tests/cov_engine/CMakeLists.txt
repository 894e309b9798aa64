# tests/cov_engine -- the covariance analysis (host_sim/cov_engine.h): the
# core on a toy system against its closed form, the contributions adding up
# to the total, one realization against the firmware filters flown on it,
# the error paths (test_cov_engine.c); and igi-covariance's command line and
# file (test_cov_cli.py, one CTest test per case).
if(NOT TARGET igi_sim_core)
  return()
endif()

# Flies every design through the engine and the firmware: about 1 min in
# host-double, several under the sanitizers on a shared 2-core machine.
igi_add_unity_test(NAME test_cov_engine SOURCES test_cov_engine.c
                   LIBS igi_sim_core LABELS covariance TIMEOUT 1200)

if(CMAKE_CROSSCOMPILING OR NOT TARGET igi-covariance OR NOT IGI_PYTHON)
  return()
endif()

set(_cov_work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(_cov_cases
  header_and_arrays_are_consistent
  stdout_equals_file
  design_subset_gives_the_same_values
  sets_reach_the_run
  usage_errors_exit_2_naming_the_option
  scenario_errors_exit_2_writing_nothing
  unwritable_output_exits_1_leaving_nothing)
foreach(_c IN LISTS _cov_cases)
  add_test(NAME cov_cli_${_c}
    COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_cov_cli.py
            --exe $<TARGET_FILE:igi-covariance> --work ${_cov_work} ${_c}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set(_labels host ${IGI_PRECISION} covariance python)
  if(IGI_PRESET)
    list(APPEND _labels ${IGI_PRESET})
  endif()
  set_tests_properties(cov_cli_${_c} PROPERTIES LABELS "${_labels}" TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endforeach()
