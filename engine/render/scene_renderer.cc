#include "engine/render/scene_renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "engine/render/gl_internal.h"
#include "engine/render/scene_programs.h"
#include "engine/render/tessellation.h"

namespace ukemi {
namespace {

constexpr double kGroundSide = 200.0;   // [m]
constexpr int kGroundCells = 40;        // Per side: fog is computed per vertex.
constexpr double kPlaneSide = 20.0;     // [m]
constexpr double kArrowRadius = 0.018;  // [m]
constexpr double kArrowHead = 0.06;     // [m]
// Lighting (shared by the shader and the shadow factor): ambient = base + sky·(½ + ½ n_z),
// colour = albedo · (ambient + diffuse · max(n·L, 0)).
constexpr float kAmbientBase = 0.30f, kAmbientSky = 0.12f, kDiffuse = 0.62f;
constexpr int kMaxReceivers = 255;  // Stencil values.
const Eigen::Vector3f kSky(0.80f, 0.85f, 0.90f);
const Eigen::Vector4f kArrowColor(1.0f, 0.75f, 0.05f, 1.0f);

// Direction toward the light (world): 60 deg high, from azimuth −20 deg (left of the default
// follow camera at 30 deg), so the faces the camera sees are lit and shadows fall close behind
// the bodies that cast them.
Eigen::Vector3d LightDirection() { return Eigen::Vector3d(0.47, -0.17, 0.87).normalized(); }

Eigen::Matrix4d ToMatrix(const Pose& X) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = X.R;
  m.block<3, 1>(0, 3) = X.p;
  return m;
}

Eigen::Matrix4d ScaleMatrix(const Eigen::Vector3d& s) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = s.x();
  m(1, 1) = s.y();
  m(2, 2) = s.z();
  return m;
}

// A rotation whose z axis is the unit vector n (x chosen deterministically).
Eigen::Matrix3d FrameWithZ(const Eigen::Vector3d& n) {
  const Eigen::Vector3d z = n.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z);
  if (x.norm() < 1e-6) x = z.cross(Eigen::Vector3d::UnitX());
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

// Fraction of its lit colour a surface of unit normal n keeps in shadow.
float ShadowFactor(const Eigen::Vector3d& n) {
  const double ambient = kAmbientBase + kAmbientSky * (0.5 + 0.5 * n.z());
  return static_cast<float>(ambient /
                            (ambient + kDiffuse * std::max(n.dot(LightDirection()), 0.0)));
}

}  // namespace

struct SceneRenderer::Gpu {
  struct Range {
    GLint base_vertex = 0;
    size_t first_index = 0;
    GLsizei count = 0;
  };
  struct Item {
    int body = -1;         // Robot body, or −1 for a world-fixed surface.
    Eigen::Matrix4d X_PG;  // Geometry (scaled) in the body or world frame.
    Eigen::Vector4f color;
    int mesh = 0;
    bool grid = false;
    Eigen::Matrix4f grid_from_world = Eigen::Matrix4f::Identity();
    bool casts_shadow = true;
    int receiver = 0;        // Stencil id of the receiving face (0: receives no shadow).
    int receiver_face = -1;  // Cube face (0..5) that receives, for boxes; −1: all of it.
  };
  struct Receiver {
    Eigen::Vector4f plane;  // n, c: n·x = c (world).
    float factor = 1;
  };
  GLuint main = 0, shadow = 0;
  GLuint vao = 0, vbo = 0, ibo = 0;
  std::vector<Range> ranges;
  std::vector<Item> items;          // Opaque first, then translucent.
  std::vector<Receiver> receivers;  // receivers[k - 1] has stencil id k.
  int cube = 0, sphere = 0, cylinder = 0, shaft = 0, cone = 0, square = 0;
  GLint u_model = -1, u_normal_matrix = -1, u_view_proj = -1, u_color = -1, u_light_dir = -1,
        u_eye = -1, u_sky = -1, u_lighting = -1, u_grid = -1, u_grid_from_world = -1;
  GLint s_model = -1, s_view_proj = -1, s_plane = -1, s_light_dir = -1, s_factor = -1;

  // Draws mesh `mesh`, or only face `face` (0..5) of the cube.
  void DrawRange(int mesh, int face = -1) const {
    const Range& r = ranges[static_cast<size_t>(mesh)];
    size_t first = r.first_index;
    GLsizei count = r.count;
    if (face >= 0) {  // MakeBoxMesh: six quads of six indices, in the order +x −x +y −y +z −z.
      first += 6 * static_cast<size_t>(face);
      count = 6;
    }
    glDrawElementsBaseVertex(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(first * sizeof(std::uint32_t)),
                             r.base_vertex);
  }
  void SetModel(const Eigen::Matrix4d& X_WG) const {
    const Eigen::Matrix4f m = X_WG.cast<float>();
    const Eigen::Matrix3f n = X_WG.block<3, 3>(0, 0).inverse().transpose().cast<float>();
    glUniformMatrix4fv(u_model, 1, GL_FALSE, m.data());
    glUniformMatrix3fv(u_normal_matrix, 1, GL_FALSE, n.data());
  }

  // Building (Create): the scene's meshes go into one vertex and index buffer.
  class Assembly;
  RenderStatus BuildPrograms();
  RenderStatus Upload(const RenderMesh& all);

  // Drawing (Draw), in order.
  void MainPass(const std::vector<Pose>& X_WB, const Eigen::Matrix4f& view_proj,
                const CameraView& view) const;
  void ShadowPass(const std::vector<Pose>& X_WB, const Eigen::Matrix4f& view_proj) const;
  void ArrowPass(const std::vector<ForceArrow>& arrows) const;
  Eigen::Matrix4d WorldFromGeometry(const std::vector<Pose>& X_WB, const Item& item) const {
    return item.body < 0 ? item.X_PG : ToMatrix(X_WB[static_cast<size_t>(item.body)]) * item.X_PG;
  }
};

/// Collects the meshes into one buffer and the items to draw (opaque first, then translucent).
class SceneRenderer::Gpu::Assembly {
 public:
  Assembly(Gpu& g, MeshCache* meshes) : g_(g), meshes_(meshes) {}

  /// Appends a mesh to the shared buffer; returns its range's index.
  int AddMesh(const RenderMesh& m) {
    Range range;
    range.base_vertex = static_cast<GLint>(all_.num_vertices());
    range.first_index = all_.indices.size();
    range.count = static_cast<GLsizei>(m.indices.size());
    all_.positions.insert(all_.positions.end(), m.positions.begin(), m.positions.end());
    all_.normals.insert(all_.normals.end(), m.normals.begin(), m.normals.end());
    all_.indices.insert(all_.indices.end(), m.indices.begin(), m.indices.end());
    g_.ranges.push_back(range);
    return static_cast<int>(g_.ranges.size() - 1);
  }
  void AddPrimitives() {
    g_.cube = AddMesh(MakeBoxMesh(Eigen::Vector3d::Ones()));
    g_.sphere = AddMesh(MakeSphereMesh(1.0));
    g_.cylinder = AddMesh(MakeCylinderMesh(1.0, -0.5, 0.5));
    g_.shaft = AddMesh(MakeCylinderMesh(1.0, 0.0, 1.0, 12));
    g_.cone = AddMesh(MakeConeMesh(1.0, 0.0, 1.0, 16));
    g_.square = AddMesh(MakeSquareMesh(1.0, kGroundCells));
  }
  RenderStatus AddRobot(const RobotDescription& robot) {
    for (size_t b = 0; b < robot.bodies.size(); ++b) {
      for (const Visual& vis : robot.bodies[b].visuals) {
        Item item;
        item.body = static_cast<int>(b);
        item.color = vis.rgba.cast<float>();
        std::string error;
        if (!PlaceVisual(vis, item, &error))
          return RenderStatus::Failure(
              RenderError::kBadInput,
              "visual '" + vis.name + "' of body '" + robot.bodies[b].name + "': " + error);
        Push(item);
      }
    }
    return {};
  }
  void AddSurfaces(const std::vector<SurfaceSpec>& surfaces) {
    for (const SurfaceSpec& s : surfaces) {
      if (s.kind == SurfaceKind::kMesh) continue;  // No geometry in SurfaceSpec (World refuses it).
      Push(SurfaceItem(s));
    }
    g_.items.insert(g_.items.end(), translucent_.begin(), translucent_.end());
  }
  const RenderMesh& all() const { return all_; }
  size_t num_triangles() const { return num_triangles_; }

 private:
  void Push(const Item& item) {
    (item.color.w() < 1.0f ? translucent_ : g_.items).push_back(item);
    num_triangles_ += static_cast<size_t>(g_.ranges[static_cast<size_t>(item.mesh)].count) / 3;
  }
  /// The mesh and the scaled pose of a visual; false (with `error`) when its mesh cannot load.
  bool PlaceVisual(const Visual& vis, Item& item, std::string* error) {
    const Eigen::Matrix4d X_BG = ToMatrix(vis.X_BG);
    const Shape& s = vis.shape;
    switch (s.kind) {
      case ShapeKind::kBox:
        item.mesh = g_.cube;
        item.X_PG = X_BG * ScaleMatrix(s.size);
        return true;
      case ShapeKind::kSphere:
        item.mesh = g_.sphere;
        item.X_PG = X_BG * ScaleMatrix(Eigen::Vector3d::Constant(s.radius));
        return true;
      case ShapeKind::kCylinder:
        item.mesh = g_.cylinder;
        item.X_PG = X_BG * ScaleMatrix(Eigen::Vector3d(s.radius, s.radius, s.length));
        return true;
      case ShapeKind::kMesh: {
        auto it = mesh_ids_.find(s.mesh_path);
        if (it == mesh_ids_.end()) {
          const RenderMesh* m = meshes_->Get(s.mesh_path, error);
          if (m == nullptr) return false;
          it = mesh_ids_.emplace(s.mesh_path, AddMesh(*m)).first;
        }
        item.mesh = it->second;
        item.X_PG = X_BG * ScaleMatrix(s.scale);
        return true;
      }
    }
    return true;
  }
  Item SurfaceItem(const SurfaceSpec& s) {
    Item item;
    item.color = s.rgba.cast<float>();
    switch (s.kind) {
      case SurfaceKind::kGround:
        item.mesh = g_.square;
        item.X_PG = ToMatrix(Pose{Eigen::Vector3d(0, 0, s.height), Eigen::Matrix3d::Identity()}) *
                    ScaleMatrix(Eigen::Vector3d(kGroundSide, kGroundSide, 1));
        item.grid = true;
        item.casts_shadow = false;
        item.receiver = AddReceiver(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, s.height));
        break;
      case SurfaceKind::kPlane: {
        const Pose X_WS{s.position, FrameWithZ(s.normal)};
        item.mesh = g_.square;
        item.X_PG = ToMatrix(X_WS) * ScaleMatrix(Eigen::Vector3d(kPlaneSide, kPlaneSide, 1));
        item.grid = true;
        item.grid_from_world = ToMatrix(X_WS.Inverse()).cast<float>();
        item.casts_shadow = false;
        item.receiver = AddReceiver(s.normal.normalized(), s.position);
        break;
      }
      case SurfaceKind::kBox: {
        item.mesh = g_.cube;
        item.X_PG = ToMatrix(Pose{s.position, s.R_WS}) * ScaleMatrix(s.size);
        // The face whose normal points most upward receives shadows.
        int face = 0;
        double best = -2;
        for (int f = 0; f < 6; ++f) {
          const double up = (f % 2 == 0 ? 1.0 : -1.0) * s.R_WS(2, f / 2);
          if (up > best) {
            best = up;
            face = f;
          }
        }
        const Eigen::Vector3d n = (face % 2 == 0 ? 1.0 : -1.0) * s.R_WS.col(face / 2);
        item.receiver = AddReceiver(n, s.position + 0.5 * s.size[face / 2] * n);
        item.receiver_face = item.receiver > 0 ? face : -1;
        break;
      }
      case SurfaceKind::kMesh:
        break;
    }
    return item;
  }
  /// A plane that receives shadows; its stencil id, or 0 when it faces away from the light or
  /// the stencil has no id left.
  int AddReceiver(const Eigen::Vector3d& n, const Eigen::Vector3d& point) {
    if (n.dot(LightDirection()) < 0.05 || g_.receivers.size() >= kMaxReceivers) return 0;
    g_.receivers.push_back(
        {Eigen::Vector4f(static_cast<float>(n.x()), static_cast<float>(n.y()),
                         static_cast<float>(n.z()), static_cast<float>(n.dot(point))),
         ShadowFactor(n)});
    return static_cast<int>(g_.receivers.size());
  }

  Gpu& g_;
  MeshCache* meshes_;
  RenderMesh all_;
  std::map<std::string, int> mesh_ids_;
  std::vector<Item> translucent_;
  size_t num_triangles_ = 0;
};

RenderStatus SceneRenderer::Gpu::BuildPrograms() {
  std::string log;
  main = BuildMainProgram(&log);
  shadow = BuildShadowProgram(&log);
  if (main == 0 || shadow == 0)
    return RenderStatus::Failure(RenderError::kGlFailure, "shader build failed: " + log);
  u_model = glGetUniformLocation(main, "u_model");
  u_normal_matrix = glGetUniformLocation(main, "u_normal_matrix");
  u_view_proj = glGetUniformLocation(main, "u_view_proj");
  u_color = glGetUniformLocation(main, "u_color");
  u_light_dir = glGetUniformLocation(main, "u_light_dir");
  u_eye = glGetUniformLocation(main, "u_eye");
  u_sky = glGetUniformLocation(main, "u_sky");
  u_lighting = glGetUniformLocation(main, "u_lighting");
  u_grid = glGetUniformLocation(main, "u_grid");
  u_grid_from_world = glGetUniformLocation(main, "u_grid_from_world");
  s_model = glGetUniformLocation(shadow, "u_model");
  s_view_proj = glGetUniformLocation(shadow, "u_view_proj");
  s_plane = glGetUniformLocation(shadow, "u_plane");
  s_light_dir = glGetUniformLocation(shadow, "u_light_dir");
  s_factor = glGetUniformLocation(shadow, "u_factor");
  return {};
}

RenderStatus SceneRenderer::Gpu::Upload(const RenderMesh& all) {
  std::vector<float> interleaved;
  interleaved.reserve(all.positions.size() * 2);
  for (size_t v = 0; v < all.num_vertices(); ++v) {
    interleaved.insert(interleaved.end(), all.positions.begin() + 3 * v,
                       all.positions.begin() + 3 * v + 3);
    interleaved.insert(interleaved.end(), all.normals.begin() + 3 * v,
                       all.normals.begin() + 3 * v + 3);
  }
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
               interleaved.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(all.indices.size() * sizeof(std::uint32_t)),
               all.indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    return RenderStatus::Failure(RenderError::kGlFailure, "OpenGL error " + std::to_string(e) +
                                                              " while uploading the scene");
  return {};
}

SceneRenderer::SceneRenderer() : gpu_(std::make_unique<Gpu>()) {}

SceneRenderer::~SceneRenderer() {
  Gpu& g = *gpu_;
  glDeleteProgram(g.main);
  glDeleteProgram(g.shadow);
  glDeleteVertexArrays(1, &g.vao);
  glDeleteBuffers(1, &g.vbo);
  glDeleteBuffers(1, &g.ibo);
}

RenderStatus SceneRenderer::Create(const RobotDescription& robot,
                                   const std::vector<SurfaceSpec>& surfaces, MeshCache* meshes,
                                   std::unique_ptr<SceneRenderer>* out) {
  std::unique_ptr<SceneRenderer> r(new SceneRenderer());
  Gpu& g = *r->gpu_;
  Gpu::Assembly scene(g, meshes);
  scene.AddPrimitives();
  if (RenderStatus s = scene.AddRobot(robot); !s.ok()) return s;
  scene.AddSurfaces(surfaces);
  r->num_triangles_ = scene.num_triangles();
  if (RenderStatus s = g.BuildPrograms(); !s.ok()) return s;
  if (RenderStatus s = g.Upload(scene.all()); !s.ok()) return s;
  *out = std::move(r);
  return {};
}

void SceneRenderer::Draw(const std::vector<Pose>& X_WB, const std::vector<ForceArrow>& arrows,
                         const CameraView& view, const PixelRect& rect, int framebuffer_height) {
  const Gpu& g = *gpu_;
  glBindVertexArray(g.vao);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  const int gl_y = framebuffer_height - rect.y - rect.height;
  glViewport(rect.x, gl_y, rect.width, rect.height);
  glScissor(rect.x, gl_y, rect.width, rect.height);
  glEnable(GL_SCISSOR_TEST);
  glClearColor(kSky.x(), kSky.y(), kSky.z(), 1.0f);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  const Eigen::Matrix4f view_proj = view.projection * view.view;
  g.MainPass(X_WB, view_proj, view);
  g.ShadowPass(X_WB, view_proj);
  g.ArrowPass(arrows);
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
}

// Main pass. The stencil ends up holding, per pixel, the id of the visible shadow receiver.
void SceneRenderer::Gpu::MainPass(const std::vector<Pose>& X_WB, const Eigen::Matrix4f& view_proj,
                                  const CameraView& view) const {
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glUseProgram(main);
  const Eigen::Vector3f l = LightDirection().cast<float>(), eye = view.eye.cast<float>();
  glUniformMatrix4fv(u_view_proj, 1, GL_FALSE, view_proj.data());
  glUniform3fv(u_light_dir, 1, l.data());
  glUniform3fv(u_eye, 1, eye.data());
  glUniform3fv(u_sky, 1, kSky.data());
  glUniform3f(u_lighting, kAmbientBase, kAmbientSky, kDiffuse);
  bool blending = false;
  for (const Item& item : items) {
    if (item.color.w() < 1.0f && !blending) {
      blending = true;
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
    }
    SetModel(WorldFromGeometry(X_WB, item));
    glUniform4fv(u_color, 1, item.color.data());
    glUniform1i(u_grid, item.grid ? 1 : 0);
    glUniformMatrix4fv(u_grid_from_world, 1, GL_FALSE, item.grid_from_world.data());
    if (item.receiver_face < 0) {
      glStencilFunc(GL_ALWAYS, item.receiver, 0xFF);
      DrawRange(item.mesh);
    } else {
      for (int f = 0; f < 6; ++f) {
        glStencilFunc(GL_ALWAYS, f == item.receiver_face ? item.receiver : 0, 0xFF);
        DrawRange(item.mesh, f);
      }
    }
  }
  glDepthMask(GL_TRUE);
}

// Shadows: each receiver darkens its own visible pixels once (the stencil is zeroed as they
// are), by the casters projected onto its plane.
void SceneRenderer::Gpu::ShadowPass(const std::vector<Pose>& X_WB,
                                    const Eigen::Matrix4f& view_proj) const {
  if (!receivers.empty()) {
    const Eigen::Vector3f l = LightDirection().cast<float>();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_SRC_COLOR);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glUseProgram(shadow);
    glUniformMatrix4fv(s_view_proj, 1, GL_FALSE, view_proj.data());
    glUniform3fv(s_light_dir, 1, l.data());
    for (size_t k = 0; k < receivers.size(); ++k) {
      glStencilFunc(GL_EQUAL, static_cast<GLint>(k + 1), 0xFF);
      glUniform4fv(s_plane, 1, receivers[k].plane.data());
      glUniform1f(s_factor, receivers[k].factor);
      for (const Item& item : items) {
        if (!item.casts_shadow || item.receiver == static_cast<int>(k + 1)) continue;
        const Eigen::Matrix4f m = WorldFromGeometry(X_WB, item).cast<float>();
        glUniformMatrix4fv(s_model, 1, GL_FALSE, m.data());
        DrawRange(item.mesh);
      }
    }
    glEnable(GL_DEPTH_TEST);
  }
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
}

// Arrows over everything: a fresh depth buffer.
void SceneRenderer::Gpu::ArrowPass(const std::vector<ForceArrow>& arrows) const {
  if (arrows.empty()) return;
  glClear(GL_DEPTH_BUFFER_BIT);
  glUseProgram(main);
  glUniform1i(u_grid, 0);
  glUniform4fv(u_color, 1, kArrowColor.data());
  for (const ForceArrow& a : arrows) {
    if (a.length <= 0) continue;
    const double head = std::min(kArrowHead, a.length);
    const Eigen::Matrix4d base = ToMatrix(Pose{a.origin, FrameWithZ(a.direction)});
    if (a.length > head) {
      SetModel(base * ScaleMatrix(Eigen::Vector3d(kArrowRadius, kArrowRadius, a.length - head)));
      DrawRange(shaft);
    }
    Eigen::Matrix4d tip = Eigen::Matrix4d::Identity();
    tip(2, 3) = a.length - head;
    SetModel(base * tip *
             ScaleMatrix(Eigen::Vector3d(2.5 * kArrowRadius, 2.5 * kArrowRadius, head)));
    DrawRange(cone);
  }
}

}  // namespace ukemi
