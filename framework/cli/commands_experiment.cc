// rpd run CONFIG, rpd table RESULTS, rpd plot RESULTS, rpd report RESULTS, rpd merge RESULTS,
// rpd list ...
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
#include "framework/demo/trace_plot.h"
#include "framework/experiment/mpi_transport.h"
#include "framework/experiment/pipeline.h"
#include "framework/experiment/plot.h"
#include "framework/experiment/report.h"
#include "framework/experiment/report_html.h"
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
  return app.add_subcommand(
      "plot",
      "draw figures: a trace (rpd plot trace TRACE.csv) or an experiment (rpd plot RESULTS)");
}

// results/NAME/results.sqlite -> the headline table on stdout, results/NAME/table.{md,csv,tex}
// (every metric), headline.{md,tex}, plots/METRIC.{png,svg} (the headline metrics) and report.html,
// with the report settings of the config run
void WriteReports(const std::string& results_dir, const experiment::ReportSettings& report,
                  bool print) {
  namespace fs = std::filesystem;
  const experiment::ResultsDb db(DatabaseIn(results_dir), true);
  const experiment::Table full = experiment::BuildTable(db, report.group_by, report.metrics);
  const experiment::Table headline =
      experiment::BuildTable(db, report.group_by, experiment::HeadlineMetrics(db, report));
  for (const auto& [format, ext] :
       {std::pair<std::string, std::string>{"md", "md"}, {"csv", "csv"}, {"latex", "tex"}}) {
    core::WriteFileAtomically(core::JoinUnder(results_dir, fmt::format("table.{}", ext), "table"),
                              experiment::FormatTable(full, format));
    if (format == "csv") continue;
    const std::string text =
        experiment::FormatTable(headline, format, experiment::TableStyle::kHeadline);
    core::WriteFileAtomically(
        core::JoinUnder(results_dir, fmt::format("headline.{}", ext), "table"), text);
    if (print && format == "md") std::fputs(text.c_str(), stdout);
  }
  std::vector<experiment::HtmlFigure> figures;
  if (demo::PlottingAvailable() && !headline.rows.empty() && !headline.metrics.empty()) {
    const fs::path plots = core::JoinUnder(results_dir, "plots", "plots");
    const auto files = experiment::PlotTable(headline, plots.string(), db.Meta("experiment"));
    // figures of an earlier run (other metrics) would look current: remove them
    for (const auto& entry : fs::directory_iterator(plots)) {
      const auto ext = entry.path().extension();
      if ((ext == ".png" || ext == ".svg") &&
          std::find(files.begin(), files.end(), entry.path().string()) == files.end()) {
        fs::remove(entry.path());
      }
    }
    for (const auto& f : files) {
      if (fs::path(f).extension() == ".svg") {
        figures.push_back({fs::path(f).stem().string(), core::ReadFile(f)});
      }
    }
  }
  core::WriteFileAtomically(core::JoinUnder(results_dir, "report.html", "report"),
                            experiment::FormatHtmlReport(db, figures, &report));
}

struct RunArgs {
  std::string config;
  int jobs = 0;
  std::string shard;
  bool fresh = false;
  bool save_worlds = false;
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
  if (a.save_worlds) out += " --save-worlds";
  if (a.max_trial_seconds > 0) out += fmt::format(" --max-trial-seconds {}", a.max_trial_seconds);
  if (!a.max_trial_memory.empty()) out += " --max-trial-memory " + ShellQuoted(a.max_trial_memory);
  return out;
}

void AddExperimentCommands(CLI::App& app) {
  auto run_args = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand(
      "run",
      "run an experiment: every cell and trial of the config into results/NAME/results.sqlite "
      "(resumable), then print its headline table and write its tables, figures and report.html");
  run->add_option("config", run_args->config, "experiment config (experiments/NAME.yaml)")
      ->required();
  run->add_option("--jobs", run_args->jobs, "trials run in parallel (default: the machine's cores)")
      ->check(CLI::Range(0, 4096));
  run->add_option("--shard", run_args->shard,
                  "I/N: run every N-th trial (0-based I) into results/NAME/shard-I-of-N.sqlite");
  run->add_flag("--fresh", run_args->fresh, "delete stored results first (a changed config)");
  run->add_option("--results", run_args->results_root, "results root folder (default: results)");
  run->add_flag("--save-worlds", run_args->save_worlds,
                "also write each trial's labelled test worlds to "
                "results/NAME/worlds/cell<C>/trial<T>/ (as `rpd worlds` writes them)");
  run->add_option("--max-trial-seconds", run_args->max_trial_seconds,
                  "stop a trial that runs longer (recorded crashed: timeout; the run goes on); "
                  "trials then run in child processes")
      ->check(PositiveNumber());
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
    experiment::PipelineOptions pipeline;
    const std::string worlds_dir = (std::filesystem::path(options.results_dir) / "worlds").string();
    // worlds of an earlier run are stale once its results are deleted
    if (options.fresh && experiment::MpiContext::Get().rank == 0) {
      std::filesystem::remove_all(worlds_dir);
    }
    if (run_args->save_worlds) pipeline.worlds_dir = worlds_dir;
    // content-addressed (hash of training data and config): never stale, kept across --fresh
    pipeline.models_dir = (std::filesystem::path(options.results_dir) / "models").string();
    const experiment::RunSummary summary = experiment::RunExperiment(
        e,
        [&cache, &pipeline](const experiment::Cell& cell, int trial, std::uint64_t seed) {
          return experiment::RunPipelineTrial(cell, trial, seed, cache, pipeline);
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
    if (options.shard_count == 1) WriteReports(options.results_dir, e.base.report, true);
    if (summary.crashed > 0) throw ExitCode{3};
  });

  struct TableArgs {
    std::string dir;
    std::string format = "md";
    bool all = false;
    std::vector<std::string> group_by;
    std::vector<std::string> metrics;
    bool trials = false;
  };
  auto args = std::make_shared<TableArgs>();
  auto* table = app.add_subcommand(
      "table",
      "print the results table from stored results: the headline metrics (report.headline), "
      "--all for every metric; rates with 95 % Wilson intervals, other metrics mean ± 95 % t");
  table->add_option("results", args->dir, "results folder (results/NAME)")->required();
  table->add_option("--format", args->format, "md (default), csv or latex")
      ->check(CLI::IsMember({"md", "csv", "latex"}));
  table->add_flag("--all", args->all,
                  "every metric (report.metrics), with crashed trials, failure counts and the "
                  "failures by class");
  table->add_option("--group-by", args->group_by,
                    "swept config paths naming a row (default: report.group_by, else the sweep)");
  table->add_option("--metrics", args->metrics,
                    "metric columns (default: the headline, or with --all every metric)");
  table->add_flag("--trials", args->trials,
                  "one row per trial instead: cell, key, trial, seed, world seed (`rpd worlds "
                  "--seed`), status (md or csv)");
  table->callback([args] {
    const experiment::ResultsDb db(DatabaseIn(args->dir), true);
    if (args->trials) {
      std::fputs(experiment::FormatTrials(db, args->format).c_str(), stdout);
      return;
    }
    const experiment::ReportSettings report = experiment::StoredReportSettings(db);
    const auto group_by = args->group_by.empty() ? report.group_by : args->group_by;
    std::vector<std::string> metrics = args->metrics;
    if (metrics.empty()) {
      metrics = args->all ? report.metrics : experiment::HeadlineMetrics(db, report);
    }
    const auto style =
        args->all ? experiment::TableStyle::kFull : experiment::TableStyle::kHeadline;
    std::fputs(
        experiment::FormatTable(experiment::BuildTable(db, group_by, metrics), args->format, style)
            .c_str(),
        stdout);
  });

  struct PlotArgs {
    std::string dir;
    bool all = false;
  };
  auto plot_args = std::make_shared<PlotArgs>();
  auto* plot = PlotCommand(app);
  plot->require_subcommand(0, 1);
  plot->add_option("results", plot_args->dir,
                   "results folder: draws results/NAME/plots/METRIC.{png,svg} for the headline "
                   "metrics (lines with 95 % bands over a numeric sweep, bars otherwise)");
  plot->add_flag("--all", plot_args->all, "a figure for every metric, not only the headline");
  plot->callback([plot, plot_args] {
    if (!plot->get_subcommands().empty()) return;  // `rpd plot trace ...`
    if (plot_args->dir.empty()) {
      throw ConfigError("rpd plot: expected RESULTS_DIR or `trace TRACE.csv`");
    }
    const experiment::ResultsDb db(DatabaseIn(plot_args->dir), true);
    const experiment::ReportSettings report = experiment::StoredReportSettings(db);
    const auto metrics = plot_args->all ? report.metrics : experiment::HeadlineMetrics(db, report);
    const auto files = experiment::PlotTable(experiment::BuildTable(db, report.group_by, metrics),
                                             core::JoinUnder(plot_args->dir, "plots", "plots"),
                                             db.Meta("experiment"));
    for (const auto& f : files) std::printf("%s\n", f.c_str());
  });

  struct ReportArgs {
    std::string dir;
    std::string out;
    bool all = false;
  };
  auto report_args = std::make_shared<ReportArgs>();
  auto* report = app.add_subcommand(
      "report",
      "write one self-contained HTML page of stored results: config, provenance, headline "
      "table, figures, failure classes linked to the trials");
  report->add_option("results", report_args->dir, "results folder (results/NAME)")->required();
  report->add_option("-o,--output", report_args->out, "the page to write (report.html)")
      ->required();
  report->add_flag("--all", report_args->all, "a figure for every metric, not only the headline");
  report->callback([report_args] {
    const experiment::ResultsDb db(DatabaseIn(report_args->dir), true);
    experiment::HtmlReportOptions options;
    options.all_figures = report_args->all;
    experiment::WriteHtmlReport(db, report_args->out, options);
    std::printf("wrote %s\n", report_args->out.c_str());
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
