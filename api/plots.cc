#include "ukemi/plots.h"

#include <fmt/format.h>

#include <exception>

#include "plot/run_plots.h"

namespace ukemi {

PlotStatus WritePlots(const RunResult& result, const std::string& dir) {
  PlotStatus status;
  status.ok = true;
  if (!result.simulated || !result.robot) return status;
  try {
    status.files = WriteRunPlots(dir, result.recording, *result.robot, result.roles);
  } catch (const std::exception& e) {
    status.ok = false;
    status.messages = fmt::format("error: cannot write the plots: {}\n", e.what());
  }
  return status;
}

}  // namespace ukemi
