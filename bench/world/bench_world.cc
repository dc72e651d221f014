#include <string>

#include <benchmark/benchmark.h>

#include "framework/core/random.h"
#include "framework/world/manipulation.h"
#include "framework/world/relations.h"
#include "framework/world/scenario.h"
#include "framework/world/test_world.h"

namespace rpd::world {
namespace {

const std::string kScenarios = std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/";

// a large pallet world: draws until it has 12 slots and at least 10 cubes
World LargePalletWorld() {
  const Scenario scenario = LoadScenario(kScenarios + "pallet.yaml");
  core::RandomGenerator rng(7);
  for (;;) {
    World w = SampleTestWorld(scenario, rng);
    int cubes = 0;
    for (const Object& o : w.objects()) cubes += o.type == "cube";
    if (w.Compartments().size() == 12 && cubes >= 10) return w;
  }
}

void BM_ExtractRelationsPaperCase(benchmark::State& state) {
  const World world = LoadScenario(kScenarios + "paper_case.yaml").world;
  for (auto _ : state) benchmark::DoNotOptimize(ExtractRelations(world));
}
BENCHMARK(BM_ExtractRelationsPaperCase);

void BM_ExtractRelationsLargePallet(benchmark::State& state) {
  const World world = LargePalletWorld();
  for (auto _ : state) benchmark::DoNotOptimize(ExtractRelations(world));
}
BENCHMARK(BM_ExtractRelationsLargePallet);

void BM_HasSpacePaperCase(benchmark::State& state) {
  const World world = LoadScenario(kScenarios + "paper_case.yaml").world;
  const Eigen::Vector3d p(-0.070, 0.180, 0.530);
  for (auto _ : state) benchmark::DoNotOptimize(HasSpace(world, "cylinder", p));
}
BENCHMARK(BM_HasSpacePaperCase);

void BM_PaperCaseScript(benchmark::State& state) {
  const Scenario scenario = LoadScenario(kScenarios + "paper_case.yaml");
  for (auto _ : state) {
    World w = scenario.world;
    for (const ManipulationConfig& m : scenario.script()) {
      benchmark::DoNotOptimize(PickAndPlace(w, m.object, ManipulationTarget(w, m)));
    }
  }
}
BENCHMARK(BM_PaperCaseScript);

void BM_SampleTestWorldPallet(benchmark::State& state) {
  const Scenario scenario = LoadScenario(kScenarios + "pallet.yaml");
  core::RandomGenerator rng(3);
  for (auto _ : state) benchmark::DoNotOptimize(SampleTestWorld(scenario, rng));
}
BENCHMARK(BM_SampleTestWorldPallet);

}  // namespace
}  // namespace rpd::world
