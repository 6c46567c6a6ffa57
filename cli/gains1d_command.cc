#include "cli/gains1d_command.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "cli/command_options.h"

namespace ukemi {

namespace {

/// A CLI11 check: a finite number, above `above` when given (CheckNumber).
std::function<std::string(const std::string&)> Number(const std::string& flag,
                                                      std::optional<double> above = {}) {
  return [=](const std::string& text) { return CheckNumber(flag, text, above); };
}

}  // namespace

CLI::App* AddGains1dCommand(CLI::App& app, Gains1dProblem& o) {
  CLI::App* cmd = app.add_subcommand(
      "gains1d", "Constant PD gains K, B of the 1-dof impact analysis (thesis Eq. 3.20)");
  cmd->add_option("--mass", o.mass_kg, "Mass m [kg] (> 0)")
      ->required()
      ->check(Number("--mass", 0.0), "POSITIVE")
      ->type_name("KG");
  cmd->add_option("--v0", o.v0_mps, "Velocity just after the impact [m/s] (thesis: -5)")
      ->required()
      ->check(Number("--v0"), "FINITE")
      ->type_name("M/S");
  cmd->add_option("--zmin", o.z_min_m, "Lower joint limit [m], z(0) = 0 (thesis: -0.5)")
      ->required()
      ->check(Number("--zmin"), "FINITE")
      ->type_name("M");
  cmd->add_option("--fmax", o.f_max_N, "Force limit |f| <= FMAX [N] (thesis: 60)")
      ->required()
      ->check(Number("--fmax", 0.0), "POSITIVE")
      ->type_name("N");
  cmd->add_option("--zmax", o.z_max_m, "Upper joint limit [m] (default none)")
      ->check(Number("--zmax"), "FINITE")
      ->type_name("M");
  cmd->add_option("--plot", o.plot_path,
                  "Draw the K-B plane with the constraint regions (Fig. 3.7)")
      ->type_name("FILE.png");
  return cmd;
}

ExitCode Gains1dCommand(const Gains1dProblem& problem) {
  const Gains1dResult r = SolveGains1d(problem);
  std::fputs(r.report.c_str(), stdout);
  std::fflush(stdout);
  if (!r.plot_written.empty()) std::fprintf(stderr, "wrote %s\n", r.plot_written.c_str());
  if (!r.error.empty()) std::fprintf(stderr, "ukemi gains1d: error: %s\n", r.error.c_str());
  return r.code;
}

}  // namespace ukemi
