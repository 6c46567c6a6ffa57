#include "engine/render/tessellation.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ukemi {
namespace {

constexpr double kPi = 3.14159265358979323846;

void AddQuad(RenderMesh* m, const Eigen::Vector3d& c, const Eigen::Vector3d& u,
             const Eigen::Vector3d& v) {
  // Corners c ± u ± v, normal u × v.
  const Eigen::Vector3d n = u.cross(v).normalized();
  auto add = [&](const Eigen::Vector3d& p) {
    return m->AddVertex(static_cast<float>(p.x()), static_cast<float>(p.y()),
                        static_cast<float>(p.z()), static_cast<float>(n.x()),
                        static_cast<float>(n.y()), static_cast<float>(n.z()));
  };
  const auto a = add(c - u - v), b = add(c + u - v), d = add(c + u + v), e = add(c - u + v);
  m->indices.insert(m->indices.end(), {a, b, d, a, d, e});
}

// A disk of `radius` at height z facing +z (up) or −z.
void AddDisk(RenderMesh* m, double radius, double z, bool up, int slices) {
  const float nz = up ? 1.0f : -1.0f;
  const auto center = m->AddVertex(0, 0, static_cast<float>(z), 0, 0, nz);
  const auto first = static_cast<std::uint32_t>(m->num_vertices());
  for (int i = 0; i < slices; ++i) {
    const double a = 2 * kPi * i / slices;
    m->AddVertex(static_cast<float>(radius * std::cos(a)), static_cast<float>(radius * std::sin(a)),
                 static_cast<float>(z), 0, 0, nz);
  }
  for (int i = 0; i < slices; ++i) {
    const auto p = first + static_cast<std::uint32_t>(i);
    const auto q = first + static_cast<std::uint32_t>((i + 1) % slices);
    if (up) {
      m->indices.insert(m->indices.end(), {center, p, q});
    } else {
      m->indices.insert(m->indices.end(), {center, q, p});
    }
  }
}

// The side of a cone frustum: radius r0 at z0 to r1 at z1.
void AddSide(RenderMesh* m, double r0, double z0, double r1, double z1, int slices) {
  const double slope = (r0 - r1) / (z1 - z0);  // Normal tilts up for a narrowing side.
  const auto first = static_cast<std::uint32_t>(m->num_vertices());
  for (int i = 0; i <= slices; ++i) {
    const double a = 2 * kPi * i / slices;
    const Eigen::Vector3d n = Eigen::Vector3d(std::cos(a), std::sin(a), slope).normalized();
    for (const auto& [r, z] : {std::pair{r0, z0}, std::pair{r1, z1}}) {
      m->AddVertex(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)),
                   static_cast<float>(z), static_cast<float>(n.x()), static_cast<float>(n.y()),
                   static_cast<float>(n.z()));
    }
  }
  for (int i = 0; i < slices; ++i) {
    const auto b0 = first + 2 * static_cast<std::uint32_t>(i);
    const auto t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
    m->indices.insert(m->indices.end(), {b0, b1, t1, b0, t1, t0});
  }
}

}  // namespace

RenderMesh MakeBoxMesh(const Eigen::Vector3d& size) {
  RenderMesh m;
  const Eigen::Vector3d h = size / 2;
  const Eigen::Vector3d x(h.x(), 0, 0), y(0, h.y(), 0), z(0, 0, h.z());
  AddQuad(&m, x, y, z);
  AddQuad(&m, -x, z, y);
  AddQuad(&m, y, z, x);
  AddQuad(&m, -y, x, z);
  AddQuad(&m, z, x, y);
  AddQuad(&m, -z, y, x);
  return m;
}

RenderMesh MakeSphereMesh(double radius, int slices, int stacks) {
  RenderMesh m;
  for (int j = 0; j <= stacks; ++j) {
    const double polar = kPi * j / stacks;  // 0 at +z.
    for (int i = 0; i <= slices; ++i) {
      const double a = 2 * kPi * i / slices;
      const Eigen::Vector3d n(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a),
                              std::cos(polar));
      const Eigen::Vector3d p = radius * n;
      m.AddVertex(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                  static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()));
    }
  }
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const auto a = static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
      const auto b = a + row;
      if (j != 0) m.indices.insert(m.indices.end(), {a, b, a + 1});
      if (j != stacks - 1) m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
    }
  }
  return m;
}

RenderMesh MakeCylinderMesh(double radius, double z0, double z1, int slices) {
  RenderMesh m;
  AddSide(&m, radius, z0, radius, z1, slices);
  AddDisk(&m, radius, z1, true, slices);
  AddDisk(&m, radius, z0, false, slices);
  return m;
}

RenderMesh MakeConeMesh(double radius, double z0, double z1, int slices) {
  RenderMesh m;
  AddSide(&m, radius, z0, 0.0, z1, slices);
  AddDisk(&m, radius, z0, false, slices);
  return m;
}

RenderMesh MakeSquareMesh(double side, int cells) {
  RenderMesh m;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      m.AddVertex(static_cast<float>(side * (static_cast<double>(i) / cells - 0.5)),
                  static_cast<float>(side * (static_cast<double>(j) / cells - 0.5)), 0, 0, 0, 1);
    }
  }
  const auto row = static_cast<std::uint32_t>(cells + 1);
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(cells); ++j) {
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(cells); ++i) {
      const std::uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
    }
  }
  return m;
}

}  // namespace ukemi
