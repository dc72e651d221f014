#pragma once

// Batches of demonstrations written as trace files (`rpd generate`).

#include <cstdint>
#include <string>
#include <vector>

#include "framework/demo/demonstrator.h"

namespace rpd::demo {

/// The repository's data root: $RPD_DATA_DIR when set, else the source directory rpd was built
/// from.
std::string DataRoot();

/// `name_or_path` if it names an existing file; else a scenario name resolved to
/// "<DataRoot()>/datasets/scenarios/NAME.yaml". Throws ConfigError when neither exists (listing
/// the scenarios found there).
std::string ResolveScenarioPath(const std::string& name_or_path);

/// `path` if it exists, else "<DataRoot()>/path" (for robots/puma260/puma260.urdf and the like).
std::string ResolveDataPath(const std::string& path);

struct GenerateOptions {
  std::string scenario;            ///< name or path
  int count = 1;                   ///< number of demonstrations
  std::uint64_t seed = 0;          ///< batch seed: trace i uses DemonstrationSeed(seed, i)
  std::string out_dir;             ///< created if missing
  std::string profile = "novice";  ///< built-in name or YAML path
  std::string robot = "robots/puma260/puma260.urdf";
  DemonstratorConfig config;  ///< sample_rate_hz is the --rate
  bool progress = true;       ///< a progress bar on a terminal
  /// demonstrations per index until one succeeds, as a person redoes a fumbled one (attempt k > 0
  /// uses DeriveSeed(DemonstrationSeed(seed, i), "retry<k>", "demo"), as experiments do; 1: none
  /// redone)
  int attempts = 3;
};

struct GenerateReport {
  std::vector<std::string> written;   ///< CSV paths, in index order
  std::vector<std::string> failures;  ///< "index i (seed s): reason" of failed demonstrations
  std::vector<std::string> redone;    ///< "index i: attempt k (seed s): reason" of fumbled ones
  double simulated_time = 0.0;        ///< s, summed
};

/// Writes trace i (i = 0 .. count - 1) as OUT/SCENARIO_iiii.csv + .json for every demonstration
/// that succeeds, plus OUT/demonstrator.yaml (the resolved config) and OUT/profile.yaml. The
/// sidecar's extra field "batch" holds {seed, index}. Throws ConfigError, IoError, ParseError for
/// bad inputs; a fumbled demonstration is done again (GenerateOptions::attempts), one that fails
/// every attempt is listed in the report (its trace is not written). The sidecar's "batch" also
/// holds "attempt" when the first attempt failed.
GenerateReport GenerateTraces(const GenerateOptions& options);

}  // namespace rpd::demo
