#pragma once

// The results database results/NAME/results.sqlite (schema in experiments/README.md):
//   meta(key, value)               schema_version, experiment, config (the file text), created
//   provenance(name, value)        framework version, git revision, libraries, host, build type
//   cells(cell, key, parameters, config)           the sweep grid; config = resolved YAML
//   trials(cell, trial, seed, world_seed, status, error, wall_seconds)   status: ok | crashed;
//                                  world_seed: the seed of the trial's test worlds (`rpd worlds`)
//   metrics(cell, trial, system, name, value)
//   dialog_cost(cell, trial, system, questions, items, corrections)
//   failures(cell, trial, system, seq, world, class, reason)
// One transaction per finished trial, so a killed run loses nothing that finished.

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/provenance.h"
#include "framework/experiment/experiment_config.h"
#include "framework/experiment/trial_result.h"

struct sqlite3;

namespace rpd::experiment {

inline constexpr int kResultsSchemaVersion = 2;

/// A finished trial as stored.
struct StoredTrial {
  int cell = 0;
  int trial = 0;
  std::uint64_t seed = 0;
  TrialResult result;
};

class ResultsDb {
 public:
  /// Opens (creating if needed) the database at `path`. Throws IoError naming the path, and
  /// ConfigError for a database of another schema version.
  explicit ResultsDb(const std::string& path, bool read_only = false);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  /// Records the experiment, its cells and provenance in a fresh database, or checks that an
  /// existing one holds the same experiment: a cell whose resolved config differs, or a different
  /// experiment name, throws ConfigError ("... changed; rerun with --fresh to start over"). A
  /// difference in `report:` only (how results are shown) keeps the results and stores the new
  /// settings and config text.
  void InitializeOrCheck(const Experiment& experiment, const core::Provenance& provenance);

  /// Copies the experiment record (meta, provenance, cells) of `other` into this database if it
  /// has none; otherwise checks that both hold the same config (ConfigError if not).
  void InitializeFrom(const ResultsDb& other);

  /// (cell, trial) pairs already stored.
  std::set<std::pair<int, int>> FinishedTrials() const;

  /// Stores one trial in one transaction. Throws IoError on failure (nothing of the trial stays).
  void StoreTrial(int cell, int trial, std::uint64_t seed, const TrialResult& result);

  /// Every stored trial, ordered by (cell, trial).
  std::vector<StoredTrial> Trials() const;
  /// Cells as stored: (index, key, parameters as (path, value)).
  struct StoredCell {
    int index = 0;
    std::string key;
    std::vector<std::pair<std::string, std::string>> parameters;
    std::string config;
  };
  std::vector<StoredCell> Cells() const;
  std::string Meta(const std::string& key) const;
  core::Provenance Provenance() const;

  const std::string& path() const { return path_; }

  /// Copies every trial of `other` into this database (which must hold the same experiment).
  /// Returns the number of trials copied; a trial present in both must be identical.
  int MergeFrom(const ResultsDb& other);

 private:
  void Exec(const std::string& sql) const;
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace rpd::experiment
