#pragma once
// Triangle meshes (STL, OBJ, DAE, ...) through assimp: the one mesh reader, for visuals (the
// renderer's MeshCache), for placing contact spheres on collision meshes and for checking a
// URDF's meshes. Vertices stay in the file's own axes (Collada's up_axis is not applied, as URDF
// tools do), with the file's node transforms baked in.
#include <Eigen/Core>
#include <memory>
#include <optional>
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

/// Why ReadMeshFile gave no mesh.
enum class MeshReadError { kNone, kUnreadable, kNoTriangles };

/// Reads a mesh file and flattens its node hierarchy into one mesh (node transforms applied).
/// nullopt when it cannot, with `error` set ("cannot read mesh 'P': <assimp's reason>", "mesh 'P'
/// has no triangles") and, if given, `why`.
std::optional<TriangleMesh> ReadMeshFile(const std::string& path, std::string* error,
                                         MeshReadError* why = nullptr);

/// ReadMeshFile, cached by path (the same file is read once per process), for robot loading.
/// Throws InputError at `where` if the file is missing, unreadable or has no triangles.
std::shared_ptr<const TriangleMesh> LoadMesh(const std::string& path, const SourceLocation& where);

}  // namespace ukemi
