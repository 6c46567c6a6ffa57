#pragma once
// §3.5.2: "once the velocity is down (or close) to zero, the gains can be restored" to a stable
// set. Restoring them naively steps the servo torques: the compliant gains at rest hold the robot
// with τ = K_rest (q_ref − q), and either keeping q_ref (far from q after a compliant landing)
// under the stiffening gains pushes the robot back toward its impact posture, or moving q_ref to
// q drops the holding torque and lets it sag. GainRamp blends the gains linearly over `ramp_s`
// and shrinks the reference offset as they grow, q_ref = q_base + τ_hold / K(t), so the held
// torque is continuous (a bumpless transfer); at the end of the ramp the offset is the static
// error the stable gains need for the same torque.
#include <Eigen/Core>
#include <algorithm>

#include "engine/world/control_hook.h"

namespace ukemi::fall {

class GainRamp {
 public:
  /// At rest: `cmd` holds the gains and references in force, `q` the configuration.
  void Start(double t, const ServoCommand& cmd, const Eigen::VectorXd& q,
             const Eigen::VectorXd& K_goal, const Eigen::VectorXd& B_goal, double ramp_s) {
    t0_ = t;
    ramp_s_ = ramp_s;
    K_from_ = cmd.K;
    B_from_ = cmd.B;
    K_to_ = K_goal;
    B_to_ = B_goal;
    tau_hold_ = cmd.K.cwiseProduct(cmd.q_ref - q);  // ė ≈ 0 at rest.
    started_ = true;
  }
  bool started() const { return started_; }

  /// Writes the gains at t into `cmd` and adds the torque-keeping offset to `cmd.q_ref`, which
  /// holds the base reference (the configuration at rest, or what a controller made of it).
  void Apply(double t, ServoCommand& cmd) const {
    const double a = ramp_s_ > 0 ? std::clamp((t - t0_) / ramp_s_, 0.0, 1.0) : 1.0;
    cmd.K = (1 - a) * K_from_ + a * K_to_;
    cmd.B = (1 - a) * B_from_ + a * B_to_;
    for (Eigen::Index j = 0; j < cmd.K.size(); ++j)
      if (cmd.K(j) > 0) cmd.q_ref(j) += tau_hold_(j) / cmd.K(j);  // τ_hold = 0 where K_from = 0.
  }

 private:
  bool started_ = false;
  double t0_ = 0, ramp_s_ = 0;
  Eigen::VectorXd K_from_, B_from_, K_to_, B_to_, tau_hold_;
};

}  // namespace ukemi::fall
