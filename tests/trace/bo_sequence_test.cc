// The BO-sequence value type: the seed's Figure 8 text, the tool yaw of a trace orientation
// (against rotations built independently), sources and origins.

#include "framework/trace/bo_sequence.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace rpd::trace {
namespace {

DemoBo Bo(BoKind kind, Eigen::Vector3d start_mm, Eigen::Vector3d end_mm, double counts) {
  DemoBo bo;
  bo.kind = kind;
  bo.p_start_W = start_mm / 1000.0;
  bo.p_end_W = end_mm / 1000.0;
  bo.grip_counts = counts;
  return bo;
}

TEST(BoSequenceTest, PrintsAsInSeedFigure8) {
  std::vector<DemoBo> bos = {Bo(BoKind::kTransfer, {220, 92, 378}, {220, 223, 402}, 4939),
                             Bo(BoKind::kApproach, {220, 223, 402}, {220, 223, 429}, 4939),
                             Bo(BoKind::kGrip, {220, 223, 429}, {220, 223, 429}, 2692),
                             Bo(BoKind::kDepart, {220, 223, 429}, {202, 255, 320}, 2692)};
  EXPECT_EQ(FormatBo(bos[0]), "transfer((220,92,378),(220,223,402))");
  EXPECT_EQ(FormatBo(bos[2]), "grip((220,223,429),(2692))");
  // START: the first filtered vector, else the first raw sample, else the position in the list
  bos[0].first_vector = 2;
  bos[1].first_vector = 5;
  bos[1].first_sample = 40;
  bos[2].first_sample = 61;
  EXPECT_EQ(FormatBoSequence(bos),
            "(0 2) transfer((220,92,378),(220,223,402))\n"
            "(1 5) approach((220,223,402),(220,223,429))\n"
            "(3 61) grip((220,223,429),(2692))\n"
            "(2 3) depart((220,223,429),(202,255,320))\n");
}

TEST(BoSequenceTest, RoundsHalfAwayFromZeroAndNeverPrintsMinusZero) {
  DemoBo bo = Bo(BoKind::kUngrip, {0, 0, 0}, {-0.3, 0.5, -1.5}, 2691.5);
  EXPECT_EQ(FormatBo(bo), "ungrip((0,1,-2),(2692))");
  bo.grip_counts = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(FormatBo(bo), "ungrip((0,1,-2),(0))");
}

TEST(BoSequenceTest, ToolYawInvertsToolDownRotations) {
  // tool down with yaw psi: Rz(psi) * Rx(pi), as world::Pose::ToolDown builds it
  for (double psi : {0.0, 0.3, -1.2, 2.5, -3.0, std::numbers::pi}) {
    const Eigen::Quaterniond q = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
    const Eigen::Vector4d wxyz(q.w(), q.x(), q.y(), q.z());
    EXPECT_NEAR(ToolYaw(wxyz), psi, 1e-12) << psi;
    // not normalized: the same heading
    EXPECT_NEAR(ToolYaw(3.0 * wxyz), psi, 1e-12) << psi;
  }
  // the trace's tool-down reading (0, 1, 0, 0) and a minimal trace's NaN
  EXPECT_NEAR(ToolYaw(Eigen::Vector4d(0, 1, 0, 0)), 0.0, 1e-15);
  EXPECT_EQ(ToolYaw(Eigen::Vector4d::Constant(std::nan(""))), 0.0);
}

TEST(BoSequenceTest, SourcesAndOrigin) {
  EXPECT_EQ(SegmenterSource("tdnn"), "segmenter tdnn");
  EXPECT_EQ(SegmenterSource("foa", "m.json"), "segmenter foa (m.json)");
  for (const char* ok : {"ground_truth", "script", "review", "segmenter tdnn", "segmenter x (y)"}) {
    EXPECT_TRUE(IsValidBoSource(ok)) << ok;
  }
  for (const char* bad : {"", "segmenter", "segmenter ", "segmenter  tdnn", "Script", "truth"}) {
    EXPECT_FALSE(IsValidBoSource(bad)) << bad;
  }
  BoSequence s;
  s.source = SegmenterSource("rules");
  EXPECT_TRUE(s.FromSegmenter());
  s.source = kReviewSource;
  EXPECT_FALSE(s.FromSegmenter());

  Trace t;
  t.metadata.scenario = "sorting";
  t.metadata.sample_rate_hz = 10;
  SetTraceOrigin(t, "traces/sorting_0001.csv", &s);
  EXPECT_EQ(s.trace, "traces/sorting_0001.csv");
  EXPECT_EQ(s.scenario, "sorting");
  EXPECT_EQ(s.sample_rate_hz, 10.0);
  t.metadata.sample_rate_hz = 0;  // unknown
  SetTraceOrigin(t, "", &s);
  EXPECT_FALSE(s.sample_rate_hz.has_value());
}

TEST(BoSequenceTest, EqualityTreatsUnknownValuesAsEqual) {
  DemoBo a, b;
  EXPECT_EQ(a, b);  // NaN width and counts on both sides
  b.grip_width = 0.02;
  EXPECT_NE(a, b);
  b = a;
  b.last_vector = 3;
  EXPECT_NE(a, b);
}

}  // namespace
}  // namespace rpd::trace
