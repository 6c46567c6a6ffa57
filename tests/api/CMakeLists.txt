# The public API (include/ukemi/, api/) on real scenes.
add_executable(ukemi_api_tests api_test.cc)
target_link_libraries(ukemi_api_tests
  PRIVATE ukemi::ukemi nlohmann_json::nlohmann_json GTest::gtest_main ukemi_warnings)
target_compile_definitions(ukemi_api_tests PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
gtest_discover_tests(ukemi_api_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;api" TIMEOUT 300)

# The batch side of the API: RunInOrder, compare, sweeps, merge, gains1d, output folders, and
# the command-line arguments checked before anything runs (prechecks_test.cc).
add_executable(ukemi_api_batch_tests batch_test.cc prechecks_test.cc)
target_link_libraries(ukemi_api_batch_tests
  PRIVATE ukemi::ukemi ukemi_sweep nlohmann_json::nlohmann_json GTest::gtest_main ukemi_warnings)
target_compile_definitions(ukemi_api_batch_tests PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
gtest_discover_tests(ukemi_api_batch_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "unit;api" TIMEOUT 300)
