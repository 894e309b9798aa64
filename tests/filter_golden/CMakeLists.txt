# tests/filter_golden -- the firmware filter against the numpy reference.
#   test_filter_golden          replays tests/golden/filter_stream_synth.txt and the
#                               F-4 mission stream tests/golden/filter_stream_mission.txt
#                               (0-690 s) through igi_filter (filter.h) for designs
#                               A, B, C x legacy, best_estimate and compares with the
#                               golden files (tolerances in the source, per precision)
#   filter_golden_regenerates   the numpy generators reproduce the committed synthetic
#                               stream and all golden files (synthetic and mission, the
#                               latter from the committed mission stream) byte for byte,
#                               and igi-sim still writes the committed mission stream
#                               (host, double config)
if(NOT CMAKE_CROSSCOMPILING)
  igi_add_unity_test(NAME test_filter_golden SOURCES test_filter_golden.c
    LIBS igi_firmware igi_stream_reader_file LABELS filter golden)

  if(NOT IGI_FLOAT)
    add_test(NAME filter_golden_regenerates
      COMMAND ${IGI_PYTHON} tools/reference/gen_filter_golden.py --check
              --igi-sim $<TARGET_FILE:igi-sim>
      WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
    set_tests_properties(filter_golden_regenerates PROPERTIES
      LABELS "host;${IGI_PRECISION};filter;golden;python" TIMEOUT 300)
  endif()
endif()
