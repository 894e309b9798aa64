# IgiInstall.cmake -- install rules of igi_firmware (included by
# firmware/CMakeLists.txt when IGI_INSTALL is on):
#   <libdir>/libigi_firmware.a
#   <includedir>/igi/*.h
#   <libdir>/cmake/igi/igiConfig.cmake, igiConfigVersion.cmake, igiTargets*.cmake
#   <libdir>/pkgconfig/igi.pc
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS igi_firmware EXPORT igiTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/include/igi"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" FILES_MATCHING PATTERN "*.h")

set(IGI_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/igi")
install(EXPORT igiTargets NAMESPACE igi:: DESTINATION "${IGI_CMAKE_DIR}")
if(IGI_FLOAT)
  set(IGI_FLOAT_BOOL ON)
else()
  set(IGI_FLOAT_BOOL OFF)
endif()
set(IGI_MAX_NOISE_VALUE "${_igi_max_noise}")
configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/igiConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/igiConfig.cmake" INSTALL_DESTINATION "${IGI_CMAKE_DIR}")
# Before 1.0 a minor version may change the API: same major and minor.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/igiConfigVersion.cmake"
  VERSION "${IGI_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/igiConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/igiConfigVersion.cmake"
  DESTINATION "${IGI_CMAKE_DIR}")

# pkg-config: the same usage requirements as the CMake target, as flags.
set(IGI_PC_CFLAGS "-DIGI_MAX_STATES=${IGI_MAX_STATES} -DIGI_MAX_NOISE=${_igi_max_noise}")
if(IGI_FLOAT)
  set(IGI_PC_CFLAGS "-DIGI_USE_FLOAT ${IGI_PC_CFLAGS}")
endif()
if(CMAKE_C_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$")
  set(IGI_PC_CFLAGS "${IGI_PC_CFLAGS} -ffp-contract=off")
endif()
# Relocatable: the prefix is found from the file's own place (${pcfiledir}),
# so `cmake --install --prefix` anywhere gives a correct igi.pc.
file(RELATIVE_PATH IGI_PC_PREFIX_REL "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
string(REGEX REPLACE "/$" "" IGI_PC_PREFIX_REL "${IGI_PC_PREFIX_REL}")
configure_file("${CMAKE_CURRENT_LIST_DIR}/igi.pc.in" "${CMAKE_CURRENT_BINARY_DIR}/igi.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/igi.pc"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
