# Controller benchmarks (docs/benchmarks.md): QP backends, landing search, one control tick,
# the chapter-4 preview (polytopes, FDQP, LMPC).
foreach(part qp landing tick polytopes preview)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()

# The post-impact adaptive-gain QP (§3.3.2) on hrp4like landed on knees and hands, per backend.
add_executable(adaptive_qp_bench adaptive_qp_bench.cc)
target_include_directories(adaptive_qp_bench PRIVATE ${UKEMI_SOURCE_DIR})
target_compile_definitions(adaptive_qp_bench PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
target_link_libraries(adaptive_qp_bench PRIVATE benchmark::benchmark ukemi_controller_adaptive
                      ukemi_engine ukemi_warnings)
