# Reshaping targets of the pre-impact phase (§2.3, Fig. 2.4–2.6, Eq. 2.3): pure geometry.
add_library(ukemi_controller_reshaping arm_reshaping.cc)
target_include_directories(ukemi_controller_reshaping PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_reshaping PUBLIC Eigen3::Eigen PRIVATE ukemi_warnings)
