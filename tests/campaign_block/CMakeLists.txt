# tests/campaign_block -- the campaign worker igi-campaign-block
# (host_sim/campaign_*.h): the block's sums against the runs' own values, blocks
# adding up bit for bit, failed runs recorded, the block file; and, through the
# executable, its command line and the per-run figures against igi-sim's
# summary.json, and bench/campaign_block's figures on a tiny block (no timing
# judged) (test_campaign_block.py, one CTest test per case).
if(NOT TARGET igi_sim_core)
  return()
endif()

igi_add_unity_test(NAME test_campaign_block SOURCES test_campaign_block.c
                   LIBS igi_sim_core LABELS campaign
                   COMPILE_DEFINITIONS CAMP_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")

if(CMAKE_CROSSCOMPILING OR NOT TARGET igi-campaign-block OR NOT TARGET igi-sim OR NOT IGI_PYTHON)
  return()
endif()

set(_cb_work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(_cb_cases
  header_parses_and_arrays_are_consistent
  one_seed_block_matches_the_run_csv
  run_figures_equal_igi_sim_summary
  design_subset_gives_the_same_values
  stdout_block_equals_file_block
  scenario_that_cannot_be_flown_gives_all_runs_failed
  usage_errors_exit_2_naming_the_option
  unreadable_scenario_exits_2_writing_nothing
  unwritable_output_exits_1_leaving_nothing
  sets_reach_the_runs
  bench_writes_its_figures)
foreach(_c IN LISTS _cb_cases)
  add_test(NAME campaign_block_${_c}
    COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_block.py
            --exe $<TARGET_FILE:igi-campaign-block> --sim $<TARGET_FILE:igi-sim>
            --work ${_cb_work} --bench $<TARGET_FILE:bench_campaign_block> ${_c}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set(_labels host ${IGI_PRECISION} campaign python)
  if(IGI_PRESET)
    list(APPEND _labels ${IGI_PRESET})
  endif()
  set_tests_properties(campaign_block_${_c} PROPERTIES LABELS "${_labels}" TIMEOUT 300
                       SKIP_RETURN_CODE 77)
endforeach()
