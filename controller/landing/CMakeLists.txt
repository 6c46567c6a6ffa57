# Landing-point search of the fall controller (thesis §3.2.1): the stick model, the shoulders'
# circles, MPIP/BIP, the arm-workspace polyhedra and the selection rule. Pure geometry: no
# Simbody, no robot model. The convex hulls come from controller/geometry.
add_library(ukemi_controller_landing STATIC
  stick.cc
  impact.cc
  workspace.cc
  search.cc
)
target_include_directories(ukemi_controller_landing PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_landing PUBLIC Eigen3::Eigen
                      PRIVATE ukemi_controller_geometry ukemi_warnings)

