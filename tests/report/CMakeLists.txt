# The output writers on hand-built reports and recordings (report/): summary.json,
# timeseries.csv, junit.xml (the XML escaper, the JUnit writer), the console table, atomic writes.
add_executable(report_tests
  summary_json_test.cc
  timeseries_csv_test.cc
  xml_escape_test.cc
  junit_document_test.cc
  junit_xml_test.cc
  atomic_write_test.cc
  console_summary_test.cc
)
target_include_directories(report_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_link_libraries(report_tests
  PRIVATE ukemi_report ukemi_expect PkgConfig::TINYXML GTest::gtest_main ukemi_warnings)
gtest_discover_tests(report_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;report")
