# Outputs of a run: summary.json, timeseries.csv, junit.xml, the console table, compare.json.
add_library(ukemi_report
  run_report.cc
  atomic_write.cc
  slug.cc
  format_value.cc
  text_table.cc
  summary_json.cc
  timeseries_csv.cc
  xml_escape.cc
  junit_document.cc
  junit_xml.cc
  console_summary.cc
  compare_report.cc
  compare_table.cc
)
target_include_directories(ukemi_report PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_report
  PUBLIC ukemi_expect nlohmann_json::nlohmann_json
  PRIVATE ukemi_warnings fmt::fmt)
