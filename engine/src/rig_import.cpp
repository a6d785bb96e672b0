#include "prehend/engine/rig_import.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

Eigen::Isometry3d eig(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) e(r, c) = m[r][c];
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  // Bind poses may carry a scale (centimetre rigs): keep the rotation and
  // put the scale into the translation's units only.
  Eigen::Matrix3d r = e.block<3, 3>(0, 0);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  r = svd.matrixU() * svd.matrixV().transpose();
  t.linear() = r;
  t.translation() = e.block<3, 1>(0, 3);
  return t;
}

Eigen::Isometry3d global_of(const aiNode* n) {
  aiMatrix4x4 m = n->mTransformation;
  for (const aiNode* p = n->mParent; p; p = p->mParent) m = p->mTransformation * m;
  return eig(m);
}

// Parent of an H-Anim hand joint or site (side prefix "r_"/"l_" kept), or ""
// for the wrist: the chains H-Anim 2.0 gives the hand.
std::string hanim_hand_parent(const std::string& name) {
  if (name.size() < 3) return "";
  const std::string side = name.substr(0, 2), rest = name.substr(2);
  auto digit = [&](const std::string& prefix) -> std::string {
    return rest.rfind(prefix, 0) == 0 && rest.size() == prefix.size() + 1 ? rest.substr(prefix.size()) : "";
  };
  if (rest == "radiocarpal") return "";
  if (!digit("carpometacarpal_").empty()) return side + "radiocarpal";
  if (auto k = digit("metacarpophalangeal_"); !k.empty()) return side + "carpometacarpal_" + k;
  if (auto k = digit("carpal_proximal_interphalangeal_"); !k.empty()) return side + "metacarpophalangeal_" + k;
  if (auto k = digit("carpal_distal_interphalangeal_"); !k.empty()) return side + "carpal_proximal_interphalangeal_" + k;
  if (rest == "carpal_interphalangeal_1") return side + "metacarpophalangeal_1";
  if (rest == "thumb_distal_tip") return side + "carpal_interphalangeal_1";
  static const char* fingers[] = {"index", "middle", "ring", "pinky"};
  for (int f = 0; f < 4; ++f)
    if (rest == std::string(fingers[f]) + "_distal_tip") return side + "carpal_distal_interphalangeal_" + std::to_string(f + 2);
  return "";
}

}  // namespace

int ImportedRig::find(const std::string& name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == name) return static_cast<int>(i);
  return -1;
}

BoneNameMap webxr_hand_bone_map(char side) {
  const std::string s = side == 'l' ? "l_" : "r_";
  BoneNameMap m = {{"wrist", s + "radiocarpal"},
                   {"thumb-metacarpal", s + "carpometacarpal_1"},
                   {"thumb-phalanx-proximal", s + "metacarpophalangeal_1"},
                   {"thumb-phalanx-distal", s + "carpal_interphalangeal_1"},
                   {"thumb-tip", s + "thumb_distal_tip"}};
  const char* fingers[] = {"index", "middle", "ring", "pinky"};
  for (int f = 0; f < 4; ++f) {
    const std::string w = std::string(fingers[f]) + "-finger-", k = std::to_string(f + 2);
    m.push_back({w + "metacarpal", s + "carpometacarpal_" + k});
    m.push_back({w + "phalanx-proximal", s + "metacarpophalangeal_" + k});
    m.push_back({w + "phalanx-intermediate", s + "carpal_proximal_interphalangeal_" + k});
    m.push_back({w + "phalanx-distal", s + "carpal_distal_interphalangeal_" + k});
    m.push_back({w + "tip", s + fingers[f] + "_distal_tip"});
  }
  return m;
}

BoneNameMap load_bone_map(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the bone-name map");
  BoneNameMap map;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string from, to, extra;
    if (!(fields >> from)) continue;
    if (!(fields >> to) || (fields >> extra))
      throw InputError(path + ":" + std::to_string(n) + ": expected 'file-bone-name h-anim-name', got '" + line + "'");
    map.emplace_back(from, to);
  }
  return map;
}

ImportedRig import_rig(const std::string& path, const BoneNameMap& map) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_GenSmoothNormals | aiProcess_LimitBoneWeights);
  if (!scene || !scene->mRootNode) throw InputError(path + ": cannot read the rig: " + importer.GetErrorString());
  std::map<std::string, std::string> rename(map.begin(), map.end());
  ImportedRig rig;
  rig.file = path;
  std::map<std::string, int> by_source;
  // Where a mesh sits: the world transform of the node that holds it.
  auto holder_world = [&](unsigned m) {
    std::vector<const aiNode*> stack{scene->mRootNode};
    while (!stack.empty()) {
      const aiNode* n = stack.back();
      stack.pop_back();
      for (unsigned k = 0; k < n->mNumMeshes; ++k)
        if (n->mMeshes[k] == m) return global_of(n);
      for (unsigned c = 0; c < n->mNumChildren; ++c) stack.push_back(n->mChildren[c]);
    }
    return Eigen::Isometry3d(Eigen::Isometry3d::Identity());
  };
  // Joints: every bone of every skinned mesh, bind pose from its offset matrix.
  std::vector<std::pair<std::string, Eigen::Isometry3d>> bones;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    for (unsigned b = 0; b < scene->mMeshes[m]->mNumBones; ++b) {
      const aiBone* bone = scene->mMeshes[m]->mBones[b];
      const std::string name = bone->mName.C_Str();
      if (by_source.count(name)) continue;
      if (!rename.count(name)) throw InputError(path + ": bone '" + name + "' is not in the bone-name map");
      aiMatrix4x4 offset = bone->mOffsetMatrix;  // mesh to bone at bind time
      by_source[name] = -1;
      bones.push_back({name, holder_world(m) * eig(offset.Inverse())});
    }
  if (bones.empty()) throw InputError(path + ": no skinned mesh (no bones) in the file");
  // Joints no vertex depends on (a finger's tip) may have no bone: their nodes.
  for (const auto& [source, hanim] : map) {
    if (by_source.count(source)) continue;
    if (const aiNode* node = scene->mRootNode->FindNode(source.c_str())) {
      by_source[source] = -1;
      bones.push_back({source, global_of(node)});
    }
  }
  // Order and parents: the file's nesting where bones nest, else H-Anim's chains.
  std::map<std::string, std::string> parent_of;
  for (const auto& [source, pose] : bones) {
    const aiNode* node = scene->mRootNode->FindNode(source.c_str());
    std::string parent;
    for (const aiNode* p = node ? node->mParent : nullptr; p && parent.empty(); p = p->mParent)
      if (by_source.count(p->mName.C_Str())) parent = rename[p->mName.C_Str()];
    if (parent.empty()) parent = hanim_hand_parent(rename[source]);
    parent_of[rename[source]] = parent;
  }
  std::vector<bool> placed(bones.size(), false);
  for (std::size_t done = 0; done < bones.size();) {
    const std::size_t before = done;
    for (std::size_t i = 0; i < bones.size(); ++i) {
      if (placed[i]) continue;
      const std::string name = rename[bones[i].first];
      const std::string& parent = parent_of[name];
      const int p = parent.empty() ? -1 : rig.find(parent);
      if (!parent.empty() && p < 0) {
        bool parent_exists = false;
        for (const auto& b : bones) parent_exists = parent_exists || rename[b.first] == parent;
        if (parent_exists) continue;  // placed in a later round
      }
      rig.joints.push_back({name, bones[i].first, p, bones[i].second});
      by_source[bones[i].first] = static_cast<int>(rig.joints.size() - 1);
      placed[i] = true;
      ++done;
    }
    if (done == before) throw InputError(path + ": the bones' parents form a cycle");
  }
  // The skinned meshes, merged, in world coordinates of the bind pose.
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh->mNumBones == 0) continue;
    const Eigen::Isometry3d world = holder_world(m);
    const unsigned base = static_cast<unsigned>(rig.positions.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      rig.positions.push_back((world * Eigen::Vector3d(p.x, p.y, p.z)).cast<float>());
      const aiVector3D n = mesh->mNormals ? mesh->mNormals[v] : aiVector3D(0, 1, 0);
      rig.normals.push_back((world.linear() * Eigen::Vector3d(n.x, n.y, n.z)).normalized().cast<float>());
      rig.joint_ids.push_back({0, 0, 0, 0});
      rig.weights.push_back({0, 0, 0, 0});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
      if (mesh->mFaces[f].mNumIndices == 3)
        rig.triangles.push_back({base + mesh->mFaces[f].mIndices[0], base + mesh->mFaces[f].mIndices[1],
                                 base + mesh->mFaces[f].mIndices[2]});
    // Weights: the 4 largest non-zero ones a vertex.
    std::vector<std::vector<std::pair<float, int>>> per_vertex(mesh->mNumVertices);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      const int joint = by_source.at(bone->mName.C_Str());
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        const aiVertexWeight& vw = bone->mWeights[w];
        if (vw.mVertexId >= mesh->mNumVertices)
          throw InputError(path + ": bone '" + bone->mName.C_Str() + "' weights vertex " + std::to_string(vw.mVertexId) +
                           " of a mesh with " + std::to_string(mesh->mNumVertices));
        if (vw.mWeight > 0.0f) per_vertex[vw.mVertexId].push_back({vw.mWeight, joint});
      }
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      auto& list = per_vertex[v];
      if (list.empty()) throw InputError(path + ": vertex " + std::to_string(v) + " of mesh '" + mesh->mName.C_Str() + "' has no bone weight");
      std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
      list.resize(std::min<std::size_t>(list.size(), 4));
      float sum = 0.0f;
      for (const auto& [w, j] : list) sum += w;
      for (std::size_t k = 0; k < list.size(); ++k) {
        rig.weights[base + v][k] = list[k].first / sum;
        rig.joint_ids[base + v][k] = list[k].second;
      }
    }
  }
  return rig;
}

std::vector<Eigen::Vector3f> pose_rig(const ImportedRig& rig, const std::vector<Eigen::Isometry3d>& world_from_joint) {
  std::vector<Eigen::Matrix4f> skinning(rig.joints.size());
  for (std::size_t j = 0; j < rig.joints.size(); ++j)
    skinning[j] = (world_from_joint.at(j) * rig.joints[j].world_from_joint.inverse()).matrix().cast<float>();
  std::vector<Eigen::Vector3f> out(rig.positions.size());
  for (std::size_t v = 0; v < rig.positions.size(); ++v) {
    Eigen::Vector4f p = Eigen::Vector4f::Zero();
    for (int k = 0; k < 4; ++k)
      if (rig.weights[v][k] > 0.0f) p += rig.weights[v][k] * (skinning[rig.joint_ids[v][k]] * rig.positions[v].homogeneous());
    out[v] = p.head<3>();
  }
  return out;
}

}  // namespace prehend
