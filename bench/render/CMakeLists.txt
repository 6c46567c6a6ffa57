add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE ukemi_render ukemi_warnings benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
