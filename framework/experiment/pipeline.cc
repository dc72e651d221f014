#include "framework/experiment/pipeline.h"

#include <filesystem>
#include <future>
#include <iostream>
#include <limits>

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
#include "framework/world/scenario.h"
#include "framework/world/test_world.h"
#include "oracles/registry.h"

namespace rpd::experiment {

struct PipelineCache::Impl {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const world::Scenario>> scenarios;
  std::map<std::string, std::shared_ptr<const robot::RobotModel>> robots;
  std::map<std::string, std::shared_ptr<const demo::OperatorProfile>> profiles;
  std::map<std::string, std::shared_future<std::shared_ptr<const analysis::SegmenterModel>>> models;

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

// trains (or, for the untrained kinds, just wraps) the cell's segmenter on its training
// demonstrations; one model per (segmenter, scenario, demonstrations, experiment seed)
std::shared_ptr<const analysis::SegmenterModel> Model(const ExperimentConfig& config,
                                                      const world::Scenario& scenario,
                                                      const robot::RobotModel& robot,
                                                      const demo::OperatorProfile& profile,
                                                      const std::string& models_dir,
                                                      PipelineCache::Impl& cache) {
  const bool trained = analysis::IsTrainedSegmenter(config.segmenter.kind);
  const std::string key =
      fmt::format("{}|{}|{}|{}|{}|{}", core::SaveYamlString(config.segmenter), config.scenario,
                  config.demonstrations.profile, trained ? config.demonstrations.training : 0,
                  config.demonstrations.rate_hz, config.seed);
  std::promise<std::shared_ptr<const analysis::SegmenterModel>> promise;
  std::shared_future<std::shared_ptr<const analysis::SegmenterModel>> future;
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
    std::vector<trace::Trace> training;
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
        if (d.ok) training.push_back(d.trace);
      }
      if (training.empty()) {
        throw DataError(fmt::format("no training demonstration of {} succeeded", config.scenario));
      }
    }
    // the untrained kinds need no file; the trained ones are cached by the hash of data and config
    auto model = std::make_shared<const analysis::SegmenterModel>(
        trained ? LoadOrTrainModel(models_dir, config.segmenter, training)
                : analysis::TrainSegmenter(config.segmenter, {}));
    promise.set_value(model);
    return model;
  } catch (...) {
    promise.set_exception(std::current_exception());
    throw;
  }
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
       answers, config.review.boundary_tolerance},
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
  const auto model = Model(config, *scenario, *robot, *profile, options.models_dir, cache);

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
