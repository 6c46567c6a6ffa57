# The whole-body QP's bounds on a 1-dof model whose answer is plain to see (the QP at real
# states of hrp4like is in tests/controller/fall).
add_executable(wbc_tests braking_test.cc)
target_link_libraries(wbc_tests PRIVATE ukemi_controller_wbc ukemi_engine_types ukemi_warnings
                      GTest::gtest_main)
target_include_directories(wbc_tests PRIVATE ${UKEMI_SOURCE_DIR})
gtest_discover_tests(wbc_tests DISCOVERY_TIMEOUT 60)
set_property(DIRECTORY PROPERTY LABELS unit controller)
