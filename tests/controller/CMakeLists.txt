# Tests of controller/: each stage in its own folder, run without a World where they can.
foreach(part qp detection landing singularity gains tasks wbc reshaping polytopes preview fall)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
