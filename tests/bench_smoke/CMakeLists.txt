# tests/bench_smoke -- bench/filter's bench_filter and dump_raw, and
# tools/dynamic_range.py, run end to end on tiny inputs (a 3-cycle synthetic
# mission, the 40-cycle synthetic stream of tests/golden): outputs complete,
# well-formed and consistent with the filter's initialization and the flop
# formulas.  Never any timing assertion.  Host only (the benches are).
if(NOT CMAKE_CROSSCOMPILING)
  igi_add_python_test(NAME bench_filter_smoke MODULES numpy LABELS bench
    COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_smoke.py
            --bench $<TARGET_FILE:bench_filter> --dump-raw $<TARGET_FILE:dump_raw>
            --precision ${IGI_PRECISION} --work ${CMAKE_CURRENT_BINARY_DIR}/work)
endif()
