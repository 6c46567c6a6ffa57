# Landing-point search (thesis §3.2.1): one SearchLanding tick among ~500 and 100 surfaces,
# and the arm-workspace hull build from 2000 points. See docs/benchmarks.md.
add_executable(landing_bench ${CMAKE_CURRENT_LIST_DIR}/landing_bench.cc)
target_include_directories(landing_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_link_libraries(landing_bench PRIVATE benchmark::benchmark ukemi_controller_landing
                      ukemi_warnings)
