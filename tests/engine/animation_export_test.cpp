// glTF and FBX exports read back by an independent reader (assimp's glTF 2.0
// and FBX importers): the skeleton, the skin, every joint's rotation at every
// frame, key times in seconds, the objects' animated transforms. The Khronos
// validator checks the .glb of the take-the-glass run (tests/cli).

#include "prehend/engine/animation_export.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <random>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/kinematics.h"
#include "test_support.h"

namespace prehend {
namespace {

namespace fs = std::filesystem;

struct Fixture {
  Body body = make_body();
  SkinnedMesh skin = make_body_mesh(body);
  Scene scene;
  Recording rec;
  Fixture() {
    SceneObject table;
    table.name = "table";
    table.support = true;
    table.shape = Primitive::box({0.6, 0.02, 0.4});
    table.world_from_object.translation() = Eigen::Vector3d(0, 0.9, 0.4);
    SceneObject cup;
    cup.name = "cup";
    cup.shape = Primitive::cylinder(0.04, 0.05);
    scene.objects = {table, cup};
    rec.frame_time = 1.0 / 120.0;
    std::mt19937_64 rng(7);
    std::vector<DofId> all(body.dof_count());
    for (DofId d = 0; d < body.dof_count(); ++d) all[d] = d;
    for (int i = 0; i < 6; ++i) {
      RecordedFrame f;
      f.time = i * rec.frame_time;
      f.q = Eigen::VectorXd::Zero(body.dof_count());
      test::randomize(body, all, rng, f.q);
      f.world_from_body = Eigen::Translation3d(0.05 * i, 0, -0.1) * Eigen::AngleAxisd(0.2 * i, Eigen::Vector3d::UnitY());
      f.objects = {table.world_from_object, Eigen::Isometry3d(Eigen::Translation3d(-0.2, 0.95 + 0.01 * i, 0.3))};
      rec.frames.push_back(f);
    }
  }
};

std::map<std::string, const aiNodeAnim*> channels_of(const aiAnimation* a) {
  std::map<std::string, const aiNodeAnim*> out;
  for (unsigned c = 0; c < a->mNumChannels; ++c) out[a->mChannels[c]->mNodeName.C_Str()] = a->mChannels[c];
  return out;
}

Eigen::Quaterniond quat(const aiQuaternion& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }

// A channel's position at time t (s), interpolated linearly between keys as
// glTF does: exporters may drop keys that interpolation reproduces.
Eigen::Vector3d position_at(const aiNodeAnim* c, double ticks_per_second, double t) {
  const aiVectorKey* k = c->mPositionKeys;
  const unsigned n = c->mNumPositionKeys;
  auto v = [](const aiVector3D& a) { return Eigen::Vector3d(a.x, a.y, a.z); };
  if (n == 1 || t <= k[0].mTime / ticks_per_second) return v(k[0].mValue);
  for (unsigned i = 1; i < n; ++i) {
    const double t0 = k[i - 1].mTime / ticks_per_second, t1 = k[i].mTime / ticks_per_second;
    if (t <= t1 + 1e-9) return v(k[i - 1].mValue) + (t - t0) / (t1 - t0) * (v(k[i].mValue) - v(k[i - 1].mValue));
  }
  return v(k[n - 1].mValue);
}

TEST(GlbExport, AssimpReadsBackSkeletonSkinAndEveryFrame) {
  const Fixture fx;
  const fs::path path = fs::temp_directory_path() / "prehend_export_test.glb";
  write_glb(path.string(), {fx.body, fx.skin, fx.rec, fx.scene, "test", JointNaming::HAnim});
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  // Every joint is a node; the body mesh keeps its vertices and is skinned.
  for (JointId j = 0; j < fx.body.joint_count(); ++j)
    EXPECT_NE(scene->mRootNode->FindNode(fx.body.joint_name(j).c_str()), nullptr) << fx.body.joint_name(j);
  const aiMesh* body = nullptr;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    if (scene->mMeshes[m]->mNumBones > 0) body = scene->mMeshes[m];
  ASSERT_NE(body, nullptr);
  EXPECT_EQ(body->mNumVertices, fx.skin.positions.size());
  EXPECT_EQ(body->mNumFaces, fx.skin.triangles.size());
  EXPECT_GE(body->mNumBones, 40u);
  // One animation; times in seconds (assimp reads glTF in milliseconds).
  ASSERT_EQ(scene->mNumAnimations, 1u);
  const aiAnimation* anim = scene->mAnimations[0];
  EXPECT_NEAR(anim->mDuration / anim->mTicksPerSecond, fx.rec.frames.back().time, 1e-4);
  const auto channels = channels_of(anim);
  double worst = 0.0;
  int sign_flips = 0;
  for (JointId j = 1; j < fx.body.joint_count(); ++j) {
    if (fx.body.joint_dof_count(j) == 0) continue;
    ASSERT_TRUE(channels.count(fx.body.joint_name(j))) << fx.body.joint_name(j);
    const aiNodeAnim* ch = channels.at(fx.body.joint_name(j));
    ASSERT_EQ(ch->mNumRotationKeys, fx.rec.frames.size());
    for (std::size_t k = 0; k < fx.rec.frames.size(); ++k) {
      EXPECT_NEAR(ch->mRotationKeys[k].mTime / anim->mTicksPerSecond, fx.rec.frames[k].time, 1e-4);
      const Eigen::Quaterniond want(
          parent_from_joint(fx.body, j, fx.rec.frames[k].q.data() + fx.body.first_dof(j)).linear());
      worst = std::max(worst, quat(ch->mRotationKeys[k].mValue).angularDistance(want));
      // Sign-continuous keys: each the nearer of q and -q to the last (the
      // random poses here turn a joint by up to half a turn between frames).
      if (k > 0) sign_flips += quat(ch->mRotationKeys[k].mValue).dot(quat(ch->mRotationKeys[k - 1].mValue)) < 0.0;
    }
  }
  EXPECT_LT(worst, 1e-5) << "largest rotation difference (rad): floats keep 1e-7";
  EXPECT_EQ(sign_flips, 0);
  // The root carries where the body stands; the cup rises 1 cm a frame, the table stays.
  const double tps = anim->mTicksPerSecond;
  const aiNodeAnim* root = channels.at("humanoid_root");
  for (std::size_t k = 0; k < fx.rec.frames.size(); ++k)
    EXPECT_LT((position_at(root, tps, fx.rec.frames[k].time) - fx.rec.frames[k].world_from_body * fx.body.offset(0)).norm(), 2e-5);
  ASSERT_TRUE(channels.count("cup"));
  const aiNodeAnim* cup = channels.at("cup");
  EXPECT_NEAR(position_at(cup, tps, fx.rec.frames[5].time).y() - position_at(cup, tps, 0.0).y(), 0.05, 2e-5);
  EXPECT_LT(cup->mNumPositionKeys, fx.rec.frames.size()) << "a straight rise needs no key in between";
  EXPECT_FALSE(channels.count("table"));
  fs::remove(path);
}

// A joint that holds still has no channel in the glb (its node's own
// rotation is the pose throughout), so the file does not grow with joints a
// run never moves; the FBX still keys it.
TEST(GlbExport, JointThatHoldsStillHasNoChannelButKeepsItsPose) {
  Fixture fx;
  const JointId elbow = fx.body.joint("l_elbow");
  const DofId first = fx.body.first_dof(elbow);
  for (RecordedFrame& f : fx.rec.frames)
    for (int d = 0; d < fx.body.joint_dof_count(elbow); ++d) f.q[first + d] = fx.rec.frames.front().q[first + d];
  const fs::path glb = fs::temp_directory_path() / "prehend_export_still.glb";
  const fs::path fbx = fs::temp_directory_path() / "prehend_export_still.fbx";
  write_glb(glb.string(), {fx.body, fx.skin, fx.rec, fx.scene, "test", JointNaming::HAnim});
  write_fbx(fbx.string(), {fx.body, fx.skin, fx.rec, fx.scene, "test", JointNaming::HAnim});
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(glb.string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  const auto channels = channels_of(scene->mAnimations[0]);
  EXPECT_FALSE(channels.count("l_elbow"));
  EXPECT_TRUE(channels.count("r_elbow")) << "a moving joint keeps its channel";
  const aiNode* node = scene->mRootNode->FindNode("l_elbow");
  ASSERT_NE(node, nullptr);
  aiVector3D scaling, position;
  aiQuaternion rotation;
  node->mTransformation.Decompose(scaling, rotation, position);
  const Eigen::Quaterniond want(parent_from_joint(fx.body, elbow, fx.rec.frames.front().q.data() + first).linear());
  EXPECT_LT(quat(rotation).angularDistance(want), 1e-5);
  Assimp::Importer fbx_importer;
  const aiScene* fbx_scene = fbx_importer.ReadFile(fbx.string(), 0);
  ASSERT_NE(fbx_scene, nullptr) << fbx_importer.GetErrorString();
  EXPECT_TRUE(channels_of(fbx_scene->mAnimations[0]).count("l_elbow"));
  fs::remove(glb);
  fs::remove(fbx);
}

TEST(GlbExport, RigNamingRenamesJointsAndBones) {
  const Fixture fx;
  const fs::path path = fs::temp_directory_path() / "prehend_export_rig.glb";
  write_glb(path.string(), {fx.body, fx.skin, fx.rec, fx.scene, "test", JointNaming::Rig});
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  for (const char* name : {"Hips", "Spine1", "RightForeArm", "RightHand", "RightHandIndex1", "LeftHandThumb3", "Head"})
    EXPECT_NE(scene->mRootNode->FindNode(name), nullptr) << name;
  EXPECT_EQ(scene->mRootNode->FindNode("r_radiocarpal"), nullptr);
  fs::remove(path);
}

TEST(FbxExport, AssimpReadsBackChannelsWithKeyTimesInSeconds) {
  const Fixture fx;
  const fs::path path = fs::temp_directory_path() / "prehend_export_test.fbx";
  write_fbx(path.string(), {fx.body, fx.skin, fx.rec, fx.scene, "test", JointNaming::HAnim});
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_GE(scene->mNumAnimations, 1u);
  const aiAnimation* anim = scene->mAnimations[0];
  // The writer ignores ticks per second: what comes back must still last as long as the run.
  EXPECT_NEAR(anim->mDuration / anim->mTicksPerSecond, fx.rec.frames.back().time, 2e-3);
  const auto channels = channels_of(anim);
  const JointId elbow = fx.body.joint("r_elbow");
  ASSERT_TRUE(channels.count("r_elbow"));
  const aiNodeAnim* ch = channels.at("r_elbow");
  // The last key is the last frame's rotation (keys may be resampled on reading).
  const Eigen::Quaterniond want(parent_from_joint(fx.body, elbow, fx.rec.frames.back().q.data() + fx.body.first_dof(elbow)).linear());
  EXPECT_LT(quat(ch->mRotationKeys[ch->mNumRotationKeys - 1].mValue).angularDistance(want), 1e-4);
  EXPECT_NEAR(ch->mRotationKeys[ch->mNumRotationKeys - 1].mTime / anim->mTicksPerSecond, fx.rec.frames.back().time, 2e-3);
  fs::remove(path);
}

}  // namespace
}  // namespace prehend
