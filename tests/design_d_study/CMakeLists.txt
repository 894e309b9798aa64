# tests/design_d_study -- the table logic of tools/design_d_study.py (design D's goals:
# the jamming ratios, the NEES verdicts per window with two jamming windows, the RMS
# before jamming, the tilt floor's trade, the page and its options) on synthetic
# stats.json, and the report table's D column (tools/igi/report/case.py).  No
# campaign is flown.  Each case of test_design_d_study.py is one CTest test
# (design_d_study_<case>).  Python only and independent of the precision: host-double
# alone runs them.
if(CMAKE_CROSSCOMPILING OR IGI_FLOAT OR IGI_PRESET MATCHES "asan|coverage")
  return()
endif()

set(_dd_work "${CMAKE_CURRENT_BINARY_DIR}/work")
foreach(_c IN ITEMS window_rule jam_goal case_goal nees_goal prejam_goal tilt_trade
                    fragment bad_options report_d_column
                    nis_rows)
  igi_add_python_test(NAME design_d_study_${_c} MODULES numpy
    LABELS campaign
    COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_design_d_study.py
            --work ${_dd_work} ${_c})
endforeach()
