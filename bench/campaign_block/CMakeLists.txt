# bench/campaign_block -- the campaign worker's cost per mission (truth +
# measurements + filters A, B, C + the block's sums) on a path made once, against
# the same missions each making its own path; host only, run by the `bench`
# target / `make bench`.  Output: build/out/bench_campaign_block.json.
if(TARGET igi_sim_core)
  igi_add_bench(NAME bench_campaign_block SOURCES bench_campaign_block.c LIBS igi_sim_core)
endif()
