# Controller benchmarks (docs/benchmarks.md): QP backends, landing search, one control tick.
foreach(part qp landing tick)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
