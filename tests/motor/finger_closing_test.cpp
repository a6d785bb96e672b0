// FingerClosing on a toy finger of two joints, one DOF each, closing from 0
// to 1: where it stops, and how it slides along a support.
#include <gtest/gtest.h>

#include <array>

#include "prehend/motor/finger_closing.h"

namespace prehend {
namespace {

using Depth = FingerClosing::Depth;

FingerClosing toy_finger() { return FingerClosing({0.0, 0.0}, {1.0, 1.0}, {0, 1}, 2); }

std::array<double, 2> run(FingerClosing& f, const FingerClosing::DepthAt& depth_at) {
  for (int k = 0; k < 1000 && f.advance(0.01, depth_at); ++k) {
  }
  std::array<double, 2> v{};
  f.values(v);
  return v;
}

TEST(FingerClosing, ClosesAllTheWayWhenNothingIsInTheWay) {
  FingerClosing f = toy_finger();
  const auto v = run(f, [](std::span<const double>) { return Depth::Within; });
  EXPECT_DOUBLE_EQ(v[0], 1.0);
  EXPECT_DOUBLE_EQ(v[1], 1.0);
  EXPECT_TRUE(f.done());
}

TEST(FingerClosing, TheProximalJointLeads) {
  FingerClosing f = toy_finger();
  ASSERT_TRUE(f.advance(0.1, [](std::span<const double>) { return Depth::Within; }));
  std::array<double, 2> v{};
  f.values(v);
  EXPECT_NEAR(v[0], 0.16, 1e-12);  // paper 002 §3.3: the base rolls onto the part first
  EXPECT_NEAR(v[1], 0.10, 1e-12);
}

TEST(FingerClosing, StopsWhereTheNextStepWouldGoTooDeep) {
  // Beyond 0.5 on the proximal joint a sensor would be too deep in the part.
  FingerClosing f = toy_finger();
  const auto v = run(f, [](std::span<const double> q) { return q[0] > 0.5 ? Depth::TooDeep : Depth::Within; });
  EXPECT_LE(v[0], 0.5);
  EXPECT_GT(v[0], 0.49);  // bisected onto the limit, not stopped a step short
  EXPECT_LT(v[1], 0.5) << "the whole finger stops";
  EXPECT_TRUE(f.done());
}

TEST(FingerClosing, AFingerThatDoesNotSlideStopsOnTheSupportToo) {
  FingerClosing f = toy_finger();
  const auto v = run(f, [](std::span<const double> q) { return q[0] > 0.5 ? Depth::IntoSupport : Depth::Within; });
  EXPECT_LE(v[0], 0.5);
  EXPECT_LT(v[1], 0.5);
}

TEST(FingerClosing, ASlidingFingerCurlsOnAlongTheSupport) {
  // The table allows the proximal joint 0.5 plus a quarter of the distal
  // joint's closing (curling the tip back raises it off the table).
  FingerClosing f = toy_finger();
  f.slide_on_supports();
  const auto v = run(f, [](std::span<const double> q) { return q[0] > 0.5 + 0.25 * q[1] ? Depth::IntoSupport : Depth::Within; });
  EXPECT_DOUBLE_EQ(v[1], 1.0) << "the distal joint closes all the way";
  EXPECT_GT(v[0], 0.70) << "the proximal joint follows as far as the table lets it";
  EXPECT_LE(v[0], 0.75 + 1e-12);
}

TEST(FingerClosing, SlidingDoesNotGoIntoAnythingButASupport) {
  FingerClosing f = toy_finger();
  f.slide_on_supports();
  const auto v = run(f, [](std::span<const double> q) { return q[0] > 0.5 ? Depth::TooDeep : Depth::Within; });
  EXPECT_LE(v[0], 0.5);
  EXPECT_LT(v[1], 0.5) << "a neighbour stops the finger; it does not slide along it";
}

TEST(FingerClosing, ATouchingSegmentStopsItselfAndWhatIsProximalToIt) {
  FingerClosing f = toy_finger();
  const auto within = [](std::span<const double>) { return Depth::Within; };
  ASSERT_TRUE(f.advance(0.1, within));
  f.stop_through(0);
  const auto v = run(f, within);
  EXPECT_NEAR(v[0], 0.16, 1e-12);
  EXPECT_DOUBLE_EQ(v[1], 1.0);
}

}  // namespace
}  // namespace prehend
