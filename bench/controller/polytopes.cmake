# Contact-force polytopes (thesis §4.1.1, Eq. 4.6–4.8): the 3-D hull of 64 and 128 points, the
# box image of 6 and 7 joints, the friction-cone intersection, and ComputeContactPolytope for
# hrp4like's four limbs kneeling just after landing.
add_executable(polytope_bench ${CMAKE_CURRENT_LIST_DIR}/polytope_bench.cc)
target_include_directories(polytope_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(polytope_bench PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
target_link_libraries(polytope_bench PRIVATE benchmark::benchmark ukemi_controller_polytopes
                      ukemi_engine ukemi_warnings)
