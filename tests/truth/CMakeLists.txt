igi_add_unity_test(NAME test_truth_golden
  SOURCES test_truth_golden.c ${PROJECT_SOURCE_DIR}/tests/golden/truth_golden.c
  LIBS igi_sim_core)
if(TARGET test_truth_golden)
  target_include_directories(test_truth_golden PRIVATE ${PROJECT_SOURCE_DIR}/tests/golden)
endif()

# The committed golden files are what the numpy reference regenerates.
if(NOT CMAKE_CROSSCOMPILING AND IGI_PYTHON)
  add_test(NAME truth_golden_regen
    COMMAND ${IGI_PYTHON} tools/reference/gen_truth_golden.py --check
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(truth_golden_regen PROPERTIES LABELS "host;${IGI_PRECISION};python" TIMEOUT 120)
endif()

igi_add_unity_test(NAME test_truth_model SOURCES test_truth_model.c LIBS igi_sim_core)
igi_add_unity_test(NAME test_rng SOURCES test_rng.c LIBS igi_sim_core)
