# sweep_bench: runs/s of a 100-run `ukemi sweep` (--jobs 1 vs 2) and `ukemi merge` of 10,000
# runs (docs/benchmarks.md). A plain timing program that spawns the built tool.
if(NOT TARGET ukemi)
  return()
endif()
add_executable(sweep_bench sweep_bench.cc)
target_include_directories(sweep_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(sweep_bench PRIVATE
  UKEMI_EXE="$<TARGET_FILE:ukemi>" UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
target_link_libraries(sweep_bench PRIVATE ukemi_sweep fmt::fmt ukemi_warnings)
add_dependencies(sweep_bench ukemi)
