# Tests of controller/robot: the draft of fall_controller.txt from a robot's tree and geometry,
# on hrp4like and JVRC-1 against their hand-written files.
add_executable(fall_robot_draft_tests fall_robot_draft_test.cc)
target_link_libraries(fall_robot_draft_tests PRIVATE ukemi_controller_robot ukemi_engine_robot
                      ukemi_warnings GTest::gtest_main)
target_include_directories(fall_robot_draft_tests PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(fall_robot_draft_tests PRIVATE
  UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
gtest_discover_tests(fall_robot_draft_tests DISCOVERY_TIMEOUT 60)
set_property(DIRECTORY PROPERTY LABELS unit controller)

# The standing posture (controller/robot/standing_posture.h) on hrp4like, JVRC-1 and Talos, and
# each robot standing in it 5 s under `controller none` (the built `ukemi`).
if(TARGET ukemi)
  add_executable(standing_posture_tests standing_posture_test.cc)
  target_link_libraries(standing_posture_tests PRIVATE ukemi_controller_robot ukemi_engine_robot
                        fmt::fmt ukemi_warnings GTest::gtest_main)
  target_include_directories(standing_posture_tests PRIVATE ${UKEMI_SOURCE_DIR})
  target_compile_definitions(standing_posture_tests PRIVATE UKEMI_EXE="$<TARGET_FILE:ukemi>"
    UKEMI_TEST_SOURCE_DIR="${UKEMI_SOURCE_DIR}" UKEMI_TEST_SHARED_DIR="${UKEMI_SHARED_DIR}")
  add_dependencies(standing_posture_tests ukemi)
  gtest_discover_tests(standing_posture_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
