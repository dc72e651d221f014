// The runner with a synthetic trial function: a deterministic function of the trial seed (its
// metrics are drawn from the trial's own stream), so that resume, jobs, shards and crash handling
// can be checked exactly without the robot pipeline.

#include "framework/experiment/runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/random.h"
#include "framework/experiment/report.h"

namespace rpd::experiment {
namespace {

namespace fs = std::filesystem;

TrialResult SyntheticTrial(const Cell& cell, int trial, std::uint64_t seed) {
  if (cell.config.oracle.error_rate > 0.25 && trial == 1) {
    throw std::runtime_error("synthetic crash");
  }
  core::RandomGenerator rng(core::DeriveSeed(seed, "", "metrics"));
  TrialResult r;
  for (const std::string& system : cell.config.baselines) {
    SystemResult s;
    s.system = system;
    s.metrics["success"] = core::Bernoulli(rng, 1.0 - cell.config.oracle.error_rate) ? 1.0 : 0.0;
    s.metrics["path_length"] = core::Uniform(rng, 1.0, 2.0);
    s.dialog_cost = {3, static_cast<int>(core::UniformInt(rng, 1, 9)), 0};
    if (s.metrics["success"] == 0.0)
      s.failures.push_back({"world0", "goal_not_reached", "synthetic"});
    r.systems.push_back(s);
  }
  return r;
}

const char* kConfig = R"(name: synthetic
seed: 7
trials: 4
baselines: [full, no_dialog]
oracle: {kind: noisy}
sweep:
  oracle.error_rate: [0.0, 0.2, 0.3]
)";

std::string Dir(const std::string& name) {
  const std::string d = testing::TempDir() + "/rpd_runner_" + name;
  fs::remove_all(d);
  return d;
}

// every stored trial without wall times, for exact comparison
std::vector<std::tuple<int, int, std::uint64_t, bool, std::string, std::vector<SystemResult>>>
Contents(const std::string& db_path) {
  ResultsDb db(db_path, true);
  std::vector<std::tuple<int, int, std::uint64_t, bool, std::string, std::vector<SystemResult>>>
      out;
  for (const auto& t : db.Trials()) {
    out.emplace_back(t.cell, t.trial, t.seed, t.result.crashed, t.result.error, t.result.systems);
  }
  return out;
}

TEST(RunnerTest, RunsEveryTrialAndRecordsCrashes) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions o;
  o.results_dir = Dir("all");
  o.jobs = 2;
  const RunSummary s = RunExperiment(e, SyntheticTrial, o);
  EXPECT_EQ(s.total, 12);
  EXPECT_EQ(s.ran, 12);
  EXPECT_EQ(s.crashed, 1);
  const auto contents = Contents(s.database);
  ASSERT_EQ(contents.size(), 12u);
  EXPECT_EQ(std::get<4>(contents[9]), "synthetic crash");  // cell 2, trial 1
  EXPECT_TRUE(fs::exists(o.results_dir + "/config.yaml"));
  EXPECT_TRUE(fs::exists(o.results_dir + "/cells/2.yaml"));
}

TEST(RunnerTest, SeedsDependOnCellKeyAndTrialOnly) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  const Experiment more =
      ParseExperiment(std::string(kConfig).replace(std::string(kConfig).find("[0.0, 0.2, 0.3]"), 15,
                                                   "[0.1, 0.0, 0.2, 0.3]"),
                      "synthetic.yaml");
  EXPECT_EQ(TrialSeed(e, e.cells[0], 3), TrialSeed(more, more.cells[1], 3));
  EXPECT_NE(TrialSeed(e, e.cells[0], 3), TrialSeed(e, e.cells[0], 2));
}

TEST(RunnerTest, OneAndTwoJobsGiveIdenticalResults) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions one, two;
  one.results_dir = Dir("jobs1");
  one.jobs = 1;
  two.results_dir = Dir("jobs2");
  two.jobs = 2;
  EXPECT_EQ(Contents(RunExperiment(e, SyntheticTrial, one).database),
            Contents(RunExperiment(e, SyntheticTrial, two).database));
}

TEST(RunnerTest, TwoShardsMergedEqualOneRun) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions whole;
  whole.results_dir = Dir("whole");
  const auto reference = Contents(RunExperiment(e, SyntheticTrial, whole).database);
  RunOptions shard;
  shard.results_dir = Dir("shards");
  shard.shard_count = 2;
  for (int i = 0; i < 2; ++i) {
    shard.shard_index = i;
    const RunSummary s = RunExperiment(e, SyntheticTrial, shard);
    EXPECT_EQ(s.total, 6);
  }
  EXPECT_EQ(MergeShards(shard.results_dir), 12);
  EXPECT_EQ(Contents(shard.results_dir + "/results.sqlite"), reference);
  EXPECT_EQ(MergeShards(shard.results_dir), 0);  // merging again copies nothing
}

TEST(RunnerTest, ResumeSkipsFinishedTrials) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions o;
  o.results_dir = Dir("resume");
  RunExperiment(e, SyntheticTrial, o);
  const RunSummary again = RunExperiment(e, SyntheticTrial, o);
  EXPECT_EQ(again.skipped, 12);
  EXPECT_EQ(again.ran, 0);
}

TEST(RunnerTest, KilledRunResumesToTheSameResults) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions reference_options;
  reference_options.results_dir = Dir("uninterrupted");
  const auto reference = Contents(RunExperiment(e, SyntheticTrial, reference_options).database);

  RunOptions o;
  o.results_dir = Dir("killed");
  o.jobs = 1;
  o.progress = false;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // the child is killed with SIGKILL by itself after its fifth trial has been stored
    int done = 0;
    const TrialFunction killer = [&](const Cell& c, int t, std::uint64_t s) {
      if (++done == 6) ::kill(::getpid(), SIGKILL);
      return SyntheticTrial(c, t, s);
    };
    RunExperiment(e, killer, o);
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  EXPECT_EQ(ResultsDb(DatabasePath(o), true).FinishedTrials().size(), 5u);
  const RunSummary resumed = RunExperiment(e, SyntheticTrial, o);
  EXPECT_EQ(resumed.skipped, 5);
  EXPECT_EQ(resumed.ran, 7);
  EXPECT_EQ(Contents(resumed.database), reference);
}

TEST(RunnerTest, ChangedConfigIsRefusedUnlessFresh) {
  RunOptions o;
  o.results_dir = Dir("changed");
  RunExperiment(ParseExperiment(kConfig, "synthetic.yaml"), SyntheticTrial, o);
  std::string changed = kConfig;
  changed.replace(changed.find("trials: 4"), 9, "trials: 5");
  const Experiment e2 = ParseExperiment(changed, "synthetic.yaml");
  try {
    RunExperiment(e2, SyntheticTrial, o);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cell 0 (oracle.error_rate=0.0) changed since its "
                                               "results were stored; rerun with --fresh"));
  }
  o.fresh = true;
  EXPECT_EQ(RunExperiment(e2, SyntheticTrial, o).ran, 15);
}

TEST(RunnerTest, BadShardIsAConfigError) {
  RunOptions o;
  o.results_dir = Dir("badshard");
  o.shard_index = 2;
  o.shard_count = 2;
  EXPECT_THROW(RunExperiment(ParseExperiment(kConfig, "x.yaml"), SyntheticTrial, o), ConfigError);
}

}  // namespace
}  // namespace rpd::experiment
