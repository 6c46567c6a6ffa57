#pragma once
// Draws the scene of a run with OpenGL 3.3 into the current framebuffer: the robot's visuals at
// given body poses, the environment surfaces (ground and planes with a 0.5 m / 1 m grid, boxes),
// Lambert + ambient lighting from one directional light, planar projected shadows of the robot
// and the boxes on the ground, the planes and the boxes' top faces (so a contact reads as a body
// meeting its shadow), and optional contact-force arrows. Needs a current GL context whose
// framebuffer has a stencil buffer.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "engine/render/camera_view.h"
#include "engine/render/mesh_cache.h"
#include "engine/render/render_status.h"
#include "engine/robot/robot_description.h"
#include "engine/world/world_spec.h"

namespace ukemi {

/// An arrow from `origin` along the unit `direction`, `length` long [m] (world).
struct ForceArrow {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  double length = 0;
};

/// A rectangle of the framebuffer in pixels, (x, y) its top-left corner.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

class SceneRenderer {
 public:
  /// Uploads the visuals of `robot` (meshes through `meshes`) and `surfaces`. Fails with
  /// kBadInput for an unreadable mesh, kGlFailure for a shader or framebuffer error.
  static RenderStatus Create(const RobotDescription& robot,
                             const std::vector<SurfaceSpec>& surfaces, MeshCache* meshes,
                             std::unique_ptr<SceneRenderer>* out);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws one view into `rect` of the bound framebuffer (of height `framebuffer_height`).
  /// X_WB holds a pose per robot body (RobotDescription order).
  void Draw(const std::vector<Pose>& X_WB, const std::vector<ForceArrow>& arrows,
            const CameraView& view, const PixelRect& rect, int framebuffer_height);

  /// Triangles drawn per view (robot and surfaces, arrows excluded).
  size_t num_triangles() const { return num_triangles_; }

 private:
  struct Gpu;
  SceneRenderer();
  std::unique_ptr<Gpu> gpu_;
  size_t num_triangles_ = 0;
};

}  // namespace ukemi
