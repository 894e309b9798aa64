# tests/campaign_report -- the campaign outputs: summary.md and the figures
# (tools/igi/campaign/report.py, figures.py), docs/campaigns.md
# (tools/campaign_study.py) and the campaign benchmark's options
# (tools/bench_campaign.py), on synthetic stats.json (synth_stats.py).  Each case of
# test_campaign_report.py is one CTest test (campaign_report_<case>).  Python only
# and independent of the precision: host-double alone runs them.
if(CMAKE_CROSSCOMPILING OR IGI_FLOAT OR IGI_PRESET MATCHES "asan|coverage")
  return()
endif()

set(_cr_work "${CMAKE_CURRENT_BINARY_DIR}/work")
set(_cr_cases
  fmt_rules summary_sections consistency_numbers probability_numbers jamming_numbers
  summary_deterministic summary_from_memory figures_written block_reader grid_sweep grid_myers_butler
  design_d_marked
  point_axes_and_window_rule failed_points main_table fragment fragment_claim_refuted fragment_bad_options
  bench_args)
foreach(_c IN LISTS _cr_cases)
  igi_add_python_test(NAME campaign_report_${_c} MODULES numpy matplotlib
    LABELS campaign
    COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_report.py
            --work ${_cr_work} ${_c})
endforeach()

# The benchmark end to end on 3 missions, when the worker is built here (its
# orchestrator, igi.campaign.runner, must import; otherwise the test is skipped).
if(TARGET igi-campaign-block)
  igi_add_python_test(NAME campaign_report_bench_smoke MODULES numpy matplotlib
    LABELS campaign bench
    COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_report.py
            --work ${_cr_work} --campaign-exe $<TARGET_FILE:igi-campaign-block> bench_smoke)
endif()
