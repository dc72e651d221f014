#include "framework/analysis/segmenter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "framework/analysis/evaluation.h"
#include "framework/analysis/synthetic_traces.h"
#include "framework/core/error.h"
#include "framework/core/random.h"
#include "tests/analysis/test_seed.h"

namespace rpd::analysis {
namespace {

using ::testing::HasSubstr;
using trace::BoKind;

std::vector<NamedTrace> Synthetic(int count, std::uint64_t seed) {
  std::vector<NamedTrace> out;
  for (int i = 0; i < count; ++i) {
    out.push_back({"synthetic_" + std::to_string(i),
                   GenerateSyntheticTrace({}, core::DeriveSeed(seed, "test", std::to_string(i)))});
  }
  return out;
}

double FrameAccuracy(const SegmenterModel& model, const std::vector<NamedTrace>& traces) {
  return ComputeMetrics(EvaluateSegmenter(model, traces).counts).frame_accuracy;
}

// a bank trained briefly (a fiftieth of Table 1's epochs) on 6 synthetic traces, shared by tests
const SegmenterModel& ShortBank() {
  static const SegmenterModel model = [] {
    SegmenterConfig c;
    c.kind = "tdnn";
    c.epochs_scale = 0.05;
    return TrainSegmenter(c, FilterAll(Synthetic(6, 100), c.filter));
  }();
  return model;
}

std::string ModelErrorOf(const std::string& text) {
  try {
    ParseSegmenterModel(text, "m.json");
  } catch (const rpd::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(SegmenterTest, RegistryListsEveryKindWithOptions) {
  std::vector<std::string> names;
  for (const SegmenterInfo& info : SegmenterRegistry()) names.push_back(info.name);
  EXPECT_THAT(names, ::testing::ElementsAre("tdnn", "tdnn_viterbi", "tdnn_multiclass", "foa",
                                            "rules", "ground_truth"));
  const std::string list = FormatSegmenterList();
  EXPECT_THAT(list, HasSubstr("tdnn (trained): the seed's bank"));
  EXPECT_THAT(list, HasSubstr("    vicinity_m (number, default 0.0762, in [0.0001, 10]): foa:"));
  EXPECT_THAT(list, HasSubstr("    filter.zero_threshold_m (number, default 0.002"));
}

TEST(SegmenterTest, BankHasTableOneShapes) {
  EXPECT_EQ(BankShape(BoKind::kTransfer), (TdnnShape{10, 9, 1, TdnnOutput::kSigmoid}));
  EXPECT_EQ(BankShape(BoKind::kApproach), (TdnnShape{15, 10, 1, TdnnOutput::kSigmoid}));
  EXPECT_EQ(BankShape(BoKind::kDepart), (TdnnShape{15, 10, 1, TdnnOutput::kSigmoid}));
  EXPECT_EQ(BankShape(BoKind::kGrip), (TdnnShape{8, 8, 1, TdnnOutput::kSigmoid}));
  EXPECT_EQ(BankShape(BoKind::kUngrip), (TdnnShape{8, 8, 1, TdnnOutput::kSigmoid}));
  EXPECT_EQ(BankEpochs(BoKind::kTransfer), 10000);
  EXPECT_EQ(BankEpochs(BoKind::kApproach), 12000);
  EXPECT_EQ(BankEpochs(BoKind::kDepart), 12000);
  EXPECT_EQ(BankEpochs(BoKind::kGrip), 10000);
  EXPECT_EQ(BankEpochs(BoKind::kUngrip), 10000);
}

TEST(SegmenterTest, ShortTrainedBankSegmentsHeldOutTraces) {
  const std::vector<NamedTrace> test = Synthetic(6, 200);
  EXPECT_GT(FrameAccuracy(ShortBank(), test), 0.8);
  SegmenterModel viterbi = ShortBank();
  viterbi.config.kind = "tdnn_viterbi";
  EXPECT_GT(FrameAccuracy(viterbi, test), 0.8);
}

TEST(SegmenterTest, SaveLoadRoundTripGivesTheSameActivations) {
  const SegmenterModel& model = ShortBank();
  const SegmenterModel back = ParseSegmenterModel(FormatSegmenterModel(model), "m.json");
  EXPECT_EQ(back.config.kind, "tdnn");
  EXPECT_EQ(back.config.epochs_scale, 0.05);
  const FilteredTrace f = FilterTrace(GenerateSyntheticTrace({}, 7), model.config.filter);
  const FeatureMatrix features = ComputeFeatures(f);
  EXPECT_EQ(ComputeActivations(back, features), ComputeActivations(model, features));
  EXPECT_EQ(FormatSegmenterModel(back), FormatSegmenterModel(model));
}

TEST(SegmenterTest, CorruptOrMismatchedModelFilesAreClearErrors) {
  EXPECT_THAT(ModelErrorOf("{\"format\": "),
              HasSubstr("m.json: not a segmenter model (invalid JSON"));
  EXPECT_THAT(ModelErrorOf("[1e999]"), HasSubstr("m.json: not a segmenter model (invalid JSON"));
  EXPECT_EQ(ModelErrorOf(R"({"format": "rpd-trace"})"),
            "m.json: not a segmenter model: field 'format' is not \"rpd-segmenter-model\"");
  nlohmann::json j = nlohmann::json::parse(FormatSegmenterModel(ShortBank()));
  {
    nlohmann::json k = j;
    k["format_version"] = 7;
    EXPECT_EQ(ModelErrorOf(k.dump()),
              "m.json: unsupported model format_version 7; this build reads 1");
  }
  {
    nlohmann::json k = j;
    k["nets"].erase(4);
    EXPECT_EQ(ModelErrorOf(k.dump()), "m.json: segmenter 'tdnn' needs 5 nets; the file has 4");
  }
  {
    nlohmann::json k = j;
    k["nets"][1]["w1"].erase(0);
    EXPECT_EQ(ModelErrorOf(k.dump()),
              "m.json: nets[1]: field 'w1': expected 750 numbers (10 x 75); got 749 values");
  }
  {
    nlohmann::json k = j;
    k["nets"][0]["hidden"] = 12;
    EXPECT_EQ(ModelErrorOf(k.dump()),
              "m.json: nets[0]: net 'transfer' has delays 10, hidden 12, outputs 1; the bank "
              "(Table 1) needs delays 10, hidden 9, outputs 1");
  }
  {
    nlohmann::json k = j;
    k["scaling"]["mean"] = {1, 2};
    EXPECT_THAT(ModelErrorOf(k.dump()),
                HasSubstr("m.json: scaling: field 'mean': expected 5 numbers; got [1,2]"));
  }
  {
    nlohmann::json k = j;
    k["nets"][2]["b2"][0] = "x";
    EXPECT_EQ(ModelErrorOf(k.dump()),
              "m.json: nets[2]: field 'b2'[0]: expected a number; got \"x\"");
  }
  {
    // finite as a double, infinite as the float weight (fuzz finding: it was written back as
    // null, a model that did not read again)
    nlohmann::json k = j;
    k["nets"][1]["w1"][301] = 7.473266124725e+40;
    EXPECT_EQ(ModelErrorOf(k.dump()),
              "m.json: nets[1]: field 'w1'[301]: expected a float weight (|w| <= 3.40282e+38); "
              "got 7.47327e+40");
  }
  {
    nlohmann::json k = j;
    k.erase("scaling");
    EXPECT_EQ(ModelErrorOf(k.dump()), "m.json: missing field 'scaling'");
  }
  {
    nlohmann::json k = j;
    k["config"] = "kind: tdn\n";
    EXPECT_THAT(ModelErrorOf(k.dump()), HasSubstr("kind: expected one of"));
  }
  EXPECT_THROW(LoadSegmenterModel("/nonexistent/model.json"), IoError);
}

TEST(SegmenterTest, GroundTruthIsExactAndNeedsLabels) {
  SegmenterConfig c;
  c.kind = "ground_truth";
  const SegmenterModel model = TrainSegmenter(c, {});
  EXPECT_TRUE(model.nets.empty());
  EXPECT_DOUBLE_EQ(FrameAccuracy(model, Synthetic(3, 300)), 1.0);
  trace::Trace unlabeled = GenerateSyntheticTrace({}, 1);
  for (trace::TraceSample& s : unlabeled.samples) s.label.reset();
  const SegmentationResult r = Segment(model, FilterTrace(unlabeled));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "the trace has no ground-truth labels");
}

TEST(SegmenterTest, HeuristicVariantsSegmentSyntheticTraces) {
  const std::vector<NamedTrace> test = Synthetic(6, 400);
  SegmenterConfig c;
  c.kind = "rules";
  EXPECT_GT(FrameAccuracy(TrainSegmenter(c, {}), test), 0.7);
  c.kind = "foa";
  const SegmenterModel foa = TrainSegmenter(c, {});
  EXPECT_GT(FrameAccuracy(foa, test), 0.6);
  const SegmentationResult r = Segment(foa, FilterTrace(test[0].trace), {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, "foa needs the object positions of the initial world");
}

TEST(SegmenterTest, FoaLabelsVicinities) {
  // down onto an object at the origin, grip, up, then away
  FilteredTrace f;
  const double z[] = {0.2, 0.06, 0.03, 0.0, 0.0, 0.03, 0.06, 0.2};
  for (int i = 0; i < 8; ++i) {
    FilteredVector v;
    v.sample = i;
    v.p_WT = Eigen::Vector3d(i == 7 ? 0.3 : 0.0, 0, z[i]);
    v.grip_event = i == 4 ? 1 : 0;
    f.vectors.push_back(v);
  }
  EXPECT_THAT(FoaLabels(f, {Eigen::Vector3d::Zero()}, 0.0762),
              ::testing::ElementsAre(BoKind::kTransfer, BoKind::kApproach, BoKind::kApproach,
                                     BoKind::kApproach, BoKind::kGrip, BoKind::kDepart,
                                     BoKind::kDepart, BoKind::kTransfer));
}

TEST(SegmenterTest, MulticlassAndLbfgsTrain) {
  const std::vector<NamedTrace> train = Synthetic(4, 500);
  SegmenterConfig c;
  c.kind = "tdnn_multiclass";
  c.epochs_scale = 0.05;
  const SegmenterModel multi = TrainSegmenter(c, FilterAll(train, c.filter));
  ASSERT_EQ(multi.nets.size(), 1u);
  EXPECT_EQ(multi.nets[0].shape(), (TdnnShape{15, 16, 5, TdnnOutput::kSoftmax}));
  EXPECT_GT(FrameAccuracy(multi, Synthetic(4, 600)), 0.7);
  const SegmenterModel back = ParseSegmenterModel(FormatSegmenterModel(multi), "m.json");
  EXPECT_EQ(back.nets[0].params().w1, multi.nets[0].params().w1);

  c.kind = "tdnn";
  c.optimizer = "lbfgs";
  c.epochs_scale = 0.01;
  long last_done = 0, last_total = 0;
  const SegmenterModel lbfgs = TrainSegmenter(c, FilterAll(train, c.filter), [&](long d, long t) {
    last_done = d;
    last_total = t;
  });
  EXPECT_EQ(last_total, 100 + 120 + 120 + 100 + 100);
  EXPECT_EQ(last_done, last_total);
  EXPECT_GT(FrameAccuracy(lbfgs, Synthetic(4, 600)), 0.7);
}

// window: causal: the nets see the frame and its past only (the seed's delayed inputs), kept in
// the model file; changing a later frame leaves every earlier activation as it was
TEST(SegmenterTest, CausalWindowSeesOnlyThePast) {
  const std::vector<NamedTrace> train = Synthetic(4, 700);
  SegmenterConfig c;
  c.kind = "tdnn_multiclass";
  c.window = "causal";
  c.epochs_scale = 0.02;
  const SegmenterModel model = TrainSegmenter(c, FilterAll(train, c.filter));
  ASSERT_EQ(model.nets.size(), 1u);
  EXPECT_EQ(model.nets[0].shape().window, TdnnWindow::kCausal);
  const SegmenterModel back = ParseSegmenterModel(FormatSegmenterModel(model), "m.json");
  EXPECT_EQ(back.config.window, "causal");
  EXPECT_EQ(back.nets[0].shape().window, TdnnWindow::kCausal);

  const FilteredTrace f = FilterTrace(GenerateSyntheticTrace({}, 8), c.filter);
  FeatureMatrix features = ComputeFeatures(f);
  ASSERT_GT(features.rows(), 40);
  const Eigen::MatrixXd a = ComputeActivations(model, features);
  const Eigen::Index t = 30;
  features.row(t + 1).setConstant(0.05);
  const Eigen::MatrixXd changed = ComputeActivations(model, features);
  EXPECT_EQ(changed.topRows(t + 1), a.topRows(t + 1));
  EXPECT_NE(changed.row(t + 1), a.row(t + 1));
  // a centred model looks ahead: the same change reaches back delays / 2 frames
  c.window = "centred";
  const SegmenterModel centred = TrainSegmenter(c, FilterAll(train, c.filter));
  features = ComputeFeatures(f);
  const Eigen::MatrixXd ac = ComputeActivations(centred, features);
  features.row(t + 1).setConstant(0.05);
  EXPECT_NE(ComputeActivations(centred, features).row(t), ac.row(t));
  EXPECT_THAT(FormatSegmenterList(), HasSubstr("    window ("));
}

TEST(SegmenterTest, TrainingNeedsLabels) {
  trace::Trace unlabeled = GenerateSyntheticTrace({}, 1);
  for (trace::TraceSample& s : unlabeled.samples) s.label.reset();
  SegmenterConfig c;
  try {
    TrainSegmenter(c, {FilterTrace(unlabeled)});
    FAIL();
  } catch (const DataError& e) {
    EXPECT_STREQ(e.what(), "training trace 0 has no ground-truth labels");
  }
}

TEST(SegmenterTest, ConfigRoundTripsThroughYaml) {
  SegmenterConfig c;
  c.kind = "foa";
  c.vicinity_m = 0.05;
  c.filter.smooth_lambda = 3.0;
  const SegmenterConfig back = core::LoadYamlString<SegmenterConfig>(core::SaveYamlString(c));
  EXPECT_EQ(back.kind, "foa");
  EXPECT_EQ(back.vicinity_m, 0.05);
  EXPECT_EQ(back.filter.smooth_lambda, 3.0);
  EXPECT_THROW(core::LoadYamlString<SegmenterConfig>("kind: tdnn\nmin_run: 0\n"), ConfigError);
}

}  // namespace
}  // namespace rpd::analysis
