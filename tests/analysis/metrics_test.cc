#include "framework/analysis/metrics.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rpd::analysis {
namespace {

using trace::BoKind;
constexpr BoKind T = BoKind::kTransfer, A = BoKind::kApproach, D = BoKind::kDepart,
                 G = BoKind::kGrip, U = BoKind::kUngrip;

std::vector<int> Samples(int n, int step = 1) {
  std::vector<int> s;
  for (int i = 0; i < n; ++i) s.push_back(i * step);
  return s;
}

TEST(MetricsTest, PerfectPredictionScoresFull) {
  const std::vector<BoKind> truth = {T, T, A, G, D, D};
  const SegmentationMetrics m = ComputeMetrics(CountSegmentation(truth, truth, Samples(6)));
  EXPECT_DOUBLE_EQ(m.frame_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(m.edit_score, 100.0);
  for (double f : m.f1) EXPECT_DOUBLE_EQ(f, 1.0);
  EXPECT_DOUBLE_EQ(m.exact_match, 1.0);
  EXPECT_DOUBLE_EQ(m.boundary_error, 0.0);
  EXPECT_TRUE(std::isnan(m.frame_accuracy_per_bo[trace::BoIndex(U)]));
}

// truth     T T T T A A G D D D   segments T[0,3] A[4,5] G[6] D[7,9]
// predicted T T A A A A G G D D   segments T[0,1] A[2,5] G[6,7] D[8,9]
TEST(MetricsTest, HandComputedExample) {
  const std::vector<BoKind> truth = {T, T, T, T, A, A, G, D, D, D};
  const std::vector<BoKind> pred = {T, T, A, A, A, A, G, G, D, D};
  // raw samples 0, 2, 4, ...
  const SegmentationCounts c = CountSegmentation(pred, truth, Samples(10, 2));
  const SegmentationMetrics m = ComputeMetrics(c);
  // frames: wrong at 2, 3, 7 -> 7/10
  EXPECT_DOUBLE_EQ(m.frame_accuracy, 0.7);
  EXPECT_DOUBLE_EQ(m.frame_accuracy_per_bo[trace::BoIndex(T)], 0.5);
  EXPECT_DOUBLE_EQ(m.frame_accuracy_per_bo[trace::BoIndex(A)], 1.0);
  EXPECT_DOUBLE_EQ(m.frame_accuracy_per_bo[trace::BoIndex(D)], 2.0 / 3.0);
  // same BO sequence
  EXPECT_DOUBLE_EQ(m.edit_score, 100.0);
  EXPECT_DOUBLE_EQ(m.exact_match, 1.0);
  // IoU: T 2/4 = 0.5, A 2/4 = 0.5, G 1/2 = 0.5, D 2/3: all >= 0.5 -> F1 = 1 at every threshold
  EXPECT_DOUBLE_EQ(m.f1[2], 1.0);
  // boundaries (raw samples): true 8, 12, 14; predicted 4, 12, 16 -> errors 4, 0, 2 -> mean 2
  EXPECT_DOUBLE_EQ(m.boundary_error, 2.0);
  EXPECT_DOUBLE_EQ(m.boundary_error_per_bo[trace::BoIndex(A)], 4.0);
  EXPECT_DOUBLE_EQ(m.boundary_error_per_bo[trace::BoIndex(D)], 2.0);
}

// truth     T T T T T T A A G G   segments T[0,5] A[6,7] G[8,9]
// predicted T T A T T T A A U U   segments T[0,1] A[2] T[3,5] A[6,7] U[8,9]
TEST(MetricsTest, SpuriousSegmentsLowerEditAndF1) {
  const std::vector<BoKind> truth = {T, T, T, T, T, T, A, A, G, G};
  const std::vector<BoKind> pred = {T, T, A, T, T, T, A, A, U, U};
  const SegmentationMetrics m = ComputeMetrics(CountSegmentation(pred, truth, Samples(10)));
  EXPECT_DOUBLE_EQ(m.frame_accuracy, 0.7);
  // predicted T A T A U vs true T A G: distance 3 (substitute G by T, insert A, insert U... ):
  // Levenshtein(TATAU, TAG) = 3 -> 100 * (1 - 3/5) = 40
  EXPECT_EQ(EditDistance({T, A, T, A, U}, {T, A, G}), 3);
  EXPECT_DOUBLE_EQ(m.edit_score, 40.0);
  EXPECT_DOUBLE_EQ(m.exact_match, 0.0);
  // F1@50: T[0,1] vs T[0,5] IoU 2/6 < 0.5: FP; A[2] vs A[6,7]: 0: FP; T[3,5] vs T[0,5] 0.5: TP;
  // A[6,7]: TP; U: FP. TP 2, FP 3, FN 1 (G) -> F1 = 4 / (4 + 3 + 1) = 0.5
  EXPECT_DOUBLE_EQ(m.f1[2], 0.5);
  // F1@10: T[0,1] IoU 1/3 >= 0.1: TP (first match of T); T[3,5] has no unmatched T left: FP;
  // A[2]: FP; A[6,7]: TP; U: FP -> TP 2, FP 3, FN 1 -> 0.5
  EXPECT_DOUBLE_EQ(m.f1[0], 0.5);
  // true boundaries 6, 8; predicted 2, 3, 6, 8 -> 0
  EXPECT_DOUBLE_EQ(m.boundary_error, 0.0);
}

TEST(MetricsTest, CountsPoolOverTraces) {
  SegmentationCounts total;
  const std::vector<BoKind> truth = {T, A, G, D};
  total.Add(CountSegmentation(truth, truth, Samples(4)));
  total.Add(CountSegmentation({T, T, T, T}, truth, Samples(4)));
  const SegmentationMetrics m = ComputeMetrics(total);
  EXPECT_EQ(m.traces, 2);
  EXPECT_DOUBLE_EQ(m.frame_accuracy, 5.0 / 8.0);
  EXPECT_DOUBLE_EQ(m.exact_match, 0.5);
  // second trace: edit 100 * (1 - 3/4) = 25 -> mean (100 + 25) / 2
  EXPECT_DOUBLE_EQ(m.edit_score, 62.5);
  // second trace has no predicted boundary: distances of 1, 2, 3 to the nearer end: 1, 1, 0
  EXPECT_DOUBLE_EQ(m.boundary_error, 2.0 / 6.0);
}

TEST(MetricsTest, TableFormats) {
  const std::vector<BoKind> truth = {T, A, G, D};
  const SegmentationMetrics m = ComputeMetrics(CountSegmentation(truth, truth, Samples(4)));
  const std::string table = FormatMetricsTable({{"tdnn", m}});
  EXPECT_THAT(table, ::testing::HasSubstr("| tdnn | 1 | 100.0 | 100.0 | 100.0 | 100.0 | 100.0 | "
                                          "100.0 | 0.00 |"));
  EXPECT_THAT(FormatPerBoTable(m),
              ::testing::HasSubstr("| ungrip | n/a | n/a | n/a | n/a | n/a |"));
}

}  // namespace
}  // namespace rpd::analysis
