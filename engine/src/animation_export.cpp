// Design note. assimp's aiScene is the one in-memory form both exporters
// take. The skeleton is a node per joint whose local transform is the
// joint's (parent_from_joint: rest offset, then its DOF rotations), with the
// root also carrying where the body stands; the skin's twist helpers are
// extra nodes under the joint whose frame they turn in. Bones' offset
// matrices are the inverse bind transforms (the mesh is modelled at q = 0,
// body at the origin). Every frame of the recording is a key, less those
// that interpolation reproduces within 0.01 deg / 0.01 mm.

#include "prehend/engine/animation_export.h"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

#include "prehend/engine/draw_list.h"
#include "prehend/engine/kinematics.h"

namespace prehend {
namespace {

aiMatrix4x4 ai(const Eigen::Isometry3d& t) {
  const Eigen::Matrix4d m = t.matrix();
  return aiMatrix4x4(float(m(0, 0)), float(m(0, 1)), float(m(0, 2)), float(m(0, 3)), float(m(1, 0)), float(m(1, 1)),
                     float(m(1, 2)), float(m(1, 3)), float(m(2, 0)), float(m(2, 1)), float(m(2, 2)), float(m(2, 3)), 0.f,
                     0.f, 0.f, 1.f);
}
aiVector3D ai(const Eigen::Vector3d& v) { return aiVector3D(float(v.x()), float(v.y()), float(v.z())); }
aiVector3D ai(const Eigen::Vector3f& v) { return aiVector3D(v.x(), v.y(), v.z()); }
aiQuaternion ai(const Eigen::Quaterniond& q) { return aiQuaternion(float(q.w()), float(q.x()), float(q.y()), float(q.z())); }

template <class T>
T* copy_array(const std::vector<T>& v) {
  T* out = new T[v.size()];
  std::copy(v.begin(), v.end(), out);
  return out;
}

aiNode* add_child(aiNode* parent, const std::string& name) {
  auto* n = new aiNode(name);
  n->mParent = parent;
  aiNode** children = new aiNode*[parent->mNumChildren + 1];
  std::copy(parent->mChildren, parent->mChildren + parent->mNumChildren, children);
  children[parent->mNumChildren] = n;
  delete[] parent->mChildren;
  parent->mChildren = children;
  ++parent->mNumChildren;
  return n;
}

unsigned add_material(std::vector<aiMaterial*>& materials, const std::string& name, const Eigen::Vector4f& c) {
  auto* m = new aiMaterial();
  const aiString n(name);
  m->AddProperty(&n, AI_MATKEY_NAME);
  const aiColor4D color(c.x(), c.y(), c.z(), c.w());
  m->AddProperty(&color, 1, AI_MATKEY_COLOR_DIFFUSE);
  m->AddProperty(&color, 1, AI_MATKEY_BASE_COLOR);
  const float metallic = 0.0f, roughness = 0.7f;
  m->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
  m->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
  materials.push_back(m);
  return static_cast<unsigned>(materials.size() - 1);
}

aiMesh* triangle_mesh(const std::string& name, const std::vector<Eigen::Vector3f>& positions,
                      const std::vector<Eigen::Vector3f>& normals, const std::vector<unsigned>& indices,
                      unsigned material) {
  auto* m = new aiMesh();
  m->mName = name;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mMaterialIndex = material;
  m->mNumVertices = static_cast<unsigned>(positions.size());
  m->mVertices = new aiVector3D[positions.size()];
  m->mNormals = new aiVector3D[positions.size()];
  for (std::size_t i = 0; i < positions.size(); ++i) {
    m->mVertices[i] = ai(positions[i]);
    m->mNormals[i] = ai(normals[i]);
  }
  m->mNumFaces = static_cast<unsigned>(indices.size() / 3);
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3]{indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]};
  }
  return m;
}

// An object's geometry in its own frame: a mesh, or a primitive's pieces.
aiMesh* object_mesh(const SceneObject& o, unsigned material) {
  std::vector<Eigen::Vector3f> positions, normals;
  std::vector<unsigned> indices;
  auto add = [&](const DrawMesh& m, const Eigen::Matrix4f& shape_from_mesh) {
    const unsigned base = static_cast<unsigned>(positions.size());
    const Eigen::Matrix3f normal_matrix = shape_from_mesh.block<3, 3>(0, 0).inverse().transpose();
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      positions.push_back((shape_from_mesh * m.positions[i].homogeneous()).head<3>());
      normals.push_back((normal_matrix * m.normals[i]).normalized());
    }
    for (unsigned i : m.indices) indices.push_back(base + i);
  };
  if (const auto* p = std::get_if<Primitive>(&o.shape)) {
    for (const PrimitivePiece& piece : primitive_pieces(*p)) add(*piece.mesh, piece.shape_from_mesh);
  } else {
    add(*draw_mesh(std::get<std::shared_ptr<const TriangleMesh>>(o.shape)), Eigen::Matrix4f::Identity());
  }
  return triangle_mesh(o.name, positions, normals, indices, material);
}

// Keys that linear interpolation between their neighbours reproduces within
// the tolerance are dropped (glTF and FBX interpolate rotations by slerp):
// a joint that holds still keeps a key every 32 frames. Greedy: from the
// last kept key, extend the span (up to 32 keys, so the check stays linear
// in the length of the run) while every key inside stays within the
// tolerance of the interpolation to the span's end.
constexpr double kRotationTolerance = 0.01 * 3.14159265358979323846 / 180.0;  // 0.01 deg
constexpr double kPositionTolerance = 1e-5;                                     // 0.01 mm

template <class Key, class Error>
std::vector<Key> reduce_keys(const std::vector<Key>& keys, Error error) {
  if (keys.size() <= 2) return keys;
  std::vector<Key> out{keys.front()};
  std::size_t anchor = 0;
  for (std::size_t end = 2; end < keys.size(); ++end) {
    bool fits = end - anchor <= 32;
    for (std::size_t k = anchor + 1; k < end && fits; ++k) {
      const double u = (keys[k].mTime - keys[anchor].mTime) / (keys[end].mTime - keys[anchor].mTime);
      fits = error(keys[anchor], keys[end], keys[k], u);
    }
    if (!fits) {
      out.push_back(keys[end - 1]);
      anchor = end - 1;
    }
  }
  out.push_back(keys.back());
  return out;
}

std::vector<aiQuatKey> reduce(const std::vector<aiQuatKey>& keys) {
  return reduce_keys(keys, [](const aiQuatKey& a, const aiQuatKey& b, const aiQuatKey& k, double u) {
    const Eigen::Quaterniond qa(a.mValue.w, a.mValue.x, a.mValue.y, a.mValue.z), qb(b.mValue.w, b.mValue.x, b.mValue.y, b.mValue.z),
        qk(k.mValue.w, k.mValue.x, k.mValue.y, k.mValue.z);
    return qa.slerp(u, qb).angularDistance(qk) <= kRotationTolerance;
  });
}

std::vector<aiVectorKey> reduce(const std::vector<aiVectorKey>& keys) {
  return reduce_keys(keys, [](const aiVectorKey& a, const aiVectorKey& b, const aiVectorKey& k, double u) {
    const aiVector3D p = a.mValue + float(u) * (b.mValue - a.mValue);
    return (p - k.mValue).Length() <= kPositionTolerance;
  });
}

// What the two formats need of the animation. assimp 5.2.5's glTF writer
// grows its one buffer by exactly what each accessor adds, copying all of it
// every time (glTF2Asset.inl, Buffer::Grow), so each channel and key list it
// writes costs the whole file so far: glTF gets no channel for a node that
// holds still and no keys for what the node's own transform already says
// (glTF 2.0 §3.8: a node without a channel keeps its TRS). The FBX writer
// gets a key for every channel of every animated node, as written.
struct KeyOptions {
  bool seconds_as_ticks;  // FBX's writer ignores ticks per second
  bool still_channels;    // a channel (and translation and scale keys) even where nothing moves
};

bool holds_still(const std::vector<aiQuatKey>& keys) {
  const aiQuaternion& first = keys.front().mValue;
  const Eigen::Quaterniond q0(first.w, first.x, first.y, first.z);
  for (const aiQuatKey& k : keys)
    if (Eigen::Quaterniond(k.mValue.w, k.mValue.x, k.mValue.y, k.mValue.z).angularDistance(q0) > kRotationTolerance)
      return false;
  return true;
}

// The whole scene for one export. Owns everything through aiScene's destructor.
std::unique_ptr<aiScene> build_scene(const AnimationExport& w, KeyOptions options) {
  const Body& body = w.body;
  const Recording& rec = w.recording;
  if (rec.frames.empty()) throw std::runtime_error("export: the recording has no frames");
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("prehend");
  std::vector<aiMaterial*> materials;
  std::vector<aiMesh*> meshes;

  // Skeleton nodes, depth first (a parent's node exists before its children's).
  std::vector<aiNode*> joint_node(body.joint_count(), nullptr);
  aiNode* human = add_child(scene->mRootNode, "human");
  for (JointId j = 0; j < body.joint_count(); ++j)
    joint_node[j] = add_child(j == 0 ? human : joint_node[body.parent(j)], export_joint_name(body.joint_name(j), w.naming));
  // Twist helpers hang under the parent of the joint they share a DOF with.
  const SkinnedMesh& skin = w.skin;
  std::vector<aiNode*> bone_node(skin.bones.size(), nullptr);
  for (std::size_t b = 0; b < skin.bones.size(); ++b) {
    const SkinBone& bone = skin.bones[b];
    bone_node[b] = bone.twist < 0 ? joint_node[bone.joint]
                                  : add_child(joint_node[body.parent(bone.joint)], export_joint_name(bone.name, w.naming));
  }

  // Bind pose and the rest transforms of the nodes.
  BodyState bind(body);
  forward_kinematics(body, bind);
  const std::vector<Eigen::Isometry3d> bind_bones = bone_transforms(body, skin, bind);
  BodyState state(body);
  auto pose_at = [&](const RecordedFrame& f) {
    state.q = f.q;
    state.world_from_body = f.world_from_body;
    forward_kinematics(body, state);
  };
  // Local transform of node of joint j / of helper b in the current state.
  auto joint_local = [&](JointId j) {
    const Eigen::Isometry3d p = parent_from_joint(body, j, state.q.data() + body.first_dof(j));
    return j == 0 ? Eigen::Isometry3d(state.world_from_body * p) : p;
  };
  std::vector<Eigen::Isometry3d> bones_now;
  auto helper_local = [&](std::size_t b) {
    return Eigen::Isometry3d(state.world_from_joint[body.parent(skin.bones[b].joint)].inverse() * bones_now[b]);
  };
  pose_at(rec.frames.front());
  bones_now = bone_transforms(body, skin, state);
  for (JointId j = 0; j < body.joint_count(); ++j) joint_node[j]->mTransformation = ai(joint_local(j));
  for (std::size_t b = 0; b < skin.bones.size(); ++b)
    if (skin.bones[b].twist >= 0) bone_node[b]->mTransformation = ai(helper_local(b));

  // The skinned body.
  {
    std::vector<unsigned> indices;
    for (const auto& t : skin.triangles) indices.insert(indices.end(), t.begin(), t.end());
    aiMesh* m = triangle_mesh("body", skin.positions, skin.normals, indices,
                              add_material(materials, "skin", {0.87f, 0.67f, 0.55f, 1.0f}));
    std::vector<std::vector<aiVertexWeight>> weights(skin.bones.size());
    for (std::size_t v = 0; v < skin.positions.size(); ++v)
      for (int k = 0; k < 4; ++k)
        if (skin.weights[v][k] > 0.0f) weights[skin.bone_ids[v][k]].push_back({unsigned(v), skin.weights[v][k]});
    std::vector<aiBone*> bones;
    for (std::size_t b = 0; b < skin.bones.size(); ++b) {
      if (weights[b].empty()) continue;
      auto* bone = new aiBone();
      bone->mName = bone_node[b]->mName;
      bone->mNumWeights = static_cast<unsigned>(weights[b].size());
      bone->mWeights = copy_array(weights[b]);
      bone->mOffsetMatrix = ai(bind_bones[b].inverse());
      bones.push_back(bone);
    }
    m->mNumBones = static_cast<unsigned>(bones.size());
    m->mBones = copy_array(bones);
    meshes.push_back(m);
    aiNode* node = add_child(scene->mRootNode, "body_mesh");
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{0};
  }

  // The objects, each at its first recorded pose.
  const Eigen::Vector4f colours[] = {{0.70f, 0.85f, 0.92f, 1.0f}, {0.85f, 0.35f, 0.30f, 1.0f},
                                     {0.35f, 0.65f, 0.40f, 1.0f}, {0.90f, 0.80f, 0.30f, 1.0f}};
  const unsigned support = add_material(materials, "support", {0.75f, 0.62f, 0.45f, 1.0f});
  std::vector<aiNode*> object_node;
  std::map<std::string, int> used;
  for (JointId j = 0; j < body.joint_count(); ++j) used[joint_node[j]->mName.C_Str()] = 1;
  for (std::size_t o = 0; o < w.scene.objects.size(); ++o) {
    const SceneObject& obj = w.scene.objects[o];
    const unsigned material =
        obj.support ? support : add_material(materials, obj.name, colours[o % 4]);
    meshes.push_back(object_mesh(obj, material));
    const std::string name = used[obj.name]++ ? obj.name + "_object" : obj.name;
    aiNode* node = add_child(scene->mRootNode, name);
    node->mTransformation = ai(rec.frames.front().objects.at(o));
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{static_cast<unsigned>(meshes.size() - 1)};
    object_node.push_back(node);
  }

  // One animation: every frame a key.
  auto* anim = new aiAnimation();
  anim->mName = w.name;
  const double tick_rate = options.seconds_as_ticks ? 1.0 : 1.0 / rec.frame_time;
  anim->mTicksPerSecond = tick_rate;
  anim->mDuration = rec.frames.back().time * tick_rate;
  const std::size_t n = rec.frames.size();
  struct Track {
    aiNode* node;
    bool moves;  // translation keys too
    std::vector<aiVectorKey> position;
    std::vector<aiQuatKey> rotation;
  };
  std::vector<Track> tracks;
  for (JointId j = 0; j < body.joint_count(); ++j)
    if (j == 0 || body.joint_dof_count(j) > 0) tracks.push_back({joint_node[j], j == 0, {}, {}});
  for (std::size_t b = 0; b < skin.bones.size(); ++b)
    if (skin.bones[b].twist >= 0) tracks.push_back({bone_node[b], false, {}, {}});
  std::vector<std::size_t> moving_objects;  // those with a track of their own, in track order
  for (std::size_t o = 0; o < object_node.size(); ++o) {
    bool moves = false;
    for (const RecordedFrame& f : rec.frames) moves = moves || !f.objects[o].isApprox(rec.frames.front().objects[o], 1e-12);
    if (!moves) continue;
    tracks.push_back({object_node[o], true, {}, {}});
    moving_objects.push_back(o);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const RecordedFrame& f = rec.frames[i];
    pose_at(f);
    bones_now = bone_transforms(body, skin, state);
    const double time = f.time * tick_rate;
    std::size_t t = 0;
    auto key = [&](Track& track, const Eigen::Isometry3d& local) {
      // Sign-continuous: q and -q are one rotation, and a reader that
      // interpolates the components (or filters them) needs the one nearer
      // the last key.
      Eigen::Quaterniond q(local.linear());
      if (!track.rotation.empty()) {
        const aiQuaternion& last = track.rotation.back().mValue;
        if (q.w() * last.w + q.x() * last.x + q.y() * last.y + q.z() * last.z < 0.0) q.coeffs() = -q.coeffs();
      }
      track.rotation.push_back(aiQuatKey(time, ai(q)));
      if (track.moves) track.position.push_back(aiVectorKey(time, ai(Eigen::Vector3d(local.translation()))));
    };
    for (JointId j = 0; j < body.joint_count(); ++j)
      if (j == 0 || body.joint_dof_count(j) > 0) key(tracks[t++], joint_local(j));
    for (std::size_t b = 0; b < skin.bones.size(); ++b)
      if (skin.bones[b].twist >= 0) key(tracks[t++], helper_local(b));
    for (std::size_t o : moving_objects) key(tracks[t++], f.objects[o]);
  }
  std::vector<aiNodeAnim*> channels;
  for (Track& track : tracks) {
    if (!options.still_channels && !track.moves && holds_still(track.rotation)) continue;
    auto* c = new aiNodeAnim();
    c->mNodeName = track.node->mName;
    track.rotation = reduce(track.rotation);
    track.position = reduce(track.position);
    c->mNumRotationKeys = static_cast<unsigned>(track.rotation.size());
    c->mRotationKeys = copy_array(track.rotation);
    if (!track.moves && options.still_channels) {  // a fixed offset: one key
      const aiVector3D p(track.node->mTransformation.a4, track.node->mTransformation.b4, track.node->mTransformation.c4);
      track.position.push_back(aiVectorKey(0.0, p));
    }
    c->mNumPositionKeys = static_cast<unsigned>(track.position.size());
    c->mPositionKeys = copy_array(track.position);
    if (options.still_channels) {
      c->mNumScalingKeys = 1;
      c->mScalingKeys = new aiVectorKey[1]{aiVectorKey(0.0, aiVector3D(1, 1, 1))};
    }
    channels.push_back(c);
  }
  anim->mNumChannels = static_cast<unsigned>(channels.size());
  anim->mChannels = copy_array(channels);

  scene->mNumMaterials = static_cast<unsigned>(materials.size());
  scene->mMaterials = copy_array(materials);
  scene->mNumMeshes = static_cast<unsigned>(meshes.size());
  scene->mMeshes = copy_array(meshes);
  scene->mNumAnimations = 1;
  scene->mAnimations = new aiAnimation*[1]{anim};
  return scene;
}

void export_scene(const std::string& path, const aiScene& scene, const char* format) {
  Assimp::Exporter exporter;
  const std::string partial = path + ".partial";
  if (exporter.Export(&scene, format, partial) != aiReturn_SUCCESS) {
    std::remove(partial.c_str());
    throw std::runtime_error(std::string("export to ") + path + " failed: " + exporter.GetErrorString());
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw std::runtime_error("export: cannot rename " + partial + " to " + path);
  }
}

}  // namespace

void write_glb(const std::string& path, const AnimationExport& what) {
  const std::unique_ptr<aiScene> scene = build_scene(what, {.seconds_as_ticks = false, .still_channels = false});
  export_scene(path, *scene, "glb2");
}

void write_fbx(const std::string& path, const AnimationExport& what) {
  const std::unique_ptr<aiScene> scene = build_scene(what, {.seconds_as_ticks = true, .still_channels = true});
  export_scene(path, *scene, "fbxa");
}

}  // namespace prehend
