add_library(ukemi_controller strategies.cc)
target_include_directories(ukemi_controller PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller PUBLIC Eigen3::Eigen PRIVATE ukemi_warnings)
