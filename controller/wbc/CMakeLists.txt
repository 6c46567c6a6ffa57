# The whole-body QP (§3.2): tasks and constraints into one qp::QpProblem.
add_library(ukemi_controller_wbc whole_body_qp.cc)
target_include_directories(ukemi_controller_wbc PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_wbc PUBLIC ukemi_controller_tasks ukemi_controller_qp
                      PRIVATE ukemi_controller_geometry ukemi_warnings)
