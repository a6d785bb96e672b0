#include "prehend/engine/body.h"

#include <gtest/gtest.h>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"
#include "test_support.h"

namespace prehend {
namespace {

using test::kDeg;

const Body& default_body() {
  static const Body body = make_body();
  return body;
}

TEST(Body, HasHAnimSkeletonWithTwoArmsAndHands) {
  const Body& body = default_body();
  for (const char* name : {"humanoid_root", "sacroiliac", "vl1", "vt6", "skullbase", "r_hip", "l_knee", "l_talocrural",
                           "r_sternoclavicular", "r_shoulder", "r_elbow", "r_radiocarpal", "r_carpometacarpal_1",
                           "r_metacarpophalangeal_1", "r_carpal_interphalangeal_1", "r_metacarpophalangeal_2",
                           "r_carpal_proximal_interphalangeal_2", "r_carpal_distal_interphalangeal_2",
                           "l_carpal_distal_interphalangeal_5"})
    EXPECT_TRUE(body.find_joint(name)) << name;
  for (JointId j = 0; j < body.joint_count(); ++j) EXPECT_LT(body.parent(j), j) << body.joint_name(j);
}

TEST(Body, ArmHasSevenDofsAndHandTwentyThree) {
  const Body& body = default_body();
  for (char side : {'r', 'l'}) {
    const std::string s(1, side);
    EXPECT_EQ(body.chain(s + "_arm").dofs.size(), 7u);
    // Wrist (3) + five fingers: first joint 2 DOFs, the next two 1 each.
    std::size_t hand = body.joint_dof_count(body.joint(s + "_radiocarpal"));
    for (const std::string& finger : finger_chain_names(side)) {
      const Chain& c = body.chain(finger);
      ASSERT_EQ(c.joints.size(), 3u) << finger;
      EXPECT_EQ(body.joint_dof_count(c.joints[0]), 2) << finger;
      EXPECT_EQ(body.joint_dof_count(c.joints[1]), 1) << finger;
      EXPECT_EQ(body.joint_dof_count(c.joints[2]), 1) << finger;
      hand += c.dofs.size();
    }
    EXPECT_EQ(hand, 23u);
  }
  EXPECT_EQ(body.dof(std::string("r_metacarpophalangeal_2.abduction")),
            body.first_dof(body.joint("r_metacarpophalangeal_2")) + 1);
}

TEST(Body, SubtreeOfTheWristHoldsExactlyTheHand) {
  const Body& body = default_body();
  const JointId wrist = body.joint("r_radiocarpal");
  EXPECT_EQ(body.subtree_end(wrist) - wrist, 16);  // the wrist and its 15 finger joints
  EXPECT_TRUE(body.is_ancestor_or_self(wrist, body.joint("r_carpal_distal_interphalangeal_5")));
  EXPECT_FALSE(body.is_ancestor_or_self(wrist, body.joint("l_carpal_distal_interphalangeal_5")));
}

TEST(BodyLimits, ConstrainClampsEveryDofToItsLimits) {
  const Body& body = default_body();
  Eigen::VectorXd q = Eigen::VectorXd::Constant(body.dof_count(), 10.0);
  EXPECT_GT(body.count_limit_violations(q), 0);
  body.constrain(q);
  EXPECT_EQ(body.count_limit_violations(q), 0);
  const DofId elbow = body.dof("r_elbow.flexion");
  EXPECT_DOUBLE_EQ(q[elbow], 150 * kDeg);
  q = Eigen::VectorXd::Constant(body.dof_count(), -10.0);
  body.constrain(q);
  EXPECT_DOUBLE_EQ(q[elbow], 0.0);
  EXPECT_DOUBLE_EQ(q[body.dof("r_shoulder.flexion")], -60 * kDeg);
}

TEST(BodyCouplings, DipFollowsTwoThirdsOfPip) {
  const Body& body = default_body();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(body.dof_count());
  for (int f = 2; f <= 5; ++f) {
    const std::string n = std::to_string(f);
    q[body.dof("r_carpal_proximal_interphalangeal_" + n + ".flexion")] = 60 * kDeg;
    q[body.dof("r_carpal_distal_interphalangeal_" + n + ".flexion")] = 5 * kDeg;  // overridden
  }
  body.constrain(q);
  for (int f = 2; f <= 5; ++f) {
    const std::string n = std::to_string(f);
    EXPECT_NEAR(q[body.dof("r_carpal_distal_interphalangeal_" + n + ".flexion")], 40 * kDeg, 1e-12) << f;
    EXPECT_TRUE(body.dof_is_dependent(body.dof("r_carpal_distal_interphalangeal_" + n + ".flexion")));
  }
  EXPECT_FALSE(body.dof_is_dependent(body.dof("r_carpal_interphalangeal_1.flexion")));  // the thumb is free
}

TEST(BodyCouplings, AbductionRangeNarrowsAsTheMcpFlexes) {
  const Body& body = default_body();
  const DofId flex = body.dof("r_metacarpophalangeal_2.flexion");
  const DofId abd = body.dof("r_metacarpophalangeal_2.abduction");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(body.dof_count());
  q[abd] = 20 * kDeg;
  body.constrain(q);
  EXPECT_NEAR(q[abd], 20 * kDeg, 1e-12);  // straight finger: the full range
  q[flex] = 45 * kDeg;
  body.constrain(q);
  EXPECT_NEAR(q[abd], 20 * kDeg * (1 - 0.8 * 0.5), 1e-12);
  q[flex] = 90 * kDeg;
  q[abd] = -15 * kDeg;
  body.constrain(q);
  EXPECT_NEAR(q[abd], -15 * kDeg * 0.2, 1e-12);
  const auto [lo, hi] = body.effective_limits(abd, q);
  EXPECT_NEAR(lo, -3 * kDeg, 1e-12);
  EXPECT_NEAR(hi, 4 * kDeg, 1e-12);
  // A pose that ignores the narrowing counts as a violation.
  q[abd] = 10 * kDeg;
  EXPECT_EQ(body.count_limit_violations(q), 1);
}

BodyDef two_joint_def() {
  BodyDef def;
  JointDef root;
  root.name = "root";
  JointDef arm;
  arm.name = "arm";
  arm.parent = "root";
  arm.dofs.push_back({"flexion", Eigen::Vector3d::UnitX(), -1.0, 1.0});
  def.joints = {root, arm};
  return def;
}

void expect_build_error(const BodyDef& def, const std::string& words) {
  try {
    (void)Body::build(def);
    FAIL() << "expected an error containing '" << words << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(BodyBuild, AcceptsJointsInAnyOrder) {
  BodyDef def = two_joint_def();
  std::swap(def.joints[0], def.joints[1]);
  const Body body = Body::build(def);
  EXPECT_EQ(body.joint_name(0), "root");
  EXPECT_EQ(body.parent(body.joint("arm")), body.joint("root"));
}

TEST(BodyBuild, RejectsUnknownParent) {
  BodyDef def = two_joint_def();
  def.joints[1].parent = "rooot";
  expect_build_error(def, "joint 'arm' has unknown parent 'rooot'");
}

TEST(BodyBuild, RejectsDuplicateName) {
  BodyDef def = two_joint_def();
  def.joints[1].name = "root";
  expect_build_error(def, "duplicate joint name 'root'");
}

TEST(BodyBuild, RejectsTwoRoots) {
  BodyDef def = two_joint_def();
  def.joints[1].parent.clear();
  expect_build_error(def, "both have no parent");
}

TEST(BodyBuild, RejectsLimitsThatExcludeTheRestPose) {
  BodyDef def = two_joint_def();
  def.joints[1].dofs[0].min = 0.2;
  expect_build_error(def, "limits exclude 0");
}

TEST(BodyBuild, RejectsZeroAxis) {
  BodyDef def = two_joint_def();
  def.joints[1].dofs[0].axis.setZero();
  expect_build_error(def, "'arm.flexion' has a zero axis");
}

TEST(BodyBuild, RejectsCouplingOfUnknownDof) {
  BodyDef def = two_joint_def();
  def.couplings.push_back({CouplingKind::Proportional, "arm.flexion", "arm.twist", 0.5, 0, 0, ""});
  expect_build_error(def, "coupling dependent 'arm.twist' is not a DOF");
}

TEST(BodyBuild, RejectsChainWhoseBaseIsNotAnAncestor) {
  BodyDef def = two_joint_def();
  def.chains.push_back({"c", "arm", "root"});
  expect_build_error(def, "'arm' is not an ancestor of 'root'");
}

}  // namespace
}  // namespace prehend
