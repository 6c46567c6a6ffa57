#pragma once
// The fall controller's reshaping stage (thesis §2.3, §3.2.1–3.2.2): the tasks built at
// detection, the fall type, the torso's vector orientation, the landing search and the hands'
// targets, the arms' shoulder angle and elbows (controller/reshaping). The arm workspaces the
// search uses are sampled once, at construction (§3.2.1: "calculated off-line only once").
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controller/detection/fall_direction.h"
#include "controller/fall/fall_weights.h"
#include "controller/landing/search.h"
#include "controller/landing/workspace.h"
#include "controller/robot/fall_robot.h"
#include "controller/tasks/tasks.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

/// hrp4like's standing height h (ReshapingConfig) in its half-sitting posture [m]: the robot the
/// reshaping's lengths were chosen on.
inline constexpr double kHrp4likeStandingHeight = 0.794475;

/// The pre-impact posture, landing and arms (docs/controller.md, Arm reshaping, and
/// Parameters and where they were chosen).
struct ReshapingConfig {
  bool landing_search = true;  ///< §3.2.1; off: no hand targets.
  FallWeights weights;         ///< The tasks' weights and k_p (lambda: the whole-body QP's).
  /// com_lowering and ground_landing_height scale with the robot: they are given for a robot of
  /// hrp4like's standing height (kHrp4likeStandingHeight, the robot they were chosen on) and used
  /// times h / kHrp4likeStandingHeight, h the robot's own: its CoM's height above the middle of its
  /// feet at the start, to the micrometre (0.794475 m on hrp4like, so that its factor is exactly 1;
  /// 0.853910 m on JVRC-1, 0.898436 m on Talos).
  /// §2.3 "bend the knees to lower the CoM": the CoM height target below its height at
  /// detection [m].
  double com_lowering = 0.15;
  /// Arm reshaping (§2.3, controller/reshaping) [rad]: the front fall's shoulder angle δ
  /// (Fig. 2.4, "set ad hoc" in the thesis), the bounds of the back fall's Eq. 2.3 solution, the
  /// clearance kept between each arm link and the force line in a back fall (§2.2's 10° and the
  /// error of ElbowFlexion's equal-link model), the least elbow flexion; the buttock offset of
  /// Fig. 2.6 [m].
  double front_shoulder_angle = 0.6, back_shoulder_min = 0.55, back_shoulder_max = 1.0;
  double line_clearance = 0.4, min_elbow_flexion = 0.3, buttock_offset = 0.05;
  /// A hand's landing is "on the ground" (the robot file's ground_flexion applies) when its
  /// surface faces up within 30° and its BIP is within this height of the ground that supported
  /// the robot at detection: the ground itself, a mattress; not a box, a table or a wall [m].
  double ground_landing_height = 0.15;
  /// Two hands landing on one bounded surface (a box, a table) keep their BIPs this far apart
  /// across the body (landing::SeparateHands) [m].
  double hands_apart = 0.2;
  /// While a hand reaches for a raised surface, the torso's own joints (on the chain from the
  /// torso to the root, which no gain strategy softens) keep this far from their stops: the
  /// whole-body QP's damped band, safety and interaction distances [rad].
  double trunk_limit_safety = 0.2, trunk_limit_interaction = 0.4;
  /// §2.3 "hands pulled up" (`controller pull up H`), for a hand landing on a raised surface (it
  /// faces up and the landing is not on the ground): the arm-direction target aims from the
  /// shoulder at this height above the BIP along the surface's normal, and the elbow stretches
  /// to this flexion [m], [rad]. 0: off.
  double raised_aim_height = 0, raised_elbow_flexion = 0.3;
  int workspace_samples = 3000;  ///< Per arm (§3.2.1 workspaces).
};

class ReshapingStage {
 public:
  /// `robot`, `surfaces` kept by the caller for the stage's lifetime; `model` at the initial
  /// state (the workspaces are sampled from it; one that cannot be built is logged in `log`).
  ReshapingStage(ReshapingConfig config, const Eigen::Vector3d& gravity, const FallRobot& robot,
                 const std::vector<PlanarSurface>& surfaces, const RobotModel& model,
                 ControllerLog& log);

  const ReshapingConfig& config() const { return config_; }
  const landing::ArmWorkspace& workspace(int side) const { return workspace_[side]; }

  /// At detection: the tasks, at the posture `q_ref` and the state of `model`.
  void Start(const SensorReadings& s, const RobotModel& model, const Eigen::VectorXd& q_ref);
  /// A reshaping tick along d^f (nothing while it has no source): fall type (once, logged in
  /// `log.fall_type`), torso orientation, landing search, hand and arm targets. `landed`: per
  /// side, whether the hand has landed (it keeps its landing).
  void Update(const SensorReadings& s, const RobotModel& model, const detection::FallDirection& dir,
              const std::array<bool, 2>& landed, ControllerLog& log);
  /// The pre-impact tasks (posture, CoM, torso, hands, distances, arm directions).
  std::vector<const tasks::Task*> Tasks() const;

  /// Per side: a landing was found for the hand.
  std::array<bool, 2> HasLanding() const;
  /// Its landing is on a raised surface (a box, a table).
  bool OnRaisedTop(int side) const;
  /// OnRaisedTop and pulled up (`controller pull up H`).
  bool RaisedHand(int side) const;
  /// OnRaisedTop, not pulled up: FallWeights' raised gains.
  bool ReachesRaised(int side) const;
  /// The contact is on a hand limb's chain (hand, forearm, upper arm).
  bool OnArm(const SensorReadings& s, const ContactSample& c) const;
  /// The chosen landings, as the log reports them.
  void AppendLandings(ControllerLog& log) const;

  bool front() const { return front_; }
  const Eigen::Vector3d& last_df() const { return last_df_; }
  const landing::LandingResult& landing() const { return landing_; }
  /// The tasks (null before Start); the rest stage reuses posture and CoM.
  tasks::PostureTask* posture() { return posture_.get(); }
  tasks::ComTask* com() { return com_.get(); }
  const tasks::PositionTask* hand_task(int side) const { return hand_[side].get(); }
  const tasks::DirectionTask* arm_task(int side) const { return arm_[side].get(); }
  const tasks::VectorOrientationTask* torso_task() const { return torso_.get(); }

 private:
  void ReshapeArms(const RobotModel& model, const Eigen::Vector3d& df);
  /// hands_apart on the search's result; `left_of_body`: the right shoulder to the left one.
  void SeparateHands(landing::LandingResult& found, const Eigen::Vector3d& left_of_body,
                     const std::array<bool, 2>& landed) const;

  ReshapingConfig config_;
  Eigen::Vector3d gravity_;
  double scale_ = 1;  ///< h / kHrp4likeStandingHeight (ReshapingConfig).
  const FallRobot& robot_;
  const std::vector<PlanarSurface>& surfaces_;
  std::vector<std::vector<Eigen::Vector2d>> safe_polygons_;  ///< BIP regions, once (static scene).
  landing::ArmWorkspace workspace_[2];

  std::unique_ptr<tasks::PostureTask> posture_;
  std::unique_ptr<tasks::ComTask> com_;
  std::unique_ptr<tasks::VectorOrientationTask> torso_;
  std::unique_ptr<tasks::PositionTask> hand_[2];
  std::unique_ptr<tasks::RelativeDistanceTask> hands_distance_, knees_distance_;
  std::unique_ptr<tasks::DirectionTask> arm_[2];

  std::string fall_type_;  ///< Chosen once (front, back, side turned front or back).
  bool front_ = true;
  Eigen::Vector3d support_origin_ = Eigen::Vector3d::Zero();  ///< The ground at detection.
  landing::LandingResult landing_;
  bool landing_valid_ = false;
  double landing_time_[2] = {0, 0};  ///< When each hand's landing was last chosen.
  Eigen::Vector3d last_df_ = Eigen::Vector3d::Zero();
};

}  // namespace ukemi::fall
