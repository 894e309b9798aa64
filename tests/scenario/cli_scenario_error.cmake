# cli_scenario_error.cmake -- igi-sim on a scenario it refuses: exit 2, the
# output directory as it was (a previous run's summary.json untouched,
# nothing added), and stderr either
#   starting "igi-sim: FILE:LINE: field 'F': " (a value the reader refuses:
#   -DLINE=n -DFIELD=f, run with --design none), or
#   exactly "igi-sim: FILE:EXPECT" (a value or flight the navigation filter's
#   igi_filter_config_check / nav_check / ins_check refuses:
#   -DEXPECT="LINE: KEY = VALUE: REASON (filter field FIELD)", run with --design A).
#   cmake -DEXE=igi-sim -DSCENARIO=file.yaml (-DLINE=n -DFIELD=f | -DEXPECT=...) -DWORK=dir -P this
foreach(_v EXE SCENARIO WORK)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "cli_scenario_error.cmake: -D${_v}= missing")
  endif()
endforeach()
if(DEFINED EXPECT)
  set(_design A)
elseif(DEFINED LINE AND DEFINED FIELD)
  set(_design none)
else()
  message(FATAL_ERROR "cli_scenario_error.cmake: -DEXPECT= or -DLINE= and -DFIELD= missing")
endif()
set(_out "${WORK}/out")
set(_old "previous run\n")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${_out}")
file(WRITE "${_out}/summary.json" "${_old}")
execute_process(
  COMMAND "${EXE}" --scenario "${SCENARIO}" --out "${_out}" --design ${_design} --quiet
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _stdout ERROR_VARIABLE _stderr)
if(NOT _rc STREQUAL "2")
  message(FATAL_ERROR "exit status ${_rc}, expected 2 (a scenario error); stderr: ${_stderr}")
endif()
if(DEFINED EXPECT)
  set(_want "igi-sim: ${SCENARIO}:${EXPECT}\n")
  if(NOT _stderr STREQUAL _want)
    message(FATAL_ERROR "stderr is not\n  ${_want}it reads\n  ${_stderr}")
  endif()
else()
  set(_prefix "igi-sim: ${SCENARIO}:${LINE}: field '${FIELD}': ")
  string(LENGTH "${_prefix}" _lp)
  string(SUBSTRING "${_stderr}" 0 ${_lp} _head)
  if(NOT _head STREQUAL _prefix)
    message(FATAL_ERROR "stderr does not start with\n  ${_prefix}\nit reads\n  ${_stderr}")
  endif()
endif()
file(GLOB _left LIST_DIRECTORIES true "${_out}/*" "${_out}/.*")
file(READ "${_out}/summary.json" _now)
if(NOT _left STREQUAL "${_out}/summary.json" OR NOT _now STREQUAL _old)
  message(FATAL_ERROR "the output directory changed: ${_left}")
endif()
message(STATUS "exit 2: ${_stderr}")
