#include "prehend/engine/leg_ik.h"

#include <gtest/gtest.h>

#include "prehend/engine/anthropometry.h"
#include "test_support.h"

namespace prehend {
namespace {

using test::kDeg;

// The angle (rad) by which the foot's forward axis (the talus frame's +Z)
// rises above the body's floor.
double sole_pitch(const Body& body, const BodyState& s, char side) {
  const Eigen::Vector3d forward =
      s.world_from_body.linear().transpose() * s.world_from_joint[body.joint(std::string(1, side) + "_talocrural")].linear() *
      Eigen::Vector3d::UnitZ();
  return std::asin(forward.y());
}

TEST(LegIk, StandingOnTheSameSpotUnderAHipHingeGivesTheCouplingsPosture) {
  const Body body = make_body();
  BodyState rest(body);
  forward_kinematics(body, rest);
  BodyState bent = rest;
  bent.q[body.dof("humanoid_root.flexion")] = 35.0 * kDeg;
  body.constrain(bent.q);
  forward_kinematics(body, bent);
  for (char side : {'r', 'l'}) {
    const LegIk leg(body, side);
    BodyState s = bent;
    EXPECT_EQ(leg.solve(s, leg.ankle(rest)), 0.0);
    const std::string n(1, side);
    EXPECT_NEAR(s.q[body.dof(n + "_hip.flexion")], 35.0 * kDeg, 1e-7) << side;
    EXPECT_NEAR(s.q[body.dof(n + "_hip.abduction")], 0.0, 1e-9) << side;
    EXPECT_NEAR(s.q[body.dof(n + "_knee.flexion")], 0.0, 1e-4) << side;
    forward_kinematics(body, s);
    EXPECT_LT((leg.ankle(s) - leg.ankle(rest)).norm(), 1e-9) << side;
  }
}

TEST(LegIk, PutsTheAnkleOnPointsWithinReachWithTheSoleLevel) {
  const Body body = make_body({1.75, 0.19, 0.08});
  BodyState rest(body);
  forward_kinematics(body, rest);
  // The pelvis lowered and moved as in a step; the feet ahead, behind,
  // outwards and lifted.
  BodyState s = rest;
  s.world_from_body.translation() = Eigen::Vector3d(-0.12, -0.03, 0.15);
  forward_kinematics(body, s);
  for (char side : {'r', 'l'}) {
    const LegIk leg(body, side);
    const double out = side == 'r' ? -1.0 : 1.0;
    for (const Eigen::Vector3d& move : {Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(0, 0, -0.15),
                                        Eigen::Vector3d(-out * 0.05, 0.05, 0.1), Eigen::Vector3d(out * 0.1, 0.0, 0.2)}) {
      BodyState t = s;
      const Eigen::Vector3d target = leg.ankle(rest) + Eigen::Vector3d(-0.12, 0.0, 0.15) + move;
      EXPECT_EQ(leg.solve(t, target), 0.0);
      forward_kinematics(body, t);
      EXPECT_LT((leg.ankle(t) - target).norm(), 1e-9) << side << " " << move.transpose();
      EXPECT_LT(std::abs(sole_pitch(body, t, side)), 2.0 * kDeg) << side << " " << move.transpose();
      EXPECT_EQ(body.count_limit_violations(t.q), 0);
    }
  }
}

TEST(LegIk, SaysHowFarAPointBeyondTheStraightLegStays) {
  const Body body = make_body();
  BodyState s(body);
  forward_kinematics(body, s);
  const LegIk leg(body, 'r');
  const Eigen::Vector3d target = leg.ankle(s) + Eigen::Vector3d(0, -0.05, 0);
  EXPECT_NEAR(leg.solve(s, target), 0.05, 1e-9);
  forward_kinematics(body, s);
  EXPECT_NEAR((leg.ankle(s) - target).norm(), 0.05, 1e-9);
}

}  // namespace
}  // namespace prehend
