#include "framework/experiment/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/core/logging.h"
#include "framework/core/progress.h"
#include "framework/core/random.h"
#include "framework/experiment/mpi_transport.h"

namespace rpd::experiment {

namespace fs = std::filesystem;

std::uint64_t TrialSeed(const Experiment& experiment, const Cell& cell, int trial) {
  return core::DeriveSeed(experiment.base.seed, fmt::format("{}/trial/{}", cell.key, trial),
                          "trial");
}

std::string DatabasePath(const RunOptions& options) {
  if (options.shard_count > 1) {
    return (fs::path(options.results_dir) /
            fmt::format("shard-{}-of-{}.sqlite", options.shard_index, options.shard_count))
        .string();
  }
  return (fs::path(options.results_dir) / "results.sqlite").string();
}

namespace {

struct TrialRef {
  int cell;
  int trial;
};

TrialResult RunGuarded(const TrialFunction& run_trial, const Cell& cell, int trial,
                       std::uint64_t seed) {
  const auto start = std::chrono::steady_clock::now();
  TrialResult result;
  try {
    result = run_trial(cell, trial, seed);
  } catch (const std::exception& e) {
    result = TrialResult{};
    result.crashed = true;
    result.error = e.what();
  }
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.crashed) {
    core::Logger().error("cell {} ({}) trial {} crashed: {}", cell.index, cell.key, trial,
                         result.error);
  }
  return result;
}

// runs `todo` on `jobs` threads; `store` is called under a lock as each trial finishes
void RunLocally(
    const Experiment& experiment, const std::vector<TrialRef>& todo, const TrialFunction& run_trial,
    int jobs, const std::function<void(const TrialRef&, std::uint64_t, const TrialResult&)>& store,
    core::Progress* progress) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr store_error;
  const auto worker = [&] {
    for (;;) {
      const std::size_t i = next++;
      if (i >= todo.size()) return;
      const TrialRef ref = todo[i];
      const Cell& cell = experiment.cells[static_cast<std::size_t>(ref.cell)];
      const std::uint64_t seed = TrialSeed(experiment, cell, ref.trial);
      const TrialResult result = RunGuarded(run_trial, cell, ref.trial, seed);
      std::lock_guard<std::mutex> lock(mutex);
      if (store_error) return;
      try {
        store(ref, seed, result);
      } catch (...) {
        store_error = std::current_exception();
        next = todo.size();
      }
      if (progress) progress->Advance();
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (store_error) std::rethrow_exception(store_error);
}

}  // namespace

RunSummary RunExperiment(const Experiment& experiment, const TrialFunction& run_trial,
                         const RunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count) {
    throw ConfigError(fmt::format("--shard: expected I/N with 0 <= I < N; got {}/{}",
                                  options.shard_index, options.shard_count));
  }
  const MpiContext mpi = MpiContext::Get();
  if (mpi.size > 1 && options.shard_count > 1) {
    throw ConfigError("--shard: cannot be combined with an MPI run");
  }
  RunSummary summary;
  summary.database = DatabasePath(options);
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

  // this process's share of the global (cell-major) trial order
  std::vector<TrialRef> share;
  int global = 0;
  for (const Cell& cell : experiment.cells) {
    for (int t = 0; t < cell.config.trials; ++t, ++global) {
      const int owner_count = mpi.size > 1 ? mpi.size : options.shard_count;
      const int owner_index = mpi.size > 1 ? mpi.rank : options.shard_index;
      if (global % owner_count == owner_index) share.push_back({cell.index, t});
    }
  }

  std::unique_ptr<ResultsDb> db;
  std::string finished_text;
  if (mpi.rank == 0) {
    fs::create_directories(options.results_dir);
    if (options.fresh) {
      for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(summary.database + suffix);
    }
    db = std::make_unique<ResultsDb>(summary.database);
    db->InitializeOrCheck(experiment, options.provenance);
    // the config as given, and each cell's resolved config, beside the results
    core::WriteFileAtomically((fs::path(options.results_dir) / "config.yaml").string(),
                              experiment.text);
    fs::create_directories(fs::path(options.results_dir) / "cells");
    for (const Cell& cell : experiment.cells) {
      core::WriteFileAtomically(
          (fs::path(options.results_dir) / "cells" / fmt::format("{}.yaml", cell.index)).string(),
          fmt::format("# cell {}: {}\n{}", cell.index, cell.key, cell.resolved_yaml));
    }
    for (const auto& [c, t] : db->FinishedTrials()) finished_text += fmt::format("{} {}\n", c, t);
  }
  finished_text = mpi.Broadcast(finished_text);
  std::set<std::pair<int, int>> finished;
  {
    std::istringstream in(finished_text);
    int c = 0, t = 0;
    while (in >> c >> t) finished.emplace(c, t);
  }

  std::vector<TrialRef> todo;
  for (const TrialRef& r : share) {
    if (finished.count({r.cell, r.trial})) {
      ++summary.skipped;
    } else {
      todo.push_back(r);
    }
  }
  summary.total = static_cast<int>(share.size());
  // trial-major order: concurrent workers start different cells, whose segmenter models (trained
  // once per cell and shared by its trials through the pipeline cache) then train in parallel;
  // cell-major order made the second worker wait for the first's training (segmenters.yaml ran
  // slower with 2 jobs than with 1). Results do not depend on the order (per-trial seeds).
  std::stable_sort(todo.begin(), todo.end(), [](const TrialRef& a, const TrialRef& b) {
    return std::make_pair(a.trial, a.cell) < std::make_pair(b.trial, b.cell);
  });

  std::unique_ptr<core::Progress> progress;
  if (options.progress && mpi.rank == 0) {
    progress = std::make_unique<core::Progress>(static_cast<std::int64_t>(todo.size()),
                                                experiment.base.name);
  }
  const auto store = [&](const TrialRef& ref, std::uint64_t seed, const TrialResult& result) {
    ++summary.ran;
    if (result.crashed) ++summary.crashed;
    if (db) {
      db->StoreTrial(ref.cell, ref.trial, seed, result);
    } else {
      mpi.SendResult(ref.cell, ref.trial, seed, TrialResultToJson(result));
    }
  };

  if (mpi.size > 1 && mpi.rank == 0) {
    // rank 0 runs its own share on worker threads while its main thread receives the others'
    int expected_remote = 0;
    {
      int g = 0;
      for (const Cell& cell : experiment.cells) {
        for (int t = 0; t < cell.config.trials; ++t, ++g) {
          if (g % mpi.size != 0 && !finished.count({cell.index, t})) ++expected_remote;
        }
      }
    }
    std::mutex db_mutex;
    std::exception_ptr local_error;
    std::thread local([&] {
      try {
        RunLocally(
            experiment, todo, run_trial, jobs,
            [&](const TrialRef& r, std::uint64_t s, const TrialResult& res) {
              std::lock_guard<std::mutex> lock(db_mutex);
              store(r, s, res);
            },
            progress.get());
      } catch (...) {
        local_error = std::current_exception();
      }
    });
    for (int i = 0; i < expected_remote; ++i) {
      const MpiContext::Received msg = mpi.ReceiveResult();
      const TrialResult result = TrialResultFromJson(msg.json);
      std::lock_guard<std::mutex> lock(db_mutex);
      db->StoreTrial(msg.cell, msg.trial, msg.seed, result);
      if (result.crashed) ++summary.crashed;
    }
    local.join();
    if (local_error) std::rethrow_exception(local_error);
  } else {
    RunLocally(experiment, todo, run_trial, jobs, store, progress.get());
  }
  if (progress) progress->Finish();
  mpi.Barrier();
  return summary;
}

int MergeShards(const std::string& results_dir) {
  // shard-I-of-N.sqlite (parsed by hand: GCC 12 warns falsely inside std::regex under ASan)
  const auto shard_count_of = [](const std::string& name) -> int {
    const std::string prefix = "shard-", middle = "-of-", suffix = ".sqlite";
    if (name.rfind(prefix, 0) != 0 || name.size() <= suffix.size() ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      return -1;
    }
    const std::string core =
        name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    const auto at = core.find(middle);
    if (at == std::string::npos || at == 0) return -1;
    const std::string index = core.substr(0, at), count = core.substr(at + middle.size());
    const auto digits = [](const std::string& t) {
      return !t.empty() &&
             std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    return digits(index) && digits(count) ? std::stoi(count) : -1;
  };
  std::vector<std::string> shards;
  int count = -1;
  if (fs::is_directory(results_dir)) {
    for (const auto& entry : fs::directory_iterator(results_dir)) {
      const int n = shard_count_of(entry.path().filename().string());
      if (n < 0) continue;
      if (count >= 0 && n != count) {
        throw DataError(
            fmt::format("{}: shard files of different counts ({} and {})", results_dir, count, n));
      }
      count = n;
      shards.push_back(entry.path().string());
    }
  }
  if (shards.empty()) {
    throw IoError(fmt::format("{}: no shard-I-of-N.sqlite files to merge", results_dir));
  }
  std::sort(shards.begin(), shards.end());
  const std::string target = (fs::path(results_dir) / "results.sqlite").string();
  ResultsDb out(target);
  int copied = 0;
  for (const std::string& shard : shards) {
    const ResultsDb in(shard, true);
    out.InitializeFrom(in);
    copied += out.MergeFrom(in);
  }
  return copied;
}

bool UnderMpi() { return MpiContext::Get().size > 1; }

}  // namespace rpd::experiment
