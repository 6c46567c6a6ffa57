#pragma once
// Simbody-side: the joint servos and the timeline pushes as Force::Custom implementations.
// Internal to engine/world (includes Simbody).
#include <Simbody.h>

#include <vector>

#include "engine/world/world_spec.h"

namespace ukemi {

/// One actuated joint as the servos see it.
struct ServoJoint {
  SimTK::MobilizedBodyIndex mobod;
  double effort = 0;  ///< Saturation |τ| ≤ effort; 0 = unlimited.
};

/// Commands shared between the control loop (writer, between integrator steps) and the force.
struct ServoCommands {
  std::vector<double> q_ref, qd_ref, K, B;
};

/// τ = K(q_ref − q) + B(q̇_ref − q̇), clamped to ±effort, per joint; evaluated by the integrator
/// at every stage (the motor's PD runs faster than the control loop).
class ServoForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  ServoForceImpl(const SimTK::SimbodyMatterSubsystem& matter, std::vector<ServoJoint> joints,
                 const ServoCommands* commands)
      : matter_(matter), joints_(std::move(joints)), commands_(commands) {}
  /// The torque joint j applies in state s.
  double Torque(const SimTK::State& s, size_t j) const;
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<ServoJoint> joints_;
  const ServoCommands* commands_;
};

/// A resolved push: a force at a station of a mobilized body during [start, end).
struct ResolvedPush {
  SimTK::MobilizedBodyIndex mobod;
  SimTK::Vec3 station_B;
  SimTK::Vec3 force;
  bool in_world = true;
  double start = 0, end = 0;
};

class PushForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  PushForceImpl(const SimTK::SimbodyMatterSubsystem& matter, std::vector<ResolvedPush> pushes)
      : matter_(matter), pushes_(std::move(pushes)) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  const SimTK::SimbodyMatterSubsystem& matter_;
  std::vector<ResolvedPush> pushes_;
};

}  // namespace ukemi
