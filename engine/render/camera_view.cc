#include "engine/render/camera_view.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ukemi {
namespace {

constexpr double kNear = 0.05;  // [m]
constexpr double kFar = 250.0;  // [m]; the ground square is 200 m wide.

}  // namespace

Eigen::Matrix4f LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  Eigen::Vector3d s = f.cross(up);
  if (s.norm() < 1e-9) s = f.cross(Eigen::Vector3d::UnitY());  // Looking straight up or down.
  s.normalize();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m.cast<float>();
}

Eigen::Matrix4f Perspective(double fov_y_rad, double aspect, double z_near, double z_far) {
  const double f = 1.0 / std::tan(fov_y_rad / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (z_far + z_near) / (z_near - z_far);
  m(2, 3) = 2 * z_far * z_near / (z_near - z_far);
  m(3, 2) = -1;
  return m.cast<float>();
}

Eigen::Matrix4f Orthographic(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = 2 / (r - l);
  m(1, 1) = 2 / (t - b);
  m(2, 2) = -2 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m.cast<float>();
}

CameraView CalcCameraView(const CameraSpec& camera, const Eigen::Vector3d& follow_target,
                          double aspect) {
  CameraView v;
  if (camera.mode == CameraSpec::Mode::kFollow) {
    const double ce = std::cos(camera.elevation_rad);
    v.target = follow_target;
    v.eye = follow_target + camera.distance_m * Eigen::Vector3d(ce * std::cos(camera.azimuth_rad),
                                                                ce * std::sin(camera.azimuth_rad),
                                                                std::sin(camera.elevation_rad));
  } else {
    v.eye = camera.position;
    v.target = camera.target;
  }
  v.view = LookAt(v.eye, v.target, Eigen::Vector3d::UnitZ());
  v.projection = Perspective(camera.fov_y_rad, aspect, kNear, kFar);
  return v;
}

}  // namespace ukemi
