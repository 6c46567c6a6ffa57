# The fall controller (thesis chapters 2–4), one folder per stage of the pipeline:
# qp/ (the one QP interface and its backends) → detection/ → landing/ → tasks/ + wbc/ →
# reshaping/ → the strategies. Nothing here includes Simbody: the robot is a RobotModel.
foreach(part qp detection landing singularity gains tasks wbc reshaping fall)
  add_subdirectory(${part})
endforeach()
add_library(ukemi_controller strategies.cc)
target_include_directories(ukemi_controller PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller PUBLIC Eigen3::Eigen PRIVATE ukemi_warnings)
