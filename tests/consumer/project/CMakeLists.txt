# An integrator's project, outside the igi tree (tests/consumer): it gets
# igi::firmware either from the source tree (IGI_CONSUMER_MODE=subdirectory,
# IGI_FIRMWARE_DIR = igi's firmware/) or from an installed package
# (IGI_CONSUMER_MODE=package, CMAKE_PREFIX_PATH = the install prefix).
# Bare-metal (cross) builds add igi's target runtime from IGI_TARGET_RUNTIME_DIR
# (startup, semihosting, linker script) so that the program runs under qemu.
cmake_minimum_required(VERSION 3.20)
project(igi_consumer LANGUAGES C)

set(IGI_CONSUMER_MODE "package" CACHE STRING "subdirectory | package")
set(IGI_CONSUMER_EXPECT_REAL_BYTES 8 CACHE STRING "sizeof(igi_real) the build asks for")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(IGI_CONSUMER_MODE STREQUAL "subdirectory")
  add_subdirectory("${IGI_FIRMWARE_DIR}" igi-firmware)
elseif(IGI_CONSUMER_MODE STREQUAL "package")
  find_package(igi 0.6 CONFIG REQUIRED)
  message(STATUS "consumer: igi ${igi_VERSION} from ${igi_DIR} (float ${igi_FLOAT})")
else()
  message(FATAL_ERROR "IGI_CONSUMER_MODE must be subdirectory or package")
endif()

add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE igi::firmware)
target_compile_definitions(consumer PRIVATE
  IGI_CONSUMER_EXPECT_REAL_BYTES=${IGI_CONSUMER_EXPECT_REAL_BYTES})

if(CMAKE_CROSSCOMPILING AND IGI_TARGET_RUNTIME_DIR)
  target_sources(consumer PRIVATE "${IGI_TARGET_RUNTIME_DIR}/startup.c"
    "${IGI_TARGET_RUNTIME_DIR}/igi_semihost.c" "${IGI_TARGET_RUNTIME_DIR}/syscalls.c")
  target_include_directories(consumer PRIVATE "${IGI_TARGET_RUNTIME_DIR}")
  target_link_options(consumer PRIVATE "-T${IGI_TARGET_RUNTIME_DIR}/mps2.ld" -nostartfiles
    "LINKER:--gc-sections")
endif()
