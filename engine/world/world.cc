// Building the Simbody system from a RobotDescription and a WorldSpec (the engine idioms of
// Simbody's TaskSpaceControl-Atlas and ExampleTwoBoxCollide examples).
#include "engine/world/world.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>

#include "engine/common/error.h"
#include "engine/world/run_loop_internal.h"
#include "engine/world/world_impl_internal.h"

namespace ukemi {

using SimTK::MobilizedBody;
using SimTK::Transform;
using SimTK::Vec3;

SimTK::Vec3 ToVec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d FromVec3(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Rotation ToRotation(const Eigen::Matrix3d& R) {
  return SimTK::Rotation(SimTK::Mat33(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2),
                                      R(2, 0), R(2, 1), R(2, 2)));
}
Pose FromTransform(const SimTK::Transform& X) {
  Pose p;
  p.p = FromVec3(X.p());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.R(i, j) = X.R().asMat33()(i, j);
  return p;
}

namespace {

Transform ToTransform(const Pose& X) { return Transform(ToRotation(X.R), ToVec3(X.p)); }

/// Stop stiffness [N·m/rad or N/m]: stiff enough that the joint's full effort pushes it at most
/// ~0.5° past the limit (docs/engine.md).
double StopStiffness(const JointDescription& j, double override_value) {
  if (override_value > 0) return override_value;
  const double effort = j.effort > 0 ? j.effort : 100.0;
  return std::max(1000.0, 115.0 * effort);
}

}  // namespace

Gains DefaultStiffGains(const JointDescription& joint, double joint_inertia) {
  // K: the joint's full effort at 0.05 rad (or 0.05 m) of error. B: critical damping of the
  // joint's own inertia at the initial posture (the diagonal of H), which keeps light links
  // (wrists, fingers) from making the system stiffer than the integrator's step can follow.
  const double effort = joint.effort > 0 ? joint.effort : 100.0;
  Gains g;
  g.K = 20.0 * effort;
  g.B = 2.0 * std::sqrt(g.K * std::max(joint_inertia, 1e-6));
  return g;
}

World::Impl::Impl(const RobotDescription& r, const WorldSpec& s) : robot(r), spec(s) {
  SimTK::Force::UniformGravity(forces, matter, Vec3(0, 0, -spec.sim.gravity));
  BuildRobot();
  BuildSurfaces();
  auto* contact_impl =
      new SphereContactForceImpl(matter, contact_spheres, spec.robot.material, contact_surfaces,
                                 spec.sim.friction_transition_velocity);
  contact = contact_impl;
  SimTK::Force::Custom(forces, contact_impl);  // Takes ownership.
  ResolveTimeline();
  system.realizeTopology();
  SetInitialState();
}

void World::Impl::BuildRobot() {
  if (robot.bodies.empty()) throw InputError(SourceLocation{robot.urdf_path}, "robot has no bodies");
  std::vector<ServoJoint> servo_joints;
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    const SimTK::MobilizedBodyIndex index = AddBody(b);
    mobods.push_back(index);
    AddContactSpheres(b, index);
    const JointDescription& j = robot.bodies[b].joint;
    if (j.type == JointType::kFree || j.type == JointType::kWeld) continue;
    AddJoint(b, index, servo_joints);
  }
  if (armature_ignored)
    notes.push_back("joint armature ignored: this build uses a Simbody without ukemi's armature "
                    "patch (see docs/engine.md, Simbody build)");
  const size_t nj = joints.size();
  commands.q_ref.assign(nj, 0.0);
  commands.qd_ref.assign(nj, 0.0);
  commands.K.assign(nj, 0.0);
  commands.B.assign(nj, 0.0);
  auto* servo_impl = new ServoForceImpl(matter, std::move(servo_joints), &commands);
  servo = servo_impl;
  SimTK::Force::Custom(forces, servo_impl);  // Takes ownership.
}

SimTK::MobilizedBodyIndex World::Impl::AddBody(size_t b) {
  const BodyDescription& bd = robot.bodies[b];
  const Eigen::Vector3d& c = bd.com;
  const Eigen::Matrix3d I_o =
      bd.inertia + bd.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  SimTK::Body::Rigid body(SimTK::MassProperties(
      bd.mass, ToVec3(c),
      SimTK::Inertia(SimTK::Mat33(I_o(0, 0), I_o(0, 1), I_o(0, 2), I_o(1, 0), I_o(1, 1), I_o(1, 2),
                                  I_o(2, 0), I_o(2, 1), I_o(2, 2)))));
  MobilizedBody& parent = bd.parent < 0
                              ? matter.updGround()
                              : matter.updMobilizedBody(mobods[static_cast<size_t>(bd.parent)]);
  const JointDescription& j = bd.joint;
  const Transform X_PJ = ToTransform(j.X_PJ);
  switch (j.type) {
    case JointType::kFree:
      return MobilizedBody::Free(matter.updGround(), Transform(), body, Transform())
          .getMobilizedBodyIndex();
    case JointType::kWeld:
      return MobilizedBody::Weld(parent, X_PJ, body, Transform()).getMobilizedBodyIndex();
    case JointType::kRevolute:
    case JointType::kContinuous: {
      // Pin turns about its frames' z: align z with the URDF axis on both sides.
      const SimTK::Rotation R_JA(SimTK::UnitVec3(ToVec3(j.axis)), SimTK::ZAxis);
      return MobilizedBody::Pin(parent, Transform(X_PJ.R() * R_JA, X_PJ.p()), body,
                                Transform(R_JA, Vec3(0)))
          .getMobilizedBodyIndex();
    }
    case JointType::kPrismatic: {
      const SimTK::Rotation R_JA(SimTK::UnitVec3(ToVec3(j.axis)), SimTK::XAxis);
      return MobilizedBody::Slider(parent, Transform(X_PJ.R() * R_JA, X_PJ.p()), body,
                                   Transform(R_JA, Vec3(0)))
          .getMobilizedBodyIndex();
    }
  }
  return {};
}

void World::Impl::AddContactSpheres(size_t b, SimTK::MobilizedBodyIndex index) {
  const BodyDescription& bd = robot.bodies[b];
  for (const auto& sph : bd.collisions)
    if (!(sph.radius > 0))
      throw InputError(
          SourceLocation{robot.urdf_path},
          "collision sphere '" + sph.name + "' on '" + bd.name + "' has a non-positive radius");
  if (bd.collisions.empty()) return;
  // The robot's spheres never touch each other (one clique): only the environment.
  const int k = static_cast<int>(contact_bodies.size());
  contact_bodies.push_back(bd.name);
  for (const auto& sph : bd.collisions)
    contact_spheres.push_back({index, ToVec3(sph.p_BS), sph.radius, k});
}

void World::Impl::AddJoint(size_t b, SimTK::MobilizedBodyIndex index,
                           std::vector<ServoJoint>& servo_joints) {
  const JointDescription& j = robot.bodies[b].joint;
  joints.push_back({static_cast<int>(b), index, &j});
  const double effort = j.effort * spec.robot.effort_scale;
  effort_limits.push_back(effort);
  servo_joints.push_back({index, effort});
  const auto over = spec.robot.armature.find(j.name);
  const double armature = over != spec.robot.armature.end() ? over->second : j.armature;
  joint_armature.push_back(0);
  if (armature > 0) {
#ifdef SimTK_SIMBODY_HAS_ARMATURE
    // Reflected rotor inertia on the joint's own diagonal of M (the patched articulated-body
    // pass, engine/simbody/armature.patch; docs/engine.md).
    matter.updMobilizedBody(index).setArmature(0, armature);
    joint_armature.back() = armature;
#else
    armature_ignored = true;
#endif
  }
  if (j.has_limits) {
    const double k = StopStiffness(j, spec.sim.stop_stiffness);
    SimTK::Force::MobilityLinearStop(forces, matter.getMobilizedBody(index),
                                     SimTK::MobilizerQIndex(0),
                                     k,    // stiffness [N·m/rad]
                                     0.5,  // dissipation [s/rad]: f = k·x·(1 + d·ẋ)
                                     j.lower, j.upper);
  }
}

void World::Impl::BuildSurfaces() {
  for (size_t i = 0; i < spec.surfaces.size(); ++i) {
    const SurfaceSpec& s = spec.surfaces[i];
    ContactSurfaceSpec cs;
    cs.material = s.material;
    switch (s.kind) {
      case SurfaceKind::kGround:
      case SurfaceKind::kPlane: {
        const Eigen::Vector3d n = s.kind == SurfaceKind::kGround ? Eigen::Vector3d::UnitZ() : s.normal.normalized();
        const Eigen::Vector3d p = s.kind == SurfaceKind::kGround ? Eigen::Vector3d(0, 0, s.height) : s.position;
        cs.normal = SimTK::UnitVec3(ToVec3(n));
        cs.point = ToVec3(p);
        break;
      }
      case SurfaceKind::kBox: {
        if (!(s.size.minCoeff() > 0))
          throw InputError(s.where, "box '" + s.name + "' needs a positive size");
        cs.is_box = true;
        cs.X_WB = Transform(ToRotation(s.R_WS), ToVec3(s.position));
        cs.half = ToVec3(0.5 * s.size);
        break;
      }
      case SurfaceKind::kMesh:
        // Sphere-vs-mesh contact is not modelled (SphereContactForceImpl: half-spaces and
        // boxes): the robot would fall through silently. Refuse instead.
        throw InputError(s.where, "surface '" + s.name + "': contact between the robot's spheres "
                         "and a triangle mesh is not supported",
                         "use a box, a plane or the ground");
    }
    contact_surfaces.push_back(cs);
  }
}

std::pair<int, Pose> World::Impl::ResolveFrame(const std::string& name, const SourceLocation& where) const {
  if (const NamedFrame* f = robot.FindFrame(name)) return {f->body, f->X_BF};
  throw InputError(where, "unknown body or frame '" + name + "' on robot '" + robot.name + "'");
}

void World::Impl::ResolveTimeline() {
  for (const auto& p : spec.pushes) {
    if (!(p.duration_s > 0)) throw InputError(p.where, "push duration must be positive");
    const auto [b, X_BF] = ResolveFrame(p.body, p.where);
    ResolvedPush rp;
    rp.mobod = mobods[static_cast<size_t>(b)];
    rp.station_B = ToVec3(X_BF * p.point);
    rp.force = ToVec3(p.force_in_world ? p.force : Eigen::Vector3d(X_BF.R * p.force));
    rp.in_world = p.force_in_world;
    rp.start = p.start_s;
    rp.end = p.start_s + p.duration_s;
    pushes.push_back(rp);
  }
  for (const auto& imp : spec.impulses) ResolveFrame(imp.body, imp.where);
  if (!pushes.empty()) SimTK::Force::Custom(forces, new PushForceImpl(matter, pushes));
  const NamedFrame* imu = robot.FindFrame(spec.robot.imu_frame);
  if (imu == nullptr) imu = &robot.frames.front();  // The root body's own frame.
  imu_body = imu->body;
  X_B_imu = ToTransform(imu->X_BF);
}

void World::Impl::SetInitialState() {
  SimTK::State s = system.getDefaultState();
  // Joint positions and servo references from the posture.
  for (size_t j = 0; j < joints.size(); ++j) {
    auto it = spec.robot.posture.find(joints[j].desc->name);
    const double q = it == spec.robot.posture.end() ? 0.0 : it->second;
    matter.getMobilizedBody(joints[j].mobod).setOneQ(s, SimTK::MobilizerQIndex(0), q);
    commands.q_ref[j] = q;
  }
  if (robot.bodies.front().joint.type == JointType::kFree) PlaceFloatingBase(s);
  for (size_t j = 0; j < joints.size(); ++j) {
    auto it = spec.robot.joint_velocity.find(joints[j].desc->name);
    if (it != spec.robot.joint_velocity.end())
      matter.getMobilizedBody(joints[j].mobod).setOneU(s, SimTK::MobilizerUIndex(0), it->second);
  }
  system.realize(s, SimTK::Stage::Velocity);

  model = std::make_unique<SimbodyRobotModel>(
      matter, robot, mobods, spec.sim.gravity, spec.robot.effort_scale,
      Eigen::Map<const Eigen::VectorXd>(joint_armature.data(),
                                        static_cast<Eigen::Index>(joint_armature.size())));
  initial_state = s;
  system.realize(initial_state, SimTK::Stage::Velocity);  // A copied State has its cache reset.
  model->set_state(&initial_state);
  SetInitialGains();
  initial_commands = commands;
}

void World::Impl::PlaceFloatingBase(SimTK::State& s) {
  const MobilizedBody& root = matter.getMobilizedBody(mobods.front());
  const Eigen::Vector3d& rpy = spec.robot.base_rpy;
  SimTK::Rotation R_WB = ToRotation(RotationFromRpy(rpy.x(), rpy.y(), rpy.z()));
  root.setQToFitTransform(s, Transform(R_WB, ToVec3(spec.robot.base_position)));
  if (spec.robot.ground_clearance) {
    if (spec.robot.base_rpy.isZero()) R_WB = LevelSupport(s, R_WB);
    double lowest = SimTK::Infinity;
    for (const auto& x : SphereBottoms(s)) lowest = std::min(lowest, x.z());
    double ground_z = 0;
    for (const auto& surf : spec.surfaces)
      if (surf.kind == SurfaceKind::kGround) ground_z = surf.height;
    if (std::isfinite(lowest)) {
      Eigen::Vector3d p = spec.robot.base_position;
      p.z() += ground_z + *spec.robot.ground_clearance - lowest;
      root.setQToFitTransform(s, Transform(R_WB, ToVec3(p)));
    }
  }
  system.realize(s, SimTK::Stage::Position);
  root.setUToFitAngularVelocity(s, ToVec3(spec.robot.base_angular_velocity));
  root.setUToFitLinearVelocity(s, ToVec3(spec.robot.base_linear_velocity));
}

std::vector<Eigen::Vector3d> World::Impl::SphereBottoms(SimTK::State& s) const {
  system.realize(s, SimTK::Stage::Position);
  std::vector<Eigen::Vector3d> out;
  for (const ContactSphere& sph : contact_spheres)
    out.push_back(
        FromVec3(matter.getMobilizedBody(sph.mobod).findStationLocationInGround(s, sph.p_BS)) -
        sph.radius * Eigen::Vector3d::UnitZ());
  return out;
}

// Stand on the support, not on its lowest corner: a posture whose soles are not parallel to the
// base (JVRC-1's half-sitting pitches them 0.57°) would otherwise start on a heel or toe and
// rock onto the soles. Tilts the base so that the plane fitted to the sphere bottoms within
// kSupportBand of the lowest one is horizontal (twice: the set may change).
SimTK::Rotation World::Impl::LevelSupport(SimTK::State& s, SimTK::Rotation R_WB) const {
  constexpr double kSupportBand = 0.01;  // [m]
  const MobilizedBody& root = matter.getMobilizedBody(mobods.front());
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<Eigen::Vector3d> p = SphereBottoms(s);
    if (p.empty()) break;
    double low = SimTK::Infinity;
    for (const auto& x : p) low = std::min(low, x.z());
    Eigen::MatrixXd A(0, 3);
    Eigen::VectorXd z(0);
    for (const auto& x : p) {
      if (x.z() > low + kSupportBand) continue;
      A.conservativeResize(A.rows() + 1, 3);
      z.conservativeResize(z.size() + 1);
      A.row(A.rows() - 1) << x.x(), x.y(), 1.0;
      z(z.size() - 1) = x.z();
    }
    // A plane needs three points spread in both directions (two feet, four corners each).
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
    if (A.rows() < 3 || svd.singularValues()(2) < 1e-3) break;
    const Eigen::Vector3d abc = A.colPivHouseholderQr().solve(z);
    const SimTK::UnitVec3 n(-abc(0), -abc(1), 1.0);  // Fitted plane's normal.
    const SimTK::Vec3 axis = n % SimTK::Vec3(0, 0, 1);
    const double angle = std::asin(std::min(1.0, axis.norm()));
    if (angle < 1e-9) break;
    R_WB = SimTK::Rotation(angle, SimTK::UnitVec3(axis)) * R_WB;
    root.setQToFitTransform(s, Transform(R_WB, ToVec3(spec.robot.base_position)));
  }
  return R_WB;
}

// Default stiff gains scaled by each joint's inertia at the initial posture, then overrides.
// The joint's diagonal of M is Simbody's own (set-up code: its allocations do not matter), so
// that the simulated servos do not depend on how the controller's model computes M.
void World::Impl::SetInitialGains() {
  SimTK::Matrix H;
  matter.calcM(initial_state, H);
  const int off = model->joint_velocity_offset();
  for (size_t j = 0; j < joints.size(); ++j) {
    const auto& name = joints[j].desc->name;
    const double H_jj = H(off + static_cast<int>(j), off + static_cast<int>(j));
    Gains g = DefaultStiffGains(*joints[j].desc, H_jj);
    g.K *= spec.robot.gain_scale;          // Stiffer (or softer) servos...
    g.B *= std::sqrt(spec.robot.gain_scale);  // ...still critically damped.
    if (auto it = spec.robot.gains.find(name); it != spec.robot.gains.end()) g = it->second;
    commands.K[j] = g.K;
    commands.B[j] = g.B;
  }
}

World::World(const RobotDescription& robot, const WorldSpec& spec)
    : impl_(std::make_unique<Impl>(robot, spec)) {}
World::~World() = default;

Recording World::Run(ControlHook* hook, const std::function<bool(double)>& progress) {
  return RunLoop(*impl_, hook, progress).Run();
}
const RobotDescription& World::robot() const { return impl_->robot; }
const RobotModel& World::model() const { return *impl_->model; }
std::vector<Gains> World::initial_gains() const {
  std::vector<Gains> gains(impl_->commands.K.size());
  for (size_t j = 0; j < gains.size(); ++j)
    gains[j] = Gains{impl_->commands.K[j], impl_->commands.B[j]};
  return gains;
}
const std::vector<double>& World::joint_armature() const { return impl_->joint_armature; }
Pose World::initial_base_pose() const {
  return FromTransform(impl_->matter.getMobilizedBody(impl_->mobods.front()).getBodyTransform(impl_->initial_state));
}

}  // namespace ukemi
