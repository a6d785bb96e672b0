// The joint path the planner checks and the program follows.

#include <gtest/gtest.h>

#include "prehend/motor/joint_path.h"

namespace prehend {
namespace {

TEST(JointPath, SharesProgressByTheSegmentsLengths) {
  const JointPath p({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 3)}, {1.0, 3.0});
  ASSERT_EQ(p.knots().size(), 3u);
  EXPECT_DOUBLE_EQ(p.knots()[1], 0.25);
  EXPECT_TRUE(p.at(0.125).isApprox(Eigen::Vector2d(0.5, 0)));
  EXPECT_TRUE(p.at(0.625).isApprox(Eigen::Vector2d(1, 1.5)));
  EXPECT_EQ(p.at(-1.0), Eigen::VectorXd(Eigen::Vector2d(0, 0)));
  EXPECT_EQ(p.at(2.0), Eigen::VectorXd(Eigen::Vector2d(1, 3)));
  EXPECT_TRUE(p.on_segment(1, 0.5).isApprox(Eigen::Vector2d(1, 1.5)));
}

TEST(JointPath, ZeroLengthsShareProgressEqually) {
  const JointPath p({Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0)}, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(p.knots()[1], 0.5);
  EXPECT_TRUE(p.at(0.75).isApprox(Eigen::Vector2d(1, 0)));
}

TEST(JointPath, RefusesLengthsThatDoNotMatchTheSegments) {
  EXPECT_ANY_THROW(JointPath({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)}, {1.0, 2.0}));
}

}  // namespace
}  // namespace prehend
