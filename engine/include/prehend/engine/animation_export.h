#pragma once
// A run for animation packages, through assimp's exporters: the virtual
// human's skinned mesh on its skeleton (one node per joint, plus the skin's
// twist helpers), one animation with a channel per animated joint, and the
// scene's objects as meshes with their own animated transforms (the held
// glass moves with the hand).
//   glb: glTF 2.0 binary (assimp "glb2"); key times in seconds.
//   fbx: ASCII FBX 7.4 (assimp "fbxa"; its binary writer is broken in 5.2,
//        toolchain notes), key times given in seconds, as the writer ignores
//        mTicksPerSecond.
// BVH and CSV are written by recording.h.

#include <string>

#include "prehend/engine/body.h"
#include "prehend/engine/body_mesh.h"
#include "prehend/engine/joint_naming.h"
#include "prehend/engine/recording.h"
#include "prehend/engine/scene.h"

namespace prehend {

struct AnimationExport {
  const Body& body;
  const SkinnedMesh& skin;
  const Recording& recording;
  const Scene& scene;
  std::string name = "prehend";  ///< the animation's name
  JointNaming naming = JointNaming::HAnim;
};

/// Each writes to a temporary name and renames it: complete or absent.
/// Throws std::runtime_error with assimp's message when the export fails.
void write_glb(const std::string& path, const AnimationExport& what);
void write_fbx(const std::string& path, const AnimationExport& what);

}  // namespace prehend
