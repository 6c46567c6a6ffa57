#include <algorithm>
#include <cmath>

#include "engine/world/sphere_contact_internal.h"

namespace ukemi {
namespace {

/// Simbody's S-shaped quintic 0 → 1 on [0, 1] (CompliantContactSubsystem.cpp, step5).
double Step5(double x) {
  const double x3 = x * x * x;
  return x3 * (10 + x * (6 * x - 15));
}

/// Simbody's Stribeck curve (CompliantContactSubsystem.cpp, stribeck): v is the slip speed in
/// multiples of the transition velocity, uv the viscous coefficient scaled to match.
double Stribeck(double us, double ud, double uv, double v) {
  double mu_dry = 0;
  if (v >= 3)
    mu_dry = ud;
  else if (v >= 1)
    mu_dry = us - (us - ud) * Step5((v - 1) / 2);
  else
    mu_dry = us * Step5(v);
  return mu_dry + uv * v;
}

/// Simbody's friction combination: 2·a·b / (a + b), 0 when both are 0.
double CombineFriction(double a, double b) { return a + b > 0 ? 2 * a * b / (a + b) : 0.0; }

}  // namespace

SphereContactForceImpl::SphereContactForceImpl(const SimTK::SimbodyMatterSubsystem& matter,
                                               std::vector<ContactSphere> spheres,
                                               const Material& robot,
                                               std::vector<ContactSurfaceSpec> surfaces,
                                               double transition_velocity)
    : matter_(matter), spheres_(std::move(spheres)), surfaces_(std::move(surfaces)),
      vt_(transition_velocity) {
  // CompliantContactSubsystem's rules (calcHertzContactForce): stiffnesses combine as
  // k = k1·k2/(k1 + k2) with k_i = E_i^(2/3); each surface deforms by the other's share.
  const double k_robot = std::pow(robot.stiffness_pa, 2.0 / 3.0);
  for (const ContactSurfaceSpec& s : surfaces_) {
    const Material& m = s.material;
    const double k_env = std::pow(m.stiffness_pa, 2.0 / 3.0);
    PairMaterial p;
    p.s_robot = k_env / (k_robot + k_env);
    p.k = k_robot * p.s_robot;
    p.c = robot.dissipation_s_per_m * p.s_robot + m.dissipation_s_per_m * (1 - p.s_robot);
    p.us = CombineFriction(robot.static_friction, m.static_friction);
    p.ud = CombineFriction(robot.dynamic_friction, m.dynamic_friction);
    p.uv = CombineFriction(robot.viscous_friction, m.viscous_friction);
    pair_material_.push_back(p);
  }
}

bool SphereContactForceImpl::Penetration(const SimTK::Vec3& c_W, double r,
                                         const ContactSurfaceSpec& surf, SimTK::Vec3& normal_W,
                                         double& depth) const {
  if (!surf.is_box) {
    const double height = SimTK::dot(c_W - surf.point, surf.normal);
    depth = r - height;
    normal_W = surf.normal.asVec3();
    return depth > 0;
  }
  // Box: the closest point of its surface to the center; a center inside leaves through the
  // nearest face.
  const SimTK::Vec3 c_B = ~surf.X_WB * c_W;
  const SimTK::Vec3& h = surf.half;
  SimTK::Vec3 n_B;
  const bool inside = std::abs(c_B[0]) <= h[0] && std::abs(c_B[1]) <= h[1] && std::abs(c_B[2]) <= h[2];
  if (!inside) {
    SimTK::Vec3 q_B;
    for (int i = 0; i < 3; ++i) q_B[i] = std::clamp(c_B[i], -h[i], h[i]);
    const SimTK::Vec3 d = c_B - q_B;
    const double dist = d.norm();
    depth = r - dist;
    if (depth <= 0 || dist < 1e-12) return false;
    n_B = d / dist;
  } else {
    int axis = 0;
    double best = h[0] - std::abs(c_B[0]);
    for (int i = 1; i < 3; ++i)
      if (h[i] - std::abs(c_B[i]) < best) {
        best = h[i] - std::abs(c_B[i]);
        axis = i;
      }
    n_B = SimTK::Vec3(0);
    n_B[axis] = c_B[axis] >= 0 ? 1.0 : -1.0;
    depth = r + best;
  }
  normal_W = surf.X_WB.R() * n_B;
  return true;
}

void SphereContactForceImpl::FindContacts(const SimTK::State& s, std::vector<SphereContact>& out) const {
  out.clear();
  for (size_t i = 0; i < spheres_.size(); ++i) {
    const ContactSphere& sph = spheres_[i];
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(sph.mobod);
    const SimTK::Vec3 c_W = mb.getBodyTransform(s) * sph.p_BS;
    for (size_t j = 0; j < surfaces_.size(); ++j) {
      SimTK::Vec3 n;
      double x = 0;
      if (!Penetration(c_W, sph.radius, surfaces_[j], n, x)) continue;
      const PairMaterial& pm = pair_material_[j];
      SphereContact c;
      c.sphere = static_cast<int>(i);
      c.surface = static_cast<int>(j);
      c.depth = x;
      c.normal_W = n;
      // The contact point moves toward the stiffer surface: from the sphere's deepest point by
      // the sphere's share of the deformation.
      c.point_W = c_W - sph.radius * n + (pm.s_robot * x) * n;
      // Hertz, fH = 4/3·R^½·k^(3/2)·x^(3/2), and Hunt–Crossley, fHC = fH·3/2·c·ẋ.
      const double fH = 4.0 / 3.0 * pm.k * x * std::sqrt(sph.radius * pm.k * x);
      const SimTK::Vec3 v = mb.findStationVelocityInGround(s, ~mb.getBodyTransform(s) * c.point_W);
      const double xdot = -SimTK::dot(v, n);
      const double fN = fH + fH * 1.5 * pm.c * xdot;
      if (fN <= 0) {  // "Yanking": in contact, no force (Simbody's rule).
        out.push_back(c);
        continue;
      }
      c.normal_force = fN;
      c.force_W = fN * n;
      const SimTK::Vec3 v_t = v + xdot * n;
      const double slip2 = v_t.normSqr();
      if (slip2 > SimTK::square(SimTK::SignificantReal)) {
        const double slip = std::sqrt(slip2);
        const double mu = Stribeck(pm.us, pm.ud, pm.uv * vt_, slip / vt_);
        c.force_W -= (fN * mu / slip) * v_t;
      }
      out.push_back(c);
    }
  }
}

void SphereContactForceImpl::calcForce(const SimTK::State& s,
                                       SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                       SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  FindContacts(s, scratch_);
  for (const SphereContact& c : scratch_) {
    if (c.normal_force <= 0) continue;
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(spheres_[static_cast<size_t>(c.sphere)].mobod);
    mb.applyForceToBodyPoint(s, ~mb.getBodyTransform(s) * c.point_W, c.force_W, body_forces);
  }
}

SimTK::Real SphereContactForceImpl::calcPotentialEnergy(const SimTK::State& s) const {
  // Hertz's stored energy, 2/5·fH·x per contact (as CompliantContactSubsystem reports it).
  double energy = 0;
  for (size_t i = 0; i < spheres_.size(); ++i) {
    const ContactSphere& sph = spheres_[i];
    const SimTK::Vec3 c_W = matter_.getMobilizedBody(sph.mobod).getBodyTransform(s) * sph.p_BS;
    for (size_t j = 0; j < surfaces_.size(); ++j) {
      SimTK::Vec3 n;
      double x = 0;
      if (!Penetration(c_W, sph.radius, surfaces_[j], n, x)) continue;
      const double k = pair_material_[j].k;
      energy += 0.4 * (4.0 / 3.0 * k * x * std::sqrt(sph.radius * k * x)) * x;
    }
  }
  return energy;
}

}  // namespace ukemi
