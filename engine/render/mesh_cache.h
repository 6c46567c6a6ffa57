#pragma once
// Triangle meshes read from files (engine/robot/mesh_loader.h: DAE, STL, OBJ... anything assimp
// reads) as the renderer uploads them, loaded once per path.
// Vertices are in the file's own axes (Collada's up_axis is not applied, as URDF tools do),
// with the node transforms of the file baked in and the file's unit scale applied.
#include <map>
#include <string>

#include "engine/render/render_mesh.h"
#include "engine/render/render_status.h"

namespace ukemi {

class MeshCache {
 public:
  /// The mesh at `path` (loaded on first use). On failure returns nullptr and sets `*error` to
  /// a message naming the file and assimp's reason.
  const RenderMesh* Get(const std::string& path, std::string* error);
  /// Meshes loaded so far.
  size_t size() const { return meshes_.size(); }

 private:
  std::map<std::string, RenderMesh> meshes_;
};

}  // namespace ukemi
