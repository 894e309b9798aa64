# arm-none-eabi-common.cmake -- shared part of the bare-metal toolchain files.
# The including file sets IGI_ARCH_FLAGS, IGI_QEMU_MACHINE and IGI_QEMU_CPU.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

find_program(IGI_ARM_GCC arm-none-eabi-gcc REQUIRED)
set(CMAKE_C_COMPILER "${IGI_ARM_GCC}")
# No OS to run a test program on during configuration checks.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Sections per function/object so that --gc-sections (runtime link options,
# firmware/target/CMakeLists.txt) drops what a test does not use.
set(CMAKE_C_FLAGS_INIT "${IGI_ARCH_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${IGI_ARCH_FLAGS}")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

find_program(IGI_QEMU qemu-system-arm)
set(IGI_QEMU_MACHINE "${IGI_QEMU_MACHINE}" CACHE STRING "qemu -machine for target tests")
set(IGI_QEMU_CPU "${IGI_QEMU_CPU}" CACHE STRING "qemu -cpu for target tests")
find_program(IGI_ARM_SIZE arm-none-eabi-size)
find_program(IGI_ARM_NM arm-none-eabi-nm)
find_program(IGI_ARM_OBJDUMP arm-none-eabi-objdump)
