# The 1-dof analysis of the post-impact gains (thesis §3.3.1): closed forms (one_dof) and the
# off-line NLP of Eq. 3.20 solved with Ipopt (one_dof_nlp).
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(ukemi_controller_gains STATIC one_dof.cc one_dof_nlp.cc)
target_include_directories(ukemi_controller_gains PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_gains
  PUBLIC Eigen3::Eigen
  PRIVATE ukemi_warnings PkgConfig::IPOPT)

# The post-impact adaptive-gain QP (§3.3.2, Eq. 3.21–3.26): the whole-body QP extended with the
# PD gains of the impact-absorbing joints.
add_library(ukemi_controller_adaptive adaptive_qp.cc)
target_include_directories(ukemi_controller_adaptive PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_adaptive
  PUBLIC ukemi_controller_tasks ukemi_controller_qp ukemi_controller_wbc
  PRIVATE ukemi_warnings)
