# Fall detectors, fall direction (Eq. 2.2) and impact prediction (§3.5.1): pure computation
# on plain inputs (FallSignals, LimbState, PlanarSurface), no robot model, no Simbody.
add_library(ukemi_controller_detection STATIC
  fall_signals.cc
  support_polygon.cc
  detector.cc
  fall_direction.cc
  impact_prediction.cc
  impact_cues.cc
)
target_include_directories(ukemi_controller_detection PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_detection PUBLIC Eigen3::Eigen
                      PRIVATE ukemi_controller_geometry ukemi_warnings)
