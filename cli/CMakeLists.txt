# The `ukemi` tool (docs/cli.md): build/bin/ukemi, a client of the public API (api/).
add_library(ukemi_cli
  exit_status.cc
  interrupt.cc
  progress_bar.cc
  search_dirs.cc
  ordered_parallel.cc
  command_options.cc
  scene_runner.cc
  run_command.cc
  check_command.cc
  compare_command.cc
  sweep_progress.cc
  sweep_command.cc
  merge_command.cc
  gains1d_command.cc
)
target_include_directories(ukemi_cli PUBLIC ${UKEMI_SOURCE_DIR})
target_compile_definitions(ukemi_cli PRIVATE UKEMI_SOURCE_DIR="${UKEMI_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(ukemi_cli
  PUBLIC ukemi_api ukemi_sweep ukemi_report ukemi_expect ukemi_dsl ukemi_controller
    ukemi_engine
  PRIVATE ukemi_warnings fmt::fmt Threads::Threads)
target_link_libraries(ukemi_cli PRIVATE ukemi_controller_gains ukemi_plot CLI11::CLI11)
if(TARGET ukemi_render)
  target_link_libraries(ukemi_cli PRIVATE ukemi_render)
  target_compile_definitions(ukemi_cli PRIVATE UKEMI_HAVE_RENDER=1)
endif()

add_executable(ukemi main.cc)
target_link_libraries(ukemi PRIVATE ukemi_cli CLI11::CLI11 ukemi_warnings)
