# run_consumer.cmake -- one consumer-test step (tests/consumer/CMakeLists.txt):
#   cmake -DSTEP=install|subdirectory|package|pkgconfig -DSRC=<igi repo>
#         -DWORK=<dir of this step> [-DPREFIX=<install prefix>]
#         -DGENERATOR=... -DBUILD_TYPE=... -DIGI_FLOAT=ON|OFF
#         [-DTOOLCHAIN=<file>] [-DC_COMPILER=<cc>] [-DC_FLAGS=...] [-DLINK_FLAGS=...]
#         [-DRUNTIME_DIR=<firmware/target>] [-DRUN_PREFIX=a|b|c]
#         -P run_consumer.cmake
# install: builds firmware/ as its own top-level project and installs it to
# PREFIX.  subdirectory / package: configures, builds and runs
# tests/consumer/project with igi::firmware from add_subdirectory / from
# find_package(igi CONFIG) in PREFIX.  pkgconfig: compiles the same program
# with the compiler and `pkg-config --cflags --libs igi` alone, and runs it.
# Each build must have the flags the results depend on (-ffp-contract=off,
# and not -fno-math-errno) and, for float, -DIGI_USE_FLOAT, all from the library.
cmake_minimum_required(VERSION 3.20)

foreach(_v STEP SRC WORK GENERATOR)
  if(NOT DEFINED ${_v} OR "${${_v}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: -D${_v}= is required")
  endif()
endforeach()
if(IGI_FLOAT)
  set(_real_bytes 4)
else()
  set(_real_bytes 8)
endif()
string(REPLACE "|" ";" _run_prefix "${RUN_PREFIX}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    string(REPLACE ";" " " _cmd "${ARGN}")
    message(FATAL_ERROR "consumer ${STEP}: failed (${_rc}): ${_cmd}")
  endif()
endfunction()

# The configure arguments every CMake build of this step shares.
set(_common -G "${GENERATOR}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DIGI_FLOAT=${IGI_FLOAT}"
            "-DCMAKE_C_FLAGS=${C_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}")
if(TOOLCHAIN)
  list(APPEND _common "-DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN}")
elseif(C_COMPILER)
  list(APPEND _common "-DCMAKE_C_COMPILER=${C_COMPILER}")
endif()

# The consumer's compile command must carry the library's usage requirements.
function(check_flags text what)
  set(_need -ffp-contract=off)
  if(IGI_FLOAT)
    list(APPEND _need -DIGI_USE_FLOAT)
  endif()
  foreach(_f IN LISTS _need)
    string(FIND "${text}" "${_f}" _at)
    if(_at EQUAL -1)
      message(FATAL_ERROR "consumer ${STEP}: ${what} lacks ${_f}: ${text}")
    endif()
  endforeach()
  # The library's own -fno-math-errno is PRIVATE: the consumer keeps errno.
  string(FIND "${text}" "-fno-math-errno" _at)
  if(NOT _at EQUAL -1)
    message(FATAL_ERROR "consumer ${STEP}: ${what} got the library's private -fno-math-errno: ${text}")
  endif()
endfunction()

function(check_compile_commands dir)
  file(READ "${dir}/compile_commands.json" _json)
  string(JSON _n LENGTH "${_json}")
  math(EXPR _last "${_n} - 1")
  foreach(_i RANGE ${_last})
    string(JSON _file GET "${_json}" ${_i} file)
    if(_file MATCHES "consumer\\.c$")
      string(JSON _cmd GET "${_json}" ${_i} command)
      check_flags("${_cmd}" "the compile command of consumer.c")
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "consumer ${STEP}: consumer.c not in ${dir}/compile_commands.json")
endfunction()

function(run_consumer exe)
  run(${_run_prefix} "${exe}")
endfunction()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_project "${SRC}/tests/consumer/project")
set(_runtime_arg "")
if(RUNTIME_DIR)
  set(_runtime_arg "-DIGI_TARGET_RUNTIME_DIR=${RUNTIME_DIR}")
endif()

if(STEP STREQUAL "install")
  run(${CMAKE_COMMAND} -S "${SRC}/firmware" -B "${WORK}/build" ${_common})
  run(${CMAKE_COMMAND} --build "${WORK}/build" -j2)
  run(${CMAKE_COMMAND} --install "${WORK}/build" --prefix "${PREFIX}")
  foreach(_f include/igi/filter.h include/igi/version.h lib/cmake/igi/igiConfig.cmake
             lib/cmake/igi/igiConfigVersion.cmake lib/cmake/igi/igiTargets.cmake
             lib/pkgconfig/igi.pc)
    if(NOT EXISTS "${PREFIX}/${_f}")
      message(FATAL_ERROR "consumer install: ${PREFIX}/${_f} not installed")
    endif()
  endforeach()
elseif(STEP STREQUAL "subdirectory" OR STEP STREQUAL "package")
  set(_args ${_common} -DIGI_CONSUMER_MODE=${STEP}
      -DIGI_CONSUMER_EXPECT_REAL_BYTES=${_real_bytes} ${_runtime_arg})
  if(STEP STREQUAL "subdirectory")
    list(APPEND _args "-DIGI_FIRMWARE_DIR=${SRC}/firmware")
  else()
    list(APPEND _args "-DCMAKE_PREFIX_PATH=${PREFIX}")
  endif()
  run(${CMAKE_COMMAND} -S "${_project}" -B "${WORK}/build" ${_args})
  run(${CMAKE_COMMAND} --build "${WORK}/build" -j2)
  check_compile_commands("${WORK}/build")
  run_consumer("${WORK}/build/consumer")
elseif(STEP STREQUAL "pkgconfig")
  find_program(_pkgconfig pkg-config)
  if(NOT _pkgconfig)
    message("SKIP: pkg-config not found (apt-get install pkg-config)")
    cmake_language(EXIT 77)
  endif()
  set(ENV{PKG_CONFIG_PATH} "${PREFIX}/lib/pkgconfig")
  execute_process(COMMAND "${_pkgconfig}" --cflags igi OUTPUT_VARIABLE _cflags
                  RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND "${_pkgconfig}" --libs igi OUTPUT_VARIABLE _libs
                  RESULT_VARIABLE _rc2 OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _rc EQUAL 0 OR NOT _rc2 EQUAL 0)
    message(FATAL_ERROR "consumer pkgconfig: pkg-config --cflags/--libs igi failed")
  endif()
  check_flags("${_cflags}" "pkg-config --cflags igi")
  separate_arguments(_cflags_l UNIX_COMMAND "${_cflags}")
  separate_arguments(_libs_l UNIX_COMMAND "${_libs}")
  separate_arguments(_cc_flags UNIX_COMMAND "${C_FLAGS}")
  separate_arguments(_ld_flags UNIX_COMMAND "${LINK_FLAGS}")
  set(_srcs "${_project}/consumer.c")
  set(_extra "")
  if(RUNTIME_DIR)
    list(APPEND _srcs "${RUNTIME_DIR}/startup.c" "${RUNTIME_DIR}/igi_semihost.c"
         "${RUNTIME_DIR}/syscalls.c")
    set(_extra "-I${RUNTIME_DIR}" "-T${RUNTIME_DIR}/mps2.ld" -nostartfiles
        "-Wl,--gc-sections")
  endif()
  run("${C_COMPILER}" -std=c99 ${_cc_flags} ${_cflags_l}
      -DIGI_CONSUMER_EXPECT_REAL_BYTES=${_real_bytes} ${_srcs} ${_extra}
      -o "${WORK}/consumer" ${_ld_flags} ${_libs_l})
  run_consumer("${WORK}/consumer")
else()
  message(FATAL_ERROR "run_consumer.cmake: unknown STEP ${STEP}")
endif()
