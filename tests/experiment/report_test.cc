#include "framework/experiment/report.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/demo/trace_plot.h"
#include "framework/experiment/plot.h"

namespace rpd::experiment {
namespace {

TEST(ReportTest, StudentQuantilesMatchTables) {
  // two-sided 95 % critical values from standard tables
  EXPECT_NEAR(StudentT975(1), 12.706, 1e-3);
  EXPECT_NEAR(StudentT975(2), 4.303, 1e-3);
  EXPECT_NEAR(StudentT975(5), 2.571, 1e-3);
  EXPECT_NEAR(StudentT975(10), 2.228, 1e-3);
  EXPECT_NEAR(StudentT975(30), 2.042, 1e-3);
  EXPECT_NEAR(StudentT975(1000), 1.962, 1e-3);
}

TEST(ReportTest, SummarizeByHand) {
  const Summary s = Summarize({1.0, 2.0, 6.0});
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  // sd = sqrt(((4 + 1 + 9) / 2)) = sqrt(7); ci = t(2) sd / sqrt(3)
  EXPECT_NEAR(s.ci95, 4.302653 * std::sqrt(7.0) / std::sqrt(3.0), 1e-5);
  EXPECT_EQ(s.n, 3);
  EXPECT_EQ(Summarize({5.0}).ci95, 0.0);
  EXPECT_EQ(Summarize({}).n, 0);
}

// a database with fixed contents: two cells, two systems, hand-chosen metrics
std::string MakeDb() {
  // one folder per test: CTest runs the tests of this file in parallel processes
  const std::string dir = testing::TempDir() + "/rpd_report_test_" +
                          testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Experiment e = ParseExperiment(
      "name: report\ntrials: 3\noracle: {kind: noisy}\nbaselines: [full, no_dialog]\n"
      "sweep: {oracle.error_rate: [0, 0.1]}\n",
      "report.yaml");
  ResultsDb db(dir + "/results.sqlite");
  db.InitializeOrCheck(e, {{"rpd", "test"}});
  const double success[2][3] = {{1, 1, 1}, {1, 0, 1}};
  for (int c = 0; c < 2; ++c) {
    for (int t = 0; t < 3; ++t) {
      TrialResult r;
      for (const char* system : {"full", "no_dialog"}) {
        SystemResult s;
        s.system = system;
        s.metrics["success"] = success[c][t];
        s.metrics["path_length_m"] = 1.0 + 0.25 * t + c;
        if (success[c][t] == 0)
          s.failures.push_back({"w3", "goal_not_reached", "cyl2 not in shelf10"});
        if (std::string(system) == "no_dialog")
          s.failures.push_back({"w1", "needless", "x, \"y\""});
        r.systems.push_back(s);
      }
      r.world_seed = 18446744073709551000ull + static_cast<std::uint64_t>(10 * c + t);
      db.StoreTrial(c, t, 100 + t, r);
    }
  }
  return dir + "/results.sqlite";
}

void CheckGolden(const std::string& text, const std::string& name) {
  const std::string path = std::string(RPD_SOURCE_DIR) + "/tests/data/experiment/" + name;
  if (std::getenv("RPD_UPDATE_GOLDEN")) core::WriteFileAtomically(path, text);
  EXPECT_EQ(text, core::ReadFile(path)) << "golden file " << path;
}

TEST(ReportTest, MarkdownGolden) {
  const ResultsDb db(MakeDb(), true);
  CheckGolden(FormatTable(BuildTable(db), "md"), "table.md");
}

TEST(ReportTest, CsvGolden) {
  const ResultsDb db(MakeDb(), true);
  CheckGolden(FormatTable(BuildTable(db), "csv"), "table.csv");
}

TEST(ReportTest, LatexGolden) {
  const ResultsDb db(MakeDb(), true);
  CheckGolden(FormatTable(BuildTable(db), "latex"), "table.tex");
}

// one row per trial with its seed and world seed (the largest seeds survive the database)
TEST(ReportTest, TrialsGolden) {
  const ResultsDb db(MakeDb(), true);
  CheckGolden(FormatTrials(db, "md"), "trials.md");
  CheckGolden(FormatTrials(db, "csv"), "trials.csv");
  EXPECT_EQ(db.Trials()[4].result.world_seed, 18446744073709551011ull);
  EXPECT_THROW(FormatTrials(db, "latex"), ConfigError);
}

TEST(ReportTest, TableValues) {
  const ResultsDb db(MakeDb(), true);
  const Table t = BuildTable(db);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.group_by, std::vector<std::string>{"oracle.error_rate"});
  EXPECT_EQ(t.rows[2].group[0], "0.1");
  EXPECT_EQ(t.rows[2].system, "full");
  EXPECT_NEAR(t.rows[2].metrics.at("success").mean, 2.0 / 3.0, 1e-12);
  EXPECT_EQ(t.rows[2].failures, 1);
  EXPECT_EQ(t.rows[3].failure_classes.at("needless"), 3);
}

TEST(PlotTest, WritesPngAndSvgPerMetric) {
  if (!demo::PlottingAvailable()) GTEST_SKIP() << "built without PLplot";
  const ResultsDb db(MakeDb(), true);
  const std::string dir = testing::TempDir() + "/rpd_plot_test";
  std::filesystem::remove_all(dir);
  const auto files = PlotTable(BuildTable(db), dir, "report");
  ASSERT_EQ(files.size(), 4u);  // two metrics, PNG and SVG
  for (const auto& f : files) EXPECT_GT(std::filesystem::file_size(f), 1000u) << f;
  const std::string svg = core::ReadFile(dir + "/success.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
}

TEST(ReportTest, UnknownFormatIsAnError) {
  EXPECT_THROW(FormatTable(Table{}, "html"), ConfigError);
}

}  // namespace
}  // namespace rpd::experiment
