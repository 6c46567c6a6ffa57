# The fall controller (thesis chapters 2–4), one folder per stage of the pipeline:
# geometry/ (convex hulls) and qp/ (the one QP interface and its backends) → detection/ → landing/ → tasks/ + wbc/ →
# reshaping/ → polytopes/ + preview/ → the strategies. Nothing here includes Simbody: the robot is
# a RobotModel.
# polytopes/ and preview/ (chapter 4) feed the post-impact stage in fall/.
foreach(part geometry qp detection landing singularity gains tasks wbc reshaping polytopes preview
             robot fall)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
add_library(ukemi_controller strategies.cc)
target_include_directories(ukemi_controller PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller PUBLIC Eigen3::Eigen PRIVATE ukemi_warnings)
