// Writes a small results database for the report page's browser test
// (report_browser_test.py): a numeric sweep (line figures with bands), three systems, rates with
// their events, values, failures of two classes and one crashed trial.
//
//   make_report_fixture DIR      writes DIR/results.sqlite (DIR is created, an old one replaced)

#include <cstdio>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "framework/experiment/results_db.h"

int main(int argc, char** argv) {
  using namespace rpd::experiment;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_report_fixture DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const Experiment e = ParseExperiment(
      "name: browser_fixture\ndescription: the report page's browser test\ntrials: 4\n"
      "oracle: {kind: noisy}\nbaselines: [full, no_dialog, direct_repetition]\n"
      "sweep: {oracle.error_rate: [0, 0.1, 0.2]}\n",
      "browser_fixture.yaml");
  ResultsDb db(dir + "/results.sqlite");
  db.InitializeOrCheck(e, {{"rpd", "fixture"}, {"host", "test"}});
  for (int c = 0; c < 3; ++c) {
    for (int t = 0; t < 4; ++t) {
      TrialResult r;
      if (c == 2 && t == 3) {
        r.crashed = true;
        r.error = "a crash <on purpose> & its message";
        db.StoreTrial(c, t, 1000 + t, r);
        continue;
      }
      for (const char* system : {"full", "no_dialog", "direct_repetition"}) {
        const std::string name = system;
        SystemResult s;
        s.system = name;
        const int feasible = 6, infeasible = 2;
        const int succeeded = name == "full" ? 6 - c - (t % 2) : 0;
        const int refused = name == "direct_repetition" ? t % 2 : 2;
        if (name != "direct_repetition") {
          s.metrics["induced"] = 1.0;
          s.dialog_cost = {name == "full" ? 7 + c : 8, 9, c};
        }
        s.metrics["worlds"] = feasible + infeasible;
        s.metrics["worlds_feasible"] = feasible;
        s.metrics["worlds_infeasible"] = infeasible;
        s.metrics["success_rate_feasible"] = static_cast<double>(succeeded) / feasible;
        s.metrics["correct_refusal_rate"] = static_cast<double>(refused) / infeasible;
        s.metrics["path_length_m"] = 1.2 + 0.1 * t;
        for (int w = succeeded; w < feasible; ++w) {
          s.failures.push_back({fmt::format("world{}", w),
                                w % 2 ? "not_applicable" : "goal_not_reached",
                                "cyl2 is not in shelf10"});
        }
        r.systems.push_back(s);
      }
      db.StoreTrial(c, t, 1000 + t, r);
    }
  }
  std::printf("%s/results.sqlite\n", dir.c_str());
  return 0;
}
