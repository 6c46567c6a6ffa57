# The fall controller as a ControlHook: one class per stage (detection, reshaping, impact,
# compliance, preview, rest), the whole-body step they share, and the post-impact hook.
add_library(ukemi_controller_fall
  fall_controller.cc fall_weights.cc contacts.cc whole_body_step.cc detection_stage.cc
  reshaping_stage.cc impact_stage.cc compliance_stage.cc preview_stage.cc rest_stage.cc
  adaptive_step.cc post_impact_hook.cc environment.cc)
target_include_directories(ukemi_controller_fall PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_fall
  PUBLIC ukemi_controller_robot ukemi_controller_wbc ukemi_controller_detection
         ukemi_controller_landing ukemi_controller_singularity ukemi_controller_reshaping
         ukemi_controller_adaptive ukemi_controller_preview ukemi_controller_qp ukemi_engine_types
  PRIVATE ukemi_warnings)
