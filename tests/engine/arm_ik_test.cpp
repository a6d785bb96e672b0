#include "prehend/engine/arm_ik.h"

#include <gtest/gtest.h>

#include <cstring>

#include "prehend/engine/anthropometry.h"
#include "test_support.h"

namespace prehend {
namespace {

using test::kDeg;

class ArmIkTest : public ::testing::Test {
 protected:
  ArmIkTest() : body_(make_body()), state_(body_), arm_(body_.chain("r_arm")), ik_(body_, arm_) {
    forward_kinematics(body_, state_);
  }
  // A reachable target: the tool pose of a random posture within the limits.
  Eigen::Isometry3d random_target(std::mt19937_64& rng, double margin = 0.0) {
    Eigen::VectorXd q = state_.q;
    test::randomize(body_, arm_.dofs, rng, q, margin);
    return ik_.tool_pose(state_, q);
  }
  Body body_;
  BodyState state_;
  const Chain& arm_;
  ArmIk ik_;
};

TEST_F(ArmIkTest, ConvergesOnRandomReachableTargets) {
  std::mt19937_64 rng(1);
  int converged = 0;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d target = random_target(rng);
    Eigen::VectorXd q = state_.q;
    const IkResult r = ik_.solve(state_, target, q);
    if (!r.converged()) continue;
    ++converged;
    const PoseError e = pose_error(ik_.tool_pose(state_, q), target);
    EXPECT_LE(e.position, 1e-4);
    EXPECT_LE(e.orientation, 0.1 * kDeg);
    EXPECT_EQ(body_.count_limit_violations(q), 0);
  }
  EXPECT_GE(converged, n * 995 / 1000);
}

TEST_F(ArmIkTest, ToolFrameOnThePalm) {
  // Solve for a point 8 cm down the hand, not the wrist.
  Eigen::Isometry3d tip_from_tool = Eigen::Isometry3d::Identity();
  tip_from_tool.translation() = Eigen::Vector3d(0.02, -0.08, 0.0);
  const ArmIk palm(body_, arm_, tip_from_tool);
  EXPECT_NEAR(palm.reach(), ik_.reach() + tip_from_tool.translation().norm(), 1e-12);
  std::mt19937_64 rng(3);
  Eigen::VectorXd q = state_.q;
  test::randomize(body_, arm_.dofs, rng, q, 10 * kDeg);
  const Eigen::Isometry3d target = palm.tool_pose(state_, q);
  Eigen::VectorXd solved = state_.q;
  EXPECT_TRUE(palm.solve(state_, target, solved).converged());
  EXPECT_LE(pose_error(palm.tool_pose(state_, solved), target).position, 1e-4);
}

TEST_F(ArmIkTest, PositionOnlyIgnoresOrientation) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d shoulder = state_.world_from_joint[arm_.joints.front()].translation();
  target.translation() = shoulder + Eigen::Vector3d(0.1, -0.2, 0.35);
  target.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  IkOptions options;
  options.use_orientation = false;
  Eigen::VectorXd q = state_.q;
  const IkResult r = ik_.solve(state_, target, q, options);
  ASSERT_TRUE(r.converged()) << r.describe();
  EXPECT_EQ(r.orientation_error, 0.0);
  EXPECT_LE((ik_.tool_pose(state_, q).translation() - target.translation()).norm(), 1e-4);
}

TEST_F(ArmIkTest, TargetTwoMetresAwayIsUnreachableWithItsResidual) {
  const Eigen::Vector3d shoulder = state_.world_from_joint[arm_.joints.front()].translation();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = shoulder + Eigen::Vector3d(0.0, 0.0, 2.0);
  Eigen::VectorXd q = state_.q;
  const IkResult r = ik_.solve(state_, target, q);
  EXPECT_EQ(r.status, IkStatus::Unreachable);
  // No posture gets closer than the distance minus the arm's length.
  EXPECT_GE(r.position_error, 2.0 - ik_.reach() - 1e-9);
  EXPECT_LE(r.position_error, 2.0 - ik_.reach() + 0.02);
  EXPECT_NE(r.describe().find("unreachable"), std::string::npos);
  EXPECT_EQ(body_.count_limit_violations(q), 0);
}

TEST_F(ArmIkTest, PoseBehindTheBackIsUnreachableWithinTheLimits) {
  // Within arm's length but needs the hand pointing up behind the back,
  // palm out: no posture within the joint limits does it.
  const Eigen::Vector3d shoulder = state_.world_from_joint[arm_.joints.front()].translation();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = shoulder + Eigen::Vector3d(0.25, -0.1, -0.25);
  target.linear() = Eigen::AngleAxisd(EIGEN_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::VectorXd q = state_.q;
  const IkResult r = ik_.solve(state_, target, q);
  EXPECT_EQ(r.status, IkStatus::Unreachable) << r.describe();
  EXPECT_GT(r.position_error + r.orientation_error, 1e-3);
  EXPECT_EQ(body_.count_limit_violations(q), 0);
}

TEST_F(ArmIkTest, JacobianTransposeConverges) {
  // The force-based method is slower but gets there on reachable targets near
  // the comfortable posture.
  std::mt19937_64 rng(5);
  int converged = 0;
  for (int i = 0; i < 20; ++i) {
    Eigen::VectorXd q = state_.q;
    for (int k = 0; k < ik_.dof_count(); ++k)
      q[arm_.dofs[k]] = ik_.comfort_posture()[k] + std::uniform_real_distribution<double>(-0.4, 0.4)(rng);
    body_.constrain(q);
    const Eigen::Isometry3d target = ik_.tool_pose(state_, q);
    Eigen::VectorXd solved = state_.q;
    IkOptions options;
    options.position_tolerance = 1e-3;
    options.orientation_tolerance = 0.5 * kDeg;
    const IkResult r = ik_.solve_transpose(state_, target, solved, options);
    if (r.converged()) ++converged;
    EXPECT_EQ(body_.count_limit_violations(solved), 0);
  }
  EXPECT_GE(converged, 18);
}

TEST_F(ArmIkTest, SameInputGivesBitIdenticalPostures) {
  std::mt19937_64 rng(11);
  const Eigen::Isometry3d target = random_target(rng);
  Eigen::VectorXd a = state_.q, b = state_.q;
  (void)ik_.solve(state_, target, a);
  (void)ik_.solve(state_, target, b);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(double) * a.size()), 0);
}

TEST_F(ArmIkTest, LeftArmMirrorsTheRight) {
  const ArmIk left(body_, body_.chain("l_arm"));
  Eigen::Isometry3d target = ik_.tool_pose(state_, state_.q);
  std::mt19937_64 rng(8);
  Eigen::VectorXd q = state_.q;
  test::randomize(body_, arm_.dofs, rng, q, 5 * kDeg);
  target = ik_.tool_pose(state_, q);
  // Mirror the target through the sagittal plane (x -> -x).
  const Eigen::Matrix3d m = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  Eigen::Isometry3d mirrored = Eigen::Isometry3d::Identity();
  mirrored.translation() = m * target.translation();
  mirrored.linear() = m * target.linear() * m;
  Eigen::VectorXd solved = state_.q;
  ASSERT_TRUE(left.solve(state_, mirrored, solved).converged());
  // The mirrored posture has the same anatomical angles.
  Eigen::VectorXd expected = state_.q;
  for (std::size_t k = 0; k < arm_.dofs.size(); ++k) expected[left.chain().dofs[k]] = q[arm_.dofs[k]];
  EXPECT_LE(pose_error(left.tool_pose(state_, expected), mirrored).position, 1e-12);
}

}  // namespace
}  // namespace prehend
