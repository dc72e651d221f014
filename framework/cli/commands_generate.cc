// rpd generate: synthetic demonstrations of a scenario as trace files.
// rpd plot trace: a trace drawn like the seed's Figure 9.

#include <cstdio>
#include <string>

#include <fmt/format.h>

#include "framework/cli/command_registry.h"
#include "framework/core/error.h"
#include "framework/demo/generate.h"
#include "framework/demo/trace_plot.h"
#include "framework/trace/trace_io.h"

namespace rpd::cli {
namespace {

// `rpd plot` may be added by another commands_*.cc file too: share it
CLI::App* PlotCommand(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == "plot") return sub;
  }
  auto* plot = app.add_subcommand(
      "plot",
      "draw figures: a trace (rpd plot trace TRACE.csv) or an experiment (rpd plot RESULTS)");
  plot->require_subcommand(1);
  return plot;
}

void AddGenerateCommands(CLI::App& app) {
  struct Args {
    demo::GenerateOptions options;
    double rate_hz = 10.0;
    std::string config;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "generate", "simulate demonstrations of a scenario (teach bowl + Simbody PUMA) as traces");
  cmd->add_option("--scenario", args->options.scenario,
                  "scenario name (datasets/scenarios/NAME.yaml) or file")
      ->required();
  cmd->add_option("--count", args->options.count, "number of demonstrations")->required();
  cmd->add_option("--seed", args->options.seed, "batch seed (trace i: seed derived from S, demo/i)")
      ->required();
  cmd->add_option("--out", args->options.out_dir, "output folder")->required();
  cmd->add_option("--profile", args->options.profile,
                  "operator profile: expert, novice or a YAML file")
      ->capture_default_str();
  cmd->add_option("--rate", args->rate_hz, "trace sample rate, Hz")->capture_default_str();
  cmd->add_option("--config", args->config, "demonstrator config (YAML, demo::DemonstratorConfig)");
  cmd->add_option("--robot", args->options.robot, "robot URDF")->capture_default_str();
  cmd->add_option("--attempts", args->options.attempts,
                  "demonstrations per index until one succeeds (a fumbled one is done again with "
                  "a derived seed, as experiments do); 1: none redone")
      ->capture_default_str()
      ->check(PositiveNumber());
  cmd->callback([args] {
    demo::GenerateOptions o = args->options;
    if (!args->config.empty()) {
      o.config = core::LoadYamlFile<demo::DemonstratorConfig>(args->config);
    }
    o.config.sample_rate_hz = args->rate_hz;
    const demo::GenerateReport report = demo::GenerateTraces(o);
    std::printf("wrote %zu trace(s) to %s (%.1f s simulated)\n", report.written.size(),
                o.out_dir.c_str(), report.simulated_time);
    for (const std::string& r : report.redone) std::fprintf(stderr, "rpd: redone: %s\n", r.c_str());
    for (const std::string& f : report.failures)
      std::fprintf(stderr, "rpd: failed: %s\n", f.c_str());
    if (!report.failures.empty()) throw ExitCode{1};
  });

  auto plot_args = std::make_shared<std::pair<std::string, std::string>>();
  auto* plot = PlotCommand(app)->add_subcommand(
      "trace", "plot a trace: tool x, y, z over time, gripper events, labelled BO spans");
  plot->add_option("TRACE", plot_args->first, "trace CSV file")->required();
  plot->add_option("-o,--output", plot_args->second, "output .png or .svg")->required();
  plot->callback([plot_args] {
    const trace::Trace t = trace::ReadTrace(plot_args->first);
    demo::PlotTrace(t, plot_args->second);
    std::printf("wrote %s\n", plot_args->second.c_str());
  });
}
RPD_REGISTER_COMMANDS(AddGenerateCommands);

}  // namespace
}  // namespace rpd::cli
