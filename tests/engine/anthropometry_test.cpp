#include "prehend/engine/anthropometry.h"

#include <gtest/gtest.h>

#include <numbers>

#include "prehend/engine/arm_ik.h"
#include "prehend/engine/error.h"
#include "prehend/engine/kinematics.h"

namespace prehend {
namespace {

void expect_refused(const Measurements& m, const std::string& words) {
  try {
    (void)resolve_measurements(m);
    FAIL() << "expected an error containing '" << words << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Anthropometry, HandSizesDefaultFromStature) {
  const Measurements m = resolve_measurements({1.80, 0.0, 0.0});
  EXPECT_NEAR(m.hand_length, 0.108 * 1.80, 1e-12);  // Drillis & Contini
  EXPECT_NEAR(m.hand_breadth, 0.050 * 1.80, 1e-12);
  // A given length sets the default breadth in proportion.
  const Measurements g = resolve_measurements({1.80, 0.20, 0.0});
  EXPECT_NEAR(g.hand_breadth, 0.20 * 0.050 / 0.108, 1e-12);
}

TEST(Anthropometry, SegmentLengthsScaleWithStature) {
  const Body body = make_body({1.60, 0.0, 0.0});
  EXPECT_NEAR(body.segment_length(body.joint("r_shoulder")), 0.186 * 1.60, 1e-12);
  EXPECT_NEAR(body.segment_length(body.joint("r_elbow")), 0.146 * 1.60, 1e-12);
  EXPECT_NEAR(body.offset(body.joint("r_shoulder")).y() + body.offset(body.joint("r_sternoclavicular")).y() +
                  body.offset(body.joint("vt6")).y() + body.offset(body.joint("vl1")).y() +
                  body.offset(body.joint("humanoid_root")).y(),
              0.818 * 1.60, 1e-12);
}

TEST(Anthropometry, TheHipHingeTiltsTheTrunkAndLeavesTheFeetWhereTheyStand) {
  const Body body = make_body({2.05, 0.0, 0.0});
  BodyState rest(body), hinged(body);
  forward_kinematics(body, rest);
  hinged.q[body.dof("humanoid_root.flexion")] = 40.0 * std::numbers::pi / 180.0;
  body.constrain(hinged.q);
  forward_kinematics(body, hinged);
  for (const char* foot : {"r_talocrural", "l_talocrural", "r_knee", "l_knee"}) {
    const JointId j = body.joint(foot);
    EXPECT_LT((hinged.world_from_joint[j].translation() - rest.world_from_joint[j].translation()).norm(), 1e-12)
        << foot;
    EXPECT_LT(Eigen::Quaterniond(hinged.world_from_joint[j].linear())
                  .angularDistance(Eigen::Quaterniond(rest.world_from_joint[j].linear())),
              1e-12)
        << foot;
  }
  // The head goes forward and down, as the trunk turns 40 deg on the hips.
  const JointId head = body.joint("skullbase");
  const Eigen::Vector3d moved = hinged.world_from_joint[head].translation() - rest.world_from_joint[head].translation();
  EXPECT_GT(moved.z(), 0.3);
  EXPECT_LT(moved.y(), -0.1);
  EXPECT_NEAR(hinged.q[body.dof("r_hip.flexion")], 40.0 * std::numbers::pi / 180.0, 1e-12);
}

TEST(Anthropometry, LongerHandGivesProportionallyLongerPhalanges) {
  const Body small = make_body({1.75, 0.17, 0.080});
  const Body large = make_body({1.75, 0.204, 0.080});
  for (const char* joint : {"r_metacarpophalangeal_2", "r_carpal_proximal_interphalangeal_3",
                            "r_carpal_distal_interphalangeal_5", "r_metacarpophalangeal_1",
                            "r_carpal_interphalangeal_1", "l_carpal_proximal_interphalangeal_4"}) {
    const double ratio = large.segment_length(large.joint(joint)) / small.segment_length(small.joint(joint));
    EXPECT_NEAR(ratio, 0.204 / 0.17, 1e-12) << joint;
  }
  // Buchholz et al. 1992: index proximal phalanx = 0.265 hand lengths.
  EXPECT_NEAR(large.segment_length(large.joint("r_metacarpophalangeal_2")), 0.265 * 0.204, 1e-12);
  // The arm does not depend on the hand.
  EXPECT_DOUBLE_EQ(small.segment_length(small.joint("r_shoulder")), large.segment_length(large.joint("r_shoulder")));
}

TEST(Anthropometry, BroaderHandSpreadsTheFingers) {
  const Body narrow = make_body({1.75, 0.19, 0.075});
  const Body broad = make_body({1.75, 0.19, 0.095});
  auto spread = [](const Body& b) {
    return b.offset(b.joint("r_metacarpophalangeal_2")).z() - b.offset(b.joint("r_metacarpophalangeal_5")).z();
  };
  EXPECT_NEAR(spread(broad) / spread(narrow), 0.095 / 0.075, 1e-9);
}

// From a 5th-percentile woman to a 95th-percentile man (ANSUR 1988 ranges).
class AnthropometryPopulation : public ::testing::TestWithParam<Measurements> {};

TEST_P(AnthropometryPopulation, BuildsAndReachesInFront) {
  const Body body = make_body(GetParam());
  const Chain& arm = body.chain("r_arm");
  BodyState state(body);
  forward_kinematics(body, state);
  const ArmIk ik(body, arm);
  // A point 70% of the arm's reach in front of the shoulder, palm facing in.
  const Eigen::Vector3d shoulder = state.world_from_joint[arm.joints.front()].translation();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = shoulder + Eigen::Vector3d(0.05, -0.1, 0.7 * ik.reach());
  target.linear() = Eigen::AngleAxisd(-EIGEN_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const IkResult r = ik.solve(state, target, state.q);
  EXPECT_TRUE(r.converged()) << r.describe();
  EXPECT_EQ(body.count_limit_violations(state.q), 0);
}

INSTANTIATE_TEST_SUITE_P(SmallWomanToTallMan, AnthropometryPopulation,
                         ::testing::Values(Measurements{1.52, 0.165, 0.069}, Measurements{1.63, 0.0, 0.0},
                                           Measurements{1.75, 0.19, 0.087}, Measurements{1.87, 0.205, 0.097},
                                           Measurements{2.05, 0.0, 0.0}));

TEST(AnthropometryErrors, RefusesAStatureOfFiveMetres) {
  expect_refused({5.0, 0, 0}, "stature 5.000 m is outside the supported range 1.200 m to 2.300 m");
}

TEST(AnthropometryErrors, RefusesANegativeHandLength) {
  expect_refused({1.75, -0.1, 0}, "hand length must be positive, got -0.100 m");
}

TEST(AnthropometryErrors, RefusesAHandBreadthOutOfRange) {
  expect_refused({1.75, 0.19, 0.30}, "hand breadth 0.300 m is outside");
}

TEST(AnthropometryErrors, RefusesAnImpossibleHandShape) {
  expect_refused({1.75, 0.25, 0.06}, "hands lie between 0.30 and 0.65");
}

TEST(AnthropometryErrors, RefusesNotANumber) {
  expect_refused({std::nan(""), 0, 0}, "stature is not a number");
}

}  // namespace
}  // namespace prehend
