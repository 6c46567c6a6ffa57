#include <algorithm>

#include "engine/world/servo_force_internal.h"

namespace ukemi {

double ServoForceImpl::Torque(const SimTK::State& s, size_t j) const {
  const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(joints_[j].mobod);
  const double q = mb.getOneQ(s, SimTK::MobilizerQIndex(0));
  const double qd = mb.getOneU(s, SimTK::MobilizerUIndex(0));
  const ServoCommands& c = *commands_;
  double tau = c.K[j] * (c.q_ref[j] - q) + c.B[j] * (c.qd_ref[j] - qd);
  if (joints_[j].effort > 0) tau = std::clamp(tau, -joints_[j].effort, joints_[j].effort);
  return tau;
}

void ServoForceImpl::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                               SimTK::Vector_<SimTK::Vec3>&,
                               SimTK::Vector& mobility_forces) const {
  for (size_t j = 0; j < joints_.size(); ++j)
    matter_.getMobilizedBody(joints_[j].mobod)
        .applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), Torque(s, j), mobility_forces);
}

void PushForceImpl::calcForce(const SimTK::State& s,
                              SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                              SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const double t = s.getTime();
  for (const auto& p : pushes_) {
    if (t < p.start || t >= p.end) continue;
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(p.mobod);
    const SimTK::Vec3 f_W = p.in_world ? p.force : mb.getBodyRotation(s) * p.force;
    mb.applyForceToBodyPoint(s, p.station_B, f_W, body_forces);
  }
}

}  // namespace ukemi
