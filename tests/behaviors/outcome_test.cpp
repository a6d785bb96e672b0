#include "prehend/behaviors/outcome.h"

#include <gtest/gtest.h>

namespace prehend {
namespace {

TEST(Outcome, DescribesKindAndReason) {
  EXPECT_EQ(Outcome{}.describe(), "success");
  EXPECT_TRUE(Outcome{}.ok());
  const Outcome far{OutcomeKind::CannotReach, "residual 0.21 m"};
  EXPECT_FALSE(far.ok());
  EXPECT_EQ(far.describe(), "cannot reach: residual 0.21 m");
  EXPECT_STREQ(to_string(OutcomeKind::ClosedOnNothing), "closed on nothing");
}

}  // namespace
}  // namespace prehend
