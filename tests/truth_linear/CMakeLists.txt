# tests/truth_linear -- the truth model as a linear system for the covariance
# analysis (host_sim/truth_linear.h, meas_linear.h, sources.h).
igi_add_unity_test(NAME test_truth_linear SOURCES test_truth_linear.c LIBS igi_sim_core
                   LABELS truth_linear TIMEOUT 300)
