#pragma once
// How a video or snapshot of a run is framed (scenario `camera` / `video` statements).
#include <Eigen/Core>
#include <vector>

namespace ukemi {

struct CameraSpec {
  enum class Mode { kFollow, kFixed };
  Mode mode = Mode::kFollow;
  // kFollow: orbit the robot's base at this distance and angles (world z up, azimuth from +x
  // toward +y, elevation above the horizontal).
  double distance_m = 3.0;
  double azimuth_rad = 0.5235987755982988;    // 30 deg
  double elevation_rad = 0.2617993877991494;  // 15 deg
  // kFixed: camera position and the point it looks at (world).
  Eigen::Vector3d position{3.0, 2.0, 1.5};
  Eigen::Vector3d target{0.0, 0.0, 0.7};
  double fov_y_rad = 0.7853981633974483;  // 45 deg
};

struct VideoSpec {
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  CameraSpec camera;
  bool contact_force_arrows = false;
  bool overlay = true;                   ///< Draw the time / phase / strategy text in each frame.
  std::vector<double> snapshot_times_s;  ///< PNG snapshots to take (`--snapshot 0.8s`).
};

}  // namespace ukemi
