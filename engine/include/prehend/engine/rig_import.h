#pragma once
// A rigged character or hand from another tool, read through assimp, with
// its bones renamed to H-Anim 2.0 joint names by a bone-name map. Files whose
// joints are not nested (the WebXR generic hand: every joint a sibling under
// the armature) get their chains rebuilt from the H-Anim names: a finger's
// distal joint hangs from its proximal one, and so on up to the wrist.

#include <Eigen/Geometry>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace prehend {

/// The file's bone names, each with the H-Anim name it stands for.
using BoneNameMap = std::vector<std::pair<std::string, std::string>>;

/// The WebXR Hand Input joint names (wrist, thumb-metacarpal, ...,
/// pinky-finger-tip) mapped to H-Anim 2.0 for side 'r' or 'l'; tips map to
/// the H-Anim sites r_thumb_distal_tip ... r_pinky_distal_tip.
BoneNameMap webxr_hand_bone_map(char side);

/// A map from a text file: one "file-bone-name h-anim-name" pair a line,
/// '#' starts a comment. Throws InputError naming the file and line.
BoneNameMap load_bone_map(const std::string& path);

struct ImportedRig {
  struct Joint {
    std::string name;    ///< H-Anim
    std::string source;  ///< the file's bone name
    int parent = -1;     ///< index in joints; parents come first
    Eigen::Isometry3d world_from_joint = Eigen::Isometry3d::Identity();  ///< rest (bind) pose, metres
  };
  std::string file;
  std::vector<Joint> joints;
  std::vector<Eigen::Vector3f> positions, normals;   ///< bind pose, world
  std::vector<std::array<unsigned, 3>> triangles;
  std::vector<std::array<int, 4>> joint_ids;         ///< up to 4 influences a vertex (weight 0: unused)
  std::vector<std::array<float, 4>> weights;         ///< sum 1

  int find(const std::string& hanim_name) const;     ///< -1 when absent
};

/// Reads every skinned mesh of the file (merged) and its bones. Bones the
/// map does not name are an error, as is a file without skinned meshes;
/// zero weights (assimp adds one per tip bone) are dropped and at most the 4
/// largest weights a vertex are kept, renormalised. Throws InputError naming
/// the file.
ImportedRig import_rig(const std::string& path, const BoneNameMap& map);

/// Linear-blend skinning of the imported mesh with the joints at
/// `world_from_joint` (one per rig joint).
std::vector<Eigen::Vector3f> pose_rig(const ImportedRig& rig, const std::vector<Eigen::Isometry3d>& world_from_joint);

}  // namespace prehend
