# tests/filter_golden -- the firmware filter against the numpy reference.
#   test_filter_golden          replays tests/golden/filter_stream_synth.txt and the
#                               F-4 mission stream tests/golden/filter_stream_mission.txt
#                               (0-690 s) through igi_filter (filter.h) for designs
#                               A, B, C x legacy, best_estimate, and design D's stream
#                               tests/golden/filter_stream_synth_d.txt (baro records)
#                               for D and for A with the tilt floor and the baro
#                               measurement, and compares with the golden files
#                               (tolerances in the source, per precision)
#   filter_golden_regenerates   the numpy generators reproduce the committed synthetic
#                               streams and all golden files (synthetic and mission, the
#                               latter from the committed mission stream) byte for byte,
#                               and igi-sim still writes the committed mission stream
#                               (host, double config)
#   filter_golden_regen_other_cpu  the same regeneration (without igi-sim) under
#                               another CPU's libm, BLAS and SIMD dispatch
if(NOT CMAKE_CROSSCOMPILING)
  igi_add_unity_test(NAME test_filter_golden SOURCES test_filter_golden.c
    LIBS igi_firmware igi_stream LABELS filter golden)

  if(NOT IGI_FLOAT)
    igi_add_python_test(NAME filter_golden_regenerates MODULES numpy LABELS filter golden
      ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/tools
      COMMAND ${IGI_PYTHON} -m igi.reference.gen_filter_golden --check
              --igi-sim $<TARGET_FILE:igi-sim>)
    # The same regeneration with another CPU's libm, BLAS and SIMD choices
    # (IGI_OTHER_CPU_ENV, cmake/IgiTest.cmake; x86-64 hosts).
    if(IGI_OTHER_CPU_ENV)
      igi_add_python_test(NAME filter_golden_regen_other_cpu MODULES numpy LABELS filter golden
        ENVIRONMENT ${IGI_OTHER_CPU_ENV} PYTHONPATH=${PROJECT_SOURCE_DIR}/tools
        COMMAND ${IGI_PYTHON} -m igi.reference.gen_filter_golden --check)
    endif()
  endif()
endif()
