# tests/selftest -- proves that the Unity layer really tests.
#   unity_selftest_pass: every assertion on its accepting side (must pass).
#   unity_selftest_fail: every assertion on its rejecting side; registered
#     WILL_FAIL (CTest passes it only when it exits non-zero) and driven by
#     unity_selftest_driver, which checks each result line, the summary and
#     the exit status (check_failing_suite.cmake).
# All three also run on the target (qemu + semihosting exit status).
igi_add_unity_test(NAME unity_selftest_pass SOURCES selftest_pass.c TARGET LABELS selftest)
igi_add_unity_test(NAME unity_selftest_fail
  SOURCES selftest_fail.c selftest_fail_nodouble.c TARGET LABELS selftest)
if(TARGET unity_selftest_fail)
  set_tests_properties(unity_selftest_fail PROPERTIES WILL_FAIL TRUE)
  igi_test_command(_cmd unity_selftest_fail)
  string(REPLACE ";" "|" _cmd "${_cmd}")
  set(_srcs "${CMAKE_CURRENT_SOURCE_DIR}/selftest_fail.c|${CMAKE_CURRENT_SOURCE_DIR}/selftest_fail_nodouble.c")
  add_test(NAME unity_selftest_driver
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cmd}" "-DSOURCES=${_srcs}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_failing_suite.cmake")
  get_test_property(unity_selftest_fail LABELS _labels)
  set_tests_properties(unity_selftest_driver PROPERTIES LABELS "${_labels}" TIMEOUT 300)
endif()

# The plain CMake flow with a Python lacking numpy/matplotlib: the tests that need
# them are reported Skipped with the reason (cmake/IgiTest.cmake,
# igi_add_python_test), never failed (check_python_skip.cmake).
if(NOT CMAKE_CROSSCOMPILING AND IGI_PYTHON)
  add_test(NAME python_tests_skip_without_modules
    COMMAND ${CMAKE_COMMAND} "-DSRC=${PROJECT_SOURCE_DIR}"
            "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/python_skip" "-DPYTHON=${IGI_PYTHON}"
            "-DGENERATOR=${CMAKE_GENERATOR}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/check_python_skip.cmake")
  set(_labels host ${IGI_PRECISION} selftest python)
  if(IGI_PRESET)
    list(APPEND _labels ${IGI_PRESET})
  endif()
  set_tests_properties(python_tests_skip_without_modules PROPERTIES LABELS "${_labels}" TIMEOUT 300)
endif()
