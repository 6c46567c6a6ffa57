#include "tests/render/test_scene.h"

#include <Eigen/Geometry>
#include <numbers>

namespace ukemi::test {

Eigen::Matrix3d AxisRotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TestScene MakeTestScene() {
  TestScene s;
  s.robot.name = "tiny";
  auto add_body = [&](const std::string& name, int parent, double mass, const Shape& shape,
                      const Pose& X_BG) {
    BodyDescription b;
    b.name = name;
    b.parent = parent;
    b.mass = mass;
    Visual v;
    v.name = name + "_visual";
    v.X_BG = X_BG;
    v.shape = shape;
    v.rgba = kRobotRgba;
    b.visuals.push_back(v);
    s.robot.bodies.push_back(b);
  };
  Shape box;
  box.kind = ShapeKind::kBox;
  box.size = Eigen::Vector3d(0.3, 0.2, 0.5);
  add_body("torso", -1, 6.0, box, Pose{});
  Shape sphere;
  sphere.kind = ShapeKind::kSphere;
  sphere.radius = 0.12;
  add_body("head", 0, 2.0, sphere, Pose{});
  Shape cylinder;
  cylinder.kind = ShapeKind::kCylinder;
  cylinder.radius = 0.05;
  cylinder.length = 0.4;
  // The arm's cylinder lies along the body's y axis.
  add_body(
      "arm", 0, 2.0, cylinder,
      Pose{Eigen::Vector3d::Zero(), AxisRotation(Eigen::Vector3d::UnitX(), std::numbers::pi / 2)});

  SurfaceSpec ground;
  ground.name = "ground";
  ground.kind = SurfaceKind::kGround;
  ground.rgba = kGroundRgba;
  SurfaceSpec crate;
  crate.name = "crate";
  crate.kind = SurfaceKind::kBox;
  crate.position = Eigen::Vector3d(-1.2, -1.0, 0.25);
  crate.size = Eigen::Vector3d(0.5, 0.5, 0.5);
  crate.rgba = kBoxRgba;
  s.surfaces = {ground, crate};

  Recording& r = s.rec;
  r.body_names = {"torso", "head", "arm"};
  r.contact_bodies = {"torso"};
  const Eigen::Matrix3d R_torso = AxisRotation(Eigen::Vector3d::UnitZ(), 0.5);
  for (int k = 0; k < 6; ++k) {
    const double y = -0.5 + 0.2 * k;
    r.t.push_back(0.1 * k);
    r.phase.push_back(k < 3 ? "standing" : "falling");
    const Pose torso{Eigen::Vector3d(0, y, 0.8), R_torso};
    const Pose head{Eigen::Vector3d(0, y, 1.2), Eigen::Matrix3d::Identity()};
    const Pose arm{Eigen::Vector3d(0.05, y + 0.25, 0.9), Eigen::Matrix3d::Identity()};
    r.body_poses.insert(r.body_poses.end(), {torso, head, arm});
    r.base.push_back(torso);
    r.contact_normal_force.push_back(k == 1 ? 98.1 : 0.0);  // One robot weight at sample 1.
  }
  r.complete = true;

  s.spec.width = kMaskWidth;
  s.spec.height = kMaskHeight;
  s.spec.fps = 10;
  s.spec.overlay = false;
  s.spec.camera.mode = CameraSpec::Mode::kFixed;
  s.spec.camera.position = Eigen::Vector3d(1.6, 0.8, 1.3);
  s.spec.camera.target = Eigen::Vector3d(0.0, -0.2, 0.85);
  s.spec.camera.fov_y_rad = 40.0 * std::numbers::pi / 180.0;
  return s;
}

}  // namespace ukemi::test
