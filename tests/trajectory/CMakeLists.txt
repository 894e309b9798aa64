# tests/trajectory -- the flight path (host_sim/trajectory.c): kinematic
# consistency, the maneuvers, and the default mission's key points.
igi_add_unity_test(NAME test_trajectory SOURCES test_trajectory.c LIBS igi_sim_core
                   LABELS trajectory)
