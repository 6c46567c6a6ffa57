#pragma once
// One whole-body QP step of the fall controller (controller/wbc, Eq. 1.1, 3.9): the QP over a
// stage's tasks at the measured state, with the loaded contacts as supports, and its joint
// accelerations integrated into the servo references (docs/controller.md, The integrated
// references). The falling, airborne-arms and rest ticks use it, each with its limit bands.
#include <memory>
#include <string>
#include <vector>

#include "controller/fall/fall_controller_config.h"
#include "controller/fall/servo_references.h"
#include "controller/qp/qp.h"
#include "controller/robot/fall_robot.h"
#include "controller/tasks/tasks.h"
#include "controller/wbc/whole_body_qp.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

class WholeBodyStep {
 public:
  /// The joint-limit bands of a step: every joint's default band, the trunk's wider one
  /// (reaching for a raised top), the arms' wider one (hands in the air after the impact).
  enum class Bands { kDefault, kTrunk, kAirborne };

  /// Throws std::invalid_argument for an unknown QP backend.
  WholeBodyStep(const FallControllerConfig& config, const FallRobot& robot,
                const RobotModel& model);

  /// Solves over `tasks` and integrates q̈ into refs (clamped 0.01 rad inside the limits), then
  /// sends them in `cmd`. A failure keeps the previous position command with q̇_ref = 0 (logged).
  /// `tick`: every 10th QP is dumped when a dump directory is set.
  void Solve(const SensorReadings& s, const RobotModel& model,
             const std::vector<const tasks::Task*>& tasks, Bands bands, int tick,
             ServoReferences& refs, ServoCommand& cmd, ControllerLog& log);

  std::string solver_name() const { return solver_->name(); }
  double last_solve_ms() const { return last_solve_ms_; }
  double last_status() const { return last_status_; }  ///< 1: solved, 0: failed.

 private:
  wbc::WbcSettings LimitBands(const RobotModel& model, bool trunk, bool airborne) const;

  const FallControllerConfig& config_;
  const FallRobot& robot_;
  std::unique_ptr<qp::QpSolver> solver_;
  wbc::WholeBodyQp default_, trunk_, airborne_;
  std::vector<wbc::CollisionPair> collisions_;
  wbc::WbcProblem problem_;
  double last_solve_ms_ = 0, last_status_ = 0;
};

}  // namespace ukemi::fall
