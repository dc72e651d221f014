// The trained-model cache (framework/experiment/model_cache.h): the same data and config give the
// same model without training again; changed data or config train anew.

#include "framework/experiment/model_cache.h"

#include <filesystem>
#include <string>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/analysis/synthetic_traces.h"
#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/trace/reviewed.h"

namespace rpd::experiment {
namespace {

using ::testing::HasSubstr;

std::string FreshDir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("rpd_model_cache_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

std::vector<trace::Trace> Training(std::uint64_t seed) {
  return {analysis::GenerateSyntheticTrace({}, seed),
          analysis::GenerateSyntheticTrace({}, seed + 1)};
}

analysis::SegmenterConfig ShortTdnn() {
  analysis::SegmenterConfig c;
  c.kind = "tdnn_multiclass";
  c.epochs_scale = 0.002;
  return c;
}

struct CountingTrainer {
  int calls = 0;
  analysis::SegmenterModel operator()(const analysis::SegmenterConfig& c,
                                      const std::vector<analysis::FilteredTrace>& t) {
    ++calls;
    return analysis::TrainSegmenter(c, t);
  }
};

TEST(ModelCacheTest, TheKeyFollowsDataAndConfig) {
  const auto data = Training(1);
  const auto config = ShortTdnn();
  EXPECT_EQ(ModelCacheKey(config, data), ModelCacheKey(config, Training(1)));
  auto changed = data;
  changed[1].samples[5].p_WT.x() += 1e-9;
  EXPECT_NE(ModelCacheKey(config, changed), ModelCacheKey(config, data));
  auto labels = data;
  labels[0].samples[0].label = trace::BoKind::kGrip;
  EXPECT_NE(ModelCacheKey(config, labels), ModelCacheKey(config, data));
  EXPECT_NE(ModelCacheKey(config, {data[1], data[0]}), ModelCacheKey(config, data));
  auto other = config;
  other.seed = 2;
  EXPECT_NE(ModelCacheKey(other, data), ModelCacheKey(config, data));
  EXPECT_THAT(ModelCachePath("m", config, 0xabc),
              ::testing::EndsWith("tdnn_multiclass-0000000000000abc.json"));
}

// a reviewed demonstration trains with the review's labels (trace::LabelTraceFromBos): the key
// follows them, so models of different reviews are different files
TEST(ModelCacheTest, TheKeyFollowsReviewedLabels) {
  const auto data = Training(11);
  const auto config = ShortTdnn();
  trace::BoSequence review;
  review.source = trace::kReviewSource;
  const auto& samples = data[1].samples;
  const int n = static_cast<int>(samples.size());
  for (const auto& [kind, first, last] : {std::tuple{trace::BoKind::kTransfer, 0, n / 2},
                                          std::tuple{trace::BoKind::kApproach, n / 2 + 1, n - 1}}) {
    trace::DemoBo bo;
    bo.kind = kind;
    bo.first_sample = first;
    bo.last_sample = last;
    bo.p_end_W = samples[last].p_WT;
    review.bos.push_back(bo);
  }
  const std::vector<trace::Trace> reviewed = {data[0], trace::LabelTraceFromBos(data[1], review)};
  EXPECT_NE(ModelCacheKey(config, reviewed), ModelCacheKey(config, data));
  EXPECT_EQ(ModelCacheKey(config, reviewed),
            ModelCacheKey(config, {data[0], trace::LabelTraceFromBos(data[1], review)}));
  auto other = review;
  other.bos[1].kind = trace::BoKind::kDepart;  // another review of the same demonstration
  EXPECT_NE(ModelCacheKey(config, {data[0], trace::LabelTraceFromBos(data[1], other)}),
            ModelCacheKey(config, reviewed));
}

TEST(ModelCacheTest, SameDataSameModelChangedDataOrConfigRetrains) {
  const std::string dir = FreshDir("retrain");
  CountingTrainer trainer;
  const auto train = [&](const analysis::SegmenterConfig& c,
                         const std::vector<analysis::FilteredTrace>& t) { return trainer(c, t); };
  const auto data = Training(3);
  const auto config = ShortTdnn();
  const analysis::SegmenterModel first = LoadOrTrainModel(dir, config, data, train);
  EXPECT_EQ(trainer.calls, 1);
  EXPECT_TRUE(std::filesystem::exists(ModelCachePath(dir, config, ModelCacheKey(config, data))));
  // the same data and config (a later trial, another cell, a resumed run): read, not trained
  const analysis::SegmenterModel again = LoadOrTrainModel(dir, config, Training(3), train);
  EXPECT_EQ(trainer.calls, 1);
  EXPECT_EQ(analysis::FormatSegmenterModel(again), analysis::FormatSegmenterModel(first));
  // changed data, changed config: trained
  LoadOrTrainModel(dir, config, Training(5), train);
  EXPECT_EQ(trainer.calls, 2);
  auto other = config;
  other.window = "causal";
  LoadOrTrainModel(dir, other, data, train);
  EXPECT_EQ(trainer.calls, 3);
  // and the first is still there
  LoadOrTrainModel(dir, config, data, train);
  EXPECT_EQ(trainer.calls, 3);
  // no folder: no cache
  LoadOrTrainModel("", config, data, train);
  LoadOrTrainModel("", config, data, train);
  EXPECT_EQ(trainer.calls, 5);
}

TEST(ModelCacheTest, ACorruptCachedModelIsAnErrorNamingTheFile) {
  const std::string dir = FreshDir("corrupt");
  const auto data = Training(7);
  const auto config = ShortTdnn();
  const std::string path = ModelCachePath(dir, config, ModelCacheKey(config, data));
  std::filesystem::create_directories(dir);
  core::WriteFileAtomically(path, "{\"format\": 1");
  EXPECT_THAT([&] { LoadOrTrainModel(dir, config, data); },
              ::testing::ThrowsMessage<ParseError>(HasSubstr(path)));
}

}  // namespace
}  // namespace rpd::experiment
