// Induction time: the seed's example (paper_case, perfect oracle), and its growth with the number
// of object groups on synthetic demonstrations: N cubes on a square grid of a large tray, each
// moved to its own place on a second grid of the same tray (N groups, N movable objects, every
// group intended with the accept_all oracle, so the backward trace keeps all of them and the loop
// search runs over the whole sequence). Floor (issue 7): 64 groups in under 50 ms.
// BM_InduceDistractors grows the number of objects alone: 8 groups as above, and D cubes that are
// never touched on a second tray (they enter the world's relations, the space checks and the
// object selection criteria, but form no group).

#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "framework/dialog/session.h"
#include "framework/induction/induce.h"
#include "oracles/accept_all_oracle.h"
#include "oracles/perfect_oracle.h"

namespace rpd::induction {
namespace {

// n 20 mm cubes named prefix1 ... prefixn, row by row on a square grid of `pitch` from `corner`
std::vector<world::Object> CubeGrid(const std::string& prefix, int n, const Eigen::Vector3d& corner,
                                    double pitch) {
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  std::vector<world::Object> cubes;
  for (int i = 0; i < n; ++i) {
    world::Object c;
    c.name = fmt::format("{}{}", prefix, i + 1);
    c.type = "cube";
    c.shape = world::Shape::Box(0.02, 0.02, 0.02);
    c.X_WO = world::Pose(corner + Eigen::Vector3d((i % side) * pitch, (i / side) * pitch, 0));
    cubes.push_back(c);
  }
  return cubes;
}

// a 10 mm thick tray of size_x by size_y with its base centre at `position`
world::Object Tray(const std::string& name, double size_x, double size_y,
                   const Eigen::Vector3d& position) {
  world::Object tray;
  tray.name = name;
  tray.type = "tray";
  tray.role = world::ObjectRole::kSupport;
  tray.shape = world::Shape::Box(size_x, size_y, 0.01);
  tray.X_WO = world::Pose(position);
  return tray;
}

world::Scenario SyntheticScenario(int n, int distractors = 0) {
  world::Scenario s;
  s.config.name = "synthetic";
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  const double pitch = 0.04;
  const double width = side * pitch + 0.04;
  s.world.AddObject(Tray("tray", 2 * width + 0.1, width, Eigen::Vector3d(0.2, 0.0, 0.45)));
  const Eigen::Vector3d corner(0.2 - width - 0.05 + 0.04, -width / 2 + 0.04, 0.46);
  for (const world::Object& c : CubeGrid("c", n, corner, pitch)) {
    s.world.AddObject(c);
    world::ManipulationConfig m;
    m.object = c.name;
    m.to_position = c.X_WO.position + Eigen::Vector3d(width + 0.05, 0, 0);
    s.config.script.push_back(m);
  }
  if (distractors > 0) {
    const int dside = static_cast<int>(std::ceil(std::sqrt(distractors)));
    const double dwidth = dside * pitch + 0.04;
    const Eigen::Vector3d centre(0.2, width / 2 + 0.1 + dwidth / 2, 0.45);
    s.world.AddObject(Tray("tray2", dwidth, dwidth, centre));
    const Eigen::Vector3d dcorner =
        centre + Eigen::Vector3d(-dwidth / 2 + 0.04, -dwidth / 2 + 0.04, 0.01);
    for (const world::Object& c : CubeGrid("d", distractors, dcorner, pitch)) {
      s.world.AddObject(c);
    }
  }
  return s;
}

void BM_InduceSynthetic(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const world::Scenario s = SyntheticScenario(n);
  const trace::BoSequence bos = GroundTruthFromScenario(s);
  for (auto _ : state) {
    oracles::AcceptAllOracle oracle;
    dialog::Session session(oracle);
    const InductionResult r = Induce(s.world, bos, session);
    if (!r.ok) state.SkipWithError(r.reason.c_str());
    benchmark::DoNotOptimize(r.plan.precondition.size());
  }
  state.counters["groups"] = n;
  state.counters["bos"] = static_cast<double>(bos.bos.size());
  state.SetComplexityN(n);
}
BENCHMARK(BM_InduceSynthetic)
    ->RangeMultiplier(2)
    ->Range(4, 256)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

void BM_InduceDistractors(benchmark::State& state) {
  const int d = static_cast<int>(state.range(0));
  const world::Scenario s = SyntheticScenario(8, d);
  const trace::BoSequence bos = GroundTruthFromScenario(s);
  for (auto _ : state) {
    oracles::AcceptAllOracle oracle;
    dialog::Session session(oracle);
    const InductionResult r = Induce(s.world, bos, session);
    if (!r.ok) state.SkipWithError(r.reason.c_str());
    benchmark::DoNotOptimize(r.plan.precondition.size());
  }
  state.counters["groups"] = 8;
  state.counters["objects"] = 8 + d;
  state.SetComplexityN(8 + d);
}
BENCHMARK(BM_InduceDistractors)
    ->RangeMultiplier(4)
    ->Range(8, 1024)
    ->Unit(benchmark::kMillisecond)
    ->Complexity();

void BM_InducePaperCase(benchmark::State& state) {
  const world::Scenario s =
      world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml");
  const trace::BoSequence bos = GroundTruthFromScenario(s);
  for (auto _ : state) {
    oracles::PerfectOracle oracle(s, {});
    dialog::Session session(oracle);
    const InductionResult r = Induce(s.world, bos, session);
    if (!r.ok) state.SkipWithError(r.reason.c_str());
    benchmark::DoNotOptimize(r.plan.precondition.size());
  }
}
BENCHMARK(BM_InducePaperCase)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace rpd::induction
