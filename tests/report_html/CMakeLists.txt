# report.html in a real browser (docs/outputs.md "The report"): Debian's chromium, headless,
# from file:// with the network off. Label "browser" (not "unit"); skipped without chromium.
find_program(UKEMI_CHROMIUM NAMES chromium chromium-browser)
if(TARGET ukemi AND UKEMI_CHROMIUM)
  find_package(ZLIB REQUIRED)
  add_executable(report_html_browser_tests run_page_browser_test.cc compare_sweep_page_browser_test.cc)
  target_include_directories(report_html_browser_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(report_html_browser_tests PRIVATE
    UKEMI_EXE="$<TARGET_FILE:ukemi>" UKEMI_CHROMIUM="${UKEMI_CHROMIUM}"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}"
    UKEMI_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  target_link_libraries(report_html_browser_tests
    PRIVATE ZLIB::ZLIB GTest::gtest_main nlohmann_json::nlohmann_json ukemi_warnings)
  add_dependencies(report_html_browser_tests ukemi)
  # One process: the runs the pages show are simulated once, for every test of the binary.
  add_test(NAME report_html_browser COMMAND report_html_browser_tests)
  set_tests_properties(report_html_browser PROPERTIES TIMEOUT 400 LABELS "browser;e2e")
elseif(TARGET ukemi)
  message(STATUS "chromium not found: the browser tests of report.html are not built")
endif()
