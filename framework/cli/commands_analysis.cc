// rpd filter | train | segment | evaluate-segmenter | synthesize-traces: the analysis stage
// (framework/analysis) from the command line; `rpd segment -o` writes the BO-sequence file
// (framework/trace/bo_sequence_io.h).

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "framework/analysis/evaluation.h"
#include "framework/analysis/features.h"
#include "framework/analysis/filter.h"
#include "framework/analysis/segmenter.h"
#include "framework/analysis/synthetic_traces.h"
#include "framework/cli/command_registry.h"
#include "framework/cli/segment_trace.h"
#include "framework/cli/settings.h"
#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/progress.h"
#include "framework/core/random.h"
#include "framework/core/safe_path.h"
#include "framework/core/yaml_archive.h"
#include "framework/trace/bo_sequence_io.h"
#include "framework/trace/reviewed.h"
#include "framework/trace/trace_io.h"

namespace rpd::cli {
namespace {

using analysis::SegmenterConfig;

// --set key=value pairs (dotted keys for nested fields) on top of an optional YAML config file
SegmenterConfig MakeConfig(const std::string& kind, const std::string& config_file,
                           const std::vector<std::string>& sets, double epochs_scale) {
  YAML::Node root = config_file.empty() ? YAML::Node(YAML::NodeType::Map)
                                        : YAML::Load(core::ReadFile(config_file));
  if (!kind.empty()) root["kind"] = kind;
  if (epochs_scale > 0) root["epochs_scale"] = epochs_scale;
  ApplySets(sets, root);
  YAML::Emitter out;
  out << root;
  return core::LoadYamlString<SegmenterConfig>(out.c_str(),
                                               config_file.empty() ? "--set" : config_file);
}

void AddFilterCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "filter",
      "filter a trace (standstills, redundant vectors; gripper events always kept) and write its "
      "features: columns sample,t,dx,dy,dz,grip_event,distance (metres)");
  static std::string input, output;
  static analysis::FilterOptions options;
  static double smooth = 0;
  cmd->add_option("trace", input, "trace CSV (full or minimal recorded form)")->required();
  cmd->add_option("-o,--output", output, "output CSV")->required();
  cmd->add_option("--zero-threshold", options.zero_threshold_m,
                  "standstill threshold: displacement from the last kept vector, metres")
      ->capture_default_str();
  cmd->add_option("--max-step", options.max_step_m,
                  "longest step produced by merging redundant vectors, metres")
      ->capture_default_str();
  cmd->add_option("--redundant-angle", options.redundant_angle_rad,
                  "largest direction change of a redundant vector, radians")
      ->capture_default_str();
  cmd->add_option("--grip-threshold", options.grip_event_threshold_counts,
                  "encoder change that is a gripper event, counts")
      ->capture_default_str();
  cmd->add_option("--smooth", smooth,
                  "penalized least-squares smoothing weight LAMBDA (CHOLMOD); default: off");
  cmd->callback([] {
    analysis::FilterOptions o = options;
    if (smooth > 0) o.smooth_lambda = smooth;
    const analysis::FilteredTrace filtered = analysis::FilterTrace(trace::ReadTrace(input), o);
    const analysis::FeatureMatrix f = analysis::ComputeFeatures(filtered);
    std::string text = "sample,t,dx,dy,dz,grip_event,distance\n";
    for (size_t j = 0; j < filtered.vectors.size(); ++j) {
      text += fmt::format("{},{},{},{},{},{},{}\n", filtered.vectors[j].sample,
                          trace::FormatNumber(filtered.vectors[j].t), trace::FormatNumber(f(j, 0)),
                          trace::FormatNumber(f(j, 1)), trace::FormatNumber(f(j, 2)),
                          filtered.vectors[j].grip_event, trace::FormatNumber(f(j, 4)));
    }
    core::WriteFileAtomically(output, text);
    std::fprintf(stderr, "rpd filter: kept %zu of %d samples\n", filtered.vectors.size(),
                 filtered.raw_sample_count);
  });
}

// the BO files of --reviewed PATH: a BO file, or every *.bos.yaml of a folder (sorted by name)
std::vector<std::string> ReviewedFiles(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    if (fs::is_directory(p)) {
      std::vector<std::string> files;
      for (const auto& e : fs::directory_iterator(p)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && name.size() > 9 &&
            name.compare(name.size() - 9, 9, ".bos.yaml") == 0) {
          files.push_back(e.path().string());
        }
      }
      if (files.empty()) {
        throw IoError(fmt::format("--reviewed {}: expected BO files (*.bos.yaml); got none", p));
      }
      std::sort(files.begin(), files.end());
      out.insert(out.end(), files.begin(), files.end());
    } else if (fs::is_regular_file(p)) {
      out.push_back(p);
    } else {
      throw IoError(fmt::format("--reviewed {}: expected a BO file or a folder; got nothing", p));
    }
  }
  return out;
}

std::string CanonicalPath(const std::string& path) {
  return std::filesystem::weakly_canonical(std::filesystem::absolute(path)).string();
}

void AddTrainCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "train",
      "train a segmenter on a folder of labelled traces and/or reviewed BO files (their traces "
      "labelled by the review)");
  static std::string data, kind = "tdnn", output, config_file;
  static double epochs_scale = 0;
  static std::vector<std::string> sets, reviewed;
  cmd->add_option("--data", data, "folder of traces (*.csv with ground-truth labels)");
  cmd->add_option("--reviewed", reviewed,
                  "a BO file (rpd segment -o, rpd induce --bos-out) or a folder of *.bos.yaml: "
                  "the trace each names trains with the file's BOs as its labels, in place of "
                  "its own (also when it is in --data); repeatable");
  cmd->add_option("--segmenter", kind,
                  "tdnn, tdnn_viterbi, tdnn_multiclass, foa, rules or ground_truth")
      ->capture_default_str();
  cmd->add_option("-o,--output", output, "model file to write")->required();
  cmd->add_option("--epochs-scale", epochs_scale, "factor on the training epochs (default 1)");
  cmd->add_option("--config", config_file, "YAML file with segmenter options");
  cmd->add_option("--set", sets, "option KEY=VALUE (dotted keys: filter.zero_threshold_m=0.003)");
  cmd->callback([] {
    if (data.empty() && reviewed.empty()) {
      throw ConfigError("rpd train: expected --data DIR, --reviewed PATH or both; got neither");
    }
    const SegmenterConfig config = MakeConfig(kind, config_file, sets, epochs_scale);
    std::vector<analysis::NamedTrace> traces;
    if (!data.empty()) traces = analysis::ReadTraceDirectory(data);
    // reviewed labels replace a --data trace's own, else the trace joins the set
    std::map<std::string, size_t> index;  // canonical trace path -> position in traces
    for (size_t i = 0; i < traces.size(); ++i) index[CanonicalPath(traces[i].path)] = i;
    std::map<std::string, std::string> reviewed_by;  // canonical trace path -> BO file
    size_t replaced = 0;
    for (const std::string& file : ReviewedFiles(reviewed)) {
      trace::ReviewedTrace r = trace::ReadReviewedTrace(file);
      const std::string key = CanonicalPath(r.trace_file);
      if (const auto it = reviewed_by.find(key); it != reviewed_by.end()) {
        throw DataError(
            fmt::format("{}: trace: expected a trace no other BO file labels; {} is "
                        "labelled by {} already",
                        file, r.trace_file, it->second));
      }
      reviewed_by[key] = file;
      if (const auto it = index.find(key); it != index.end()) {
        traces[it->second].trace = std::move(r.trace);
        ++replaced;
      } else {
        index[key] = traces.size();
        traces.push_back({r.trace_file, std::move(r.trace)});
      }
    }
    if (analysis::IsTrainedSegmenter(config.kind)) {
      for (const auto& t : traces) {
        if (!t.trace.HasLabels()) {
          throw DataError(
              fmt::format("{}: expected ground-truth labels in every sample (or a "
                          "--reviewed BO file of the trace); got none",
                          t.path));
        }
      }
    }
    const std::vector<analysis::FilteredTrace> filtered =
        analysis::FilterAll(traces, config.filter);
    std::unique_ptr<core::Progress> bar;
    long shown = 0;
    const analysis::SegmenterModel model =
        analysis::TrainSegmenter(config, filtered, [&](long done, long total) {
          if (!bar) bar = std::make_unique<core::Progress>(total, "train " + config.kind);
          bar->Advance(done - shown);
          shown = done;
        });
    if (bar) bar->Finish();
    analysis::SaveSegmenterModel(model, output);
    std::fprintf(stderr,
                 "rpd train: %s on %zu traces (%zu with reviewed labels, %zu of them in "
                 "place of --data labels) -> %s\n",
                 config.kind.c_str(), traces.size(), reviewed_by.size(), replaced, output.c_str());
  });
}

void AddSegmentCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "segment",
      "segment a trace: print its BO sequence as in the seed's Figure 8 and, with -o, write the BO "
      "file that `rpd induce --bos` reads");
  static std::string model_path, input, output;
  cmd->add_option("--model", model_path, "model file (rpd train)")->required();
  cmd->add_option("trace", input, "trace CSV")->required();
  cmd->add_option("-o,--output", output,
                  "BO-sequence file to write (YAML, datasets/README.md); without it: print only");
  cmd->callback([] {
    const trace::BoSequence sequence = SegmentTraceFile(model_path, input, "segment").sequence;
    if (!output.empty()) trace::WriteBoSequence(sequence, output);
    std::fputs(trace::FormatBoSequence(sequence.bos).c_str(), stdout);
  });
}

void AddEvaluateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("evaluate-segmenter",
                                 "segment every labelled trace of a folder and print the metrics");
  static std::string model_path, data;
  static bool per_bo = false;
  cmd->add_option("--model", model_path, "model file (rpd train)")->required();
  cmd->add_option("--data", data, "folder of labelled traces")->required();
  cmd->add_flag("--per-bo", per_bo, "also print the per-BO table");
  cmd->callback([] {
    const analysis::SegmenterModel model = analysis::LoadSegmenterModel(model_path);
    const analysis::Evaluation e =
        analysis::EvaluateSegmenter(model, analysis::ReadTraceDirectory(data));
    const analysis::SegmentationMetrics m = analysis::ComputeMetrics(e.counts);
    std::fputs(analysis::FormatMetricsTable({{model.config.kind, m}}).c_str(), stdout);
    if (per_bo) {
      std::fputs("\n", stdout);
      std::fputs(analysis::FormatPerBoTable(m).c_str(), stdout);
    }
    for (const std::string& f : e.failures)
      std::fprintf(stderr, "not segmentable: %s\n", f.c_str());
  });
}

void AddSynthesizeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "synthesize-traces",
      "write kinematic synthetic pick&place traces with ground-truth labels: no robot, no "
      "operator model, fast test data for the segmenters (`rpd generate` simulates real "
      "demonstrations)");
  static int count = 10, manipulations = 2;
  static std::uint64_t seed = 1;
  static std::string out;
  cmd->add_option("--count", count, "number of traces")->capture_default_str();
  cmd->add_option("--seed", seed, "seed; trace i uses DeriveSeed(seed, \"synthetic\", i)")
      ->capture_default_str();
  cmd->add_option("--manipulations", manipulations, "pick&place manipulations per trace")
      ->capture_default_str();
  cmd->add_option("--out", out, "output folder (created)")->required();
  cmd->callback([] {
    std::filesystem::create_directories(out);
    analysis::SyntheticTraceOptions o;
    o.manipulations = manipulations;
    core::Progress bar(count, "synthesize");
    for (int i = 0; i < count; ++i) {
      const std::uint64_t s = core::DeriveSeed(seed, "synthetic", std::to_string(i));
      trace::WriteTrace(analysis::GenerateSyntheticTrace(o, s),
                        core::JoinUnder(out, fmt::format("synthetic_{:03d}.csv", i), "--out"));
      bar.Advance();
    }
    bar.Finish();
  });
}

void AddAnalysisCommands(CLI::App& app) {
  AddFilterCommand(app);
  AddTrainCommand(app);
  AddSegmentCommand(app);
  AddEvaluateCommand(app);
  AddSynthesizeCommand(app);
}
RPD_REGISTER_COMMANDS(AddAnalysisCommands);

}  // namespace
}  // namespace rpd::cli
