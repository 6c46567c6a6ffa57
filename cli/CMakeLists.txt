# The `ukemi` tool (docs/cli.md): build/bin/ukemi, a client of the public API (include/ukemi/,
# api/): it parses the flags, draws the status line, handles Ctrl-C, prints and picks the exit
# code; everything else is the library's (cmake/layers.txt marks cli/ `public`).
add_library(ukemi_cli
  interrupt.cc
  status_line.cc
  command_options.cc
  run_command.cc
  check_command.cc
  compare_command.cc
  sweep_command.cc
  merge_command.cc
  gains1d_command.cc
  robot_command.cc
)
target_include_directories(ukemi_cli PUBLIC ${UKEMI_SOURCE_DIR})
target_link_libraries(ukemi_cli
  PUBLIC ukemi_api
  PRIVATE ukemi_warnings fmt::fmt CLI11::CLI11)

add_executable(ukemi main.cc)
target_link_libraries(ukemi PRIVATE ukemi_cli CLI11::CLI11 ukemi_warnings)
