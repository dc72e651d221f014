// Generated demonstrations of the seed's example (paper_case): reproducibility, the world they
// leave behind, and ground-truth labels that agree with the signals.

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/demo/demonstrator.h"
#include "framework/trace/trace_io.h"
#include "framework/world/relations.h"

namespace rpd::demo {
namespace {

using trace::BoKind;

std::uint64_t TestSeed() {
  const char* env = std::getenv("RPD_TEST_SEED");
  const std::uint64_t seed = env ? std::stoull(env) : 11;
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  return seed;
}

const world::Scenario& PaperCase() {
  static const world::Scenario s =
      world::LoadScenario(RPD_SOURCE_DIR "/datasets/scenarios/paper_case.yaml");
  return s;
}
const robot::RobotModel& Puma() {
  static const robot::RobotModel r =
      robot::LoadRobotModel(RPD_SOURCE_DIR "/robots/puma260/puma260.urdf");
  return r;
}
Demonstration Generate(const char* profile, std::uint64_t seed) {
  return GenerateDemonstration(PaperCase(), Puma(), BuiltinProfile(profile), seed);
}

// maximal runs of equal (label, group)
struct Span {
  BoKind bo;
  int group;
  size_t first, last;  // sample indices, inclusive
};
std::vector<Span> Spans(const trace::Trace& t) {
  std::vector<Span> spans;
  for (size_t i = 0; i < t.samples.size(); ++i) {
    const trace::TraceSample& s = t.samples[i];
    if (spans.empty() || spans.back().bo != *s.label || spans.back().group != *s.group) {
      spans.push_back({*s.label, *s.group, i, i});
    } else {
      spans.back().last = i;
    }
  }
  return spans;
}

// Each ctest entry is its own process: the demonstrations are generated inside the two tests that
// use them (an expert and a novice demonstration, checked against the same properties).

void ExpectSucceeded(const Demonstration& d, const char* profile) {
  ASSERT_TRUE(d.ok) << d.reason;
  EXPECT_TRUE(d.trace.HasLabels());
  EXPECT_GT(d.simulated_time, 10.0);
  EXPECT_EQ(d.trace.metadata.scenario, "paper_case");
  EXPECT_EQ(d.trace.metadata.profile, profile);
  EXPECT_EQ(d.trace.metadata.robot, "puma260");
  EXPECT_EQ(d.trace.metadata.sample_rate_hz, 10.0);
  EXPECT_EQ(d.trace.metadata.setpoint_rate_hz, 100.0);
  EXPECT_TRUE(d.trace.metadata.versions.count("simbody"));
  EXPECT_TRUE(d.trace.metadata.versions.count("sundials"));
  // 10 Hz: samples 0.1 s apart
  for (size_t i = 1; i < d.trace.samples.size(); ++i) {
    ASSERT_NEAR(d.trace.samples[i].t - d.trace.samples[i - 1].t, 0.1, 1e-9);
  }
}

void ExpectScriptedFinalWorld(const Demonstration& d) {
  std::map<std::string, double> drops;
  const world::World w = FinalWorld(PaperCase(), d, &drops);
  EXPECT_TRUE(world::IsIn(w, "cyl1", "shelf9"));
  EXPECT_TRUE(world::IsIn(w, "cyl2", "shelf10"));
  EXPECT_FALSE(world::IsIn(w, "cub1", "shelf10"));
  EXPECT_TRUE(world::IsOn(w, "cub1", "tray"));
  EXPECT_TRUE(world::IsOn(w, "cub2", "tray"));
  const std::vector<std::string> problems = CheckScriptOutcome(PaperCase(), w);
  EXPECT_TRUE(problems.empty()) << problems.front();
  // every part was set down, not dropped from a height
  ASSERT_EQ(drops.size(), 4u);
  for (const auto& [name, height] : drops) {
    EXPECT_GE(height, 0.0) << name;
    EXPECT_LT(height, 0.015) << name;
  }
}

void ExpectLabelsFollowTheBoGraph(const Demonstration& d) {
  const BoKind graph[8] = {BoKind::kTransfer, BoKind::kApproach, BoKind::kGrip,   BoKind::kDepart,
                           BoKind::kTransfer, BoKind::kApproach, BoKind::kUngrip, BoKind::kDepart};
  const std::vector<Span> spans = Spans(d.trace);
  ASSERT_EQ(spans.size(), 32u);
  for (size_t i = 0; i < spans.size(); ++i) {
    EXPECT_EQ(spans[i].bo, graph[i % 8]) << "span " << i;
    EXPECT_EQ(spans[i].group, static_cast<int>(i / 8)) << "span " << i;
  }
}

void ExpectGripLabelsMatchTheEncoder(const Demonstration& d) {
  const auto& s = d.trace.samples;
  // the encoder changes only inside grip and ungrip spans
  for (size_t i = 1; i < s.size(); ++i) {
    if (s[i].grip_counts != s[i - 1].grip_counts) {
      EXPECT_TRUE(*s[i].label == BoKind::kGrip || *s[i].label == BoKind::kUngrip)
          << "t = " << s[i].t << " label " << trace::BoName(*s[i].label);
    }
  }
  for (const Span& span : Spans(d.trace)) {
    if (span.bo != BoKind::kGrip && span.bo != BoKind::kUngrip) continue;
    ASSERT_GT(span.first, 0u);
    const double before = s[span.first - 1].grip_counts, after = s[span.last].grip_counts;
    if (span.bo == BoKind::kGrip) {
      EXPECT_GT(before - after, 1000.0) << "grip of group " << span.group;  // the drop
      EXPECT_EQ(s[span.first].bowl_grip, 1.0);
    } else {
      EXPECT_GT(after - before, 1000.0) << "ungrip of group " << span.group;
      EXPECT_EQ(s[span.first].bowl_grip, 0.0);
    }
  }
}

void ExpectMotionsMatchTheirLabels(const Demonstration& d) {
  const auto& s = d.trace.samples;
  double longest_vertical_move = 0.0, shortest_transfer = 1e9;
  for (const Span& span : Spans(d.trace)) {
    const Eigen::Vector3d delta = s[span.last].p_WT - s[span.first].p_WT;
    const double horizontal = delta.head<2>().norm();
    switch (span.bo) {
      case BoKind::kApproach:
        EXPECT_LT(delta.z(), -0.01) << "approach of group " << span.group;
        EXPECT_GT(-delta.z(), horizontal) << "approach of group " << span.group;
        longest_vertical_move = std::max(longest_vertical_move, horizontal);
        break;
      case BoKind::kDepart:
        EXPECT_GT(delta.z(), 0.005) << "depart of group " << span.group;
        EXPECT_GT(delta.z(), horizontal) << "depart of group " << span.group;
        longest_vertical_move = std::max(longest_vertical_move, horizontal);
        break;
      case BoKind::kTransfer:
        EXPECT_GT(horizontal, std::abs(delta.z())) << "transfer of group " << span.group;
        shortest_transfer = std::min(shortest_transfer, horizontal);
        break;
      default:
        break;
    }
  }
  EXPECT_GT(shortest_transfer, 3.0 * longest_vertical_move);
}

void ExpectConsistent(const Demonstration& d, const char* profile) {
  ExpectSucceeded(d, profile);
  if (!d.ok) return;
  {
    SCOPED_TRACE("the world at the end has the relations the script says");
    ExpectScriptedFinalWorld(d);
  }
  {
    SCOPED_TRACE("labels follow the BO graph, one group per manipulation");
    ExpectLabelsFollowTheBoGraph(d);
  }
  {
    SCOPED_TRACE("grip samples coincide with the encoder's drop");
    ExpectGripLabelsMatchTheEncoder(d);
  }
  {
    SCOPED_TRACE("approaches move down, departs up, transfers are the long moves");
    ExpectMotionsMatchTheirLabels(d);
  }
  {
    SCOPED_TRACE("the trace file reads back equal");
    const std::string path = ::testing::TempDir() + "/demo_round_trip_" + profile + ".csv";
    trace::WriteTrace(d.trace, path);
    EXPECT_EQ(trace::ReadTrace(path), d.trace);
  }
}

TEST(DemonstratorTest, ExpertDemonstrationIsConsistentWithItsScriptAndLabels) {
  ExpectConsistent(Generate("expert", TestSeed()), "expert");
}

TEST(DemonstratorTest, NoviceDemonstrationIsConsistentWithItsScriptAndLabels) {
  ExpectConsistent(Generate("novice", TestSeed() + 1), "novice");
}

TEST(DemonstratorTest, SameSeedGivesByteIdenticalTracesDifferentSeedsDifferentOnes) {
  const std::uint64_t seed = TestSeed();
  const Demonstration a = Generate("expert", seed);
  const Demonstration again = Generate("expert", seed);
  const Demonstration other = Generate("expert", seed + 2);
  ASSERT_TRUE(a.ok && again.ok && other.ok) << a.reason << again.reason << other.reason;
  EXPECT_EQ(trace::FormatTraceCsv(a.trace), trace::FormatTraceCsv(again.trace));
  EXPECT_EQ(trace::FormatTraceSidecar(a.trace.metadata),
            trace::FormatTraceSidecar(again.trace.metadata));
  EXPECT_NE(trace::FormatTraceCsv(a.trace), trace::FormatTraceCsv(other.trace));
  EXPECT_NE(a.operator_parameters.Items(), other.operator_parameters.Items());
}

TEST(DemonstratorTest, RejectsASampleRateAboveTheSetpointRate) {
  DemonstratorConfig c;
  c.sample_rate_hz = 200.0;
  try {
    GenerateDemonstration(PaperCase(), Puma(), BuiltinProfile("expert"), 1, c);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "sample_rate_hz: expected a rate in (0, setpoint_rate_hz = 100]; got 200");
  }
}

// Bounded by construction: the demonstration in all may take manipulation_time_budget per
// manipulation of the script; past it the run ends as a failure naming the phase, at once.
TEST(DemonstratorTest, DemonstrationPastItsTimeBudgetFailsNamingThePhase) {
  DemonstratorConfig c;
  c.manipulation_time_budget = 2.0;  // 8 s for the four manipulations: not enough
  const Demonstration d =
      GenerateDemonstration(PaperCase(), Puma(), BuiltinProfile("novice"), TestSeed(), c);
  std::printf("%s\n", d.reason.c_str());
  EXPECT_FALSE(d.ok);
  EXPECT_NE(d.reason.find("the demonstration ran past its simulated-time budget of 8 s (4 "
                          "manipulations x 2 s, manipulation_time_budget) in the "),
            std::string::npos)
      << d.reason;
  EXPECT_LE(d.simulated_time, 8.0 + 0.02);
  // the robot's own budget is cut to the demonstration's (plus a second), so it cannot run on
  c.simulation.time_budget = 3.0;
  const Demonstration r =
      GenerateDemonstration(PaperCase(), Puma(), BuiltinProfile("novice"), TestSeed(), c);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("the robot simulation failed (budget_exceeded)"), std::string::npos)
      << r.reason;
}

TEST(DemonstratorTest, DemonstrationSeedsDependOnlyOnBatchSeedAndIndex) {
  EXPECT_EQ(DemonstrationSeed(5, 3), DemonstrationSeed(5, 3));
  EXPECT_NE(DemonstrationSeed(5, 3), DemonstrationSeed(5, 4));
  EXPECT_NE(DemonstrationSeed(5, 3), DemonstrationSeed(6, 3));
  EXPECT_EQ(DemonstrationSeed(5, 3), core::DeriveSeed(5, "demo/3", "seed"));
}

}  // namespace
}  // namespace rpd::demo

namespace rpd::demo {
namespace {

// Near a wrist limit (sorting's cylinders at y ~0.22, cub2 at (0.24, 0.20)) the teleoperated
// tool tilts, so the jaws close along a direction with a large z share ((0, -0.77, 0.64) at cyl1).
// The novice used to centre the jaws along the world axis nearest to it (y) while the check
// before the grip measures the offset along the jaws themselves, so the approach's z error kept
// the jaws "off centre" after every re-alignment: these four demonstrations (batch seed 1,
// indices 2, 6, 8, 9 of `rpd generate --scenario sorting --profile novice`) failed with "the
// jaws drifted off centre ... after 5 alignments". Centred along the jaws, they succeed.
TEST(DemonstratorTest, TiltedJawsAreCentredAlongTheirClosingDirection) {
  const world::Scenario sorting =
      world::LoadScenario(RPD_SOURCE_DIR "/datasets/scenarios/sorting.yaml");
  for (int index : {2, 6, 8, 9}) {
    const std::uint64_t seed = DemonstrationSeed(1, index);
    SCOPED_TRACE(fmt::format("seed {}", seed));
    const Demonstration d = GenerateDemonstration(sorting, Puma(), BuiltinProfile("novice"), seed);
    EXPECT_TRUE(d.ok) << d.reason;
  }
}

}  // namespace
}  // namespace rpd::demo
