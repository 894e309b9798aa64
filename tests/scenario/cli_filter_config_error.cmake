# cli_filter_config_error.cmake -- igi-sim on a scenario whose value the
# navigation filter refuses (igi_filter_config_check, or a flight refused by
# igi_filter_nav_check / igi_filter_ins_check): exit 2, stderr exactly
# "igi-sim: FILE:EXPECT" (e.g. "LINE: KEY = VALUE: REASON (filter field FIELD)"), the output
# directory as it was (a previous run's summary.json untouched, nothing added).
#   cmake -DEXE=igi-sim -DSCENARIO=file.yaml -DEXPECT="LINE: KEY = ...)" -DWORK=dir -P this
foreach(_v EXE SCENARIO EXPECT WORK)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "cli_filter_config_error.cmake: -D${_v}= missing")
  endif()
endforeach()
set(_out "${WORK}/out")
set(_old "previous run\n")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${_out}")
file(WRITE "${_out}/summary.json" "${_old}")
execute_process(
  COMMAND "${EXE}" --scenario "${SCENARIO}" --out "${_out}" --design A --quiet
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _stdout ERROR_VARIABLE _stderr)
set(_want "igi-sim: ${SCENARIO}:${EXPECT}\n")
if(NOT _rc STREQUAL "2")
  message(FATAL_ERROR "exit status ${_rc}, expected 2 (a scenario error); stderr: ${_stderr}")
endif()
if(NOT _stderr STREQUAL _want)
  message(FATAL_ERROR "stderr is not\n  ${_want}it reads\n  ${_stderr}")
endif()
file(GLOB _left LIST_DIRECTORIES true "${_out}/*" "${_out}/.*")
file(READ "${_out}/summary.json" _now)
if(NOT _left STREQUAL "${_out}/summary.json" OR NOT _now STREQUAL _old)
  message(FATAL_ERROR "the output directory changed: ${_left}")
endif()
message(STATUS "exit 2: ${_stderr}")
