# The chapter-4 preview (controller/preview): the FDQP on 4 contacts × 3–32 vertices and one
# N = 15 CoM LMPC (3 inputs, an 8-facet force polytope per step: 120 rows), per backend.
add_executable(preview_bench ${CMAKE_CURRENT_LIST_DIR}/preview_bench.cc)
target_include_directories(preview_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_link_libraries(preview_bench PRIVATE benchmark::benchmark ukemi_controller_fdqp
                      ukemi_controller_lmpc ukemi_warnings)
