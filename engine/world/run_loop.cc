// The run loop: integrate between control ticks, record samples, apply the timeline, watch for
// stop contacts, first contacts and divergence.
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/common/error.h"
#include "engine/world/run_loop_internal.h"

namespace ukemi {
namespace {

std::unique_ptr<SimTK::Integrator> MakeIntegrator(const SimTK::MultibodySystem& system,
                                                  IntegratorKind kind, double max_step_s) {
  switch (kind) {
    case IntegratorKind::kSemiExplicitEuler:
      return std::make_unique<SimTK::SemiExplicitEulerIntegrator>(system, max_step_s);
    case IntegratorKind::kRungeKuttaMerson:
      return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
    case IntegratorKind::kRungeKutta3:
      return std::make_unique<SimTK::RungeKutta3Integrator>(system);
    case IntegratorKind::kVerlet:
      return std::make_unique<SimTK::VerletIntegrator>(system);
    case IntegratorKind::kSemiExplicitEuler2:
      break;
  }
  return std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
}

std::string FormatTime(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", t);
  return buf;
}

/// Simbody's multi-line exception text on one line.
std::string OneLine(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool space = c == '\n' || c == ' ' || c == '\t';
    if (space && (out.empty() || out.back() == ' ')) continue;
    out += space ? ' ' : c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

constexpr double kRestingGap = 0.001;  // [m]

bool AllFinite(const SimTK::Vector& v) {
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

Eigen::VectorXd ToEigen(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
}

}  // namespace

RunLoop::RunLoop(World::Impl& world, ControlHook* hook, const std::function<bool(double)>& progress)
    : w_(world),
      hook_(hook),
      progress_(progress),
      sim_(world.spec.sim),
      nj_(world.joints.size()),
      g_W_(0, 0, -world.spec.sim.gravity),
      wall_start_(std::chrono::steady_clock::now()),
      scratch_(world.initial_state) {}

Recording RunLoop::Run() {
  StartRecording();
  w_.commands = w_.initial_commands;
  StartIntegrator();
  stop_episode_.assign(nj_, -1);
  touched_.assign(w_.contact_bodies.size(), false);
  untouched_ = w_.contact_bodies.size();
  CollectTimelineEvents();
  MarkBodiesTouchingAtStart();
  try {
    while (Pass()) {
    }
  } catch (const RuntimeFailure& e) {
    rec_.failure = "runtime failure at t = " + FormatTime(e.time_s()) + ": " + e.what();
  } catch (const std::exception& e) {
    // Simbody throws when a step cannot meet the accuracy even at its minimum size: the state is
    // diverging. Name the fastest body, which is where it starts.
    rec_.failure = "runtime failure at t = " + FormatTime(integ_->getTime()) +
                   ": the integrator failed (" + OneLine(e.what()) + "); " +
                   DivergedHint(integ_->getState());
  }
  Finish();
  return std::move(rec_);
}

void RunLoop::StartRecording() {
  for (const auto& j : w_.joints) rec_.joint_names.push_back(j.desc->name);
  rec_.joint_effort = w_.effort_limits;
  rec_.notes = w_.notes;
  for (const auto& b : w_.robot.bodies) rec_.body_names.push_back(b.name);
  rec_.contact_bodies = w_.contact_bodies;
  // Reserve every series once: growing them sample by sample costs reallocations and page
  // faults on the hot path.
  const auto n = static_cast<size_t>(sim_.duration_s / sim_.record_period_s) + 2;
  rec_.t.reserve(n);
  rec_.phase.reserve(n);
  rec_.base.reserve(n);
  for (auto* v : {&rec_.com, &rec_.com_velocity, &rec_.linear_momentum, &rec_.angular_momentum,
                  &rec_.imu_specific_force, &rec_.imu_angular_velocity})
    v->reserve(n);
  for (auto* v : {&rec_.q, &rec_.qd, &rec_.tau, &rec_.K, &rec_.B}) v->reserve(n * nj_);
  rec_.contact_normal_force.reserve(n * w_.contact_bodies.size());
  rec_.body_poses.reserve(n * w_.mobods.size());
  rec_.contacts_begin.reserve(n + 1);
}

void RunLoop::StartIntegrator() {
  integ_ = MakeIntegrator(w_.system, sim_.integrator, sim_.max_step_s);
  integ_->setAccuracy(sim_.accuracy);
  integ_->setMaximumStepSize(sim_.max_step_s);
  // The recorder does not cut the integrator's steps: steps end only at control ticks that can
  // change the commands, timeline events and the end, and samples between two steps are taken
  // on a scratch state interpolated by cubic Hermite from both ends' y and ẏ (Simbody's own
  // interpolation copies the whole State, caches included, per sample: 30 % of a run). Every
  // internal step is returned (stop hits, first contacts, divergence are checked at each).
  integ_->setAllowInterpolation(false);
  integ_->setReturnEveryInternalStep(true);
  integ_->initialize(w_.initial_state);
}

void RunLoop::CollectTimelineEvents() {
  for (const auto& p : w_.pushes) {
    events_.insert(p.start);
    events_.insert(p.end);
  }
  for (const auto& imp : w_.spec.impulses) events_.insert(imp.time_s);
}

// Bodies resting on a surface at t = 0 (within 1 mm: the placement puts the lowest sphere
// exactly on the ground, the other sole spheres a fraction of a millimetre above it) are
// "touching at start", so a standing robot's feet never count as a first impact.
void RunLoop::MarkBodiesTouchingAtStart() {
  const auto& surfaces = w_.spec.surfaces;
  for (size_t b = 0; b < w_.robot.bodies.size(); ++b) {
    const SimTK::MobilizedBody& mb = w_.matter.getMobilizedBody(w_.mobods[b]);
    for (const auto& sph : w_.robot.bodies[b].collisions) {
      const Eigen::Vector3d c =
          FromVec3(mb.findStationLocationInGround(w_.initial_state, ToVec3(sph.p_BS)));
      for (size_t i = 0; i < surfaces.size(); ++i) {
        if (SignedDistance(surfaces[i], c) - sph.radius > kRestingGap) continue;
        for (size_t k = 0; k < w_.contact_bodies.size(); ++k) {
          if (w_.contact_bodies[k] != w_.robot.bodies[b].name || touched_[k]) continue;
          touched_[k] = true;
          --untouched_;
          rec_.first_contacts.push_back({w_.contact_bodies[k], surfaces[i].name, 0.0, true});
        }
      }
    }
  }
}

bool RunLoop::Pass() {
  const double t = integ_->getTime();
  bool modified = RunDueTicks(t);
  if (ApplyDueImpulses(t)) modified = false;  // Reinitialized at Velocity already.
  if (modified) {
    integ_->updAdvancedState().invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
    integ_->reinitialize(SimTK::Stage::Dynamics, false);
  }
  RestartAtTimelineEvent(t);
  if (t >= next_record_ - kEps) {
    const double before = WallSeconds();
    Sample(integ_->getState());
    sample_wall_s_ += WallSeconds() - before;
    next_record_ = static_cast<double>(++record_index_) * sim_.record_period_s;
  }
  RememberStep(integ_->getState());
  CheckWatchdog(t);
  if (t >= sim_.duration_s - kEps) {
    rec_.complete = true;
    return false;
  }
  if (progress_ && t >= next_progress_ - kEps) {
    if (!progress_(t)) {
      rec_.failure = "interrupted at t = " + std::to_string(t) + " s";
      return false;
    }
    next_progress_ += 0.05;
  }
  StepToNextRecord(HardStop(t));
  return true;
}

bool RunLoop::RunDueTicks(double t) {
  // Without a hook nothing happens at a tick, so the integrator does not stop there and
  // several ticks may pass in one step: count them all.
  bool modified = false;
  while (t >= next_control_ - kEps) {
    if (hook_) {
      const double before = WallSeconds();
      Tick(integ_->getState());
      tick_wall_s_ += WallSeconds() - before;
      modified = true;
    }
    ++rec_.control_ticks;
    next_control_ = static_cast<double>(++control_index_) * sim_.control_period_s;
  }
  return modified;
}

bool RunLoop::ApplyDueImpulses(double t) {
  bool applied = false;
  for (const auto& imp : w_.spec.impulses) {
    if (std::abs(imp.time_s - t) < kEps) {
      ApplyImpulse(integ_->updAdvancedState(), imp);
      integ_->reinitialize(SimTK::Stage::Velocity, false);
      applied = true;
    }
  }
  return applied;
}

void RunLoop::RestartAtTimelineEvent(double t) {
  if (events_.count(t) != 0) return;
  // Pushes starting or ending exactly now: restart so the next step sees the new force.
  for (double e : events_)
    if (std::abs(e - t) < kEps) {
      integ_->reinitialize(SimTK::Stage::Dynamics, false);
      return;
    }
}

double RunLoop::HardStop(double t) const {
  double hard_stop = hook_ ? std::min(next_control_, sim_.duration_s) : sim_.duration_s;
  const auto ev = events_.upper_bound(t + kEps);
  if (ev != events_.end()) hard_stop = std::min(hard_stop, *ev);
  return hard_stop;
}

// Steps until the next record time is reached or passed, sampling the record times that fall
// inside each step on the interpolated scratch state.
void RunLoop::StepToNextRecord(double hard_stop) {
  while (integ_->getTime() < std::min(next_record_, hard_stop) - kEps) {
    integ_->stepTo(hard_stop, hard_stop);
    const SimTK::State& s = integ_->getState();
    const std::string why = Diverged(s);
    if (!why.empty()) throw RuntimeFailure(s.getTime(), why);
    CheckStep(s);
    const double before = WallSeconds();
    while (next_record_ < s.getTime() - kEps) {
      Sample(Interpolated(s, next_record_));
      next_record_ = static_cast<double>(++record_index_) * sim_.record_period_s;
    }
    sample_wall_s_ += WallSeconds() - before;
    CheckWatchdog(s.getTime());
    if (s.getTime() < hard_stop - kEps) RememberStep(s);
    if (progress_ && s.getTime() >= next_progress_ - kEps) return;  // Report (and maybe stop).
  }
}

double RunLoop::WallSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

void RunLoop::CheckWatchdog(double t) const {
  if (!(sim_.wall_timeout_s > 0)) return;
  const double wall = WallSeconds();
  if (wall <= sim_.wall_timeout_s) return;
  // Where the time went: the controller's ticks, the recorder's samples, and the rest, which is
  // the integrator (its steps, with the contact and servo forces they evaluate).
  const double integrator = std::max(0.0, wall - tick_wall_s_ - sample_wall_s_);
  const std::pair<const char*, double> parts[] = {{"the integrator", integrator},
                                                  {"the controller", tick_wall_s_},
                                                  {"recording", sample_wall_s_}};
  const auto slowest =
      *std::max_element(std::begin(parts), std::end(parts),
                        [](const auto& a, const auto& b) { return a.second < b.second; });
  char what[320];
  std::snprintf(what, sizeof what,
                "watchdog: still running after %.3g s of wall time (the timeout), %.4g s of %.4g s "
                "simulated; the slowest part was %s (integrator %.3g s in %d steps, "
                "controller %.3g s, recording %.3g s)",
                sim_.wall_timeout_s, t, sim_.duration_s, slowest.first, integrator,
                integ_->getNumStepsTaken(), tick_wall_s_, sample_wall_s_);
  throw RuntimeFailure(t, what);
}

void RunLoop::ContactForces(const SimTK::State& s, std::vector<double>& per_body,
                            std::vector<ContactSample>* points) {
  per_body.assign(w_.contact_bodies.size(), 0.0);
  w_.contact->FindContacts(s, found_);
  for (const SphereContact& c : found_) {
    const int k = w_.contact_spheres[static_cast<size_t>(c.sphere)].contact_body;
    per_body[static_cast<size_t>(k)] += c.normal_force;
    if (points) points->push_back({k, FromVec3(c.point_W), FromVec3(c.normal_W), c.normal_force});
  }
}

void RunLoop::CheckStep(const SimTK::State& s) {
  CheckJointStops(s);
  if (untouched_ > 0) CheckFirstContacts(s);
}

void RunLoop::CheckJointStops(const SimTK::State& s) {
  for (size_t j = 0; j < nj_; ++j) {
    const JointDescription& d = *w_.joints[j].desc;
    if (!d.has_limits) continue;
    const double q =
        w_.matter.getMobilizedBody(w_.joints[j].mobod).getOneQ(s, SimTK::MobilizerQIndex(0));
    const double depth = q < d.lower ? d.lower - q : (q > d.upper ? q - d.upper : 0.0);
    if (depth <= 0) {
      stop_episode_[j] = -1;
    } else if (stop_episode_[j] < 0) {
      stop_episode_[j] = static_cast<int>(rec_.stop_hits.size());
      rec_.stop_hits.push_back({d.name, s.getTime(), depth, q > d.upper});
    } else {
      auto& hit = rec_.stop_hits[static_cast<size_t>(stop_episode_[j])];
      hit.depth = std::max(hit.depth, depth);
    }
  }
}

void RunLoop::CheckFirstContacts(const SimTK::State& s) {
  // Touching = an active contact (penetration > 0).
  w_.contact->FindContacts(s, found_);
  for (const SphereContact& c : found_) {
    const auto k =
        static_cast<size_t>(w_.contact_spheres[static_cast<size_t>(c.sphere)].contact_body);
    if (touched_[k]) continue;
    touched_[k] = true;
    --untouched_;
    rec_.first_contacts.push_back({w_.contact_bodies[k],
                                   w_.spec.surfaces[static_cast<size_t>(c.surface)].name,
                                   s.getTime(), s.getTime() < kEps});
  }
}

std::string RunLoop::Diverged(const SimTK::State& s) const {
  const bool finite = AllFinite(s.getQ()) && AllFinite(s.getU());
  double worst_speed = -1;
  std::string worst = w_.robot.bodies.front().name;
  for (size_t b = 0; b < w_.mobods.size(); ++b) {
    const double v =
        finite ? w_.matter.getMobilizedBody(w_.mobods[b]).getBodyOriginVelocity(s).norm() : 0;
    if (!std::isfinite(v) || v > worst_speed) {
      worst_speed = std::isfinite(v) ? v : SimTK::Infinity;
      worst = w_.robot.bodies[b].name;
    }
  }
  if (!finite) return "the state became non-finite (NaN or Inf)";
  if (worst_speed > 100.0)
    return "body '" + worst + "' moves at " + std::to_string(worst_speed) + " m/s (> 100 m/s)";
  return {};
}

std::string RunLoop::DivergedHint(const SimTK::State& s) const {
  const std::string why = Diverged(s);
  if (!why.empty()) return why;
  double fastest = -1;
  std::string name;
  for (size_t b = 0; b < w_.mobods.size(); ++b) {
    const double v = w_.matter.getMobilizedBody(w_.mobods[b]).getBodyOriginVelocity(s).norm();
    if (v > fastest) {
      fastest = v;
      name = w_.robot.bodies[b].name;
    }
  }
  return "fastest body '" + name + "' at " + std::to_string(fastest) + " m/s";
}

void RunLoop::Sample(const SimTK::State& s) {
  const SimTK::SimbodyMatterSubsystem& matter = w_.matter;
  w_.system.realize(s, SimTK::Stage::Acceleration);
  rec_.t.push_back(s.getTime());
  rec_.phase.push_back(hook_ ? hook_->phase() : "hold");
  const SimTK::MobilizedBody& root = matter.getMobilizedBody(w_.mobods.front());
  rec_.base.push_back(FromTransform(root.getBodyTransform(s)));
  rec_.com.push_back(FromVec3(matter.calcSystemMassCenterLocationInGround(s)));
  rec_.com_velocity.push_back(FromVec3(matter.calcSystemMassCenterVelocityInGround(s)));
  const SimTK::SpatialVec h = matter.calcSystemCentralMomentum(s);
  rec_.angular_momentum.push_back(FromVec3(h[0]));
  rec_.linear_momentum.push_back(FromVec3(h[1]));
  const SimTK::MobilizedBody& imu =
      matter.getMobilizedBody(w_.mobods[static_cast<size_t>(w_.imu_body)]);
  const SimTK::Rotation R_WI = imu.getBodyRotation(s) * w_.X_B_imu.R();
  const SimTK::Vec3 a_W = imu.findStationAccelerationInGround(s, w_.X_B_imu.p());
  rec_.imu_specific_force.push_back(FromVec3(~R_WI * (a_W - g_W_)));
  rec_.imu_angular_velocity.push_back(FromVec3(~R_WI * imu.getBodyAngularVelocity(s)));
  for (size_t j = 0; j < nj_; ++j) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(w_.joints[j].mobod);
    rec_.q.push_back(mb.getOneQ(s, SimTK::MobilizerQIndex(0)));
    rec_.qd.push_back(mb.getOneU(s, SimTK::MobilizerUIndex(0)));
    rec_.tau.push_back(w_.servo->Torque(s, j));
    rec_.K.push_back(w_.commands.K[j]);
    rec_.B.push_back(w_.commands.B[j]);
  }
  rec_.contacts_begin.push_back(rec_.contacts.size());
  ContactForces(s, per_body_, &rec_.contacts);
  rec_.contact_normal_force.insert(rec_.contact_normal_force.end(), per_body_.begin(),
                                   per_body_.end());
  for (const auto& mbx : w_.mobods)
    rec_.body_poses.push_back(FromTransform(matter.getMobilizedBody(mbx).getBodyTransform(s)));
}

void RunLoop::Tick(const SimTK::State& s) {
  w_.system.realize(s, SimTK::Stage::Acceleration);
  w_.model->set_state(&s);
  SensorReadings in;
  in.t = s.getTime();
  in.q = w_.model->joint_q();
  in.qd = w_.model->joint_qd();
  const SimTK::MobilizedBody& imu =
      w_.matter.getMobilizedBody(w_.mobods[static_cast<size_t>(w_.imu_body)]);
  const SimTK::Transform X_WI = imu.getBodyTransform(s) * w_.X_B_imu;
  in.imu_pose = FromTransform(X_WI);
  in.imu_specific_force =
      FromVec3(~X_WI.R() * (imu.findStationAccelerationInGround(s, w_.X_B_imu.p()) - g_W_));
  in.imu_angular_velocity = FromVec3(~X_WI.R() * imu.getBodyAngularVelocity(s));
  in.com = FromVec3(w_.matter.calcSystemMassCenterLocationInGround(s));
  in.com_velocity = FromVec3(w_.matter.calcSystemMassCenterVelocityInGround(s));
  ContactForces(s, per_body_, &in.contacts);
  in.contact_bodies = &w_.contact_bodies;
  in.contact_normal_force =
      Eigen::Map<Eigen::VectorXd>(per_body_.data(), static_cast<Eigen::Index>(per_body_.size()));
  ServoCommands& commands = w_.commands;
  ServoCommand cmd;
  cmd.q_ref = ToEigen(commands.q_ref);
  cmd.qd_ref = ToEigen(commands.qd_ref);
  cmd.K = ToEigen(commands.K);
  cmd.B = ToEigen(commands.B);
  hook_->Tick(in, *w_.model, cmd);
  UKEMI_DEMAND(cmd.q_ref.size() == static_cast<Eigen::Index>(nj_) &&
                   cmd.K.size() == static_cast<Eigen::Index>(nj_),
               "controller returned commands of the wrong size");
  for (size_t j = 0; j < nj_; ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    const std::pair<const char*, double> fields[] = {
        {"q_ref", cmd.q_ref(i)}, {"qd_ref", cmd.qd_ref(i)}, {"K", cmd.K(i)}, {"B", cmd.B(i)}};
    for (const auto& [what, value] : fields)
      if (!std::isfinite(value))
        throw RuntimeFailure(s.getTime(), "the controller's command for joint '" +
                                              w_.joints[j].desc->name + "' is not finite (" + what +
                                              " = " + std::to_string(value) + ")");
    commands.q_ref[j] = cmd.q_ref(i);
    commands.qd_ref[j] = cmd.qd_ref(i);
    commands.K[j] = cmd.K(i);
    commands.B[j] = cmd.B(i);
  }
}

void RunLoop::ApplyImpulse(SimTK::State& s, const ImpulseSpec& imp) {
  // Least-kinetic-energy velocity change that gives the point Δv: Δu = M⁻¹Jᵀ(J M⁻¹ Jᵀ)⁻¹ Δv.
  w_.system.realize(s, SimTK::Stage::Position);
  const auto [b, X_BF] = w_.ResolveFrame(imp.body, imp.where);
  const SimTK::MobilizedBodyIndex mbx = w_.mobods[static_cast<size_t>(b)];
  const SimTK::Vec3 station = ToVec3(X_BF * imp.point);
  SimTK::Matrix J;
  w_.matter.calcStationJacobian(s, mbx, station, J);
  const int n = s.getNU();
  SimTK::Matrix MinvJt(n, 3);
  for (int k = 0; k < 3; ++k) {
    SimTK::Vector col(n), out(n);
    for (int i = 0; i < n; ++i) col[i] = J(k, i);
    w_.matter.multiplyByMInv(s, col, out);
    for (int i = 0; i < n; ++i) MinvJt(i, k) = out[i];
  }
  // A = J M⁻¹ Jᵀ is singular when the point cannot move in some direction (a planar
  // pendulum's tip has no y motion): use the least-squares solution, so the reachable part of
  // Δv is produced and the rest ignored.
  Eigen::Matrix3d A;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double sum = 0;
      for (int i = 0; i < n; ++i) sum += J(r, i) * MinvJt(i, c);
      A(r, c) = sum;
    }
  const Eigen::Vector3d lambda = A.completeOrthogonalDecomposition().solve(imp.delta_v);
  SimTK::Vector du(n);
  for (int i = 0; i < n; ++i)
    du[i] = MinvJt(i, 0) * lambda[0] + MinvJt(i, 1) * lambda[1] + MinvJt(i, 2) * lambda[2];
  s.updU() += du;
}

void RunLoop::RememberStep(const SimTK::State& s) {
  w_.system.realize(s, SimTK::Stage::Acceleration);  // Done by the integrator already: no cost.
  t_prev_ = s.getTime();
  y_prev_ = s.getY();
  ydot_prev_ = s.getYDot();
}

const SimTK::State& RunLoop::Interpolated(const SimTK::State& s, double t) {
  w_.system.realize(s, SimTK::Stage::Acceleration);
  const double h = s.getTime() - t_prev_;
  const double x = (t - t_prev_) / h;
  const double h00 = (1 + 2 * x) * (1 - x) * (1 - x), h10 = x * (1 - x) * (1 - x);
  const double h01 = x * x * (3 - 2 * x), h11 = x * x * (x - 1);
  const SimTK::Vector& y1 = s.getY();
  const SimTK::Vector& ydot1 = s.getYDot();
  y_interp_.resize(y1.size());
  for (int i = 0; i < y1.size(); ++i)
    y_interp_[i] = h00 * y_prev_[i] + h * h10 * ydot_prev_[i] + h01 * y1[i] + h * h11 * ydot1[i];
  scratch_.setTime(t);
  scratch_.updY() = y_interp_;
  return scratch_;
}

void RunLoop::Finish() {
  rec_.contacts_begin.push_back(rec_.contacts.size());
  if (hook_) hook_->Finish(rec_.controller);
  rec_.integrator_steps = integ_->getNumStepsTaken();
  rec_.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  w_.model->set_state(&w_.initial_state);
}

}  // namespace ukemi
