# host_sim/ -- the host truth simulator: igi_sim_core (every *.c but the three
# mains, always double for its own code), the igi-sim executable (main.c),
# the campaign worker igi-campaign-block (campaign_main.c) and the covariance
# analysis igi-covariance (cov_main.c).
file(GLOB IGI_SIM_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.c")
list(REMOVE_ITEM IGI_SIM_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/main.c"
     "${CMAKE_CURRENT_SOURCE_DIR}/campaign_main.c" "${CMAKE_CURRENT_SOURCE_DIR}/cov_main.c")

if(IGI_SIM_SOURCES)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
  add_library(igi_sim_core STATIC ${IGI_SIM_SOURCES})
  target_include_directories(igi_sim_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(igi_sim_core PRIVATE igi_strict PUBLIC igi_firmware igi_stream PkgConfig::YAML m)
endif()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/main.c")
  add_executable(igi-sim main.c)
  target_link_libraries(igi-sim PRIVATE igi_strict)
  if(TARGET igi_sim_core)
    target_link_libraries(igi-sim PRIVATE igi_sim_core)
  else()
    target_link_libraries(igi-sim PRIVATE igi_firmware m)
  endif()
  # The mission runner lands at build/<preset>/igi-sim.
  set_target_properties(igi-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
endif()

if(TARGET igi_sim_core AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/campaign_main.c")
  add_executable(igi-campaign-block campaign_main.c)
  target_link_libraries(igi-campaign-block PRIVATE igi_strict igi_sim_core)
  # The campaign worker lands next to igi-sim: build/<preset>/igi-campaign-block.
  set_target_properties(igi-campaign-block PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
endif()

if(TARGET igi_sim_core AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/cov_main.c")
  add_executable(igi-covariance cov_main.c)
  target_link_libraries(igi-covariance PRIVATE igi_strict igi_sim_core)
  # The covariance analysis lands next to igi-sim: build/<preset>/igi-covariance.
  set_target_properties(igi-covariance PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
endif()
