#pragma once
// World's Simbody internals, shared by world.cc (building) and run_loop.cc (running).
#include <Simbody.h>

#include <memory>
#include <vector>

#include "engine/model/simbody_robot_model_internal.h"
#include "engine/world/servo_force_internal.h"
#include "engine/world/sphere_contact_internal.h"
#include "engine/world/world.h"

namespace ukemi {

/// A movable joint and where its coordinate lives.
struct JointSlot {
  int body = -1;
  SimTK::MobilizedBodyIndex mobod;
  const JointDescription* desc = nullptr;
};

struct World::Impl {
  Impl(const RobotDescription& r, const WorldSpec& s);

  RobotDescription robot;
  WorldSpec spec;

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};

  std::vector<SimTK::MobilizedBodyIndex> mobods;  ///< Per robot body.
  std::vector<JointSlot> joints;                  ///< Per movable joint.
  std::vector<double> effort_limits;              ///< Per movable joint, after effort scale.
  std::vector<double> joint_armature;  ///< Per movable joint, as simulated (0: none or ignored).
  bool armature_ignored = false;  ///< The robot has armature this Simbody cannot model.
  std::vector<std::string> notes;  ///< For the report (Recording::notes).
  std::vector<std::string> contact_bodies;
  std::vector<ContactSphere> contact_spheres;       ///< The robot's, in body order.
  std::vector<ContactSurfaceSpec> contact_surfaces;  ///< Per WorldSpec::surfaces entry.
  const SphereContactForceImpl* contact = nullptr;   // Owned by its Force::Custom handle.
  ServoCommands commands;
  ServoCommands initial_commands;
  const ServoForceImpl* servo = nullptr;  // Owned by the Force::Custom handle.
  std::vector<ResolvedPush> pushes;
  std::unique_ptr<SimbodyRobotModel> model;
  SimTK::State initial_state;
  int imu_body = 0;
  SimTK::Transform X_B_imu;

  void BuildRobot();
  SimTK::MobilizedBodyIndex AddBody(size_t b);  // Its mobilizer to the parent.
  void AddContactSpheres(size_t b, SimTK::MobilizedBodyIndex index);
  /// The joint's slot, servo, armature and stops.
  void AddJoint(size_t b, SimTK::MobilizedBodyIndex index, std::vector<ServoJoint>& servo_joints);
  void BuildSurfaces();
  void ResolveTimeline();
  void SetInitialState();
  /// Base pose (levelled and on the ground with ground_clearance) and velocity.
  void PlaceFloatingBase(SimTK::State& s);
  /// The bottoms of the contact spheres in the world at `s` (realized to Position here).
  std::vector<Eigen::Vector3d> SphereBottoms(SimTK::State& s) const;
  SimTK::Rotation LevelSupport(SimTK::State& s, SimTK::Rotation R_WB) const;
  void SetInitialGains();
  /// Frame by name → (body index, X_BF); throws InputError at `where` when unknown.
  std::pair<int, Pose> ResolveFrame(const std::string& name, const SourceLocation& where) const;
};

SimTK::Vec3 ToVec3(const Eigen::Vector3d& v);
Eigen::Vector3d FromVec3(const SimTK::Vec3& v);
SimTK::Rotation ToRotation(const Eigen::Matrix3d& R);
Pose FromTransform(const SimTK::Transform& X);

}  // namespace ukemi
