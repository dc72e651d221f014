// Full YAML round trips of the experiment configs: every field set to a non-default value.

#include <gtest/gtest.h>

#include "framework/experiment/experiment_config.h"
#include "tests/core/config_round_trip.h"

namespace rpd::experiment {
namespace {

DemonstrationSettings NonDefaultDemonstrations() {
  DemonstrationSettings d;
  d.training = 25;
  d.test = 3;
  d.profile = "expert";
  d.rate_hz = 12.5;
  return d;
}

OracleSettings NonDefaultOracle() {
  OracleSettings o;
  o.kind = "scripted";
  o.error_rate = 0.125;
  o.reask = "redraw";
  o.answers = RPD_SOURCE_DIR "/tests/data/induction/paper_case_answers.yaml";
  return o;
}

DialogSettings NonDefaultDialog() {
  DialogSettings d;
  d.segmentation_review = false;
  d.loops = false;
  d.check_answers = false;
  d.max_reasks = 5;
  return d;
}

EvaluationSettings NonDefaultEvaluation() {
  EvaluationSettings e;
  e.worlds = 17;
  e.select = "cost";
  e.instantiate = "cheapest";
  e.simulate = false;
  return e;
}

ReportSettings NonDefaultReport() {
  ReportSettings r;
  r.group_by = {"oracle.error_rate", "segmenter.kind"};
  r.headline = {"success_rate_feasible", "dialog_questions"};
  r.metrics = {"success_rate", "dialog_questions"};
  return r;
}

TEST(ExperimentConfigRoundTripTest, EachSettingsStruct) {
  const auto demonstrations = NonDefaultDemonstrations();
  const auto d =
      core::LoadYamlString<DemonstrationSettings>(test::ExpectFullRoundTrip(demonstrations));
  EXPECT_EQ(d.training, 25);
  EXPECT_EQ(d.test, 3);
  EXPECT_EQ(d.profile, "expert");
  EXPECT_EQ(d.rate_hz, 12.5);

  const auto o =
      core::LoadYamlString<OracleSettings>(test::ExpectFullRoundTrip(NonDefaultOracle()));
  EXPECT_EQ(o.kind, "scripted");
  EXPECT_EQ(o.error_rate, 0.125);
  EXPECT_EQ(o.answers, NonDefaultOracle().answers);

  const auto g =
      core::LoadYamlString<DialogSettings>(test::ExpectFullRoundTrip(NonDefaultDialog()));
  EXPECT_FALSE(g.segmentation_review);
  EXPECT_FALSE(g.loops);
  EXPECT_FALSE(g.check_answers);
  EXPECT_EQ(g.max_reasks, 5);

  const auto e =
      core::LoadYamlString<EvaluationSettings>(test::ExpectFullRoundTrip(NonDefaultEvaluation()));
  EXPECT_EQ(e.worlds, 17);
  EXPECT_EQ(e.select, "cost");
  EXPECT_EQ(e.instantiate, "cheapest");
  EXPECT_FALSE(e.simulate);

  const auto r =
      core::LoadYamlString<ReportSettings>(test::ExpectFullRoundTrip(NonDefaultReport()));
  EXPECT_EQ(r.group_by, NonDefaultReport().group_by);
  EXPECT_EQ(r.metrics, NonDefaultReport().metrics);
  EXPECT_EQ(r.headline, NonDefaultReport().headline);
}

ExperimentConfig NonDefaultExperiment() {
  ExperimentConfig c;
  c.name = "round_trip";
  c.description = "every field: set, written, read, written again";
  // existing files, so that the text is also a valid experiment file (ParseExperiment checks them)
  c.scenario = RPD_SOURCE_DIR "/datasets/scenarios/sorting.yaml";
  c.robot = RPD_SOURCE_DIR "/robots/puma260/puma260.urdf";
  c.seed = 0xfedcba9876543210ULL;
  c.trials = 4;
  c.demonstrations = NonDefaultDemonstrations();
  analysis::SegmenterConfig& s = c.segmenter;
  s.kind = "tdnn_multiclass";
  s.filter.zero_threshold_m = 0.0025;
  s.filter.redundant_angle_rad = 0.3;
  s.filter.max_step_m = 0.02;
  s.filter.grip_event_threshold_counts = 15.0;
  s.filter.smooth_lambda = 100.0;
  s.epochs_scale = 0.5;
  s.optimizer = "lbfgs";
  s.learning_rate = 0.25;
  s.momentum = 0.8;
  s.seed = 99;
  s.window = "causal";
  s.hidden = 8;
  s.delays = 5;
  s.epochs = 600;
  s.min_run = 4;
  s.switch_penalty = 2.0;
  s.vicinity_m = 0.05;
  s.vertical_ratio = 0.6;
  c.oracle = NonDefaultOracle();
  c.dialog = NonDefaultDialog();
  c.review.boundary_tolerance = 0.5;
  c.review.cost = {1.0, 2.0, 3.0, 4.0, 5.0};
  c.corrections.reviewed = 7;
  c.corrections.retrain_every = 3;
  c.evaluation = NonDefaultEvaluation();
  c.baselines = {"direct_repetition", "no_dialog", "full"};
  c.report = NonDefaultReport();
  return c;
}

TEST(ExperimentConfigRoundTripTest, ExperimentConfigWithEveryField) {
  const ExperimentConfig c = NonDefaultExperiment();
  const std::string text = test::ExpectFullRoundTrip(c);
  const auto back = core::LoadYamlString<ExperimentConfig>(text);
  EXPECT_EQ(back.name, c.name);
  EXPECT_EQ(back.description, c.description);
  EXPECT_EQ(back.scenario, c.scenario);
  EXPECT_EQ(back.robot, c.robot);
  EXPECT_EQ(back.seed, c.seed);
  EXPECT_EQ(back.trials, c.trials);
  EXPECT_EQ(back.segmenter.kind, "tdnn_multiclass");
  EXPECT_EQ(back.segmenter.filter.smooth_lambda, 100.0);
  EXPECT_EQ(back.oracle.answers, c.oracle.answers);
  EXPECT_EQ(back.evaluation.instantiate, "cheapest");
  EXPECT_EQ(back.review.boundary_tolerance, 0.5);
  EXPECT_EQ(back.review.cost.move_s, 5.0);
  EXPECT_EQ(back.corrections.reviewed, 7);
  EXPECT_EQ(back.corrections.retrain_every, 3);
  EXPECT_EQ(back.segmenter.window, "causal");
  EXPECT_EQ(back.baselines, c.baselines);
  EXPECT_EQ(back.report.metrics, c.report.metrics);
}

TEST(ExperimentConfigRoundTripTest, AWrittenConfigIsAnExperimentFileWithThatCell) {
  // the written text is a valid experiment file: one base cell whose resolved config is the text
  const std::string text = core::SaveYamlString(NonDefaultExperiment());
  const Experiment e = ParseExperiment(text, "round_trip.yaml");
  ASSERT_EQ(e.cells.size(), 1u);
  EXPECT_EQ(e.cells[0].resolved_yaml, text);
}

}  // namespace
}  // namespace rpd::experiment
