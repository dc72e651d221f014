// The segmentation review's edit distance (framework/dialog/review.h) on hand-made sequences:
// each edit kind, the tolerance's edges, the semantics of ApplyEdits and its errors.

#include "framework/dialog/review.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"

namespace rpd::dialog {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using trace::BoKind;
constexpr BoKind kT = BoKind::kTransfer, kA = BoKind::kApproach, kD = BoKind::kDepart,
                 kG = BoKind::kGrip, kU = BoKind::kUngrip;

// transfer, approach, grip, depart, transfer over samples 0..50
std::vector<ReviewItem> Truth() {
  return {{kT, 0, 9}, {kA, 10, 19}, {kG, 20, 20}, {kD, 21, 30}, {kT, 31, 50}};
}

SegmentationEdit Relabel(int i, BoKind k) { return {EditKind::kRelabel, i, k, -1, -1}; }
SegmentationEdit Delete(int i) { return {EditKind::kDelete, i, kT, -1, -1}; }
SegmentationEdit Insert(int i, BoKind k, int f, int l) { return {EditKind::kInsert, i, k, f, l}; }
SegmentationEdit Move(int b, int s) { return {EditKind::kMove, b, kT, s, -1}; }

// the edits, and that after them nothing is left to correct
std::vector<SegmentationEdit> Review(const std::vector<ReviewItem>& p, int tol = 2) {
  const auto edits = ReviewEdits(p, Truth(), tol);
  EXPECT_TRUE(ReviewEdits(ApplyEdits(p, edits), Truth(), tol).empty());
  return edits;
}

TEST(ReviewEditsTest, TheTruthNeedsNoEdit) { EXPECT_TRUE(Review(Truth()).empty()); }

TEST(ReviewEditsTest, AnEmptyTruthAcceptsAnything) {
  EXPECT_TRUE(ReviewEdits({{kG, 0, 3}}, {}, 0).empty());
}

TEST(ReviewEditsTest, AnEmptyProposalInsertsEveryBo) {
  const auto edits = ReviewEdits({}, Truth(), 2);
  ASSERT_EQ(edits.size(), 5u);
  for (const auto& e : edits) EXPECT_EQ(e.kind, EditKind::kInsert);
  EXPECT_EQ(ApplyEdits({}, edits), Truth());
}

TEST(ReviewEditsTest, ABoundaryAtTheToleranceIsAcceptedAsProposed) {
  auto p = Truth();
  p[0].last = 11;
  p[1].first = 12;  // 2 samples late: within a tolerance of 2
  EXPECT_TRUE(Review(p).empty());
  p[0].last = 7;
  p[1].first = 8;  // 2 samples early
  EXPECT_TRUE(Review(p).empty());
}

TEST(ReviewEditsTest, ABoundaryOneSamplePastTheToleranceIsMoved) {
  auto p = Truth();
  p[0].last = 12;
  p[1].first = 13;
  EXPECT_THAT(Review(p), ElementsAre(Move(1, 10)));
  EXPECT_EQ(ApplyEdits(p, {Move(1, 10)}), Truth());
  p[0].last = 6;
  p[1].first = 7;
  EXPECT_THAT(Review(p), ElementsAre(Move(1, 10)));
  // a tolerance of 0: every sample counts
  p = Truth();
  p[0].last = 10;
  p[1].first = 11;
  EXPECT_THAT(Review(p, 0), ElementsAre(Move(1, 10)));
}

TEST(ReviewEditsTest, TheSequencesEndCounts) {
  auto p = Truth();
  p[4].last = 52;
  EXPECT_TRUE(Review(p).empty());
  p[4].last = 53;  // past the trace's end by more than the tolerance
  EXPECT_THAT(Review(p), ElementsAre(Move(5, 50)));
  // samples after the last BO are standstills (the filter dropped them): an early end is not seen
  p[4].last = 40;
  EXPECT_TRUE(Review(p).empty());
  p[4].last = 31;  // the last BO's first sample: still the right BO
  EXPECT_TRUE(Review(p).empty());
  // samples before the first BO are standstills: a late first start is not seen
  p = Truth();
  p[0].first = 6;
  EXPECT_TRUE(Review(p).empty());
}

// the filter drops standstills, so a proposal has gaps; a person sees the boundary anywhere in
// the gap (no movement there), and accepts it when any of it is within the tolerance
TEST(ReviewEditsTest, ABoundaryIsSeenAnywhereInTheGapBeforeIt) {
  const std::vector<ReviewItem> truth = {{kT, 0, 9}, {kA, 10, 19}};
  EXPECT_TRUE(ReviewEdits({{kT, 0, 5}, {kA, 14, 19}}, truth, 0).empty());   // gap 6..13
  EXPECT_TRUE(ReviewEdits({{kT, 0, 10}, {kA, 12, 19}}, truth, 1).empty());  // gap 11: 10 + 1
  EXPECT_THAT(ReviewEdits({{kT, 0, 12}, {kA, 14, 19}}, truth, 0), ElementsAre(Move(1, 10)));
  EXPECT_THAT(ReviewEdits({{kT, 0, 11}, {kA, 12, 19}}, truth, 0), ElementsAre(Move(1, 10)));
}

TEST(ReviewEditsTest, AWrongKindIsRelabelled) {
  auto p = Truth();
  p[3].kind = kU;
  EXPECT_THAT(Review(p), ElementsAre(Relabel(3, kD)));
}

TEST(ReviewEditsTest, AMissingBoIsInsertedAndItsNeighboursMeetIt) {
  // the grip merged into the approach
  const std::vector<ReviewItem> p = {{kT, 0, 9}, {kA, 10, 20}, {kD, 21, 30}, {kT, 31, 50}};
  EXPECT_THAT(Review(p), ElementsAre(Insert(2, kG, 20, 20)));
  EXPECT_EQ(ApplyEdits(p, {Insert(2, kG, 20, 20)}), Truth());
  // the insert also puts the next boundary on the truth: one edit, not an insert and a move
  const std::vector<ReviewItem> late = {{kT, 0, 9}, {kA, 10, 19}, {kG, 20, 26}, {kT, 27, 50}};
  EXPECT_THAT(Review(late), ElementsAre(Insert(3, kD, 21, 30)));
}

TEST(ReviewEditsTest, AnExtraBoIsDeleted) {
  // a spurious grip inside the last transfer: deleted, its samples go to the BO before it
  const std::vector<ReviewItem> p = {{kT, 0, 9},   {kA, 10, 19}, {kG, 20, 20},
                                     {kD, 21, 30}, {kG, 31, 31}, {kT, 32, 50}};
  EXPECT_THAT(Review(p), ElementsAre(Delete(4)));
  const auto r = ApplyEdits(p, {Delete(4)});
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[3], (ReviewItem{kD, 21, 31}));
  EXPECT_EQ(r[4], (ReviewItem{kT, 32, 50}));  // accepted as proposed: 1 sample off
}

TEST(ReviewEditsTest, ALeadingExtraBoIsDeletedAndTheNextKeepsTheStart) {
  const std::vector<ReviewItem> p = {{kU, 0, 3},   {kT, 4, 9},   {kA, 10, 19},
                                     {kG, 20, 20}, {kD, 21, 30}, {kT, 31, 50}};
  EXPECT_THAT(Review(p), ElementsAre(Delete(0)));
  EXPECT_EQ(ApplyEdits(p, {Delete(0)}), Truth());
}

TEST(ReviewEditsTest, EditsCombineMinimally) {
  // relabel + move + insert + delete in one sequence: four edits
  const std::vector<ReviewItem> p = {
      {kT, 0, 14}, {kD, 15, 20}, {kD, 21, 30}, {kU, 31, 33}, {kT, 34, 50}};
  // insert the approach (cutting the first transfer at 9), relabel the first depart grip, then the
  // ungrip and the transfer: two edits whichever way (delete + move, or relabel + delete)
  const auto edits = Review(p);
  EXPECT_EQ(edits.size(), 4u);
  const EditCounts c = CountEdits(edits);
  EXPECT_EQ(c[static_cast<int>(EditKind::kInsert)], 1);
  EXPECT_EQ(c[static_cast<int>(EditKind::kDelete)], 1);
}

TEST(ApplyEditsTest, IsASetWhateverTheOrder) {
  const std::vector<ReviewItem> p = {
      {kT, 0, 14}, {kD, 15, 20}, {kD, 21, 30}, {kU, 31, 33}, {kT, 34, 50}};
  std::vector<SegmentationEdit> edits = {Relabel(1, kA), Move(1, 10), Insert(2, kG, 20, 20),
                                         Relabel(3, kT), Delete(4)};
  const auto r = ApplyEdits(p, edits);
  EXPECT_EQ(r, Truth());
  std::reverse(edits.begin(), edits.end());
  EXPECT_EQ(ApplyEdits(p, edits), r);
}

TEST(ApplyEditsTest, KeepsTheProposalsGapsWhereUntouched) {
  // the filter dropped samples 9 and 20..21: relabelling leaves every span as it was
  const std::vector<ReviewItem> p = {{kT, 0, 8}, {kA, 10, 19}, {kG, 22, 22}};
  const auto r = ApplyEdits(p, {Relabel(1, kD)});
  EXPECT_EQ(r, (std::vector<ReviewItem>{{kT, 0, 8}, {kD, 10, 19}, {kG, 22, 22}}));
  // a moved boundary closes the gap before it
  EXPECT_EQ(ApplyEdits(p, {Move(2, 21)})[1], (ReviewItem{kA, 10, 20}));
}

TEST(ApplyEditsTest, RefusesEditsThatDoNotApply) {
  const auto p = Truth();
  const auto message = [&](const std::vector<SegmentationEdit>& edits) {
    try {
      ApplyEdits(p, edits);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message({Relabel(5, kG)}),
              HasSubstr("segmentation edit 1 (relabel 6 grip): expected a BO from 1 to 5"));
  EXPECT_THAT(message({Relabel(1, kG), Relabel(1, kD)}),
              HasSubstr("edit 2 (relabel 2 depart): BO 2 is already relabelled by edit 1"));
  EXPECT_THAT(message({Delete(2), Move(2, 19)}), HasSubstr("edit 2 (move 3 19): BO 3 is deleted"));
  EXPECT_THAT(message({Insert(1, kG, 8, 7)}),
              HasSubstr("expected a span 0 <= FIRST <= LAST; got [8, 7]"));
  EXPECT_THAT(message({Move(2, 9)}), HasSubstr("leave BO 2 of the result (approach) empty"));
  EXPECT_THAT(message({Insert(1, kG, 5, 12), Move(1, 11)}),
              HasSubstr("BO 3 of the result (approach, [11, 19]) overlaps BO 2 ([5, 12])"));
  EXPECT_THAT(message({Move(1, 0)}), HasSubstr("leave BO 1 of the result (transfer) empty"));
  EXPECT_THAT(message({Move(6, 3)}), HasSubstr("expected a boundary"));
  EXPECT_THAT(message({Move(1, 11), Move(1, 12)}), HasSubstr("already moved by edit 1"));
}

TEST(ReviewTest, ToleranceInSamples) {
  EXPECT_EQ(ToleranceSamples(0.3, 10.0), 3);
  EXPECT_EQ(ToleranceSamples(0.25, 10.0), 2);
  EXPECT_EQ(ToleranceSamples(0.3, 0.0), 0);  // unknown rate: exact boundaries
  EXPECT_EQ(ToleranceSamples(0.0, 10.0), 0);
}

TEST(ReviewTest, TimeByTheKeystrokeLevelModel) {
  const ReviewCost cost;
  EditCounts e{};
  e[static_cast<int>(EditKind::kRelabel)] = 2;
  e[static_cast<int>(EditKind::kMove)] = 1;
  // 4 BOs checked, two relabels, one move; the KLM operators: M 1.35, P 1.1, B 0.1
  const double m = 1.35, p = 1.1, b = 0.1;
  EXPECT_NEAR(ReviewTimeSeconds(cost, 4, e),
              4 * m + 2 * (m + p + 2 * b + p + 2 * b) + (m + p + b + p + b), 1e-12);
  EXPECT_NEAR(cost.insert_s, m + p + b + p + b + p + 2 * b, 1e-12);
  EXPECT_NEAR(cost.delete_s, m + p + 2 * b + 0.28, 1e-12);
}

TEST(ReviewEditsTest, FormatsAsAPersonReadsThem) {
  EXPECT_EQ(FormatEdit(Relabel(2, kG), 5), "relabel 3 grip");
  EXPECT_EQ(FormatEdit(Delete(0), 5), "delete 1");
  EXPECT_EQ(FormatEdit(Insert(5, kT, 51, 60), 5), "insert 6 transfer 51 60");
  EXPECT_EQ(FormatEdit(Move(3, 22), 5), "move 4 22");
  EXPECT_EQ(FormatEdit(Move(5, 49), 5), "move end 49");
}

// cross-check against a count made independently of the alignment: with only kinds changed, or
// only boundaries shifted (BOs long enough that no shift reorders them), the fewest edits are the
// changed kinds, or the boundaries shifted beyond the tolerance (with both: at most their sum);
// and a perfect review of the reviewed sequence finds nothing
TEST(ReviewEditsTest, RandomRelabelsAndShiftsCostExactlyTheirCount) {
  std::uint64_t seed = 20261218;
  if (const char* s = std::getenv("RPD_TEST_SEED")) seed = std::strtoull(s, nullptr, 10);
  std::cout << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  const int tol = 3;
  for (int round = 0; round < 200; ++round) {
    const int n = 1 + static_cast<int>(rng() % 40);
    std::vector<ReviewItem> truth, p;
    int start = 0;
    for (int i = 0; i < n; ++i) {
      const int len = 10 + static_cast<int>(rng() % 10);
      truth.push_back({static_cast<BoKind>(rng() % 5), start, start + len - 1});
      start += len;
    }
    p = truth;
    // shifts only, relabels only, or both
    const int mode = round % 3;
    int expected = 0;
    for (int b = 0; b <= n && mode != 1; ++b) {
      // -4..4 (the first sample not before 0): beyond the tolerance of 3 counts, except at the
      // start and an early end (the samples before the first BO and after the last are
      // standstills: never a correction)
      const int shift = b == 0 ? static_cast<int>(rng() % 5) : static_cast<int>(rng() % 9) - 4;
      if (b < n) {
        p[b].first += shift;
        if (b > 0) p[b - 1].last = p[b].first - 1;
      } else {
        p[n - 1].last += shift;
      }
      expected += b > 0 && (b < n ? std::abs(shift) > tol : shift > tol);
    }
    for (auto& item : p) {
      if (mode != 0 && rng() % 4 == 0) {
        item.kind = static_cast<BoKind>((static_cast<int>(item.kind) + 1 + rng() % 4) % 5);
        ++expected;
      }
    }
    const auto edits = ReviewEdits(p, truth, tol);
    // both: a BO wrong in kind and in both boundaries is cheaper deleted and inserted anew
    if (mode == 2) {
      ASSERT_LE(static_cast<int>(edits.size()), expected) << "seed " << seed << " round " << round;
    } else {
      ASSERT_EQ(static_cast<int>(edits.size()), expected) << "seed " << seed << " round " << round;
    }
    EXPECT_TRUE(ReviewEdits(ApplyEdits(p, edits), truth, tol).empty());
  }
}

// insertions and deletions: the review's result always passes a second review, and never costs
// more than rebuilding (delete every BO, insert the truth)
TEST(ReviewEditsTest, RandomSequencesAreRepairedWithinTheTrivialBound) {
  std::uint64_t seed = 77;
  if (const char* s = std::getenv("RPD_TEST_SEED")) seed = std::strtoull(s, nullptr, 10);
  std::cout << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  const auto random_sequence = [&](int n, int span) {
    std::vector<ReviewItem> s;
    int start = static_cast<int>(rng() % 3);
    for (int i = 0; i < n; ++i) {
      const int len = 1 + static_cast<int>(rng() % span);
      s.push_back({static_cast<BoKind>(rng() % 5), start, start + len - 1});
      start += len + static_cast<int>(rng() % 2);  // sometimes a gap
    }
    return s;
  };
  for (int round = 0; round < 300; ++round) {
    const auto truth = random_sequence(1 + static_cast<int>(rng() % 30), 12);
    const auto p = random_sequence(static_cast<int>(rng() % 30), 12);
    const int tol = static_cast<int>(rng() % 4);
    const auto edits = ReviewEdits(p, truth, tol);
    ASSERT_LE(edits.size(), p.size() + truth.size()) << "seed " << seed << " round " << round;
    const auto fixed = ApplyEdits(p, edits);
    EXPECT_TRUE(ReviewEdits(fixed, truth, tol).empty()) << "seed " << seed << " round " << round;
    EXPECT_EQ(fixed.size(), truth.size());
  }
}

// the fast path (a band, then a widened band pruned by the first run's cost) gives edit for edit
// what the whole unpruned table gives, on proposals with enough insertions and deletions to widen
// the band (up to ~40 % of the BOs wrong)
TEST(ReviewEditsTest, BandAndPruningGiveWhatTheWholeTableGives) {
  std::uint64_t seed = 4242;
  if (const char* s = std::getenv("RPD_TEST_SEED")) seed = std::strtoull(s, nullptr, 10);
  std::cout << "seed " << seed << "\n";
  std::mt19937_64 rng(seed);
  const auto format = [](const std::vector<SegmentationEdit>& edits, int n) {
    std::string out;
    for (const auto& e : edits) out += FormatEdit(e, n) + "; ";
    return out;
  };
  int widened = 0;
  for (int round = 0; round < 200; ++round) {
    const int n = 5 + static_cast<int>(rng() % 120);
    const int wrong = static_cast<int>(rng() % 40);  // percent of BOs made wrong
    std::vector<ReviewItem> truth, p;
    int start = static_cast<int>(rng() % 3);
    for (int i = 0; i < n; ++i) {
      const int len = 3 + static_cast<int>(rng() % 15);
      truth.push_back({static_cast<BoKind>(rng() % 5), start, start + len - 1});
      start += len + (rng() % 4 == 0 ? 1 + static_cast<int>(rng() % 3) : 0);
    }
    for (int i = 0; i < n; ++i) {
      ReviewItem item = truth[i];
      if (static_cast<int>(rng() % 100) >= wrong) {
        p.push_back(item);
        continue;
      }
      switch (rng() % 4) {
        case 0:  // relabel
          item.kind = static_cast<BoKind>((static_cast<int>(item.kind) + 1 + rng() % 4) % 5);
          break;
        case 1:  // shifted start
          if (!p.empty() && item.last - item.first > 6) {
            item.first += 2 + static_cast<int>(rng() % 4);
            p.back().last = std::min(p.back().last, item.first - 1);
          }
          break;
        case 2:  // missing: merged into the one before
          if (!p.empty()) {
            p.back().last = item.last;
            continue;
          }
          break;
        default:  // extra: split off its end
          if (item.last - item.first >= 3) {
            const ReviewItem extra{static_cast<BoKind>(rng() % 5), item.last - 1, item.last};
            item.last -= 2;
            p.push_back(item);
            p.push_back(extra);
            continue;
          }
      }
      p.push_back(item);
    }
    const int tol = static_cast<int>(rng() % 4);
    const auto fast = ReviewEdits(p, truth, tol);
    const auto full = internal::ReviewEditsFullTable(p, truth, tol);
    const int np = static_cast<int>(p.size());
    ASSERT_EQ(format(fast, np), format(full, np))
        << "seed " << seed << " round " << round << " n " << n << " wrong " << wrong;
    if (static_cast<int>(fast.size()) > std::abs(np - n) + 16) ++widened;
  }
  EXPECT_GT(widened, 20) << "seed " << seed << ": too few cases widened the band";
}

}  // namespace
}  // namespace rpd::dialog
