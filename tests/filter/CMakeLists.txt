# tests/filter -- the navigation filter (firmware/include/igi/filter.h):
# model (F, Q) against the report's equations, measurement linearization,
# convergence / rejection / readout, and every error path.  All run on the
# host (double and float) and on the target.
# The WGS-84 geometry is host_sim's one geodesy module, compiled here for the
# target too (it is plain C99 double arithmetic).
add_library(igi_filter_test_util STATIC filter_test_util.c ${PROJECT_SOURCE_DIR}/host_sim/geodesy.c)
target_link_libraries(igi_filter_test_util PRIVATE igi_strict PUBLIC igi_firmware igi_unity m)
target_include_directories(igi_filter_test_util PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  PRIVATE "${PROJECT_SOURCE_DIR}/firmware/src" PUBLIC
  "${PROJECT_SOURCE_DIR}/host_sim")

foreach(_t test_filter_model test_filter_accum test_filter_meas test_filter_baro test_filter_run test_filter_errors test_filter_envelope
           test_filter_config test_filter_time test_filter_nav_check
           test_nav_trig test_filter_raw test_filter_feedback test_filter_transition)
  igi_add_unity_test(NAME ${_t} SOURCES ${_t}.c
    LIBS igi_filter_test_util igi_firmware m TARGET LABELS filter)
  if(TARGET ${_t})
    # white-box tests also reach the model's internal functions
    target_include_directories(${_t} PRIVATE "${PROJECT_SOURCE_DIR}/firmware/src")
  endif()
endforeach()
# the raw entries over the F-4 mission stream (host: file input)
if(NOT CMAKE_CROSSCOMPILING)
  target_compile_definitions(test_filter_raw PRIVATE
    FT_MISSION_STREAM="${PROJECT_SOURCE_DIR}/tests/golden/filter_stream_mission.txt")
  target_link_libraries(test_filter_raw PRIVATE igi_stream)
endif()
