#pragma once

// What one trial produces: per compared system (full, direct_repetition, no_dialog), its metrics,
// dialog cost and failures. Metrics are deterministic functions of (config, seed): wall-clock
// times are kept apart (TrialResult::wall_seconds) so that results compare exactly between runs.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rpd::experiment {

struct DialogCost {
  int questions = 0;
  int items = 0;
  int corrections = 0;
  bool operator==(const DialogCost&) const = default;
};

/// A failed outcome (an expected one: a result to count, not a crash).
struct Failure {
  std::string world;   // test world name, or empty
  std::string kind;    // class: ik_unreachable, not_applicable, goal_not_reached, ...
  std::string reason;  // human-readable detail
  bool operator==(const Failure&) const = default;
};

struct SystemResult {
  std::string system;
  std::map<std::string, double> metrics;
  DialogCost dialog_cost;
  std::vector<Failure> failures;
  bool operator==(const SystemResult&) const = default;
};

struct TrialResult {
  bool crashed = false;  // the trial threw unexpectedly; `error` says what
  std::string error;
  std::vector<SystemResult> systems;
  /// The seed of the trial's test worlds (experiment::TrialWorldSeed; 0 from a trial function
  /// that draws none): `rpd worlds --seed` with it writes the worlds the trial scored on.
  std::uint64_t world_seed = 0;
  double wall_seconds = 0.0;  // not compared
};

/// JSON text of a result (for MPI transport and debugging) and back; throws DataError.
std::string TrialResultToJson(const TrialResult& result);
TrialResult TrialResultFromJson(const std::string& json);

}  // namespace rpd::experiment
