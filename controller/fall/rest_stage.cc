// The rest stage (thesis §3.5.2, §4.4).
#include "controller/fall/rest_stage.h"

#include "engine/model/robot_model.h"

namespace ukemi::fall {

bool RestStage::Settled(const SensorReadings& s) {
  if (s.com_velocity.norm() < config_.speed) {
    if (slow_since_ < 0) slow_since_ = s.t;
    if (s.t - slow_since_ >= config_.hold_s) return true;
  } else {
    slow_since_ = -1;
  }
  return false;
}

std::vector<const tasks::Task*> RestStage::Tick(const SensorReadings& s, const RobotModel& model,
                                                const Eigen::VectorXd& K0,
                                                const Eigen::VectorXd& B0,
                                                tasks::PostureTask& posture, tasks::ComTask& com,
                                                ServoReferences& refs, const ServoCommand& cmd,
                                                ControllerLog& log) {
  // §4.4: "the weight of the posture task is increased and the CoM trajectory is updated to a
  // fixed set-point task at the current CoM position. We then stop the adaptive-QP and revert
  // to the standard QP whole-body controller"; §3.5.2: the gains go back to a stable set (the
  // ones at detection), here without a torque step (GainRamp). Under stiff the ramp keeps the
  // gains and the references' torques as they are.
  if (!ramp_.started()) {
    const Eigen::VectorXd q = model.joint_q();
    ramp_.Start(s.t, cmd, q, K0, B0, config_.ramp_s);  // cmd.q_ref: the impact phase's q_ref.
    refs.q_ref = q;
    refs.qd_ref.setZero();
    posture.set_target(q);
    posture.weight = config_.posture_weight;
    com.set_target(s.com);
    com.weight = config_.com_weight;
    com.dim_weight.resize(0);  // All three axes.
    log.events.push_back(
        {s.t, "at rest: the standard QP resumes, gains ramp back to the default set"});
  }
  posture.set_reference_state(refs.q_ref, refs.qd_ref);
  return {&posture, &com};
}

}  // namespace ukemi::fall
