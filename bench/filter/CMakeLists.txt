# bench/filter -- the navigation filter's cost and dynamic range (the
# fixed-point dynamic-range report).  Host only.
#   bench_filter   median time of one filter cycle (time update + 8 scalar
#                  updates) for designs A, B, C, its flop count, and the
#                  accumulation cost per 5 s; run by the `bench` target /
#                  `make bench` (cmake/IgiTest.cmake igi_add_bench), output
#                  build/out/bench_filter.json
#   dump_raw       replays a filter input stream and writes the scaled state,
#                  U, D and Q after every step to CSV, for tools/dynamic_range.py
# Both read streams through the stream library (stream/).
add_library(igi_bench_filter_input STATIC filter_input.c)
target_include_directories(igi_bench_filter_input PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# the synthetic mission's geodesy, constants and noise are the simulator's
target_link_libraries(igi_bench_filter_input PRIVATE igi_strict igi_sim_core
  PUBLIC igi_firmware igi_stream m)

igi_add_bench(NAME bench_filter SOURCES bench_filter.c LIBS igi_bench_filter_input igi_sim_core)

add_executable(dump_raw dump_raw.c)
target_link_libraries(dump_raw PRIVATE igi_bench_filter_input igi_sim_core igi_strict)
