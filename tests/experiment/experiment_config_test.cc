#include "framework/experiment/experiment_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace rpd::experiment {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseExperiment(text, "exp.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExperimentConfigTest, DefaultsWithoutSweepGiveOneBaseCell) {
  const Experiment e = ParseExperiment("name: tiny\n", "exp.yaml");
  ASSERT_EQ(e.cells.size(), 1u);
  EXPECT_EQ(e.cells[0].key, "base");
  EXPECT_EQ(e.cells[0].config.scenario, "paper_case");
  EXPECT_EQ(e.cells[0].config.segmenter.kind, "ground_truth");
  EXPECT_EQ(e.cells[0].config.baselines, std::vector<std::string>{"full"});
}

TEST(ExperimentConfigTest, SweepExpandsAsAGridLastPathFastest) {
  const Experiment e = ParseExperiment(R"(name: grid
trials: 2
oracle: {kind: noisy}
sweep:
  oracle.error_rate: [0, 0.1, 0.2]
  segmenter.kind: [rules, ground_truth]
)",
                                       "exp.yaml");
  ASSERT_EQ(e.cells.size(), 6u);
  EXPECT_EQ(e.cells[0].key, "oracle.error_rate=0 segmenter.kind=rules");
  EXPECT_EQ(e.cells[1].key, "oracle.error_rate=0 segmenter.kind=ground_truth");
  EXPECT_EQ(e.cells[5].key, "oracle.error_rate=0.2 segmenter.kind=ground_truth");
  EXPECT_DOUBLE_EQ(e.cells[4].config.oracle.error_rate, 0.2);
  EXPECT_EQ(e.cells[4].config.segmenter.kind, "rules");
  EXPECT_EQ(e.cells[4].config.oracle.kind, "noisy");  // the base is kept
  EXPECT_EQ(e.cells[4].config.trials, 2);
  EXPECT_EQ(e.cells[3].parameters[0],
            (std::pair<std::string, std::string>{"oracle.error_rate", "0.1"}));
  EXPECT_NE(e.cells[0].resolved_yaml, e.cells[1].resolved_yaml);
}

TEST(ExperimentConfigTest, ResolvedConfigRoundTrips) {
  const Experiment e = ParseExperiment("name: rt\nsweep: {evaluation.worlds: [3]}\n", "exp.yaml");
  const auto back = core::LoadYamlString<ExperimentConfig>(e.cells[0].resolved_yaml);
  EXPECT_EQ(core::SaveYamlString(back), e.cells[0].resolved_yaml);
  EXPECT_EQ(back.evaluation.worlds, 3);
}

TEST(ExperimentConfigTest, BadConfigsArePositional) {
  EXPECT_EQ(ErrorOf("name: x\nsegmenter: {kind: tdn}\n"),
            "exp.yaml:2:19: segmenter.kind: expected one of [tdnn, tdnn_viterbi, tdnn_multiclass, "
            "foa, rules, ground_truth]; got 'tdn'");
  EXPECT_EQ(ErrorOf("name: x\ntrails: 3\n"),
            "exp.yaml:2:1: trails: unknown key; expected one of [name, description, scenario, "
            "robot, seed, trials, demonstrations, segmenter, oracle, dialog, review, corrections, "
            "evaluation, baselines, report]");
  EXPECT_EQ(ErrorOf("name: x\ntrials: three\n"),
            "exp.yaml:2:9: trials: expected an integer; got 'three'");
  EXPECT_EQ(ErrorOf("trials: 3\n"), "exp.yaml:1:1: name: required key is missing");
  EXPECT_THAT(
      ErrorOf("name: x\nreport: {headline: [success_rate, sucess]}\n"),
      ::testing::StartsWith("exp.yaml:2:35: report.headline[1]: expected one of "
                            "[demonstrated, demonstration_attempts, segmentation_frame_accuracy,"));
  EXPECT_THAT(ErrorOf("name: x\nreport: {headline: [success_rate, sucess]}\n"),
              ::testing::EndsWith("dialog_refused]; got 'sucess'"));
  EXPECT_EQ(ErrorOf("name: x\nreport: {group_by: [oracle.eror_rate]}\n"),
            "exp.yaml:2:20: report.group_by: expected config paths (see `rpd list config`); got "
            "'oracle.eror_rate'");
  EXPECT_EQ(ErrorOf("name: x\noracle: {kind: scripted}\n"),
            "exp.yaml:2:9: oracle.answers: expected an answers file for the scripted oracle; got "
            "none");
}

TEST(ExperimentConfigTest, CorrectionsNeedABatchSize) {
  const Experiment e = ParseExperiment(
      "name: x\ncorrections: {retrain_every: 2}\nsweep:\n  corrections.reviewed: [0, 4]\n",
      "exp.yaml");
  ASSERT_EQ(e.cells.size(), 2u);
  EXPECT_EQ(e.cells[1].config.corrections.reviewed, 4);
  EXPECT_EQ(e.cells[1].config.corrections.retrain_every, 2);
  EXPECT_EQ(ParseExperiment("name: x\n", "exp.yaml").cells[0].config.corrections.retrain_every, 0);
  EXPECT_THAT(ErrorOf("name: x\ncorrections: {reviewed: 3}\n"),
              ::testing::MatchesRegex("exp.yaml:2:14: corrections.retrain_every: expected a batch "
                                      "size of at least 1 with reviewed: 3; got 0 \\(off\\)"));
  EXPECT_THAT(ErrorOf("name: x\ncorrections: {reviewed: -1, retrain_every: 1}\n"),
              ::testing::HasSubstr("exp.yaml:2:25: corrections.reviewed:"));
  // swept without a corrections: section (fuzz finding): the section the sweep makes has no
  // position, so the error names the swept value that made the cell
  EXPECT_EQ(ErrorOf("name: x\nsweep:\n  oracle.error_rate: [0, 0.1]\n"
                    "  corrections.reviewed: [0, 2]\n"),
            "exp.yaml:4:29: sweep.corrections.reviewed: in the cell oracle.error_rate=0 "
            "corrections.reviewed=2: corrections.retrain_every: expected a batch size of at least "
            "1 with reviewed: 2; got 0 (off)");
}

// a name too long for the file system is a scenario that is not there, not a filesystem_error
// (fuzz finding, tests/fuzz/regressions/experiment_config/scenario_name_too_long)
TEST(ExperimentConfigTest, AScenarioNameTooLongForTheFileSystemIsNotFound) {
  const std::string name(300, 'x');
  EXPECT_THAT(ErrorOf("name: x\nscenario: " + name + "\n"),
              ::testing::StartsWith("exp.yaml:2:11: scenario: expected a scenario file or one of "
                                    "["));
  EXPECT_THAT(ErrorOf("name: x\nrobot: " + name + "\n"),
              ::testing::StartsWith("exp.yaml:2:8: robot: expected a robot URDF file; got '"));
}

// bytes yaml-cpp reads as an empty document (a UTF-16 byte-order mark and a stray byte: fuzz
// finding, tests/fuzz/regressions/experiment_config/bom_and_a_stray_byte) are named at 1:1
TEST(ExperimentConfigTest, ADocumentReadAsEmptyIsNamedAtItsStart) {
  EXPECT_EQ(ErrorOf("\xfe\xff\xf2"), "exp.yaml:1:1: expected a map of settings; got null");
  EXPECT_EQ(ErrorOf("[1, 2]\n"), "exp.yaml:1:1: expected a map of settings; got a sequence");
}

TEST(ExperimentConfigTest, BadSweepsArePositional) {
  EXPECT_EQ(ErrorOf("name: x\nsweep:\n  oracle.eror_rate: [0.1]\n"),
            "exp.yaml:3:3: sweep.oracle.eror_rate: unknown config path; see `rpd list config` "
            "for the valid paths");
  EXPECT_EQ(ErrorOf("name: x\nsweep:\n  oracle.error_rate: 0.1\n"),
            "exp.yaml:3:22: sweep.oracle.error_rate: expected a non-empty list of values; got "
            "'0.1'");
  EXPECT_EQ(ErrorOf("name: x\nsweep:\n  oracle.error_rate: [0.1, 1.5]\n"),
            "exp.yaml:3:28: oracle.error_rate: expected a value in [0, 1]; got 1.5");
  EXPECT_EQ(ErrorOf("name: x\nsweep:\n  seed: [1, 2]\n"),
            "exp.yaml:3:3: sweep.seed: expected a config path other than name, seed or trials");
  EXPECT_EQ(ErrorOf("name: x\nsweep: [1]\n"),
            "exp.yaml:2:8: sweep: expected a map of config path to list of values; got a sequence");
}

// the files a config names are checked before anything runs, at the value that named them
TEST(ExperimentConfigTest, MissingInputFilesArePositional) {
  EXPECT_EQ(ErrorOf("name: x\nscenario: no_such\n"),
            "exp.yaml:2:11: scenario: expected a scenario file or one of [clear_table, kitting, "
            "pallet, paper_case, sorting, stacking] (in " RPD_SOURCE_DIR
            "/datasets/scenarios); got 'no_such'");
  EXPECT_EQ(ErrorOf("name: x\nsweep:\n  scenario: [paper_case, sortng]\n"),
            "exp.yaml:3:26: scenario: expected a scenario file or one of [clear_table, kitting, "
            "pallet, paper_case, sorting, stacking] (in " RPD_SOURCE_DIR
            "/datasets/scenarios); got 'sortng'");
  EXPECT_EQ(ErrorOf("name: x\nrobot: robots/puma560.urdf\n"),
            "exp.yaml:2:8: robot: expected a robot URDF file; got 'robots/puma560.urdf' (not "
            "found; relative paths are tried in the working folder, then in " RPD_SOURCE_DIR ")");
  EXPECT_EQ(ErrorOf("name: x\noracle: {kind: scripted, answers: nowhere.yaml}\n"),
            "exp.yaml:2:35: oracle.answers: expected an answers file; got 'nowhere.yaml' (not "
            "found; relative paths are tried in the working folder, then in " RPD_SOURCE_DIR ")");
}

TEST(ExperimentConfigTest, SweepablePathsAreLeafFields) {
  const auto paths = SweepablePaths();
  EXPECT_THAT(paths, ::testing::Contains("oracle.error_rate"));
  EXPECT_THAT(paths, ::testing::Contains("demonstrations.training"));
  EXPECT_THAT(paths, ::testing::Not(::testing::Contains("oracle")));
}

TEST(ExperimentConfigTest, MissingFileIsAnIoError) {
  EXPECT_THROW(LoadExperiment("/nonexistent/exp.yaml"), IoError);
}

}  // namespace
}  // namespace rpd::experiment
