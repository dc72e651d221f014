#include "framework/trace/bo_kind.h"

#include <gtest/gtest.h>

namespace rpd::trace {
namespace {

TEST(BoKindTest, NamesRoundTripInTableOneOrder) {
  const char* names[] = {"transfer", "approach", "depart", "grip", "ungrip"};
  for (int i = 0; i < kNumBoKinds; ++i) {
    const BoKind kind = BoFromIndex(i);
    EXPECT_EQ(BoIndex(kind), i);
    EXPECT_EQ(BoName(kind), names[i]);
    EXPECT_EQ(ParseBoKind(names[i]), kind);
  }
}

TEST(BoKindTest, UnknownNamesAreRejected) {
  EXPECT_EQ(ParseBoKind("Grip"), std::nullopt);
  EXPECT_EQ(ParseBoKind(""), std::nullopt);
  EXPECT_EQ(ParseBoKind("grab"), std::nullopt);
}

}  // namespace
}  // namespace rpd::trace
