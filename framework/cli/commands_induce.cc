// rpd induce: the induction of a plan from a demonstration, with a dialog answered by an oracle
// (framework/induction, oracles/). Prints the plan in the seed's Figure 12 form and its
// precondition in Figure 13 form, writes the plan file (text format), optionally the transcript
// and a knowledge-base entry.

#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/analysis/bo_sequence.h"
#include "framework/analysis/evaluation.h"
#include "framework/analysis/filter.h"
#include "framework/analysis/segmenter.h"
#include "framework/cli/command_registry.h"
#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/demo/generate.h"
#include "framework/dialog/session.h"
#include "framework/experiment/pipeline.h"
#include "framework/induction/induce.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/text_format.h"
#include "framework/trace/trace_io.h"
#include "oracles/registry.h"

namespace rpd::cli {
namespace {

void AddInduceCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "induce",
      "induce a plan from a demonstration (seed section 3.2): object groups, forward trace, "
      "intention dialog, branches, object selection criteria, loops");
  static std::string scenario_path, trace_path, model_path, truth_path,
      oracle_kind = "perfect", answers, transcript_path, output, kb_dir, kb_name;
  static double error_rate = 0.1;
  static std::uint64_t seed = 0;
  cmd->add_option("--scenario", scenario_path,
                  "scenario name or file (world, script, true intention)")
      ->required();
  auto* trace_opt = cmd->add_option("--trace", trace_path, "trace CSV to segment (with --model)");
  cmd->add_option("--model", model_path, "segmenter model (rpd train)")->needs(trace_opt);
  auto* truth_opt = cmd->add_option(
      "--ground-truth", truth_path,
      "labelled trace CSV: its ground-truth BOs (neither: the scenario script's BOs)");
  trace_opt->excludes(truth_opt);
  const std::vector<std::string> kinds = oracles::OracleKinds();
  cmd->add_option("--oracle", oracle_kind,
                  "who answers: " + fmt::format("{}", fmt::join(kinds, ", ")))
      ->check(CLI::IsMember(kinds));
  cmd->add_option("--error-rate", error_rate, "noisy: probability of flipping an item")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--seed", seed, "noisy: seed of its random stream");
  cmd->add_option("--answers", answers, "scripted: the YAML answers file");
  cmd->add_option("--transcript", transcript_path, "write the dialog transcript (YAML)");
  cmd->add_option("-o,--output", output, "plan file to write (text format)")->required();
  cmd->add_option("--kb", kb_dir, "also store the plan in this knowledge base directory");
  cmd->add_option("--kb-name", kb_name, "name in the knowledge base (default: the scenario's)");
  cmd->callback([] {
    const world::Scenario scenario = world::LoadScenario(demo::ResolveScenarioPath(scenario_path));
    induction::InductionOptions options;
    induction::BoSequence bos;
    std::vector<dialog::ReviewItem> truth;
    std::optional<trace::Trace> segmented;
    if (!trace_path.empty()) {
      if (model_path.empty()) throw ConfigError("rpd induce: --trace needs --model");
      const trace::Trace t = trace::ReadTrace(trace_path);
      const analysis::SegmenterModel model = analysis::LoadSegmenterModel(model_path);
      const analysis::FilteredTrace filtered = analysis::FilterTrace(t, model.config.filter);
      const analysis::SegmentationResult seg =
          analysis::Segment(model, filtered, analysis::ContextOf(t));
      if (!seg.ok) {
        std::fprintf(stderr, "rpd induce: %s: not segmentable: %s\n", trace_path.c_str(),
                     seg.reason.c_str());
        throw ExitCode{1};
      }
      bos = experiment::BosFromSegmentation(filtered, seg);
      if (t.HasLabels()) truth = experiment::ReviewItems(induction::GroundTruthFromTrace(t));
      segmented = t;
      options.review_segmentation = true;
    } else if (!truth_path.empty()) {
      bos = induction::GroundTruthFromTrace(trace::ReadTrace(truth_path));
    } else {
      bos = induction::GroundTruthFromScenario(scenario);
    }

    if (oracle_kind == "scripted" && answers.empty()) {
      throw ConfigError("rpd induce: --oracle scripted needs --answers FILE");
    }
    auto oracle =
        oracles::MakeInductionOracle({oracle_kind, error_rate, seed, scenario.name(), answers},
                                     scenario, truth, std::cin, std::cerr);
    dialog::Session session(*oracle);
    const induction::InductionResult r =
        induction::Induce(scenario.world, bos, session, options, segmented ? &*segmented : nullptr);
    if (!transcript_path.empty()) dialog::SaveTranscript(session.transcript(), transcript_path);
    if (!r.ok) {
      std::fprintf(stderr, "rpd induce: no plan: %s\n", r.reason.c_str());
      throw ExitCode{1};
    }
    const auto& cost = session.transcript().cost;
    std::printf("postcondition of the demonstration (Figure 10):\n  %s\n",
                induction::FormatDemonstrationPostcondition(r.plan).c_str());
    std::printf("intention (Figure 11):\n  %s\n",
                language::FormatConjunction(r.plan.intention).c_str());
    std::printf("plan (Figure 12):\n  %s\n", induction::FormatPlanOutline(r.plan).c_str());
    std::string groups;
    for (size_t k = 0; k < r.plan.roles.size(); ++k) {
      groups +=
          fmt::format("{}{} {} ({})", k ? ", " : "", r.plan.forward.groups[k].name,
                      induction::GroupRoleName(r.plan.roles[k]), r.plan.forward.groups[k].object);
    }
    std::printf("groups: %s\n", groups.c_str());
    std::printf("precondition (Figure 13), %zu disjunct%s:\n  %s\n", r.plan.precondition.size(),
                r.plan.precondition.size() == 1 ? "" : "s",
                language::FormatConditionMultiline(r.plan.precondition, "  ").c_str());
    std::printf("dialog (%s): %d questions, %d items answered, %d corrections\n",
                oracle->name().c_str(), cost.questions, cost.items_answered, cost.corrections);
    core::WriteFileAtomically(output, language::FormatPlanFile(r.plan.plans));
    if (!kb_dir.empty()) {
      induction::KnowledgeBase kb(kb_dir);
      kb.Store(induction::MakeStoredPlan(
          r.plan, scenario.world, kb_name.empty() ? scenario.name() : kb_name, scenario.name()));
    }
  });
}

RPD_REGISTER_COMMANDS(AddInduceCommand);

}  // namespace
}  // namespace rpd::cli
