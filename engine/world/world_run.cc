// The run loop: integrate between control ticks, record samples, apply the timeline, watch for
// stop contacts, first contacts and divergence.
#include <Eigen/QR>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <set>

#include "engine/common/error.h"
#include "engine/world/world_impl_internal.h"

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

/// Signed distance from a point to a surface (negative inside).
double SurfaceDistance(const SurfaceSpec& s, const Eigen::Vector3d& p) {
  switch (s.kind) {
    case SurfaceKind::kGround: return p.z() - s.height;
    case SurfaceKind::kPlane: return s.normal.normalized().dot(p - s.position);
    case SurfaceKind::kBox: {
      const Eigen::Vector3d q = s.R_WS.transpose() * (p - s.position);
      const Eigen::Vector3d h = 0.5 * s.size;
      const Eigen::Vector3d d = q.cwiseAbs() - h;
      const double outside = d.cwiseMax(0.0).norm();
      return outside > 0 ? outside : d.maxCoeff();
    }
    case SurfaceKind::kMesh: break;
  }
  return 1e300;
}

bool AllFinite(const SimTK::Vector& v) {
  for (int i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

/// Per-run bookkeeping that is not part of the Recording.
struct RunState {
  std::vector<int> stop_episode;   // Per joint: index in stop_hits of the open contact, or -1.
  std::vector<bool> touched;       // Per contact body: already had its first contact.
  size_t untouched = 0;
};

}  // namespace

Recording World::Impl::Run(ControlHook* hook, const std::function<bool(double)>& progress) {
  const auto wall_start = std::chrono::steady_clock::now();
  const SimulationSettings& sim = spec.sim;
  const size_t nj = joints.size();
  Recording rec;
  for (const auto& j : joints) rec.joint_names.push_back(j.desc->name);
  rec.joint_effort = effort_limits;
  rec.notes = notes;
  for (const auto& b : robot.bodies) rec.body_names.push_back(b.name);
  rec.contact_bodies = contact_bodies;
  // Reserve every series once: growing them sample by sample costs reallocations and page
  // faults on the hot path.
  {
    const auto n = static_cast<size_t>(sim.duration_s / sim.record_period_s) + 2;
    rec.t.reserve(n);
    rec.phase.reserve(n);
    rec.base.reserve(n);
    for (auto* v : {&rec.com, &rec.com_velocity, &rec.linear_momentum, &rec.angular_momentum,
                    &rec.imu_specific_force, &rec.imu_angular_velocity})
      v->reserve(n);
    for (auto* v : {&rec.q, &rec.qd, &rec.tau, &rec.K, &rec.B}) v->reserve(n * nj);
    rec.contact_normal_force.reserve(n * contact_bodies.size());
    rec.body_poses.reserve(n * mobods.size());
    rec.contacts_begin.reserve(n + 1);
  }

  commands = initial_commands;
  auto integ = MakeIntegrator(system, sim.integrator, sim.max_step_s);
  integ->setAccuracy(sim.accuracy);
  integ->setMaximumStepSize(sim.max_step_s);
  // The recorder does not cut the integrator's steps: steps end only at control ticks that can
  // change the commands, timeline events and the end, and samples between two steps are taken
  // on a scratch state interpolated by cubic Hermite from both ends' y and ẏ (Simbody's own
  // interpolation copies the whole State, caches included, per sample: 30 % of a run). Every
  // internal step is returned (stop hits, first contacts, divergence are checked at each).
  integ->setAllowInterpolation(false);
  integ->setReturnEveryInternalStep(true);
  integ->initialize(initial_state);

  RunState rs;
  rs.stop_episode.assign(nj, -1);
  rs.touched.assign(contact_bodies.size(), false);
  rs.untouched = contact_bodies.size();

  std::set<double> events;  // Times at which the timeline changes the dynamics.
  for (const auto& p : pushes) {
    events.insert(p.start);
    events.insert(p.end);
  }
  for (const auto& imp : spec.impulses) events.insert(imp.time_s);

  const double eps = 1e-9;
  const SimTK::Vec3 g_W(0, 0, -sim.gravity);
  double next_record = 0, next_control = 0, next_progress = 0;
  long long record_index = 0, control_index = 0;

  std::vector<SphereContact> found;  // Reused: no allocation per sample.
  auto contact_forces = [&](const SimTK::State& s, std::vector<double>& per_body,
                            std::vector<ContactSample>* points) {
    per_body.assign(contact_bodies.size(), 0.0);
    contact->FindContacts(s, found);
    for (const SphereContact& c : found) {
      const int k = contact_spheres[static_cast<size_t>(c.sphere)].contact_body;
      per_body[static_cast<size_t>(k)] += c.normal_force;
      if (points) points->push_back({k, FromVec3(c.point_W), FromVec3(c.normal_W), c.normal_force});
    }
  };

  auto check_step = [&](const SimTK::State& s) {
    for (size_t j = 0; j < nj; ++j) {
      const JointDescription& d = *joints[j].desc;
      if (!d.has_limits) continue;
      const double q = matter.getMobilizedBody(joints[j].mobod).getOneQ(s, SimTK::MobilizerQIndex(0));
      const double depth = q < d.lower ? d.lower - q : (q > d.upper ? q - d.upper : 0.0);
      if (depth > 0) {
        if (rs.stop_episode[j] < 0) {
          rs.stop_episode[j] = static_cast<int>(rec.stop_hits.size());
          rec.stop_hits.push_back({d.name, s.getTime(), depth, q > d.upper});
        } else {
          auto& hit = rec.stop_hits[static_cast<size_t>(rs.stop_episode[j])];
          hit.depth = std::max(hit.depth, depth);
        }
      } else {
        rs.stop_episode[j] = -1;
      }
    }
    if (rs.untouched > 0) {
      // Touching = an active contact (penetration > 0).
      contact->FindContacts(s, found);
      for (const SphereContact& c : found) {
        const auto k = static_cast<size_t>(contact_spheres[static_cast<size_t>(c.sphere)].contact_body);
        if (rs.touched[k]) continue;
        rs.touched[k] = true;
        --rs.untouched;
        rec.first_contacts.push_back({contact_bodies[k], spec.surfaces[static_cast<size_t>(c.surface)].name,
                                      s.getTime(), s.getTime() < eps});
      }
    }
  };

  auto diverged = [&](const SimTK::State& s) -> std::string {
    const bool finite = AllFinite(s.getQ()) && AllFinite(s.getU());
    double worst_speed = -1;
    std::string worst = robot.bodies.front().name;
    for (size_t b = 0; b < mobods.size(); ++b) {
      const double v = finite ? matter.getMobilizedBody(mobods[b]).getBodyOriginVelocity(s).norm() : 0;
      if (!std::isfinite(v) || v > worst_speed) {
        worst_speed = std::isfinite(v) ? v : SimTK::Infinity;
        worst = robot.bodies[b].name;
      }
    }
    if (!finite) return "the state became non-finite (NaN or Inf)";
    if (worst_speed > 100.0)
      return "body '" + worst + "' moves at " + std::to_string(worst_speed) + " m/s (> 100 m/s)";
    return {};
  };

  auto diverged_hint = [&](const SimTK::State& s) -> std::string {
    const std::string why = diverged(s);
    if (!why.empty()) return why;
    double fastest = -1;
    std::string name;
    for (size_t b = 0; b < mobods.size(); ++b) {
      const double v = matter.getMobilizedBody(mobods[b]).getBodyOriginVelocity(s).norm();
      if (v > fastest) { fastest = v; name = robot.bodies[b].name; }
    }
    return "fastest body '" + name + "' at " + std::to_string(fastest) + " m/s";
  };

  auto sample = [&](const SimTK::State& s) {
    system.realize(s, SimTK::Stage::Acceleration);
    rec.t.push_back(s.getTime());
    rec.phase.push_back(hook ? hook->phase() : "hold");
    const SimTK::MobilizedBody& root = matter.getMobilizedBody(mobods.front());
    rec.base.push_back(FromTransform(root.getBodyTransform(s)));
    rec.com.push_back(FromVec3(matter.calcSystemMassCenterLocationInGround(s)));
    rec.com_velocity.push_back(FromVec3(matter.calcSystemMassCenterVelocityInGround(s)));
    const SimTK::SpatialVec h = matter.calcSystemCentralMomentum(s);
    rec.angular_momentum.push_back(FromVec3(h[0]));
    rec.linear_momentum.push_back(FromVec3(h[1]));
    const SimTK::MobilizedBody& imu = matter.getMobilizedBody(mobods[static_cast<size_t>(imu_body)]);
    const SimTK::Rotation R_WI = imu.getBodyRotation(s) * X_B_imu.R();
    const SimTK::Vec3 a_W = imu.findStationAccelerationInGround(s, X_B_imu.p());
    rec.imu_specific_force.push_back(FromVec3(~R_WI * (a_W - g_W)));
    rec.imu_angular_velocity.push_back(FromVec3(~R_WI * imu.getBodyAngularVelocity(s)));
    for (size_t j = 0; j < nj; ++j) {
      const SimTK::MobilizedBody& mb = matter.getMobilizedBody(joints[j].mobod);
      rec.q.push_back(mb.getOneQ(s, SimTK::MobilizerQIndex(0)));
      rec.qd.push_back(mb.getOneU(s, SimTK::MobilizerUIndex(0)));
      rec.tau.push_back(servo->Torque(s, j));
      rec.K.push_back(commands.K[j]);
      rec.B.push_back(commands.B[j]);
    }
    std::vector<double> fn;
    rec.contacts_begin.push_back(rec.contacts.size());
    contact_forces(s, fn, &rec.contacts);
    rec.contact_normal_force.insert(rec.contact_normal_force.end(), fn.begin(), fn.end());
    for (const auto& mbx : mobods)
      rec.body_poses.push_back(FromTransform(matter.getMobilizedBody(mbx).getBodyTransform(s)));
  };

  auto tick = [&](const SimTK::State& s) {
    system.realize(s, SimTK::Stage::Acceleration);
    model->set_state(&s);
    SensorReadings in;
    in.t = s.getTime();
    in.q = model->joint_q();
    in.qd = model->joint_qd();
    const SimTK::MobilizedBody& imu = matter.getMobilizedBody(mobods[static_cast<size_t>(imu_body)]);
    const SimTK::Transform X_WI = imu.getBodyTransform(s) * X_B_imu;
    in.imu_pose = FromTransform(X_WI);
    in.imu_specific_force = FromVec3(~X_WI.R() * (imu.findStationAccelerationInGround(s, X_B_imu.p()) - g_W));
    in.imu_angular_velocity = FromVec3(~X_WI.R() * imu.getBodyAngularVelocity(s));
    in.com = FromVec3(matter.calcSystemMassCenterLocationInGround(s));
    in.com_velocity = FromVec3(matter.calcSystemMassCenterVelocityInGround(s));
    std::vector<double> fn;
    contact_forces(s, fn, &in.contacts);
    in.contact_bodies = &contact_bodies;
    in.contact_normal_force = Eigen::Map<Eigen::VectorXd>(fn.data(), static_cast<Eigen::Index>(fn.size()));
    ServoCommand cmd;
    auto vec = [](const std::vector<double>& v) {
      return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())).eval();
    };
    cmd.q_ref = vec(commands.q_ref);
    cmd.qd_ref = vec(commands.qd_ref);
    cmd.K = vec(commands.K);
    cmd.B = vec(commands.B);
    hook->Tick(in, *model, cmd);
    UKEMI_DEMAND(cmd.q_ref.size() == static_cast<Eigen::Index>(nj) && cmd.K.size() == static_cast<Eigen::Index>(nj),
                 "controller returned commands of the wrong size");
    for (size_t j = 0; j < nj; ++j) {
      const auto i = static_cast<Eigen::Index>(j);
      const std::pair<const char*, double> fields[] = {
          {"q_ref", cmd.q_ref(i)}, {"qd_ref", cmd.qd_ref(i)}, {"K", cmd.K(i)}, {"B", cmd.B(i)}};
      for (const auto& [what, value] : fields)
        if (!std::isfinite(value))
          throw RuntimeFailure(s.getTime(), "the controller's command for joint '" + joints[j].desc->name +
                               "' is not finite (" + what + " = " + std::to_string(value) + ")");
      commands.q_ref[j] = cmd.q_ref(i);
      commands.qd_ref[j] = cmd.qd_ref(i);
      commands.K[j] = cmd.K(i);
      commands.B[j] = cmd.B(i);
    }
  };

  auto apply_impulse = [&](SimTK::State& s, const ImpulseSpec& imp) {
    // Least-kinetic-energy velocity change that gives the point Δv: Δu = M⁻¹Jᵀ(J M⁻¹ Jᵀ)⁻¹ Δv.
    system.realize(s, SimTK::Stage::Position);
    const auto [b, X_BF] = ResolveFrame(imp.body, imp.where);
    const SimTK::MobilizedBodyIndex mbx = mobods[static_cast<size_t>(b)];
    const SimTK::Vec3 station = ToVec3(X_BF * imp.point);
    SimTK::Matrix J;
    matter.calcStationJacobian(s, mbx, station, J);
    const int n = s.getNU();
    SimTK::Matrix MinvJt(n, 3);
    for (int k = 0; k < 3; ++k) {
      SimTK::Vector col(n), out(n);
      for (int i = 0; i < n; ++i) col[i] = J(k, i);
      matter.multiplyByMInv(s, col, out);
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
    for (int i = 0; i < n; ++i) du[i] = MinvJt(i, 0) * lambda[0] + MinvJt(i, 1) * lambda[1] + MinvJt(i, 2) * lambda[2];
    s.updU() += du;
  };

  // Bodies resting on a surface at t = 0 (within 1 mm: the placement puts the lowest sphere
  // exactly on the ground, the other sole spheres a fraction of a millimetre above it) are
  // "touching at start", so a standing robot's feet never count as a first impact.
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(mobods[b]);
    for (const auto& sph : robot.bodies[b].collisions) {
      const Eigen::Vector3d c = FromVec3(mb.findStationLocationInGround(initial_state, ToVec3(sph.p_BS)));
      for (size_t i = 0; i < spec.surfaces.size(); ++i) {
        const double gap = SurfaceDistance(spec.surfaces[i], c) - sph.radius;
        if (gap > kRestingGap) continue;
        for (size_t k = 0; k < contact_bodies.size(); ++k) {
          if (contact_bodies[k] != robot.bodies[b].name || rs.touched[k]) continue;
          rs.touched[k] = true;
          --rs.untouched;
          rec.first_contacts.push_back({contact_bodies[k], spec.surfaces[i].name, 0.0, true});
        }
      }
    }
  }

  // The last step's end, for interpolating samples inside the next step.
  SimTK::State scratch = initial_state;
  double t_prev = 0;
  SimTK::Vector y_prev, ydot_prev, y_interp;
  auto remember_step = [&](const SimTK::State& s) {
    system.realize(s, SimTK::Stage::Acceleration);  // Done by the integrator already: no cost.
    t_prev = s.getTime();
    y_prev = s.getY();
    ydot_prev = s.getYDot();
  };
  auto interpolated = [&](const SimTK::State& s, double t) -> const SimTK::State& {
    system.realize(s, SimTK::Stage::Acceleration);
    const double h = s.getTime() - t_prev;
    const double x = (t - t_prev) / h;
    const double h00 = (1 + 2 * x) * (1 - x) * (1 - x), h10 = x * (1 - x) * (1 - x);
    const double h01 = x * x * (3 - 2 * x), h11 = x * x * (x - 1);
    const SimTK::Vector& y1 = s.getY();
    const SimTK::Vector& ydot1 = s.getYDot();
    y_interp.resize(y1.size());
    for (int i = 0; i < y1.size(); ++i)
      y_interp[i] = h00 * y_prev[i] + h * h10 * ydot_prev[i] + h01 * y1[i] + h * h11 * ydot1[i];
    scratch.setTime(t);
    scratch.updY() = y_interp;
    return scratch;
  };

  try {
    while (true) {
      const double t = integ->getTime();
      bool modified = false;
      // Without a hook nothing happens at a tick, so the integrator does not stop there and
      // several ticks may pass in one step: count them all.
      while (t >= next_control - eps) {
        if (hook) {
          tick(integ->getState());
          modified = true;
        }
        ++rec.control_ticks;
        next_control = static_cast<double>(++control_index) * sim.control_period_s;
      }
      for (const auto& imp : spec.impulses) {
        if (std::abs(imp.time_s - t) < eps) {
          apply_impulse(integ->updAdvancedState(), imp);
          integ->reinitialize(SimTK::Stage::Velocity, false);
          modified = false;
        }
      }
      if (modified) {
        integ->updAdvancedState().invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
        integ->reinitialize(SimTK::Stage::Dynamics, false);
      }
      if (events.count(t) == 0) {
        // Pushes starting or ending exactly now: restart so the next step sees the new force.
        for (double e : events)
          if (std::abs(e - t) < eps) {
            integ->reinitialize(SimTK::Stage::Dynamics, false);
            break;
          }
      }
      if (t >= next_record - eps) {
        sample(integ->getState());
        next_record = static_cast<double>(++record_index) * sim.record_period_s;
      }
      remember_step(integ->getState());
      if (t >= sim.duration_s - eps) {
        rec.complete = true;
        break;
      }
      if (progress && t >= next_progress - eps) {
        if (!progress(t)) {
          rec.failure = "interrupted at t = " + std::to_string(t) + " s";
          break;
        }
        next_progress += 0.05;
      }
      // Hard stops (no step crosses them): ticks of a hook, timeline events, the end.
      double hard_stop = hook ? std::min(next_control, sim.duration_s) : sim.duration_s;
      auto ev = events.upper_bound(t + eps);
      if (ev != events.end()) hard_stop = std::min(hard_stop, *ev);
      // Step until the next record time is reached or passed, sampling the record times that
      // fall inside each step on the interpolated scratch state.
      while (integ->getTime() < std::min(next_record, hard_stop) - eps) {
        integ->stepTo(hard_stop, hard_stop);
        const SimTK::State& s = integ->getState();
        const std::string why = diverged(s);
        if (!why.empty()) throw RuntimeFailure(s.getTime(), why);
        check_step(s);
        while (next_record < s.getTime() - eps) {
          sample(interpolated(s, next_record));
          next_record = static_cast<double>(++record_index) * sim.record_period_s;
        }
        if (s.getTime() < hard_stop - eps) remember_step(s);
        if (progress && s.getTime() >= next_progress - eps) break;  // Report (and maybe stop).
      }
    }
  } catch (const RuntimeFailure& e) {
    rec.failure = "runtime failure at t = " + FormatTime(e.time_s()) + ": " + e.what();
  } catch (const std::exception& e) {
    // Simbody throws when a step cannot meet the accuracy even at its minimum size: the state is
    // diverging. Name the fastest body, which is where it starts.
    rec.failure = "runtime failure at t = " + FormatTime(integ->getTime()) + ": the integrator failed (" +
                  OneLine(e.what()) + "); " + diverged_hint(integ->getState());
  }
  rec.contacts_begin.push_back(rec.contacts.size());
  if (hook) hook->Finish(rec.controller);
  rec.integrator_steps = integ->getNumStepsTaken();
  rec.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  model->set_state(&initial_state);
  return rec;
}

}  // namespace ukemi
