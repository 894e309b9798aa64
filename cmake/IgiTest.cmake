# IgiTest.cmake -- registering Unity-API test suites and benchmarks.
#
# igi_add_unity_test(NAME <name> SOURCES <files...> [LIBS <libs...>] [TARGET]
#                    [LABELS <labels...>] [WORKING_DIRECTORY <dir>]
#                    [TIMEOUT <seconds>] [INCLUDE_DIRECTORIES <dirs...>]
#                    [COMPILE_DEFINITIONS <defs...>])
#   Builds executable <name> from SOURCES linked with LIBS and Unity, compiled
#   with the strict warning set, and registers it as CTest test <name>.
#   On the host: always.  In the arm cross build: only when TARGET is given;
#   the test then runs the ELF under qemu-system-arm with semihosting and the
#   suite's exit status comes back through SYS_EXIT_EXTENDED.
#   Defaults: WORKING_DIRECTORY = repository root (so a test, and a target
#   test opening files through semihosting, can use repo-relative paths; the
#   macro IGI_SOURCE_DIR "<repo root>" is also defined); TIMEOUT 300 s.
#   Labels added automatically: host|target, double|float, and IGI_PRESET.
#   In the cross build a suite without TARGET creates no target at all: use
#   INCLUDE_DIRECTORIES / COMPILE_DEFINITIONS (or guard with
#   if(TARGET <name>)) rather than target_*() calls after this function.
#
# igi_add_python_test(NAME <name> MODULES <modules...> COMMAND <command...>
#                     [LABELS <labels...>] [WORKING_DIRECTORY <dir>]
#                     [TIMEOUT <seconds>] [ENVIRONMENT <VAR=value...>])
#   Host only.  Registers a test that needs Python modules beyond the standard
#   library (e.g. numpy): cmake/igi_need_modules.py, run by IGI_PYTHON, imports
#   MODULES and runs COMMAND (which names ${IGI_PYTHON} itself where it runs
#   Python); when a module is missing the test prints the reason and is
#   reported Skipped (SKIP_RETURN_CODE 77), never failed.  Labels added: host,
#   double|float, python, pymodules, IGI_PRESET.  No IGI_PYTHON: not
#   registered (said at configure time).  Default WORKING_DIRECTORY: the
#   repository root; TIMEOUT 300 s.
#
# igi_test_command(<out-var> <exe-target>)
#   The command list that runs an executable target as a test (host: the
#   file itself; cross: qemu ... -kernel file) -- for driver tests.
#
# igi_add_target_executable(NAME <name> SOURCES <files...> [LIBS <libs...>])
#   Cross build only (no-op on the host): a bare-metal program linked with
#   the target runtime (startup, linker script, semihosting), e.g. a replay
#   harness.  Run it with the command from igi_test_command(<var> <name>).
#
# igi_add_bench(NAME <name> SOURCES <files...> [LIBS <libs...>])
#   Builds a benchmark executable (host only; not a CTest test).  The custom
#   target `bench` builds and runs every registered benchmark as
#       <exe> <IGI_OUT_DIR>/<name>.<double|float>.json
#   from the repository root; the benchmark writes that JSON fragment (its
#   keys should carry the precision suffix, e.g. bierman_ns_double) and
#   prints its table.  `make bench` runs the double and float presets and
#   merges the fragments into build/out/<name>.json (cmake/IgiBenchMerge.cmake).

set(IGI_PRESET "" CACHE STRING "Name of the configure preset (added as a test label)")
set(IGI_OUT_DIR "${PROJECT_SOURCE_DIR}/build/out" CACHE PATH "Where benchmarks and tools write results")

if(IGI_FLOAT)
  set(IGI_PRECISION float)
else()
  set(IGI_PRECISION double)
endif()

function(igi_test_command out_var exe_target)
  if(CMAKE_CROSSCOMPILING)
    set(_cmd ${IGI_QEMU} -machine ${IGI_QEMU_MACHINE} -cpu ${IGI_QEMU_CPU}
             -nographic -monitor none -serial none
             -semihosting-config enable=on,target=native
             -kernel $<TARGET_FILE:${exe_target}>)
  else()
    set(_cmd $<TARGET_FILE:${exe_target}>)
  endif()
  set(${out_var} ${_cmd} PARENT_SCOPE)
endfunction()

function(igi_add_unity_test)
  cmake_parse_arguments(T "TARGET" "NAME;WORKING_DIRECTORY;TIMEOUT"
    "SOURCES;LIBS;LABELS;INCLUDE_DIRECTORIES;COMPILE_DEFINITIONS" ${ARGN})
  if(NOT T_NAME OR NOT T_SOURCES)
    message(FATAL_ERROR "igi_add_unity_test: NAME and SOURCES are required")
  endif()
  if(T_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "igi_add_unity_test(${T_NAME}): unknown arguments ${T_UNPARSED_ARGUMENTS}")
  endif()
  if(CMAKE_CROSSCOMPILING AND NOT T_TARGET)
    return()
  endif()
  if(NOT T_WORKING_DIRECTORY)
    set(T_WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()

  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} igi_unity igi_strict)
  target_compile_definitions(${T_NAME} PRIVATE IGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ${T_COMPILE_DEFINITIONS})
  if(T_INCLUDE_DIRECTORIES)
    target_include_directories(${T_NAME} PRIVATE ${T_INCLUDE_DIRECTORIES})
  endif()
  if(CMAKE_CROSSCOMPILING)
    target_link_libraries(${T_NAME} PRIVATE igi_target_runtime)
    target_link_options(${T_NAME} PRIVATE "LINKER:-Map=$<TARGET_FILE:${T_NAME}>.map")
    set_property(TARGET ${T_NAME} APPEND PROPERTY LINK_DEPENDS "${IGI_TARGET_LINKER_SCRIPT}")
    set(_where target)
  else()
    set(_where host)
  endif()
  igi_test_command(_cmd ${T_NAME})
  add_test(NAME ${T_NAME} COMMAND ${_cmd} WORKING_DIRECTORY "${T_WORKING_DIRECTORY}")
  set(_labels ${_where} ${IGI_PRECISION} ${T_LABELS})
  if(IGI_PRESET)
    list(APPEND _labels ${IGI_PRESET})
  endif()
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${_labels}" TIMEOUT ${T_TIMEOUT})
endfunction()

set(IGI_SKIP_RETURN_CODE 77)

# Test environment that makes this machine compute like another x86-64 CPU, for
# the golden regeneration checks (*_other_cpu): glibc's non-FMA, non-AVX code,
# OpenBLAS's Sandybridge kernel, numpy's SIMD dispatch off.  Elsewhere empty
# (the checks then repeat the plain regeneration).
set(IGI_OTHER_CPU_ENV "")
if(CMAKE_HOST_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(IGI_OTHER_CPU_ENV
    "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX,-AVX512F"
    "OPENBLAS_CORETYPE=Sandybridge"
    "NPY_DISABLE_CPU_FEATURES=AVX2,FMA3,AVX512F")
endif()

function(igi_add_python_test)
  cmake_parse_arguments(P "" "NAME;WORKING_DIRECTORY;TIMEOUT"
    "MODULES;COMMAND;LABELS;ENVIRONMENT" ${ARGN})
  if(NOT P_NAME OR NOT P_MODULES OR NOT P_COMMAND)
    message(FATAL_ERROR "igi_add_python_test: NAME, MODULES and COMMAND are required")
  endif()
  if(P_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "igi_add_python_test(${P_NAME}): unknown arguments ${P_UNPARSED_ARGUMENTS}")
  endif()
  if(CMAKE_CROSSCOMPILING)
    return()
  endif()
  if(NOT IGI_PYTHON)
    message(STATUS "igi: no Python 3 found: test ${P_NAME} not registered")
    return()
  endif()
  if(NOT P_WORKING_DIRECTORY)
    set(P_WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  endif()
  if(NOT P_TIMEOUT)
    set(P_TIMEOUT 300)
  endif()
  string(REPLACE ";" "," _mods "${P_MODULES}")
  add_test(NAME ${P_NAME}
    COMMAND ${IGI_PYTHON} "${PROJECT_SOURCE_DIR}/cmake/igi_need_modules.py" ${_mods} -- ${P_COMMAND}
    WORKING_DIRECTORY "${P_WORKING_DIRECTORY}")
  set(_labels host ${IGI_PRECISION} python pymodules ${P_LABELS})
  if(IGI_PRESET)
    list(APPEND _labels ${IGI_PRESET})
  endif()
  set_tests_properties(${P_NAME} PROPERTIES LABELS "${_labels}" TIMEOUT ${P_TIMEOUT}
                       SKIP_RETURN_CODE ${IGI_SKIP_RETURN_CODE})
  if(P_ENVIRONMENT)
    set_tests_properties(${P_NAME} PROPERTIES ENVIRONMENT "${P_ENVIRONMENT}")
  endif()
endfunction()

function(igi_add_target_executable)
  cmake_parse_arguments(X "" "NAME" "SOURCES;LIBS" ${ARGN})
  if(NOT X_NAME OR NOT X_SOURCES)
    message(FATAL_ERROR "igi_add_target_executable: NAME and SOURCES are required")
  endif()
  if(NOT CMAKE_CROSSCOMPILING)
    return()
  endif()
  add_executable(${X_NAME} ${X_SOURCES})
  target_link_libraries(${X_NAME} PRIVATE ${X_LIBS} igi_target_runtime igi_strict)
  target_compile_definitions(${X_NAME} PRIVATE IGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${X_NAME} PRIVATE "LINKER:-Map=$<TARGET_FILE:${X_NAME}>.map")
  set_property(TARGET ${X_NAME} APPEND PROPERTY LINK_DEPENDS "${IGI_TARGET_LINKER_SCRIPT}")
endfunction()

function(igi_add_bench)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  if(NOT B_NAME OR NOT B_SOURCES)
    message(FATAL_ERROR "igi_add_bench: NAME and SOURCES are required")
  endif()
  if(CMAKE_CROSSCOMPILING)
    return()
  endif()
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} igi_strict)
  target_compile_definitions(${B_NAME} PRIVATE IGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_property(GLOBAL APPEND PROPERTY IGI_BENCHES ${B_NAME})
endfunction()

# Called once at the end of the top-level CMakeLists.txt.
function(igi_finalize_bench)
  get_property(_benches GLOBAL PROPERTY IGI_BENCHES)
  set(_cmds)
  foreach(_b IN LISTS _benches)
    list(APPEND _cmds COMMAND $<TARGET_FILE:${_b}> "${IGI_OUT_DIR}/${_b}.${IGI_PRECISION}.json")
  endforeach()
  if(NOT _benches)
    set(_cmds COMMAND ${CMAKE_COMMAND} -E echo "igi: no benchmarks registered yet (igi_add_bench)")
  endif()
  add_custom_target(bench
    COMMAND ${CMAKE_COMMAND} -E make_directory "${IGI_OUT_DIR}"
    ${_cmds}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    USES_TERMINAL VERBATIM
    COMMENT "Running benchmarks (${IGI_PRECISION})")
  if(_benches)
    add_dependencies(bench ${_benches})
  endif()
endfunction()
