// Full YAML round trips of the analysis configs: every field set to a non-default value.

#include <gtest/gtest.h>

#include "framework/analysis/filter.h"
#include "framework/analysis/segmenter.h"
#include "tests/core/config_round_trip.h"

namespace rpd::analysis {
namespace {

FilterOptions NonDefaultFilter() {
  FilterOptions f;
  f.zero_threshold_m = 0.0031;
  f.redundant_angle_rad = 1.0 / 3.0;  // not a short decimal
  f.max_step_m = 0.0175;
  f.grip_event_threshold_counts = 12.5;
  f.smooth_lambda = 2.5e4;
  return f;
}

TEST(AnalysisConfigRoundTripTest, FilterOptions) {
  const FilterOptions f = NonDefaultFilter();
  const std::string text = test::ExpectFullRoundTrip(f);
  const FilterOptions back = core::LoadYamlString<FilterOptions>(text);
  EXPECT_EQ(back.zero_threshold_m, f.zero_threshold_m);
  EXPECT_EQ(back.redundant_angle_rad, f.redundant_angle_rad);
  EXPECT_EQ(back.max_step_m, f.max_step_m);
  EXPECT_EQ(back.grip_event_threshold_counts, f.grip_event_threshold_counts);
  EXPECT_EQ(back.smooth_lambda, f.smooth_lambda);
  // absent smoothing is written as no key and read back as absent
  FilterOptions none = f;
  none.smooth_lambda.reset();
  EXPECT_EQ(core::SaveYamlString(none).find("smooth_lambda"), std::string::npos);
  EXPECT_FALSE(core::LoadYamlString<FilterOptions>(core::SaveYamlString(none)).smooth_lambda);
}

TEST(AnalysisConfigRoundTripTest, SegmenterConfig) {
  SegmenterConfig c;
  c.kind = "tdnn_viterbi";
  c.filter = NonDefaultFilter();
  c.epochs_scale = 0.125;
  c.optimizer = "lbfgs";
  c.learning_rate = 0.05;
  c.momentum = 0.5;
  c.seed = 18446744073709551557ULL;  // needs all 64 bits
  c.window = "causal";
  c.hidden = 24;
  c.delays = 7;
  c.epochs = 345;
  c.min_run = 3;
  c.switch_penalty = 1.75;
  c.vicinity_m = 0.1;
  c.vertical_ratio = 0.55;
  const std::string text = test::ExpectFullRoundTrip(c);
  const SegmenterConfig back = core::LoadYamlString<SegmenterConfig>(text);
  EXPECT_EQ(back.kind, c.kind);
  EXPECT_EQ(back.filter.redundant_angle_rad, c.filter.redundant_angle_rad);
  EXPECT_EQ(back.filter.smooth_lambda, c.filter.smooth_lambda);
  EXPECT_EQ(back.optimizer, c.optimizer);
  EXPECT_EQ(back.seed, c.seed);
  EXPECT_EQ(back.hidden, c.hidden);
  EXPECT_EQ(back.delays, c.delays);
  EXPECT_EQ(back.epochs, c.epochs);
  EXPECT_EQ(back.min_run, c.min_run);
  EXPECT_EQ(back.switch_penalty, c.switch_penalty);
  EXPECT_EQ(back.vicinity_m, c.vicinity_m);
  EXPECT_EQ(back.vertical_ratio, c.vertical_ratio);
}

}  // namespace
}  // namespace rpd::analysis
