#include "prehend/engine/grasp_holding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "prehend/engine/anthropometry.h"
#include "prehend/engine/error.h"

namespace prehend {
namespace {

using Eigen::Vector3d;

constexpr double kG = 9.81;

// A box of half width 0.1 m (x) between two flat palms: each palm four
// contacts at the corners of a 4 cm square on its face, normals into the
// box, the palm's normal forces together at most `palm_force`.
struct PalmsGrasp {
  std::vector<WrenchContact> contacts;
  std::vector<ForceLimit> limits;
};
PalmsGrasp box_between_palms(double mu, double palm_force) {
  PalmsGrasp g;
  for (double side : {-1.0, 1.0}) {
    ForceLimit palm{{}, palm_force};
    for (double y : {-0.02, 0.02})
      for (double z : {-0.02, 0.02}) {
        palm.contacts.push_back(static_cast<int>(g.contacts.size()));
        g.contacts.push_back({Vector3d(0.1 * side, y, z), Vector3d(-side, 0, 0), mu, 8, 0.0});
      }
    g.limits.push_back(palm);
  }
  return g;
}

HoldingLoad load_of(double mass, double disturbance = 0.2) {
  HoldingLoad load;
  load.mass = mass;
  load.disturbance = disturbance;
  return load;
}

// Two flat palms squeezing with F each hold by friction at most 2 mu F:
// the largest mass is 2 mu F / g, and the least squeeze for a mass m is
// m g / mu in all (the pyramid has an edge straight up, so it is exact).
TEST(GraspHolding, BoxBetweenTwoPalmsHoldsAtMostTwoMuFOverG) {
  const double mu = 0.6, force = 100.0;
  const PalmsGrasp g = box_between_palms(mu, force);
  const double heaviest = 2.0 * mu * force / kG;

  const HoldingCheck light = check_holding(g.contacts, g.limits, load_of(0.99 * heaviest, 0.0));
  EXPECT_TRUE(light.holds);
  EXPECT_NEAR(light.capacity, 2.0 * mu * force, 1e-6);
  EXPECT_NEAR(light.grip_force, 0.99 * heaviest * kG / mu, 1e-6);

  const HoldingCheck heavy = check_holding(g.contacts, g.limits, load_of(1.01 * heaviest, 0.0));
  EXPECT_FALSE(heavy.holds);
  EXPECT_NEAR(heavy.capacity, 2.0 * mu * force, 1e-6);
  EXPECT_LT(heavy.extra_load, 0.0);
  EXPECT_EQ(heavy.grip_force, 0.0);
}

// With a quarter of the heaviest mass the palms could carry three times
// its weight more; a push of a fifth of it in any direction is resisted,
// one larger than all they can hold is not.
TEST(GraspHolding, MarginIsTheLoadItCouldCarryMore) {
  const double mu = 0.6, force = 100.0;
  const PalmsGrasp g = box_between_palms(mu, force);
  const double mass = 0.25 * 2.0 * mu * force / kG;
  const HoldingCheck check = check_holding(g.contacts, g.limits, load_of(mass));
  EXPECT_TRUE(check.holds);
  EXPECT_NEAR(check.extra_load, 0.75 * 2.0 * mu * force, 1e-6);
  EXPECT_NEAR(check.margin, 3.0, 1e-9);
  EXPECT_EQ(check.weakest, Vector3d::Zero());

  const HoldingCheck pushed_hard = check_holding(g.contacts, g.limits, load_of(mass, 5.0));
  EXPECT_FALSE(pushed_hard.holds);
  EXPECT_NEAR(pushed_hard.margin, 3.0, 1e-9);
  EXPECT_NEAR(pushed_hard.weakest.norm(), 1.0, 1e-12);
}

// Opposed soft pads pinch a 50 g marble through its centre with room to
// spare; so do hard points (the weight needs no torque about the pinch's
// line), though they are not force closure.
TEST(GraspHolding, FingertipPinchHoldsAMarble) {
  const GripStrength hand = grip_strength(kReferenceHandLength);
  for (double torsion : {soft_finger_torsion(1.0, 0.004), 0.0}) {
    const std::vector<WrenchContact> pinch{{Vector3d(-0.008, 0, 0), Vector3d(1, 0, 0), 1.0, 8, torsion},
                                           {Vector3d(0.008, 0, 0), Vector3d(-1, 0, 0), 1.0, 8, torsion}};
    const std::vector<ForceLimit> digits{{{0}, hand.digit}, {{1}, hand.digit}};
    const HoldingCheck check = check_holding(pinch, digits, load_of(0.05));
    EXPECT_TRUE(check.holds) << "torsion " << torsion;
    EXPECT_GT(check.margin, 10.0);
    EXPECT_NEAR(check.grip_force, 0.05 * kG, 1e-6);  // mu 1: a squeeze of the weight in all
  }
}

// A 20 kg block between two fingertips (mu 0.5) can hold at most
// 2 x 0.5 x 66 N: it would slip, and the reason says by how much.
TEST(GraspHolding, HeavyBlockPinchedByTwoFingersWouldSlip) {
  const GripStrength hand = grip_strength(kReferenceHandLength);
  const std::vector<WrenchContact> pinch{{Vector3d(-0.05, 0, 0), Vector3d(1, 0, 0), 0.5, 8, 0.0},
                                         {Vector3d(0.05, 0, 0), Vector3d(-1, 0, 0), 0.5, 8, 0.0}};
  const HoldingCheck check = check_holding(pinch, {{{0}, hand.digit}, {{1}, hand.digit}}, load_of(20.0));
  EXPECT_FALSE(check.holds);
  EXPECT_NEAR(check.capacity, hand.digit, 1e-6);
  EXPECT_EQ(describe_holding(check, 2, "block"),
            "would slip: the 2 contacts on 'block' can hold at most 66 N of the 196 N it weighs");
}

// Frictionless pads push only along their normals: two opposed ones hold
// nothing up. A contact under the object (a palm beneath it) holds the
// weight alone, but not a sideways push.
TEST(GraspHolding, FrictionlessPadsHoldNothingAndAPalmBeneathOnlyTheWeight) {
  const std::vector<WrenchContact> slippery{{Vector3d(-0.05, 0, 0), Vector3d(1, 0, 0), 0.0, 8, 0.0},
                                            {Vector3d(0.05, 0, 0), Vector3d(-1, 0, 0), 0.0, 8, 0.0}};
  const HoldingCheck none = check_holding(slippery, {}, load_of(0.1));
  EXPECT_FALSE(none.holds);
  EXPECT_EQ(none.capacity, 0.0);

  const std::vector<WrenchContact> beneath{{Vector3d(0, -0.05, 0), Vector3d(0, 1, 0), 0.0, 8, 0.0}};
  const HoldingCheck tray = check_holding(beneath, {{{0}, 50.0}}, load_of(1.0));
  EXPECT_NEAR(tray.capacity, 50.0, 1e-6);
  EXPECT_TRUE(tray.weight_held);
  EXPECT_FALSE(tray.holds);  // the weight, yes; a sideways push, no
  EXPECT_EQ(describe_holding(tray, 1, "tray").rfind("would slip when pushed: the 1 contact on 'tray' hold its 9.81 N", 0), 0u);
  EXPECT_NEAR(tray.weakest.y(), 0.0, 1e-12);
  EXPECT_TRUE(check_holding(beneath, {{{0}, 50.0}}, load_of(1.0, 0.0)).holds);
}

// With no limits, opposed frictional contacts squeeze as hard as needed.
TEST(GraspHolding, UnlimitedContactsTakeAnyPush) {
  const PalmsGrasp g = box_between_palms(0.5, 1.0);
  const HoldingCheck check = check_holding(g.contacts, {}, load_of(10.0));
  EXPECT_TRUE(check.holds);
  EXPECT_TRUE(std::isinf(check.extra_load));
  EXPECT_NEAR(check.grip_force, 10.0 * kG / 0.5, 1e-6);
}

TEST(GraspHolding, StrengthGrowsWithTheSquareOfHandLength) {
  const GripStrength reference = grip_strength(kReferenceHandLength);
  EXPECT_DOUBLE_EQ(reference.digit, 66.0);
  EXPECT_DOUBLE_EQ(reference.palm, 410.0);
  const GripStrength large = grip_strength(1.1 * kReferenceHandLength);
  EXPECT_NEAR(large.digit, 1.21 * 66.0, 1e-9);
  EXPECT_NEAR(large.palm, 1.21 * 410.0, 1e-9);
}

TEST(GraspHolding, EveryDirectionTriedIsAUnitVector) {
  EXPECT_EQ(holding_directions().size(), 6u);
  for (const Vector3d& d : holding_directions()) EXPECT_NEAR(d.norm(), 1.0, 1e-12);
}

TEST(GraspHolding, BadInputIsAnInputError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<WrenchContact> bad{{Vector3d(0, 0, 0), Vector3d(nan, 0, 0), 0.5, 8, 0.0}};
  EXPECT_THROW(check_holding(bad, {}, load_of(1.0)), InputError);
  const PalmsGrasp g = box_between_palms(0.5, 1.0);
  EXPECT_THROW(check_holding(g.contacts, {{{9}, 1.0}}, load_of(1.0)), InputError);
  EXPECT_THROW(check_holding(g.contacts, {{{0}, -1.0}}, load_of(1.0)), InputError);
  EXPECT_THROW(check_holding(g.contacts, {{{0, 1}, 1.0}, {{1}, 1.0}}, load_of(1.0)), InputError);  // contact 1 twice
  EXPECT_THROW(check_holding(g.contacts, {}, load_of(nan)), InputError);
  EXPECT_FALSE(check_holding({}, {}, load_of(1.0)).holds);
  EXPECT_THROW(grip_strength(0.0), InputError);  // an unresolved hand size is not a weak hand
}

}  // namespace
}  // namespace prehend
