// Contact oracles: free fall to first touch, the Hertz law at rest, sphere–box and sphere–plane
// pairs pushing back, and the refused sphere–mesh pair.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/error.h"
#include "engine/robot/urdf_loader.h"
#include "engine/world/world.h"
#include "tests/common/world_fixtures.h"

namespace ukemi {
namespace {

TEST(Contact, RigidBodyDroppedFromOneMetreTouchesAtTheFreeFallTime) {
  WorldSpec spec;
  spec.surfaces.push_back(test::Ground());
  spec.robot.ground_clearance = 1.0;
  spec.sim.duration_s = 0.6;
  World world(LoadUrdf(test::BallUrdf()), spec);
  const Recording rec = world.Run(nullptr);
  ASSERT_TRUE(rec.complete) << rec.failure;
  ASSERT_FALSE(rec.first_contacts.empty());
  const FirstContact& fc = rec.first_contacts.front();
  EXPECT_FALSE(fc.at_start);
  EXPECT_EQ(fc.body, "ball");
  EXPECT_EQ(fc.surface, "ground");
  const double t_exact = std::sqrt(2.0 / 9.81);  // 0.4515 s
  EXPECT_NEAR(fc.time_s, t_exact, 0.002);
  // Speed at the last sample before contact, extrapolated to the contact time.
  size_t k = 0;
  while (k + 1 < rec.t.size() && rec.t[k + 1] <= fc.time_s) ++k;
  const double v = -rec.com_velocity[k].z() + 9.81 * (fc.time_s - rec.t[k]);
  EXPECT_NEAR(v, 4.43, 0.01 * 4.43);
}

TEST(Contact, SphereAtRestMatchesTheHertzLaw) {
  WorldSpec spec;
  spec.surfaces.push_back(test::Ground());
  spec.surfaces[0].material.stiffness_pa = 2e6;
  spec.robot.material.stiffness_pa = 5e6;
  spec.robot.material.dissipation_s_per_m = 5.0;
  spec.surfaces[0].material.dissipation_s_per_m = 5.0;
  spec.sim.duration_s = 1.5;
  const double R = 0.05, m = 1.0, g = 9.81;
  World world(LoadUrdf(test::BallUrdf(R)), spec);
  const Recording rec = world.Run(nullptr);
  ASSERT_TRUE(rec.complete) << rec.failure;
  const double depth = R - rec.com.back().z();
  // Simbody combines E1, E2 as k_i = E_i^(2/3), k = k1k2/(k1+k2), E = k^(3/2); f = 4/3 E √R δ^1.5.
  const double k1 = std::pow(5e6, 2.0 / 3), k2 = std::pow(2e6, 2.0 / 3);
  const double E = std::pow(k1 * k2 / (k1 + k2), 1.5);
  const double expected_depth = std::pow(m * g / (4.0 / 3.0 * E * std::sqrt(R)), 2.0 / 3.0);
  EXPECT_NEAR(depth, expected_depth, 0.01 * expected_depth);
  EXPECT_NEAR(rec.contact_normal_force.back(), m * g, 0.01 * m * g);
  // The last sample's contact: under the ball, normal up.
  const size_t k = rec.num_samples() - 1;
  ASSERT_EQ(rec.contacts_begin[k + 1] - rec.contacts_begin[k], 1u);
  const ContactSample& c = rec.contacts[rec.contacts_begin[k]];
  EXPECT_LT((c.normal_W - Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  EXPECT_NEAR(c.point_W.z(), 0.0, depth);
  EXPECT_NEAR(c.normal_force, m * g, 0.01 * m * g);
}

TEST(Contact, SpherePushedBackByABox) {
  WorldSpec spec;
  SurfaceSpec box;
  box.name = "table";
  box.kind = SurfaceKind::kBox;
  box.size = Eigen::Vector3d(1.0, 1.0, 0.2);
  box.position = Eigen::Vector3d(0, 0, 0.1);
  spec.surfaces.push_back(box);
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0.1, 0.05, 0.5);
  spec.sim.duration_s = 1.5;
  World world(LoadUrdf(test::BallUrdf(0.05)), spec);
  const Recording rec = world.Run(nullptr);
  ASSERT_TRUE(rec.complete) << rec.failure;
  ASSERT_FALSE(rec.first_contacts.empty());
  EXPECT_EQ(rec.first_contacts.front().surface, "table");
  EXPECT_NEAR(rec.first_contacts.front().time_s, std::sqrt(2 * 0.25 / 9.81), 0.002);
  EXPECT_GT(rec.com.back().z(), 0.2 + 0.05 - 0.005);  // Resting on top, not fallen through.
  EXPECT_NEAR(rec.contact_normal_force.back(), 9.81, 0.1);
  const size_t k = rec.num_samples() - 1;
  ASSERT_EQ(rec.contacts_begin[k + 1] - rec.contacts_begin[k], 1u);
  EXPECT_LT((rec.contacts[rec.contacts_begin[k]].normal_W - Eigen::Vector3d::UnitZ()).norm(), 1e-6);
}

TEST(Contact, SpherePushedBackByATiltedPlane) {
  WorldSpec spec;
  SurfaceSpec plane;
  plane.name = "slope";
  plane.kind = SurfaceKind::kPlane;
  const double a = 10 * M_PI / 180;
  plane.normal = Eigen::Vector3d(std::sin(a), 0, std::cos(a));
  spec.surfaces.push_back(plane);
  spec.robot.ground_clearance.reset();
  spec.robot.base_position = Eigen::Vector3d(0, 0, 0.3);
  spec.sim.duration_s = 1.0;
  World world(LoadUrdf(test::BallUrdf(0.05)), spec);
  const Recording rec = world.Run(nullptr);
  ASSERT_TRUE(rec.complete) << rec.failure;
  ASSERT_FALSE(rec.first_contacts.empty());
  // Never through the plane; once the landing (≈1.3 m/s) is absorbed, resting on it.
  for (size_t k = 0; k < rec.t.size(); ++k) {
    EXPECT_GT(plane.normal.dot(rec.com[k]), 0.0) << "t = " << rec.t[k];
    if (rec.t[k] > 0.5) {
      EXPECT_NEAR(plane.normal.dot(rec.com[k]), 0.05, 0.002) << "t = " << rec.t[k];
    }
  }
  // Rolling down the slope, along +x.
  EXPECT_GT(rec.com.back().x(), 0.05);
}

TEST(Contact, TriangleMeshSurfaceIsRefused) {
  WorldSpec spec;
  SurfaceSpec mesh;
  mesh.name = "rocks";
  mesh.kind = SurfaceKind::kMesh;
  mesh.where = SourceLocation{"scene.fall", 3, 1, 5};
  spec.surfaces.push_back(mesh);
  try {
    World world(LoadUrdf(test::BallUrdf()), spec);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.Format(),
              "scene.fall:3:1: error: surface 'rocks': contact between the robot's spheres and a "
              "triangle mesh is not supported\n  hint: use a box, a plane or the ground\n");
  }
}

}  // namespace
}  // namespace ukemi
