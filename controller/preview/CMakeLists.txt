# The chapter-4 preview (thesis §4.2–4.3, Appendix B): the force-distribution QP (FDQP,
# Eq. 4.16–4.25) and the condensed linear MPC with the CoM model of Eq. 4.26–4.31. One library
# per module; both solve through controller/qp.
add_library(ukemi_controller_lmpc STATIC lmpc.cc)
target_include_directories(ukemi_controller_lmpc PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_lmpc PUBLIC Eigen3::Eigen ukemi_controller_qp
                      PRIVATE ukemi_warnings)

add_library(ukemi_controller_fdqp STATIC force_distribution.cc)
target_include_directories(ukemi_controller_fdqp PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_fdqp PUBLIC Eigen3::Eigen ukemi_controller_qp
                      PRIVATE ukemi_warnings)

# The preview itself (Fig. 4.3): per-contact polytopes and LMPCs on the thread pool of
# engine/common/thread_pool.h around the FDQP, combined into the CoM trajectory the adaptive
# QP tracks (Eq. 4.31).
add_library(ukemi_controller_preview STATIC preview.cc)
target_include_directories(ukemi_controller_preview PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_preview
  PUBLIC ukemi_controller_fdqp ukemi_controller_lmpc ukemi_controller_qp ukemi_engine_types
  PRIVATE ukemi_controller_polytopes ukemi_warnings)
