# IgiVersion.cmake -- IGI_VERSION (MAJOR.MINOR.PATCH) read from the one home
# of the version, firmware/include/igi/version.h.  Usable before project():
# the top-level CMakeLists.txt and firmware/CMakeLists.txt give it to
# project(... VERSION ${IGI_VERSION}).
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../include/igi/version.h" _igi_version_lines
     REGEX "^#define IGI_VERSION_(MAJOR|MINOR|PATCH|STRING) ")
foreach(_part MAJOR MINOR PATCH)
  set(_igi_v_${_part} "")
  foreach(_line IN LISTS _igi_version_lines)
    if(_line MATCHES "^#define IGI_VERSION_${_part} +([0-9]+)$")
      set(_igi_v_${_part} "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  if(_igi_v_${_part} STREQUAL "")
    message(FATAL_ERROR "igi/version.h: no numeric IGI_VERSION_${_part}")
  endif()
endforeach()
set(IGI_VERSION "${_igi_v_MAJOR}.${_igi_v_MINOR}.${_igi_v_PATCH}")
# The string macro must say the same version (checked here, at configure).
if(NOT _igi_version_lines MATCHES "#define IGI_VERSION_STRING \"${IGI_VERSION}\"")
  message(FATAL_ERROR "igi/version.h: IGI_VERSION_STRING is not \"${IGI_VERSION}\"")
endif()
