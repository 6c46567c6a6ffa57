# Tests of controller/reshaping (Fig. 2.4–2.6, Eq. 2.3, the elbow rule), on hand-built geometry.
add_executable(reshaping_tests arm_reshaping_test.cc)
target_link_libraries(reshaping_tests PRIVATE ukemi_controller_reshaping ukemi_warnings
                      GTest::gtest_main)
target_include_directories(reshaping_tests PRIVATE ${UKEMI_SOURCE_DIR})
gtest_discover_tests(reshaping_tests DISCOVERY_TIMEOUT 60)
set_property(DIRECTORY PROPERTY LABELS unit controller)
