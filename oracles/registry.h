#pragma once

// Oracles chosen by name (`rpd induce --oracle KIND`, experiment configs): the registry lists each
// oracle with its help text and typed options (core::FieldDescription, so `rpd list oracles` can
// print them), and MakeOracle builds one from an OracleConfig:
//
//   oracle:
//     kind: noisy                   # perfect | noisy | accept_all | scripted | console
//     noisy: {error_rate: 0.1, seed: 7, key: trial-3}
//     scripted: {answers: tests/data/induction/paper_case_answers.yaml}

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/yaml_archive.h"
#include "framework/dialog/oracle.h"
#include "framework/world/scenario.h"
#include "oracles/noisy_oracle.h"
#include "oracles/perfect_oracle.h"
#include "oracles/scripted_oracle.h"

namespace rpd::oracles {

/// The names of OracleRegistry() in its order; without the console oracle unless `with_console`
/// (a batch run has no person to ask).
std::vector<std::string> OracleKinds(bool with_console = true);

struct OracleConfig {
  std::string kind = "perfect";
  PerfectOracleOptions perfect;
  NoisyOracleOptions noisy;
  ScriptedOracleOptions scripted;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind, core::OneOf{OracleKinds()},
             core::Doc{"which oracle answers the dialog"});
    a->Visit("perfect", &perfect);
    a->Visit("noisy", &noisy);
    a->Visit("scripted", &scripted);
    if (a->reading() && kind == "scripted" && scripted.answers.empty()) {
      a->Fail("scripted",
              "expected scripted.answers (the answers file) for kind scripted; got none");
    }
  }
};

/// One registry entry.
struct OracleInfo {
  std::string name;
  std::string help;
  std::vector<core::FieldDescription> options;  // paths relative to the oracle's options
};

/// perfect, noisy, accept_all, scripted, console (in this order).
const std::vector<OracleInfo>& OracleRegistry();

/// What oracles may need besides their options.
struct OracleContext {
  const world::Scenario* scenario = nullptr;     // perfect, noisy: the true intention
  std::vector<dialog::ReviewItem> ground_truth;  // perfect, noisy: the true segmentation
  std::istream* in = nullptr;                    // console (default std::cin)
  std::ostream* out = nullptr;                   // console (default std::cerr)
};

/// Builds the oracle `config.kind`. Throws rpd::ConfigError for an unknown kind (listing the
/// choices) or when perfect / noisy get no scenario; what the oracle's constructor throws (the
/// scripted oracle reads its file here).
std::unique_ptr<dialog::Oracle> MakeOracle(const OracleConfig& config,
                                           const OracleContext& context);

/// The oracle settings of one induction, as `rpd induce` and an experiment's `oracle:` section
/// give them.
struct InductionOracleOptions {
  std::string kind = "perfect";  ///< a name of OracleRegistry()
  double error_rate = 0.1;       ///< noisy: probability of flipping an answered item
  std::uint64_t seed = 0;        ///< noisy: the seed of its stream
  std::string key;               ///< noisy: the trial key of its stream
  std::string answers;           ///< scripted: the answers file (required for scripted)
  /// perfect, noisy: seconds within which a proposed BO boundary is accepted in the review
  double boundary_tolerance = 0.3;
  /// noisy: how a re-asked question is answered (NoisyOracleOptions::reask: revise / redraw)
  std::string reask = "revise";
};

/// The oracle of an induction from a demonstration of `scenario`: the perfect and noisy oracles
/// answer from its true intention and from `ground_truth` (the true segmentation, for the
/// segmentation review; empty when unknown); the noisy one draws from
/// core::DeriveStream(options.seed, options.key, "oracle.noisy"); the console oracle asks on `in`
/// and prompts on `out`. The one way `rpd induce` and the experiment pipeline make their oracle.
/// Throws rpd::ConfigError for an unknown kind ("oracle: expected one of [...]") or a scripted
/// oracle without answers ("oracle scripted: expected an answers file; got none"), and what
/// MakeOracle throws.
std::unique_ptr<dialog::Oracle> MakeInductionOracle(
    const InductionOracleOptions& options, const world::Scenario& scenario,
    const std::vector<dialog::ReviewItem>& ground_truth, std::istream& in, std::ostream& out);

}  // namespace rpd::oracles
