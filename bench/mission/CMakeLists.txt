# bench/mission -- wall time of the whole default mission, truth + filters A, B, C;
# host only, run by the `bench` target / `make bench`
# (cmake/IgiTest.cmake igi_add_bench).  Output: build/out/bench_filter_mission.json.
if(TARGET igi_sim_core)
  igi_add_bench(NAME bench_filter_mission SOURCES bench_mission.c LIBS igi_sim_core)
endif()
