// Benchmarks of framework/execution (issue 8):
//  - selection over a knowledge base of 1,000 plans in a 100-object world (greedy and cost);
//  - execution speed on the Simbody PUMA: simulated seconds per wall second (counter sim_per_wall).
// Run: build-*/bench/execution/bench_execution --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true

#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "framework/core/yaml_archive.h"
#include "framework/dialog/session.h"
#include "framework/execution/execution.h"
#include "framework/language/text_format.h"
#include "framework/world/world_file.h"
#include "oracles/perfect_oracle.h"

namespace rpd::execution {
namespace {

struct Fixture {
  world::Scenario s;
  ExecutablePlan plan;
  language::Condition goal;
  robot::RobotModel robot;
  Fixture() {
    s = world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml");
    oracles::PerfectOracle oracle(s, {});
    dialog::Session session(oracle);
    auto r = induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
    plan = FromStored(induction::MakeStoredPlan(r.plan, s.world, "paper_case", "paper_case"));
    std::string text;
    for (const auto& g : s.intention().goal) text += (text.empty() ? "" : " ^ ") + g;
    goal = language::ParseCondition(text);
    robot = robot::LoadRobotModel(std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf");
  }
};
const Fixture& F() {
  static const Fixture f;
  return f;
}

// 999 plans whose postconditions name other compartments (shelfK), then the real plan.
std::vector<ExecutablePlan> KnowledgeBase1000() {
  std::vector<ExecutablePlan> kb;
  const std::string text = language::FormatPlanFile(F().plan.file);
  for (int k = 0; k < 999; ++k) {
    std::string t = text;
    for (const std::string from : {"shelf9", "shelf10"}) {
      const std::string to = from + "x" + std::to_string(k);
      for (size_t p = t.find(from); p != std::string::npos; p = t.find(from, p + to.size())) {
        t.replace(p, from.size(), to);
      }
    }
    kb.push_back(ExecutablePlan{language::ParsePlanFile(t), F().plan.entry});
  }
  kb.push_back(F().plan);
  return kb;
}

// the paper_case world plus cubes on a second tray: 100 objects in all
world::World World100() {
  world::WorldConfig c = world::DescribeWorld(F().s.world);
  world::ObjectConfig tray2;
  tray2.name = "tray2";
  tray2.type = "tray";
  tray2.role = "support";
  tray2.box = Eigen::Vector3d(0.40, 0.40, 0.01);
  tray2.position = Eigen::Vector3d(0.0, -0.30, 0.45);
  c.objects.push_back(tray2);
  for (int i = 0; static_cast<int>(c.objects.size()) < 100; ++i) {
    world::ObjectConfig o;
    o.name = "d" + std::to_string(i);
    o.type = "cube";
    o.box = Eigen::Vector3d(0.02, 0.02, 0.02);
    o.position = Eigen::Vector3d(-0.18 + 0.04 * (i % 10), -0.48 + 0.04 * (i / 10), 0.46);
    c.objects.push_back(o);
  }
  return world::LoadWorldString(core::SaveYamlString(c), "world100.yaml");
}

void BM_Selection1000Plans(benchmark::State& state) {
  static const std::vector<ExecutablePlan> kb = KnowledgeBase1000();
  static const world::World w = World100();
  ExecutionOptions o;
  o.selection = state.range(0) ? SelectionPolicy::kCost : SelectionPolicy::kGreedy;
  for (auto _ : state) {
    const Selection s = SelectPlan(kb, w, F().goal, o);
    if (!s.applicable || s.plan_index != 999) state.SkipWithError("selection failed");
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel(state.range(0) ? "cost" : "greedy");
}
BENCHMARK(BM_Selection1000Plans)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_SimulatedExecution(benchmark::State& state) {
  ExecutionOptions o;
  o.robot = &F().robot;
  o.simulate = true;
  double sim = 0.0, wall = 0.0;
  for (auto _ : state) {
    const ExecutionOutcome r = ExecutePlanInWorld(F().plan, F().s.world, F().goal, o);
    if (!r.succeeded) state.SkipWithError(r.reason.c_str());
    sim += r.execution_time;
    wall += r.wall_time;
  }
  state.counters["sim_per_wall"] = wall > 0 ? sim / wall : 0.0;
  state.counters["sim_seconds"] = sim / state.iterations();
}
BENCHMARK(BM_SimulatedExecution)->Unit(benchmark::kSecond)->Iterations(1);

void BM_SymbolicExecution(benchmark::State& state) {
  ExecutionOptions o;
  o.robot = &F().robot;
  for (auto _ : state) {
    const ExecutionOutcome r = ExecutePlanInWorld(F().plan, F().s.world, F().goal, o);
    if (!r.succeeded) state.SkipWithError(r.reason.c_str());
  }
}
BENCHMARK(BM_SymbolicExecution)->Unit(benchmark::kMillisecond);

// Joint instantiation (issue 16) of the stacking plan in a 100-object world: the stacking
// scenario's world plus a second tray of cylinders (100 objects in all); SelectPlan tries the
// precondition's bindings by dry runs of the whole plan (tower base, loop iterations on top).
struct Stacking {
  world::Scenario s;
  ExecutablePlan plan;
  language::Condition goal;
  world::World world;
  Stacking() {
    s = world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/stacking.yaml");
    oracles::PerfectOracle oracle(s, {});
    dialog::Session session(oracle);
    auto r = induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
    plan = FromStored(induction::MakeStoredPlan(r.plan, s.world, "stacking", "stacking"));
    goal = TaskGoal(s);
    world::WorldConfig c = world::DescribeWorld(s.world);
    world::ObjectConfig tray2;
    tray2.name = "tray2";
    tray2.type = "tray";
    tray2.role = "support";
    tray2.box = Eigen::Vector3d(0.40, 0.40, 0.01);
    tray2.position = Eigen::Vector3d(0.0, -0.30, 0.45);
    c.objects.push_back(tray2);
    for (int i = 0; static_cast<int>(c.objects.size()) < 100; ++i) {
      world::ObjectConfig o;
      o.name = "d" + std::to_string(i);
      o.type = "cylinder";
      o.cylinder = world::CylinderConfig{0.009, 0.04};
      o.position = Eigen::Vector3d(-0.18 + 0.04 * (i % 10), -0.48 + 0.04 * (i / 10), 0.46);
      c.objects.push_back(o);
    }
    world = world::LoadWorldString(core::SaveYamlString(c), "stacking100.yaml");
  }
};

void BM_JointInstantiationStacking100(benchmark::State& state) {
  static const Stacking st;
  ExecutionOptions o;
  o.joint = true;
  o.seed = 1;
  std::size_t tried = 0;
  for (auto _ : state) {
    const Selection sel = SelectPlan({st.plan}, st.world, st.goal, o);
    if (!sel.applicable) state.SkipWithError(sel.reason.c_str());
    tried = sel.bindings;
    benchmark::DoNotOptimize(sel);
  }
  state.counters["objects"] = static_cast<double>(st.world.objects().size());
  state.counters["bindings"] = static_cast<double>(tried);
}
BENCHMARK(BM_JointInstantiationStacking100)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rpd::execution
