#pragma once
// Triangle meshes (STL, OBJ, DAE, ...) through assimp, for visuals and for placing contact
// spheres on collision meshes. Meshes are cached by path: the same file is read once.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "engine/common/diagnostic.h"

namespace ukemi {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;  ///< Mesh frame, metres (before the URDF scale).
  std::vector<Eigen::Vector3f> normals;   ///< Per vertex.
  std::vector<unsigned> indices;          ///< Three per triangle.
  std::vector<Eigen::Vector4f> colors;    ///< Per vertex, from the mesh's materials (may be empty).
};

/// Reads a mesh file and flattens its node hierarchy into one mesh (node transforms applied).
/// Throws InputError at `where` if the file is missing, unreadable or has no triangles.
std::shared_ptr<const TriangleMesh> LoadMesh(const std::string& path, const SourceLocation& where);

}  // namespace ukemi
