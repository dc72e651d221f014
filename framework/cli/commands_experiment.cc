// rpd run CONFIG, rpd table RESULTS, rpd plot RESULTS, rpd merge RESULTS, rpd list ...
//
// rpd run exit codes: 0 every trial ran (failed outcomes are results); 3 some trial crashed
// unexpectedly, or was stopped by --max-trial-seconds / --max-trial-memory (recorded with its
// error); 2 a bad config or usage (nothing written); 130 / 143 stopped by SIGINT / SIGTERM (every
// finished trial stored; the command to rerun is printed).

#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "framework/analysis/segmenter.h"
#include "framework/cli/command_registry.h"
#include "framework/cli/library_versions.h"
#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/logging.h"
#include "framework/core/safe_path.h"
#include "framework/experiment/mpi_transport.h"
#include "framework/experiment/pipeline.h"
#include "framework/experiment/plot.h"
#include "framework/experiment/report.h"
#include "framework/experiment/results_db.h"
#include "framework/experiment/runner.h"
#include "oracles/registry.h"

namespace rpd::cli {
namespace {

std::string DatabaseIn(const std::string& results_dir) {
  const std::string path = core::JoinUnder(results_dir, "results.sqlite", "database");
  if (!std::filesystem::exists(path)) {
    throw IoError(
        fmt::format("{}: no results database (run `rpd run` or `rpd merge` first)", path));
  }
  return path;
}

// `rpd plot` is shared with `rpd plot trace` (commands_generate.cc)
CLI::App* PlotCommand(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == "plot") return sub;
  }
  return app.add_subcommand("plot", "draw figures");
}

// results/NAME/results.sqlite -> the table on stdout, results/NAME/table.{md,csv,tex}, plots
void WriteReports(const std::string& results_dir, const std::string& title,
                  const experiment::ReportSettings& report, bool print) {
  const experiment::ResultsDb db(DatabaseIn(results_dir), true);
  const experiment::Table table = experiment::BuildTable(db, report.group_by, report.metrics);
  for (const auto& [format, ext] :
       {std::pair<std::string, std::string>{"md", "md"}, {"csv", "csv"}, {"latex", "tex"}}) {
    const std::string text = experiment::FormatTable(table, format);
    core::WriteFileAtomically(core::JoinUnder(results_dir, fmt::format("table.{}", ext), "table"),
                              text);
    if (print && format == "md") std::fputs(text.c_str(), stdout);
  }
  if (experiment::PlottingAvailable() && !table.rows.empty() && !table.metrics.empty()) {
    experiment::PlotTable(table, core::JoinUnder(results_dir, "plots", "plots"), title);
  }
}

struct RunArgs {
  std::string config;
  int jobs = 0;
  std::string shard;
  bool fresh = false;
  std::string results_root = "results";
  double max_trial_seconds = 0.0;
  std::string max_trial_memory;
};

// a word as the shell reads it back
std::string ShellQuoted(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./:=@%+-,", c);
  });
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// the command that finishes an interrupted run: the same options, never --fresh (which would
// delete what was stored)
std::string RerunCommand(const RunArgs& a) {
  std::string out = "rpd run " + ShellQuoted(a.config);
  if (a.results_root != "results") out += " --results " + ShellQuoted(a.results_root);
  if (a.jobs > 0) out += fmt::format(" --jobs {}", a.jobs);
  if (!a.shard.empty()) out += " --shard " + ShellQuoted(a.shard);
  if (a.max_trial_seconds > 0) out += fmt::format(" --max-trial-seconds {}", a.max_trial_seconds);
  if (!a.max_trial_memory.empty()) out += " --max-trial-memory " + ShellQuoted(a.max_trial_memory);
  return out;
}

void AddExperimentCommands(CLI::App& app) {
  auto run_args = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand(
      "run", "run an experiment: every cell and trial of the config, results in results/NAME/");
  run->add_option("config", run_args->config, "experiment config (experiments/NAME.yaml)")
      ->required();
  run->add_option("--jobs", run_args->jobs, "trials run in parallel (default: the machine's cores)")
      ->check(CLI::Range(0, 4096));
  run->add_option("--shard", run_args->shard,
                  "I/N: run every N-th trial (0-based I) into results/NAME/shard-I-of-N.sqlite");
  run->add_flag("--fresh", run_args->fresh, "delete stored results first (a changed config)");
  run->add_option("--results", run_args->results_root, "results root folder (default: results)");
  run->add_option("--max-trial-seconds", run_args->max_trial_seconds,
                  "stop a trial that runs longer (recorded crashed: timeout; the run goes on); "
                  "trials then run in child processes")
      ->check(CLI::PositiveNumber);
  run->add_option("--max-trial-memory", run_args->max_trial_memory,
                  "stop a trial whose process grows past this resident size, e.g. 4G (recorded "
                  "crashed: memory; the run goes on); trials then run in child processes");
  run->callback([run_args] {
    const experiment::Experiment e = experiment::LoadExperiment(run_args->config);
    experiment::RunOptions options;
    options.results_dir = core::JoinUnder(run_args->results_root, e.base.name, "name");
    options.jobs = run_args->jobs;
    options.fresh = run_args->fresh;
    options.provenance = FullProvenance();
    options.max_trial_seconds = run_args->max_trial_seconds;
    if (!run_args->max_trial_memory.empty()) {
      options.max_trial_memory =
          experiment::ParseMemorySize(run_args->max_trial_memory, "--max-trial-memory");
    }
    options.handle_signals = true;
    options.rerun_command = RerunCommand(*run_args);
    if (!run_args->shard.empty()) {
      const auto slash = run_args->shard.find('/');
      try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        std::size_t used = 0;
        options.shard_index = std::stoi(run_args->shard.substr(0, slash), &used);
        if (used != slash) throw std::invalid_argument("trailing");
        const std::string count = run_args->shard.substr(slash + 1);
        options.shard_count = std::stoi(count, &used);
        if (used != count.size()) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        throw ConfigError(
            fmt::format("--shard: expected I/N such as 0/4; got '{}'", run_args->shard));
      }
    }
    experiment::PipelineCache cache;
    const experiment::RunSummary summary = experiment::RunExperiment(
        e,
        [&cache](const experiment::Cell& cell, int trial, std::uint64_t seed) {
          return experiment::RunPipelineTrial(cell, trial, seed, cache);
        },
        options);
    if (experiment::MpiContext::Get().rank != 0) return;
    std::string limits;
    if (summary.timed_out > 0 || summary.out_of_memory > 0) {
      limits = fmt::format(" ({} timeout, {} memory)", summary.timed_out, summary.out_of_memory);
    }
    if (summary.stopped_by != 0) {
      // no tables for a partial run: they would look complete
      std::fprintf(stderr,
                   "rpd run: stopped by %s: %d trials ran, %d already stored, %d crashed%s, %d "
                   "not run: %s\nrpd run: rerun to finish: %s\n",
                   summary.stopped_by == SIGINT ? "SIGINT" : "SIGTERM", summary.ran,
                   summary.skipped, summary.crashed, limits.c_str(), summary.not_run,
                   summary.database.c_str(), options.rerun_command.c_str());
      throw ExitCode{128 + summary.stopped_by};
    }
    std::fprintf(stderr, "rpd run: %d trials ran, %d already stored, %d crashed%s: %s\n",
                 summary.ran, summary.skipped, summary.crashed, limits.c_str(),
                 summary.database.c_str());
    if (options.shard_count == 1)
      WriteReports(options.results_dir, e.base.name, e.base.report, true);
    if (summary.crashed > 0) throw ExitCode{3};
  });

  struct TableArgs {
    std::string dir;
    std::string format = "md";
    std::vector<std::string> group_by;
    std::vector<std::string> metrics;
  };
  auto args = std::make_shared<TableArgs>();
  auto* table = app.add_subcommand(
      "table", "print the results table: mean ± 95 % CI per cell and system, failure counts");
  table->add_option("results", args->dir, "results folder (results/NAME)")->required();
  table->add_option("--format", args->format, "md (default), csv or latex")
      ->check(CLI::IsMember({"md", "csv", "latex"}));
  table->add_option("--group-by", args->group_by, "config paths naming a row (default: the sweep)");
  table->add_option("--metrics", args->metrics, "metric columns (default: all)");
  table->callback([args] {
    const experiment::ResultsDb db(DatabaseIn(args->dir), true);
    std::fputs(experiment::FormatTable(experiment::BuildTable(db, args->group_by, args->metrics),
                                       args->format)
                   .c_str(),
               stdout);
  });

  auto plot_dir = std::make_shared<std::string>();
  auto* plot = PlotCommand(app);
  plot->require_subcommand(0, 1);
  plot->add_option("results", *plot_dir,
                   "results folder: writes results/NAME/plots/METRIC.{png,svg} (or: plot trace)");
  plot->callback([plot, plot_dir] {
    if (!plot->get_subcommands().empty()) return;  // `rpd plot trace ...`
    if (plot_dir->empty()) throw ConfigError("rpd plot: expected RESULTS_DIR or `trace TRACE.csv`");
    const experiment::ResultsDb db(DatabaseIn(*plot_dir), true);
    const auto files =
        experiment::PlotTable(experiment::BuildTable(db),
                              core::JoinUnder(*plot_dir, "plots", "plots"), db.Meta("experiment"));
    for (const auto& f : files) std::printf("%s\n", f.c_str());
  });

  auto* list = app.add_subcommand("list", "list what a config can name, with typed options");
  list->require_subcommand(1);
  list->add_subcommand("config", "every experiment config path: type, default, constraint, help")
      ->callback([] {
        for (const auto& f : core::DescribeConfig<experiment::ExperimentConfig>()) {
          if (f.type == "map") continue;
          fmt::print("{} ({}{}) default {}{}{}{}{}\n", f.path, f.type,
                     f.required ? ", required" : "", f.default_value,
                     f.constraint.empty() ? "" : ", ", f.constraint, f.doc.empty() ? "" : ": ",
                     f.doc);
        }
      });
  list->add_subcommand("segmenters", "segmenter kinds and their options")->callback([] {
    std::fputs(analysis::FormatSegmenterList().c_str(), stdout);
  });
  list->add_subcommand("oracles", "oracle kinds and their options")->callback([] {
    for (const auto& info : oracles::OracleRegistry()) {
      std::printf("%s: %s\n", info.name.c_str(), info.help.c_str());
      for (const auto& f : info.options) {
        std::printf("  %s (%s) default %s%s%s\n", f.path.c_str(), f.type.c_str(),
                    f.default_value.c_str(), f.doc.empty() ? "" : ": ", f.doc.c_str());
      }
    }
  });

  auto merge_dir = std::make_shared<std::string>();
  auto* merge = app.add_subcommand(
      "merge",
      "merge RESULTS/shard-I-of-N.sqlite (from `rpd run --shard I/N`) into results.sqlite");
  merge->add_option("results", *merge_dir, "results folder (results/NAME)")->required();
  merge->callback([merge_dir] {
    const int copied = experiment::MergeShards(*merge_dir);
    std::printf("merged %d trials into %s/results.sqlite\n", copied, merge_dir->c_str());
  });
}
RPD_REGISTER_COMMANDS(AddExperimentCommands);

}  // namespace
}  // namespace rpd::cli
