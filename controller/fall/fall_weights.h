#pragma once
// The weights and gains (k_p) of the fall's whole-body QP tasks (thesis §3.2.2, Eq. 3.1–3.8),
// and the task names a scenario's `controller weight TASK W` and `stiffness TASK K` set them by
// (docs/controller.md, The tasks of the fall and their defaults).
#include <string>
#include <vector>

namespace ukemi::fall {

/// Task weights and gains (docs/controller.md lists the defaults and why).
struct FallWeights {
  double posture = 5, torso_orientation = 100, hand_position = 30, hands_distance = 50,
         knees_distance = 20, com = 10, arm_direction = 50, lambda = 1e-3;
  double posture_stiffness = 40, torso_stiffness = 60, hand_stiffness = 80,
         hands_distance_stiffness = 40, knees_distance_stiffness = 40, com_stiffness = 20,
         arm_stiffness = 80;
  /// A hand reaching for a raised surface's top (a box, a table) without the pull-up: its
  /// hand-position weight, and the k_p [1/s²] of its hand-position and arm-direction tasks (a
  /// critically damped task closes 95 % of its error in 4.74/√k_p; docs/controller.md,
  /// Reaching a raised top).
  double raised_hand_position = 60, raised_stiffness = 300;
};

/// Names accepted by `controller weight TASK W`.
const std::vector<std::string>& FallTaskNames();
/// Sets the weight of a named task; false for an unknown name.
bool SetFallWeight(FallWeights& w, const std::string& task, double value);
/// Sets the k_p of a named task (`stiffness TASK K`): a name of FallTaskNames() but `lambda`,
/// which is no task; `raised_hand_position` sets raised_stiffness (that hand's position and arm
/// direction). False for another name.
bool SetFallStiffness(FallWeights& w, const std::string& task, double value);

}  // namespace ukemi::fall
