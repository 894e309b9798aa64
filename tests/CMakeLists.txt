# tests/ -- every subdirectory with a CMakeLists.txt is a group of suites
# registered through igi_add_unity_test (cmake/IgiTest.cmake).
file(GLOB _igi_test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT _igi_test_dirs)
foreach(_d IN LISTS _igi_test_dirs)
  if(IS_DIRECTORY "${_d}" AND EXISTS "${_d}/CMakeLists.txt")
    add_subdirectory("${_d}")
  endif()
endforeach()
