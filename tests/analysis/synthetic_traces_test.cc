#include "framework/analysis/synthetic_traces.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/analysis/bo_sequence.h"
#include "framework/core/error.h"
#include "framework/trace/trace_io.h"
#include "tests/analysis/test_seed.h"

namespace rpd::analysis {
namespace {

using trace::BoKind;

TEST(SyntheticTracesTest, SameSeedSameBytesDifferentSeedDifferentTrace) {
  const std::uint64_t seed = testing::TestSeed(31);
  const SyntheticTraceOptions o;
  const trace::Trace a = GenerateSyntheticTrace(o, seed);
  const trace::Trace b = GenerateSyntheticTrace(o, seed);
  EXPECT_EQ(trace::FormatTraceCsv(a), trace::FormatTraceCsv(b));
  EXPECT_NE(trace::FormatTraceCsv(a), trace::FormatTraceCsv(GenerateSyntheticTrace(o, seed + 1)));
}

TEST(SyntheticTracesTest, LabelsFollowTheBoGraphAndTheSignals) {
  const std::uint64_t seed = testing::TestSeed(32);
  SyntheticTraceOptions o;
  o.manipulations = 3;
  const trace::Trace tr = GenerateSyntheticTrace(o, seed);
  ASSERT_TRUE(tr.HasLabels());
  std::vector<BoKind> labels;
  for (const trace::TraceSample& s : tr.samples) labels.push_back(*s.label);
  std::vector<BoKind> sequence;
  for (const BoSegment& s : SegmentsFromLabels(labels)) sequence.push_back(s.kind);
  const std::vector<BoKind> cycle = {BoKind::kTransfer, BoKind::kApproach, BoKind::kGrip,
                                     BoKind::kDepart,   BoKind::kTransfer, BoKind::kApproach,
                                     BoKind::kUngrip,   BoKind::kDepart};
  std::vector<BoKind> expected;
  for (int g = 0; g < 3; ++g) expected.insert(expected.end(), cycle.begin(), cycle.end());
  EXPECT_EQ(sequence, expected);

  for (size_t i = 1; i < tr.samples.size(); ++i) {
    const trace::TraceSample& s = tr.samples[i];
    const trace::TraceSample& p = tr.samples[i - 1];
    const double dz = s.p_WT.z() - p.p_WT.z();
    const double dxy = (s.p_WT - p.p_WT).head<2>().norm();
    if (*s.label == BoKind::kApproach && *p.label == BoKind::kApproach) {
      EXPECT_LT(dz, 0.002) << "approach moves down, sample " << i;
      EXPECT_LT(dxy, 0.003) << "approach is vertical, sample " << i;
    }
    if (*s.label == BoKind::kDepart && *p.label == BoKind::kDepart) {
      EXPECT_GT(dz, -0.002) << "depart moves up, sample " << i;
    }
    if (s.grip_counts < p.grip_counts - 1) {
      EXPECT_EQ(*s.label, BoKind::kGrip) << i;
    }
    if (s.grip_counts > p.grip_counts + 1) {
      EXPECT_EQ(*s.label, BoKind::kUngrip) << i;
    }
  }
  EXPECT_EQ(ObjectPositionsFromMetadata(tr.metadata).size(), 6u);
  EXPECT_DOUBLE_EQ(tr.samples[1].t, 0.1);
}

TEST(SyntheticTracesTest, RoundTripsThroughTheTraceFiles) {
  const trace::Trace tr = GenerateSyntheticTrace({}, 5);
  const trace::Trace back = trace::ParseTraceCsv(trace::FormatTraceCsv(tr), "s.csv");
  EXPECT_EQ(back.samples, tr.samples);
}

TEST(SyntheticTracesTest, RejectsInvalidOptions) {
  SyntheticTraceOptions o;
  o.rate_hz = 0;
  try {
    GenerateSyntheticTrace(o, 1);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "synthetic trace options: rate_hz: expected > 0; got 0");
  }
}

TEST(SyntheticTracesTest, ObjectPositionsErrors) {
  trace::TraceMetadata m;
  EXPECT_THROW(ObjectPositionsFromMetadata(m), DataError);
  m.extra["object_positions"] = {{1, 2}};
  try {
    ObjectPositionsFromMetadata(m);
    FAIL();
  } catch (const DataError& e) {
    EXPECT_STREQ(
        e.what(),
        "trace sidecar field 'object_positions'[0]: expected [x, y, z] in metres; got [1,2]");
  }
}

}  // namespace
}  // namespace rpd::analysis
