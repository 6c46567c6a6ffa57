#include "engine/render/mesh_cache.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

namespace ukemi {
namespace {

void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                RenderMesh* out) {
  const aiMatrix4x4 X = parent * node.mTransformation;
  aiMatrix3x3 R(X);
  R.Inverse().Transpose();  // Normals transform by the inverse transpose.
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    const auto base = static_cast<std::uint32_t>(out->num_vertices());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = X * mesh.mVertices[v];
      aiVector3D n = mesh.HasNormals() ? R * mesh.mNormals[v] : aiVector3D(0, 0, 1);
      n.Normalize();
      out->AddVertex(p.x, p.y, p.z, n.x, n.y, n.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out->indices.insert(out->indices.end(), {base + face.mIndices[0], base + face.mIndices[1],
                                               base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) AppendNode(scene, *node.mChildren[c], X, out);
}

}  // namespace

const RenderMesh* MeshCache::Get(const std::string& path, std::string* error) {
  if (auto it = meshes_.find(path); it != meshes_.end()) return &it->second;
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                  aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    *error = "cannot read mesh '" + path + "': " + importer.GetErrorString();
    return nullptr;
  }
  RenderMesh mesh;
  AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), &mesh);
  if (mesh.indices.empty()) {
    *error = "mesh '" + path + "' has no triangles";
    return nullptr;
  }
  return &meshes_.emplace(path, std::move(mesh)).first->second;
}

}  // namespace ukemi
