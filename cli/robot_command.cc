#include "cli/robot_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "ukemi/data_dirs.h"

namespace ukemi {

CLI::App* AddRobotInitCommand(CLI::App& app, RobotInitOptions& o) {
  CLI::App* robot = app.add_subcommand("robot", "Work with a robot's own files");
  robot->require_subcommand(1);
  CLI::App* init = robot->add_subcommand(
      "init", "Draft a robot's fall_controller.txt, standing posture, gains and scenes");
  init->add_option("urdf", o.urdf, "The robot's URDF, as published")
      ->required()
      ->type_name("ROBOT.urdf");
  init->add_option("--srdf", o.srdf,
                   "The SRDF whose <rotor_params> give the armature (default: the one beside "
                   "the URDF)")
      ->type_name("FILE.srdf");
  init->add_option("--repair", o.repair_inertia,
                   "Repair impossible inertias of moving bodies (docs/robots.md)")
      ->transform([](const std::string& what) {
        if (what != "inertia")
          throw CLI::ValidationError("--repair expects 'inertia', got '" + what + "'");
        return std::string("true");
      })
      ->type_name("inertia");
  init->add_option("-o,--out", o.out_dir, "Where to write (default: the URDF's folder)")
      ->type_name("DIR");
  init->add_flag("--force", o.force, "Replace files that exist");
  return init;
}

ExitCode RobotInitCommand(RobotInitOptions options) {
  options.search_dirs = StandardRobotDirs();
  const RobotInitResult r = InitRobot(options);
  for (const std::string& note : r.notes) std::printf("note: %s\n", note.c_str());
  for (const std::string& file : r.files) std::printf("wrote %s\n", file.c_str());
  std::fflush(stdout);
  if (!r.error.empty()) {
    // InputError::Format ends with a newline; a plain reason does not.
    const bool formatted = r.error.find(": error: ") != std::string::npos;
    if (formatted)
      std::fputs(r.error.c_str(), stderr);
    else
      std::fprintf(stderr, "ukemi robot init: error: %s\n", r.error.c_str());
  }
  return r.code;
}

}  // namespace ukemi
