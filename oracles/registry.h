#pragma once

// Oracles chosen by name (`rpd induce --oracle KIND`, experiment configs): the registry lists each
// oracle with its help text and typed options (core::FieldDescription, so `rpd list oracles` can
// print them), and MakeOracle builds one from an OracleConfig:
//
//   oracle:
//     kind: noisy                   # perfect | noisy | accept_all | scripted | console
//     noisy: {error_rate: 0.1, seed: 7, key: trial-3}
//     scripted: {answers: tests/data/induction/paper_case_answers.yaml}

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

struct OracleConfig {
  std::string kind = "perfect";
  PerfectOracleOptions perfect;
  NoisyOracleOptions noisy;
  ScriptedOracleOptions scripted;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind, core::OneOf{{"perfect", "noisy", "accept_all", "scripted", "console"}},
             core::Doc{"which oracle answers the dialog"});
    a->Visit("perfect", &perfect);
    a->Visit("noisy", &noisy);
    a->Visit("scripted", &scripted);
    if (a->reading() && kind == "scripted" && scripted.answers.empty()) {
      a->Fail("scripted", "expected scripted.answers (the answers file) for kind scripted; got none");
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
  const world::Scenario* scenario = nullptr;   // perfect, noisy: the true intention
  std::vector<dialog::ReviewItem> ground_truth;  // perfect, noisy: the true segmentation
  std::istream* in = nullptr;                  // console (default std::cin)
  std::ostream* out = nullptr;                 // console (default std::cerr)
};

/// Builds the oracle `config.kind`. Throws rpd::ConfigError for an unknown kind (listing the
/// choices) or when perfect / noisy get no scenario; what the oracle's constructor throws (the
/// scripted oracle reads its file here).
std::unique_ptr<dialog::Oracle> MakeOracle(const OracleConfig& config,
                                           const OracleContext& context);

}  // namespace rpd::oracles
