#pragma once
// The data of a report page (docs/outputs.md "The report") as compact JSON: one run's verdicts,
// metrics, events and landings as summary.json says them, its plotted series, and its replay
// (one mesh list per body, quantized poses per body per frame, the surfaces, the contacts and
// the phase). page.js reads it; its encoding is documented there and in RunPageData below.
#include <nlohmann/json.hpp>
#include <vector>

#include "controller/robot/joint_roles.h"
#include "engine/render/video_spec.h"
#include "engine/robot/robot_description.h"
#include "engine/world/recording.h"
#include "engine/world/world_spec.h"
#include "report/run_report.h"

namespace ukemi {

/// One simulated run as a page shows it. The references must outlive the call.
struct PageRun {
  const RunReport& report;
  const Recording& recording;
  const RobotDescription& robot;
  const std::vector<SurfaceSpec>& surfaces;
  const JointRoles& roles;
  /// The scenario's video camera and size: the page's "video" view shows what `--snapshot`
  /// renders (the browser tests compare the two). Null: none.
  const VideoSpec* video = nullptr;
};

/// Position quantum of the replay's poses [m] (0.1 mm) and the scale of its unit quaternions.
inline constexpr double kPagePositionQuantum = 1e-4;
inline constexpr double kPageQuaternionScale = 32767;
/// The replay keeps at most this many frames per simulated second (every k-th sample).
inline constexpr double kPageReplayRate = 200;

/// The JSON of one run: {"summary" (summary.json's object), "expectations" (with "time"),
/// "t", "phases", "events", "series", "plots", "replay", "camera"}. "t" (in µs) and each series'
/// values are quantized integers, each the difference to the one before ({"e", "d"}: value =
/// integer × 10^e; a series keeps 4 significant digits of its largest magnitude). Throws
/// std::runtime_error when a visual's mesh file cannot be read.
nlohmann::ordered_json RunPageData(const PageRun& run);

}  // namespace ukemi
