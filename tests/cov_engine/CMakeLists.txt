# tests/cov_engine -- the covariance analysis (host_sim/cov_engine.h): the
# core on a toy system against its closed form, the contributions adding up
# to the total, one realization against the firmware filters flown on it,
# the error paths (test_cov_engine.c); and igi-covariance's command line and
# file (test_cov_cli.py, one CTest test per case).
if(NOT TARGET igi_sim_core)
  return()
endif()

igi_add_unity_test(NAME test_cov_engine SOURCES test_cov_engine.c
                   LIBS igi_sim_core LABELS covariance)
