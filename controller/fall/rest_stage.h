#pragma once
// The fall controller's rest stage (thesis §3.5.2, §4.4): after the impact, the CoM has to stay
// slower than `speed` for `hold_s`; then the adaptive QP stops, the standard whole-body QP
// resumes (a high-weight posture task at the configuration at rest, a CoM set-point where the
// CoM is) and the gains ramp back to the stable set without a torque step (gain_ramp.h).
#include <Eigen/Core>
#include <vector>

#include "controller/fall/gain_ramp.h"
#include "controller/fall/servo_references.h"
#include "controller/tasks/tasks.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

/// When the robot is at rest, and what the controller does then.
struct RestConfig {
  double speed = 0.01;  ///< The CoM's speed below which the robot comes to rest [m/s] (§3.5.2).
  double hold_s = 0.1;  ///< ... for this long [s].
  /// The standard QP's posture weight ("increased", §4.4: 20× the pre-impact 5) and its CoM
  /// set-point weight.
  double posture_weight = 100, com_weight = 10;
  double ramp_s = 0.5;  ///< The gains' ramp back to the stable set (GainRamp) [s].
};

class RestStage {
 public:
  explicit RestStage(RestConfig config) : config_(config) {}
  const RestConfig& config() const { return config_; }

  /// An impact-phase tick: true once ‖v_Com‖ has stayed below `speed` for `hold_s` (a faster
  /// tick starts the count again).
  bool Settled(const SensorReadings& s);
  /// A rest tick before its QP. The first one starts the gain ramp from `cmd` (the impact
  /// phase's gains and references) toward `K0`, `B0`, takes the configuration at rest as
  /// q_ref (q̇_ref 0) and as `posture`'s target, and the CoM as `com`'s set-point (all axes).
  /// Returns the standard QP's tasks: `posture` (on the references) and `com`.
  std::vector<const tasks::Task*> Tick(const SensorReadings& s, const RobotModel& model,
                                       const Eigen::VectorXd& K0, const Eigen::VectorXd& B0,
                                       tasks::PostureTask& posture, tasks::ComTask& com,
                                       ServoReferences& refs, const ServoCommand& cmd,
                                       ControllerLog& log);
  /// After the QP: the ramp's gains at t, and its torque-keeping offset on cmd.q_ref.
  void Ramp(double t, ServoCommand& cmd) const { ramp_.Apply(t, cmd); }
  bool started() const { return ramp_.started(); }

 private:
  RestConfig config_;
  double slow_since_ = -1;  ///< When the CoM became slow [s]; −1: it is not.
  GainRamp ramp_;
};

}  // namespace ukemi::fall
