# Fall-singularity measures (thesis §2.2: Def. 1 and Eq. 2.1). Pure Eigen.
add_library(ukemi_controller_singularity STATIC singularity.cc)
target_include_directories(ukemi_controller_singularity PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_controller_singularity PUBLIC Eigen3::Eigen PRIVATE ukemi_warnings)
