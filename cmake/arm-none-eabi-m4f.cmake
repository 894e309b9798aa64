# arm-none-eabi-m4f.cmake -- Cortex-M4F, single-precision FPU (fpv4-sp-d16),
# hard-float ABI; run under qemu-system-arm -machine mps2-an386.
# The preset arm-m4f pairs it with IGI_FLOAT=ON (float build).
set(IGI_ARCH_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(IGI_QEMU_MACHINE mps2-an386)
set(IGI_QEMU_CPU cortex-m4)
include("${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake")
