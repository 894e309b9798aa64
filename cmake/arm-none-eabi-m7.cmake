# arm-none-eabi-m7.cmake -- Cortex-M7 with the double-precision FPU
# (fpv5-d16), hard-float ABI; run under qemu-system-arm -machine mps2-an500.
# The preset arm-m7 pairs it with IGI_FLOAT=OFF (double build).
set(IGI_ARCH_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(IGI_QEMU_MACHINE mps2-an500)
set(IGI_QEMU_CPU cortex-m7)
include("${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake")
