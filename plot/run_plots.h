#pragma once
// The PNG plots of `ukemi run --plots` and `ukemi compare --plots` (docs/plots.md, file names in
// docs/outputs.md), drawn with plot/. Every file is written atomically (NAME.tmp.<pid>, then
// renamed). Joint limits come from the run's RobotDescription (the lower/upper the engine's
// stop detection uses), torque limits from Recording::joint_effort (those of max_torque_ratio).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "controller/robot/joint_roles.h"
#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"

namespace ukemi {

/// Size of every plot [px].
inline constexpr int kRunPlotWidth = 800;
inline constexpr int kRunPlotHeight = 600;

/// How many joints the plots fall back to when the robot has no fall-controller file.
inline constexpr size_t kFallbackPlottedJoints = 12;

/// Indices (in Recording::joint_names) of the `n` joints whose angle moved most over the
/// recording (max q - min q), in recording order; every joint when it has n or fewer.
std::vector<size_t> LargestExcursionJoints(const Recording& recording, size_t n);

/// Indices (in Recording::joint_names) of the joints `run --plots` draws, in recording order:
/// JointRoles::plotted when the roles are known, else LargestExcursionJoints(recording,
/// kFallbackPlottedJoints).
std::vector<size_t> PlottedJoints(const Recording& recording, const JointRoles& roles);

/// The knee of the comparison plot: the right knee of the roles (else the left); nullopt when
/// the roles name none the recording has.
std::optional<size_t> KneeJoint(const Recording& recording, const JointRoles& roles);

/// `name` with every character other than A-Z, a-z, 0-9, '_', '-' and '.' replaced by '_'.
std::string FileNamePart(const std::string& name);

/// Writes the standard set of one run into `dir`: plot_imu.png, plot_com_speed.png,
/// plot_q_<JOINT>.png and plot_tau_<JOINT>.png per PlottedJoints(), plot_K.png, plot_B.png,
/// plot_KB.png (the K–B plane). The joints are PlottedJoints(recording, roles).
/// Returns the file names written, in that order. Throws std::runtime_error (a file cannot be
/// written); the files written before stay.
std::vector<std::string> WriteRunPlots(const std::string& dir, const Recording& recording,
                                       const RobotDescription& robot, const JointRoles& roles);

/// One strategy's run in a comparison.
struct StrategyRecording {
  std::string strategy;
  const Recording* recording = nullptr;
  const RobotDescription* robot = nullptr;
  const JointRoles* roles = nullptr;  ///< nullptr: unknown (the fallbacks).
};

/// The overlays of `compare --plots` in `dir`: plot_knee.png (KneeJoint() of each run, the
/// first such run's limits; when no run's roles name a knee, the joint of the largest
/// excursion of the first run, named in the title), plot_imu_z.png, and, for a strategy named
/// "adaptive", plot_adaptive_K.png, plot_adaptive_B.png, plot_adaptive_tau.png (the right leg
/// of its roles, JointRoles::leg; without roles its 3 joints of largest excursion). Runs
/// without a recording are left out. Returns the file names written. Throws
/// std::runtime_error.
std::vector<std::string> WriteComparePlots(const std::string& dir,
                                           const std::vector<StrategyRecording>& runs);

}  // namespace ukemi
