#pragma once

// One trial of an experiment, end to end (DESIGN.md section 1): generate the test demonstration on
// the simulated PUMA (demo), segment it (analysis; the segmenter is trained once on the training
// demonstrations and shared by every trial that needs the same model), induce a plan with the
// oracle (induction + oracles), check it on the demonstration's world, execute it in varied test
// worlds (execution), and compute every metric, for each compared system:
//   full               the configured segmenter and oracle;
//   no_dialog          the same input, the accept_all oracle (induction without dialog);
//   direct_repetition  the demonstrated BO frames replayed unchanged.
// Deterministic in (cell config, trial seed): every random choice draws from a stream derived
// from the trial seed, and shared models from the experiment seed.

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "framework/experiment/experiment_config.h"
#include "framework/experiment/trial_result.h"

namespace rpd::experiment {

/// Models, scenarios and robots shared by the trials of a run (thread-safe).
class PipelineCache {
 public:
  PipelineCache();
  ~PipelineCache();
  PipelineCache(const PipelineCache&) = delete;
  PipelineCache& operator=(const PipelineCache&) = delete;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// The seed of a trial's test worlds: core::DeriveSeed(trial_seed, "", "worlds"). The trial scores
/// on worlds 0..N-1 of it (execution::DrawTestWorlds, N = evaluation.worlds), so
/// `rpd worlds --scenario S --seed WORLD_SEED --count N` writes exactly those worlds; it is stored
/// in the trial's row of the results database (trials.world_seed, `rpd table --trials`).
std::uint64_t TrialWorldSeed(std::uint64_t trial_seed);

/// How many times a trial's test demonstration is generated before the trial counts as failed in
/// every test world: a demonstration the simulated person fumbles (demo::Demonstration::ok false,
/// or a part not in / on what its script names: demo::CheckScriptOutcome's relations) is done again
/// with the next seed, DeriveSeed(trial seed, "retry<k>", "demo") for attempt k + 1 >= 2 (the first
/// attempt's seed is DeriveSeed(trial seed, "", "demo")). Recorded as the metric
/// `demonstration_attempts`.
inline constexpr int kDemonstrationAttempts = 3;

/// "cell<C>/trial<T>": where PipelineOptions::worlds_dir keeps a trial's worlds.
std::string TrialWorldsFolder(int cell, int trial);

struct PipelineOptions {
  /// When set, every trial writes its labelled test worlds to
  /// worlds_dir/TrialWorldsFolder(cell, trial) (execution::SaveLabelledWorlds: world files and
  /// labels.yaml, as `rpd worlds` writes them).
  std::string worlds_dir;
  /// When set, trained segmenter models are cached there by the hash of their training data and
  /// config (model_cache.h): trials and cells share them, a resumed run does not retrain. `rpd
  /// run` sets RESULTS/models.
  std::string models_dir;
};

/// Runs trial `trial` of `cell` with `seed` (see the file comment). Expected failures (a
/// demonstration that fails, a trace that is not segmentable, no plan induced, a plan not
/// applicable) are recorded as Failures; bad configs throw ConfigError.
TrialResult RunPipelineTrial(const Cell& cell, int trial, std::uint64_t seed, PipelineCache& cache,
                             const PipelineOptions& options = {});

}  // namespace rpd::experiment
