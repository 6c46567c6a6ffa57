#pragma once
// Sphere-vs-box contact for Simbody 3.7, which has a Brick geometry but no tracker pairing it
// with a sphere: without this, a sphere falls through a box silently. The tracker emits a
// CircularPointContact so the standard Hertz/Hunt–Crossley generator of
// CompliantContactSubsystem computes the force, exactly as for sphere-vs-half-space.
#include <Simbody.h>

namespace ukemi {

class SphereBrickTracker : public SimTK::ContactTracker {
 public:
  SphereBrickTracker()
      : SimTK::ContactTracker(SimTK::ContactGeometry::Sphere::classTypeId(),
                              SimTK::ContactGeometry::Brick::classTypeId()) {}

  bool trackContact(const SimTK::Contact& prior, const SimTK::Transform& X_GS,
                    const SimTK::ContactGeometry& sphere, const SimTK::Transform& X_GB,
                    const SimTK::ContactGeometry& brick, SimTK::Real cutoff,
                    SimTK::Contact& current) const override;
};

}  // namespace ukemi
