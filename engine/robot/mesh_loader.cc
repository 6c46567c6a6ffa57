#include "engine/robot/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>
#include <mutex>

#include "engine/common/error.h"

namespace ukemi {
namespace {

void AppendNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                TriangleMesh& out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  aiMatrix3x3 Rn(X);
  Rn.Inverse().Transpose();
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const auto base = static_cast<unsigned>(out.vertices.size());
    Eigen::Vector4f color(0.7f, 0.7f, 0.7f, 1.0f);
    if (mesh->mMaterialIndex < scene->mNumMaterials) {
      aiColor4D c;
      if (scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
        color = Eigen::Vector4f(c.r, c.g, c.b, c.a);
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
      if (mesh->HasNormals()) {
        aiVector3D n = Rn * mesh->mNormals[v];
        n.Normalize();
        out.normals.emplace_back(n.x, n.y, n.z);
      } else {
        out.normals.emplace_back(0.f, 0.f, 1.f);
      }
      out.colors.push_back(color);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) AppendNode(scene, node->mChildren[c], X, out);
}

}  // namespace

std::optional<TriangleMesh> ReadMeshFile(const std::string& path, std::string* error,
                                         MeshReadError* why) {
  if (why != nullptr) *why = MeshReadError::kNone;
  Assimp::Importer importer;
  // Collada files carry their own up-axis; assimp converts them to Y-up unless told not to.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    *error = "cannot read mesh '" + path + "': " + importer.GetErrorString();
    if (why != nullptr) *why = MeshReadError::kUnreadable;
    return std::nullopt;
  }
  TriangleMesh mesh;
  AppendNode(scene, scene->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.indices.empty()) {
    *error = "mesh '" + path + "' has no triangles";
    if (why != nullptr) *why = MeshReadError::kNoTriangles;
    return std::nullopt;
  }
  return mesh;
}

std::shared_ptr<const TriangleMesh> LoadMesh(const std::string& path, const SourceLocation& where) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const TriangleMesh>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = cache.find(path); it != cache.end()) return it->second;

  if (!std::filesystem::is_regular_file(path))
    throw InputError(where, "mesh file '" + path + "' does not exist",
                     "mesh paths are relative to the URDF's folder, or package://NAME/... with "
                     "NAME's package.xml above the URDF");
  std::string error;
  MeshReadError why = MeshReadError::kNone;
  std::optional<TriangleMesh> read = ReadMeshFile(path, &error, &why);
  if (!read) {
    if (why == MeshReadError::kUnreadable)
      throw InputError(where, error, "supported formats include STL, OBJ and DAE (Collada)");
    throw InputError(where, error);
  }
  auto mesh = std::make_shared<const TriangleMesh>(std::move(*read));
  cache.emplace(path, mesh);
  return mesh;
}

}  // namespace ukemi
