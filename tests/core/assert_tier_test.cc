// The debug tier of the three checking tiers (framework/core/error.h): RPD_ASSERT aborts like
// RPD_DEMAND without NDEBUG and is compiled out, its condition not even evaluated, with NDEBUG.
// The two translation units beside this one define the same check with and without NDEBUG.

#include <gtest/gtest.h>

#include "framework/core/error.h"

namespace rpd::test {
int DebugTierAssert(bool condition, int* evaluations);
int ReleaseTierAssert(bool condition, int* evaluations);

namespace {

TEST(AssertTierTest, DebugTierEvaluatesAndPassesATrueCondition) {
  int evaluations = 0;
  EXPECT_EQ(DebugTierAssert(true, &evaluations), 1);
}

TEST(AssertTierDeathTest, DebugTierAbortsOnAFalseCondition) {
  int evaluations = 0;
  EXPECT_DEATH(DebugTierAssert(false, &evaluations),
               "internal error at .*assert_tier_debug.cc:[0-9]+: debug assertion");
}

TEST(AssertTierTest, ReleaseTierIsCompiledOut) {
  int evaluations = 0;
  // neither evaluated nor fatal
  EXPECT_EQ(ReleaseTierAssert(false, &evaluations), 0);
  EXPECT_EQ(ReleaseTierAssert(true, &evaluations), 0);
}

TEST(AssertTierTest, ThisBuildsTierFollowsNdebug) {
  int evaluations = 0;
  RPD_ASSERT((++evaluations, true));
#ifdef NDEBUG
  EXPECT_EQ(evaluations, 0);
#else
  EXPECT_EQ(evaluations, 1);
#endif
}

}  // namespace
}  // namespace rpd::test
