# Tests of controller/detection: hand-built states, no World.
add_executable(detection_tests
  support_polygon_test.cc
  detector_test.cc
  fall_direction_test.cc
  impact_prediction_test.cc
  impact_cues_test.cc
)
target_link_libraries(detection_tests PRIVATE ukemi_controller_detection ukemi_warnings
                      GTest::gtest_main)
target_include_directories(detection_tests PRIVATE ${UKEMI_SOURCE_DIR})
gtest_discover_tests(detection_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")
# CMake 3.25 keeps only the first of gtest_discover_tests LABELS: label the folder instead.
set_property(DIRECTORY PROPERTY LABELS unit controller)
