# tests/feedback_mission -- igi-sim's closed loop (--feedback) on the report's
# F-4 mission against the 54-state truth: the corrected navigation solution
# of designs A, B, C equals the open loop's within the second-order
# tolerances of docs/feedback.md, and a mapping or sign error is detected.
igi_add_unity_test(NAME test_feedback_mission SOURCES test_feedback_mission.c
                   LIBS igi_sim_core LABELS mission TIMEOUT 600)

# The command line: values, refusals, the open loop by default (host only).
if(NOT CMAKE_CROSSCOMPILING AND TARGET igi-sim AND IGI_PYTHON)
  foreach(_c refused none_is_the_open_loop closed_loop_runs)
    add_test(NAME feedback_cli_${_c}
      COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_feedback_cli.py
              --exe $<TARGET_FILE:igi-sim> --work ${CMAKE_CURRENT_BINARY_DIR}/work ${_c}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(feedback_cli_${_c} PROPERTIES LABELS "host;${IGI_PRECISION};cli;python"
                         TIMEOUT 300)
  endforeach()
endif()
