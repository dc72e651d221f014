// BO sequences from labelled traces (GroundTruthFromTrace), re-instantiation from corrected spans
// (SequenceFromSpans) and the segmentation review's span-correcting branch; object groups with
// interactions (approach / depart while an object is held, and a free approach and depart between
// an ungrip and the next grip).

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/dialog/session.h"
#include "framework/induction/forward_trace.h"
#include "framework/induction/induce.h"
#include "framework/language/text_format.h"
#include "oracles/perfect_oracle.h"

namespace rpd::induction {
namespace {

using ::testing::HasSubstr;
using trace::BoKind;
using trace::DemoBo;
using Bos = std::vector<DemoBo>;

const char* kFigure12 = "OG1 ; if not space(cylinder,(-70 180 530)) then OG2 ; OG4";

world::Scenario PaperCase() {
  return world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml");
}

trace::BoSequence Script(const Bos& bos) {
  trace::BoSequence s;
  s.bos = bos;
  s.source = trace::kScriptSource;
  return s;
}

// a labelled trace of `bos`: `per_bo` samples per BO on the line from its start to its end (the
// last one at the end), the tool down at the BO's yaw
trace::Trace TraceOf(const Bos& bos, int per_bo = 3) {
  trace::Trace t;
  double time = 0;
  for (const auto& bo : bos) {
    for (int k = 1; k <= per_bo; ++k) {
      trace::TraceSample s;
      s.t = time;
      time += 0.1;
      s.p_WT = bo.p_start_W + (bo.p_end_W - bo.p_start_W) * (double(k) / per_bo);
      const Eigen::Quaterniond q = world::Pose::ToolDown(s.p_WT, bo.yaw).rotation;
      s.q_WT = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
      s.grip_counts = bo.grip_counts;
      s.grip_width = bo.grip_width;
      s.label = bo.kind;
      s.group = bo.group;
      t.samples.push_back(s);
    }
  }
  return t;
}

TEST(GroundTruthFromTraceTest, OneBoPerRunOfEqualLabelAndGroup) {
  const world::Scenario s = PaperCase();
  const trace::BoSequence from_script = GroundTruthFromScenario(s);
  EXPECT_EQ(from_script.source, "script");
  EXPECT_EQ(from_script.scenario, "paper_case");
  const Bos& script = from_script.bos;
  trace::Trace t = TraceOf(script);
  t.metadata.scenario = "paper_case";
  t.metadata.sample_rate_hz = 10;
  const trace::BoSequence sequence = GroundTruthFromTrace(t);
  EXPECT_EQ(sequence.source, "ground_truth");
  EXPECT_EQ(sequence.scenario, "paper_case");
  EXPECT_EQ(sequence.sample_rate_hz, 10.0);
  EXPECT_EQ(sequence.trace, "");
  const Bos& bos = sequence.bos;
  ASSERT_EQ(bos.size(), script.size());
  for (size_t i = 0; i < bos.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(bos[i].kind, script[i].kind);
    EXPECT_EQ(bos[i].group, script[i].group);
    EXPECT_EQ(bos[i].first_sample, static_cast<int>(3 * i));
    EXPECT_EQ(bos[i].last_sample, static_cast<int>(3 * i + 2));
    EXPECT_LT((bos[i].p_end_W - script[i].p_end_W).norm(), 1e-9);
    // the start is where the previous BO ended (the first sample for the first BO)
    const Eigen::Vector3d start = i == 0 ? t.samples[0].p_WT : bos[i - 1].p_end_W;
    EXPECT_LT((bos[i].p_start_W - start).norm(), 1e-12);
    EXPECT_NEAR(std::cos(bos[i].yaw), std::cos(script[i].yaw), 1e-9);
    EXPECT_NEAR(std::sin(bos[i].yaw), std::sin(script[i].yaw), 1e-9);
    EXPECT_EQ(bos[i].grip_counts, script[i].grip_counts);
    EXPECT_EQ(bos[i].first_vector, -1);  // not from a segmenter
  }
  // and the induction from it is the seed's
  oracles::PerfectOracle oracle(s, {});
  dialog::Session session(oracle);
  const InductionResult r = Induce(s.world, sequence, session);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(FormatPlanOutline(r.plan), kFigure12);
}

TEST(GroundTruthFromTraceTest, EqualLabelsOfTwoGroupsAreTwoBosAndAnUnlabelledSampleIsAnError) {
  trace::Trace t;
  for (int i = 0; i < 4; ++i) {
    trace::TraceSample s;
    s.t = 0.1 * i;
    s.p_WT = Eigen::Vector3d(0.1 * i, 0, 0.5);
    s.label = trace::BoKind::kTransfer;
    s.group = i < 2 ? 0 : 1;
    t.samples.push_back(s);
  }
  const Bos bos = GroundTruthFromTrace(t).bos;
  ASSERT_EQ(bos.size(), 2u);
  EXPECT_EQ(bos[0].last_sample, 1);
  EXPECT_EQ(bos[1].first_sample, 2);
  EXPECT_EQ(bos[1].group, 1);
  EXPECT_DOUBLE_EQ(bos[1].p_end_W.x(), 0.3);
  EXPECT_DOUBLE_EQ(bos[1].p_start_W.x(), 0.1);
  EXPECT_EQ(bos[0].yaw, 0.0);  // no quaternion in the samples
  t.samples[2].label.reset();
  try {
    GroundTruthFromTrace(t);
    FAIL() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("trace sample 2 (t = 0.2 s): expected a ground-truth label"));
  }
}

TEST(SequenceFromSpansTest, ReinstantiatesFromTheSamplesAndRejectsBadSpans) {
  const trace::Trace t = TraceOf(GroundTruthFromScenario(PaperCase()).bos);
  const Bos truth = GroundTruthFromTrace(t).bos;
  std::vector<BoKind> kinds;
  std::vector<std::pair<int, int>> spans;
  for (const auto& bo : truth) {
    kinds.push_back(bo.kind);
    spans.emplace_back(bo.first_sample, bo.last_sample);
  }
  const Bos again = SequenceFromSpans(t, kinds, spans);
  ASSERT_EQ(again.size(), truth.size());
  for (size_t i = 0; i < again.size(); ++i) {
    DemoBo with_group = again[i];
    EXPECT_EQ(with_group.group, -1);  // the spans carry no group
    with_group.group = truth[i].group;
    EXPECT_EQ(with_group, truth[i]) << i;
  }
  // a boundary moved: the first BO ends one sample earlier, the second starts there
  spans[0].second = 1;
  spans[1].first = 2;
  const Bos moved = SequenceFromSpans(t, kinds, spans);
  EXPECT_LT((moved[0].p_end_W - t.samples[1].p_WT).norm(), 1e-12);
  EXPECT_LT((moved[1].p_start_W - t.samples[1].p_WT).norm(), 1e-12);
  auto error = [&](std::vector<std::pair<int, int>> bad) {
    try {
      SequenceFromSpans(t, kinds, bad);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto overlap = spans;
  overlap[1].first = 1;
  EXPECT_THAT(error(overlap), HasSubstr("BO 2: expected a span of samples in [2, 95] after the "
                                        "previous one; got [1, 5]"));
  auto beyond = spans;
  beyond.back().second = 96;
  EXPECT_THAT(error(beyond), HasSubstr("BO 32: expected a span of samples in [93, 95]"));
  auto empty = spans;
  empty[3] = {11, 10};
  EXPECT_THAT(error(empty), HasSubstr("BO 4:"));
}

// a segmenter merged OG2's grip into the approach before it (31 BOs): the review's correction has
// other spans and one more BO, so the induction re-instantiates the BOs from the trace's samples
TEST(SegmentationReviewTest, ACorrectionWithOtherSpansIsReinstantiatedFromTheTrace) {
  const world::Scenario s = PaperCase();
  const trace::Trace t = TraceOf(GroundTruthFromScenario(s).bos);
  const Bos truth = GroundTruthFromTrace(t).bos;
  ASSERT_EQ(truth[10].kind, BoKind::kGrip);
  trace::BoSequence wrong;
  wrong.source = trace::SegmenterSource("rules");
  wrong.bos = truth;
  wrong.bos[9].last_sample = truth[10].last_sample;
  wrong.bos[9].p_end_W = truth[10].p_end_W;
  wrong.bos.erase(wrong.bos.begin() + 10);
  for (auto& bo : wrong.bos) bo.group = -1;
  InductionOptions options;
  options.review_segmentation = true;
  const std::vector<dialog::ReviewItem> review = ReviewItems(truth);
  ASSERT_EQ(review.size(), truth.size());
  EXPECT_EQ(review[10], (dialog::ReviewItem{BoKind::kGrip, 30, 32}));
  {
    oracles::PerfectOracle oracle(s, review);
    dialog::Session session(oracle);
    const InductionResult r = Induce(s.world, wrong, session, options, &t);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(FormatPlanOutline(r.plan), kFigure12);
    EXPECT_EQ(r.plan.sequence.source, "review");
    ASSERT_EQ(r.plan.sequence.bos.size(), truth.size());
    for (size_t i = 0; i < truth.size(); ++i) {
      EXPECT_EQ(trace::FormatBo(r.plan.sequence.bos[i]), trace::FormatBo(truth[i])) << i;
      EXPECT_EQ(r.plan.sequence.bos[i].first_sample, truth[i].first_sample);
    }
    EXPECT_EQ(session.transcript().entries.at(0).kind, "segmentation");
    // the review showed the segmenter's BOs in Figure 8 form
    EXPECT_EQ(session.transcript().entries.at(0).offered.at(0), trace::FormatBo(wrong.bos[0]));
  }
  {
    // accepted as proposed: the input sequence, source and all
    oracles::PerfectOracle oracle(s, ReviewItems(wrong.bos));
    dialog::Session session(oracle);
    const InductionResult r = Induce(s.world, wrong, session, options, &t);
    EXPECT_EQ(r.plan.sequence, wrong);
  }
  {
    // without the trace the correction cannot be applied (it changes more than kinds)
    oracles::PerfectOracle oracle(s, review);
    dialog::Session session(oracle);
    try {
      Induce(s.world, wrong, session, options);
      FAIL() << "expected a DataError";
    } catch (const DataError& e) {
      EXPECT_THAT(e.what(), HasSubstr("without the trace a correction may only relabel BOs; got "
                                      "an insert, delete or move"));
    }
  }
}

DemoBo Move(BoKind kind, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
            const DemoBo& like) {
  DemoBo bo = like;
  bo.kind = kind;
  bo.p_start_W = from;
  bo.p_end_W = to;
  return bo;
}

std::string Text(const Effects& e) {
  return "pre: " + language::FormatConjunction(e.pre) +
         " add: " + language::FormatConjunction(e.add) +
         " del: " + language::FormatConjunction(e.del);
}

// OG1 with an interaction while cyl1 is held (a transfer, an approach and a depart somewhere
// else before the transfer to shelf 9), and a free approach and depart over the tray between
// OG1's last depart and OG2's transfer: the same four groups (the extra BOs in OG1 and OG2), the
// same group conditions, the same plan.
TEST(InteractionsTest, ApproachAndDepartWhileHoldingAndBetweenGroupsKeepGroupsAndConditions) {
  const world::Scenario s = PaperCase();
  const Bos plain = GroundTruthFromScenario(s).bos;
  Bos bos = plain;
  {
    // after OG1's last depart (index 7), a hover over the tray
    const DemoBo& last = bos[7];
    const Eigen::Vector3d above = last.p_end_W + Eigen::Vector3d(0.05, 0.05, 0.0);
    const Eigen::Vector3d low = above - Eigen::Vector3d(0, 0, 0.02);
    const std::vector<DemoBo> hover = {Move(BoKind::kTransfer, last.p_end_W, above, last),
                                       Move(BoKind::kApproach, above, low, last),
                                       Move(BoKind::kDepart, low, above, last)};
    bos.insert(bos.begin() + 8, hover.begin(), hover.end());
    bos[11].p_start_W = above;
  }
  {
    // after OG1's first depart (index 3, cyl1 lifted), an interaction
    const DemoBo& lifted = bos[3];
    const Eigen::Vector3d side = lifted.p_end_W + Eigen::Vector3d(0.0, -0.06, 0.02);
    const Eigen::Vector3d down = side - Eigen::Vector3d(0, 0, 0.015);
    const std::vector<DemoBo> interaction = {Move(BoKind::kTransfer, lifted.p_end_W, side, lifted),
                                             Move(BoKind::kApproach, side, down, lifted),
                                             Move(BoKind::kDepart, down, side, lifted)};
    bos.insert(bos.begin() + 4, interaction.begin(), interaction.end());
    bos[7].p_start_W = side;
  }
  ASSERT_EQ(bos.size(), plain.size() + 6);
  const GroupingResult g = FormObjectGroups(bos);
  ASSERT_TRUE(g.ok) << g.reason;
  ASSERT_EQ(g.groups.size(), 4u);
  EXPECT_EQ(g.groups[0].first_bo, 0);
  EXPECT_EQ(g.groups[0].grip_bo, 2);
  EXPECT_EQ(g.groups[0].ungrip_bo, 9);
  EXPECT_EQ(g.groups[0].last_bo, 10);
  EXPECT_EQ(g.groups[1].first_bo, 11);  // the hover opens OG2
  EXPECT_EQ(g.groups[1].grip_bo, 16);
  EXPECT_EQ(g.groups[1].last_bo, 21);
  EXPECT_EQ(g.groups[3].last_bo, static_cast<int>(bos.size()) - 1);

  const GroupingResult g0 = FormObjectGroups(plain);
  const ForwardTrace a = TraceForward(s.world, plain, g0.groups);
  const ForwardTrace b = TraceForward(s.world, bos, g.groups);
  ASSERT_TRUE(a.ok) << a.reason;
  ASSERT_TRUE(b.ok) << b.reason;
  for (size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(b.groups[k].object, a.groups[k].object);
    EXPECT_EQ(Text(b.groups[k].effects), Text(a.groups[k].effects));
    EXPECT_EQ(language::FormatConjunction(b.groups[k].criterion),
              language::FormatConjunction(a.groups[k].criterion));
    EXPECT_LT((b.groups[k].X_WO_end.position - a.groups[k].X_WO_end.position).norm(), 1e-9);
  }
  EXPECT_EQ(Text(b.demonstration), Text(a.demonstration));
  // the interaction and the hover have no conditions of their own
  for (int i : {4, 5, 6, 11, 12, 13})
    EXPECT_EQ(Text(b.bos[i]), "pre: true add: true del: true") << i;

  oracles::PerfectOracle oracle(s, {});
  dialog::Session session(oracle);
  const InductionResult r = Induce(s.world, Script(bos), session);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(FormatPlanOutline(r.plan), kFigure12);
  oracles::PerfectOracle oracle0(s, {});
  dialog::Session session0(oracle0);
  const InductionResult r0 = Induce(s.world, Script(plain), session0);
  EXPECT_EQ(r.plan.precondition, r0.plan.precondition) << FormatPrecondition(r.plan);
  EXPECT_EQ(r.plan.intention, r0.plan.intention);
  // OG1's plan has the interaction's BOs
  const language::Operator* og1 = r.plan.plans.Find("OG1");
  ASSERT_NE(og1, nullptr);
  EXPECT_EQ(og1->body.size(), 11u);

  // a free depart that follows neither an ungrip nor a free approach is still an error
  Bos twice = bos;
  twice.insert(twice.begin() + 14, twice[13]);
  const GroupingResult bad = FormObjectGroups(twice);
  EXPECT_FALSE(bad.ok);
  EXPECT_THAT(bad.reason, HasSubstr("BO 15 "));
  EXPECT_THAT(bad.reason, HasSubstr("depart with a free gripper that follows no ungrip"));
}

}  // namespace
}  // namespace rpd::induction
