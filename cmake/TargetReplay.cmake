# TargetReplay.cmake -- the target replay harness in every preset.
#
#   include(TargetReplay)      in the top-level CMakeLists.txt, after
#                              add_subdirectory(firmware) (it needs the
#                              igi_firmware target; CMake does not allow the
#                              subdirectory to be added by a deferred call)
#
# Cross presets (arm-m4f, arm-m7): firmware/target/CMakeLists.txt already
# adds firmware/target/replay/ (the replay ELF igi-replay.elf, the
# instruction counter's test, the `replay-run` target running qemu with
# -icount shift=0).  Host presets: this file adds the same directory, which
# builds the host igi-replay from the very same replay_main.c, the packer
# igi-stream-pack, and a `replay-run` target.  The directory guards itself
# against being added twice.
#
# Cache variables (firmware/target/replay/CMakeLists.txt):
#   IGI_REPLAY_PACK  packed stream to replay (default build/out/target/f4_stream.bin)
#   IGI_REPLAY_OUT   output directory (default build/out/target/<preset>)
#   IGI_REPLAY_ARGS  extra igi-replay arguments
function(_igi_target_replay_setup)
  get_property(_added GLOBAL PROPERTY IGI_REPLAY_ADDED)
  if(NOT _added)
    add_subdirectory("${PROJECT_SOURCE_DIR}/firmware/target/replay"
                     "${PROJECT_BINARY_DIR}/firmware/target/replay")
  endif()
endfunction()

if(NOT TARGET igi_firmware)
  message(FATAL_ERROR "include(TargetReplay) must come after add_subdirectory(firmware)")
endif()
_igi_target_replay_setup()
