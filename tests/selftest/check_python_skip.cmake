# check_python_skip.cmake -- the plain CMake flow with a Python that lacks the
# tools' modules reports those tests Skipped, with the reason, never Failed.
#   cmake -DSRC=<repo root> -DWORK=<scratch dir> -DPYTHON=<a python 3>
#         -DGENERATOR=<generator> -P check_python_skip.cmake
# Makes a fake interpreter: PYTHON with numpy and matplotlib hidden
# (packages of those names that raise ImportError, first on PYTHONPATH),
# configures the project with -DIGI_PYTHON=<fake> in WORK, runs
# `ctest -L pymodules` there (nothing is built: the tests skip before they
# need an executable) and checks that every such test, at least the ones
# named in EXPECTED, is reported Skipped with the SKIP reason, none failed.
foreach(v SRC WORK PYTHON GENERATOR)
  if(NOT ${v})
    message(FATAL_ERROR "check_python_skip: ${v} not set")
  endif()
endforeach()
set(EXPECTED truth_golden_regen test_detmath ud_golden_regen filter_golden_regenerates
             bench_filter_smoke)

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/hide")
foreach(m numpy matplotlib)
  file(WRITE "${WORK}/hide/${m}/__init__.py"
       "raise ImportError('${m} hidden by tests/selftest/check_python_skip.cmake')\n")
endforeach()
file(WRITE "${WORK}/python-without-numpy"
     "#!/bin/sh\nPYTHONPATH='${WORK}/hide' exec '${PYTHON}' \"$@\"\n")
file(CHMOD "${WORK}/python-without-numpy" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
execute_process(COMMAND "${WORK}/python-without-numpy" -c "import numpy"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "the fake interpreter still imports numpy")
endif()

execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${SRC}" -B "${WORK}/build" -G "${GENERATOR}"
          "-DIGI_PYTHON=${WORK}/python-without-numpy" -DIGI_PRESET=skipcheck
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure with the fake interpreter failed (${rc}):\n${out}${err}")
endif()
execute_process(
  COMMAND "${CMAKE_CTEST_COMMAND}" --test-dir "${WORK}/build" -L pymodules -V
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("---- ctest -L pymodules (exit status ${rc}) ----\n${out}${err}---- end ----")

set(errors "")
if(NOT rc EQUAL 0)
  string(APPEND errors "  ctest exit status ${rc}: some test failed\n")
endif()
string(REGEX MATCHALL "Test +#[0-9]+: [A-Za-z0-9_]+ [.]+[*]*[A-Za-z ]+" results "${out}")
set(n_skipped 0)
set(n_results 0)
foreach(r IN LISTS results)
  math(EXPR n_results "${n_results} + 1")
  if(r MATCHES "Skipped")
    math(EXPR n_skipped "${n_skipped} + 1")
  else()
    string(APPEND errors "  not skipped: ${r}\n")
  endif()
endforeach()
foreach(t IN LISTS EXPECTED)
  if(NOT out MATCHES "Test +#[0-9]+: ${t} [.]+[*]*Skipped")
    string(APPEND errors "  ${t}: not reported Skipped\n")
  endif()
endforeach()
string(REGEX MATCHALL "SKIP: needs the Python module" reasons "${out}")
list(LENGTH reasons n_reasons)
if(n_results EQUAL 0 OR NOT n_reasons EQUAL n_results)
  string(APPEND errors "  ${n_reasons} SKIP reasons printed for ${n_results} tests\n")
endif()
if(errors)
  message(FATAL_ERROR "python tests without their modules:\n${errors}")
endif()
message(STATUS "python tests without numpy/matplotlib: ${n_skipped} of ${n_results} Skipped with the reason")
