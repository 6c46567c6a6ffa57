# Tests mirror the source tree. Helpers shared by several test folders live in tests/common.
foreach(part layout image engine controller dsl expect report report_html plot sweep api cli faults
             scenes matrix install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(TARGET ukemi_render)
  add_subdirectory(render)
endif()
