#include "framework/analysis/bo_sequence.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/analysis/segmenter.h"

namespace rpd::analysis {
namespace {

using trace::BoKind;
constexpr BoKind T = BoKind::kTransfer, A = BoKind::kApproach, D = BoKind::kDepart,
                 G = BoKind::kGrip, U = BoKind::kUngrip;

std::vector<BoKind> Decode(const std::vector<BoKind>& labels, const std::vector<int>& events,
                           int min_run = 2) {
  return LabelsFromSegments(PostProcessLabels(labels, events, min_run),
                            static_cast<int>(labels.size()));
}

TEST(BoSequenceTest, SegmentsAndLabelsRoundTrip) {
  const std::vector<BoKind> labels = {T, T, A, G, G, D};
  const std::vector<BoSegment> s = SegmentsFromLabels(labels);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[1], (BoSegment{A, 2, 2}));
  EXPECT_EQ(s[2], (BoSegment{G, 3, 4}));
  EXPECT_EQ(LabelsFromSegments(s, 6), labels);
  EXPECT_TRUE(SegmentsFromLabels({}).empty());
}

TEST(BoSequenceTest, ShortRunBetweenEqualRunsIsAbsorbed) {
  EXPECT_EQ(Decode({T, T, A, T, T}, {0, 0, 0, 0, 0}), (std::vector<BoKind>{T, T, T, T, T}));
  // a run of min_run or more stays
  EXPECT_EQ(Decode({T, T, D, D, T, T}, {0, 0, 0, 0, 0, 0}),
            (std::vector<BoKind>{T, T, D, D, T, T}));
}

TEST(BoSequenceTest, GripperRunWithoutEventIsAbsorbed) {
  EXPECT_EQ(Decode({T, T, G, G, T}, {0, 0, 0, 0, 0}), (std::vector<BoKind>{T, T, T, T, T}));
}

TEST(BoSequenceTest, GripperRunWithEventIsKeptEvenWhenShort) {
  EXPECT_EQ(Decode({A, A, G, D, D}, {0, 0, 1, 0, 0}), (std::vector<BoKind>{A, A, G, D, D}));
}

TEST(BoSequenceTest, MissingGripBetweenApproachAndDepartIsInsertedAtTheEvent) {
  EXPECT_EQ(Decode({A, A, A, D, D}, {0, 0, 1, 1, 0}), (std::vector<BoKind>{A, A, G, G, D}));
}

TEST(BoSequenceTest, MissingGripWithoutEventTakesTheApproachsLastVector) {
  EXPECT_EQ(Decode({T, T, A, A, A, D, D}, {0, 0, 0, 0, 0, 0, 0}),
            (std::vector<BoKind>{T, T, A, A, G, D, D}));
}

TEST(BoSequenceTest, GripWhileHoldingBecomesUngrip) {
  EXPECT_EQ(Decode({T, T, A, A, G, D, D, T, T, A, A, G, D, D},
                   {0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, -1, 0, 0}),
            (std::vector<BoKind>{T, T, A, A, G, D, D, T, T, A, A, U, D, D}));
}

TEST(BoSequenceTest, MissingApproachBeforeGripIsTakenFromTheTransfer) {
  EXPECT_EQ(Decode({T, T, T, G, D, D}, {0, 0, 0, 1, 0, 0}),
            (std::vector<BoKind>{T, T, A, G, D, D}));
}

TEST(BoSequenceTest, InteractionWhileHoldingIsAllowed) {
  const std::vector<BoKind> labels = {T, T, A, A, G, D, D, T, T, A, A, D, D};
  std::vector<int> events(labels.size(), 0);
  events[4] = 1;
  EXPECT_EQ(Decode(labels, events), labels);
}

// log-scores that favour `labels` (log 0.9 against log 0.025)
Eigen::MatrixXd ScoresFor(const std::vector<BoKind>& labels) {
  Eigen::MatrixXd s = Eigen::MatrixXd::Constant(labels.size(), 5, std::log(0.025));
  for (size_t i = 0; i < labels.size(); ++i) s(i, trace::BoIndex(labels[i])) = std::log(0.9);
  return s;
}

TEST(BoSequenceTest, ViterbiFollowsAGraphConsistentSequence) {
  const std::vector<BoKind> truth = {T, T, A, A, G, G, D, D, T, T, A, A, U, U, D, D};
  EXPECT_EQ(LabelsFromSegments(ViterbiDecode(ScoresFor(truth), 0), 16), truth);
}

TEST(BoSequenceTest, ViterbiRepairsImpossibleLabels) {
  const std::vector<BoKind> truth = {T, T, T, A, A, G, G, D, D, T, T, A, A, A, U, U, D, D};
  std::vector<BoKind> noisy = truth;
  noisy[1] = U;   // ungrip in the middle of the first transfer
  noisy[12] = G;  // grip instead of approach while holding
  const std::vector<BoKind> decoded =
      LabelsFromSegments(ViterbiDecode(ScoresFor(noisy), 0), static_cast<int>(truth.size()));
  EXPECT_EQ(decoded, truth);
}

TEST(BoSequenceTest, ViterbiStartsWithTransferOrApproach) {
  const std::vector<BoKind> decoded =
      LabelsFromSegments(ViterbiDecode(ScoresFor({G, G, D, D}), 0), 4);
  EXPECT_TRUE(decoded[0] == T || decoded[0] == A);
}

TEST(BoSequenceTest, SwitchPenaltyRemovesShortSegments) {
  const std::vector<BoKind> noisy = {T, T, T, A, T, T, T, T, A, A, A, G, G, D, D, D};
  const std::vector<BoKind> decoded = LabelsFromSegments(ViterbiDecode(ScoresFor(noisy), 20.0), 16);
  // with a high cost per change the isolated approach at 3 cannot pay for its two changes
  EXPECT_EQ(decoded[3], T);
}

FilteredTrace SeedFigure8Trace() {
  // TCP positions (mm) of the seed's Figure 8, as kept vectors
  const double mm[][4] = {{220, 92, 378, 4939},  {220, 150, 390, 4939}, {220, 223, 402, 4939},
                          {220, 223, 415, 4939}, {220, 223, 429, 4939}, {220, 223, 429, 3500},
                          {220, 223, 429, 2692}, {220, 223, 425, 2692}, {202, 255, 320, 2692}};
  FilteredTrace f;
  for (int i = 0; i < 9; ++i) {
    FilteredVector v;
    v.sample = 3 * i;
    v.p_WT = Eigen::Vector3d(mm[i][0], mm[i][1], mm[i][2]) / 1000.0;
    v.grip_counts = mm[i][3];
    f.vectors.push_back(v);
  }
  // the demonstration starts where the first vector is (the first BO's start)
  f.p_origin_W = f.vectors[0].p_WT;
  return f;
}

TEST(BoSequenceTest, SegmentsInstantiateAsInSeedFigure8) {
  FilteredTrace f = SeedFigure8Trace();
  // the tool turned by yaw 0.25 rad, and jaw widths, at the vectors
  for (auto& v : f.vectors) {
    const double c = std::cos(0.125), s = std::sin(0.125);  // half angles of Rz(0.25) * Rx(pi)
    v.q_WT = Eigen::Vector4d(0, c, s, 0);
    v.grip_width = v.grip_counts > 3000 ? 0.08 : 0.018;
  }
  const std::vector<BoSegment> tiled = {{T, 0, 2}, {A, 3, 4}, {G, 5, 6}, {D, 7, 8}};
  const std::vector<trace::DemoBo> bos = InstantiateSegments(f, tiled);
  ASSERT_EQ(bos.size(), 4u);
  EXPECT_EQ(trace::FormatBoSequence(bos),
            "(0 0) transfer((220,92,378),(220,223,402))\n"
            "(1 3) approach((220,223,402),(220,223,429))\n"
            "(3 5) grip((220,223,429),(2692))\n"
            "(2 7) depart((220,223,429),(202,255,320))\n");
  // the start is where the previous BO ended; the rest is read at the last vector
  EXPECT_EQ(bos[1].p_start_W, f.vectors[2].p_WT);
  EXPECT_EQ(bos[0].p_start_W, f.p_origin_W);  // the first BO starts at the trace's origin
  EXPECT_EQ(bos[2].first_sample, 15);
  EXPECT_EQ(bos[2].last_sample, 18);
  EXPECT_EQ(bos[2].first_vector, 5);
  EXPECT_EQ(bos[2].last_vector, 6);
  EXPECT_NEAR(bos[2].yaw, 0.25, 1e-12);
  EXPECT_EQ(bos[2].grip_width, 0.018);
  EXPECT_EQ(bos[1].grip_width, 0.08);
  EXPECT_EQ(bos[3].group, -1);
  // a minimal trace's vectors: yaw 0, width unknown
  const std::vector<trace::DemoBo> minimal = InstantiateSegments(SeedFigure8Trace(), tiled);
  EXPECT_EQ(minimal[2].yaw, 0.0);
  EXPECT_TRUE(std::isnan(minimal[2].grip_width));
}

TEST(BoSequenceTest, SegmentReturnsTheSequenceWithItsSource) {
  SegmenterModel model;
  model.config.kind = "rules";
  FilteredTrace f = SeedFigure8Trace();
  for (int i = 1; i < 9; ++i) {
    f.vectors[i].grip_event = f.vectors[i].grip_counts < f.vectors[i - 1].grip_counts ? 1 : 0;
  }
  const SegmentationResult r = Segment(model, f);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.bos.source, "segmenter rules");
  EXPECT_EQ(r.bos.bos, InstantiateSegments(f, r.segments));
  EXPECT_EQ(r.bos.trace, "");  // the caller's to set
}

}  // namespace
}  // namespace rpd::analysis
