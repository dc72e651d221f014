// Reviewed BO files as labels of their traces (framework/trace/reviewed.h): the labelling rule on
// a hand-made trace (spans, gaps, ends, groups), a ground-truth sequence giving back the trace's
// own labels, and every mismatch between a BO file and a trace, with its located message.

#include "framework/trace/reviewed.h"

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/trace/bo_sequence_io.h"
#include "framework/trace/trace_io.h"

namespace rpd::trace {
namespace {

// 12 samples moving along x by 1 cm each; ground truth: transfer 0-3, approach 4-6, grip 7-8,
// depart 9-11, all of group 0
Trace MakeTrace() {
  Trace t;
  t.metadata.scenario = "toy";
  t.metadata.sample_rate_hz = 10;
  const BoKind kinds[12] = {BoKind::kTransfer, BoKind::kTransfer, BoKind::kTransfer,
                            BoKind::kTransfer, BoKind::kApproach, BoKind::kApproach,
                            BoKind::kApproach, BoKind::kGrip,     BoKind::kGrip,
                            BoKind::kDepart,   BoKind::kDepart,   BoKind::kDepart};
  for (int i = 0; i < 12; ++i) {
    TraceSample s;
    s.t = 0.1 * i;
    s.p_WT = Eigen::Vector3d(0.01 * i, 0.2, 0.4);
    s.q_WT = Eigen::Vector4d(0, 1, 0, 0);
    s.grip_width = 0.08;
    s.grip_counts = 4939;
    s.bowl_grip = 0;
    s.label = kinds[i];
    s.group = 0;
    t.samples.push_back(s);
  }
  return t;
}

DemoBo Bo(const Trace& t, BoKind kind, int first, int last, int group = -1) {
  DemoBo bo;
  bo.kind = kind;
  bo.p_start_W = t.samples[first].p_WT;
  bo.p_end_W = t.samples[last].p_WT;
  bo.first_sample = first;
  bo.last_sample = last;
  bo.group = group;
  return bo;
}

// the review's correction of a proposal: transfer 1-4 (sample 0 in the gap before it), a gap at
// 5, grip 6-8 relabelled from approach, depart 9-10 (sample 11 after the last BO)
BoSequence Reviewed(const Trace& t) {
  BoSequence s;
  s.source = kReviewSource;
  s.scenario = "toy";
  s.sample_rate_hz = 10;
  s.bos = {Bo(t, BoKind::kTransfer, 1, 4), Bo(t, BoKind::kGrip, 6, 8, 2),
           Bo(t, BoKind::kDepart, 9, 10)};
  return s;
}

std::string TempDir() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("rpd_reviewed_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir / "bos");
  return dir.string();
}

TEST(LabelTraceFromBos, SpansGapsAndEnds) {
  const Trace t = MakeTrace();
  const Trace r = LabelTraceFromBos(t, Reviewed(t));
  const BoKind expected[12] = {BoKind::kTransfer, BoKind::kTransfer, BoKind::kTransfer,
                               BoKind::kTransfer, BoKind::kTransfer, BoKind::kGrip,
                               BoKind::kGrip,     BoKind::kGrip,     BoKind::kGrip,
                               BoKind::kDepart,   BoKind::kDepart,   BoKind::kDepart};
  for (int i = 0; i < 12; ++i) {
    ASSERT_TRUE(r.samples[i].label) << i;
    EXPECT_EQ(*r.samples[i].label, expected[i]) << "sample " << i;
    // the grip BO has group 2 (and the gap before it takes it); the others none
    EXPECT_EQ(r.samples[i].group, (i >= 5 && i <= 8) ? std::optional<int>(2) : std::nullopt)
        << "sample " << i;
    EXPECT_EQ(r.samples[i].t, t.samples[i].t);
    EXPECT_EQ(r.samples[i].p_WT, t.samples[i].p_WT);
  }
  EXPECT_TRUE(r.metadata == t.metadata);
}

TEST(LabelTraceFromBos, TheGroundTruthSequenceGivesTheTraceBack) {
  const Trace t = MakeTrace();
  BoSequence truth;
  truth.source = kGroundTruthSource;
  truth.bos = {Bo(t, BoKind::kTransfer, 0, 3, 0), Bo(t, BoKind::kApproach, 4, 6, 0),
               Bo(t, BoKind::kGrip, 7, 8, 0), Bo(t, BoKind::kDepart, 9, 11, 0)};
  EXPECT_TRUE(LabelTraceFromBos(t, truth) == t);
}

TEST(LabelTraceFromBos, Mismatches) {
  const Trace t = MakeTrace();
  const auto message = [&](const BoSequence& s) {
    const auto m = FindBoTraceMismatch(s, t, "T.csv");
    return m ? (m->bo >= 0 ? "bo " + std::to_string(m->bo) + " " : std::string()) + m->key + ": " +
                   m->message
             : std::string("none");
  };
  EXPECT_EQ(message(Reviewed(t)), "none");
  BoSequence s = Reviewed(t);
  s.bos.clear();
  EXPECT_EQ(message(s), "bos: expected at least one BO; got none");
  s = Reviewed(t);
  s.scenario = "sorting";
  EXPECT_EQ(message(s), "scenario: expected 'toy' (the scenario of T.csv); got 'sorting'");
  s = Reviewed(t);
  s.sample_rate_hz = 20;
  EXPECT_EQ(message(s), "sample_rate_hz: expected 10 (the sample rate of T.csv); got 20");
  s = Reviewed(t);
  s.bos[1].first_sample = s.bos[1].last_sample = -1;
  EXPECT_EQ(message(s),
            "bo 1 : expected a sample span (first_sample, last_sample) in T.csv; got none");
  s = Reviewed(t);
  s.bos[2].last_sample = 12;
  EXPECT_EQ(message(s), "bo 2 last_sample: expected a sample of T.csv (0 to 11); got 12");
  s = Reviewed(t);
  s.bos[0].p_end_W.y() += 0.05;
  EXPECT_EQ(message(s),
            "bo 0 end: expected the TCP of T.csv at sample 4, (0.04, 0.2, 0.4), within 0.01 m; got "
            "(0.04, 0.25, 0.4), 0.05 m away (not the same demonstration?)");
  // within the tolerance: accepted
  s = Reviewed(t);
  s.bos[0].p_end_W.y() += 0.009;
  EXPECT_EQ(message(s), "none");
  // unknown scenario or rate on either side: not compared
  s = Reviewed(t);
  s.scenario.clear();
  s.sample_rate_hz.reset();
  EXPECT_EQ(message(s), "none");
  // LabelTraceFromBos refuses a mismatch
  s = Reviewed(t);
  s.bos[2].last_sample = 12;
  try {
    LabelTraceFromBos(t, s);
    FAIL() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_STREQ(e.what(), "bos[2].last_sample: expected a sample of the trace (0 to 11); got 12");
  }
}

std::string ReadError(const std::string& bos_path) {
  try {
    ReadReviewedTrace(bos_path);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReadReviewedTrace, ReadsTheBoFileAndItsTrace) {
  const std::string dir = TempDir();
  const Trace t = MakeTrace();
  WriteTrace(t, dir + "/toy.csv");
  BoSequence s = Reviewed(t);
  s.trace = dir + "/toy.csv";
  WriteBoSequence(s, dir + "/bos/toy.bos.yaml");
  const ReviewedTrace r = ReadReviewedTrace(dir + "/bos/toy.bos.yaml");
  EXPECT_EQ(r.trace_file, std::filesystem::path(dir + "/bos/../toy.csv").lexically_normal());
  EXPECT_TRUE(r.trace == LabelTraceFromBos(ReadTrace(dir + "/toy.csv"), s));
  EXPECT_EQ(*r.trace.samples[6].label, BoKind::kGrip);
  std::filesystem::remove_all(dir);
}

TEST(ReadReviewedTrace, MalformedPairsAreLocatedInTheBoFile) {
  const std::string dir = TempDir();
  const Trace t = MakeTrace();
  WriteTrace(t, dir + "/toy.csv");
  const std::string bos = dir + "/bos/toy.bos.yaml";
  const std::string trace = (std::filesystem::path(dir) / "toy.csv").string();
  const std::string head =
      "format: rpd-bo-sequence\nformat_version: 1\nsource: review\nscenario: toy\n";
  const std::string bo0 =
      "  - kind: transfer\n    start: [0.01, 0.2, 0.4]\n    end: [0.04, 0.2, 0.4]\n"
      "    first_sample: 1\n    last_sample: 4\n";
  // no trace named
  core::WriteFileAtomically(bos, head + "bos:\n" + bo0);
  EXPECT_EQ(ReadError(bos), bos +
                                ":1:1: trace: expected the trace file the BOs lie in (to label it "
                                "with them); got none");
  // a trace that does not exist
  core::WriteFileAtomically(bos, head + "trace: ../nothere.csv\nbos:\n" + bo0);
  EXPECT_EQ(ReadError(bos),
            bos + ":5:8: trace: expected a trace file; " + dir + "/nothere.csv is none");
  // another scenario
  core::WriteFileAtomically(bos,
                            "format: rpd-bo-sequence\nformat_version: 1\nsource: review\n"
                            "scenario: sorting\ntrace: ../toy.csv\nbos:\n" +
                                bo0);
  EXPECT_EQ(ReadError(bos),
            bos + ":4:11: scenario: expected 'toy' (the scenario of " + trace + "); got 'sorting'");
  // another rate
  core::WriteFileAtomically(bos, head + "trace: ../toy.csv\nsample_rate_hz: 20\nbos:\n" + bo0);
  EXPECT_EQ(ReadError(bos),
            bos + ":6:17: sample_rate_hz: expected 10 (the sample rate of " + trace + "); got 20");
  // a span past the trace's end
  core::WriteFileAtomically(bos, head + "trace: ../toy.csv\nbos:\n" + bo0 +
                                     "  - kind: depart\n    start: [0.04, 0.2, 0.4]\n"
                                     "    end: [0.11, 0.2, 0.4]\n    first_sample: 5\n"
                                     "    last_sample: 40\n");
  EXPECT_EQ(ReadError(bos), bos + ":16:18: bos[1].last_sample: expected a sample of " + trace +
                                " (0 to 11); got 40");
  // an end point that is not the trace's: another demonstration
  core::WriteFileAtomically(bos, head + "trace: ../toy.csv\nbos:\n" +
                                     "  - kind: transfer\n    start: [0.01, 0.2, 0.4]\n"
                                     "    end: [0.3, 0.2, 0.4]\n    first_sample: 1\n"
                                     "    last_sample: 4\n");
  EXPECT_EQ(ReadError(bos), bos + ":9:10: bos[0].end: expected the TCP of " + trace +
                                " at sample 4, (0.04, 0.2, 0.4), within 0.01 m; got (0.3, 0.2, "
                                "0.4), 0.26 m away (not the same demonstration?)");
  // no spans at all
  core::WriteFileAtomically(bos, head + "trace: ../toy.csv\nbos:\n" +
                                     "  - kind: transfer\n    start: [0.01, 0.2, 0.4]\n"
                                     "    end: [0.04, 0.2, 0.4]\n");
  EXPECT_EQ(ReadError(bos), bos +
                                ":7:5: bos[0]: expected a sample span (first_sample, "
                                "last_sample) in " +
                                trace + "; got none");
  // no BOs
  core::WriteFileAtomically(bos, head + "trace: ../toy.csv\nbos: []\n");
  EXPECT_EQ(ReadError(bos), bos + ":6:6: bos: expected at least one BO; got none");
  // the BO file's own errors come first (the reader's)
  core::WriteFileAtomically(bos, head + "trace: ../toy.csv\nbos:\n  - kind: tranfer\n");
  EXPECT_NE(ReadError(bos).find(bos + ":7:"), std::string::npos) << ReadError(bos);
  // an empty BO file
  core::WriteFileAtomically(bos, "");
  EXPECT_EQ(ReadError(bos),
            bos + ":1:1: expected a BO-sequence file (format: rpd-bo-sequence); got an empty file");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rpd::trace
