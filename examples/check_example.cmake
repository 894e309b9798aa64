# check_example.cmake -- run an example and check its verdict and its figure.
#   -DCMD=<command, '|'-separated>   the program (host) or qemu command line
#   -DEXPECT=pass|fail               pass: exit 0 and the final horizontal
#                                    position error <= BOUND_HPOS_FT; fail:
#                                    exit 1 and the error above it
#   -DBOUND_HPOS_FT=<ft>             the bound, given here independently of
#                                    the program's own
string(REPLACE "|" ";" _cmd "${CMD}")
execute_process(COMMAND ${_cmd} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
# qemu's semihosting console goes to stderr when stdout is a pipe: read both.
set(_all "${_out}${_err}")
message("${_all}")
string(REGEX MATCH "final horizontal position error: ([0-9]+\\.[0-9]+) ft" _m "${_all}")
if(NOT _m)
  message(FATAL_ERROR "check_example: no 'final horizontal position error' line (exit ${_rc})")
endif()
set(_hpos "${CMAKE_MATCH_1}")
if(EXPECT STREQUAL "pass")
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "check_example: exit status ${_rc}, expected 0")
  endif()
  if(NOT _hpos LESS_EQUAL BOUND_HPOS_FT)
    message(FATAL_ERROR "check_example: horizontal error ${_hpos} ft above ${BOUND_HPOS_FT} ft")
  endif()
elseif(EXPECT STREQUAL "fail")
  if(NOT _rc EQUAL 1)
    message(FATAL_ERROR "check_example: exit status ${_rc}, expected 1 (bound exceeded)")
  endif()
  if(NOT _hpos GREATER BOUND_HPOS_FT)
    message(FATAL_ERROR "check_example: horizontal error ${_hpos} ft not above ${BOUND_HPOS_FT} ft")
  endif()
else()
  message(FATAL_ERROR "check_example: EXPECT must be pass or fail, not '${EXPECT}'")
endif()
message("check_example: ${EXPECT} as expected, horizontal error ${_hpos} ft (bound ${BOUND_HPOS_FT} ft)")
