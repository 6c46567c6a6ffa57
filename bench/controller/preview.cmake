# The chapter-4 preview (controller/preview): the FDQP on 4 contacts × 3–32 vertices and one
# N = 15 CoM LMPC (3 inputs, an 8-facet force polytope per step: 120 rows), per backend.
add_executable(preview_bench ${CMAKE_CURRENT_LIST_DIR}/preview_bench.cc)
target_include_directories(preview_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_link_libraries(preview_bench PRIVATE benchmark::benchmark ukemi_controller_fdqp
                      ukemi_controller_lmpc ukemi_warnings)

# One whole preview on hrp4like at a wall (4 polytopes + FDQP + 4 LMPCs), 1 and 4 threads.
add_executable(preview_plan_bench ${CMAKE_CURRENT_LIST_DIR}/preview_plan_bench.cc)
target_include_directories(preview_plan_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(preview_plan_bench PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
target_link_libraries(preview_plan_bench PRIVATE benchmark::benchmark ukemi_controller_preview
                      ukemi_controller_polytopes ukemi_engine ukemi_warnings)
