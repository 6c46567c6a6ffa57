# The `ukemi` tool end to end (runs the built binary).
if(TARGET ukemi)
  add_executable(ukemi_cli_e2e_tests cli_e2e_test.cc)
  target_include_directories(ukemi_cli_e2e_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(ukemi_cli_e2e_tests PRIVATE
    UKEMI_EXE="$<TARGET_FILE:ukemi>"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
  target_link_libraries(ukemi_cli_e2e_tests
    PRIVATE nlohmann_json::nlohmann_json PkgConfig::TINYXML GTest::gtest_main ukemi_warnings)
  add_dependencies(ukemi_cli_e2e_tests ukemi)
  gtest_discover_tests(ukemi_cli_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS "e2e;cli")
endif()

# `run --plots` and `compare --plots` end to end (the built binary), and the plot and table
# helpers on hand-built recordings (plot/run_plots.h, report/compare_table.h).
if(TARGET ukemi)
  find_package(ZLIB REQUIRED)
  add_executable(ukemi_plots_cli_tests plots_cli_test.cc)
  target_include_directories(ukemi_plots_cli_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(ukemi_plots_cli_tests PRIVATE
    UKEMI_EXE="$<TARGET_FILE:ukemi>"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
  target_link_libraries(ukemi_plots_cli_tests
    PRIVATE ukemi_plot ukemi_report ukemi_expect ZLIB::ZLIB GTest::gtest_main nlohmann_json::nlohmann_json
      ukemi_warnings)
  add_dependencies(ukemi_plots_cli_tests ukemi)
  gtest_discover_tests(ukemi_plots_cli_tests DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120 LABELS "e2e;cli;plot")
endif()
