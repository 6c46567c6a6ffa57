#include "engine/render/mesh_cache.h"

#include "engine/robot/mesh_loader.h"

namespace ukemi {

const RenderMesh* MeshCache::Get(const std::string& path, std::string* error) {
  if (auto it = meshes_.find(path); it != meshes_.end()) return &it->second;
  const std::optional<TriangleMesh> read = ReadMeshFile(path, error);
  if (!read) return nullptr;
  RenderMesh mesh;
  mesh.positions.reserve(3 * read->vertices.size());
  mesh.normals.reserve(3 * read->vertices.size());
  for (size_t v = 0; v < read->vertices.size(); ++v) {
    const Eigen::Vector3f& p = read->vertices[v];
    const Eigen::Vector3f& n = read->normals[v];
    mesh.AddVertex(p.x(), p.y(), p.z(), n.x(), n.y(), n.z());
  }
  mesh.indices.assign(read->indices.begin(), read->indices.end());
  return &meshes_.emplace(path, std::move(mesh)).first->second;
}

}  // namespace ukemi
