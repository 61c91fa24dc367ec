add_executable(sim_tests
  sim/checkpoint_test.cpp
  sim/contact_model_test.cpp
  sim/elastic_forces_test.cpp
  sim/homogeneous_state_test.cpp
  sim/scenario_test.cpp
  sim/simulation_test.cpp
  sim/tet_mesh_test.cpp
)
target_include_directories(sim_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_tests PRIVATE sim GTest::gtest_main sulci_warnings)
include(GoogleTest)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
