# controller_tick_bench: one control tick of the fall controller and its scene cost, through
# the public API (docs/benchmarks.md).
add_executable(controller_tick_bench ${CMAKE_CURRENT_LIST_DIR}/controller_tick_bench.cc
               ${CMAKE_CURRENT_LIST_DIR}/tick_allocations.cc)
target_include_directories(controller_tick_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(controller_tick_bench PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
target_link_libraries(controller_tick_bench PRIVATE ukemi::ukemi ukemi_builtin_controllers
                      ukemi_controller_qp fmt::fmt ukemi_warnings)

# replay_bench: a strategy's run against the same fall replayed without its controller, so the
# real-time factor splits into the controller's compute and the fall's own integration cost.
add_executable(replay_bench ${CMAKE_CURRENT_LIST_DIR}/replay_bench.cc)
target_include_directories(replay_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(replay_bench PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
target_link_libraries(replay_bench PRIVATE ukemi::ukemi ukemi_builtin_controllers fmt::fmt
                      ukemi_warnings)
