#include "engine/render/scene_renderer.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "engine/render/gl_internal.h"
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

const char* kMainVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_proj;
uniform vec3 u_eye;
out vec3 v_world;
out vec3 v_normal;
out float v_fog;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_world = w.xyz;
  v_normal = u_normal_matrix * a_normal;
  // Per vertex: per pixel it costs a quarter of the frame on llvmpipe.
  v_fog = 1.0 - exp(-max(length(u_eye - w.xyz) - 10.0, 0.0) * 0.03);
  gl_Position = u_view_proj * w;
}
)";

const char* kMainFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
in float v_fog;
uniform vec4 u_color;
uniform vec3 u_light_dir;
uniform vec3 u_eye;
uniform vec3 u_sky;
uniform vec3 u_lighting;  // ambient base, ambient sky, diffuse
uniform int u_grid;
uniform mat4 u_grid_from_world;
out vec4 frag;
float GridLine(vec2 g, float spacing) {
  vec2 d = abs(fract(g / spacing - 0.5) - 0.5) * spacing / max(fwidth(g), vec2(1e-6));
  return 1.0 - min(min(d.x, d.y), 1.0);
}
void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = u_eye - v_world;
  if (dot(n, to_eye) < 0.0) n = -n;  // Light whichever side faces the camera.
  vec3 albedo = u_color.rgb;
  if (u_grid == 1) {
    vec2 g = (u_grid_from_world * vec4(v_world, 1.0)).xy;
    albedo *= 1.0 - 0.18 * GridLine(g, 0.5) - 0.17 * GridLine(g, 1.0);
  }
  float ambient = u_lighting.x + u_lighting.y * (0.5 + 0.5 * n.z);
  vec3 c = albedo * (ambient + u_lighting.z * max(dot(n, u_light_dir), 0.0));
  frag = vec4(mix(c, u_sky, v_fog), u_color.a);
}
)";

// Casters flattened onto the receiver plane n·x = c along the light direction; the parts below
// the plane (or within 0.1 mm of it) cast nothing.
const char* kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_model;
uniform mat4 u_view_proj;
uniform vec4 u_plane;  // n, c
uniform vec3 u_light_dir;
out float v_height;
void main() {
  vec3 w = (u_model * vec4(a_pos, 1.0)).xyz;
  v_height = dot(u_plane.xyz, w) - u_plane.w;
  gl_Position = u_view_proj * vec4(w - u_light_dir * (v_height / dot(u_plane.xyz, u_light_dir)), 1.0);
}
)";

const char* kShadowFragment = R"(#version 330 core
in float v_height;
uniform float u_factor;
out vec4 frag;
void main() {
  if (v_height < 1e-4) discard;
  frag = vec4(u_factor, u_factor, u_factor, 1.0);
}
)";

GLuint CompileShader(GLenum type, const char* source, std::string* log) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char buf[2048];
    glGetShaderInfoLog(s, sizeof buf, nullptr, buf);
    *log += buf;
  }
  return s;
}

GLuint LinkProgram(const char* vs, const char* fs, std::string* log) {
  const GLuint v = CompileShader(GL_VERTEX_SHADER, vs, log);
  const GLuint f = CompileShader(GL_FRAGMENT_SHADER, fs, log);
  GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char buf[2048];
    glGetProgramInfoLog(p, sizeof buf, nullptr, buf);
    *log += buf;
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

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
};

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
  RenderMesh all;
  auto add_mesh = [&](const RenderMesh& m) {
    Gpu::Range range;
    range.base_vertex = static_cast<GLint>(all.num_vertices());
    range.first_index = all.indices.size();
    range.count = static_cast<GLsizei>(m.indices.size());
    all.positions.insert(all.positions.end(), m.positions.begin(), m.positions.end());
    all.normals.insert(all.normals.end(), m.normals.begin(), m.normals.end());
    all.indices.insert(all.indices.end(), m.indices.begin(), m.indices.end());
    g.ranges.push_back(range);
    return static_cast<int>(g.ranges.size() - 1);
  };
  g.cube = add_mesh(MakeBoxMesh(Eigen::Vector3d::Ones()));
  g.sphere = add_mesh(MakeSphereMesh(1.0));
  g.cylinder = add_mesh(MakeCylinderMesh(1.0, -0.5, 0.5));
  g.shaft = add_mesh(MakeCylinderMesh(1.0, 0.0, 1.0, 12));
  g.cone = add_mesh(MakeConeMesh(1.0, 0.0, 1.0, 16));
  g.square = add_mesh(MakeSquareMesh(1.0, kGroundCells));

  std::map<std::string, int> mesh_ids;
  std::vector<Gpu::Item> translucent;
  auto push = [&](const Gpu::Item& item) {
    (item.color.w() < 1.0f ? translucent : g.items).push_back(item);
    r->num_triangles_ += static_cast<size_t>(g.ranges[static_cast<size_t>(item.mesh)].count) / 3;
  };
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    for (const Visual& vis : robot.bodies[b].visuals) {
      Gpu::Item item;
      item.body = static_cast<int>(b);
      item.color = vis.rgba.cast<float>();
      const Eigen::Matrix4d X_BG = ToMatrix(vis.X_BG);
      const Shape& s = vis.shape;
      switch (s.kind) {
        case ShapeKind::kBox:
          item.mesh = g.cube;
          item.X_PG = X_BG * ScaleMatrix(s.size);
          break;
        case ShapeKind::kSphere:
          item.mesh = g.sphere;
          item.X_PG = X_BG * ScaleMatrix(Eigen::Vector3d::Constant(s.radius));
          break;
        case ShapeKind::kCylinder:
          item.mesh = g.cylinder;
          item.X_PG = X_BG * ScaleMatrix(Eigen::Vector3d(s.radius, s.radius, s.length));
          break;
        case ShapeKind::kMesh: {
          auto it = mesh_ids.find(s.mesh_path);
          if (it == mesh_ids.end()) {
            std::string error;
            const RenderMesh* m = meshes->Get(s.mesh_path, &error);
            if (m == nullptr) {
              return RenderStatus::Failure(
                  RenderError::kBadInput,
                  "visual '" + vis.name + "' of body '" + robot.bodies[b].name + "': " + error);
            }
            it = mesh_ids.emplace(s.mesh_path, add_mesh(*m)).first;
          }
          item.mesh = it->second;
          item.X_PG = X_BG * ScaleMatrix(s.scale);
          break;
        }
      }
      push(item);
    }
  }
  auto add_receiver = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& point) {
    if (n.dot(LightDirection()) < 0.05 || g.receivers.size() >= kMaxReceivers) return 0;
    g.receivers.push_back(
        {Eigen::Vector4f(static_cast<float>(n.x()), static_cast<float>(n.y()),
                         static_cast<float>(n.z()), static_cast<float>(n.dot(point))),
         ShadowFactor(n)});
    return static_cast<int>(g.receivers.size());
  };
  for (const SurfaceSpec& s : surfaces) {
    Gpu::Item item;
    item.color = s.rgba.cast<float>();
    switch (s.kind) {
      case SurfaceKind::kGround: {
        item.mesh = g.square;
        item.X_PG = ToMatrix(Pose{Eigen::Vector3d(0, 0, s.height), Eigen::Matrix3d::Identity()}) *
                    ScaleMatrix(Eigen::Vector3d(kGroundSide, kGroundSide, 1));
        item.grid = true;
        item.casts_shadow = false;
        item.receiver = add_receiver(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, s.height));
        break;
      }
      case SurfaceKind::kPlane: {
        const Pose X_WS{s.position, FrameWithZ(s.normal)};
        item.mesh = g.square;
        item.X_PG = ToMatrix(X_WS) * ScaleMatrix(Eigen::Vector3d(kPlaneSide, kPlaneSide, 1));
        item.grid = true;
        item.grid_from_world = ToMatrix(X_WS.Inverse()).cast<float>();
        item.casts_shadow = false;
        item.receiver = add_receiver(s.normal.normalized(), s.position);
        break;
      }
      case SurfaceKind::kBox: {
        item.mesh = g.cube;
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
        item.receiver = add_receiver(n, s.position + 0.5 * s.size[face / 2] * n);
        item.receiver_face = item.receiver > 0 ? face : -1;
        break;
      }
      case SurfaceKind::kMesh:
        continue;  // Carries no geometry in SurfaceSpec (and World refuses it).
    }
    push(item);
  }
  g.items.insert(g.items.end(), translucent.begin(), translucent.end());

  std::string log;
  g.main = LinkProgram(kMainVertex, kMainFragment, &log);
  g.shadow = LinkProgram(kShadowVertex, kShadowFragment, &log);
  if (g.main == 0 || g.shadow == 0) {
    return RenderStatus::Failure(RenderError::kGlFailure, "shader build failed: " + log);
  }
  g.u_model = glGetUniformLocation(g.main, "u_model");
  g.u_normal_matrix = glGetUniformLocation(g.main, "u_normal_matrix");
  g.u_view_proj = glGetUniformLocation(g.main, "u_view_proj");
  g.u_color = glGetUniformLocation(g.main, "u_color");
  g.u_light_dir = glGetUniformLocation(g.main, "u_light_dir");
  g.u_eye = glGetUniformLocation(g.main, "u_eye");
  g.u_sky = glGetUniformLocation(g.main, "u_sky");
  g.u_lighting = glGetUniformLocation(g.main, "u_lighting");
  g.u_grid = glGetUniformLocation(g.main, "u_grid");
  g.u_grid_from_world = glGetUniformLocation(g.main, "u_grid_from_world");
  g.s_model = glGetUniformLocation(g.shadow, "u_model");
  g.s_view_proj = glGetUniformLocation(g.shadow, "u_view_proj");
  g.s_plane = glGetUniformLocation(g.shadow, "u_plane");
  g.s_light_dir = glGetUniformLocation(g.shadow, "u_light_dir");
  g.s_factor = glGetUniformLocation(g.shadow, "u_factor");

  std::vector<float> interleaved;
  interleaved.reserve(all.positions.size() * 2);
  for (size_t v = 0; v < all.num_vertices(); ++v) {
    interleaved.insert(interleaved.end(), all.positions.begin() + 3 * v,
                       all.positions.begin() + 3 * v + 3);
    interleaved.insert(interleaved.end(), all.normals.begin() + 3 * v,
                       all.normals.begin() + 3 * v + 3);
  }
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
               interleaved.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(all.indices.size() * sizeof(std::uint32_t)),
               all.indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    return RenderStatus::Failure(RenderError::kGlFailure, "OpenGL error " + std::to_string(e) +
                                                              " while uploading the scene");
  }
  *out = std::move(r);
  return {};
}

void SceneRenderer::Draw(const std::vector<Pose>& X_WB, const std::vector<ForceArrow>& arrows,
                         const CameraView& view, const PixelRect& rect, int framebuffer_height) {
  const Gpu& g = *gpu_;
  auto world_from_geometry = [&](const Gpu::Item& item) {
    return item.body < 0 ? item.X_PG : ToMatrix(X_WB[static_cast<size_t>(item.body)]) * item.X_PG;
  };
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

  // Main pass. The stencil ends up holding, per pixel, the id of the visible shadow receiver.
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glUseProgram(g.main);
  const Eigen::Matrix4f view_proj = view.projection * view.view;
  const Eigen::Vector3f l = LightDirection().cast<float>(), eye = view.eye.cast<float>();
  glUniformMatrix4fv(g.u_view_proj, 1, GL_FALSE, view_proj.data());
  glUniform3fv(g.u_light_dir, 1, l.data());
  glUniform3fv(g.u_eye, 1, eye.data());
  glUniform3fv(g.u_sky, 1, kSky.data());
  glUniform3f(g.u_lighting, kAmbientBase, kAmbientSky, kDiffuse);
  bool blending = false;
  for (const Gpu::Item& item : g.items) {
    if (item.color.w() < 1.0f && !blending) {
      blending = true;
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
    }
    g.SetModel(world_from_geometry(item));
    glUniform4fv(g.u_color, 1, item.color.data());
    glUniform1i(g.u_grid, item.grid ? 1 : 0);
    glUniformMatrix4fv(g.u_grid_from_world, 1, GL_FALSE, item.grid_from_world.data());
    if (item.receiver_face < 0) {
      glStencilFunc(GL_ALWAYS, item.receiver, 0xFF);
      g.DrawRange(item.mesh);
    } else {
      for (int f = 0; f < 6; ++f) {
        glStencilFunc(GL_ALWAYS, f == item.receiver_face ? item.receiver : 0, 0xFF);
        g.DrawRange(item.mesh, f);
      }
    }
  }
  glDepthMask(GL_TRUE);

  // Shadows: each receiver darkens its own visible pixels once (the stencil is zeroed as they
  // are), by the casters projected onto its plane.
  if (!g.receivers.empty()) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_SRC_COLOR);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    glUseProgram(g.shadow);
    glUniformMatrix4fv(g.s_view_proj, 1, GL_FALSE, view_proj.data());
    glUniform3fv(g.s_light_dir, 1, l.data());
    for (size_t k = 0; k < g.receivers.size(); ++k) {
      glStencilFunc(GL_EQUAL, static_cast<GLint>(k + 1), 0xFF);
      glUniform4fv(g.s_plane, 1, g.receivers[k].plane.data());
      glUniform1f(g.s_factor, g.receivers[k].factor);
      for (const Gpu::Item& item : g.items) {
        if (!item.casts_shadow || item.receiver == static_cast<int>(k + 1)) continue;
        const Eigen::Matrix4f m = world_from_geometry(item).cast<float>();
        glUniformMatrix4fv(g.s_model, 1, GL_FALSE, m.data());
        g.DrawRange(item.mesh);
      }
    }
    glEnable(GL_DEPTH_TEST);
  }
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);

  // Arrows over everything: a fresh depth buffer.
  if (!arrows.empty()) {
    glClear(GL_DEPTH_BUFFER_BIT);
    glUseProgram(g.main);
    glUniform1i(g.u_grid, 0);
    glUniform4fv(g.u_color, 1, kArrowColor.data());
    for (const ForceArrow& a : arrows) {
      if (a.length <= 0) continue;
      const double head = std::min(kArrowHead, a.length);
      const Eigen::Matrix4d base = ToMatrix(Pose{a.origin, FrameWithZ(a.direction)});
      if (a.length > head) {
        g.SetModel(base *
                   ScaleMatrix(Eigen::Vector3d(kArrowRadius, kArrowRadius, a.length - head)));
        g.DrawRange(g.shaft);
      }
      Eigen::Matrix4d tip = Eigen::Matrix4d::Identity();
      tip(2, 3) = a.length - head;
      g.SetModel(base * tip *
                 ScaleMatrix(Eigen::Vector3d(2.5 * kArrowRadius, 2.5 * kArrowRadius, head)));
      g.DrawRange(g.cone);
    }
  }
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
}

}  // namespace ukemi
