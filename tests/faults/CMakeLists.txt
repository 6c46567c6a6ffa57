# Faults (issue "Outputs that never lie"): what the tool does when it is signalled, interrupted,
# or cannot write; label `faults`. Runs the built binary.
# Every test of this folder is labelled `faults` (gtest_discover_tests keeps only the first
# label of "e2e;faults", so `ctest -L faults` found none).
set_property(DIRECTORY PROPERTY LABELS faults)
if(TARGET ukemi)
  add_executable(ukemi_fault_tests signals_test.cc)
  target_include_directories(ukemi_fault_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(ukemi_fault_tests PRIVATE
    UKEMI_EXE="$<TARGET_FILE:ukemi>"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
  target_link_libraries(ukemi_fault_tests
    PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main ukemi_warnings)
  add_dependencies(ukemi_fault_tests ukemi)
  gtest_discover_tests(ukemi_fault_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 180 LABELS "e2e;faults")

  # What is knowable before simulating is refused before simulating (exit 2, nothing written).
  add_executable(ukemi_precheck_fault_tests prechecks_test.cc)
  target_include_directories(ukemi_precheck_fault_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(ukemi_precheck_fault_tests PRIVATE
    UKEMI_EXE="$<TARGET_FILE:ukemi>"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
  target_link_libraries(ukemi_precheck_fault_tests PRIVATE GTest::gtest_main ukemi_warnings)
  add_dependencies(ukemi_precheck_fault_tests ukemi)
  gtest_discover_tests(ukemi_precheck_fault_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 180 LABELS "e2e;faults")
endif()
