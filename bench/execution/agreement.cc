// Symbolic and simulated execution compared (issue 14, item 4). For each suite scenario: a plan
// induced with the perfect oracle from the scenario's ground truth, N test worlds drawn
// (execution::DrawTestWorlds, world seed K), each executed symbolically (world model, IK checked)
// and simulated (the emitted VAL II program on the Simbody PUMA, execution::RunValII). Prints per
// scenario the share of worlds where both give the same outcome class with its Wilson 95 %
// interval, then every disagreement with its category and both reasons; on stderr, per scenario,
// the outcome classes of both executions and the worlds labelled feasible (GoalFeasible) with the
// successes among them.
//
//   bench_agreement [--worlds N (50)] [--seed K (5)] [SCENARIO ...]
//   (default scenarios: paper_case sorting stacking pallet kitting clear_table)

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "framework/dialog/session.h"
#include "framework/execution/execution.h"
#include "framework/induction/bo_sequence.h"
#include "framework/induction/induce.h"
#include "framework/induction/knowledge_base.h"
#include "framework/world/scenario.h"
#include "oracles/perfect_oracle.h"

namespace {

using namespace rpd;
using execution::ExecutionOutcome;
using execution::OutcomeClass;

bool Has(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

// A disagreement's category, from the two outcomes (what the simulator did differently).
std::string Category(const ExecutionOutcome& sym, const ExecutionOutcome& sim) {
  const OutcomeClass b = sim.outcome;
  if (b == OutcomeClass::kIkUnreachable) {
    if (Has(sim.reason, "straight line leaves")) {
      return "straight line needs another arm configuration (simulated IK from the current "
             "configuration)";
    }
    return "move out of reach for the simulated robot";
  }
  if (sym.outcome == OutcomeClass::kIkUnreachable)
    return "symbolic IK fails where the robot reaches";
  if (b == OutcomeClass::kSimulationFailed) {
    if (Has(sim.reason, "VAL II program")) return "the emitted program cannot be run";
    return "simulator failure (" + sim.reason.substr(0, sim.reason.find(':')) + ")";
  }
  if (b == OutcomeClass::kGripMissed) {
    return Has(sim.reason, "closed on nothing") ? "grasp closes on nothing (slips / missed)"
                                                : "grasp closes on another part";
  }
  if (b == OutcomeClass::kCollision) {
    return Has(sim.reason, "released into") ? "part released onto / into another"
                                            : "held part or tool collides";
  }
  if (b == OutcomeClass::kObjectDropped) return "released part has no support below";
  if (b == OutcomeClass::kGoalNotReached) return "released part settles outside its target";
  return "simulated run succeeds where the symbolic one fails";
}

struct Wilson {
  double lo, hi;
};
Wilson WilsonInterval(int k, int n) {
  if (n == 0) return {0, 1};
  const double z = 1.959963984540054, p = double(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace

int main(int argc, char** argv) {
  int n_worlds = 50;
  std::uint64_t seed = 5;
  std::vector<std::string> scenarios;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--worlds" && i + 1 < argc) {
      n_worlds = std::atoi(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (!a.empty() && a[0] != '-') {
      scenarios.push_back(a);
    } else {
      std::fprintf(stderr, "usage: bench_agreement [--worlds N] [--seed K] [SCENARIO ...]\n");
      return 2;
    }
  }
  if (scenarios.empty())
    scenarios = {"paper_case", "sorting", "stacking", "pallet", "kitting", "clear_table"};
  const robot::RobotModel robot =
      robot::LoadRobotModel(std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf");
  std::printf("worlds per scenario: %d, world seed %llu\n\n", n_worlds,
              static_cast<unsigned long long>(seed));
  std::printf("| scenario | worlds | same class | share | Wilson 95 %% | simulated s/wall s |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::vector<std::string> details;
  std::map<std::string, int> categories;
  for (const std::string& name : scenarios) {
    const world::Scenario s =
        world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/" + name + ".yaml");
    oracles::PerfectOracle perfect(s, {});
    dialog::Session session(perfect);
    const induction::InductionResult induced =
        induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
    if (!induced.ok) {
      std::fprintf(stderr, "%s: induction failed: %s\n", name.c_str(), induced.reason.c_str());
      return 1;
    }
    const std::vector<execution::ExecutablePlan> plans = {
        execution::FromStored(induction::MakeStoredPlan(induced.plan, s.world, name, s.name()))};
    const language::Condition goal = execution::TaskGoal(s);
    const std::vector<execution::LabelledWorld> worlds =
        execution::DrawTestWorlds(s, goal, n_worlds, seed);
    int same = 0;
    double sim_time = 0, wall = 0;
    std::map<std::string, int> classes, sim_classes;
    int feasible = 0, sym_ok_feasible = 0, sim_ok_feasible = 0;
    for (const execution::LabelledWorld& w : worlds) {
      execution::ExecutionOptions o;
      o.robot = &robot;
      o.seed = seed;
      o.key = w.name;
      o.simulate = false;
      const ExecutionOutcome sym = execution::ExecuteInWorld(plans, w.world, goal, o);
      o.simulate = true;
      const ExecutionOutcome sim = execution::ExecuteInWorld(plans, w.world, goal, o);
      sim_time += sim.execution_time;
      wall += sim.wall_time;
      classes[std::string(execution::OutcomeClassName(sym.outcome))]++;
      sim_classes[std::string(execution::OutcomeClassName(sim.outcome))]++;
      if (w.feasible.value_or(false)) {
        ++feasible;
        sym_ok_feasible += sym.succeeded ? 1 : 0;
        sim_ok_feasible += sim.succeeded ? 1 : 0;
      }
      if (sym.outcome == sim.outcome) {
        ++same;
        continue;
      }
      const std::string cat =
          fmt::format("{} -> {}: {}", execution::OutcomeClassName(sym.outcome),
                      execution::OutcomeClassName(sim.outcome), Category(sym, sim));
      categories[name + ": " + cat]++;
      details.push_back(fmt::format("{} {}: {}\n    symbolic: {}\n    simulated: {}", name, w.name,
                                    cat, sym.reason.empty() ? "-" : sym.reason,
                                    sim.reason.empty() ? "-" : sim.reason));
    }
    const int n = static_cast<int>(worlds.size());
    const Wilson ci = WilsonInterval(same, n);
    std::printf("| %s | %d | %d | %.3f | [%.3f, %.3f] | %.1f |\n", name.c_str(), n, same,
                n ? double(same) / n : 0.0, ci.lo, ci.hi, wall > 0 ? sim_time / wall : 0.0);
    std::string cls, sim_cls;
    for (const auto& [c, k] : classes) cls += fmt::format(" {}={}", c, k);
    for (const auto& [c, k] : sim_classes) sim_cls += fmt::format(" {}={}", c, k);
    std::fprintf(stderr, "%s symbolic classes:%s\n", name.c_str(), cls.c_str());
    std::fprintf(stderr, "%s simulated classes:%s\n", name.c_str(), sim_cls.c_str());
    std::fprintf(stderr, "%s labelled feasible: %d; succeeded in them: symbolic %d, simulated %d\n",
                 name.c_str(), feasible, sym_ok_feasible, sim_ok_feasible);
    std::fflush(stdout);
  }
  std::printf("\ndisagreements by category:\n");
  if (categories.empty()) std::printf("  (none)\n");
  for (const auto& [c, k] : categories) std::printf("  %3d  %s\n", k, c.c_str());
  std::printf("\nevery disagreement:\n");
  for (const std::string& d : details) std::printf("  %s\n", d.c_str());
  return 0;
}
