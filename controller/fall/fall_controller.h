#pragma once
// The thesis's fall controller as a ControlHook (chapter 2 and §3.1–3.2): every control tick,
//
//   standing ──detect──▶ falling ──first new contact──▶ impact ──CoM speed < 1 cm/s──▶ rest
//
// runs the stages of its phase, each a class of its own with its own state:
// - standing: DetectionStage watches the fall signals (the servos hold the initial posture);
//   ImpactStage keeps the limbs' velocity histories warm;
// - falling: DetectionStage's fall direction d^f (Eq. 2.2), ReshapingStage's targets (§2.3,
//   §3.2.1–3.2.2), ImpactStage's prediction (§3.5.1), ComplianceStage's gains before the
//   impact, and WholeBodyStep's QP (controller/wbc), integrated into the servos' references;
// - impact: ImpactStage freezes the references and measures the fall-singularity angles (Def. 1,
//   Eq. 2.1); ComplianceStage applies the gain strategy (§3.3, with PreviewStage under
//   adaptive_mpc, chapter 4); the hands still in the air keep reshaping; RestStage watches the
//   CoM's speed;
// - rest: RestStage: the standard whole-body QP and the gains' ramp back to the stable set
//   (§3.5.2, §4.4, gain_ramp.h).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "controller/fall/compliance_stage.h"
#include "controller/fall/detection_stage.h"
#include "controller/fall/fall_controller_config.h"
#include "controller/fall/fall_weights.h"
#include "controller/fall/impact_stage.h"
#include "controller/fall/preview_stage.h"
#include "controller/fall/reshaping_stage.h"
#include "controller/fall/rest_stage.h"
#include "controller/fall/servo_references.h"
#include "controller/fall/whole_body_step.h"
#include "controller/robot/fall_robot.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

class FallController final : public ControlHook {
 public:
  /// `model` at the initial state (workspaces are sampled from it); `surfaces` the scenario's.
  /// Throws std::invalid_argument for an unknown detector or QP backend.
  FallController(FallControllerConfig config, FallRobot robot, std::vector<PlanarSurface> surfaces,
                 const RobotModel& model);
  ~FallController() override;
  FallController(const FallController&) = delete;  // The stages refer to its members.
  FallController& operator=(const FallController&) = delete;

  void Tick(const SensorReadings& sensors, const RobotModel& model, ServoCommand& cmd) override;
  std::string phase() const override { return phase_; }
  void Finish(ControllerLog& log) override;

  const landing::ArmWorkspace& workspace(int side) const { return reshaping_.workspace(side); }
  /// The hand-position and arm-direction tasks of side 0 (left) or 1 (right), for inspection;
  /// null before a fall is detected.
  const tasks::PositionTask* hand_task(int side) const { return reshaping_.hand_task(side); }
  const tasks::DirectionTask* arm_task(int side) const { return reshaping_.arm_task(side); }

 private:
  enum class Phase { kStanding, kFalling, kImpact, kRest };
  void SetPhase(Phase p);
  /// The detecting tick's start of the fall: references, stable gains, supports, d^f, tasks.
  void StartFall(const SensorReadings& s, const RobotModel& model, const ServoCommand& cmd);
  /// A falling tick without an impact cue: d^f, reshaping, prediction, gains, QP.
  void Fall(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd);
  /// The first impact: the references freeze, the landed limbs comply.
  void Impact(const SensorReadings& s, const RobotModel& model, detection::ImpactCue cue,
              double cue_size, ServoCommand& cmd);
  /// An impact-phase tick: later limbs, compliance, airborne hands, the rest criterion.
  void AfterImpact(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd);
  /// The landed limbs' compliance and, under the adaptive strategies, the adaptive QP.
  void Comply(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd);
  /// A rest-phase tick (§3.5.2, §4.4).
  void Rest(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd);
  void Log(const SensorReadings& s);

  FallControllerConfig config_;
  FallRobot robot_;
  std::vector<PlanarSurface> surfaces_;
  ControllerLog log_;
  DetectionStage detection_;
  WholeBodyStep wbc_;
  ImpactStage impact_;
  ComplianceStage compliance_;
  std::unique_ptr<PreviewStage> preview_;  ///< adaptive_mpc only.
  ReshapingStage reshaping_;
  RestStage rest_;
  ServoReferences refs_;

  Phase phase_enum_ = Phase::kStanding;
  std::string phase_ = "standing";
  int tick_ = 0;
  double last_time_to_impact_ = INFINITY;
};

}  // namespace ukemi::fall
