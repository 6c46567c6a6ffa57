#pragma once
// A robot as the engine simulates it, independent of Simbody and of the URDF text: a tree of
// rigid bodies (links joined by fixed joints already merged), the joints between them, and what
// each body carries (inertia, collision spheres, visuals, named frames). Built by LoadUrdf().
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/diagnostic.h"

namespace ukemi {

/// A rigid transform X_AB: the pose of frame B in frame A (p_AB, R_AB).
struct Pose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_B) const { return p + R * p_B; }
  Pose operator*(const Pose& X_BC) const { return Pose{p + R * X_BC.p, R * X_BC.R}; }
  Pose Inverse() const { return Pose{-(R.transpose() * p), R.transpose()}; }
};

/// R from URDF roll-pitch-yaw (fixed axes x, then y, then z): R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw);

enum class ShapeKind { kSphere, kBox, kCylinder, kMesh };

/// Geometry of a visual (any kind) or of a collision element before it becomes spheres.
struct Shape {
  ShapeKind kind = ShapeKind::kSphere;
  double radius = 0;                                 ///< Sphere, cylinder [m].
  double length = 0;                                 ///< Cylinder, along its z axis [m].
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    ///< Box full extents [m].
  std::string mesh_path;                             ///< Mesh: resolved absolute path.
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();   ///< Mesh scale.
};

struct Visual {
  std::string name;
  Pose X_BG;  ///< Geometry frame in the (merged) body frame.
  Shape shape;
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
};

/// A contact sphere fixed on a body. Every collision element becomes spheres: a sphere as is,
/// a box / cylinder / mesh by the rule documented in docs/robots.md (corner spheres).
struct CollisionSphere {
  std::string name;
  Eigen::Vector3d p_BS = Eigen::Vector3d::Zero();  ///< Center in the body frame [m].
  double radius = 0;                                ///< [m]
};

/// A named frame fixed on a body: a link merged through a fixed joint, or the body's own frame.
struct NamedFrame {
  std::string name;
  int body = -1;
  Pose X_BF;
};

enum class JointType { kFree, kWeld, kRevolute, kContinuous, kPrismatic };

/// The joint that joins a body to its parent. q = 0 is the URDF's zero.
struct JointDescription {
  std::string name;
  JointType type = JointType::kFree;
  Pose X_PJ;  ///< Joint frame in the parent body frame (the child body frame at q = 0).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< Unit axis in the joint frame.
  bool has_limits = false;
  double lower = 0, upper = 0;  ///< [rad] or [m]
  double effort = 0;            ///< Max |τ| [N·m] or |f| [N]; 0 means unlimited.
  double velocity = 0;          ///< Max |q̇| [rad/s] or [m/s]; 0 means unlimited.
  /// Reflected rotor inertia N²J [kg·m²] or [kg] that the joint's motor adds to the joint's own
  /// diagonal of the mass matrix (rotor_inertia.txt, docs/engine.md). 0: none.
  double armature = 0;
  /// Where `armature` came from: the file (rotor_inertia.txt, the SRDF's <rotor_params>, the
  /// MJCF of `armature from`); "" for none.
  std::string armature_source;
  SourceLocation where;         ///< The <joint> element in the URDF.
};

struct BodyDescription {
  std::string name;  ///< The URDF link name.
  int parent = -1;   ///< Index of the parent body; -1 for the root (joined to the world).
  JointDescription joint;
  double mass = 0;                                        ///< [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< In the body frame [m].
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();      ///< About the COM, body axes [kg·m²].
  std::vector<Visual> visuals;
  std::vector<CollisionSphere> collisions;
  std::vector<std::string> merged_links;  ///< Links welded into this body (fixed/mimic joints).
};

/// A mimic joint that was locked (see docs/robots.md: locked at its value with the master at 0).
struct LockedMimic {
  std::string joint, master;
  double multiplier = 1, offset = 0;
};

/// A moving body's inertia that `repair inertia` changed (docs/robots.md): the principal moments
/// about its COM before and after, in the same principal axes (ascending before).
struct InertiaRepair {
  std::string link;                                  ///< The body's link (the one its joint moves).
  SourceLocation where;                              ///< That link's <inertia> (or <link>) element.
  Eigen::Vector3d before = Eigen::Vector3d::Zero();  ///< [kg·m²]
  Eigen::Vector3d after = Eigen::Vector3d::Zero();   ///< [kg·m²]
  double max_change = 0;                             ///< max |after - before| [kg·m²]
  std::string reason;  ///< What was impossible: "zero", "not positive definite", ...
};

struct RobotDescription {
  std::string name;
  std::string urdf_path;
  bool fixed_base = false;  ///< Root link named "world": the first body is welded or jointed to it.
  std::vector<BodyDescription> bodies;  ///< Parents before children; bodies[0] is the root.
  std::vector<NamedFrame> frames;       ///< Includes one frame per body, named like the body.
  std::vector<LockedMimic> locked_mimics;
  /// The actuator file that gave the joints' armature (rotor_inertia.txt); "" if the robot has
  /// none (every armature 0, and a note says so).
  std::string rotor_inertia_file;
  std::vector<Diagnostic> warnings;
  /// The moving bodies whose inertia `repair inertia` changed (empty without the clause).
  std::vector<InertiaRepair> inertia_repairs;

  /// Index of the body with this name, or of the body a merged link was welded into; -1 if none.
  int FindBody(const std::string& name) const;
  /// The named frame (body or merged link or fixed frame); nullptr if none.
  const NamedFrame* FindFrame(const std::string& name) const;
  /// Index of the body whose inbound joint has this name (movable joints only); -1 if none.
  int FindJoint(const std::string& joint_name) const;
  /// Names of the movable joints, in body order (the generalized-coordinate order of joints).
  std::vector<std::string> JointNames() const;
  double TotalMass() const;
};

}  // namespace ukemi
