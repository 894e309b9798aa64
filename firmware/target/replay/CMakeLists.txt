# firmware/target/replay -- the replay harness.
#
# Added by firmware/target/CMakeLists.txt in the cross build and by
# cmake/TargetReplay.cmake in host builds (once; see the guard below).
#
#   igi_replay        igi-replay[.elf]: replay_main.c (command line, setup,
#                     record loop), rp_call.c / rp_cycle.c / rp_report.c (one
#                     filter's calls, cycle records, summary; rp_design.h),
#                     rp_out.c / rp_text.c (buffered files, text), the platform
#                     layer (platform_semihost.c + insn_counter.c on the
#                     target, platform_host.c on the host), linked with the
#                     stream library (unpacking, conversion) and the unchanged
#                     igi_firmware of this build's precision.
#   igi_stream_pack   igi-stream-pack (host only): text stream -> packed binary
#                     (the stream library, stream/).
#   replay-run        custom target: run igi_replay on IGI_REPLAY_PACK into
#                     IGI_REPLAY_OUT (the target under qemu with -icount).
#   test_insn_counter (cross build) Unity suite: the instruction counter
#                     against loops of known length, under -icount shift=0.
get_property(_igi_replay_added GLOBAL PROPERTY IGI_REPLAY_ADDED)
if(_igi_replay_added)
  return()
endif()
set_property(GLOBAL PROPERTY IGI_REPLAY_ADDED ON)

if(IGI_PRESET)
  set(_igi_replay_tag "${IGI_PRESET}")
elseif(CMAKE_CROSSCOMPILING)
  set(_igi_replay_tag "target-${IGI_PRECISION}")
else()
  set(_igi_replay_tag "host-${IGI_PRECISION}")
endif()
set(IGI_REPLAY_PACK "${IGI_OUT_DIR}/target/f4_stream.bin" CACHE FILEPATH
    "Packed filter input stream the replay-run target feeds to igi-replay")
set(IGI_REPLAY_OUT "${IGI_OUT_DIR}/target/${_igi_replay_tag}" CACHE PATH
    "Directory igi-replay writes out_<D>.bin (and counts on the target) into")
set(IGI_REPLAY_ARGS "" CACHE STRING "Extra igi-replay arguments (e.g. --linearization legacy)")

add_executable(igi_replay replay_main.c rp_call.c rp_cycle.c rp_report.c rp_out.c rp_text.c)
target_include_directories(igi_replay PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(igi_replay PRIVATE igi_stream igi_firmware igi_strict)

if(CMAKE_CROSSCOMPILING)
  if(IGI_FLOAT)
    set(_plat "cortex-m-sp")
  else()
    set(_plat "cortex-m-dp")
  endif()
  if(IGI_QEMU_CPU)
    set(_plat "${IGI_QEMU_CPU}")
    if(IGI_FLOAT)
      string(APPEND _plat "f")
    endif()
  endif()
  target_sources(igi_replay PRIVATE platform_semihost.c insn_counter.c)
  target_compile_definitions(igi_replay PRIVATE RP_PLATFORM_NAME="${_plat}")
  target_link_libraries(igi_replay PRIVATE igi_target_runtime)
  set_target_properties(igi_replay PROPERTIES OUTPUT_NAME igi-replay SUFFIX ".elf")
  target_link_options(igi_replay PRIVATE "LINKER:-Map=$<TARGET_FILE:igi_replay>.map")
  set_property(TARGET igi_replay APPEND PROPERTY LINK_DEPENDS "${IGI_TARGET_LINKER_SCRIPT}")

  # Stack analysis input for tools/target_report.py: per-function frames
  # (.su) and call graphs (.ci) next to the library's objects.  Neither
  # option changes the generated code.
  target_compile_options(igi_firmware PRIVATE -fstack-usage -fcallgraph-info=su)

  set(IGI_QEMU_ICOUNT_CMD ${IGI_QEMU} -machine ${IGI_QEMU_MACHINE} -cpu ${IGI_QEMU_CPU}
      -nographic -monitor none -serial none -icount shift=0)
  separate_arguments(_extra UNIX_COMMAND "${IGI_REPLAY_ARGS}")
  set(_sh_args "arg=igi-replay,arg=--in,arg=${IGI_REPLAY_PACK},arg=--out,arg=${IGI_REPLAY_OUT}")
  foreach(_a IN LISTS _extra)
    string(APPEND _sh_args ",arg=${_a}")
  endforeach()
  add_custom_target(replay-run
    COMMAND ${CMAKE_COMMAND} -E make_directory "${IGI_REPLAY_OUT}"
    COMMAND ${IGI_QEMU_ICOUNT_CMD}
            -semihosting-config "enable=on,target=native,${_sh_args}"
            -kernel $<TARGET_FILE:igi_replay>
    DEPENDS igi_replay
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    USES_TERMINAL
    COMMENT "igi-replay under qemu (${IGI_QEMU_MACHINE}, -icount shift=0) -> ${IGI_REPLAY_OUT}")

  # The counter's own test: Unity API, run under -icount shift=0 (which
  # igi_add_unity_test's command does not pass), hence registered here.
  add_executable(test_insn_counter test_insn_counter.c insn_counter.c)
  target_include_directories(test_insn_counter PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(test_insn_counter PRIVATE igi_unity igi_strict igi_target_runtime)
  add_test(NAME test_insn_counter
    COMMAND ${IGI_QEMU_ICOUNT_CMD} -semihosting-config enable=on,target=native
            -kernel $<TARGET_FILE:test_insn_counter>
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set(_labels target ${IGI_PRECISION} replay)
  if(IGI_PRESET)
    list(APPEND _labels ${IGI_PRESET})
  endif()
  set_tests_properties(test_insn_counter PROPERTIES LABELS "${_labels}" TIMEOUT 120)
else()
  target_sources(igi_replay PRIVATE platform_host.c)
  set_target_properties(igi_replay PROPERTIES OUTPUT_NAME igi-replay)

  add_executable(igi_stream_pack igi_stream_pack.c)
  target_link_libraries(igi_stream_pack PRIVATE igi_stream igi_strict)
  set_target_properties(igi_stream_pack PROPERTIES OUTPUT_NAME igi-stream-pack)
  # its test is in tests/stream/

  separate_arguments(_extra UNIX_COMMAND "${IGI_REPLAY_ARGS}")
  add_custom_target(replay-run
    COMMAND ${CMAKE_COMMAND} -E make_directory "${IGI_REPLAY_OUT}"
    COMMAND $<TARGET_FILE:igi_replay> --in "${IGI_REPLAY_PACK}" --out "${IGI_REPLAY_OUT}" ${_extra}
    DEPENDS igi_replay
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    USES_TERMINAL
    COMMENT "igi-replay (host, ${IGI_PRECISION}) -> ${IGI_REPLAY_OUT}")
endif()
