#include "framework/experiment/report.h"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/demo/trace_plot.h"
#include "framework/experiment/metric_catalogue.h"
#include "framework/experiment/plot.h"
#include "framework/experiment/report_html.h"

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
  EXPECT_DOUBLE_EQ(s.lo, s.mean - s.ci95);
  EXPECT_DOUBLE_EQ(s.hi, s.mean + s.ci95);
  EXPECT_EQ(s.interval, IntervalKind::kStudentT);
  EXPECT_EQ(s.n, 3);
  EXPECT_EQ(Summarize({5.0}).ci95, 0.0);
  EXPECT_EQ(Summarize({5.0}).interval, IntervalKind::kNone);
  EXPECT_EQ(Summarize({}).n, 0);
}

// Wilson score bounds solved independently: the roots p of (p - k/n)^2 = z^2 p (1 - p) / n,
// computed in Python (tests/experiment/wilson_reference.py); the first four rows are also the
// published values of Newcombe (1998), Stat. Med. 17:857, Table II, method 3 (to 4 decimals).
struct WilsonCase {
  double k, n, lo, hi;
};
constexpr WilsonCase kWilsonCases[] = {
    {81, 263, 0.25528851987827422, 0.36620957698280021},
    {15, 148, 0.062386399530736311, 0.16048724172330797},
    {0, 20, 0.0, 0.1611251580528193},
    {1, 29, 0.006113214292762661, 0.17175521879320282},
    {1, 3, 0.061491944720396242, 0.79234039919795241},
    {0, 1, 0.0, 0.79345068562276255},
    {1, 1, 0.2065493143772375, 1.0},
    {5, 5, 0.56551753521682524, 1.0},
    {0, 5, 0.0, 0.43448246478317465},
    {3, 8, 0.13684428582359742, 0.69425760539737269},
    {20, 24, 0.64146929350300952, 0.93321323671367051},
    {0, 24, 0.0, 0.13797620467498012},
};

TEST(WilsonTest, MatchesAnIndependentComputation) {
  for (const auto& c : kWilsonCases) {
    const WilsonInterval w = Wilson95(c.k, c.n);
    EXPECT_NEAR(w.lo, c.lo, 1e-12) << c.k << "/" << c.n;
    EXPECT_NEAR(w.hi, c.hi, 1e-12) << c.k << "/" << c.n;
  }
  // Newcombe's published 4-decimal values
  EXPECT_NEAR(Wilson95(81, 263).lo, 0.2553, 5e-5);
  EXPECT_NEAR(Wilson95(81, 263).hi, 0.3662, 5e-5);
  EXPECT_NEAR(Wilson95(15, 148).lo, 0.0624, 5e-5);
  EXPECT_NEAR(Wilson95(15, 148).hi, 0.1605, 5e-5);
  EXPECT_NEAR(Wilson95(0, 20).hi, 0.1611, 5e-5);
  EXPECT_NEAR(Wilson95(1, 29).lo, 0.0061, 5e-5);
  EXPECT_NEAR(Wilson95(1, 29).hi, 0.1718, 5e-5);
}

TEST(WilsonTest, EndsAreExactAndEveryIntervalStaysInTheUnitInterval) {
  for (int n = 1; n <= 60; ++n) {
    EXPECT_EQ(Wilson95(0, n).lo, 0.0) << n;
    EXPECT_EQ(Wilson95(n, n).hi, 1.0) << n;
    for (int k = 0; k <= n; ++k) {
      const WilsonInterval w = Wilson95(k, n);
      const double p = static_cast<double>(k) / n;
      EXPECT_GE(w.lo, 0.0);
      EXPECT_LE(w.hi, 1.0);
      EXPECT_LE(w.lo, p);
      EXPECT_GE(w.hi, p);
      // the score interval's centre lies between p and 1/2
      const double centre = 0.5 * (w.lo + w.hi);
      EXPECT_LE(std::abs(centre - 0.5), std::abs(p - 0.5) + 1e-12) << k << "/" << n;
    }
  }
}

TEST(WilsonTest, PooledRatesCountEvents) {
  // trial 1: 1 of 2, trial 2: 4 of 4 -> 5 of 6
  const Summary s = SummarizeRate({0.5, 1.0}, {2, 4});
  EXPECT_TRUE(s.rate);
  EXPECT_EQ(s.successes, 5.0);
  EXPECT_EQ(s.events, 6.0);
  EXPECT_DOUBLE_EQ(s.mean, 5.0 / 6.0);
  EXPECT_EQ(s.interval, IntervalKind::kWilson);
  EXPECT_DOUBLE_EQ(s.lo, Wilson95(5, 6).lo);
  // a trial without events adds nothing; no events at all: undefined
  EXPECT_EQ(SummarizeRate({1.0, 0.5}, {0, 2}).events, 2.0);
  EXPECT_EQ(SummarizeRate({1.0}, {0}).interval, IntervalKind::kNone);
  EXPECT_EQ(FormatSummary(SummarizeRate({1.0}, {0})), "-");
  // one 0/1 outcome per trial
  const Summary t = SummarizeRate({1, 0, 1}, {}, true);
  EXPECT_EQ(t.events, 3.0);
  EXPECT_EQ(t.interval, IntervalKind::kWilson);
  // unknown events per trial: one per trial, marked
  const Summary u = SummarizeRate({1.0, 0.0, 0.0}, {});
  EXPECT_EQ(u.interval, IntervalKind::kWilsonOverTrials);
  EXPECT_EQ(FormatSummary(u), "0.33 [0.06, 0.79]*");
}

TEST(MetricCatalogueTest, RatesHaveRecordedDenominators) {
  const std::vector<std::string> names = MetricNames();
  for (const MetricInfo& m : MetricCatalogue()) {
    EXPECT_FALSE(m.label.empty()) << m.name;
    EXPECT_FALSE(m.help.empty()) << m.name;
    if (!m.denominator.empty()) {
      EXPECT_EQ(m.kind, MetricKind::kRate) << m.name;
      EXPECT_NE(std::find(names.begin(), names.end(), m.denominator), names.end()) << m.name;
    }
  }
  EXPECT_EQ(DefaultHeadline({"worlds", "success_rate_feasible", "dialog_questions"}),
            (std::vector<std::string>{"success_rate_feasible", "dialog_questions"}));
  EXPECT_EQ(DefaultHeadline({"a", "b"}), (std::vector<std::string>{"a", "b"}));
}

// a database with fixed contents: two cells of a numeric sweep, three trials, two systems, hand-
// chosen metrics: rates with recorded events (success_rate over worlds, correct_refusal_rate over
// worlds_infeasible), a 0/1 outcome (induced), a rate without its events (success_rate_feasible),
// values (path_length_m, the dialog cost), and failures
std::string MakeDb() {
  // one folder per test: CTest runs the tests of this file in parallel processes
  const std::string dir = testing::TempDir() + "/rpd_report_test_" +
                          testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Experiment e = ParseExperiment(
      "name: report\ndescription: a hand-made <test> & database\ntrials: 3\n"
      "oracle: {kind: noisy}\nbaselines: [full, no_dialog]\n"
      "sweep: {oracle.error_rate: [0, 0.1]}\n",
      "report.yaml");
  ResultsDb db(dir + "/results.sqlite");
  db.InitializeOrCheck(e, {{"rpd", "test"}, {"host", "example"}});
  const double succeeded[2][3] = {{4, 4, 3}, {2, 0, 4}};  // of 4 worlds
  const double infeasible[2][3] = {{1, 0, 2}, {1, 1, 0}};
  for (int c = 0; c < 2; ++c) {
    for (int t = 0; t < 3; ++t) {
      TrialResult r;
      for (const char* system : {"full", "no_dialog"}) {
        const bool full = std::string(system) == "full";
        SystemResult s;
        s.system = system;
        s.metrics["induced"] = c == 1 && t == 1 && !full ? 0.0 : 1.0;
        s.metrics["worlds"] = 4;
        s.metrics["worlds_infeasible"] = infeasible[c][t];
        s.metrics["success_rate"] = (full ? succeeded[c][t] : 1.0) / 4.0;
        s.metrics["correct_refusal_rate"] = infeasible[c][t] > 0 ? (full ? 1.0 : 0.0) : 1.0;
        s.metrics["success_rate_feasible"] = full ? 1.0 : 0.25;
        s.metrics["path_length_m"] = 1.0 + 0.25 * t + c;
        s.dialog_cost = {full ? 5 + t : 3, full ? 9 : 3, full ? c : 0};
        for (int w = static_cast<int>(full ? succeeded[c][t] : 1.0); w < 4; ++w) {
          s.failures.push_back({fmt::format("world{}", w),
                                w % 2 ? "not_applicable" : "goal_not_reached",
                                "cyl2 not in shelf10 \"x\" <y>"});
        }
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

TEST(ReportTest, HeadlineGoldenFitsOneHundredColumns) {
  const ResultsDb db(MakeDb(), true);
  const std::vector<std::string> headline = HeadlineMetrics(db, {});
  EXPECT_EQ(headline, (std::vector<std::string>{"success_rate_feasible", "correct_refusal_rate",
                                                "dialog_questions"}));
  const std::string md = FormatTable(BuildTable(db, {}, headline), "md", TableStyle::kHeadline);
  CheckGolden(md, "headline.md");
  CheckGolden(FormatTable(BuildTable(db, {}, headline), "latex", TableStyle::kHeadline),
              "headline.tex");
  std::istringstream lines(md);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_LE(line.size(), 100u) << line;  // bytes; "±" counts twice, so columns are fewer
  }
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
  // success of the full system at 0.1: 2 + 0 + 4 of 12 worlds, pooled
  const Summary& s = t.rows[2].metrics.at("success_rate");
  EXPECT_EQ(s.successes, 6.0);
  EXPECT_EQ(s.events, 12.0);
  EXPECT_DOUBLE_EQ(s.mean, 0.5);
  EXPECT_DOUBLE_EQ(s.hi, Wilson95(6, 12).hi);
  // correct refusals over the infeasible worlds only (1 + 1 + 0 of them)
  EXPECT_EQ(t.rows[2].metrics.at("correct_refusal_rate").events, 2.0);
  EXPECT_EQ(t.rows[3].metrics.at("correct_refusal_rate").successes, 0.0);
  // induced: one 0/1 outcome per trial
  EXPECT_EQ(t.rows[3].metrics.at("induced").successes, 2.0);
  EXPECT_EQ(t.rows[3].metrics.at("induced").events, 3.0);
  // no worlds_feasible recorded: over trials
  EXPECT_EQ(t.rows[0].metrics.at("success_rate_feasible").interval,
            IntervalKind::kWilsonOverTrials);
  // values: t intervals; the dialog cost of systems that induced
  EXPECT_EQ(t.rows[2].metrics.at("path_length_m").interval, IntervalKind::kStudentT);
  EXPECT_DOUBLE_EQ(t.rows[2].metrics.at("dialog_questions").mean, 6.0);
  EXPECT_EQ(t.rows[2].failures, 6);
  EXPECT_EQ(t.rows[3].failure_classes.at("not_applicable"), 6);
}

TEST(ReportTest, UnknownMetricIsAnError) {
  const ResultsDb db(MakeDb(), true);
  try {
    BuildTable(db, {}, {"success"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("metric 'success' is not in the results; they hold "
                                         "[induced, worlds, worlds_infeasible,"),
              std::string::npos)
        << e.what();
  }
}

TEST(ReportTest, ChangedReportSettingsKeepTheResults) {
  const std::string path = MakeDb();
  const std::string base =
      "name: report\ndescription: a hand-made <test> & database\ntrials: 3\n"
      "oracle: {kind: noisy}\nbaselines: [full, no_dialog]\n"
      "sweep: {oracle.error_rate: [0, 0.1]}\n";
  {
    ResultsDb db(path);
    db.InitializeOrCheck(ParseExperiment(base + "report: {headline: [success_rate]}\n", "r.yaml"),
                         {});
    EXPECT_EQ(db.Trials().size(), 6u);
    EXPECT_EQ(StoredReportSettings(db).headline, std::vector<std::string>{"success_rate"});
    EXPECT_NE(db.Meta("config").find("headline: [success_rate]"), std::string::npos);
    // anything else that changes is refused
    EXPECT_THROW(db.InitializeOrCheck(ParseExperiment(base + "seed: 2\n", "r.yaml"), {}),
                 ConfigError);
  }
}

TEST(ReportTest, UnknownFormatIsAnError) {
  EXPECT_THROW(FormatTable(Table{}, "html"), ConfigError);
}

TEST(PlotTest, OneFigurePerMetricOfTheKindOfTheSweep) {
  if (!demo::PlottingAvailable()) GTEST_SKIP() << "built without PLplot";
  const ResultsDb db(MakeDb(), true);
  const std::string dir = testing::TempDir() + "/rpd_plot_test";
  std::filesystem::remove_all(dir);
  const Table table = BuildTable(db, {}, HeadlineMetrics(db, {}));
  EXPECT_EQ(FigureKindOf(table), FigureKind::kLinesWithBands);  // oracle.error_rate is numeric
  const auto files = PlotTable(table, dir, "report");
  ASSERT_EQ(files.size(), 6u);  // three headline metrics, PNG and SVG
  for (const auto& f : files) EXPECT_GT(std::filesystem::file_size(f), 1000u) << f;
  const std::string svg = core::ReadFile(dir + "/success_rate_feasible.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
}

TEST(PlotTest, FigureKinds) {
  Table t;
  t.metrics = {"m"};
  TableRow r;
  r.system = "full";
  t.rows = {r};
  EXPECT_EQ(FigureKindOf(t), FigureKind::kBarsPerSystem);
  t.group_by = {"segmenter.kind"};
  t.rows = {r, r};
  t.rows[0].group = {"tdnn"};
  t.rows[1].group = {"foa"};
  EXPECT_EQ(FigureKindOf(t), FigureKind::kGroupedBars);
  t.rows[0].group = {"2"};
  t.rows[1].group = {"10"};
  EXPECT_EQ(FigureKindOf(t), FigureKind::kLinesWithBands);
}

TEST(HtmlReportTest, Base64MatchesRfc4648) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

// every element of the parsed page, depth first
void Collect(const TiXmlElement* e, std::vector<const TiXmlElement*>* out) {
  out->push_back(e);
  for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    Collect(c, out);
  }
}

TEST(HtmlReportTest, PageIsWellFormedXhtmlWithEveryFigureAndWorkingAnchors) {
  const ResultsDb db(MakeDb(), true);
  std::vector<HtmlFigure> figures = {{"success_rate_feasible",
                                      "<svg xmlns=\"http://www.w3.org/"
                                      "2000/svg\" width=\"10\" height="
                                      "\"10\"><rect width=\"5\" height="
                                      "\"5\"/></svg>"},
                                     {"dialog_questions", "<svg/>"}};
  const std::string html = FormatHtmlReport(db, figures);
  TiXmlDocument doc;
  doc.Parse(html.c_str(), nullptr, TIXML_ENCODING_UTF8);
  ASSERT_FALSE(doc.Error()) << doc.ErrorDesc() << " at line " << doc.ErrorRow() << ", column "
                            << doc.ErrorCol();
  const TiXmlElement* root = doc.RootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->Value(), "html");
  ASSERT_NE(root->Attribute("xmlns"), nullptr);
  EXPECT_STREQ(root->Attribute("xmlns"), "http://www.w3.org/1999/xhtml");
  std::vector<const TiXmlElement*> all;
  Collect(root, &all);
  std::set<std::string> ids;
  std::vector<std::string> links;
  int images = 0, trial_rows = 0;
  for (const TiXmlElement* e : all) {
    if (const char* id = e->Attribute("id")) {
      EXPECT_TRUE(ids.insert(id).second) << "duplicate id " << id;
      if (std::string(e->Value()) == "tr" && std::string(id).rfind("trial-", 0) == 0) ++trial_rows;
    }
    if (const char* href = e->Attribute("href")) {
      ASSERT_EQ(href[0], '#') << "a link leaves the page: " << href;
      links.push_back(href + 1);
    }
    // self-contained: nothing loads from elsewhere
    EXPECT_EQ(e->Attribute("srcset"), nullptr);
    EXPECT_STRNE(e->Value(), "script");
    EXPECT_STRNE(e->Value(), "link");
    if (std::string(e->Value()) == "img") {
      const std::string src = e->Attribute("src");
      const std::string prefix = "data:image/svg+xml;base64,";
      ASSERT_EQ(src.rfind(prefix, 0), 0u) << src.substr(0, 40);
      EXPECT_EQ(src.substr(prefix.size()), Base64(figures[static_cast<std::size_t>(images)].svg));
      ++images;
    }
  }
  EXPECT_EQ(images, 2);
  for (const std::string& l : links) EXPECT_TRUE(ids.contains(l)) << "broken anchor #" << l;
  for (const char* section :
       {"headline", "figures", "all-metrics", "failures", "trials", "config", "provenance",
        "class-goal_not_reached", "class-not_applicable", "trial-1-2-full"}) {
    EXPECT_TRUE(ids.contains(section)) << section;
  }
  EXPECT_EQ(trial_rows, 12);  // 6 trials x 2 systems
  // the failure list links to the trial rows
  EXPECT_NE(std::find(links.begin(), links.end(), "trial-1-1-no_dialog"), links.end());
  // text is escaped, the config and provenance are on the page
  EXPECT_NE(html.find("a hand-made &lt;test&gt; &amp; database"), std::string::npos);
  EXPECT_NE(html.find("<th>host</th><td>example</td>"), std::string::npos);
}

}  // namespace
}  // namespace rpd::experiment
