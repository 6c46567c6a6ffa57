# Faults (issue "Outputs that never lie"): what the tool does when it is signalled, interrupted,
# or cannot write, what it prints for bad bytes, bad flags and bad URDFs, and what it refuses
# before simulating; label `faults`. Runs the built binary.
# Every test of this folder is labelled `faults` here: gtest_discover_tests keeps only the first
# element of a list given to its PROPERTIES (LABELS "e2e;faults" gave e2e alone).
set_property(DIRECTORY PROPERTY LABELS faults)
if(TARGET ukemi)
  add_executable(ukemi_fault_tests signals_test.cc outputs_test.cc diagnostics_test.cc
    merge_test.cc watchdog_test.cc)
  target_include_directories(ukemi_fault_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(ukemi_fault_tests PRIVATE
    UKEMI_EXE="$<TARGET_FILE:ukemi>"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
  target_link_libraries(ukemi_fault_tests
    PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main ukemi_warnings)
  add_dependencies(ukemi_fault_tests ukemi)
  gtest_discover_tests(ukemi_fault_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180 LABELS e2e)

  # What is knowable before simulating is refused before simulating (exit 2, nothing written).
  add_executable(ukemi_precheck_fault_tests prechecks_test.cc)
  target_include_directories(ukemi_precheck_fault_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(ukemi_precheck_fault_tests PRIVATE
    UKEMI_EXE="$<TARGET_FILE:ukemi>"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
  target_link_libraries(ukemi_precheck_fault_tests PRIVATE GTest::gtest_main ukemi_warnings)
  add_dependencies(ukemi_precheck_fault_tests ukemi)
  gtest_discover_tests(ukemi_precheck_fault_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 180 LABELS e2e)

  # The random-fall soak: 30 seeded pushes on hrp4like and on JVRC-1 (soak_*.fall).
  add_executable(ukemi_soak_tests soak_test.cc)
  target_include_directories(ukemi_soak_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(ukemi_soak_tests PRIVATE
    UKEMI_EXE="$<TARGET_FILE:ukemi>"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
  target_link_libraries(ukemi_soak_tests
    PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main ukemi_warnings)
  add_dependencies(ukemi_soak_tests ukemi)
  gtest_discover_tests(ukemi_soak_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS e2e)
endif()
