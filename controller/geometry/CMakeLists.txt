# Computational geometry shared by the controller's stages: the 3-D convex hull as a canonical
# triangle mesh (CGAL::convex_hull_3, used by landing/ and polytopes/) and the 2-D convex hull by
# Andrew's monotone chain (used by detection/ and polytopes/), the closest point of a segment
# (detection/, landing/) and the closest points of two 3-D segments (wbc/, robot/). CGAL stays
# private to hull_mesh.cc.
find_package(CGAL CONFIG REQUIRED)
add_library(ukemi_controller_geometry STATIC
  hull_mesh.cc
  monotone_chain.cc
  segment.cc
)
target_include_directories(ukemi_controller_geometry PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_geometry PUBLIC Eigen3::Eigen
                      PRIVATE ukemi_warnings CGAL::CGAL)
