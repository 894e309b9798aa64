# tests/feedback_mission -- igi-sim's closed loop (--feedback) on the report's
# F-4 mission against the 54-state truth: the corrected navigation solution
# of designs A, B, C equals the open loop's within the second-order
# tolerances of docs/feedback.md, and a mapping or sign error is detected.
igi_add_unity_test(NAME test_feedback_mission SOURCES test_feedback_mission.c
                   LIBS igi_sim_core LABELS mission TIMEOUT 600)
