#include "bench/engine/mujoco_drop.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include "bench/engine/sphere_urdf.h"
#include "engine/world/world.h"

namespace ukemi::bench {
namespace {

// MuJoCo's default warning handler also appends to MUJOCO_LOG.TXT in the working directory.
void WarnToStderr(const char* message) { std::fprintf(stderr, "mujoco warning: %s\n", message); }

}  // namespace

std::string FloatingBaseWrapperUrdf(const std::string& urdf, const std::string& root_link) {
  const size_t robot = urdf.find("<robot");
  const size_t open_end = robot == std::string::npos ? robot : urdf.find('>', robot);
  if (open_end == std::string::npos) throw std::runtime_error("URDF without a <robot> element");
  // MuJoCo's URDF parser maps a link named `world` onto its world body (so the box is static
  // and is the floor) and a `floating` joint onto a free joint.
  const std::string extra =
      "\n  <link name=\"world\">\n"
      "    <collision name=\"floor\">\n"
      "      <origin xyz=\"0 0 -0.5\" rpy=\"0 0 0\"/>\n"
      "      <geometry><box size=\"20 20 1\"/></geometry>\n"
      "    </collision>\n"
      "  </link>\n"
      "  <joint name=\"base_free\" type=\"floating\">\n"
      "    <parent link=\"world\"/>\n"
      "    <child link=\"" + root_link + "\"/>\n"
      "  </joint>";
  std::string out = urdf;
  out.insert(open_end + 1, extra);
  return out;
}

MujocoDrop::MujocoDrop(const RobotDescription& robot, const std::map<std::string, double>& posture,
                       double drop_height, double timestep_s, ServoDamping damping,
                       double effort_scale)
    : damping_(damping) {
  mju_user_warning = WarnToStderr;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("ukemi_engine_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "floating_base.urdf";
  std::ofstream(path) << FloatingBaseWrapperUrdf(SphereModelUrdf(robot),
                                                 robot.bodies.front().name);

  char error[1000] = "";
  m_.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  std::filesystem::remove_all(dir);
  if (m_ == nullptr) throw std::runtime_error("mj_loadXML(" + path.string() + "): " + error);
  m_->opt.timestep = timestep_s;
  // ukemi puts all robot spheres in one contact clique (no self-contact); do the same: robot
  // geoms keep contype 1 but lose their affinity, so they collide with the floor only.
  for (int g = 0; g < m_->ngeom; ++g)
    if (m_->geom_bodyid[g] != 0) m_->geom_conaffinity[g] = 0;
  d_.reset(mj_makeData(m_.get()));

  for (int j = 0; j < m_->njnt; ++j)
    if (m_->jnt_type[j] == mjJNT_FREE) free_qpos_ = m_->jnt_qposadr[j];
  if (free_qpos_ < 0) throw std::runtime_error("the wrapper URDF gave MuJoCo no free joint");
  for (const auto& [name, q] : posture) {
    const int id = mj_name2id(m_.get(), mjOBJ_JOINT, name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo model has no joint '" + name + "'");
    d_->qpos[m_->jnt_qposadr[id]] = q;
  }
  // Lift the free joint so that the lowest collision sphere is drop_height above z = 0.
  mj_kinematics(m_.get(), d_.get());
  double lowest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < m_->ngeom; ++g) {
    if (m_->geom_bodyid[g] == 0) continue;
    if (m_->geom_type[g] != mjGEOM_SPHERE)
      throw std::runtime_error("expected sphere collisions only (SphereModelUrdf)");
    lowest = std::min(lowest, d_->geom_xpos[3 * g + 2] - m_->geom_size[3 * g]);
  }
  d_->qpos[free_qpos_ + 2] += drop_height - lowest;
  for (const auto& body : robot.bodies) {
    if (body.joint.armature <= 0) continue;
    const int id = mj_name2id(m_.get(), mjOBJ_JOINT, body.joint.name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo model has no joint '" + body.joint.name + "'");
    m_->dof_armature[m_->jnt_dofadr[id]] = body.joint.armature;
  }
  mj_forward(m_.get(), d_.get());

  std::vector<double> M(static_cast<size_t>(m_->nv) * static_cast<size_t>(m_->nv));
  mj_fullM(m_.get(), M.data(), d_->qM);
  for (const auto& body : robot.bodies) {
    const JointDescription& jd = body.joint;
    if (jd.type != JointType::kRevolute && jd.type != JointType::kContinuous &&
        jd.type != JointType::kPrismatic)
      continue;
    const int id = mj_name2id(m_.get(), mjOBJ_JOINT, jd.name.c_str());
    if (id < 0) throw std::runtime_error("MuJoCo model has no joint '" + jd.name + "'");
    Servo s;
    s.qpos_adr = m_->jnt_qposadr[id];
    s.dof_adr = m_->jnt_dofadr[id];
    s.q_ref = d_->qpos[s.qpos_adr];
    const size_t diagonal = static_cast<size_t>(s.dof_adr) * static_cast<size_t>(m_->nv + 1);
    const Gains g = DefaultStiffGains(jd, M[diagonal]);
    s.K = g.K;
    s.B = g.B;
    s.effort = jd.effort * effort_scale;
    s.has_limits = jd.has_limits;
    s.lower = jd.lower;
    s.upper = jd.upper;
    if (damping_ != ServoDamping::kExplicit) m_->dof_damping[s.dof_adr] = s.B;
    servos_.push_back(s);
  }
  qpos0_.assign(d_->qpos, d_->qpos + m_->nq);
}

MujocoDrop::~MujocoDrop() = default;
void MujocoDrop::ModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void MujocoDrop::DataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

void MujocoDrop::Reset() {
  mj_resetData(m_.get(), d_.get());
  std::copy(qpos0_.begin(), qpos0_.end(), d_->qpos);
}

MujocoRunResult MujocoDrop::Run(double duration_s, const std::vector<double>& probe_times) {
  MujocoRunResult r;
  const double dt = m_->opt.timestep;
  double x_impact = 0, y_impact = 0;
  r.saturated_s.assign(servos_.size(), 0.0);
  r.hit_limit.assign(servos_.size(), false);
  size_t next_probe = 0;
  while (d_->time < duration_s - 0.5 * dt) {
    const bool falling = r.first_impact_s < 0;
    if (next_probe < probe_times.size() && d_->time >= probe_times[next_probe] - 0.5 * dt) {
      MujocoRunResult::Probe p;
      p.t = d_->time;
      p.base_p = Eigen::Vector3d(d_->qpos[free_qpos_], d_->qpos[free_qpos_ + 1], d_->qpos[free_qpos_ + 2]);
      // z axis of the base from its quaternion (w, x, y, z): R(2,2) = 1 − 2(x² + y²).
      const double* quat = d_->qpos + free_qpos_ + 3;
      p.tilt_rad = std::acos(std::clamp(1 - 2 * (quat[1] * quat[1] + quat[2] * quat[2]), -1.0, 1.0));
      for (const Servo& s : servos_) p.q.push_back(d_->qpos[s.qpos_adr]);
      r.probes.push_back(p);
      ++next_probe;
    }
    for (size_t i = 0; i < servos_.size(); ++i) {
      const Servo& s = servos_[i];
      const double q = d_->qpos[s.qpos_adr];
      const double qd = d_->qvel[s.dof_adr];
      double tau = s.K * (s.q_ref - q);
      if (damping_ != ServoDamping::kImplicit) tau -= s.B * qd;
      if (s.effort > 0) {
        if (std::abs(tau) >= s.effort) r.saturated_s[i] += dt;
        tau = std::clamp(tau, -s.effort, s.effort);
      }
      if (damping_ == ServoDamping::kImplicitClamped) tau += s.B * qd;  // Cancels the damping's explicit part.
      d_->qfrc_applied[s.dof_adr] = tau;
      if (s.has_limits && (q < s.lower || q > s.upper)) r.hit_limit[i] = true;
      if (falling) r.fall_qd_max = std::max(r.fall_qd_max, std::abs(qd));
    }
    const double t = d_->time;
    mj_step(m_.get(), d_.get());  // Collides at the state of time t, then integrates.
    ++r.steps;
    if (r.first_impact_s < 0 && d_->ncon > 0) {
      r.first_impact_s = t;
      x_impact = d_->qpos[free_qpos_];
      y_impact = d_->qpos[free_qpos_ + 1];
    }
  }
  r.sim_s = d_->time;
  r.end_base_z = d_->qpos[free_qpos_ + 2];
  if (r.first_impact_s >= 0)
    r.slide_m = std::hypot(d_->qpos[free_qpos_] - x_impact, d_->qpos[free_qpos_ + 1] - y_impact);
  for (int i = 0; i < m_->nq; ++i) r.finite = r.finite && std::isfinite(d_->qpos[i]);
  for (int i = 0; i < m_->nv; ++i) r.finite = r.finite && std::isfinite(d_->qvel[i]);
  // MuJoCo resets the state itself when accelerations blow up; count that as a failure too.
  r.finite = r.finite && d_->warning[mjWARN_BADQACC].number == 0;
  return r;
}

}  // namespace ukemi::bench
