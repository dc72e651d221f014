// The batch writer behind `rpd generate` and the trace plot behind `rpd plot trace`.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/random.h"
#include "framework/demo/generate.h"
#include "framework/demo/trace_plot.h"
#include "framework/trace/trace_io.h"

// PLplot's cairo driver loads fontconfig through libltdl, which keep caches for the life of the
// process; LeakSanitizer (the asan configuration) reports them. Not ours: suppressed here.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\nleak:libltdl.so\nleak:libcairo.so\nleak:libpango\n";
}

namespace rpd::demo {
namespace {

namespace fs = std::filesystem;

std::string Fresh(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  return dir.string();
}

TEST(GenerateTest, ResolvesScenarioNamesAndRejectsUnknownOnes) {
  EXPECT_EQ(ResolveScenarioPath("paper_case"),
            std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml");
  try {
    ResolveScenarioPath("no_such_scenario");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario: expected a scenario file or one of ["),
              std::string::npos);
    EXPECT_NE(std::string(e.what()).find("paper_case"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("got 'no_such_scenario'"), std::string::npos);
  }
}

TEST(GenerateTest, WritesTracesSidecarsAndTheResolvedSettingsThenPlotsOne) {
  GenerateOptions o;
  o.scenario = "paper_case";
  o.count = 1;
  o.seed = 77;
  o.out_dir = Fresh("demo_generate");
  o.profile = "expert";
  o.config.sample_rate_hz = 5.0;
  o.progress = false;
  const GenerateReport report = GenerateTraces(o);
  ASSERT_TRUE(report.failures.empty()) << report.failures.front();
  ASSERT_EQ(report.written.size(), 1u);
  EXPECT_EQ(report.written[0], o.out_dir + "/paper_case_0000.csv");
  EXPECT_TRUE(fs::exists(o.out_dir + "/paper_case_0000.json"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/demonstrator.yaml"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/profile.yaml"));
  const trace::Trace t = trace::ReadTrace(report.written[0]);
  EXPECT_EQ(t.metadata.seed, DemonstrationSeed(77, 0));
  EXPECT_EQ(t.metadata.sample_rate_hz, 5.0);
  EXPECT_EQ(t.metadata.extra["batch"]["seed"], 77);
  EXPECT_EQ(t.metadata.extra["batch"]["index"], 0);
  EXPECT_EQ(t.metadata.extra["object_positions"].size(), 8u);  // pick + place per manipulation
  EXPECT_NEAR(t.samples[1].t - t.samples[0].t, 0.2, 1e-12);
  // the resolved settings read back
  const DemonstratorConfig c =
      core::LoadYamlFile<DemonstratorConfig>(o.out_dir + "/demonstrator.yaml");
  EXPECT_EQ(c.sample_rate_hz, 5.0);
  EXPECT_EQ(core::LoadYamlFile<OperatorProfile>(o.out_dir + "/profile.yaml").name, "expert");

  if (!PlottingAvailable()) GTEST_SKIP() << "built without PLplot";
  const std::string png = o.out_dir + "/paper_case_0000.png";
  PlotTrace(t, png);
  const std::string bytes = core::ReadFile(png);
  ASSERT_GT(bytes.size(), 10000u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const std::string svg = o.out_dir + "/paper_case_0000.svg";
  PlotTrace(t, svg);
  EXPECT_NE(core::ReadFile(svg).find("<svg"), std::string::npos);
  EXPECT_FALSE(fs::exists(png + ".tmp.png"));
}

TEST(TracePlotTest, PlotsAMinimalTraceWithoutLabels) {
  if (!PlottingAvailable()) GTEST_SKIP() << "built without PLplot";
  trace::Trace t;
  t.form = trace::TraceForm::kMinimal;
  for (int i = 0; i < 50; ++i) {
    trace::TraceSample s;
    s.t = 0.1 * i;
    s.p_WT = Eigen::Vector3d(0.2 + 0.001 * i, 0.1, 0.5 - (i > 25 ? 0.002 * (i - 25) : 0.0));
    s.grip_counts = i < 40 ? 4939 : 4939 - 200 * (i - 39);
    t.samples.push_back(s);
  }
  const std::string out = Fresh("demo_plot_minimal") + ".svg";
  PlotTrace(t, out);
  EXPECT_NE(core::ReadFile(out).find("<svg"), std::string::npos);
}

TEST(TracePlotTest, RejectsAnUnknownExtension) {
  trace::Trace t;
  t.samples.resize(2);
  t.samples[1].t = 1;
  try {
    PlotTrace(t, "out.jpg");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "out.jpg: expected an output file ending in .png or .svg");
  }
}

// a fumbled demonstration is done again with a derived seed; one that fails every attempt names
// each attempt's seed and reason and writes no trace
TEST(GenerateTest, RedoesAFumbledDemonstrationAndReportsEveryAttempt) {
  GenerateOptions o;
  o.scenario = "paper_case";
  o.count = 1;
  o.seed = 77;
  o.out_dir = Fresh("demo_generate_attempts");
  o.profile = "expert";
  o.config.sample_rate_hz = 5.0;
  o.config.phase_timeout = 1.0;  // no phase of a paper_case demonstration takes under 1 s
  o.progress = false;
  o.attempts = 2;
  const GenerateReport report = GenerateTraces(o);
  EXPECT_TRUE(report.written.empty());
  ASSERT_EQ(report.redone.size(), 1u);
  EXPECT_NE(report.redone[0].find("index 0: attempt 1 (seed " +
                                  std::to_string(DemonstrationSeed(77, 0)) + ")"),
            std::string::npos)
      << report.redone[0];
  ASSERT_EQ(report.failures.size(), 1u);
  const std::string retry_seed =
      std::to_string(core::DeriveSeed(DemonstrationSeed(77, 0), "retry1", "demo"));
  EXPECT_NE(report.failures[0].find("attempt 2 (seed " + retry_seed + ")"), std::string::npos)
      << report.failures[0];
  EXPECT_FALSE(fs::exists(o.out_dir + "/paper_case_0000.csv"));

  o.attempts = 0;
  try {
    GenerateTraces(o);
    FAIL() << "attempts 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("attempts: expected a number >= 1; got 0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rpd::demo
