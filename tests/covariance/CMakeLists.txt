# tests/covariance -- the covariance analysis's Python side (tools/igi/covariance,
# tools/covariance.py) and the scenario cruise_6h.yaml.  Host double builds only (the
# tools do not depend on the filter's precision; the engine's own tests are
# tests/cov_engine).  Each case of test_covariance.py is one CTest test (covariance_<case>);
# the synthetic cases read files made by tools/igi/covariance/synthetic.py, the real_*
# cases run igi-covariance and igi-campaign-block when they are built (skipped, exit 77,
# otherwise), cruise_6h_loads needs igi-sim.  Python modules: numpy and matplotlib (PyYAML
# for the campaign).
if(CMAKE_CROSSCOMPILING OR IGI_FLOAT OR IGI_PRESET MATCHES "asan|coverage")
  return()
endif()

set(_cov_work "${CMAKE_CURRENT_BINARY_DIR}/work")
foreach(_t igi-covariance igi-campaign-block igi-sim)
  string(REPLACE "-" "_" _v "${_t}")
  if(TARGET ${_t})
    set(_exe_${_v} "$<TARGET_FILE:${_t}>")
  else()
    set(_exe_${_v} "")
  endif()
endforeach()

set(_cov_cases
  reader_reads_synthetic reader_refuses_corrupt sum_check_fails_loudly
  top_contributors_known_answer band_formula budget_json_deterministic
  crosscheck_flags_differences cli_run_and_check_synthetic cli_errors design_d_synthetic
  cruise_6h_loads real_analysis_vs_campaign)
foreach(_c IN LISTS _cov_cases)
  igi_add_python_test(NAME covariance_${_c} MODULES numpy,matplotlib,yaml
    LABELS covariance TIMEOUT 900
    COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_covariance.py
            --cov-exe=${_exe_igi_covariance} --campaign-exe=${_exe_igi_campaign_block}
            --sim-exe=${_exe_igi_sim} --work ${_cov_work} ${_c})
endforeach()
