# Faults (issue "Outputs that never lie"): what the tool does when it is signalled, interrupted,
# or cannot write, and what it prints for bad bytes, bad flags and bad URDFs; label `faults`.
# Runs the built binary.
if(TARGET ukemi)
  add_executable(ukemi_fault_tests signals_test.cc outputs_test.cc diagnostics_test.cc)
  target_include_directories(ukemi_fault_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(ukemi_fault_tests PRIVATE
    UKEMI_EXE="$<TARGET_FILE:ukemi>"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
  target_link_libraries(ukemi_fault_tests
    PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main ukemi_warnings)
  add_dependencies(ukemi_fault_tests ukemi)
  # A list passed through gtest_discover_tests' PROPERTIES loses all but its first element
  # (CMake 3.25: LABELS "e2e;faults" gave the label e2e only, and `ctest -L faults` ran
  # nothing), so the labels are set from the discovered test list afterwards.
  gtest_discover_tests(ukemi_fault_tests DISCOVERY_TIMEOUT 60
    TEST_LIST ukemi_fault_tests_list
    PROPERTIES TIMEOUT 180)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/fault_labels.cmake
    "set_tests_properties(\${ukemi_fault_tests_list} PROPERTIES LABELS \"e2e;faults\")\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
    ${CMAKE_CURRENT_BINARY_DIR}/fault_labels.cmake)
endif()
