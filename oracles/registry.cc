#include "oracles/registry.h"

#include <iostream>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "oracles/accept_all_oracle.h"
#include "oracles/console_oracle.h"

namespace rpd::oracles {

const std::vector<OracleInfo>& OracleRegistry() {
  static const std::vector<OracleInfo> registry = {
      {"perfect", "answers from the scenario's true intention and the ground-truth segmentation",
       core::DescribeConfig<PerfectOracleOptions>()},
      {"noisy", "the perfect answers with each item flipped with probability error_rate (seeded)",
       core::DescribeConfig<NoisyOracleOptions>()},
      {"accept_all", "takes every proposal: induction without dialog", {}},
      {"scripted", "answers read from a YAML answers file (regression tests)",
       core::DescribeConfig<ScriptedOracleOptions>()},
      {"console",
       "a person answers at the terminal (numbered items; end of input is an error)",
       {}},
  };
  return registry;
}

std::vector<std::string> OracleKinds(bool with_console) {
  std::vector<std::string> out;
  for (const auto& info : OracleRegistry()) {
    if (with_console || info.name != "console") out.push_back(info.name);
  }
  return out;
}

std::unique_ptr<dialog::Oracle> MakeOracle(const OracleConfig& config,
                                           const OracleContext& context) {
  const std::string& k = config.kind;
  if ((k == "perfect" || k == "noisy") && !context.scenario) {
    throw ConfigError(
        fmt::format("oracle {}: expected a scenario (its true intention); got none", k));
  }
  if (k == "perfect") {
    return std::make_unique<PerfectOracle>(*context.scenario, context.ground_truth, config.perfect);
  }
  if (k == "noisy") {
    return std::make_unique<NoisyOracle>(*context.scenario, context.ground_truth, config.noisy);
  }
  if (k == "accept_all") return std::make_unique<AcceptAllOracle>();
  if (k == "scripted") return std::make_unique<ScriptedOracle>(config.scripted);
  if (k == "console") {
    return std::make_unique<ConsoleOracle>(context.in ? *context.in : std::cin,
                                           context.out ? *context.out : std::cerr);
  }
  std::string choices;
  for (const auto& info : OracleRegistry()) choices += (choices.empty() ? "" : ", ") + info.name;
  throw ConfigError(fmt::format("oracle: expected one of [{}]; got '{}'", choices, k));
}

std::unique_ptr<dialog::Oracle> MakeInductionOracle(
    const InductionOracleOptions& options, const world::Scenario& scenario,
    const std::vector<dialog::ReviewItem>& ground_truth, std::istream& in, std::ostream& out) {
  if (options.kind == "scripted" && options.answers.empty()) {
    throw ConfigError("oracle scripted: expected an answers file; got none");
  }
  OracleConfig config;
  config.kind = options.kind;
  config.noisy.error_rate = options.error_rate;
  config.noisy.seed = options.seed;
  config.noisy.key = options.key;
  config.noisy.reask = options.reask;
  config.scripted.answers = options.answers;
  config.perfect.boundary_tolerance = options.boundary_tolerance;
  config.noisy.boundary_tolerance = options.boundary_tolerance;
  OracleContext context;
  context.scenario = &scenario;
  context.ground_truth = ground_truth;
  context.in = &in;
  context.out = &out;
  return MakeOracle(config, context);
}

}  // namespace rpd::oracles
