#include "prehend/engine/mesh_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>

#include "prehend/engine/error.h"

namespace prehend {

TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("mesh file '" + path + "' not found");
  Assimp::Importer importer;
  // Node transforms are baked into the vertices; points and lines are skipped below.
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
  if (!scene || !scene->mRootNode) throw InputError("cannot read mesh '" + path + "': " + importer.GetErrorString());

  TriangleMesh mesh;
  mesh.file = path;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      mesh.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;  // a point or a line
      mesh.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  // A negative scale mirrors the mesh: flip the winding to keep it outward.
  if (scale.prod() < 0.0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  if (mesh.triangles.empty()) throw InputError("mesh '" + path + "' has no triangles");
  return mesh;
}

}  // namespace prehend
