# Tests of controller/: each stage in its own folder, run without a World where they can.
foreach(part geometry qp detection landing singularity gains tasks wbc reshaping polytopes preview robot
             fall)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# No controller library links Simbody: a probe links every library target defined under
# controller/ (found from the directories, so a new stage is covered without editing this list)
# and link_test.sh reads its link line.
add_executable(controller_link_probe link_probe.cc)
target_link_libraries(controller_link_probe PRIVATE ukemi_warnings)
file(GLOB _controller_dirs LIST_DIRECTORIES true ${UKEMI_SOURCE_DIR}/controller/*)
foreach(_dir ${UKEMI_SOURCE_DIR}/controller ${_controller_dirs})
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    get_property(_targets DIRECTORY ${_dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(_t ${_targets})
      get_target_property(_type ${_t} TYPE)
      if(_type MATCHES "LIBRARY$")
        target_link_libraries(controller_link_probe PRIVATE ${_t})
      endif()
    endforeach()
  endif()
endforeach()
if(TARGET ukemi)
  add_test(NAME controller.links_no_simbody
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/link_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(controller.links_no_simbody PROPERTIES LABELS "layout")
endif()
