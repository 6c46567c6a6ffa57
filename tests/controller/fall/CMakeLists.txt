# The fall controller on hrp4like: robot file, environment, whole-body QP, phases.
add_executable(fall_tests fall_test.cc fall_weights_test.cc)
target_link_libraries(fall_tests PRIVATE ukemi_controller_fall ukemi_dsl ukemi_engine ukemi_warnings
                      GTest::gtest_main)
target_include_directories(fall_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(fall_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(fall_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")
# The gain strategies on a short drop, through the public API (a World per run).
add_executable(gain_strategies_tests gain_strategies_test.cc)
target_link_libraries(gain_strategies_tests PRIVATE ukemi::ukemi GTest::gtest_main ukemi_warnings)
target_compile_definitions(gain_strategies_tests PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
gtest_discover_tests(gain_strategies_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
# The gain ramp at rest (header-only).
add_executable(gain_ramp_tests gain_ramp_test.cc)
target_link_libraries(gain_ramp_tests PRIVATE ukemi_engine ukemi_warnings GTest::gtest_main)
target_include_directories(gain_ramp_tests PRIVATE ${UKEMI_SOURCE_DIR})
gtest_discover_tests(gain_ramp_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")
