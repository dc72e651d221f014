// Learning from corrections on a toy case: a segmenter trained on what a review corrected labels
// the corrected frames as the review did, one trained on the uncorrected proposal does not.
//
// The proposal is a poor segmenter's output that never finds an approach (each approach BO is
// called a transfer); the review relabels those BOs (framework/dialog/review.h's relabel edits);
// both sequences label the same training traces through trace::LabelTraceFromBos, the way
// `rpd train --reviewed` and the experiment's corrections.retrain_every do.

#include <cstdio>

#include <gtest/gtest.h>

#include "framework/analysis/evaluation.h"
#include "framework/analysis/segmenter.h"
#include "framework/analysis/synthetic_traces.h"
#include "framework/core/random.h"
#include "framework/trace/reviewed.h"

namespace rpd::analysis {
namespace {

using trace::BoKind;

// the trace's ground truth as a BO sequence: one BO per run of equal labels
trace::BoSequence TruthOf(const trace::Trace& t) {
  trace::BoSequence s;
  s.source = trace::kGroundTruthSource;
  for (int i = 0; i < static_cast<int>(t.samples.size()); ++i) {
    if (s.bos.empty() || s.bos.back().kind != *t.samples[i].label) {
      trace::DemoBo bo;
      bo.kind = *t.samples[i].label;
      bo.first_sample = i;
      s.bos.push_back(bo);
    }
    s.bos.back().last_sample = i;
    s.bos.back().p_end_W = t.samples[i].p_WT;
  }
  return s;
}

// the fraction of the vectors whose true label is `kind` that `model` labels `kind`
double Recall(const SegmenterModel& model, const std::vector<NamedTrace>& traces, BoKind kind) {
  int hit = 0, total = 0;
  for (const auto& t : traces) {
    const FilteredTrace f = FilterTrace(t.trace, model.config.filter);
    const SegmentationResult r = Segment(model, f);
    EXPECT_TRUE(r.ok) << r.reason;
    for (size_t j = 0; j < f.vectors.size(); ++j) {
      if (*f.vectors[j].label != kind) continue;
      ++total;
      hit += r.labels[j] == kind;
    }
  }
  EXPECT_GT(total, 0);
  return total ? static_cast<double>(hit) / total : 0.0;
}

TEST(LearningFromCorrections, ARelabelledBoTeachesTheModelItsKind) {
  std::vector<trace::Trace> proposed, reviewed;
  for (int i = 0; i < 4; ++i) {
    const trace::Trace t =
        GenerateSyntheticTrace({}, core::DeriveSeed(31, "train", std::to_string(i)));
    trace::BoSequence proposal = TruthOf(t);
    for (auto& bo : proposal.bos) {
      if (bo.kind == BoKind::kApproach) bo.kind = BoKind::kTransfer;
    }
    proposal.source = trace::SegmenterSource("poor");
    trace::BoSequence corrected = proposal;
    corrected.source = trace::kReviewSource;
    int relabelled = 0;
    for (size_t k = 0; k < corrected.bos.size(); ++k) {
      if (*t.samples[corrected.bos[k].first_sample].label == BoKind::kApproach) {
        corrected.bos[k].kind = BoKind::kApproach;  // the review's relabel edit
        ++relabelled;
      }
    }
    ASSERT_GT(relabelled, 0);
    proposed.push_back(trace::LabelTraceFromBos(t, proposal));
    reviewed.push_back(trace::LabelTraceFromBos(t, corrected));
  }
  SegmenterConfig c;
  c.kind = "tdnn";
  c.epochs_scale = 0.3;
  const auto train = [&](const std::vector<trace::Trace>& traces) {
    std::vector<FilteredTrace> f;
    for (const auto& t : traces) f.push_back(FilterTrace(t, c.filter));
    return TrainSegmenter(c, f);
  };
  const SegmenterModel without = train(proposed);
  const SegmenterModel with = train(reviewed);
  // held-out traces with their true labels
  std::vector<NamedTrace> test;
  for (int i = 0; i < 3; ++i) {
    test.push_back({"test" + std::to_string(i),
                    GenerateSyntheticTrace({}, core::DeriveSeed(31, "test", std::to_string(i)))});
  }
  const double recall_without = Recall(without, test, BoKind::kApproach);
  const double recall_with = Recall(with, test, BoKind::kApproach);
  // the uncorrected labels never show an approach: the model finds few (the BO graph's
  // post-processing puts some in before a grip); the corrected ones do: it finds most
  std::printf("approach recall without the review %.3f, with it %.3f\n", recall_without,
              recall_with);
  EXPECT_LT(recall_without, 0.3);
  EXPECT_GT(recall_with, 0.8);
  EXPECT_GT(recall_with, recall_without + 0.5);
  const double accuracy_without =
      ComputeMetrics(EvaluateSegmenter(without, test).counts).frame_accuracy;
  const double accuracy_with = ComputeMetrics(EvaluateSegmenter(with, test).counts).frame_accuracy;
  EXPECT_GT(accuracy_with, accuracy_without) << "frame accuracy with the review's labels "
                                             << accuracy_with << ", without " << accuracy_without;
}

}  // namespace
}  // namespace rpd::analysis
