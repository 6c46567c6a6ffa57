# The public C++ API (include/ukemi/, docs/library.md): load a scenario, check it, simulate it
# with a built-in strategy, an external controller or a caller's ControlHook, write the
# standard outputs and plots; compare strategies, run and merge sweeps, the 1-DoF gains. The
# `ukemi` tool (cli/) is a client of it. Exported as ukemi::ukemi.
# Strategy name → built-in controller (api/simulate.cc).
add_library(ukemi_builtin_controllers control_hook_factory.cc)
target_include_directories(ukemi_builtin_controllers PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_builtin_controllers
  PUBLIC ukemi_controller ukemi_engine PRIVATE ukemi_controller_fall ukemi_warnings)

include(GNUInstallDirs)
configure_file(${UKEMI_SOURCE_DIR}/include/ukemi/version.h.in
               ${CMAKE_BINARY_DIR}/include/ukemi/version.h @ONLY)

add_library(ukemi_api
  controller_registry.cc
  data_dirs.cc
  loaded_scene.cc
  outputs.cc
  simulate.cc
  version.cc
  exit_code.cc
  parallel.cc
  out_dirs.cc
  strategies.cc
  plots.cc
  run_and_write.cc
  check_scene.cc
  standing_checks.cc
  prechecks.cc
  compare.cc
  sweep.cc
  sweep_merge.cc
  gains1d.cc
  robot_init.cc
)
set_target_properties(ukemi_api PROPERTIES EXPORT_NAME ukemi)
target_include_directories(ukemi_api PUBLIC
  $<BUILD_INTERFACE:${UKEMI_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ukemi>)
target_compile_definitions(ukemi_api PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
target_link_libraries(ukemi_api
  PUBLIC ukemi_report ukemi_expect ukemi_dsl ukemi_controller ukemi_engine
  PRIVATE ukemi_builtin_controllers ukemi_sweep ukemi_plot ukemi_report_html ukemi_controller_gains
    ukemi_controller_robot ukemi_warnings
    fmt::fmt nlohmann_json::nlohmann_json)
if(TARGET ukemi_render)
  target_link_libraries(ukemi_api PRIVATE ukemi_render)
  target_compile_definitions(ukemi_api PRIVATE UKEMI_HAVE_RENDER=1)
endif()
add_library(ukemi::ukemi ALIAS ukemi_api)
