#pragma once

// Runs an experiment: cells x trials, each trial's seed derived from (experiment seed, cell key,
// trial index), trials in parallel on `jobs` threads, every finished trial stored at once in its
// own transaction. A rerun skips stored trials (resume); a changed config is refused unless
// `fresh`. `--shard I/N` runs every N-th trial (global order: cell-major) into its own database for
// `rpd merge`; under MPI the trials are spread over ranks and rank 0 writes. Whatever the jobs,
// shards or ranks, the stored metrics are identical.

#include <cstdint>
#include <functional>
#include <string>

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
  bool fresh = false;           // delete stored results first
  bool progress = true;         // a progress bar when stderr is a terminal
  core::Provenance provenance;  // recorded in a new database
};

struct RunSummary {
  int total = 0;    // trials in this run's share
  int skipped = 0;  // already stored
  int ran = 0;
  int crashed = 0;
  std::string database;
};

/// The seed of trial `trial` of `cell`: DeriveSeed(experiment seed, "CELLKEY/trial/T", "trial").
std::uint64_t TrialSeed(const Experiment& experiment, const Cell& cell, int trial);

/// The database a run writes: results_dir/results.sqlite, or results_dir/shard-I-of-N.sqlite.
std::string DatabasePath(const RunOptions& options);

/// Runs every trial of this process's share that is not stored yet. Writes the resolved configs
/// (results_dir/config.yaml, the file as given; results_dir/cells/CELL.yaml resolved) beside it.
/// Throws ConfigError when stored results belong to a different config (and !fresh).
RunSummary RunExperiment(const Experiment& experiment, const TrialFunction& run_trial,
                         const RunOptions& options);

/// Merges results_dir/shard-*-of-N.sqlite into results_dir/results.sqlite; returns trials copied.
int MergeShards(const std::string& results_dir);

/// Whether this process was started by mpirun with more than one rank (and rpd has MPI).
bool UnderMpi();  // MpiContext::Get().size > 1

}  // namespace rpd::experiment
