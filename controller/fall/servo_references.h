#pragma once
// The reference state the fall controller keeps of its own (docs/controller.md, The integrated
// references): what the stages write and the servos receive.
#include <Eigen/Core>

namespace ukemi::fall {

/// The integrated servo references (num_joints each) [rad, rad/s].
struct ServoReferences {
  Eigen::VectorXd q_ref, qd_ref;  ///< Sent as (q_ref, q̇_ref); q̈ of the QP integrated in.
  Eigen::VectorXd q_impact;       ///< q_ref at the first impact (a landed limb's: its q then).
};

}  // namespace ukemi::fall
