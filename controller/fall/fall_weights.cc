#include "controller/fall/fall_weights.h"

namespace ukemi::fall {
namespace {

/// The names `weight TASK W` and `stiffness TASK K` accept, and the FallWeights fields they set.
struct TaskFields {
  const char* name;
  double FallWeights::*weight;
  double FallWeights::*stiffness;  ///< Null: no stiffness.
};
constexpr TaskFields kTaskFields[] = {
    {"posture", &FallWeights::posture, &FallWeights::posture_stiffness},
    {"torso_orientation", &FallWeights::torso_orientation, &FallWeights::torso_stiffness},
    {"hand_position", &FallWeights::hand_position, &FallWeights::hand_stiffness},
    {"hands_distance", &FallWeights::hands_distance, &FallWeights::hands_distance_stiffness},
    {"knees_distance", &FallWeights::knees_distance, &FallWeights::knees_distance_stiffness},
    {"com", &FallWeights::com, &FallWeights::com_stiffness},
    {"arm_direction", &FallWeights::arm_direction, &FallWeights::arm_stiffness},
    // A hand reaching a raised top: its position's weight, its position's and arm's k_p.
    {"raised_hand_position", &FallWeights::raised_hand_position, &FallWeights::raised_stiffness},
    {"lambda", &FallWeights::lambda, nullptr},  // Not a task: the contact forces' regularization.
};

const TaskFields* FindTask(const std::string& name) {
  for (const TaskFields& t : kTaskFields)
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace

const std::vector<std::string>& FallTaskNames() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> names;
    for (const TaskFields& t : kTaskFields) names.emplace_back(t.name);
    return names;
  }();
  return kNames;
}

bool SetFallWeight(FallWeights& w, const std::string& task, double value) {
  const TaskFields* t = FindTask(task);
  if (!t) return false;
  w.*(t->weight) = value;
  return true;
}

bool SetFallStiffness(FallWeights& w, const std::string& task, double value) {
  const TaskFields* t = FindTask(task);
  if (!t || !t->stiffness) return false;
  w.*(t->stiffness) = value;
  return true;
}

}  // namespace ukemi::fall
