# The public API (include/ukemi/, api/) on real scenes.
add_executable(ukemi_api_tests api_test.cc roles_test.cc start_warnings_test.cc)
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

# `ukemi robot init` on hrp4like, JVRC-1 and Talos as published: the files it writes run
# unedited (5 s standing, front/back/side falls under stiff). Simulations of three robots: not
# in the sanitizer stage (no `unit` label).
add_executable(ukemi_robot_init_tests robot_init_test.cc)
target_link_libraries(ukemi_robot_init_tests PRIVATE ukemi::ukemi GTest::gtest_main ukemi_warnings)
target_compile_definitions(ukemi_robot_init_tests PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}"
  UKEMI_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(ukemi_robot_init_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS "api;robots" TIMEOUT 900)
