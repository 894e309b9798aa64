# IgiUnity.cmake -- resolve the Unity test framework, in this order:
#   1. -DUNITY_ROOT=<Unity source tree or release>: build <root>/src/unity.c;
#   2. find_package(unity CONFIG): the installed target unity::framework;
#   3. the in-tree subset in tests/unity/ (see tests/unity/unity.h).
# The result is the INTERFACE target igi_unity that every test links.
#
# UNITY_INCLUDE_DOUBLE is defined for every test (and for unity.c where we
# build it): Unity's double assertions are disabled by default and would fail
# at run time with "Unity Double Precision Disabled".  A prebuilt
# unity::framework must itself have been built with UNITY_INCLUDE_DOUBLE.
#
# In the cross build Unity's output is routed to semihosting through
# UNITY_OUTPUT_CHAR / UNITY_OUTPUT_FLUSH, set in firmware/target/unity_config.h
# (UNITY_INCLUDE_CONFIG_H, Unity's own mechanism).
set(UNITY_ROOT "" CACHE PATH "Unity source tree to build the tests against (optional)")

set(_igi_unity_defs UNITY_INCLUDE_DOUBLE)
set(_igi_unity_incs "")
if(CMAKE_CROSSCOMPILING)
  # Function-like macros cannot go on the command line portably: Unity reads
  # them from unity_config.h when UNITY_INCLUDE_CONFIG_H is defined.
  list(APPEND _igi_unity_defs UNITY_INCLUDE_CONFIG_H)
  set(_igi_unity_incs "${PROJECT_SOURCE_DIR}/firmware/target")
endif()

add_library(igi_unity INTERFACE)
if(UNITY_ROOT)
  if(NOT EXISTS "${UNITY_ROOT}/src/unity.c")
    message(FATAL_ERROR "UNITY_ROOT=${UNITY_ROOT} has no src/unity.c")
  endif()
  add_library(igi_unity_impl STATIC "${UNITY_ROOT}/src/unity.c")
  # SYSTEM: Unity's own headers need not pass igi's strict warning set.
  target_include_directories(igi_unity_impl SYSTEM PUBLIC "${UNITY_ROOT}/src")
  target_compile_definitions(igi_unity_impl PUBLIC ${_igi_unity_defs})
  target_include_directories(igi_unity_impl PUBLIC ${_igi_unity_incs})
  target_link_libraries(igi_unity INTERFACE igi_unity_impl)
  set(IGI_UNITY_SOURCE "UNITY_ROOT ${UNITY_ROOT}")
else()
  find_package(unity CONFIG QUIET)
  if(TARGET unity::framework)
    target_link_libraries(igi_unity INTERFACE unity::framework)
    target_compile_definitions(igi_unity INTERFACE ${_igi_unity_defs})
    target_include_directories(igi_unity INTERFACE ${_igi_unity_incs})
    set(IGI_UNITY_SOURCE "find_package(unity) ${unity_DIR}")
  else()
    add_library(igi_unity_impl STATIC "${PROJECT_SOURCE_DIR}/tests/unity/unity.c")
    target_include_directories(igi_unity_impl PUBLIC "${PROJECT_SOURCE_DIR}/tests/unity")
    target_compile_definitions(igi_unity_impl PUBLIC ${_igi_unity_defs})
    target_include_directories(igi_unity_impl PUBLIC ${_igi_unity_incs})
    target_link_libraries(igi_unity_impl PRIVATE igi_strict)
    target_link_libraries(igi_unity INTERFACE igi_unity_impl)
    set(IGI_UNITY_SOURCE "in-tree subset (tests/unity)")
    set(IGI_UNITY_IN_TREE ON)
  endif()
endif()
set(IGI_UNITY_SOURCE "${IGI_UNITY_SOURCE}" CACHE INTERNAL "The Unity the tests are built with")
message(STATUS "igi: Unity = ${IGI_UNITY_SOURCE}")
