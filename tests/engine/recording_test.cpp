// The exporters against an independent reader: the BVH file is read back by
// assimp's BVH importer and every joint's rotation compared with the pose it
// came from; tracks.csv is parsed back.

#include "prehend/engine/recording.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <set>
#include <random>
#include <sstream>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/kinematics.h"
#include "test_support.h"

namespace prehend {
namespace {

namespace fs = std::filesystem;

Recording random_recording(const Body& body, int frames) {
  Recording rec;
  rec.frame_time = 1.0 / 120.0;
  std::mt19937_64 rng(31);
  std::vector<DofId> all(body.dof_count());
  for (DofId d = 0; d < body.dof_count(); ++d) all[d] = d;
  for (int i = 0; i < frames; ++i) {
    RecordedFrame f;
    f.time = i * rec.frame_time;
    f.q = Eigen::VectorXd::Zero(body.dof_count());
    test::randomize(body, all, rng, f.q);
    f.world_from_body = Eigen::Translation3d(0.1 * i, 0, 0.2) * Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d::UnitY());
    rec.frames.push_back(f);
  }
  return rec;
}

TEST(ZxyAngles, RebuildTheRotation) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    const Eigen::Vector3d a = zxy_angles(r);
    const Eigen::Matrix3d back = (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitY()))
                                     .toRotationMatrix();
    EXPECT_LT((back - r).norm(), 1e-9);
  }
}

TEST(ZxyAngles, NearTheLastOnesTheyFollowASmoothTurnWithoutJumps) {
  // A rotation turning smoothly through x = ±90° (where the principal
  // angles flip by 180°) and round more than a full turn.
  Eigen::Vector3d last = zxy_angles(Eigen::Matrix3d::Identity());
  int flips = 0;
  Eigen::Vector3d principal_last = last;
  for (int i = 1; i <= 400; ++i) {
    const double t = i / 400.0;
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(7.0 * t, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(-0.5 * t, Eigen::Vector3d::UnitY()))
                                  .toRotationMatrix();
    const Eigen::Vector3d a = zxy_angles_near(r, last);
    const Eigen::Matrix3d back = (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitY()))
                                     .toRotationMatrix();
    EXPECT_LT((back - r).norm(), 1e-9) << i;
    EXPECT_LT((a - last).cwiseAbs().maxCoeff(), 0.05) << "a jump at step " << i;  // the turn moves 0.0175 rad a step
    const Eigen::Vector3d principal = zxy_angles(r);
    flips += (principal - principal_last).cwiseAbs().maxCoeff() > 1.0;
    principal_last = principal;
    last = a;
  }
  EXPECT_EQ(flips, 2) << "the principal angles jump at x = 90 and 270 deg";
  EXPECT_NEAR(last[1], 7.0, 1e-9) << "x went on past a full turn";
}

TEST(BvhExport, ChannelsOfAnElbowFlexingPastARightAngleAreContinuous) {
  const Body body = make_body();
  Recording rec;
  rec.frame_time = 1.0 / 120.0;
  for (int i = 0; i <= 120; ++i) {
    RecordedFrame f;
    f.time = i * rec.frame_time;
    f.q = Eigen::VectorXd::Zero(body.dof_count());
    f.q[body.dof("r_elbow.flexion")] = (140.0 * i / 120.0) * std::numbers::pi / 180.0;
    rec.frames.push_back(f);
  }
  const fs::path path = fs::temp_directory_path() / "prehend_export_elbow.bvh";
  write_bvh(path.string(), body, rec);
  // The MOTION lines: every channel, frame by frame.
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && line.rfind("Frame Time", 0) != 0) {
  }
  std::vector<std::vector<double>> frames;
  while (std::getline(in, line)) {
    std::istringstream values(line);
    frames.emplace_back(std::istream_iterator<double>(values), std::istream_iterator<double>());
  }
  ASSERT_EQ(frames.size(), rec.frames.size());
  double worst = 0.0;
  for (std::size_t k = 1; k < frames.size(); ++k)
    for (std::size_t c = 3; c < frames[k].size(); ++c) worst = std::max(worst, std::abs(frames[k][c] - frames[k - 1][c]));
  EXPECT_LT(worst, 2.0) << "deg in a frame: the elbow turns 1.17 deg a frame";
  fs::remove(path);
}

TEST(BvhExport, AssimpReadsBackEveryJointRotation) {
  const Body body = make_body();
  const Recording rec = random_recording(body, 5);
  const fs::path path = fs::temp_directory_path() / "prehend_export_test.bvh";
  write_bvh(path.string(), body, rec);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  ASSERT_EQ(scene->mNumAnimations, 1u);
  const aiAnimation* anim = scene->mAnimations[0];
  EXPECT_NEAR(anim->mTicksPerSecond, 120.0, 1e-4);
  std::map<std::string, const aiNodeAnim*> channels;
  for (unsigned c = 0; c < anim->mNumChannels; ++c) channels[anim->mChannels[c]->mNodeName.C_Str()] = anim->mChannels[c];
  for (JointId j = 0; j < body.joint_count(); ++j) {
    ASSERT_TRUE(channels.count(body.joint_name(j))) << body.joint_name(j);
    const aiNode* node = scene->mRootNode->FindNode(body.joint_name(j).c_str());
    ASSERT_NE(node, nullptr) << body.joint_name(j);
  }
  // Rotations, frame by frame (BVH keeps 6 digits of a degree: 1e-5 rad).
  double worst = 0.0;
  for (std::size_t k = 0; k < rec.frames.size(); ++k) {
    for (JointId j = 1; j < body.joint_count(); ++j) {
      const aiNodeAnim* ch = channels.at(body.joint_name(j));
      ASSERT_EQ(ch->mNumRotationKeys, rec.frames.size());
      const aiQuaternion& a = ch->mRotationKeys[k].mValue;
      const Eigen::Quaterniond got(a.w, a.x, a.y, a.z);
      const Eigen::Quaterniond want(parent_from_joint(body, j, rec.frames[k].q.data() + body.first_dof(j)).linear());
      worst = std::max(worst, got.angularDistance(want));
    }
  }
  EXPECT_LT(worst, 1e-4) << "largest rotation difference (rad)";
  // The root carries where the body stands and its own rotation (the hip hinge).
  const aiNodeAnim* root = channels.at("humanoid_root");
  const Eigen::Isometry3d world_from_root =
      rec.frames[3].world_from_body * parent_from_joint(body, 0, rec.frames[3].q.data() + body.first_dof(0));
  ASSERT_GT(std::abs(rec.frames[3].q[body.dof("humanoid_root.flexion")]), 1e-3);
  EXPECT_NEAR(root->mPositionKeys[3].mValue.x, world_from_root.translation().x(), 1e-5);
  EXPECT_NEAR(root->mPositionKeys[3].mValue.y, world_from_root.translation().y(), 1e-5);
  const aiQuaternion& r = root->mRotationKeys[3].mValue;
  EXPECT_LT(Eigen::Quaterniond(r.w, r.x, r.y, r.z).angularDistance(Eigen::Quaterniond(world_from_root.linear())), 1e-4);
  fs::remove(path);
}

TEST(BvhExport, NamingSchemesRenameEveryJoint) {
  const Body body = make_body();
  const Recording rec = random_recording(body, 2);
  const fs::path path = fs::temp_directory_path() / "prehend_export_naming.bvh";
  auto text = [&](JointNaming naming) {
    write_bvh(path.string(), body, rec, naming);
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const std::string rig = text(JointNaming::Rig), old = text(JointNaming::HAnimShort);
  for (const char* name : {"ROOT Hips", "JOINT Spine1", "JOINT RightForeArm", "JOINT RightHand\n", "JOINT RightHandIndex1",
                           "JOINT LeftHandPinky3", "JOINT RightHandThumb1", "JOINT LeftFoot"})
    EXPECT_NE(rig.find(name), std::string::npos) << name;
  for (const char* name : {"ROOT HumanoidRoot", "JOINT r_wrist", "JOINT r_index1", "JOINT l_pinky3", "JOINT r_thumb2", "JOINT l_ankle"})
    EXPECT_NE(old.find(name), std::string::npos) << name;
  EXPECT_EQ(rig.find("radiocarpal"), std::string::npos);
  EXPECT_EQ(old.find("metacarpophalangeal"), std::string::npos);
  // Every name stays unique.
  std::istringstream lines(rig);
  std::set<std::string> names;
  int joints = 0;
  for (std::string word, line; std::getline(lines, line);) {
    std::istringstream l(line);
    if (l >> word && (word == "JOINT" || word == "ROOT") && l >> word) {
      names.insert(word);
      ++joints;
    }
  }
  EXPECT_EQ(joints, body.joint_count());
  EXPECT_EQ(static_cast<int>(names.size()), body.joint_count());
  fs::remove(path);
}

TEST(CsvExport, OneRowPerFrameInDegrees) {
  const Body body = make_body();
  const Recording rec = random_recording(body, 4);
  const fs::path path = fs::temp_directory_path() / "prehend_export_test.csv";
  write_tracks_csv(path.string(), body, rec);
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 8 + body.dof_count() - 1);
  EXPECT_NE(header.find(",r_metacarpophalangeal_2.flexion,"), std::string::npos);
  int rows = 0;
  const DofId elbow = body.dof("r_elbow.flexion");
  while (std::getline(in, row)) {
    std::vector<double> v;
    std::stringstream cells(row);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 8u + body.dof_count());
    EXPECT_NEAR(v[8 + elbow], rec.frames[rows].q[elbow] * 180.0 / EIGEN_PI, 1e-6);
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_FALSE(fs::exists(path.string() + ".tmp"));
  fs::remove(path);
}

}  // namespace
}  // namespace prehend
