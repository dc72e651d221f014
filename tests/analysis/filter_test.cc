#include "framework/analysis/filter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/analysis/features.h"
#include "framework/core/error.h"
#include "framework/core/random.h"
#include "tests/analysis/test_seed.h"

namespace rpd::analysis {
namespace {

using trace::BoKind;

trace::TraceSample Sample(double t, double x, double y, double z, double counts, BoKind label) {
  trace::TraceSample s;
  s.t = t;
  s.p_WT = Eigen::Vector3d(x, y, z);
  s.grip_counts = counts;
  s.label = label;
  s.group = 0;
  return s;
}

// hand-made: an approach down 30 mm in 10 mm steps, a standstill of 4 samples during which the
// gripper closes (two event samples), more standstill, a depart up in 10 mm steps
trace::Trace HandMadeTrace() {
  trace::Trace tr;
  tr.form = trace::TraceForm::kMinimal;
  const double x = 0.22, y = 0.223;
  int k = 0;
  auto add = [&](double z, double counts, BoKind label) {
    tr.samples.push_back(Sample(0.1 * k, x, y, z, counts, label));
    ++k;
  };
  add(0.459, 4939, BoKind::kApproach);   // 0
  add(0.449, 4939, BoKind::kApproach);   // 1
  add(0.439, 4939, BoKind::kApproach);   // 2
  add(0.429, 4939, BoKind::kApproach);   // 3
  add(0.4291, 4939, BoKind::kApproach);  // 4 standstill (0.1 mm)
  add(0.4290, 3800, BoKind::kGrip);      // 5 standstill, gripper closing: event
  add(0.4291, 2692, BoKind::kGrip);      // 6 standstill, gripper closing: event
  add(0.4290, 2692, BoKind::kGrip);      // 7 standstill
  add(0.4292, 2695, BoKind::kGrip);      // 8 standstill, encoder noise below the threshold
  add(0.439, 2692, BoKind::kDepart);     // 9
  add(0.449, 2692, BoKind::kDepart);     // 10
  add(0.459, 2692, BoKind::kDepart);     // 11
  return tr;
}

std::vector<int> KeptSamples(const FilteredTrace& f) {
  std::vector<int> out;
  for (const FilteredVector& v : f.vectors) out.push_back(v.sample);
  return out;
}

TEST(FilterTest, DropsStandstillsKeepsGripperEventsAndIndices) {
  FilterOptions o;
  o.max_step_m = 0.005;  // no merging of the 10 mm steps
  const FilteredTrace f = FilterTrace(HandMadeTrace(), o);
  EXPECT_EQ(f.raw_sample_count, 12);
  // 0 is the origin; 4, 7 and 8 are standstills; 5 and 6 carry gripper events inside the
  // standstill
  EXPECT_THAT(KeptSamples(f), ::testing::ElementsAre(1, 2, 3, 5, 6, 9, 10, 11));
  EXPECT_EQ(f.p_origin_W.z(), 0.459);
  EXPECT_EQ(f.vectors[3].grip_event, 1);
  EXPECT_EQ(f.vectors[4].grip_event, 1);
  EXPECT_EQ(f.vectors[2].grip_event, 0);
  EXPECT_EQ(f.vectors[3].label, BoKind::kGrip);
  EXPECT_DOUBLE_EQ(f.vectors[3].t, 0.5);
  EXPECT_DOUBLE_EQ(f.vectors[3].grip_counts, 3800);
}

TEST(FilterTest, MergesRedundantCollinearVectors) {
  FilterOptions o;
  o.max_step_m = 0.025;  // two 10 mm steps merge into one 20 mm step
  const FilteredTrace f = FilterTrace(HandMadeTrace(), o);
  EXPECT_THAT(KeptSamples(f), ::testing::ElementsAre(2, 3, 5, 6, 10, 11));
}

TEST(FilterTest, OpeningIsANegativeEvent) {
  trace::Trace tr = HandMadeTrace();
  for (trace::TraceSample& s : tr.samples) s.grip_counts = 7631 - s.grip_counts;  // mirrored
  const FilteredTrace f = FilterTrace(tr);
  int opening = 0;
  for (const FilteredVector& v : f.vectors) opening += v.grip_event < 0 ? 1 : 0;
  EXPECT_EQ(opening, 2);
}

// a kept vector is never a zero movement: a standing trace has none, and standstills at either
// end of a trace are dropped like any other (the seed keeps only real moves and gripper events)
TEST(FilterTest, KeepsNoZeroMovementAtEitherEnd) {
  trace::Trace tr;
  for (int i = 0; i < 5; ++i) tr.samples.push_back(Sample(i, 0, 0, 0, 100, BoKind::kTransfer));
  EXPECT_TRUE(FilterTrace(tr).vectors.empty());
  EXPECT_TRUE(FilterTrace(trace::Trace{}).vectors.empty());

  FilterOptions o;
  o.max_step_m = 0.005;  // no merging
  trace::Trace ends;
  const auto add = [&](double x) {
    ends.samples.push_back(
        Sample(0.1 * static_cast<double>(ends.samples.size()), x, 0, 0.4, 100, BoKind::kTransfer));
  };
  for (double x : {0.2, 0.2005, 0.2009, 0.21, 0.22, 0.23, 0.2305, 0.231}) add(x);
  // 1 and 2 stand within 2 mm of the origin (sample 0), 6 and 7 within 2 mm of sample 5
  const FilteredTrace f = FilterTrace(ends, o);
  EXPECT_THAT(KeptSamples(f), ::testing::ElementsAre(3, 4, 5));
  EXPECT_EQ(f.p_origin_W.x(), 0.2);
  for (int r = 0; r < ComputeFeatures(f).rows(); ++r) EXPECT_GT(ComputeFeatures(f)(r, 4), 0.002);
  // a last sample that really moved is kept
  add(0.24);
  EXPECT_THAT(KeptSamples(FilterTrace(ends, o)), ::testing::ElementsAre(3, 4, 5, 8));
}

TEST(FilterTest, RejectsInvalidOptions) {
  FilterOptions o;
  o.zero_threshold_m = -1;
  EXPECT_THROW(
      {
        try {
          FilterTrace(HandMadeTrace(), o);
        } catch (const ConfigError& e) {
          EXPECT_STREQ(e.what(), "filter option zero_threshold_m: expected >= 0; got -1");
          throw;
        }
      },
      ConfigError);
  o = FilterOptions{};
  o.smooth_lambda = 0;
  EXPECT_THROW(FilterTrace(HandMadeTrace(), o), ConfigError);
}

TEST(FilterTest, FeaturesAreStepsEventsAndDistances) {
  FilterOptions o;
  o.max_step_m = 0.005;
  const FeatureMatrix f = ComputeFeatures(FilterTrace(HandMadeTrace(), o));
  ASSERT_EQ(f.rows(), 8);
  // row 0: from the origin (sample 0) to sample 1
  EXPECT_NEAR(f(0, 2), -0.010, 1e-12);
  EXPECT_NEAR(f(0, 4), 0.010, 1e-12);
  EXPECT_NEAR(f(1, 2), -0.010, 1e-12);
  EXPECT_EQ(f(3, 3), 1);
  EXPECT_NEAR(f(5, 2), 0.439 - 0.4291, 1e-12);  // from sample 6 to sample 9
}

TEST(FilterTest, CholmodSmootherMatchesDenseSolve) {
  core::RandomGenerator rng(testing::TestSeed(11));
  Eigen::MatrixX3d p(60, 3);
  for (int i = 0; i < 60; ++i) {
    for (int c = 0; c < 3; ++c) p(i, c) = 0.01 * i * (c + 1) + core::Normal(rng, 0, 0.002);
  }
  for (double lambda : {0.5, 10.0, 1000.0}) {
    const Eigen::MatrixX3d sparse = SmoothPositions(p, lambda);
    const Eigen::MatrixX3d dense = SmoothPositionsDense(p, lambda);
    EXPECT_LT((sparse - dense).cwiseAbs().maxCoeff(), 1e-12) << "lambda " << lambda;
  }
  // a straight line is a fixed point (second differences vanish)
  Eigen::MatrixX3d line(20, 3);
  for (int i = 0; i < 20; ++i) line.row(i) << 0.1 * i, -0.2 * i, 0.3;
  EXPECT_LT((SmoothPositions(line, 100.0) - line).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FilterTest, SmoothingReducesNoise) {
  core::RandomGenerator rng(testing::TestSeed(12));
  const int n = 200;
  Eigen::MatrixX3d clean(n, 3), noisy(n, 3);
  for (int i = 0; i < n; ++i) {
    clean.row(i) << std::sin(0.05 * i), std::cos(0.05 * i), 0.001 * i;
    for (int c = 0; c < 3; ++c) noisy(i, c) = clean(i, c) + core::Normal(rng, 0, 0.01);
  }
  const double before = (noisy - clean).norm();
  const double after = (SmoothPositions(noisy, 50.0) - clean).norm();
  EXPECT_LT(after, 0.5 * before);
}

}  // namespace
}  // namespace rpd::analysis
