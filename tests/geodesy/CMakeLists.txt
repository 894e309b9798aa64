igi_add_unity_test(NAME test_geodesy SOURCES test_geodesy.c LIBS igi_sim_core)
