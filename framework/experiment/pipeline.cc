#include "framework/experiment/pipeline.h"

#include <filesystem>
#include <future>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/analysis/evaluation.h"
#include "framework/analysis/filter.h"
#include "framework/analysis/metrics.h"
#include "framework/analysis/segmenter.h"
#include "framework/core/logging.h"
#include "framework/core/random.h"
#include "framework/demo/demonstrator.h"
#include "framework/demo/generate.h"
#include "framework/demo/operator_profile.h"
#include "framework/dialog/review.h"
#include "framework/dialog/session.h"
#include "framework/execution/execution.h"
#include "framework/experiment/model_cache.h"
#include "framework/induction/bo_sequence.h"
#include "framework/induction/induce.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/operator.h"
#include "framework/language/text_format.h"
#include "framework/robot/robot_model.h"
#include "framework/trace/reviewed.h"
#include "framework/world/scenario.h"
#include "framework/world/test_world.h"
#include "oracles/registry.h"

namespace rpd::experiment {

// a trained segmenter with the data it was trained on and, after corrections, what they cost
struct TrainedModel {
  std::shared_ptr<const analysis::SegmenterModel> model;
  // shared between the models of a stream (each keeps the traces of the one before it)
  std::vector<std::shared_ptr<const trace::Trace>> training;
  int reviewed = 0;            // reviewed demonstrations among the training traces
  int retrained = 0;           // batches of reviewed demonstrations trained on
  int edits_spent = 0;         // edits the reviews of those demonstrations made
  double review_time_s = 0.0;  // and their time (review.cost)
};

struct PipelineCache::Impl {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const world::Scenario>> scenarios;
  std::map<std::string, std::shared_ptr<const robot::RobotModel>> robots;
  std::map<std::string, std::shared_ptr<const demo::OperatorProfile>> profiles;
  std::map<std::string, std::shared_future<std::shared_ptr<const TrainedModel>>> models;

  template <typename T, typename Load>
  std::shared_ptr<const T> Get(std::map<std::string, std::shared_ptr<const T>>& map,
                               const std::string& key, Load load) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto it = map.find(key);
      if (it != map.end()) return it->second;
    }
    auto value = std::make_shared<const T>(load());
    std::lock_guard<std::mutex> lock(mutex);
    return map.emplace(key, value).first->second;
  }
};

PipelineCache::PipelineCache() : impl_(std::make_unique<Impl>()) {}
PipelineCache::~PipelineCache() = default;

namespace {

// computes the value of `key` once: the first caller computes it, later callers (other threads
// too) wait for it and share it; a failure is every caller's
template <typename Compute>
std::shared_ptr<const TrainedModel> Memo(PipelineCache::Impl& cache, const std::string& key,
                                         Compute compute) {
  std::promise<std::shared_ptr<const TrainedModel>> promise;
  std::shared_future<std::shared_ptr<const TrainedModel>> future;
  bool owner = false;
  {
    std::lock_guard<std::mutex> lock(cache.mutex);
    const auto it = cache.models.find(key);
    if (it != cache.models.end()) {
      future = it->second;
    } else {
      future = promise.get_future().share();
      cache.models.emplace(key, future);
      owner = true;
    }
  }
  if (!owner) return future.get();
  try {
    auto value = std::make_shared<const TrainedModel>(compute());
    promise.set_value(value);
    return value;
  } catch (...) {
    promise.set_exception(std::current_exception());
    throw;
  }
}

// the traces themselves (a copy for the training call only)
std::vector<trace::Trace> Traces(const std::vector<std::shared_ptr<const trace::Trace>>& traces) {
  std::vector<trace::Trace> out;
  out.reserve(traces.size());
  for (const auto& t : traces) out.push_back(*t);
  return out;
}

// the key of the cell's model before corrections: one model per (segmenter, scenario,
// demonstrations, experiment seed)
std::string BaseModelKey(const ExperimentConfig& config) {
  const bool trained = analysis::IsTrainedSegmenter(config.segmenter.kind);
  return fmt::format("{}|{}|{}|{}|{}|{}", core::SaveYamlString(config.segmenter), config.scenario,
                     config.demonstrations.profile, trained ? config.demonstrations.training : 0,
                     config.demonstrations.rate_hz, config.seed);
}

// trains (or, for the untrained kinds, just wraps) the cell's segmenter on its training
// demonstrations
std::shared_ptr<const TrainedModel> Model(const ExperimentConfig& config,
                                          const world::Scenario& scenario,
                                          const robot::RobotModel& robot,
                                          const demo::OperatorProfile& profile,
                                          const std::string& models_dir,
                                          PipelineCache::Impl& cache) {
  return Memo(cache, BaseModelKey(config), [&] {
    const bool trained = analysis::IsTrainedSegmenter(config.segmenter.kind);
    TrainedModel out;
    if (trained) {
      demo::DemonstratorConfig demo_config;
      demo_config.sample_rate_hz = config.demonstrations.rate_hz;
      for (int i = 0; i < config.demonstrations.training; ++i) {
        const std::uint64_t seed = core::DeriveSeed(
            config.seed,
            fmt::format("training/{}/{}/{}", config.scenario, config.demonstrations.profile, i),
            "demo");
        const demo::Demonstration d =
            demo::GenerateDemonstration(scenario, robot, profile, seed, demo_config);
        if (d.ok) out.training.push_back(std::make_shared<const trace::Trace>(d.trace));
      }
      if (out.training.empty()) {
        throw DataError(fmt::format("no training demonstration of {} succeeded", config.scenario));
      }
    }
    // the untrained kinds need no file; the trained ones are cached by the hash of data and config
    out.model = std::make_shared<const analysis::SegmenterModel>(
        trained ? LoadOrTrainModel(models_dir, config.segmenter, Traces(out.training))
                : analysis::TrainSegmenter(config.segmenter, {}));
    return out;
  });
}

// demonstration `index` of trial `trial`'s stream of reviewed demonstrations: the same in every
// cell of the experiment with the same scenario and profile
std::uint64_t ReviewedDemoSeed(const ExperimentConfig& config, int trial, int index) {
  return core::DeriveSeed(config.seed,
                          fmt::format("reviewed/{}/{}/{}/{}", config.scenario,
                                      config.demonstrations.profile, trial, index),
                          "demo");
}

// the segmentation review of `demonstration` by the cell's oracle, as the induction asks it
// (its step 0): `model` proposes, the oracle answers with edits; the trace labelled by the
// corrected sequence, its edits and time. nullopt when the model cannot segment the trace.
struct ReviewedDemo {
  trace::Trace trace;
  int edits = 0;
  double time_s = 0.0;
};
std::optional<ReviewedDemo> ReviewDemonstration(const ExperimentConfig& config,
                                                const world::Scenario& scenario,
                                                const analysis::SegmenterModel& model,
                                                const trace::Trace& demonstration,
                                                std::uint64_t seed) {
  const analysis::FilteredTrace filtered =
      analysis::FilterTrace(demonstration, model.config.filter);
  const analysis::SegmentationResult seg =
      analysis::Segment(model, filtered, analysis::ContextOf(demonstration));
  if (!seg.ok) return std::nullopt;
  const std::vector<dialog::ReviewItem> truth =
      induction::ReviewItems(induction::GroundTruthFromTrace(demonstration).bos);
  const std::string answers =
      config.oracle.answers.empty() ? std::string() : demo::ResolveDataPath(config.oracle.answers);
  std::istringstream no_input;
  auto oracle = oracles::MakeInductionOracle(
      {config.oracle.kind, config.oracle.error_rate, core::DeriveSeed(seed, "", "oracle"),
       "induction", answers, config.review.boundary_tolerance, config.oracle.reask},
      scenario, truth, no_input, std::cerr);
  dialog::Session session(*oracle);
  dialog::SegmentationQuestion q;
  q.items = induction::ReviewItems(seg.bos.bos);
  for (const auto& bo : seg.bos.bos) q.lines.push_back(trace::FormatBo(bo));
  q.sample_rate_hz = demonstration.metadata.sample_rate_hz > 0
                         ? demonstration.metadata.sample_rate_hz
                         : config.demonstrations.rate_hz;
  const dialog::SegmentationAnswer a = session.Ask(q);
  const std::vector<dialog::ReviewItem> corrected =
      a.accept ? q.items : dialog::ApplyEdits(q.items, a.edits);
  std::vector<trace::BoKind> kinds;
  std::vector<std::pair<int, int>> spans;
  for (const auto& item : corrected) {
    kinds.push_back(item.kind);
    spans.emplace_back(item.first, item.last);
  }
  trace::BoSequence reviewed;
  reviewed.source = trace::kReviewSource;
  reviewed.bos = induction::SequenceFromSpans(demonstration, kinds, spans);
  ReviewedDemo out;
  out.trace = trace::LabelTraceFromBos(demonstration, reviewed);
  // training reads no state columns (joints, object poses): a stream of reviewed traces is kept
  // for every later model, so they are dropped to keep it small (the cache key hashes the rest)
  out.trace.joint_names.clear();
  out.trace.object_names.clear();
  for (auto& sample : out.trace.samples) {
    sample.joint_positions.clear();
    sample.object_poses.clear();
  }
  const std::vector<dialog::SegmentationEdit> edits =
      a.accept ? std::vector<dialog::SegmentationEdit>{} : a.edits;
  out.edits = static_cast<int>(edits.size());
  out.time_s = dialog::ReviewTimeSeconds(config.review.cost, static_cast<int>(q.items.size()),
                                         dialog::CountEdits(edits));
  return out;
}

// the cell's model after `batches` batches of corrections.retrain_every reviewed demonstrations
// of trial `trial`'s stream: batch b's demonstrations are reviewed with the model after b - 1
// batches, then the segmenter is retrained on everything so far (cached like the first model,
// by the hash of its training data, reviewed labels included, and config). A demonstration that
// fails, or that the model cannot segment, is left out of its batch.
std::shared_ptr<const TrainedModel> CorrectedModel(const ExperimentConfig& config,
                                                   const world::Scenario& scenario,
                                                   const robot::RobotModel& robot,
                                                   const demo::OperatorProfile& profile,
                                                   const std::string& models_dir, int trial,
                                                   int batches, PipelineCache::Impl& cache) {
  if (batches == 0) return Model(config, scenario, robot, profile, models_dir, cache);
  // everything the review stream depends on, except corrections.reviewed (cells share it)
  const std::string key =
      fmt::format("{}|corrections every {} trial {} batches {}|{}|{}", BaseModelKey(config),
                  config.corrections.retrain_every, trial, batches,
                  core::SaveYamlString(config.oracle), core::SaveYamlString(config.review));
  return Memo(cache, key, [&] {
    const auto before =
        CorrectedModel(config, scenario, robot, profile, models_dir, trial, batches - 1, cache);
    TrainedModel out = *before;
    demo::DemonstratorConfig demo_config;
    demo_config.sample_rate_hz = config.demonstrations.rate_hz;
    const int n = config.corrections.retrain_every;
    for (int i = (batches - 1) * n; i < batches * n; ++i) {
      const std::uint64_t seed = ReviewedDemoSeed(config, trial, i);
      const demo::Demonstration d =
          demo::GenerateDemonstration(scenario, robot, profile, seed, demo_config);
      if (!d.ok) continue;
      const auto reviewed = ReviewDemonstration(config, scenario, *before->model, d.trace, seed);
      if (!reviewed) continue;
      out.training.push_back(std::make_shared<const trace::Trace>(std::move(reviewed->trace)));
      ++out.reviewed;
      out.edits_spent += reviewed->edits;
      out.review_time_s += reviewed->time_s;
    }
    out.retrained = batches;
    out.model = std::make_shared<const analysis::SegmenterModel>(
        LoadOrTrainModel(models_dir, config.segmenter, Traces(out.training)));
    return out;
  });
}

struct Induced {
  bool ok = false;
  std::string reason;
  induction::InducedPlan plan;
  DialogCost cost;
  dialog::Transcript transcript;
};

Induced InduceWith(const std::string& oracle_kind, const ExperimentConfig& config,
                   const world::Scenario& scenario, const trace::BoSequence& bos,
                   const std::vector<dialog::ReviewItem>& truth, const trace::Trace* segmented,
                   std::uint64_t seed) {
  const std::string answers =
      config.oracle.answers.empty() ? std::string() : demo::ResolveDataPath(config.oracle.answers);
  std::istringstream no_input;  // a console oracle in a batch run ends at once, with an error
  auto o = oracles::MakeInductionOracle(
      {oracle_kind, config.oracle.error_rate, core::DeriveSeed(seed, "", "oracle"), "induction",
       answers, config.review.boundary_tolerance, config.oracle.reask},
      scenario, truth, no_input, std::cerr);
  dialog::SessionOptions session_options;
  session_options.max_reasks = config.dialog.max_reasks;
  dialog::Session session(*o, session_options);
  induction::InductionOptions options;
  options.review_segmentation = segmented != nullptr && config.dialog.segmentation_review;
  options.detect_loops = config.dialog.loops;
  options.check_answers = config.dialog.check_answers;
  const induction::InductionResult r =
      induction::Induce(scenario.world, bos, session, options, segmented);
  Induced out;
  out.ok = r.ok;
  out.reason = r.reason;
  out.plan = r.plan;
  const auto& c = session.transcript().cost;
  out.cost = {c.questions, c.items_answered, c.corrections};
  out.transcript = session.transcript();
  return out;
}

// the segmentation review's edits by kind, their time, and what stayed wrong after it (the edits a
// perfect review of the result would still make)
void AddReviewMetrics(const Induced& induced, const std::vector<dialog::ReviewItem>& truth,
                      const dialog::ReviewOptions& review, double rate_hz, SystemResult* result) {
  const auto& plan = induced.plan;
  if (plan.reviewed_bos == 0) return;
  const dialog::EditCounts edits = dialog::CountEdits(plan.review_edits);
  auto& m = result->metrics;
  m["review_edits"] = static_cast<double>(plan.review_edits.size());
  for (int k = 0; k < dialog::kEditKinds; ++k) {
    m[fmt::format("review_{}s", dialog::EditKindName(static_cast<dialog::EditKind>(k)))] = edits[k];
  }
  m["review_time_s"] = dialog::ReviewTimeSeconds(review.cost, plan.reviewed_bos, edits);
  const std::vector<dialog::SegmentationEdit> residual =
      dialog::ReviewEdits(induction::ReviewItems(plan.sequence.bos), truth,
                          dialog::ToleranceSamples(review.boundary_tolerance, rate_hz));
  m["review_residual_edits"] = static_cast<double>(residual.size());
  m["review_clean"] = residual.empty() ? 1.0 : 0.0;
}

// the dialog's re-asks (all, and per question kind) and whether it refused
void AddDialogMetrics(const dialog::Transcript& transcript, SystemResult* result) {
  result->metrics["dialog_reasks"] = transcript.cost.reasks;
  for (const std::string& kind : dialog::QuestionKindNames()) {
    result->metrics["dialog_reasks_" + kind] = transcript.ReasksOf(kind);
  }
  result->metrics["dialog_refused"] = transcript.refused ? 1.0 : 0.0;
}

// metrics of an induced plan that need no robot
void AddPlanMetrics(const Induced& induced, const world::World& initial, SystemResult* result) {
  result->metrics["induced"] = induced.ok ? 1.0 : 0.0;
  if (!induced.ok) {
    result->failures.push_back({"", "not_induced", induced.reason});
    return;
  }
  const auto& plan = induced.plan;
  int kept = 0, conditioned = 0, dropped = 0;
  for (const auto role : plan.roles) {
    kept += role != induction::GroupRole::kSuperfluous;
    conditioned += role == induction::GroupRole::kConditioned;
    dropped += role == induction::GroupRole::kSuperfluous;
  }
  result->metrics["groups"] = static_cast<double>(plan.roles.size());
  result->metrics["groups_kept"] = kept;
  result->metrics["groups_conditioned"] = conditioned;
  result->metrics["groups_dropped"] = dropped;
  result->metrics["loops"] = static_cast<double>(plan.loops.size());
  result->metrics["precondition_disjuncts"] = static_cast<double>(plan.precondition.size());
  const execution::PlanCheck check = execution::CheckPlan(plan, initial);
  result->metrics["reproduces_demonstration"] = check.ok ? 1.0 : 0.0;
  if (!check.ok) result->failures.push_back({"demonstration", "plan_check", check.reason});
}

// execution metrics of one system over the test worlds
void AddExecutionMetrics(const std::vector<execution::ExecutionOutcome>& outcomes,
                         const std::vector<execution::LabelledWorld>& worlds,
                         SystemResult* result) {
  const execution::AggregateMetrics m = execution::Aggregate(outcomes, worlds);
  const double n = std::max(1, m.worlds);
  int feasible = 0, infeasible = 0;
  for (const auto& w : worlds) {
    if (w.feasible.value_or(true)) {
      ++feasible;
    } else {
      ++infeasible;
    }
  }
  result->metrics["worlds"] = m.worlds;
  result->metrics["worlds_feasible"] = feasible;
  result->metrics["worlds_infeasible"] = infeasible;
  result->metrics["applicable_rate"] = m.applicable / n;
  result->metrics["success_rate"] = m.succeeded / n;
  // successes among the worlds labelled feasible (a success in a world labelled infeasible would
  // be a labelling error; it is not counted here)
  int succeeded_feasible = 0;
  for (std::size_t i = 0; i < outcomes.size() && i < worlds.size(); ++i) {
    if (outcomes[i].succeeded && worlds[i].feasible.value_or(true)) ++succeeded_feasible;
  }
  result->metrics["success_rate_feasible"] =
      feasible ? static_cast<double>(succeeded_feasible) / feasible : 0.0;
  result->metrics["correct_refusal_rate"] =
      infeasible ? static_cast<double>(m.correctly_refused) / infeasible : 1.0;
  result->metrics["needless_per_world"] = m.needless_manipulations / n;
  result->metrics["path_length_m"] = m.mean_path_length;
  result->metrics["execution_time_s"] = m.mean_execution_time;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (!outcomes[i].succeeded) {
      result->failures.push_back({worlds[i].name,
                                  std::string(execution::OutcomeClassName(outcomes[i].outcome)),
                                  outcomes[i].reason});
    }
  }
}

}  // namespace

std::uint64_t TrialWorldSeed(std::uint64_t trial_seed) {
  return core::DeriveSeed(trial_seed, "", "worlds");
}

std::string TrialWorldsFolder(int cell, int trial) {
  return fmt::format("cell{}/trial{}", cell, trial);
}

TrialResult RunPipelineTrial(const Cell& cell, int trial, std::uint64_t seed,
                             PipelineCache& cache_handle, const PipelineOptions& options) {
  PipelineCache::Impl& cache = cache_handle.impl();
  const ExperimentConfig& config = cell.config;
  const std::string scenario_path = demo::ResolveScenarioPath(config.scenario);
  const auto scenario =
      cache.Get(cache.scenarios, scenario_path, [&] { return world::LoadScenario(scenario_path); });
  const std::string robot_path = demo::ResolveDataPath(config.robot);
  const auto robot =
      cache.Get(cache.robots, robot_path, [&] { return robot::LoadRobotModel(robot_path); });
  const auto profile = cache.Get(cache.profiles, config.demonstrations.profile, [&] {
    return demo::LoadOperatorProfile(config.demonstrations.profile);
  });
  const bool corrections =
      analysis::IsTrainedSegmenter(config.segmenter.kind) && config.corrections.retrain_every > 0;
  const int batches =
      corrections ? config.corrections.reviewed / config.corrections.retrain_every : 0;
  const auto trained = CorrectedModel(config, *scenario, *robot, *profile, options.models_dir,
                                      trial, batches, cache);
  const auto& model = trained->model;

  TrialResult result;
  result.world_seed = TrialWorldSeed(seed);
  std::vector<SystemResult> systems;
  for (const auto& name : config.baselines) systems.push_back(SystemResult{name, {}, {}, {}});
  // the varied test worlds (labelled feasible or not by their geometry; drawn from the world
  // seed alone, so before the demonstration: a trial without one still has its worlds)
  const language::Condition goal = execution::TaskGoal(*scenario);
  const auto worlds =
      execution::DrawTestWorlds(*scenario, goal, config.evaluation.worlds, result.world_seed);
  if (!options.worlds_dir.empty()) {
    execution::SaveLabelledWorlds(
        worlds, scenario->name(), result.world_seed,
        (std::filesystem::path(options.worlds_dir) / TrialWorldsFolder(cell.index, trial))
            .string());
  }
  // no demonstration or segmentation: no system gets a plan, so each refuses every test world
  // (feasible ones count as failures, infeasible ones as correct refusals), as when the dialog
  // refuses; the trial stays in the table's denominators
  const auto fail_all = [&](const std::string& kind, const std::string& reason) {
    for (auto& s : systems) {
      s.metrics["demonstrated"] = kind == "demonstration_failed" ? 0.0 : 1.0;
      s.failures.push_back({"", kind, reason});
      std::vector<execution::ExecutionOutcome> outcomes(worlds.size());
      for (auto& o : outcomes) o.reason = kind + ": " + reason;
      AddExecutionMetrics(outcomes, worlds, &s);
    }
    result.systems = systems;
    return result;
  };

  // the test demonstration: a demonstration the simulated person fumbles (demo::Demonstration::ok
  // false) is done again, as a person would, with the next derived seed, up to
  // kDemonstrationAttempts times; `demonstration_attempts` records how many it took
  demo::DemonstratorConfig demo_config;
  demo_config.sample_rate_hz = config.demonstrations.rate_hz;
  demo::Demonstration demonstration;
  int attempts = 0;
  std::string fumbled;
  while (attempts < kDemonstrationAttempts) {
    const std::uint64_t demo_seed =
        attempts == 0 ? core::DeriveSeed(seed, "", "demo")
                      : core::DeriveSeed(seed, fmt::format("retry{}", attempts), "demo");
    ++attempts;
    demonstration =
        demo::GenerateDemonstration(*scenario, *robot, *profile, demo_seed, demo_config);
    if (demonstration.ok) {
      // a part left outside the compartment or off the support its script names (a cube set
      // down beside its slot) is a fumbled demonstration too; positions are not compared
      const std::vector<std::string> problems =
          demo::CheckScriptOutcome(*scenario, demo::FinalWorld(*scenario, demonstration),
                                   std::numeric_limits<double>::infinity());
      if (problems.empty()) break;
      demonstration.ok = false;
      demonstration.reason = fmt::format("the demonstration did not do what its script says: {}",
                                         fmt::join(problems, "; "));
    }
    fumbled += fmt::format("{}attempt {}: {}", fumbled.empty() ? "" : "; ", attempts,
                           demonstration.reason);
  }
  for (auto& s : systems) s.metrics["demonstration_attempts"] = attempts;
  if (!demonstration.ok) return fail_all("demonstration_failed", fumbled);
  const trace::BoSequence truth_bos = induction::GroundTruthFromTrace(demonstration.trace);
  const std::vector<dialog::ReviewItem> truth = induction::ReviewItems(truth_bos.bos);

  // segmentation (ground truth: the labels themselves, no review)
  trace::BoSequence bos;
  const trace::Trace* segmented = nullptr;
  std::map<std::string, double> segmentation_metrics;
  if (config.segmenter.kind == "ground_truth") {
    bos = truth_bos;
  } else {
    const analysis::FilteredTrace filtered =
        analysis::FilterTrace(demonstration.trace, model->config.filter);
    const analysis::SegmentationResult seg =
        analysis::Segment(*model, filtered, analysis::ContextOf(demonstration.trace));
    if (!seg.ok) return fail_all("not_segmentable", seg.reason);
    std::vector<trace::BoKind> truth_labels;
    std::vector<int> samples;
    for (const auto& v : filtered.vectors) {
      truth_labels.push_back(*v.label);
      samples.push_back(v.sample);
    }
    const analysis::SegmentationMetrics m =
        analysis::ComputeMetrics(analysis::CountSegmentation(seg.labels, truth_labels, samples));
    segmentation_metrics["segmentation_frame_accuracy"] = m.frame_accuracy;
    segmentation_metrics["segmentation_exact"] = m.exact_match;
    segmentation_metrics["segmentation_edit_score"] = m.edit_score;
    if (corrections) {
      segmentation_metrics["corrections_reviewed"] = trained->reviewed;
      segmentation_metrics["corrections_retrained"] = trained->retrained;
      segmentation_metrics["corrections_training"] = static_cast<double>(trained->training.size());
      segmentation_metrics["corrections_edits_spent"] = trained->edits_spent;
      segmentation_metrics["corrections_review_time_s"] = trained->review_time_s;
    }
    bos = seg.bos;
    trace::SetTraceOrigin(demonstration.trace, "", &bos);
    // the review's tolerance is in seconds: the rate must be known
    if (!bos.sample_rate_hz) bos.sample_rate_hz = config.demonstrations.rate_hz;
    segmented = &demonstration.trace;
  }

  // how plans run in the test worlds
  execution::ExecutionOptions exec;
  exec.selection = execution::ParseSelectionPolicy(config.evaluation.select);
  exec.instantiation = execution::ParseInstantiationPolicy(config.evaluation.instantiate);
  exec.simulate = config.evaluation.simulate;
  exec.robot = robot.get();
  exec.seed = core::DeriveSeed(seed, "", "execution");

  for (auto& s : systems) {
    s.metrics["demonstrated"] = 1.0;
    for (const auto& [k, v] : segmentation_metrics) s.metrics[k] = v;
    std::vector<execution::ExecutionOutcome> outcomes;
    if (s.system == "direct_repetition") {
      for (const auto& w : worlds) {
        exec.key = w.name;
        outcomes.push_back(execution::ExecuteDirectRepetition(bos, w.world, goal, exec));
      }
      AddExecutionMetrics(outcomes, worlds, &s);
      continue;
    }
    const std::string oracle_kind = s.system == "no_dialog" ? "accept_all" : config.oracle.kind;
    const Induced induced = InduceWith(oracle_kind, config, *scenario, bos, truth, segmented, seed);
    s.dialog_cost = induced.cost;
    AddReviewMetrics(induced, truth, config.review,
                     bos.sample_rate_hz.value_or(config.demonstrations.rate_hz), &s);
    AddDialogMetrics(induced.transcript, &s);
    AddPlanMetrics(induced, scenario->world, &s);
    if (!induced.ok) {
      // no plan (the dialog refused, ...): the system moves nothing, so it refuses every test
      // world; feasible ones count as failures, infeasible ones as correct refusals
      outcomes.resize(worlds.size());
      for (auto& o : outcomes) o.reason = "no plan was induced: " + induced.reason;
      AddExecutionMetrics(outcomes, worlds, &s);
      continue;
    }
    const std::vector<execution::ExecutablePlan> plans = {
        execution::FromStored(induction::MakeStoredPlan(induced.plan, scenario->world,
                                                        scenario->name(), scenario->name()))};
    execution::EvaluatePlans(plans, worlds, goal, exec, &outcomes);
    AddExecutionMetrics(outcomes, worlds, &s);
  }
  result.systems = systems;
  return result;
}

}  // namespace rpd::experiment
