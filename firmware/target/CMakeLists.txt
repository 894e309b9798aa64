# firmware/target -- bare-metal runtime linked into every TARGET test in the
# cross build: vector table + reset handler (startup.c), semihosting
# (igi_semihost.c), newlib hooks (syscalls.c) and the MPS2 linker script.
add_library(igi_target_runtime OBJECT startup.c igi_semihost.c syscalls.c)
target_include_directories(igi_target_runtime PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(igi_target_runtime PRIVATE igi_strict)
target_link_options(igi_target_runtime INTERFACE
  "-T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld" -nostartfiles "LINKER:--gc-sections")
set(IGI_TARGET_LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld" CACHE INTERNAL "")

# Harnesses in subdirectories (e.g. replay/) bring their own CMakeLists.txt.
file(GLOB _igi_target_subdirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT _igi_target_subdirs)
foreach(_d IN LISTS _igi_target_subdirs)
  if(IS_DIRECTORY "${_d}" AND EXISTS "${_d}/CMakeLists.txt")
    add_subdirectory("${_d}")
  endif()
endforeach()
