#include "framework/demo/generate.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "framework/core/error.h"
#include "framework/core/progress.h"
#include "framework/core/random.h"
#include "framework/core/safe_path.h"
#include "framework/robot/robot_model.h"
#include "framework/trace/trace_io.h"

#ifndef RPD_DEMO_SOURCE_DIR
#define RPD_DEMO_SOURCE_DIR "."
#endif

namespace rpd::demo {

namespace fs = std::filesystem;

std::string DataRoot() {
  if (const char* env = std::getenv("RPD_DATA_DIR"); env != nullptr && env[0] != '\0') return env;
  return RPD_DEMO_SOURCE_DIR;
}

// the non-throwing forms: a name too long for the file system (or a path through a file) is
// "no such file", not a std::filesystem_error escaping as an internal error (fuzz finding)
static bool IsRegularFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string ResolveScenarioPath(const std::string& name_or_path) {
  if (IsRegularFile(name_or_path)) return name_or_path;
  const fs::path dir = fs::path(DataRoot()) / "datasets" / "scenarios";
  const fs::path candidate = dir / (name_or_path + ".yaml");
  if (name_or_path.find('/') == std::string::npos && IsRegularFile(candidate)) {
    return candidate.string();
  }
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  throw ConfigError(
      fmt::format("scenario: expected a scenario file or one of [{}] (in {}); got '{}'",
                  fmt::join(names, ", "), dir.string(), name_or_path));
}

std::string ResolveDataPath(const std::string& path) {
  std::error_code ec;
  if (fs::exists(path, ec)) return path;
  return (fs::path(DataRoot()) / path).string();
}

GenerateReport GenerateTraces(const GenerateOptions& options) {
  if (options.count < 0) {
    throw ConfigError(fmt::format("count: expected a number >= 0; got {}", options.count));
  }
  if (options.attempts < 1) {
    throw ConfigError(fmt::format("attempts: expected a number >= 1; got {}", options.attempts));
  }
  const world::Scenario scenario = world::LoadScenario(ResolveScenarioPath(options.scenario));
  const OperatorProfile profile = LoadOperatorProfile(options.profile);
  const robot::RobotModel model = robot::LoadRobotModel(ResolveDataPath(options.robot));
  // every file goes inside --out, checked before anything is written
  const std::string demonstrator_path =
      core::JoinUnder(options.out_dir, "demonstrator.yaml", "--out");
  const std::string profile_path = core::JoinUnder(options.out_dir, "profile.yaml", "--out");
  std::vector<std::string> trace_paths;
  for (int i = 0; i < options.count; ++i) {
    trace_paths.push_back(core::JoinUnder(
        options.out_dir, fmt::format("{}_{:04d}.csv", scenario.name(), i), "scenario name"));
  }
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) {
    throw IoError(
        fmt::format("{}: cannot create the output folder: {}", options.out_dir, ec.message()));
  }
  core::SaveYamlFile(options.config, demonstrator_path);
  core::SaveYamlFile(profile, profile_path);

  GenerateReport report;
  core::Progress progress(
      options.count, "generate " + scenario.name(),
      options.progress && options.count > 0 && core::Progress::IsTerminal(stderr), stderr);
  for (int i = 0; i < options.count; ++i) {
    const std::uint64_t first_seed = DemonstrationSeed(options.seed, i);
    Demonstration d;
    int attempt = 0;
    std::string reasons;
    while (attempt < options.attempts) {
      const std::uint64_t seed =
          attempt == 0 ? first_seed
                       : core::DeriveSeed(first_seed, fmt::format("retry{}", attempt), "demo");
      ++attempt;
      d = GenerateDemonstration(scenario, model, profile, seed, options.config);
      report.simulated_time += d.simulated_time;
      if (d.ok) break;
      reasons += fmt::format("{}attempt {} (seed {}): {}", reasons.empty() ? "" : "; ", attempt,
                             seed, d.reason);
      if (attempt < options.attempts) {
        report.redone.push_back(
            fmt::format("index {}: attempt {} (seed {}): {}", i, attempt, seed, d.reason));
      }
    }
    progress.Advance();
    if (!d.ok) {
      report.failures.push_back(fmt::format("index {}: {}", i, reasons));
      continue;
    }
    d.trace.metadata.extra["batch"] = {{"seed", options.seed}, {"index", i}};
    if (attempt > 1) d.trace.metadata.extra["batch"]["attempt"] = attempt;
    const std::string& path = trace_paths[static_cast<std::size_t>(i)];
    trace::WriteTrace(d.trace, path);
    report.written.push_back(path);
  }
  progress.Finish();
  return report;
}

}  // namespace rpd::demo
