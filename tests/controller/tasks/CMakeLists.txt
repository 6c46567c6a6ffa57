# Tasks against finite differences on hrp4like and JVRC-1 (needs a World for the model).
add_executable(tasks_tests tasks_test.cc)
target_link_libraries(tasks_tests PRIVATE ukemi_controller_tasks ukemi_engine ukemi_warnings GTest::gtest_main)
target_include_directories(tasks_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(tasks_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(tasks_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;controller")
# CMake 3.25 keeps only the first of gtest_discover_tests LABELS: label the folder instead.
set_property(DIRECTORY PROPERTY LABELS unit controller)
