// rpd induce: the induction of a plan from a demonstration's BO sequence (a BO file of `rpd
// segment -o`, a trace segmented here, a trace's ground truth or the scenario's script), with a
// dialog answered by an oracle (framework/induction, oracles/). Prints the BO sequence it induced
// from in the seed's Figure 8 form, the plan in Figure 12 form and its precondition in Figure 13
// form, writes the plan file (text format), optionally the transcript and a knowledge-base entry.

#include <algorithm>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/cli/command_registry.h"
#include "framework/cli/segment_trace.h"
#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/demo/generate.h"
#include "framework/dialog/session.h"
#include "framework/induction/bo_sequence.h"
#include "framework/induction/induce.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/text_format.h"
#include "framework/trace/bo_sequence.h"
#include "framework/trace/bo_sequence_io.h"
#include "framework/trace/trace_io.h"
#include "oracles/registry.h"

namespace rpd::cli {
namespace {

// every line indented by two spaces
std::string Indent(const std::string& lines) {
  std::string out;
  size_t start = 0;
  while (start < lines.size()) {
    const size_t end = lines.find('\n', start);
    out +=
        "  " + lines.substr(start, end == std::string::npos ? std::string::npos : end - start + 1);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

void AddInduceCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "induce",
      "induce a plan from a demonstration (seed section 3.2): object groups, forward trace, "
      "intention dialog, branches, object selection criteria, loops");
  static std::string scenario_path, bos_path, trace_path, model_path, truth_path,
      oracle_kind = "perfect", answers, transcript_path, output, kb_dir, kb_name, bos_out,
      reask = "revise";
  static double error_rate = 0.1, boundary_tolerance = 0.3;
  static std::uint64_t seed = 0;
  static int max_reasks = 4;
  static bool no_checks = false;
  cmd->add_option("--scenario", scenario_path,
                  "scenario name or file (world, script, true intention)")
      ->required();
  auto* bos_opt = cmd->add_option(
      "--bos", bos_path,
      "BO-sequence file (rpd segment -o); a segmenter's is reviewed first, with the trace it "
      "names");
  auto* trace_opt = cmd->add_option("--trace", trace_path,
                                    "trace CSV to segment with --model (rpd segment, then --bos)");
  cmd->add_option("--model", model_path, "segmenter model (rpd train)")->needs(trace_opt);
  auto* truth_opt = cmd->add_option(
      "--ground-truth", truth_path,
      "labelled trace CSV: its ground-truth BOs (none of these: the scenario script's BOs)");
  trace_opt->excludes(truth_opt);
  bos_opt->excludes(trace_opt)->excludes(truth_opt);
  const std::vector<std::string> kinds = oracles::OracleKinds();
  cmd->add_option("--oracle", oracle_kind,
                  "who answers: " + fmt::format("{}", fmt::join(kinds, ", ")))
      ->check(CLI::IsMember(kinds));
  cmd->add_option("--error-rate", error_rate, "noisy: probability of flipping an item")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--seed", seed, "noisy: seed of its random stream");
  cmd->add_option("--reask", reask,
                  "noisy, a re-asked question: revise (the wrong items reconsidered, each "
                  "corrected unless the user slips again; default) or redraw (answered anew)")
      ->check(CLI::IsMember({"revise", "redraw"}));
  cmd->add_option("--boundary-tolerance", boundary_tolerance,
                  "perfect, noisy: seconds within which a proposed BO boundary is accepted in the "
                  "segmentation review (default 0.3)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--answers", answers, "scripted: the YAML answers file");
  cmd->add_option("--max-reasks", max_reasks,
                  "re-asks of one question whose answers fail their check before the induction "
                  "refuses (default 4)")
      ->check(CLI::Range(0, 100));
  cmd->add_flag("--no-answer-checks", no_checks,
                "use every answer unchecked (default: check each against the demonstration and "
                "the earlier answers, and ask again with the reason)");
  cmd->add_option("--transcript", transcript_path, "write the dialog transcript (YAML)");
  cmd->add_option(
      "--bos-out", bos_out,
      "write the BO sequence the induction used, after the segmentation review (source "
      "review when it corrected it), as a BO file; rpd train --reviewed learns from it; "
      "written also when no plan is induced");
  cmd->add_option("-o,--output", output, "plan file to write (text format)")->required();
  cmd->add_option("--kb", kb_dir, "also store the plan in this knowledge base directory");
  cmd->add_option("--kb-name", kb_name, "name in the knowledge base (default: the scenario's)");
  cmd->callback([] {
    const world::Scenario scenario = world::LoadScenario(demo::ResolveScenarioPath(scenario_path));
    induction::InductionOptions options;
    trace::BoSequence bos;
    std::optional<trace::Trace> segmented;  // the trace a segmenter's BOs lie in
    if (!bos_path.empty()) {
      bos = trace::ReadBoSequence(bos_path);
      if (!bos.scenario.empty() && bos.scenario != scenario.name()) {
        throw ConfigError(
            fmt::format("rpd induce: --bos {}: expected BOs of scenario '{}'; got '{}'", bos_path,
                        scenario.name(), bos.scenario));
      }
      if (bos.FromSegmenter() && !bos.trace.empty()) segmented = trace::ReadTrace(bos.trace);
    } else if (!trace_path.empty()) {
      if (model_path.empty()) throw ConfigError("rpd induce: --trace needs --model");
      SegmentedTrace s = SegmentTraceFile(model_path, trace_path, "induce");
      segmented = std::move(s.trace);
      bos = std::move(s.sequence);
    } else if (!truth_path.empty()) {
      bos = induction::GroundTruthFromTrace(trace::ReadTrace(truth_path));
      bos.trace = truth_path;
    } else {
      bos = induction::GroundTruthFromScenario(scenario);
    }
    // a segmenter's BOs are reviewed first; the perfect and noisy oracles compare them with the
    // trace's labels
    options.review_segmentation = bos.FromSegmenter();
    std::vector<dialog::ReviewItem> truth;
    if (options.review_segmentation && segmented && segmented->HasLabels()) {
      truth = induction::ReviewItems(induction::GroundTruthFromTrace(*segmented).bos);
    }

    if (oracle_kind == "scripted" && answers.empty()) {
      throw ConfigError("rpd induce: --oracle scripted needs --answers FILE");
    }
    auto oracle = oracles::MakeInductionOracle(
        {oracle_kind, error_rate, seed, scenario.name(), answers, boundary_tolerance, reask},
        scenario, truth, std::cin, std::cerr);
    dialog::SessionOptions session_options;
    session_options.max_reasks = max_reasks;
    dialog::Session session(*oracle, session_options);
    options.check_answers = !no_checks;
    const induction::InductionResult r =
        induction::Induce(scenario.world, bos, session, options, segmented ? &*segmented : nullptr);
    if (!transcript_path.empty()) dialog::SaveTranscript(session.transcript(), transcript_path);
    if (!bos_out.empty()) {
      // the BOs the review made have no filtered-vector span, those it kept have theirs; a BO
      // file has spans in every BO or in none, so a mixed sequence keeps its sample spans only
      trace::BoSequence out = r.plan.sequence;
      const bool all = std::all_of(out.bos.begin(), out.bos.end(),
                                   [](const trace::DemoBo& bo) { return bo.first_vector >= 0; });
      if (!all) {
        for (auto& bo : out.bos) bo.first_vector = bo.last_vector = -1;
      }
      trace::WriteBoSequence(out, bos_out);
    }
    if (!r.ok) {
      std::fprintf(stderr, "rpd induce: no plan: %s\n", r.reason.c_str());
      throw ExitCode{1};
    }
    const auto& cost = session.transcript().cost;
    std::printf("BO sequence (Figure 8), %s:\n%s", r.plan.sequence.source.c_str(),
                Indent(trace::FormatBoSequence(r.plan.sequence.bos)).c_str());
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
    std::printf("dialog (%s): %d questions, %d items answered, %d corrections, %d re-asks\n",
                oracle->name().c_str(), cost.questions, cost.items_answered, cost.corrections,
                cost.reasks);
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
