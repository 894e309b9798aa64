# tests/misra -- the MISRA gate's logic (tools/misra/misra_check.py) against a
# stand-in cppcheck; the real check is `make misra`.  Host only.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME misra_gate
    COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_misra_check.py
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set(_labels host python misra)
  if(IGI_PRESET)
    list(APPEND _labels ${IGI_PRESET})
  endif()
  set_tests_properties(misra_gate PROPERTIES LABELS "${_labels}" TIMEOUT 60)
endif()
