# Set-point tasks (Eq. 3.1–3.8) on the RobotModel interface.
add_library(ukemi_controller_tasks tasks.cc)
target_include_directories(ukemi_controller_tasks PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_tasks PUBLIC Eigen3::Eigen PRIVATE ukemi_warnings)
