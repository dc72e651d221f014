// A trial whose test demonstration fails (experiment/pipeline.h): the demonstration is done again
// up to kDemonstrationAttempts times, and a trial still without one keeps its test worlds in the
// success rates, every system refusing every one of them (feasible ones count as failures).

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/experiment/experiment_config.h"
#include "framework/experiment/pipeline.h"

namespace rpd::experiment {
namespace {

using ::testing::HasSubstr;

TEST(PipelineTest, ATrialWhoseDemonstrationsAllFailCountsAsFailedInEveryFeasibleWorld) {
  const std::string text = std::string(R"(
name: no_demo
scenario: )") + RPD_SOURCE_DIR +
                           R"(/tests/data/experiment/unreachable_part.yaml
seed: 1
trials: 1
demonstrations: {test: 1, profile: expert}
segmenter: {kind: ground_truth}
oracle: {kind: perfect}
evaluation: {worlds: 3, simulate: false}
baselines: [full, direct_repetition]
)";
  const Experiment e = ParseExperiment(text, "no_demo.yaml");
  ASSERT_EQ(e.cells.size(), 1u);
  PipelineCache cache;
  const TrialResult r = RunPipelineTrial(e.cells[0], 0, 7, cache);
  ASSERT_EQ(r.systems.size(), 2u);
  for (const SystemResult& s : r.systems) {
    SCOPED_TRACE(s.system);
    EXPECT_EQ(s.metrics.at("demonstrated"), 0.0);
    EXPECT_EQ(s.metrics.at("demonstration_attempts"), kDemonstrationAttempts);
    // the worlds are there (all feasible: the part stands within reach in them), none succeeded
    EXPECT_EQ(s.metrics.at("worlds"), 3.0);
    EXPECT_EQ(s.metrics.at("worlds_feasible"), 3.0);
    EXPECT_EQ(s.metrics.at("success_rate_feasible"), 0.0);
    EXPECT_EQ(s.metrics.at("applicable_rate"), 0.0);
    // one failure for the trial, naming every attempt, then one per world
    ASSERT_EQ(s.failures.size(), 4u);
    EXPECT_EQ(s.failures[0].kind, "demonstration_failed");
    EXPECT_THAT(s.failures[0].reason, HasSubstr("attempt 1: "));
    EXPECT_THAT(s.failures[0].reason, HasSubstr("; attempt 3: "));
    EXPECT_THAT(s.failures[0].reason, HasSubstr("did not finish within 60 s"));
    for (int i = 1; i < 4; ++i) {
      EXPECT_EQ(s.failures[i].world, "world" + std::to_string(i - 1));
      EXPECT_THAT(s.failures[i].reason, HasSubstr("demonstration_failed: attempt 1: "));
    }
  }
}

// A demonstration that completes but leaves a part beside its slot is done again: kitting with
// this trial seed (trial 10 of the novice kitting cell of `seed: 4`) left cub1 outside kslot_cube,
// and the perfect oracle's intention answer then failed its check (the demonstration did not reach
// in(cub1,kslot_cube)) and the dialog refused; the second attempt puts it in.
TEST(PipelineTest, ADemonstrationThatMissesItsScriptedSlotIsDoneAgain) {
  const std::string text = R"(
name: kit_redo
scenario: kitting
seed: 4
trials: 1
demonstrations: {test: 1, profile: novice}
segmenter: {kind: ground_truth}
oracle: {kind: perfect}
evaluation: {worlds: 1, simulate: false}
baselines: [full]
)";
  const Experiment e = ParseExperiment(text, "kit_redo.yaml");
  PipelineCache cache;
  const TrialResult r = RunPipelineTrial(e.cells[0], 10, 14727891181187569358ull, cache);
  ASSERT_EQ(r.systems.size(), 1u);
  const SystemResult& s = r.systems[0];
  EXPECT_EQ(s.metrics.at("demonstrated"), 1.0);
  EXPECT_EQ(s.metrics.at("demonstration_attempts"), 2.0);
  EXPECT_EQ(s.metrics.at("induced"), 1.0);
}

}  // namespace
}  // namespace rpd::experiment
