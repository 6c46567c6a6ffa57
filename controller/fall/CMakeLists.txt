# The fall controller as a ControlHook (detect → direction → landing → reshaping → QP →
# references → compliance, with adaptive_mpc's preview), with the robot-side file it reads.
add_library(ukemi_controller_fall
  fall_controller.cc reshape.cc impact.cc compliance.cc preview_step.cc post_impact_hook.cc
  environment.cc ../robot/fall_robot.cc)
target_include_directories(ukemi_controller_fall PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_fall
  PUBLIC ukemi_controller_wbc ukemi_controller_detection ukemi_controller_landing
         ukemi_controller_singularity ukemi_controller_reshaping ukemi_controller_adaptive
         ukemi_controller_preview ukemi_controller_qp ukemi_engine_types
  PRIVATE ukemi_warnings)
