# The robot-side file of the fall controller (fall_controller.txt: torso, shoulders, landing
# limbs, arms, posture offsets, capsules), read against a RobotModel.
add_library(ukemi_controller_robot fall_robot.cc fall_robot_draft.cc capsule_draft.cc joint_roles.cc
            servo_gains.cc standing_posture.cc)
target_include_directories(ukemi_controller_robot PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_robot PUBLIC ukemi_controller_wbc ukemi_engine_types
                      PRIVATE ukemi_controller_geometry fmt::fmt ukemi_warnings)
