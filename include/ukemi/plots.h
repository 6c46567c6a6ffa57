#pragma once
// The PNG plots of a run (docs/plots.md, file names in docs/outputs.md), as `ukemi run --plots`
// writes them: the IMU, the CoM speed, the plotted joints' angles and torques, the gains.
#include <string>
#include <vector>

#include "ukemi/run_result.h"

namespace ukemi {

struct PlotStatus {
  bool ok = false;                 ///< Every plot was written.
  std::vector<std::string> files;  ///< File names written (in the folder), in order.
  /// Why not ("error: cannot write the plots: ...\n"); empty when ok.
  std::string messages;
};

/// Writes the standard plots of a simulated result into `dir` (atomically, one file at a
/// time; those written before a failure stay). A result that was not simulated has no plots
/// (ok, no files).
PlotStatus WritePlots(const RunResult& result, const std::string& dir);

}  // namespace ukemi
