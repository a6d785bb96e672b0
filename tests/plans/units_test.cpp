#include "prehend/plans/units.h"

#include <gtest/gtest.h>

#include <numbers>

#include "prehend/engine/error.h"

namespace prehend {
namespace {

TEST(Units, LengthsDefaultToMetresAndTakeSuffixes) {
  EXPECT_DOUBLE_EQ(parse_length("0.035"), 0.035);
  EXPECT_DOUBLE_EQ(parse_length("35mm"), 0.035);
  EXPECT_DOUBLE_EQ(parse_length("3.5cm"), 0.035);
  EXPECT_DOUBLE_EQ(parse_length(" 0.035 m "), 0.035);
  EXPECT_DOUBLE_EQ(parse_length("-2e-2m"), -0.02);
}

TEST(Units, AnglesDefaultToDegrees) {
  EXPECT_DOUBLE_EQ(parse_angle("90"), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(parse_angle("90deg"), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(parse_angle("1.57rad"), 1.57);
}

TEST(Units, MassAndDuration) {
  EXPECT_DOUBLE_EQ(parse_mass("250g"), 0.25);
  EXPECT_DOUBLE_EQ(parse_duration("1500ms"), 1.5);
}

TEST(Units, WrongQuantityIsNamed) {
  std::string problem;
  EXPECT_FALSE(parse_quantity("35 kg", Quantity::Length, &problem));
  EXPECT_EQ(problem, "expected a length, got '35 kg' (kg is a unit of mass)");
}

TEST(Units, GarbageAndUnknownUnits) {
  std::string problem;
  EXPECT_FALSE(parse_quantity("tall", Quantity::Length, &problem));
  EXPECT_EQ(problem, "expected a length, got 'tall'");
  EXPECT_FALSE(parse_quantity("3 furlongs", Quantity::Length, &problem));
  EXPECT_EQ(problem, "expected a length, got '3 furlongs' (unknown unit 'furlongs')");
  EXPECT_FALSE(parse_quantity("inf", Quantity::Angle, &problem));
  EXPECT_THROW(parse_angle("ninety"), InputError);
}

}  // namespace
}  // namespace prehend
