// rpd world relations FILE: print the relations of a world file or of a scenario's initial world
// (with --after-script: of the world after its demonstration script), one atom per line in the
// seed's notation (positions in millimetres).
// rpd world sample SCENARIO --seed K [--index I] [--out FILE]: test world I (default 0) of world
// seed K (world::DrawTestWorld: the world `rpd worlds --seed K` writes as worlds/worldI.yaml, and
// that an experiment trial with world seed K scores on as its world I), as a world file (stdout
// without --out).
// rpd world check FILE: read a world or scenario file strictly; print "ok" or the located error.
//
// A file is a scenario when its top level has a `world:` key. Errors (file:line:col: key: ...)
// exit 2; a script manipulation that fails prints its reason and exits 1.

#include <cstdint>
#include <cstdio>
#include <string>

#include "framework/cli/command_registry.h"
#include "framework/core/atomic_file.h"
#include "framework/world/manipulation.h"
#include "framework/world/relations.h"
#include "framework/world/scenario.h"
#include "framework/world/test_world.h"
#include "framework/world/world_file.h"

namespace rpd::cli {
namespace {

using namespace rpd::world;

void AddWorldCommands(CLI::App& app) {
  auto* cmd = app.add_subcommand("world", "world and scenario files: relations, sample, check");
  cmd->require_subcommand(1);

  auto* relations = cmd->add_subcommand("relations", "print the relations of a world or scenario");
  static std::string relations_file;
  static bool after_script = false;
  relations->add_option("FILE", relations_file, "world file or scenario file")->required();
  relations->add_flag("--after-script", after_script,
                      "apply the scenario's demonstration script first");
  relations->callback([] {
    World w;
    if (IsScenarioFile(relations_file)) {
      const Scenario scenario = LoadScenario(relations_file);
      w = scenario.world;
      if (after_script) {
        for (size_t i = 0; i < scenario.script().size(); ++i) {
          const ManipulationConfig& m = scenario.script()[i];
          const PickAndPlaceResult r = PickAndPlace(w, m.object, ManipulationTarget(w, m));
          if (!r.ok) {
            std::fprintf(stderr, "manipulation %zu (%s): %s\n", i + 1, m.object.c_str(),
                         r.reason.c_str());
            throw ExitCode{1};
          }
        }
      }
    } else {
      if (after_script) throw ConfigError("--after-script needs a scenario file");
      w = LoadWorldFile(relations_file);
    }
    for (const Fact& f : ExtractRelations(w)) std::printf("%s\n", FormatFact(f).c_str());
  });

  auto* sample = cmd->add_subcommand("sample", "draw a test world from a scenario's variations");
  static std::string sample_file;
  static std::uint64_t seed = 1;
  static int index = 0;
  static std::string out;
  sample->add_option("SCENARIO", sample_file, "scenario file")->required();
  sample->add_option("--seed", seed, "world seed of the draw (as `rpd worlds --seed`)");
  sample->add_option("--index", index, "which world of the seed (0-based, as worldI.yaml)")
      ->check(CLI::Range(0, 1000000));
  sample->add_option("--out", out, "world file to write (default: stdout)");
  sample->callback([] {
    const Scenario scenario = LoadScenario(sample_file);
    const World w = DrawTestWorld(scenario, seed, index);
    if (out.empty()) {
      std::printf("%s", SaveWorldString(w).c_str());
    } else {
      SaveWorldFile(w, out);
    }
  });

  auto* check = cmd->add_subcommand("check", "read a world or scenario file strictly");
  static std::string check_file;
  check->add_option("FILE", check_file, "world file or scenario file")->required();
  check->callback([] {
    if (IsScenarioFile(check_file)) {
      LoadScenario(check_file);
    } else {
      LoadWorldFile(check_file);
    }
    std::printf("ok\n");
  });
}

RPD_REGISTER_COMMANDS(AddWorldCommands);

}  // namespace
}  // namespace rpd::cli
