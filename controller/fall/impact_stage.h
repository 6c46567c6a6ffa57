#pragma once
// The fall controller's impact stage (thesis §3.5.1, §2.2): the impact prediction of every
// landing limb, the impact cues, which contacts are impacts and which limb each belongs to, the
// fall-singularity measures at each limb's first contact (Def. 1, Eq. 2.1), and, after the first
// impact, which joints keep moving (the arms of hands still in the air) and which freeze.
#include <Eigen/Core>
#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "controller/detection/impact_cues.h"
#include "controller/detection/impact_prediction.h"
#include "controller/fall/servo_references.h"
#include "controller/landing/surface.h"
#include "controller/robot/fall_robot.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

/// After the first impact (docs/controller.md, Phases).
struct ImpactConfig {
  /// The hands still in the air keep reshaping this long after the first impact [s].
  double reshape_after_impact_s = 0.3;
  /// Meanwhile their arms' joints keep this far from their stops: the damped band's safety and
  /// interaction distances (wbc::WbcSettings) [rad].
  double airborne_limit_safety = 0.1, airborne_limit_interaction = 0.3;
};

class ImpactStage {
 public:
  /// `robot` and `surfaces` kept by the caller for the stage's lifetime; `model` names the
  /// joints of the robot file's arms; `gravity` [m/s²].
  ImpactStage(ImpactConfig config, const FallRobot& robot,
              const std::vector<PlanarSurface>& surfaces, const RobotModel& model,
              const Eigen::Vector3d& gravity);

  const ImpactConfig& config() const { return config_; }

  /// The bodies touching at detection are supports: their contacts are not impacts.
  void RecordSupports(const SensorReadings& s);
  /// A loaded contact on a body that was not supporting the robot at detection.
  bool IsImpact(const ContactSample& c) const;
  /// This tick's impact cue (detection::ImpactCues: force sensors, IMU; not the encoders). Only
  /// `falling` counts impact contacts; standing, the cues keep their previous sample. `size`:
  /// the cue's value [N or m/s² in one period].
  detection::ImpactCue UpdateCues(const SensorReadings& s, bool falling, double* size);

  /// §3.5.1: every landing limb's time to its first contact; returns the earliest [s] (inf:
  /// none). `exact`: velocities from the Jacobians (falling), else finite differences of the
  /// positions (standing, to keep the histories warm).
  double PredictImpact(const SensorReadings& s, const RobotModel& model, bool exact);
  /// The last prediction, and the limb name of each of its entries.
  const detection::ImpactPrediction& prediction() const { return prediction_; }
  const std::vector<std::string>& prediction_names() const { return prediction_names_; }

  /// The landing limb a contact belongs to: among the limbs whose chain holds the contact's
  /// body, the one whose impact point is nearest; when no chain holds it (a finger, the torso),
  /// the limb whose impact point is nearest the contact, within 15 cm; nullptr if none.
  const Limb* LimbOf(const SensorReadings& s, const RobotModel& model,
                     const ContactSample& c) const;

  /// The first impact at `s`: its time, q_impact ← q_ref, the singularity measures and the
  /// event "impact (CUE: SIZE UNIT)".
  void Begin(const SensorReadings& s, const RobotModel& model, detection::ImpactCue cue,
             double size, ServoReferences& refs, ControllerLog& log);
  /// Def. 1 for each limb at its first impact contact, Eq. 2.1 over several impacting limbs;
  /// logged, and the least angle kept in log.min_singularity_angle_deg [deg].
  void MeasureSingularity(const SensorReadings& s, const RobotModel& model, ControllerLog& log);
  /// MeasureSingularity for the limbs landing within 0.3 s of the first impact.
  void MeasureLaterLimbs(const SensorReadings& s, const RobotModel& model, ControllerLog& log);
  /// Whether the hand of side 0 (left) or 1 (right) has had its impact measured.
  bool HandLanded(int side) const;
  std::array<bool, 2> HandsLanded() const { return {HandLanded(0), HandLanded(1)}; }
  /// Hands with a landing to reach (`has_landing`, per side) that have not landed, within
  /// reshape_after_impact_s of the first impact.
  bool HandsInTheAir(double t, const std::array<bool, 2>& has_landing) const;
  /// Every joint but an airborne hand's arm back to its reference at the impact (q̇_ref 0).
  void HoldAllButAirborneArms(const std::array<bool, 2>& has_landing, ServoReferences& refs) const;
  double impact_time() const { return impact_time_; }

 private:
  bool HandAirborne(int side, const std::array<bool, 2>& has_landing) const;

  ImpactConfig config_;
  const FallRobot& robot_;
  Eigen::Vector3d gravity_;
  detection::ImpactPredictor predictor_;
  detection::ImpactCues cues_;
  detection::ImpactPrediction prediction_;
  std::vector<std::string> prediction_names_;
  std::map<std::string, std::pair<double, Eigen::Vector3d>> limb_history_;  ///< Last (t, p).
  std::vector<bool> support_at_detection_;                                  ///< Per contact body.
  std::vector<int> airborne_arm_joint_;  ///< Per joint: 1 left arm, 2 right arm, 0 neither.
  std::set<std::string> measured_;       ///< Limbs whose impact singularity angle is measured.
  double impact_time_ = 0;
};

}  // namespace ukemi::fall
