add_executable(engine_tests
  urdf_loader_test.cc
  contact_spheres_test.cc
  contact_test.cc
  world_test.cc
  robot_model_test.cc
)
target_link_libraries(engine_tests PRIVATE ukemi_engine ukemi_warnings GTest::gtest_main)
target_include_directories(engine_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(engine_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;engine")
