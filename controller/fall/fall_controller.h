#pragma once
// The thesis's fall controller as a ControlHook (chapter 2 and §3.1–3.2): every control tick,
//
//   standing ──detect──▶ falling ──first new contact──▶ impact ──CoM speed < 1 cm/s──▶ rest
//
// - standing: the servos hold the initial posture (the robot's own controller would run here);
//   the chosen detector (controller/detection) watches the fall signals;
// - falling: fall direction d^f (Eq. 2.2), landing search (§3.2.1, controller/landing),
//   reshaping targets (§2.3, §3.2.2), impact prediction (§3.5.1), and the whole-body QP
//   (controller/wbc) whose accelerations are integrated into the servos' references;
// - impact: the references freeze where they are and the gains stay the default stiff ones
//   (the "Stiff" reference of Fig. 3.14; the gain strategies of §3.3 replace this phase);
//   the fall-singularity angles at the impact (Def. 1, Eq. 2.1) are measured;
// - rest: the CoM has stayed slower than 1 cm/s for 0.1 s (§3.5.2, §4.4): the adaptive QP stops,
//   the standard whole-body QP resumes (a high-weight posture task at the configuration at
//   rest, a CoM set-point where the CoM is) and the gains ramp back to the stable set without
//   a torque step (gain_ramp.h).
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "controller/detection/detector.h"
#include "controller/detection/fall_direction.h"
#include "controller/detection/impact_cues.h"
#include "controller/detection/impact_prediction.h"
#include "controller/fall/gain_ramp.h"
#include "controller/gains/adaptive_qp.h"
#include "controller/landing/search.h"
#include "controller/landing/workspace.h"
#include "controller/preview/preview.h"
#include "controller/qp/qp.h"
#include "controller/robot/fall_robot.h"
#include "controller/tasks/tasks.h"
#include "controller/wbc/whole_body_qp.h"
#include "engine/world/control_hook.h"

namespace ukemi::fall {

/// Task weights and gains (docs/controller.md lists the defaults and why).
struct FallWeights {
  double posture = 5, torso_orientation = 100, hand_position = 30, hands_distance = 50,
         knees_distance = 20, com = 10, arm_direction = 50, lambda = 1e-3;
  double posture_stiffness = 40, torso_stiffness = 60, hand_stiffness = 80,
         hands_distance_stiffness = 40, knees_distance_stiffness = 40, com_stiffness = 20,
         arm_stiffness = 80;
  /// A hand reaching for a raised surface's top (a box, a table) without the pull-up: its
  /// hand-position weight, and the k_p of its hand-position and arm-direction tasks. Its BIP is
  /// off the shoulder's circle and the window is short (cluttered_boxes: 0.33 s from the
  /// detection to the first hand's landing): a critically damped task closes 95 % of its error
  /// in 4.74/√k_p, 0.53 s at k_p 80, 0.27 s at 300 (docs/controller.md, Reaching a raised top).
  double raised_hand_position = 60, raised_stiffness = 300;
};

/// What the landing limbs' servos do around the impact (§2.4, §3.3; docs/controller.md).
enum class GainStrategy {
  kStiff,     ///< Default gains throughout (Fig. 3.14's reference).
  kOneShot,   ///< P ÷ 1000, D ÷ 100 from 2–3 ticks before the predicted impact (§2.4).
  kZero,      ///< K = B = 0 from 2–3 ticks before the predicted impact.
  kAdaptive,  ///< Zero before the impact, then the adaptive-gain QP (Eq. 3.22–3.26).
  /// kAdaptive whose QP tracks the preview's CoM trajectory (chapter 4, controller/preview).
  kAdaptiveMpc,
};
/// "stiff", "oneshot", "zero", "adaptive", "adaptive_mpc"; nullopt for another name.
std::optional<GainStrategy> ParseGainStrategy(const std::string& name);
const char* ToString(GainStrategy g);
/// adaptive and adaptive_mpc: the adaptive-gain QP runs after the impact.
inline bool UsesAdaptiveQp(GainStrategy g) {
  return g == GainStrategy::kAdaptive || g == GainStrategy::kAdaptiveMpc;
}

struct FallControllerConfig {
  GainStrategy gains = GainStrategy::kStiff;
  /// Gains change this long before a limb's predicted impact [s] (§3.5.1: "2 to 3 control loop
  /// time step"): 2.5 periods.
  double gain_lead_s = 0.0125;
  /// Adaptive QP: the posture task holding q_ref (§3.3.2's "important note": joint limits are
  /// kept by a high-weight posture task, not by constraints) and the ramp back to the default
  /// gains at rest (§3.5.2) [s].
  double hold_weight = 10, hold_stiffness = 100, ramp_s = 0.5;
  /// > 0: the adaptive QP also bounds its joints' accelerations so that their limits hold over
  /// this horizon [s] (gains::AdaptiveQpSettings::joint_limit_horizon; not the thesis's choice).
  double limit_horizon_s = 0;
  /// w_Δ of the adaptive QP's gain-rate term (gains::AdaptiveQpSettings::gain_rate_weight;
  /// not the thesis's): 0, none.
  double gain_rate_weight = 0;
  std::string detector = "tilt";
  std::optional<double> detector_threshold;  ///< In the detector's unit (MakeDetector).
  std::string qp_backend = "goldfarb_idnani";
  double period_s = 0.005;
  bool landing_search = true;
  FallWeights weights;
  double friction = 0.6;       ///< μ of the contact model in the QP (conservative).
  double com_lowering = 0.15;  ///< CoM height target below its height at detection [m].
  // Arm reshaping (§2.3, controller/reshaping) [rad]: the front fall's shoulder angle δ
  // (Fig. 2.4, "set ad hoc" in the thesis), the bounds of the back fall's Eq. 2.3 solution, the
  // clearance kept between each arm link and the force line in a back fall (23°: §2.2's 10° and
  // the error of ElbowFlexion's equal-link model), the least elbow flexion; the buttock offset
  // of Fig. 2.6 [m]. Chosen on front_fall, back_fall and back_fall_mattress (docs/controller.md).
  double front_shoulder_angle = 0.6, back_shoulder_min = 0.55, back_shoulder_max = 1.0;
  double line_clearance = 0.4, min_elbow_flexion = 0.3, buttock_offset = 0.05;
  /// A hand's landing is "on the ground" (the robot file's ground_flexion applies) when its
  /// surface faces up within 30° and its BIP is within this height of the ground that supported
  /// the robot at detection: the ground itself, a mattress; not a box, a table or a wall [m].
  double ground_landing_height = 0.15;
  /// Two hands landing on one bounded surface (a box, a table) keep their BIPs this far apart
  /// across the body (landing::SeparateHands): the nearest points to two shoulders' MPIPs can
  /// be closer than two hands fit (cluttered_boxes: 2.8 cm across the body, for 8 cm-wide
  /// hands). 0.2 m, chosen on cluttered_boxes (docs/controller.md) [m].
  double hands_apart = 0.2;
  /// After the first impact, the hands still in the air keep reshaping this long [s].
  double reshape_after_impact_s = 0.3;
  /// Meanwhile their arms' joints keep this far from their stops (the damped band's safety and
  /// interaction distances, WbcSettings) [rad]: a stiff arm in the air is thrown by the body's
  /// later impacts (side_fall: 0.057 rad past its reference, the torque at its limit).
  double airborne_limit_safety = 0.1, airborne_limit_interaction = 0.3;
  /// While a hand reaches for a raised surface (below), the torso's own joints (on the chain
  /// from the torso to the root, which no gain strategy softens) keep this far from their stops
  /// [rad]: the straight arms landing ahead of the shoulders load them stiff (table: the chest,
  /// extended to 0.04 rad from its stop to raise the arms, was driven into it).
  double trunk_limit_safety = 0.2, trunk_limit_interaction = 0.4;
  /// §2.3 "hands pulled up" (`controller pull up H`), for a hand landing on a raised surface (it
  /// faces up and the landing is not on the ground: a box, a table): the arm-direction target
  /// aims from the shoulder at this height above the BIP along the surface's normal, so that the
  /// hand comes down onto the BIP instead of meeting the surface's edge on the way, and the elbow
  /// stretches to this flexion, so that the hand reaches the BIP before the body reaches the
  /// edge [m], [rad]. 0: off (the default: on cluttered_boxes it lets a shank land first).
  double raised_aim_height = 0, raised_elbow_flexion = 0.3;
  /// adaptive_mpc's preview (chapter 4): LMPC steps N and step T (§4.4: 15 and 15 ms), the
  /// ticks between two plans, the threads of the per-contact work (1: serial; Fig. 4.3).
  int preview_horizon = 15;
  double preview_step_s = 0.015;
  int preview_replan_ticks = 1;
  int preview_threads = 4;
  /// The adaptive QP's CoM trajectory task (weight, k_p) and, once a plan exists, the weight of
  /// its posture task ("relatively low", §4.4).
  double preview_com_weight = 100, preview_com_stiffness = 50, preview_posture_weight = 1;
  double rest_speed = 0.01;  ///< [m/s] (§3.5.2).
  double rest_hold_s = 0.1;
  /// At rest, the standard QP's posture weight ("increased", §4.4: 20× the pre-impact 5) and
  /// its CoM set-point weight.
  double rest_posture_weight = 100, rest_com_weight = 10;
  std::string qp_dump_dir;  ///< Dump every 10th QP here (fixtures); empty: none.
  int workspace_samples = 3000;
  Eigen::Vector3d gravity{0, 0, -9.81};  ///< The scenario's [m/s²].
};

/// Names accepted by `controller weight TASK W`.
const std::vector<std::string>& FallTaskNames();
/// Sets the weight of a named task; false for an unknown name.
bool SetFallWeight(FallWeights& w, const std::string& task, double value);
/// Sets the k_p of a named task (`stiffness TASK K`): a name of FallTaskNames() but `lambda`,
/// which is no task; `raised_hand_position` sets raised_stiffness (that hand's position and arm
/// direction). False for another name.
bool SetFallStiffness(FallWeights& w, const std::string& task, double value);

class FallController final : public ControlHook {
 public:
  /// `model` at the initial state (workspaces are sampled from it); `surfaces` the scenario's.
  FallController(FallControllerConfig config, FallRobot robot, std::vector<PlanarSurface> surfaces,
                 const RobotModel& model);
  ~FallController() override;

  void Tick(const SensorReadings& sensors, const RobotModel& model, ServoCommand& cmd) override;
  std::string phase() const override { return phase_; }
  void Finish(ControllerLog& log) override;

  const landing::ArmWorkspace& workspace(int side) const { return workspace_[side]; }
  /// The hand-position and arm-direction tasks of side 0 (left) or 1 (right), for inspection;
  /// null before a fall is detected.
  const tasks::PositionTask* hand_task(int side) const { return hand_[side].get(); }
  const tasks::DirectionTask* arm_task(int side) const { return arm_[side].get(); }

 private:
  enum class Phase { kStanding, kFalling, kImpact, kRest };
  void SetPhase(Phase p);
  void StartFall(const SensorReadings& s, const RobotModel& model, const ServoCommand& cmd);
  void Reshape(const SensorReadings& s, const RobotModel& model,
               const detection::FallDirection& dir);
  void ReshapeArms(const RobotModel& model, const Eigen::Vector3d& df);
  // Post-impact compliance (compliance.cc).
  void InitCompliance(const RobotModel& model);
  void SoftenBeforeImpact(double t, ServoCommand& cmd);
  void Soften(const std::string& limb, double t, const std::string& why, ServoCommand& cmd);
  void ComplyLanded(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd);
  void SolveAdaptive(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd);
  /// The rest phase's tick: the standard QP and the gain ramp (§3.5.2, §4.4).
  void Rest(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd);
  // adaptive_mpc's preview (preview_step.cc).
  void InitPreview();
  std::vector<preview::PreviewContact> PreviewContacts(const SensorReadings& s,
                                                       const RobotModel& model) const;
  void PlanPreview(const SensorReadings& s, const RobotModel& model);
  std::vector<int> PreviewJoints() const;     ///< The planned limbs' joints.
  const tasks::Task* TrackPreview(double t);  ///< The CoM trajectory task at t; null: no plan.
  void LogPreview(const SensorReadings& s, std::vector<double>& values) const;
  bool HandsInTheAir(double t) const;
  bool HandAirborne(int side) const;   ///< 0 left, 1 right: a landing to reach, not landed yet.
  bool HandLanded(int side) const;     ///< 0 left, 1 right: its impact has been measured.
  bool OnRaisedTop(int side) const;    ///< Its landing is on a raised surface (a box, a table).
  bool RaisedHand(int side) const;     ///< OnRaisedTop and pulled up (`controller pull up H`).
  bool ReachesRaised(int side) const;  ///< OnRaisedTop, not pulled up: FallWeights' raised gains.
  /// The contact is on a hand limb's chain (hand, forearm, upper arm).
  bool OnArm(const SensorReadings& s, const ContactSample& c) const;
  /// config_.hands_apart on the search's result (landing::SeparateHands); `left_of_body`: the
  /// right shoulder to the left one, world.
  void SeparateHands(landing::LandingResult& found, const Eigen::Vector3d& left_of_body) const;
  /// The whole-body QP over `tasks`; its accelerations integrated into q_ref_, q̇_ref_.
  void SolveAndIntegrate(const SensorReadings& s, const RobotModel& model,
                         const std::vector<const tasks::Task*>& tasks, ServoCommand& cmd,
                         const wbc::WholeBodyQp* wbc = nullptr);
  /// The whole-body QP's settings with the trunk's (`trunk`) and the arms' (`airborne`) limit
  /// bands.
  wbc::WbcSettings LimitBands(const RobotModel& model, bool trunk, bool airborne) const;
  /// The pre-impact tasks (posture, CoM, torso, hands, distances, arm directions).
  std::vector<const tasks::Task*> FallTasks() const;
  /// The impact cues of this tick (detection::ImpactCues; `size`: the cue's value).
  detection::ImpactCue UpdateImpactCues(const SensorReadings& s, double* size);
  /// A contact carrying more than 1 N (lighter ones are not counted anywhere).
  static bool Loaded(const ContactSample& c);
  /// A loaded contact on a body that was not supporting the robot at detection.
  bool IsImpact(const ContactSample& c) const;
  /// The name of the contact's robot body; nullptr when it names none.
  static const std::string* ContactBody(const SensorReadings& s, const ContactSample& c);
  /// The landing limb a contact belongs to: among the limbs whose chain holds the contact's
  /// body, the one whose impact point is nearest; when no chain holds it (a finger, the torso),
  /// the limb whose impact point is nearest the contact, within 15 cm; nullptr if none.
  const Limb* LimbOf(const SensorReadings& s, const RobotModel& model,
                     const ContactSample& c) const;
  void MeasureSingularity(const SensorReadings& s, const RobotModel& model);
  std::vector<wbc::SupportContact> SupportContacts(const SensorReadings& s,
                                                   const RobotModel& model) const;
  detection::FallSignals Signals(const SensorReadings& s) const;
  void Log(const SensorReadings& s);
  double PredictImpact(const SensorReadings& s, const RobotModel& model);

  FallControllerConfig config_;
  FallRobot robot_;
  std::vector<PlanarSurface> surfaces_;
  std::vector<std::vector<Eigen::Vector2d>> safe_polygons_;  ///< BIP regions, once (static scene).
  landing::ArmWorkspace workspace_[2];
  std::unique_ptr<detection::FallDetector> detector_;
  detection::FallDirectionEstimator direction_;
  detection::ImpactPredictor predictor_;
  detection::ImpactCues impact_cues_;
  std::unique_ptr<qp::QpSolver> solver_;
  wbc::WholeBodyQp wbc_;
  wbc::WholeBodyQp wbc_airborne_;  ///< After the impact: the airborne arms' wider bands.
  wbc::WholeBodyQp wbc_raised_;    ///< Reaching for a raised surface: the trunk's wider bands.
  std::vector<wbc::CollisionPair> collisions_;

  // Tasks (built at detection).
  std::unique_ptr<tasks::PostureTask> posture_;
  std::unique_ptr<tasks::ComTask> com_;
  std::unique_ptr<tasks::VectorOrientationTask> torso_;
  std::unique_ptr<tasks::PositionTask> hand_[2];
  std::unique_ptr<tasks::RelativeDistanceTask> hands_distance_, knees_distance_;
  std::unique_ptr<tasks::DirectionTask> arm_[2];

  Phase phase_enum_ = Phase::kStanding;
  std::string phase_ = "standing";
  double detection_time_ = 0, impact_time_ = 0, slow_since_ = -1;
  bool front_ = true;
  Eigen::Vector3d support_origin_ = Eigen::Vector3d::Zero();  ///< The ground at detection.
  std::vector<bool> support_at_detection_;                    ///< Per contact body.
  Eigen::VectorXd q_ref_, qd_ref_;                            ///< The integrated references.
  Eigen::VectorXd q_impact_;                                  ///< q_ref at the first impact.
  std::vector<int> airborne_arm_joint_;  ///< Per joint: 1 left arm, 2 right arm, 0 neither.
  landing::LandingResult landing_;
  bool landing_valid_ = false;
  double landing_time_[2] = {0, 0};  ///< When each hand's landing was last chosen.
  int tick_ = 0;
  std::set<std::string> measured_;  ///< Limbs whose impact singularity angle is measured.
  std::map<std::string, std::pair<double, Eigen::Vector3d>> limb_history_;  ///< Last (t, p).

  // Compliance.
  std::map<std::string, std::vector<int>> limb_joints_;  ///< The limb's own joints (indices).
  std::set<std::string> softened_, landed_;
  Eigen::VectorXd K0_, B0_;  ///< The servos' gains at detection (the stable set).
  std::unique_ptr<gains::AdaptiveQp> adaptive_;
  std::unique_ptr<qp::QpSolver> adaptive_solver_;
  std::unique_ptr<tasks::PostureTask> hold_;
  GainRamp ramp_;
  detection::ImpactPrediction prediction_;
  std::vector<std::string> prediction_names_;

  // Preview (adaptive_mpc).
  std::unique_ptr<preview::Preview> preview_;
  std::unique_ptr<tasks::ComTask> com_track_;
  std::unique_ptr<preview::PreviewPlan> plan_;        ///< The plan tracked (last successful).
  std::optional<preview::PreviewPlan> last_preview_;  ///< The last attempt (logged).
  double plan_time_ = 0;
  int plan_tick_ = 0, preview_failures_ = 0;

  // Log.
  ControllerLog log_;
  double last_time_to_impact_ = INFINITY, last_solve_ms_ = 0, last_status_ = 0;
  Eigen::Vector3d last_df_ = Eigen::Vector3d::Zero();
};

}  // namespace ukemi::fall
