# Torque-limited contact-force polytopes (thesis §4.1.1, Eq. 4.2–4.8, Appendix A): the image of
# a torque box under F = C τ + d, its H-representation, the friction cone and their
# intersection (polytope.cc, zonotope.cc, intersect.cc: pure geometry), and C, d of one limb
# from a RobotModel (limb_polytope.cc). The 3-D and 2-D hulls come from controller/geometry.
add_library(ukemi_controller_polytopes STATIC
  polytope.cc zonotope.cc intersect.cc limb_polytope.cc)
target_include_directories(ukemi_controller_polytopes PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_polytopes PUBLIC Eigen3::Eigen
                      PRIVATE ukemi_controller_geometry ukemi_warnings)
