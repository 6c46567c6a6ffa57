#pragma once
// An indexed triangle mesh with per-vertex normals, in its own (geometry) frame, metres, as the
// renderer uploads it (engine/robot/mesh_loader.h has the engine's own TriangleMesh).
#include <cstdint>
#include <vector>

namespace ukemi {

struct RenderMesh {
  std::vector<float> positions;        ///< x, y, z per vertex.
  std::vector<float> normals;          ///< Unit normal per vertex (same count as positions).
  std::vector<std::uint32_t> indices;  ///< Three per triangle, counter-clockwise seen from outside.

  size_t num_vertices() const { return positions.size() / 3; }
  size_t num_triangles() const { return indices.size() / 3; }
  /// Appends a vertex; returns its index.
  std::uint32_t AddVertex(float x, float y, float z, float nx, float ny, float nz) {
    positions.insert(positions.end(), {x, y, z});
    normals.insert(normals.end(), {nx, ny, nz});
    return static_cast<std::uint32_t>(num_vertices() - 1);
  }
  /// Appends another mesh (indices shifted).
  void Append(const RenderMesh& other) {
    const auto base = static_cast<std::uint32_t>(num_vertices());
    positions.insert(positions.end(), other.positions.begin(), other.positions.end());
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
    for (std::uint32_t i : other.indices) indices.push_back(base + i);
  }
};

}  // namespace ukemi
