// RPD_ASSERT as a debug build sees it: this file is compiled without NDEBUG whatever the build
// type, so that the test can check the debug tier fires (assert_tier_test.cc).
#undef NDEBUG
#include "framework/core/error.h"

namespace rpd::test {

int DebugTierAssert(bool condition, int* evaluations) {
  RPD_ASSERT((++*evaluations, condition));
  return *evaluations;
}

}  // namespace rpd::test
