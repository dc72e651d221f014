#pragma once

// Runs an experiment: cells x trials, each trial's seed derived from (experiment seed, cell key,
// trial index), trials in parallel on `jobs` threads, every finished trial stored at once in its
// own transaction. A rerun skips stored trials (resume); a changed config is refused unless
// `fresh`. `--shard I/N` runs every N-th trial (global order: cell-major) into its own database for
// `rpd merge`; under MPI the trials are spread over ranks and rank 0 writes. Whatever the jobs,
// shards or ranks, the stored metrics are identical.
//
// Where trials run. Without limits, on `jobs` threads of this process: they share the pipeline
// cache, so a cell's segmenter trains once. With --max-trial-seconds or --max-trial-memory, in
// `jobs` child processes (forked workers, each running one trial at a time and keeping its own
// cache, so each worker trains a cell's segmenter once for itself; trials go preferably to a worker
// that already ran their cell): a thread can be neither stopped nor held to a memory bound, a
// process can. The parent kills a worker whose trial runs past the time limit (checked every
// 50 ms) or whose resident memory (VmRSS, caches of earlier trials included) grows past the
// memory limit (polled every 50 ms, so a fast allocation overshoots by what it adds in that time),
// records the trial crashed with an error starting "timeout: " or "memory: ", and starts a new
// worker; a worker that dies otherwise (a segmentation fault) records "the trial's process died:
// ...". The results do not depend on where trials ran: with and without limits (none hit), and
// whatever the jobs, the stored metrics are identical. A trial close to a limit may pass in one
// run and be stopped in another: limits are a safety net, not part of the results.
//
// Signals (RunOptions::handle_signals, set by `rpd run`; not under MPI, where mpirun handles
// them): the first SIGINT or SIGTERM stops scheduling trials; the running ones finish (bounded by
// --max-trial-seconds when given) and are stored; RunExperiment then returns with
// RunSummary::stopped_by set. A second signal abandons the running trials at once: the process
// exits with 128 + the signal after printing the rerun command; their results are lost and they
// run again on resume. Either way every stored trial stays (one transaction per trial).
//
// Test-only hook: the environment variable RPD_TEST_TRIAL_HOOK makes chosen trials misbehave
// before they run, for the end-to-end tests of the limits and signals: a comma-separated list of
// CELL/TRIAL:sleep=SECONDS or CELL/TRIAL:allocate=MIB (CELL and TRIAL numbers or *); allocate
// touches MIB MiB, holds it for 0.5 s and frees it. Unset in normal use; a malformed value is a
// ConfigError.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "framework/experiment/experiment_config.h"
#include "framework/experiment/results_db.h"
#include "framework/experiment/trial_result.h"

namespace rpd::experiment {

/// Runs one trial. Expected failures are results inside the TrialResult; an exception marks the
/// trial crashed (recorded with its message) and the run goes on.
using TrialFunction = std::function<TrialResult(const Cell& cell, int trial, std::uint64_t seed)>;

struct RunOptions {
  std::string results_dir;  // results/NAME
  int jobs = 0;             // 0: the machine's cores
  int shard_index = 0;      // 0-based
  int shard_count = 1;
  bool fresh = false;                 // delete stored results first
  bool progress = true;               // a progress bar when stderr is a terminal
  core::Provenance provenance;        // recorded in a new database
  double max_trial_seconds = 0.0;     // > 0: trials in child processes, stopped past this
  std::int64_t max_trial_memory = 0;  // bytes; > 0: trials in child processes, stopped past this
  bool handle_signals = false;        // SIGINT/SIGTERM stop the run (see the file comment)
  std::string rerun_command;          // printed when a second signal abandons the run
};

struct RunSummary {
  int total = 0;    // trials in this run's share
  int skipped = 0;  // already stored
  int ran = 0;
  int crashed = 0;
  int timed_out = 0;      // of crashed: stopped by max_trial_seconds
  int out_of_memory = 0;  // of crashed: stopped by max_trial_memory
  int stopped_by = 0;     // SIGINT or SIGTERM when a signal stopped the run, else 0
  int not_run = 0;        // trials of this run's share left for a rerun
  std::string database;
};

/// The error of a trial stopped by a limit starts with one of these.
inline constexpr std::string_view kTimeoutError = "timeout: ";
inline constexpr std::string_view kMemoryError = "memory: ";

/// Bytes of a memory size such as "512M", "2G", "1.5GiB" or "1048576" (K, M, G, T: powers of
/// 1024, optionally followed by "B" or "iB"); at least 1 MiB. Throws ConfigError naming `what`.
std::int64_t ParseMemorySize(const std::string& text, std::string_view what);

/// The seed of trial `trial` of `cell`: DeriveSeed(experiment seed, "CELLKEY/trial/T", "trial").
std::uint64_t TrialSeed(const Experiment& experiment, const Cell& cell, int trial);

/// The database a run writes: results_dir/results.sqlite, or results_dir/shard-I-of-N.sqlite
/// (checked to lie inside results_dir: core::JoinUnder).
std::string DatabasePath(const RunOptions& options);

/// Runs every trial of this process's share that is not stored yet. Writes the resolved configs
/// (results_dir/config.yaml, the file as given; results_dir/cells/CELL.yaml resolved) beside it.
/// Every path it writes is checked to lie inside results_dir before anything is written.
/// Throws ConfigError when stored results belong to a different config (and !fresh), or for a
/// path that would leave results_dir.
RunSummary RunExperiment(const Experiment& experiment, const TrialFunction& run_trial,
                         const RunOptions& options);

/// Merges results_dir/shard-*-of-N.sqlite into results_dir/results.sqlite; returns trials copied.
/// The merged database must lie inside results_dir (no symbolic link out of it).
int MergeShards(const std::string& results_dir);

/// Whether this process was started by mpirun with more than one rank (and rpd has MPI).
bool UnderMpi();  // MpiContext::Get().size > 1

}  // namespace rpd::experiment
