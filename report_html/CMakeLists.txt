# report.html: one self-contained page per run, comparison and sweep (docs/outputs.md "The
# report"). The JavaScript comes from Debian's libjs-three and libjs-chart.js, inlined at build
# time; nothing of theirs is in the repository.
set(UKEMI_THREE_JS /usr/share/javascript/three/three.min.js CACHE FILEPATH
    "three.js (Debian's libjs-three)")
set(UKEMI_ORBIT_CONTROLS_JS /usr/share/javascript/three/examples/js/controls/OrbitControls.js
    CACHE FILEPATH "three.js's OrbitControls (Debian's libjs-three)")
set(UKEMI_CHART_JS /usr/share/javascript/chart.js/chart.min.js CACHE FILEPATH
    "Chart.js (Debian's libjs-chart.js)")
foreach(_js IN ITEMS ${UKEMI_THREE_JS} ${UKEMI_ORBIT_CONTROLS_JS} ${UKEMI_CHART_JS})
  if(NOT EXISTS ${_js})
    message(FATAL_ERROR "${_js} not found: install libjs-three and libjs-chart.js "
                        "(scripts/setup.sh)")
  endif()
endforeach()

set(_names three orbit_controls chart page_js page_css)
set(_files ${UKEMI_THREE_JS} ${UKEMI_ORBIT_CONTROLS_JS} ${UKEMI_CHART_JS}
    ${CMAKE_CURRENT_SOURCE_DIR}/page.js ${CMAKE_CURRENT_SOURCE_DIR}/page.css)
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cc)
add_custom_command(
  OUTPUT ${_generated}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_generated} "-DNAMES=${_names}" "-DFILES=${_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the report page's scripts"
  VERBATIM)

add_library(ukemi_report_html
  page_data.cc
  report_page.cc
  ${_generated}
)
target_include_directories(ukemi_report_html PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_report_html
  PUBLIC ukemi_report ukemi_engine nlohmann_json::nlohmann_json
  PRIVATE ukemi_warnings)
