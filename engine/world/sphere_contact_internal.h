#pragma once
// Compliant contact between the robot's spheres and the environment (half-spaces and boxes), as
// one Force::Custom. It computes exactly the force law of Simbody's CompliantContactSubsystem
// for a CircularPointContact (Hertz with Hunt–Crossley dissipation, Stribeck friction with a
// transition velocity, Simbody's material-combination rules), but without Simbody's
// ContactTrackerSubsystem: the robot's spheres never touch each other (one clique), so every
// pair is a sphere against one of a handful of surfaces and needs no broad phase, no contact
// map and no allocation per evaluation. With JVRC-1's 270 spheres the tracker took 60 % of a
// derivative evaluation (docs/engine.md, Contact). Internal to engine/world (includes Simbody).
#include <Simbody.h>

#include <vector>

#include "engine/world/world_spec.h"

namespace ukemi {

/// A contact sphere fixed on a robot body.
struct ContactSphere {
  SimTK::MobilizedBodyIndex mobod;
  SimTK::Vec3 p_BS;        ///< Center in the body frame [m].
  double radius = 0;       ///< [m]
  int contact_body = -1;   ///< Index in Recording::contact_bodies.
};

/// An environment surface: a half-space (ground, plane) or a box welded to the world.
struct ContactSurfaceSpec {
  bool is_box = false;
  SimTK::UnitVec3 normal{0, 0, 1};  ///< Half-space outward normal (world).
  SimTK::Vec3 point{0};             ///< A point of the half-space's boundary (world).
  SimTK::Transform X_WB;            ///< Box pose.
  SimTK::Vec3 half{0};              ///< Box half extents [m].
  Material material;
};

/// One sphere touching one surface (penetration > 0).
struct SphereContact {
  int sphere = -1, surface = -1;
  SimTK::Vec3 point_W{0};   ///< Contact point, between the undeformed surfaces by stiffness.
  SimTK::Vec3 normal_W{0};  ///< Unit normal from the surface toward the robot.
  double depth = 0;         ///< [m]
  double normal_force = 0;  ///< Hertz + Hunt–Crossley, ≥ 0 (0 while "yanking") [N].
  SimTK::Vec3 force_W{0};   ///< Total force on the robot sphere (normal + friction) [N].
};

class SphereContactForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  SphereContactForceImpl(const SimTK::SimbodyMatterSubsystem& matter,
                         std::vector<ContactSphere> spheres, const Material& robot_material,
                         std::vector<ContactSurfaceSpec> surfaces, double transition_velocity);

  /// Every active contact in `s` (realized to Velocity), into `out` (cleared first).
  void FindContacts(const SimTK::State& s, std::vector<SphereContact>& out) const;
  /// Whether any sphere penetrates any surface (cheaper: positions only).
  const std::vector<ContactSphere>& spheres() const { return spheres_; }

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

 private:
  /// Material constants of one sphere–surface pair (Simbody's combination rules).
  struct PairMaterial {
    double k = 0;       ///< Combined E^(2/3).
    double c = 0;       ///< Combined dissipation [s/m].
    double s_robot = 0; ///< Fraction of the deformation taken by the robot's sphere.
    double us = 0, ud = 0, uv = 0;
  };
  /// Penetration of sphere i into surface j: depth > 0 when touching, with the normal.
  bool Penetration(const SimTK::Vec3& c_W, double r, const ContactSurfaceSpec& surf,
                   SimTK::Vec3& normal_W, double& depth) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<ContactSphere> spheres_;
  std::vector<ContactSurfaceSpec> surfaces_;
  std::vector<PairMaterial> pair_material_;  ///< Per surface (one robot material).
  double vt_;
  mutable std::vector<SphereContact> scratch_;  // calcForce's contacts (no allocation per call).
};

}  // namespace ukemi
