# tests/campaign -- the campaign orchestrator and statistics (tools/igi/campaign,
# tools/campaign.py).  Host double builds only, not the sanitizer and coverage presets
# (the orchestration does not depend on the filter's precision or the build type; the
# worker's own tests are tests/campaign_block).  Each case of test_campaign.py is one CTest
# test (campaign_<case>); the orchestration cases fly the fake worker fake_worker.py, the
# real_* cases the igi-campaign-block target when it is built (skipped otherwise).  Python
# modules: numpy and PyYAML for every case, scipy and Dask distributed for the cases that
# compare with them.  The timeouts guard against a hang, not the speed: a busy 2-core
# machine has run an orchestration case for more than 600 s.
if(CMAKE_CROSSCOMPILING OR IGI_FLOAT OR IGI_PRESET MATCHES "asan|coverage")
  return()
endif()

set(_camp_work "${CMAKE_CURRENT_BINARY_DIR}/work")
if(TARGET igi-campaign-block)
  set(_camp_exe "$<TARGET_FILE:igi-campaign-block>")
else()
  set(_camp_exe "")
endif()

set(_camp_cases
  aggregation_matches_numpy block_reader_refuses definition_errors_name_the_key
  campaign_file_points_in_order
  identical_stats_1_and_2_workers resume_after_kill_identical slurm_shares_then_reduce
  failures_recorded_not_fatal keep_runs_with_scheduler_refused other_worker_build_refused
  real_small_campaign real_identical_1_and_2_workers
  real_refused_point)
foreach(_c IN LISTS _camp_cases)
  igi_add_python_test(NAME campaign_${_c} MODULES numpy,yaml LABELS campaign TIMEOUT 1800
    COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.py
            --exe=${_camp_exe} --work ${_camp_work} ${_c})
endforeach()
igi_add_python_test(NAME campaign_quantiles_match_scipy MODULES numpy,yaml,scipy
  LABELS campaign
  COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.py
          --work ${_camp_work} quantiles_match_scipy)
igi_add_python_test(NAME campaign_dask_local_cluster_identical
  MODULES numpy,yaml,distributed LABELS campaign TIMEOUT 1800
  COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.py
          --work ${_camp_work} dask_local_cluster_identical)
igi_add_python_test(NAME campaign_dask_failures_identical
  MODULES numpy,yaml,distributed LABELS campaign TIMEOUT 1800
  COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.py
          --work ${_camp_work} dask_failures_identical)
