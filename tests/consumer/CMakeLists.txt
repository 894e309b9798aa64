# tests/consumer -- the library used from outside the tree, the three ways an
# integrator can (docs/build.md, "Using the library"): a tiny project of its
# own (project/) with igi::firmware from add_subdirectory(firmware), the
# same project with find_package(igi CONFIG) after `cmake --install` of
# firmware/ built alone to a prefix under this build tree, and a plain
# compiler command with `pkg-config --cflags --libs igi`.  Each builds with
# this tree's compiler, flags and precision (a cross tree: its toolchain
# file, the program linked with the target runtime and run under qemu) and
# runs the program, which checks the version, the build signature, the
# U-D kernels and one second of flight through the filter API (default and
# checked configuration, init, 100-Hz INS steps, time update, raw
# pseudo-range and range rate, feedback, estimate).  The install step is a
# CTest fixture of the two that need it.
set(_c_work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(_c_prefix "${_c_work}/install/prefix")
set(_c_args -DSRC=${PROJECT_SOURCE_DIR} -DGENERATOR=${CMAKE_GENERATOR}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DIGI_FLOAT=${IGI_FLOAT} -DPREFIX=${_c_prefix}
    -DC_FLAGS=${CMAKE_C_FLAGS} -DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}
    -DC_COMPILER=${CMAKE_C_COMPILER})
if(CMAKE_CROSSCOMPILING)
  if(NOT IGI_QEMU)
    message(STATUS "igi: consumer tests not registered: no qemu-system-arm to run them")
    return()
  endif()
  list(APPEND _c_args -DTOOLCHAIN=${CMAKE_TOOLCHAIN_FILE}
       -DRUNTIME_DIR=${PROJECT_SOURCE_DIR}/firmware/target
       "-DRUN_PREFIX=${IGI_QEMU}|-machine|${IGI_QEMU_MACHINE}|-cpu|${IGI_QEMU_CPU}|-nographic|-monitor|none|-serial|none|-semihosting-config|enable=on,target=native|-kernel")
  set(_c_where target)
else()
  set(_c_where host)
endif()
set(_c_labels consumer ${_c_where} ${IGI_PRECISION})
if(IGI_PRESET)
  list(APPEND _c_labels ${IGI_PRESET})
endif()

foreach(_step install subdirectory package pkgconfig)
  add_test(NAME consumer_${_step}
           COMMAND ${CMAKE_COMMAND} ${_c_args} -DSTEP=${_step} -DWORK=${_c_work}/${_step}
                   -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake")
  set_tests_properties(consumer_${_step} PROPERTIES LABELS "${_c_labels}" TIMEOUT 600)
endforeach()
set_tests_properties(consumer_install PROPERTIES FIXTURES_SETUP igi_consumer_install)
set_tests_properties(consumer_package consumer_pkgconfig PROPERTIES
  FIXTURES_REQUIRED igi_consumer_install SKIP_RETURN_CODE 77)
