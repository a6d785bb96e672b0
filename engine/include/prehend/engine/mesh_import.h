#pragma once
// Triangle meshes from files, through assimp: OBJ, STL, PLY, glTF/GLB, FBX,
// Collada and the rest of what assimp reads. All meshes of the file are
// merged into one, with their node transforms applied.

#include <Eigen/Core>

#include <string>

#include "prehend/engine/shape.h"

namespace prehend {

/// Reads `path` and scales its vertices by `scale`. Throws InputError naming
/// the file: not found, unreadable (with assimp's message), or no triangles.
TriangleMesh load_mesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace prehend
