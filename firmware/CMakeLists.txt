# firmware/ -- the navigation filter library (every src/*.c) and, in the
# cross build, the bare-metal test runtime (target/).
file(GLOB IGI_FIRMWARE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.c")
add_library(igi_firmware STATIC ${IGI_FIRMWARE_SOURCES})
target_include_directories(igi_firmware PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(igi_firmware PRIVATE igi_strict PUBLIC m)
# The library never reads errno: without it sqrt compiles to the FPU
# instruction on both host and target (same IEEE result) and newlib's errno
# machinery (about 1 KiB of RAM on the M4F) is not linked.
target_compile_options(igi_firmware PRIVATE -fno-math-errno)

if(CMAKE_CROSSCOMPILING)
  add_subdirectory(target)
endif()
