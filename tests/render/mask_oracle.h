#pragma once
// An independent oracle for the robot's silhouette: casts one ray through each pixel centre of
// a fixed camera (its own camera maths, not the renderer's) against the robot's box, sphere and
// cylinder visuals and the surfaces, and marks the pixels whose nearest hit is the robot.
// Also reads and writes masks as plain PBM (P1) files.
#include <string>
#include <vector>

#include "engine/render/video_spec.h"
#include "engine/robot/robot_description.h"
#include "engine/world/world_spec.h"

namespace ukemi::test {

/// A binary image, row-major from the top-left, 1 = robot.
struct Mask {
  int width = 0, height = 0;
  std::vector<unsigned char> bits;
  int Count() const;
};

/// The silhouette of `robot` at body poses X_WB (robot body order) seen by the kFixed camera.
Mask ProjectRobotMask(const RobotDescription& robot, const std::vector<Pose>& X_WB,
                      const std::vector<SurfaceSpec>& surfaces, const CameraSpec& camera, int width,
                      int height);

/// Intersection over union of two masks of the same size.
double MaskIou(const Mask& a, const Mask& b);

/// Writes / reads a P1 PBM file. ReadPbm returns false on a missing or malformed file.
bool WritePbm(const Mask& mask, const std::string& path, const std::string& comment);
bool ReadPbm(const std::string& path, Mask* mask);

}  // namespace ukemi::test
