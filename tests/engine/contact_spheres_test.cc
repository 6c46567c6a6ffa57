#include "engine/robot/contact_spheres.h"

#include <gtest/gtest.h>

#include "tests/common/test_paths.h"

namespace ukemi {
namespace {

TEST(ContactSpheres, SphereIsItself) {
  Shape s;
  s.radius = 0.05;
  Pose X;
  X.p = Eigen::Vector3d(0.1, 0, 0);
  const auto out = ContactSpheresFor("head", s, X, {});
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].name, "head");
  EXPECT_DOUBLE_EQ(out[0].radius, 0.05);
  EXPECT_DOUBLE_EQ(out[0].p_BS.x(), 0.1);
}

TEST(ContactSpheres, BoxGetsEightCornerSpheresInsideIt) {
  Shape s;
  s.kind = ShapeKind::kBox;
  s.size = Eigen::Vector3d(0.2, 0.1, 0.04);
  const auto out = ContactSpheresFor("foot", s, Pose{}, {});
  ASSERT_EQ(out.size(), 8u);
  for (const auto& c : out) {
    EXPECT_DOUBLE_EQ(c.radius, 0.01);
    // Each sphere touches the box's faces from inside at a corner.
    EXPECT_NEAR(std::abs(c.p_BS.x()) + c.radius, 0.1, 1e-12);
    EXPECT_NEAR(std::abs(c.p_BS.y()) + c.radius, 0.05, 1e-12);
    EXPECT_NEAR(std::abs(c.p_BS.z()) + c.radius, 0.02, 1e-12);
  }
}

TEST(ContactSpheres, FlatMeshSoleKeepsItsFourCornersOnTheSolePlane) {
  // JVRC-1's foot: its sole is the mesh's flat bottom at z = -0.1077 m.
  Shape s;
  s.kind = ShapeKind::kMesh;
  s.mesh_path = test::SharedDir() + "/robots/jvrc1/meshes/R_ANKLE_P_S.dae";
  const auto out = ContactSpheresFor("sole", s, Pose{}, {});
  int on_sole = 0;
  for (const auto& c : out)
    if (std::abs(c.p_BS.z() - c.radius - (-0.1077359)) < 1e-6) ++on_sole;
  EXPECT_EQ(on_sole, 4);
}

}  // namespace
}  // namespace ukemi
