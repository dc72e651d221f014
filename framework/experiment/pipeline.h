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

/// Runs trial `trial` of `cell` with `seed` (see the file comment). Expected failures (a
/// demonstration that fails, a trace that is not segmentable, no plan induced, a plan not
/// applicable) are recorded as Failures; bad configs throw ConfigError.
TrialResult RunPipelineTrial(const Cell& cell, int trial, std::uint64_t seed, PipelineCache& cache);

}  // namespace rpd::experiment
