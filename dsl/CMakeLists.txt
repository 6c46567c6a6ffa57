# scenario text → Scenario (lang) → expectations on the recording (expect) → outputs (report)
# → sweeps of many variations (sweep) → the `ukemi` tool (cli).
foreach(part lang expect report sweep plot cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
