// Success in feasible worlds per suite scenario (issue 16): a plan induced with the perfect oracle
// from the scenario's ground truth (its script), executed in T x W drawn test worlds (world seeds
// K..K+T-1, W worlds each: execution::DrawTestWorlds), symbolically (world model, IK checked) or
// on the simulated PUMA (--simulate: the emitted VAL II program). Prints per scenario the worlds,
// the feasible ones, the successes among them with the Wilson 95 % interval, the outcome classes,
// and the most frequent failure reasons in feasible worlds (the first 90 characters).
//
//   bench_success [--trials T (10)] [--worlds W (10)] [--seed K (5)] [--simulate]
//                 [--reasons N (6)] [--no-joint] [SCENARIO ...]
//   --no-joint: one binding by the instantiation policy (ExecutionOptions::joint = false)
//   --before: execution as before issue 16 (no place meanings: every group's place_meaning
//             cleared, TargetPlace; no joint instantiation), the same worlds and labels
//   (default scenarios: paper_case sorting stacking pallet)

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
  int n_trials = 10, n_worlds = 10, n_reasons = 6;
  std::uint64_t seed = 5;
  bool simulate = false, joint = true, before = false;
  std::vector<std::string> scenarios;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--trials" && i + 1 < argc) {
      n_trials = std::atoi(argv[++i]);
    } else if (a == "--worlds" && i + 1 < argc) {
      n_worlds = std::atoi(argv[++i]);
    } else if (a == "--reasons" && i + 1 < argc) {
      n_reasons = std::atoi(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--before") {
      before = true;
      joint = false;
    } else if (a == "--no-joint") {
      joint = false;
    } else if (a == "--simulate") {
      simulate = true;
    } else if (!a.empty() && a[0] != '-') {
      scenarios.push_back(a);
    } else {
      std::fprintf(stderr,
                   "usage: bench_success [--trials T] [--worlds W] [--seed K] [--simulate] "
                   "[--reasons N] [--no-joint] [--before] [SCENARIO ...]\n");
      return 2;
    }
  }
  if (scenarios.empty()) scenarios = {"paper_case", "sorting", "stacking", "pallet"};
  const robot::RobotModel robot =
      robot::LoadRobotModel(std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf");
  std::printf("%s%s, %d trials x %d worlds per scenario, world seeds %llu..%llu\n\n",
              simulate ? "simulated PUMA" : "symbolic (IK checked)",
              before ? ", execution before issue 16" : (joint ? "" : ", no joint instantiation"),
              n_trials, n_worlds, static_cast<unsigned long long>(seed),
              static_cast<unsigned long long>(seed + n_trials - 1));
  std::printf("| scenario | worlds | feasible | succeeded (feasible) | share | Wilson 95 %% |\n");
  std::printf("|---|---|---|---|---|---|\n");
  std::vector<std::string> notes;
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
    induction::StoredPlan stored = induction::MakeStoredPlan(induced.plan, s.world, name, s.name());
    if (before) {
      for (auto& g : stored.entry.groups) g.place_meaning.clear();
    }
    const std::vector<execution::ExecutablePlan> plans = {execution::FromStored(stored)};
    const language::Condition goal = execution::TaskGoal(s);
    int worlds = 0, feasible = 0, ok = 0;
    std::map<std::string, int> classes, reasons;
    for (int t = 0; t < n_trials; ++t) {
      const std::uint64_t k = seed + static_cast<std::uint64_t>(t);
      for (const execution::LabelledWorld& w : execution::DrawTestWorlds(s, goal, n_worlds, k)) {
        execution::ExecutionOptions o;
        o.robot = &robot;
        o.seed = k;
        o.key = w.name;
        o.simulate = simulate;
        o.joint = joint;
        const execution::ExecutionOutcome out = execution::ExecuteInWorld(plans, w.world, goal, o);
        ++worlds;
        const bool f = w.feasible.value_or(true);
        classes[fmt::format("{}{}", execution::OutcomeClassName(out.outcome),
                            f ? "" : " (infeasible)")]++;
        if (!f) continue;
        ++feasible;
        if (out.outcome == execution::OutcomeClass::kSucceeded) {
          ++ok;
        } else {
          reasons[fmt::format("{}: {}", execution::OutcomeClassName(out.outcome),
                              out.reason.substr(0, 90))]++;
          if (std::getenv("RPD_SUCCESS_DUMP") != nullptr) {
            std::fprintf(stderr, "%s seed %llu %s: %s\n", name.c_str(),
                         static_cast<unsigned long long>(k), w.name.c_str(), out.reason.c_str());
            for (const world::Object& ob : out.final_world.objects()) {
              if (!ob.movable()) continue;
              std::fprintf(stderr, "    %s %.4f %.4f %.4f\n", ob.name.c_str(), ob.X_WO.position.x(),
                           ob.X_WO.position.y(), ob.X_WO.position.z());
            }
          }
        }
      }
    }
    const Wilson ci = WilsonInterval(ok, feasible);
    std::printf("| %s | %d | %d | %d | %.3f | [%.3f, %.3f] |\n", name.c_str(), worlds, feasible, ok,
                feasible ? double(ok) / feasible : 0.0, ci.lo, ci.hi);
    std::fflush(stdout);
    std::string line = name + " classes:";
    for (const auto& [c, n] : classes) line += fmt::format(" {}={}", c, n);
    notes.push_back(line);
    std::vector<std::pair<int, std::string>> top;
    for (const auto& [r, n] : reasons) top.push_back({-n, r});
    std::sort(top.begin(), top.end());
    for (int i = 0; i < n_reasons && i < static_cast<int>(top.size()); ++i) {
      notes.push_back(fmt::format("  {:3d}  {}", -top[i].first, top[i].second));
    }
  }
  std::printf("\n");
  for (const std::string& n : notes) std::printf("%s\n", n.c_str());
  return 0;
}
