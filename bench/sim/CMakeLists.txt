# bench/sim -- truth propagation + GPS measurement generation over the whole
# default mission, against the numpy reference;
# host only, run by `make bench`.  Output: build/out/bench_sim.json.
if(TARGET igi_sim_core)
  igi_add_bench(NAME bench_sim SOURCES bench_sim.c LIBS igi_sim_core)
endif()
