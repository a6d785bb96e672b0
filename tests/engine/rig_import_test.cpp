// A real third-party rigged asset: the WebXR generic hand (MIT, Amazon;
// assets/third_party/webxr-generic-hand), whose 25 joints are all siblings
// in the file. Imported with the WebXR bone-name map, it must come out as
// H-Anim chains with sound skin weights that move the right vertices.

#include "prehend/engine/rig_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

const std::string kHand = PREHEND_SOURCE_DIR "/assets/third_party/webxr-generic-hand/right.glb";

TEST(RigImport, WebXrHandComesOutAsHAnimChains) {
  const ImportedRig rig = import_rig(kHand, webxr_hand_bone_map('r'));
  EXPECT_EQ(rig.positions.size(), 1360u);
  EXPECT_EQ(rig.triangles.size(), 2314u);
  EXPECT_EQ(rig.joints.size(), 25u);
  // Parents come first, and the chains are H-Anim's, rebuilt from the names.
  for (std::size_t j = 0; j < rig.joints.size(); ++j) EXPECT_LT(rig.joints[j].parent, static_cast<int>(j));
  auto parent = [&](const char* name) {
    const int j = rig.find(name);
    EXPECT_GE(j, 0) << name;
    return j < 0 || rig.joints[j].parent < 0 ? std::string("-") : rig.joints[rig.joints[j].parent].name;
  };
  EXPECT_EQ(parent("r_radiocarpal"), "-");
  EXPECT_EQ(parent("r_carpometacarpal_2"), "r_radiocarpal");
  EXPECT_EQ(parent("r_metacarpophalangeal_2"), "r_carpometacarpal_2");
  EXPECT_EQ(parent("r_carpal_proximal_interphalangeal_3"), "r_metacarpophalangeal_3");
  EXPECT_EQ(parent("r_carpal_distal_interphalangeal_5"), "r_carpal_proximal_interphalangeal_5");
  EXPECT_EQ(parent("r_pinky_distal_tip"), "r_carpal_distal_interphalangeal_5");
  EXPECT_EQ(parent("r_carpal_interphalangeal_1"), "r_metacarpophalangeal_1");
  EXPECT_EQ(parent("r_thumb_distal_tip"), "r_carpal_interphalangeal_1");
  // Bones of a human hand's size: each phalanx 1-7 cm from its parent joint.
  for (const char* name : {"r_metacarpophalangeal_2", "r_carpal_proximal_interphalangeal_2", "r_carpal_distal_interphalangeal_2",
                           "r_index_distal_tip", "r_carpal_interphalangeal_1"}) {
    const int j = rig.find(name);
    const double length = (rig.joints[j].world_from_joint.translation() -
                           rig.joints[rig.joints[j].parent].world_from_joint.translation()).norm();
    EXPECT_GT(length, 0.01) << name;
    EXPECT_LT(length, 0.07) << name;
  }
  // Weights: every vertex weighted, at most 4, summing to 1; tips carry none.
  for (std::size_t v = 0; v < rig.positions.size(); ++v) {
    float sum = 0.0f;
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(rig.weights[v][k], 0.0f);
      sum += rig.weights[v][k];
      if (rig.weights[v][k] > 0.0f) {
        EXPECT_EQ(rig.joints[rig.joint_ids[v][k]].name.find("_tip"), std::string::npos);
      }
    }
    EXPECT_NEAR(sum, 1.0f, 1e-5f) << "vertex " << v;
  }
}

TEST(RigImport, BendingTheIndexMovesTheIndexOnly) {
  const ImportedRig rig = import_rig(kHand, webxr_hand_bone_map('r'));
  std::vector<Eigen::Isometry3d> rest;
  for (const auto& j : rig.joints) rest.push_back(j.world_from_joint);
  EXPECT_LT((pose_rig(rig, rest)[0] - rig.positions[0]).norm(), 1e-5f);  // the bind pose is the mesh
  // Turn the index MCP and everything below it 60 deg about its own x axis.
  const int mcp = rig.find("r_metacarpophalangeal_2");
  std::vector<Eigen::Isometry3d> bent = rest;
  const Eigen::Isometry3d turn = rest[mcp] * Eigen::AngleAxisd(1.05, Eigen::Vector3d::UnitX()) * rest[mcp].inverse();
  auto below = [&](int j) {
    for (int k = j; k >= 0; k = rig.joints[k].parent)
      if (k == mcp) return true;
    return false;
  };
  for (std::size_t j = 0; j < rig.joints.size(); ++j)
    if (below(static_cast<int>(j))) bent[j] = turn * rest[j];
  const std::vector<Eigen::Vector3f> posed = pose_rig(rig, bent);
  // The vertex nearest each tip: the index's moves a few cm, the thumb's and the pinky's stay.
  auto nearest = [&](const char* site) {
    const Eigen::Vector3f t = rig.joints[rig.find(site)].world_from_joint.translation().cast<float>();
    std::size_t best = 0;
    for (std::size_t v = 1; v < rig.positions.size(); ++v)
      if ((rig.positions[v] - t).norm() < (rig.positions[best] - t).norm()) best = v;
    return best;
  };
  const std::size_t index = nearest("r_index_distal_tip"), thumb = nearest("r_thumb_distal_tip"), pinky = nearest("r_pinky_distal_tip");
  EXPECT_GT((posed[index] - rig.positions[index]).norm(), 0.03f);
  EXPECT_LT((posed[thumb] - rig.positions[thumb]).norm(), 1e-4f);
  EXPECT_LT((posed[pinky] - rig.positions[pinky]).norm(), 1e-4f);
}

TEST(RigImport, ClearErrors) {
  BoneNameMap partial = webxr_hand_bone_map('r');
  partial.erase(partial.begin() + 3);  // thumb-phalanx-distal
  try {
    (void)import_rig(kHand, partial);
    FAIL() << "an unmapped bone was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("right.glb: bone 'thumb-phalanx-distal' is not in the bone-name map"), std::string::npos) << e.what();
  }
  const auto dir = std::filesystem::temp_directory_path();
  std::ofstream(dir / "prehend_bad.map") << "# a map\nwrist r_radiocarpal\nthumb-tip\n";
  try {
    (void)load_bone_map((dir / "prehend_bad.map").string());
    FAIL() << "a malformed map was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("prehend_bad.map:3: expected 'file-bone-name h-anim-name'"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "prehend_broken.glb") << "glTF but not really";
  EXPECT_THROW((void)import_rig((dir / "prehend_broken.glb").string(), partial), InputError);
  std::filesystem::remove(dir / "prehend_bad.map");
  std::filesystem::remove(dir / "prehend_broken.glb");
}

}  // namespace
}  // namespace prehend
