# controller_tick_bench: one control tick of the fall controller and its scene cost, through
# the public API (docs/benchmarks.md).
add_executable(controller_tick_bench ${CMAKE_CURRENT_LIST_DIR}/controller_tick_bench.cc)
target_include_directories(controller_tick_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(controller_tick_bench PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
target_link_libraries(controller_tick_bench PRIVATE ukemi::ukemi fmt::fmt ukemi_warnings)
