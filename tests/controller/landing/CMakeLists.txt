# Tests of controller/landing (thesis §3.2.1), on hand-built geometry.
add_executable(landing_tests
  stick_test.cc
  impact_test.cc
  workspace_test.cc
  search_test.cc
)
target_link_libraries(landing_tests PRIVATE ukemi_controller_landing ukemi_warnings GTest::gtest_main)
target_include_directories(landing_tests PRIVATE ${UKEMI_SOURCE_DIR})
gtest_discover_tests(landing_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")

# CMake 3.25's gtest_discover_tests flattens the LABELS list (the tests get only "unit"; ctest -L
# controller finds none): the directory property labels every test of this folder with both.
set_property(DIRECTORY PROPERTY LABELS unit controller)
