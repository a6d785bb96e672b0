#include "prehend/engine/finger_ik.h"

#include <gtest/gtest.h>

#include "prehend/engine/anthropometry.h"
#include "test_support.h"

namespace prehend {
namespace {

using test::kDeg;

class FingerIkTest : public ::testing::TestWithParam<const char*> {
 protected:
  FingerIkTest() : body_(make_body()), state_(body_) { forward_kinematics(body_, state_); }
  Body body_;
  BodyState state_;
};

TEST_P(FingerIkTest, PutsTheFingertipOnReachablePoints) {
  const Chain& finger = body_.chain(GetParam());
  std::mt19937_64 rng(17);
  int converged = 0;
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    // A target from a random valid pose; start from the open hand.
    BodyState pose = state_;
    test::randomize(body_, finger.dofs, rng, pose.q);
    forward_kinematics(body_, pose);
    const Eigen::Vector3d target = world_point(pose, finger.tip, finger.tip_point);
    BodyState s = state_;
    const IkResult r = solve_finger_ccd(body_, finger, s, target);
    if (r.converged()) ++converged;
    EXPECT_EQ(body_.count_limit_violations(s.q), 0);
    Eigen::VectorXd coupled = s.q;
    body_.constrain(coupled);
    EXPECT_EQ((coupled - s.q).norm(), 0.0);  // the couplings hold
    if (r.converged()) {
      EXPECT_LE((world_point(s, finger.tip, finger.tip_point) - target).norm(), 5e-4);
    }
  }
  EXPECT_GE(converged, n * 9 / 10);
}

INSTANTIATE_TEST_SUITE_P(EveryFinger, FingerIkTest,
                         ::testing::Values("r_thumb", "r_index", "r_middle", "r_ring", "r_little", "l_index"));

TEST(FingerIk, FarPointIsUnreachable) {
  const Body body = make_body();
  BodyState state(body);
  forward_kinematics(body, state);
  const Chain& index = body.chain("r_index");
  const Eigen::Vector3d mcp = state.world_from_joint[index.joints.front()].translation();
  const IkResult r = solve_finger_ccd(body, index, state, mcp + Eigen::Vector3d(0.3, 0, 0));
  EXPECT_EQ(r.status, IkStatus::Unreachable);
  EXPECT_GT(r.position_error, 0.2);
  EXPECT_EQ(body.count_limit_violations(state.q), 0);
}

}  // namespace
}  // namespace prehend
