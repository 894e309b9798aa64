igi_add_unity_test(NAME test_truth_golden
  SOURCES test_truth_golden.c ${PROJECT_SOURCE_DIR}/tests/golden/truth_golden.c
  LIBS igi_sim_core)
if(TARGET test_truth_golden)
  target_include_directories(test_truth_golden PRIVATE ${PROJECT_SOURCE_DIR}/tests/golden)
endif()

# The committed golden files are what the numpy reference regenerates, byte
# for byte, and the same on any CPU: the *_other_cpu variant regenerates them
# in IGI_OTHER_CPU_ENV (cmake/IgiTest.cmake).
igi_add_python_test(NAME truth_golden_regen MODULES numpy TIMEOUT 300 LABELS golden
  ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/tools
  COMMAND ${IGI_PYTHON} -m igi.reference.gen_truth_golden --check)
if(NOT IGI_FLOAT AND IGI_OTHER_CPU_ENV)
  # (the Python side does not depend on the build's precision: once per double tree)
  igi_add_python_test(NAME truth_golden_regen_other_cpu MODULES numpy TIMEOUT 300
    LABELS golden ENVIRONMENT ${IGI_OTHER_CPU_ENV} PYTHONPATH=${PROJECT_SOURCE_DIR}/tools
    COMMAND ${IGI_PYTHON} -m igi.reference.gen_truth_golden --check)
endif()
# The machine-independent arithmetic of the references (tools/igi/reference/detmath.py).
igi_add_python_test(NAME test_detmath MODULES numpy TIMEOUT 120
  ENVIRONMENT PYTHONPATH=${PROJECT_SOURCE_DIR}/tools
  COMMAND ${IGI_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_detmath.py)

igi_add_unity_test(NAME test_truth_model SOURCES test_truth_model.c LIBS igi_sim_core)
igi_add_unity_test(NAME test_rng SOURCES test_rng.c LIBS igi_sim_core)
