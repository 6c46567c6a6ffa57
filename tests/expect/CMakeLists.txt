# Expectations and metrics on hand-built recordings (expect/).
add_executable(expect_tests metrics_test.cc evaluate_expectations_test.cc)
target_include_directories(expect_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_link_libraries(expect_tests PRIVATE ukemi_expect GTest::gtest_main ukemi_warnings)
gtest_discover_tests(expect_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;expect")
