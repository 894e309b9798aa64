# tests/abi -- the build signature (igi/version.h).  test_abi_match links
# igi_firmware and so is built like the library.  Each test_abi_mismatch_*
# is compiled with ONE configuration input changed against the library's
# (the other precision, IGI_MAX_STATES, IGI_MAX_NOISE) and links the
# library's archive file alone, without the target's usage requirements --
# an integrator's build that lost them.
# This directory's callers take their configuration from the target or from
# the definitions below, not from the top level's directory-wide one.
set_property(DIRECTORY PROPERTY COMPILE_DEFINITIONS "")

igi_add_unity_test(NAME test_abi_match SOURCES test_abi_match.c LIBS igi_firmware TARGET
                   LABELS abi)

if(IGI_MAX_NOISE STREQUAL "")
  set(_abi_noise "${IGI_MAX_STATES}")
else()
  set(_abi_noise "${IGI_MAX_NOISE}")
endif()
if(IGI_FLOAT)
  set(_abi_lib_real IGI_USE_FLOAT)
  set(_abi_other_real "")
else()
  set(_abi_lib_real "")
  set(_abi_other_real IGI_USE_FLOAT)
endif()
math(EXPR _abi_more_states "${IGI_MAX_STATES} + 7")
math(EXPR _abi_more_noise "${_abi_noise} + 3")

set(_abi_precision_defs ${_abi_other_real}
    IGI_MAX_STATES=${IGI_MAX_STATES} IGI_MAX_NOISE=${_abi_noise})
set(_abi_max_states_defs ${_abi_lib_real}
    IGI_MAX_STATES=${_abi_more_states} IGI_MAX_NOISE=${_abi_noise})
set(_abi_max_noise_defs ${_abi_lib_real}
    IGI_MAX_STATES=${IGI_MAX_STATES} IGI_MAX_NOISE=${_abi_more_noise})
foreach(_v precision max_states max_noise)
  set(_name test_abi_mismatch_${_v})
  igi_add_unity_test(NAME ${_name} SOURCES test_abi_mismatch.c TARGET LABELS abi
                     LIBS "$<TARGET_FILE:igi_firmware>" m
                     INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/firmware/include"
                     COMPILE_DEFINITIONS ${_abi_${_v}_defs})
  if(TARGET ${_name})
    add_dependencies(${_name} igi_firmware)
  endif()
endforeach()
