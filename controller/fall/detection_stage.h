#pragma once
// The fall controller's detection stage (thesis §2.5, §2.3.1): standing, the chosen detector
// (controller/detection) watches the fall signals; from the detecting tick on, the fall
// direction d^f (Eq. 2.2) is estimated every tick.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/detection/detector.h"
#include "controller/detection/fall_direction.h"
#include "controller/landing/surface.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

/// The fall detector (controller/detection's MakeDetector).
struct DetectionConfig {
  std::string detector = "tilt";             ///< tilt, com, capture or freefall.
  std::optional<double> detector_threshold;  ///< In the detector's unit (MakeDetector).
};

class DetectionStage {
 public:
  /// `surfaces`: the scene's, kept by the caller for the stage's lifetime; `gravity` [m/s²].
  /// Throws std::invalid_argument for an unknown detector.
  DetectionStage(DetectionConfig config, const std::vector<PlanarSurface>& surfaces,
                 const Eigen::Vector3d& gravity);

  /// What the detectors see: the IMU's attitude as the torso's (x forward, z up), the CoM, the
  /// IMU's specific force, the loaded contacts' points and the support plane under the CoM.
  detection::FallSignals Signals(const SensorReadings& s) const;
  /// A standing tick: whether the detector fires now.
  bool Watch(const SensorReadings& s);
  /// The detecting tick: d^f starts from here; the event "fall detected: REASON" is logged.
  void Start(const SensorReadings& s, ControllerLog& log);
  /// d^f at this tick (Eq. 2.2), for the falling stages.
  const detection::FallDirection& Direction(const SensorReadings& s);
  /// When the fall was detected [s]; 0 before.
  double detection_time() const { return detection_time_; }

 private:
  DetectionConfig config_;
  const std::vector<PlanarSurface>& surfaces_;
  Eigen::Vector3d gravity_;
  std::unique_ptr<detection::FallDetector> detector_;
  detection::FallDirectionEstimator direction_;
  double detection_time_ = 0;
};

}  // namespace ukemi::fall
