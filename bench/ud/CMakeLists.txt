# bench/ud -- U-D kernels vs conventional covariance forms (host only; run by
# the `bench` target / `make bench`, see cmake/IgiTest.cmake igi_add_bench).
# Needs igi_ud_testlib (tests/ud: the conventional forms), so this directory
# must be added after tests/.
igi_add_bench(NAME bench_ud SOURCES bench_ud.c LIBS igi_ud_testlib)
# The filter's internal two-step scalar update (firmware/src/ud_internal.h).
if(TARGET bench_ud)
  target_include_directories(bench_ud PRIVATE "${PROJECT_SOURCE_DIR}/firmware/src")
endif()
