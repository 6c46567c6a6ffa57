#include "api/control_hook_factory.h"

#include <cstdlib>

#include "controller/fall/environment.h"
#include "controller/fall/fall_controller.h"
#include "controller/fall/post_impact_hook.h"
#include "controller/robot/fall_robot.h"
#include "engine/common/error.h"

namespace ukemi {
namespace {

/// A `weight` or `stiffness` clause (`clauses`: where they are written) names no task that `set`
/// accepts: the error points at the clause and lists those tasks.
InputError UnknownTask(const ControllerSpec& spec, const std::string& task, const std::string& what,
                       const std::map<std::string, ControllerSpec::TaskClause>& clauses,
                       bool (*set)(fall::FallWeights&, const std::string&, double)) {
  std::string names;
  for (const std::string& n : fall::FallTaskNames()) {
    fall::FallWeights probe;
    if (set(probe, n, 1)) names += (names.empty() ? "" : ", ") + n;
  }
  const auto clause = clauses.find(task);
  return InputError(clause != clauses.end() ? clause->second.where : spec.where,
                    "no task named '" + task + "'" + what + " in the fall controller",
                    "tasks: " + names,
                    clause != clauses.end() ? clause->second.source_line : std::string());
}

}  // namespace

std::unique_ptr<ControlHook> MakeControlHook(const Scenario& scenario, const RobotModel& model,
                                             const std::vector<std::string>& robot_dirs) {
  const ControllerSpec& spec = scenario.controller;
  if (spec.strategy == "none") return nullptr;
  const std::optional<fall::GainStrategy> gains = fall::ParseGainStrategy(spec.strategy);
  if (!gains)
    throw InputError(spec.where, "strategy '" + spec.strategy + "' cannot be run by this build",
                     "use none, stiff, oneshot, zero, adaptive or adaptive_mpc");
  const RobotSpec& robot = scenario.world.robot;
  const std::string file =
      fall::FallRobotFileFor(robot.fall_controller_file, robot.urdf_path, robot_dirs);
  // adaptive_mpc's preview needs the limbs (hands, feet) the robot-side file names.
  const bool needs_limbs =
      *gains == fall::GainStrategy::kStiff || *gains == fall::GainStrategy::kAdaptiveMpc;
  if (file.empty() && !needs_limbs) {
    // No landing limbs to reshape: the post-impact part alone (thesis §3.4's pendulum).
    fall::PostImpactConfig post;
    post.gains = *gains;
    post.qp_backend = spec.qp_backend;
    post.period_s = spec.period_s;
    post.limit_horizon_s = spec.limit_horizon_s;
    return std::make_unique<fall::PostImpactHook>(post, model);
  }
  if (file.empty())
    throw InputError(
        spec.where,
        "strategy '" + spec.strategy +
            "' needs the robot's fall-controller file, and there is no " + fall::kFallRobotFile +
            " beside " + scenario.world.robot.urdf_path,
        "docs/robots.md says what it holds; robots/hrp4like/fall_controller.txt is an example");
  fall::FallControllerConfig config;
  config.compliance.gains = *gains;
  config.detection.detector = spec.detect_rule;
  config.detection.detector_threshold = spec.detect_threshold;
  if (spec.detect_rule == "freefall")  // The detector takes a fraction of g.
    config.detection.detector_threshold = spec.detect_threshold / scenario.world.sim.gravity;
  config.qp_backend = spec.qp_backend;
  config.gravity = Eigen::Vector3d(0, 0, -scenario.world.sim.gravity);
  config.period_s = spec.period_s;
  config.reshaping.landing_search = spec.landing_search;
  config.preview.horizon = spec.mpc_horizon;
  config.preview.step_s = spec.mpc_step_s;
  config.preview.replan_ticks = spec.mpc_replan_ticks;
  config.preview.threads = spec.mpc_threads;
  config.compliance.limit_horizon_s = spec.limit_horizon_s;
  config.compliance.gain_rate_weight = spec.gain_rate_weight;
  config.compliance.limit_stiff = spec.limit_stiff;
  config.limit_braking = spec.limit_brake;
  config.no_slip_relax_weight = spec.contacts_relax ? fall::kNoSlipRelaxWeight : 0;
  config.compliance.no_slip_relax_weight = config.no_slip_relax_weight;
  config.compliance.monotone_stiffness = spec.gains_monotone;
  config.compliance.servo_bounds = spec.gains_servo;
  config.preview.gravity_relax_weight = spec.contacts_relax ? fall::kGravityRelaxWeight : 0;
  config.reshaping.raised_aim_height = spec.pull_up_m;
  for (const auto& [task, weight] : spec.task_weights)
    if (!fall::SetFallWeight(config.reshaping.weights, task, weight))
      throw UnknownTask(spec, task, "", spec.weight_clauses, fall::SetFallWeight);
  for (const auto& [task, k] : spec.task_stiffness)
    if (!fall::SetFallStiffness(config.reshaping.weights, task, k))
      throw UnknownTask(spec, task, " with a stiffness", spec.stiffness_clauses,
                        fall::SetFallStiffness);
  if (const char* dump = std::getenv("UKEMI_QP_DUMP_DIR")) config.qp_dump_dir = dump;
  return std::make_unique<fall::FallController>(config, fall::ReadFallRobot(file, model),
                                                fall::PlanarSurfaces(scenario.world.surfaces),
                                                model);
}

}  // namespace ukemi
