# Expectations and metrics evaluated on a recorded run (DESIGN.md §3–4).
add_library(ukemi_expect
  metrics.cc
  evaluate_expectations.cc
)
target_include_directories(ukemi_expect PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_expect
  PUBLIC ukemi_engine Eigen3::Eigen
  PRIVATE ukemi_warnings fmt::fmt)
