#pragma once

// Experiment configs (experiments/NAME.yaml): what one experiment runs, field by field documented
// in experiments/README.md. A config is a base plus a sweep: lists of values for config paths,
// expanded as a grid into cells; each cell runs `trials` trials with seeds derived from
// (seed, cell key, trial index).

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "framework/analysis/segmenter.h"
#include "framework/core/safe_path.h"
#include "framework/core/yaml_archive.h"
#include "framework/dialog/review.h"
#include "framework/execution/execution_options.h"
#include "framework/experiment/metric_catalogue.h"
#include "oracles/registry.h"

namespace rpd::experiment {

struct DemonstrationSettings {
  int training = 10;  // demonstrations to train a segmenter on
  int test = 1;       // demonstrations to induce from, per trial
  std::string profile = "novice";
  double rate_hz = 10.0;  // trace sampling rate

  template <class A>
  void Serialize(A* a) {
    a->Visit("training", &training, core::Range{0, 1000},
             core::Doc{"training demonstrations for the segmenter (shared by trials)"});
    a->Visit("test", &test, core::Range{1, 100}, core::Doc{"demonstrations induced per trial"});
    a->Visit("profile", &profile, core::Doc{"demonstrator profile (expert, novice, ...)"});
    a->Visit("rate_hz", &rate_hz, core::Range{1.0, 1000.0}, core::Doc{"trace sampling rate, Hz"});
  }
};

/// The analysis segmenter config with the experiment's default: ground truth (the upper bound, and
/// cheap); every option of `rpd list segmenters` is available under `segmenter.`.
inline analysis::SegmenterConfig DefaultExperimentSegmenter() {
  analysis::SegmenterConfig c;
  c.kind = "ground_truth";
  return c;
}

struct OracleSettings {
  std::string kind = "perfect";
  double error_rate = 0.0;
  std::string answers;  // scripted oracle: answers file
  std::string reask = "revise";

  template <class A>
  void Serialize(A* a) {
    a->Visit("kind", &kind, core::OneOf{oracles::OracleKinds(/*with_console=*/false)},
             core::Doc{"simulated user answering the dialogs"});
    a->Visit("error_rate", &error_rate, core::Range{0.0, 1.0},
             core::Doc{"noisy oracle: probability of flipping each answered item"});
    a->Visit("reask", &reask, core::OneOf{{"revise", "redraw"}},
             core::Doc{"noisy oracle, a re-asked question: revise (the wrong items reconsidered, "
                       "each corrected unless the user slips again) or redraw (answered anew)"});
    a->Visit("answers", &answers, core::Doc{"scripted oracle: answers file"});
    if (a->reading() && kind == "scripted" && answers.empty()) {
      a->Fail("answers", "expected an answers file for the scripted oracle; got none");
    }
  }
};

struct DialogSettings {
  bool segmentation_review = true;
  bool loops = true;
  bool check_answers = true;
  int max_reasks = 4;

  template <class A>
  void Serialize(A* a) {
    a->Visit("segmentation_review", &segmentation_review,
             core::Doc{"ask the segmentation review first when the input came from a segmenter"});
    a->Visit("loops", &loops, core::Doc{"propose loops over repeated groups"});
    a->Visit("check_answers", &check_answers,
             core::Doc{"check each answer against the demonstration and the earlier answers; "
                       "a failed check re-asks"});
    a->Visit("max_reasks", &max_reasks, core::Range{0, 100},
             core::Doc{"re-asks of one question before the induction refuses"});
  }
};

struct EvaluationSettings {
  int worlds = 10;  // varied test worlds per trial
  std::string select = "greedy";
  std::string instantiate = "random";
  bool simulate = true;  // execute on the Simbody PUMA (false: symbolic execution only)

  template <class A>
  void Serialize(A* a) {
    a->Visit("worlds", &worlds, core::Range{0, 100000}, core::Doc{"test worlds per trial"});
    a->Visit("select", &select, core::OneOf{execution::SelectionPolicyNames()},
             core::Doc{"plan selection"});
    a->Visit("instantiate", &instantiate, core::OneOf{execution::InstantiationPolicyNames()},
             core::Doc{"variable binding choice"});
    a->Visit("simulate", &simulate, core::Doc{"execute plans on the simulated PUMA"});
  }
};

/// Learning from corrections (issue 15 item 4; experiments/README.md "Learning from
/// corrections"): before its test demonstration, a trial reviews `reviewed` further demonstrations
/// of its own stream, each segmented by the model of the moment and corrected by the configured
/// oracle (the segmentation review), and retrains the trained segmenter after every
/// `retrain_every` of them on the training demonstrations plus the reviewed ones, labelled by
/// the review (trace::LabelTraceFromBos), not by their ground truth. The stream of trial T is the
/// same in every cell (its seeds derive from the experiment seed, the scenario, the profile and
/// T), so the cells of a sweep over `reviewed` share their models (through the model cache).
struct CorrectionSettings {
  int reviewed = 0;
  int retrain_every = 0;  // 0: off

  template <class A>
  void Serialize(A* a) {
    a->Visit("reviewed", &reviewed, core::Range{0, 1000},
             core::Doc{"reviewed demonstrations that join the trained segmenter's training set "
                       "before the trial's test demonstration (needs retrain_every)"});
    a->Visit("retrain_every", &retrain_every, core::Range{0, 1000},
             core::Doc{"retrain the segmenter after each batch of this many reviewed "
                       "demonstrations; 0: off"});
    if (a->reading() && reviewed > 0 && retrain_every == 0) {
      a->Fail("retrain_every",
              fmt::format("expected a batch size of at least 1 with reviewed: {}; got 0 (off)",
                          reviewed));
    }
  }
};

struct ReportSettings {
  std::vector<std::string> headline;  // default: DefaultHeadline (metric_catalogue.h)
  std::vector<std::string> group_by;  // config paths; default: the sweep's paths
  std::vector<std::string> metrics;   // default: every metric recorded

  template <class A>
  void Serialize(A* a) {
    a->Visit("headline", &headline, core::OneOf{MetricNames()},
             core::Doc{"metrics of the compact table (rpd run, rpd table) and of the figures "
                       "(rpd plot, rpd report); default: segmentation_frame_accuracy (with a "
                       "trained segmenter), success_rate_feasible, correct_refusal_rate, "
                       "dialog_questions"});
    a->Visit("group_by", &group_by,
             core::Doc{"swept config paths that name a table row (default: the sweep's paths)"});
    a->Visit("metrics", &metrics, core::OneOf{MetricNames()},
             core::Doc{"metric columns of the full table (rpd table --all; default: all)"});
  }
};

/// One experiment's settings (a cell's, once the sweep is applied).
struct ExperimentConfig {
  std::string name;
  std::string description;
  std::string scenario = "paper_case";
  std::string robot = "robots/puma260/puma260.urdf";
  std::uint64_t seed = 1;
  int trials = 1;
  DemonstrationSettings demonstrations;
  analysis::SegmenterConfig segmenter = DefaultExperimentSegmenter();
  OracleSettings oracle;
  DialogSettings dialog;
  dialog::ReviewOptions review;
  CorrectionSettings corrections;
  EvaluationSettings evaluation;
  std::vector<std::string> baselines = {"full"};
  ReportSettings report;

  template <class A>
  void Serialize(A* a) {
    a->Visit("name", &name, core::Required{},
             core::Doc{"results go to results/NAME/; a plain name (letters, digits, _, - and ., "
                       "not starting with .)"});
    // the name becomes a folder under the results root: never a path
    if (a->reading() && !core::IsPlainName(name)) {
      a->Fail("name", fmt::format("expected {}; got '{}'", core::PlainNameRule(), name));
    }
    a->Visit("description", &description);
    a->Visit("scenario", &scenario,
             core::Doc{"scenario name (datasets/scenarios/NAME.yaml) or path"});
    a->Visit("robot", &robot, core::Doc{"robot URDF"});
    a->Visit("seed", &seed, core::Doc{"experiment seed: every trial's streams derive from it"});
    a->Visit("trials", &trials, core::Range{1, 100000}, core::Doc{"trials per cell"});
    a->Visit("demonstrations", &demonstrations);
    a->Visit("segmenter", &segmenter);
    a->Visit("oracle", &oracle);
    a->Visit("dialog", &dialog);
    a->Visit("review", &review,
             core::Doc{"the segmentation review: boundary tolerance and time cost per edit"});
    a->Visit("corrections", &corrections,
             core::Doc{"learning from corrections: reviewed demonstrations join the training set"});
    a->Visit("evaluation", &evaluation);
    a->Visit("baselines", &baselines, core::OneOf{{"full", "direct_repetition", "no_dialog"}},
             core::Doc{"systems compared in every trial"});
    a->Visit("report", &report);
  }
};

/// One point of the sweep grid.
struct Cell {
  int index = 0;
  /// (config path, value as YAML text), in sweep order; empty for an experiment without a sweep.
  std::vector<std::pair<std::string, std::string>> parameters;
  /// "oracle.error_rate=0.1 segmenter.kind=tdnn", or "base" without a sweep. Seeds derive from it,
  /// so adding values to a sweep leaves the other cells' seeds alone.
  std::string key;
  ExperimentConfig config;
  /// The cell's fully resolved config (SaveYamlString(config)); a change is detected by comparing
  /// it.
  std::string resolved_yaml;
};

/// A loaded experiment: its file, base config, sweep and cells.
struct Experiment {
  std::string path;
  std::string text;  // the file as read
  ExperimentConfig base;
  std::vector<std::pair<std::string, std::vector<std::string>>> sweep;  // path -> YAML values
  std::vector<Cell> cells;
};

/// Reads and validates an experiment file; throws ConfigError / ParseError / IoError with
/// file:line:col. Sweep paths must name config fields (`sweep.PATH: unknown config path`); every
/// cell's config is parsed strictly, so a bad sweep value is reported at its position.
Experiment LoadExperiment(const std::string& path);

/// The same from text (named `file_name` in messages).
Experiment ParseExperiment(const std::string& text, const std::string& file_name);

/// The config paths an experiment may sweep (every leaf field of ExperimentConfig).
std::vector<std::string> SweepablePaths();

}  // namespace rpd::experiment
