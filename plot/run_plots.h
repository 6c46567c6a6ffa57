#pragma once
// The PNG plots of `ukemi run --plots` and `ukemi compare --plots` (docs/plots.md, file names in
// docs/outputs.md), drawn with plot/. Every file is written atomically (NAME.tmp.<pid>, then
// renamed). Joint limits come from the run's RobotDescription (the lower/upper the engine's
// stop detection uses), torque limits from Recording::joint_effort (those of max_torque_ratio).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"

namespace ukemi {

/// Size of every plot [px].
inline constexpr int kRunPlotWidth = 800;
inline constexpr int kRunPlotHeight = 600;

/// Name parts of the joints `run --plots` draws (case-insensitive "contains").
const std::vector<std::string>& PlottedJointPatterns();

/// Indices (in Recording::joint_names) of the joints whose name contains one of
/// PlottedJointPatterns(), in recording order; every joint when none does.
std::vector<size_t> PlottedJoints(const Recording& recording);

/// The knee of the comparison plot and of the table's "knee stop hit": the joint named
/// R_KNEE_P, else the first whose name contains KNEE (case-insensitive); nullopt if none.
std::optional<size_t> KneeJoint(const Recording& recording);

/// `name` with every character other than A-Z, a-z, 0-9, '_', '-' and '.' replaced by '_'.
std::string FileNamePart(const std::string& name);

/// Writes the standard set of one run into `dir`: plot_imu.png, plot_com_speed.png,
/// plot_q_<JOINT>.png and plot_tau_<JOINT>.png per PlottedJoints(), plot_K.png, plot_B.png,
/// plot_KB.png (the K–B plane).
/// Returns the file names written, in that order. Throws std::runtime_error (a file cannot be
/// written); the files written before stay.
std::vector<std::string> WriteRunPlots(const std::string& dir, const Recording& recording,
                                       const RobotDescription& robot);

/// One strategy's run in a comparison.
struct StrategyRecording {
  std::string strategy;
  const Recording* recording = nullptr;
  const RobotDescription* robot = nullptr;
};

/// The overlays of `compare --plots` in `dir`: plot_knee.png (KneeJoint() of each run, the
/// first run's limits; skipped when no run has a knee), plot_imu_z.png, and, for a strategy
/// named "adaptive", plot_adaptive_K.png, plot_adaptive_B.png, plot_adaptive_tau.png (R_HIP_P,
/// R_KNEE_P, R_ANKLE_P, those the robot has; skipped when it has none). Runs without a
/// recording are left out. Returns the file names written. Throws std::runtime_error.
std::vector<std::string> WriteComparePlots(const std::string& dir,
                                           const std::vector<StrategyRecording>& runs);

}  // namespace ukemi
