// The runner with a synthetic trial function: a deterministic function of the trial seed (its
// metrics are drawn from the trial's own stream), so that resume, jobs, shards and crash handling
// can be checked exactly without the robot pipeline.

#include "framework/experiment/runner.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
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

// a resumed run does not rewrite config.yaml and cells/*.yaml when they did not change: a kill -9
// at its start-up (bench/experiment/soak.sh found it) left their temporaries behind
TEST(RunnerTest, ResumeLeavesUnchangedConfigFilesAlone) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions o;
  o.results_dir = Dir("resume_files");
  RunExperiment(e, SyntheticTrial, o);
  const auto inode = [](const std::string& path) {
    struct stat st {};
    EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
    return st.st_ino;
  };
  const std::vector<std::string> files = {o.results_dir + "/config.yaml",
                                          o.results_dir + "/cells/0.yaml",
                                          o.results_dir + "/cells/2.yaml"};
  std::vector<ino_t> before;
  for (const auto& f : files) before.push_back(inode(f));
  RunExperiment(e, SyntheticTrial, o);
  for (std::size_t i = 0; i < files.size(); ++i) EXPECT_EQ(inode(files[i]), before[i]) << files[i];
  // a changed report: section is taken over and written
  const Experiment restyled = ParseExperiment(
      std::string(kConfig) + "report: {headline: [success_rate]}\n", "synthetic.yaml");
  RunExperiment(restyled, SyntheticTrial, o);
  EXPECT_NE(inode(files[0]), before[0]);
  EXPECT_NE(inode(files[1]), before[1]);
  EXPECT_THAT(core::ReadFile(files[0]), ::testing::HasSubstr("headline: [success_rate]"));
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

// ---- limits: trials in child processes ----

RunOptions Limited(const std::string& name, int jobs) {
  RunOptions o;
  o.results_dir = Dir(name);
  o.jobs = jobs;
  o.progress = false;
  o.max_trial_seconds = 60;
  o.max_trial_memory = std::int64_t{8} << 30;
  return o;
}

TEST(RunnerTest, LimitsNotHitGiveTheSameResultsAsThreads) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions threads;
  threads.results_dir = Dir("threads");
  threads.jobs = 1;
  const auto reference = Contents(RunExperiment(e, SyntheticTrial, threads).database);
  for (int jobs : {1, 3}) {
    const RunSummary s =
        RunExperiment(e, SyntheticTrial, Limited("children" + std::to_string(jobs), jobs));
    EXPECT_EQ(s.ran, 12);
    EXPECT_EQ(s.crashed, 1);  // the synthetic crash, recorded by the child like by a thread
    EXPECT_EQ(Contents(s.database), reference) << jobs << " jobs";
  }
}

TEST(RunnerTest, ATrialPastItsTimeIsRecordedAndTheRunGoesOn) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions o = Limited("timeout", 2);
  o.max_trial_seconds = 1.0;
  const TrialFunction sleeper = [](const Cell& c, int t, std::uint64_t s) {
    if (c.index == 1 && t == 2) std::this_thread::sleep_for(std::chrono::seconds(60));
    return SyntheticTrial(c, t, s);
  };
  const auto start = std::chrono::steady_clock::now();
  const RunSummary s = RunExperiment(e, sleeper, o);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_EQ(s.ran, 12);
  EXPECT_EQ(s.crashed, 2);
  EXPECT_EQ(s.timed_out, 1);
  const auto contents = Contents(s.database);
  ASSERT_EQ(contents.size(), 12u);
  EXPECT_TRUE(std::get<3>(contents[6]));  // cell 1, trial 2
  EXPECT_EQ(std::get<4>(contents[6]),
            "timeout: the trial ran longer than --max-trial-seconds 1 and was stopped");
  // every other trial as without limits
  RunOptions threads;
  threads.results_dir = Dir("timeout_reference");
  auto reference = Contents(RunExperiment(e, SyntheticTrial, threads).database);
  reference[6] = contents[6];
  EXPECT_EQ(contents, reference);
}

TEST(RunnerTest, ATrialPastItsMemoryIsRecordedAndTheRunGoesOn) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions o = Limited("memory", 2);
  o.max_trial_memory = std::int64_t{256} << 20;
  const TrialFunction hog = [](const Cell& c, int t, std::uint64_t s) {
    if (c.index == 0 && t == 3) {
      // 3 GiB touched page by page: far past the limit, stopped long before the end
      std::vector<std::unique_ptr<char[]>> blocks;
      for (int i = 0; i < 192; ++i) {
        blocks.emplace_back(new char[16 << 20]);
        volatile char* p = blocks.back().get();
        for (int k = 0; k < (16 << 20); k += 4096) p[k] = 1;
      }
    }
    return SyntheticTrial(c, t, s);
  };
  const RunSummary s = RunExperiment(e, hog, o);
  EXPECT_EQ(s.ran, 12);
  EXPECT_EQ(s.out_of_memory, 1);
  const auto contents = Contents(s.database);
  EXPECT_EQ(std::get<4>(contents[3]),
            "memory: the trial's process grew past --max-trial-memory 256M resident and was "
            "stopped");
}

TEST(RunnerTest, ATrialProcessThatDiesIsRecorded) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  const TrialFunction aborts = [](const Cell& c, int t, std::uint64_t s) {
    if (c.index == 2 && t == 0) std::abort();
    return SyntheticTrial(c, t, s);
  };
  const RunSummary s = RunExperiment(e, aborts, Limited("dies", 2));
  EXPECT_EQ(s.ran, 12);
  EXPECT_EQ(s.crashed, 2);  // the abort and the synthetic crash
  EXPECT_THAT(std::get<4>(Contents(s.database)[8]),
              ::testing::StartsWith("the trial's process died: Aborted"));
}

// ---- signals ----

TEST(RunnerTest, SignalStopsSchedulingAndResumeGivesTheSameResults) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions reference_options;
  reference_options.results_dir = Dir("signal_reference");
  const auto reference = Contents(RunExperiment(e, SyntheticTrial, reference_options).database);
  for (const bool children : {false, true}) {
    for (const int sig : {SIGTERM, SIGINT}) {
      RunOptions o = children ? Limited("signal_children", 1) : RunOptions{};
      if (!children) o.results_dir = Dir("signal_threads");
      o.jobs = 1;
      o.progress = false;
      o.handle_signals = true;
      // in a child process the trial signals the run's process (its parent)
      const pid_t run = ::getpid();
      const TrialFunction signalling = [run, sig](const Cell& c, int t, std::uint64_t s) {
        if (c.index == 1 && t == 1) ::kill(run, sig);
        return SyntheticTrial(c, t, s);
      };
      const RunSummary s = RunExperiment(e, signalling, o);
      EXPECT_EQ(s.stopped_by, sig);
      // the signalling trial finishes and is stored, nothing after it starts; threads take the
      // trial-major order (0,0) (1,0) (2,0) (0,1) (1,1), the one worker process keeps to the
      // cells it ran: (0,0) (0,1) (0,2) (0,3) (1,0) (1,1)
      const int stored = children ? 6 : 5;
      EXPECT_EQ(s.ran, stored) << children;
      EXPECT_EQ(s.not_run, 12 - stored);
      EXPECT_EQ(ResultsDb(s.database, true).FinishedTrials().size(), static_cast<size_t>(stored));
      const RunSummary resumed = RunExperiment(e, SyntheticTrial, o);
      EXPECT_EQ(resumed.stopped_by, 0);
      EXPECT_EQ(resumed.skipped, stored);
      EXPECT_EQ(Contents(resumed.database), reference);
      // the handlers are gone after the run: the default action is back
      struct sigaction now {};
      ::sigaction(sig, nullptr, &now);
      EXPECT_EQ(now.sa_handler, SIG_DFL);
    }
  }
}

TEST(RunnerTest, MemorySizes) {
  EXPECT_EQ(ParseMemorySize("512M", "m"), std::int64_t{512} << 20);
  EXPECT_EQ(ParseMemorySize("2G", "m"), std::int64_t{2} << 30);
  EXPECT_EQ(ParseMemorySize("1.5GiB", "m"), std::int64_t{3} << 29);
  EXPECT_EQ(ParseMemorySize("1048576", "m"), std::int64_t{1} << 20);
  EXPECT_EQ(ParseMemorySize("4096k", "m"), std::int64_t{4} << 20);
  for (const char* bad : {"", "G", "-1G", "12X", "0", "100", "nanG", "1e30T"}) {
    try {
      ParseMemorySize(bad, "--max-trial-memory");
      ADD_FAILURE() << bad;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("--max-trial-memory: expected a memory size"));
    }
  }
}

TEST(RunnerTest, BadTestHookIsAConfigError) {
  ::setenv("RPD_TEST_TRIAL_HOOK", "0/1:nap=3", 1);
  RunOptions o;
  o.results_dir = Dir("badhook");
  EXPECT_THROW(RunExperiment(ParseExperiment(kConfig, "x.yaml"), SyntheticTrial, o), ConfigError);
  ::unsetenv("RPD_TEST_TRIAL_HOOK");
}

TEST(RunnerTest, OutputPathsLeavingTheResultsFolderAreRefused) {
  const Experiment e = ParseExperiment(kConfig, "synthetic.yaml");
  RunOptions o;
  o.results_dir = Dir("links");
  const std::string outside = Dir("links_outside");
  fs::create_directories(o.results_dir);
  fs::create_directories(outside);
  fs::create_directory_symlink(outside, o.results_dir + "/cells");
  try {
    RunExperiment(e, SyntheticTrial, o);
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("cells: 'cells' resolves to " +
                                                   fs::weakly_canonical(outside).string()));
  }
  // nothing was written, neither inside nor outside
  EXPECT_TRUE(fs::is_empty(outside));
  EXPECT_FALSE(fs::exists(o.results_dir + "/results.sqlite"));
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
