// RPD_ASSERT as a release build sees it: this file is compiled with NDEBUG whatever the build
// type, so that the test can check the check is compiled out (assert_tier_test.cc).
#ifndef NDEBUG
#define NDEBUG
#endif
#include "framework/core/error.h"

namespace rpd::test {

int ReleaseTierAssert([[maybe_unused]] bool condition, [[maybe_unused]] int* evaluations) {
  RPD_ASSERT((++*evaluations, condition));
  return *evaluations;
}

}  // namespace rpd::test
