// The dichotomy search of paper 001 §4.3 on its own.

#include <gtest/gtest.h>

#include "prehend/behaviors/dichotomy.h"

namespace prehend {
namespace {

TEST(Dichotomy, FindsTheNearestClearOffsetWithinTolerance) {
  int calls = 0;
  const double boundary = 0.0137;  // blocked below, clear from here
  const auto clear = [&](double s) {
    ++calls;
    return s >= boundary;
  };
  const std::optional<double> s = nearest_clear_offset(clear, 0.0, 0.03, 0.001);
  ASSERT_TRUE(s.has_value());
  EXPECT_GE(*s, boundary);
  EXPECT_LE(*s, boundary + 0.001);
  EXPECT_LE(calls, 2 + 5);  // log2(30 mm / 1 mm) < 5
}

TEST(Dichotomy, CentreAlreadyClearOrNeverClear) {
  EXPECT_EQ(nearest_clear_offset([](double) { return true; }, 0.0, 0.03, 0.001), 0.0);
  EXPECT_FALSE(nearest_clear_offset([](double) { return false; }, 0.0, 0.03, 0.001).has_value());
}

}  // namespace
}  // namespace prehend
