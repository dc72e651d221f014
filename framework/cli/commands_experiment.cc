// rpd table RESULTS_DIR [--format md|csv|latex]   and   rpd merge RESULTS_DIR

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "framework/cli/command_registry.h"
#include "framework/core/error.h"
#include "framework/experiment/report.h"
#include "framework/experiment/results_db.h"
#include "framework/experiment/runner.h"

namespace rpd::cli {
namespace {

std::string DatabaseIn(const std::string& results_dir) {
  const std::string path = (std::filesystem::path(results_dir) / "results.sqlite").string();
  if (!std::filesystem::exists(path)) {
    throw IoError(
        fmt::format("{}: no results database (run `rpd run` or `rpd merge` first)", path));
  }
  return path;
}

void AddExperimentCommands(CLI::App& app) {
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
