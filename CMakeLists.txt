# igi -- integrated GPS / baro-altimeter / inertial navigation filter.
# See README.md and docs/build.md.
cmake_minimum_required(VERSION 3.20)
# The version's one home is firmware/include/igi/version.h.
include("${CMAKE_CURRENT_LIST_DIR}/firmware/cmake/IgiVersion.cmake")
project(igi VERSION ${IGI_VERSION} LANGUAGES C)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(IGI_FLOAT "Single-precision igi_real (-DIGI_USE_FLOAT) for everything" OFF)

# No fused multiply-add contraction: host and target must perform the same
# operations in the same order (bit-identical float results).
add_compile_options(-ffp-contract=off)
if(IGI_FLOAT)
  add_compile_definitions(IGI_USE_FLOAT)
endif()

# Python for tests that run tools (the repo's venv when `make setup` made it).
find_package(Python3 COMPONENTS Interpreter)
if(EXISTS "${PROJECT_SOURCE_DIR}/.venv/bin/python")
  set(_igi_py_auto "${PROJECT_SOURCE_DIR}/.venv/bin/python")
else()
  set(_igi_py_auto "${Python3_EXECUTABLE}")
endif()
set(IGI_PYTHON "${_igi_py_auto}" CACHE FILEPATH "Python interpreter for tests (.venv if present)")
if(IGI_PYTHON STREQUAL "" OR IGI_PYTHON STREQUAL "${IGI_PYTHON_AUTO}")
  # Not chosen by the user: follow .venv appearing after the first configure.
  set(IGI_PYTHON "${_igi_py_auto}" CACHE FILEPATH "Python interpreter for tests (.venv if present)" FORCE)
endif()
set(IGI_PYTHON_AUTO "${_igi_py_auto}" CACHE INTERNAL "")

include(IgiWarnings)
include(IgiUnity)
include(IgiTest)
enable_testing()

add_subdirectory(firmware)
# The filter input stream library (host and cross builds).
add_subdirectory(stream)
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(host_sim)
endif()
add_subdirectory(tests)
add_subdirectory(examples)
# The fuzz harnesses and their corpus replay (host only; docs/verification.md).
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(fuzz)
endif()
# Target replay harness: host replay and the qemu replay ELFs.
include(TargetReplay)

# Benchmarks (host only): every bench/*/ with a CMakeLists.txt.  After tests,
# because benches link test helper libraries (e.g. igi_ud_testlib).
if(NOT CMAKE_CROSSCOMPILING)
  file(GLOB _igi_bench_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/bench/*")
  list(SORT _igi_bench_dirs)
  foreach(_d IN LISTS _igi_bench_dirs)
    if(IS_DIRECTORY "${_d}" AND EXISTS "${_d}/CMakeLists.txt")
      add_subdirectory("${_d}")
    endif()
  endforeach()
endif()

igi_finalize_bench()

message(STATUS "igi: precision=${IGI_PRECISION} build=${CMAKE_BUILD_TYPE} python=${IGI_PYTHON}")
