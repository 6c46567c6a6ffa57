#include "controller/fall/fall_controller.h"

#include <chrono>
#include <limits>

#include "controller/fall/contacts.h"
#include "engine/model/robot_model.h"

namespace ukemi::fall {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

FallController::FallController(FallControllerConfig config, FallRobot robot,
                               std::vector<PlanarSurface> surfaces, const RobotModel& model)
    : config_(std::move(config)),
      robot_(std::move(robot)),
      surfaces_(std::move(surfaces)),
      detection_(config_.detection, surfaces_, config_.gravity),
      wbc_(config_, robot_, model),
      impact_(config_.impact, robot_, surfaces_, model, config_.gravity),
      compliance_(config_.compliance, robot_, model, config_.qp_backend, config_.period_s),
      reshaping_(config_.reshaping, config_.gravity, robot_, surfaces_, model, log_),
      rest_(config_.rest) {
  log_.series_names = {"time_to_impact_s", "fall_direction_x", "fall_direction_y", "qp_solve_ms",
                       "qp_ok"};
  if (config_.compliance.gains == GainStrategy::kAdaptiveMpc)  // Adds its series.
    preview_ = std::make_unique<PreviewStage>(config_.preview, robot_, config_.qp_backend,
                                              config_.qp_dump_dir, config_.friction,
                                              config_.gravity, log_);
  log_.qp_backend = wbc_.solver_name();
}

FallController::~FallController() = default;

void FallController::SetPhase(Phase p) {
  phase_enum_ = p;
  static const char* kNames[] = {"standing", "falling", "impact", "rest"};
  phase_ = kNames[static_cast<int>(p)];
}

void FallController::Tick(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) {
  const auto start = std::chrono::steady_clock::now();
  const bool was_falling = phase_enum_ == Phase::kFalling || phase_enum_ == Phase::kStanding;
  ++tick_;
  double cue_size = 0;
  const detection::ImpactCue cue =
      phase_enum_ == Phase::kStanding || phase_enum_ == Phase::kFalling
          ? impact_.UpdateCues(s, phase_enum_ == Phase::kFalling, &cue_size)
          : detection::ImpactCue::kNone;
  switch (phase_enum_) {
    case Phase::kStanding:
      // The servos hold the initial posture; the detector watches, the impact predictor keeps
      // the limbs' velocity histories warm.
      impact_.PredictImpact(s, model, /*exact=*/false);
      if (!detection_.Watch(s)) break;
      StartFall(s, model, cmd);
      [[fallthrough]];
    case Phase::kFalling:
      if (cue != detection::ImpactCue::kNone)
        Impact(s, model, cue, cue_size, cmd);
      else
        Fall(s, model, cmd);
      break;
    case Phase::kImpact:
      AfterImpact(s, model, cmd);
      break;
    case Phase::kRest:
      Rest(s, model, cmd);
      break;
  }
  // The time of the ticks that ran the fall pipeline (detection + direction + landing + QP).
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (was_falling && phase_enum_ == Phase::kFalling) log_.tick_ms.push_back(ms);
  log_.total_tick_ms += ms;
  Log(s);
}

void FallController::StartFall(const SensorReadings& s, const RobotModel& model,
                               const ServoCommand& cmd) {
  SetPhase(Phase::kFalling);
  refs_.q_ref = cmd.q_ref;
  refs_.qd_ref = Eigen::VectorXd::Zero(cmd.q_ref.size());
  compliance_.Start(cmd);
  impact_.RecordSupports(s);
  detection_.Start(s, log_);
  reshaping_.Start(s, model, cmd.q_ref);
}

void FallController::Fall(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) {
  reshaping_.Update(s, model, detection_.Direction(s), impact_.HandsLanded(), log_);
  last_time_to_impact_ = impact_.PredictImpact(s, model, /*exact=*/true);
  compliance_.SoftenBeforeImpact(s.t, impact_.prediction(), impact_.prediction_names(), cmd, log_);
  const bool raised = reshaping_.RaisedHand(0) || reshaping_.RaisedHand(1);
  wbc_.Solve(s, model, reshaping_.Tasks(),
             raised ? WholeBodyStep::Bands::kTrunk : WholeBodyStep::Bands::kDefault, tick_, refs_,
             cmd, log_);
}

void FallController::Impact(const SensorReadings& s, const RobotModel& model,
                            detection::ImpactCue cue, double cue_size, ServoCommand& cmd) {
  impact_.Begin(s, model, cue, cue_size, refs_, log_);
  SetPhase(Phase::kImpact);
  refs_.qd_ref.setZero();
  Comply(s, model, cmd);
  cmd.q_ref = refs_.q_ref;
  cmd.qd_ref = refs_.qd_ref;
}

void FallController::AfterImpact(const SensorReadings& s, const RobotModel& model,
                                 ServoCommand& cmd) {
  impact_.MeasureLaterLimbs(s, model, log_);
  if (!compliance_.stiff()) {
    // Limbs landing later get their gains changed before their own impact, and comply from it
    // on (§3.3.2: legs can comply while the arms still reshape).
    last_time_to_impact_ = impact_.PredictImpact(s, model, /*exact=*/true);
    compliance_.SoftenBeforeImpact(s.t, impact_.prediction(), impact_.prediction_names(), cmd,
                                   log_);
    Comply(s, model, cmd);
  }
  if (impact_.HandsInTheAir(s.t, reshaping_.HasLanding())) {
    // The hands still in the air keep reshaping until they land (their shoulder angle is what
    // Fig. 2.4 / 2.6 are about, and the body keeps turning after the knees landed). Only their
    // arms move: every other joint keeps its reference from the impact (stiff).
    reshaping_.Update(s, model, detection_.Direction(s), impact_.HandsLanded(), log_);
    wbc_.Solve(s, model, reshaping_.Tasks(), WholeBodyStep::Bands::kAirborne, tick_, refs_, cmd,
               log_);
    impact_.HoldAllButAirborneArms(reshaping_.HasLanding(), refs_);
    cmd.q_ref = refs_.q_ref;
    cmd.qd_ref = refs_.qd_ref;
    return;
  }
  // Stiff: the references stay where the impact found them (Fig. 3.14's "Stiff").
  cmd.q_ref = refs_.q_ref;
  cmd.qd_ref.setZero();
  if (rest_.Settled(s)) SetPhase(Phase::kRest);
}

void FallController::Comply(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) {
  if (!compliance_.Land(s, model, impact_, refs_, cmd, log_)) return;
  if (preview_ && phase_enum_ == Phase::kImpact)  // adaptive_mpc only.
    preview_->Plan(s, model, tick_, impact_, compliance_.limb_joints(), log_);
  compliance_.SolveAdaptive(s, model, refs_.q_ref, preview_.get(), config_.friction,
                            tick_ % 10 == 0 ? config_.qp_dump_dir : "", cmd, log_);
}

void FallController::Rest(const SensorReadings& s, const RobotModel& model, ServoCommand& cmd) {
  const std::vector<const tasks::Task*> tasks =
      rest_.Tick(s, model, compliance_.K0(), compliance_.B0(), *reshaping_.posture(),
                 *reshaping_.com(), refs_, cmd, log_);
  wbc_.Solve(s, model, tasks, WholeBodyStep::Bands::kDefault, tick_, refs_, cmd, log_);
  rest_.Ramp(s.t, cmd);
}

void FallController::Log(const SensorReadings& s) {
  log_.tick_t.push_back(s.t);
  const bool falling = phase_enum_ == Phase::kFalling;
  log_.values.push_back(falling ? last_time_to_impact_ : kNaN);
  log_.values.push_back(falling ? reshaping_.last_df().x() : kNaN);
  log_.values.push_back(falling ? reshaping_.last_df().y() : kNaN);
  log_.values.push_back(falling ? wbc_.last_solve_ms() : kNaN);
  log_.values.push_back(falling ? wbc_.last_status() : kNaN);
  if (preview_) preview_->Log(phase_enum_ == Phase::kImpact, s, log_.values);
}

void FallController::Finish(ControllerLog& log) {
  reshaping_.AppendLandings(log_);
  log = std::move(log_);
}

}  // namespace ukemi::fall
