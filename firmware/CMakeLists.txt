# firmware/ -- the navigation filter library igi_firmware (igi::firmware;
# every src/*.c) and, in the repository's cross build, the bare-metal test
# runtime (target/).
#
# A self-contained CMake project: the repository's top level adds it, an
# integrator may add it with add_subdirectory(), or build it alone
# (cmake -S firmware) and install it (cmake --install): the library, the
# public headers, igiConfig.cmake + igiConfigVersion.cmake + the exported
# target igi::firmware for find_package(igi CONFIG), and igi.pc for
# pkg-config (docs/build.md, "Using the library").
cmake_minimum_required(VERSION 3.20)
include("${CMAKE_CURRENT_LIST_DIR}/cmake/IgiVersion.cmake")
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(igi VERSION ${IGI_VERSION} LANGUAGES C)
  set(_igi_fw_top_level ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
else()
  set(_igi_fw_top_level OFF)
endif()
include("${CMAKE_CURRENT_LIST_DIR}/cmake/IgiStrictWarnings.cmake")
include(GNUInstallDirs)

# The build configuration; each one changes the structs' layout and so is a
# PUBLIC usage requirement (it travels to every consumer of the target, and
# igi_filter_init / igi_abi_check refuse a caller built otherwise).
option(IGI_FLOAT "Single-precision igi_real (-DIGI_USE_FLOAT) for everything" OFF)
set(IGI_MAX_STATES 20 CACHE STRING "Largest state dimension of the U-D kernels (20..64)")
# A cache made before design D's 20 states may hold 17 or 19: raise it (config.h
# refuses fewer than 20).
if(IGI_MAX_STATES LESS 20)
  message(STATUS "igi: IGI_MAX_STATES ${IGI_MAX_STATES} raised to 20 (design D)")
  set(IGI_MAX_STATES 20 CACHE STRING "Largest state dimension of the U-D kernels (20..64)" FORCE)
endif()
set(IGI_MAX_NOISE "" CACHE STRING "Largest number of process-noise inputs (1..64; empty: IGI_MAX_STATES)")
set(IGI_DESIGNS "ABCD" CACHE STRING "Designs compiled in (letters of A, B, C, D; igi/config.h)")
if(NOT IGI_DESIGNS MATCHES "^[ABCD]+$")
  message(FATAL_ERROR "IGI_DESIGNS: letters of A, B, C, D, not '${IGI_DESIGNS}'")
endif()
set(_igi_designs_mask 0)
foreach(_l A B C D)
  string(FIND "${IGI_DESIGNS}" "${_l}" _at)
  if(NOT _at EQUAL -1)
    string(FIND "ABCD" "${_l}" _bit)
    math(EXPR _igi_designs_mask "${_igi_designs_mask} | (1 << ${_bit})")
  endif()
endforeach()
option(IGI_INSTALL "Install rules for igi_firmware (headers, CMake package, igi.pc)"
       ${_igi_fw_top_level})
if(IGI_MAX_NOISE STREQUAL "")
  set(_igi_max_noise "${IGI_MAX_STATES}")
else()
  set(_igi_max_noise "${IGI_MAX_NOISE}")
endif()

file(GLOB IGI_FIRMWARE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.c")
add_library(igi_firmware STATIC ${IGI_FIRMWARE_SOURCES})
add_library(igi::firmware ALIAS igi_firmware)
set_target_properties(igi_firmware PROPERTIES
  EXPORT_NAME firmware
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_features(igi_firmware PUBLIC c_std_99)
target_include_directories(igi_firmware PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_definitions(igi_firmware PUBLIC
  $<$<BOOL:${IGI_FLOAT}>:IGI_USE_FLOAT>
  IGI_MAX_STATES=${IGI_MAX_STATES}
  IGI_MAX_NOISE=${_igi_max_noise}
  $<$<NOT:$<EQUAL:${_igi_designs_mask},15>>:IGI_DESIGNS=${_igi_designs_mask}>)
# No fused multiply-add contraction: host and target perform the same
# operations in the same order (bit-identical results), and a consumer that
# repeats the library's arithmetic (a reference, a replay) needs the same, so
# the flag travels (PUBLIC).  The library itself never reads errno: without it
# sqrt compiles to the FPU instruction on host and target (same IEEE result)
# and newlib's errno machinery (about 1 KiB of RAM on the M4F) is not linked;
# that is the library's own business, so it stays PRIVATE and the
# integrator's code keeps errno from libm.
target_compile_options(igi_firmware
  PUBLIC "$<$<C_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>"
  PRIVATE "$<$<C_COMPILER_ID:GNU,Clang,AppleClang>:-fno-math-errno>")
# The strict warning set is GCC's (and Clang's); as errors only in igi's own
# builds (IGI_WERROR, default on when igi is the top-level project), so a
# newer compiler's new warning cannot break an integrator's build.
if(CMAKE_PROJECT_NAME STREQUAL "igi")
  set(_igi_werror_default ON)
else()
  set(_igi_werror_default OFF)
endif()
option(IGI_WERROR "Warnings of the library's own sources are errors" ${_igi_werror_default})
set(_igi_fw_warnings ${IGI_STRICT_C_WARNINGS})
if(NOT IGI_WERROR)
  list(REMOVE_ITEM _igi_fw_warnings -Werror)
endif()
target_compile_options(igi_firmware PRIVATE
  "$<$<C_COMPILER_ID:GNU,Clang,AppleClang>:${_igi_fw_warnings}>")
target_link_libraries(igi_firmware PUBLIC m)
# Code that runs once (configuration, initialization) or once a cycle off
# the per-step and per-measurement path, and the input checks (a few
# instructions a step), are compiled for size: about 0.9 kB of the M4F's
# flight flash.  The results are the same (the same IEEE
# operations in the same order; no contraction).  Debug builds keep -O0.
set_source_files_properties(
  src/filter_config.c src/filter_init.c src/ud_factor.c src/status.c src/version.c
  src/filter_readout.c src/filter_feedback.c src/filter_check.c
  src/alt_a.c src/alt_b.c src/alt_c.c src/alt_d.c src/filter_baro.c
  PROPERTIES COMPILE_OPTIONS
  "$<$<AND:$<C_COMPILER_ID:GNU,Clang,AppleClang>,$<NOT:$<CONFIG:Debug>>>:-Os>")

if(IGI_INSTALL)
  include("${CMAKE_CURRENT_LIST_DIR}/cmake/IgiInstall.cmake")
endif()

# The bare-metal test runtime belongs to the repository's test harness
# (cmake/IgiTest.cmake), not to the library.
if(CMAKE_CROSSCOMPILING AND COMMAND igi_add_target_executable)
  add_subdirectory(target)
endif()
