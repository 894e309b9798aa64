# examples/ -- programs an integrator can start from (docs/integration.md).
#
# minimal_integration.c: a simulated flight with a 50-Hz INS and 1-Hz raw
# GPS around the design-A filter.  Built for the host and, in the cross
# presets, linked with the bare-metal runtime (firmware/target) and run
# under qemu.  Tests (check_example.cmake runs the program, checks its exit
# status and the final horizontal position error it prints against the
# bound):
#   example_minimal_integration          the aided flight: exit 0, error <= bound
#   example_minimal_integration_unaided  the same flight without GPS
#                                        (EX_AIDED=0): exit 1 and the error
#                                        above the bound, so the check can fail
set(_ex_check "${CMAKE_CURRENT_SOURCE_DIR}/check_example.cmake")
set(_ex_bound_hpos_ft 15)

function(_igi_example name)
  cmake_parse_arguments(E "" "EXPECT" "DEFINES" ${ARGN})
  if(CMAKE_CROSSCOMPILING)
    igi_add_target_executable(NAME ${name} SOURCES minimal_integration.c LIBS igi_firmware m)
    set(_where target)
  else()
    add_executable(${name} minimal_integration.c)
    target_link_libraries(${name} PRIVATE igi_firmware igi_strict m)
    set(_where host)
  endif()
  if(E_DEFINES)
    target_compile_definitions(${name} PRIVATE ${E_DEFINES})
  endif()
  igi_test_command(_cmd ${name})
  list(JOIN _cmd "|" _cmd_arg)
  add_test(NAME example_${name}
    COMMAND ${CMAKE_COMMAND} "-DCMD=${_cmd_arg}" -DEXPECT=${E_EXPECT}
            -DBOUND_HPOS_FT=${_ex_bound_hpos_ft} -P "${_ex_check}"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set(_labels example ${_where} ${IGI_PRECISION})
  if(IGI_PRESET)
    list(APPEND _labels ${IGI_PRESET})
  endif()
  set_tests_properties(example_${name} PROPERTIES LABELS "${_labels}" TIMEOUT 300)
endfunction()

_igi_example(minimal_integration EXPECT pass)
_igi_example(minimal_integration_unaided EXPECT fail DEFINES EX_AIDED=0)
