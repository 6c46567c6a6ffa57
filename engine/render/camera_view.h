#pragma once
// Where the camera is for one frame: view and projection matrices (OpenGL conventions, camera
// looking down its −z) from a CameraSpec.
#include <Eigen/Core>

#include "engine/render/video_spec.h"

namespace ukemi {

struct CameraView {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();        ///< World → camera.
  Eigen::Matrix4f projection = Eigen::Matrix4f::Identity();  ///< Camera → clip.
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();             ///< Camera position, world [m].
  Eigen::Vector3d target = Eigen::Vector3d::Zero();          ///< Look-at point, world [m].
};

/// The view of `camera` for an image of aspect ratio `aspect` (width / height). A kFollow camera
/// orbits `follow_target` (world) at the spec's distance, azimuth and elevation; a kFixed camera
/// ignores it. World z is up; the camera's up is world z.
CameraView CalcCameraView(const CameraSpec& camera, const Eigen::Vector3d& follow_target,
                          double aspect);

/// The right-handed look-at matrix (world → camera) with world `up`.
Eigen::Matrix4f LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up);
/// The OpenGL perspective projection (depth to [−1, 1]).
Eigen::Matrix4f Perspective(double fov_y_rad, double aspect, double z_near, double z_far);
/// The OpenGL orthographic projection of the box [l, r] × [b, t] × [−n, −f] of camera space.
Eigen::Matrix4f Orthographic(double l, double r, double b, double t, double n, double f);

}  // namespace ukemi
