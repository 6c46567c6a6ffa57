#pragma once
// The simulated world: a Simbody MultibodySystem holding one robot (from a RobotDescription),
// compliant contact with the environment surfaces, mechanical joint stops, saturated PD servos
// with online-variable gains, pushes and impulses on a timeline, sensors and a recorder.
// Simbody stays behind the pimpl: including this header does not pull in Simbody.
#include <functional>
#include <memory>
#include <string>

#include "engine/robot/robot_description.h"
#include "engine/world/control_hook.h"
#include "engine/world/recording.h"
#include "engine/world/world_spec.h"

namespace ukemi {

class RobotModel;

/// Default "stiff" servo gains for a joint (the thesis's stiff reference), documented in
/// docs/engine.md: K = 20·effort (full effort at 0.05 rad), B = 2·√(K·H_jj) (critical damping of the joint's
/// inertia H_jj at the initial posture, kg·m²).
Gains DefaultStiffGains(const JointDescription& joint, double joint_inertia);

class World {
 public:
  /// Builds the system. Throws InputError for a spec that cannot be built (unknown body,
  /// a contact pair Simbody cannot handle, ...).
  World(const RobotDescription& robot, const WorldSpec& spec);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Runs from t = 0 to spec.sim.duration_s, calling `hook` (may be null: hold the initial
  /// posture with the spec's gains) every control period. Never throws for a diverging
  /// simulation: the returned recording has complete = false and `failure` set.
  /// `progress(t)` is called about every 50 ms of simulated time; returning false interrupts.
  Recording Run(ControlHook* hook, const std::function<bool(double)>& progress = {});

  const RobotDescription& robot() const;
  /// The model interface at the initial state (for controllers that plan before the run).
  const RobotModel& model() const;
  /// Base pose the spec resolved to (after ground clearance), X_W(root).
  Pose initial_base_pose() const;
  /// The servo gains the run starts with, per movable joint (RobotModel order): the default
  /// stiff gains, scaled, with the spec's overrides.
  std::vector<Gains> initial_gains() const;
  /// The armature each movable joint is simulated with [kg·m² or kg] (0: none, or ignored by
  /// a Simbody without ukemi's patch).
  const std::vector<double>& joint_armature() const;

 private:
  struct Impl;
  friend class RunLoop;  // One run of the world (engine/world/run_loop_internal.h).
  std::unique_ptr<Impl> impl_;
};

}  // namespace ukemi
