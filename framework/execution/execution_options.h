#pragma once

// What every stage of execution takes besides the world and the goal:
//   in:  a knowledge base (induction::KnowledgeBase) or one stored plan (induction::StoredPlan);
//   out: ExecutablePlan (the stored plan file and its knowledge-base entry: the group data that
//        BO frames are recomputed from) and ExecutionOptions (policies, robot, budgets, seeds).
// The policy names are listed once here (SelectionPolicyNames, InstantiationPolicyNames): the
// experiment config, `rpd execute` and the parsers all take them from these lists.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "framework/induction/knowledge_base.h"
#include "framework/language/operator.h"
#include "framework/robot/robot_model.h"
#include "framework/robot/simulated_robot.h"
#include "framework/world/relations.h"

namespace rpd::execution {

enum class SelectionPolicy { kGreedy, kCost };
enum class InstantiationPolicy { kFirst, kRandom, kCheapest };
/// "greedy" (the first plan found, the seed), "cost" (the cheapest estimated path), in this order.
const std::vector<std::string>& SelectionPolicyNames();
/// "first" (the smallest binding in language::CompareBindings order), "random" (the seed),
/// "cheapest" (the shortest dry-run path), in this order.
const std::vector<std::string>& InstantiationPolicyNames();
/// A name of SelectionPolicyNames(); throws rpd::ConfigError naming the choices otherwise.
SelectionPolicy ParseSelectionPolicy(std::string_view name);
/// A name of InstantiationPolicyNames(); throws rpd::ConfigError naming the choices otherwise.
InstantiationPolicy ParseInstantiationPolicy(std::string_view name);

struct ExecutablePlan;

struct ExecutionOptions {
  SelectionPolicy selection = SelectionPolicy::kGreedy;
  InstantiationPolicy instantiation = InstantiationPolicy::kRandom;
  /// Run on the Simbody robot (needs `robot`); false: symbolic execution on the world model.
  bool simulate = false;
  /// The robot: IK in symbolic mode, the simulated arm otherwise (nullptr: symbolic, no IK). IK
  /// searches from rest start at its home configuration (robot::RobotModel::home).
  const robot::RobotModel* robot = nullptr;
  robot::SimulationConfig simulation;
  robot::MotionLimits limits;
  world::RelationOptions relations;
  /// Seed and trial key of the random instantiation stream.
  std::uint64_t seed = 0;
  std::string key = "world";
  /// Largest number of bindings considered per plan (cost estimate, random choice).
  std::size_t max_bindings = 64;
  /// Joint instantiation (issue 16): the precondition's bindings are tried in the policy's order
  /// (first: language::CompareBindings order; random: a seeded shuffle) by a dry run of the whole
  /// plan on the world model, and the first whose run reaches the goal is taken; a plan with no
  /// such binding (among max_bindings) is refused. false: one binding by the policy (the seed).
  bool joint = true;
  /// Largest number of loop iterations before the run is stopped (goal_not_reached).
  int max_loop_iterations = 1000;
  /// Symbolic time model: TCP speed (m/s) and the time of one grip or ungrip (s).
  double estimate_speed = 0.1;
  double estimate_grip_time = 0.5;
  /// Collision checks sample motions every this many metres.
  double collision_step = 0.004;
  /// A depart or transfer target beyond the arm's reach is lowered to the highest reachable
  /// height, by at most this much (metres; 0: never).
  double max_reach_lowering = 0.03;
  /// Mass of a simulated object whose world entry gives none, kg.
  double default_object_mass = 0.05;
  /// The knowledge base's plans, for calls of stored plans used as macros: a call whose name is
  /// not a plan of the executed plan's own file runs the stored plan of that name (its parameters
  /// bound from the call's arguments, its precondition unified with the world when the call is
  /// reached). nullptr: SelectPlan, ExecuteInWorld and EvaluatePlans use their candidate list.
  /// Must outlive the execution.
  const std::vector<ExecutablePlan>* macros = nullptr;
  /// Largest depth of macro calls within macro calls.
  int max_macro_depth = 8;
};

/// A plan that can be executed: the stored plan file (plans[0] the plan, then its group plans)
/// and its knowledge-base entry (group frames).
struct ExecutablePlan {
  language::PlanFile file;
  induction::KnowledgeEntry entry;
  const language::Operator& main() const { return file.plans.front(); }
};
/// Every plan of a knowledge base, in index order. Throws what KnowledgeBase::Load throws.
std::vector<ExecutablePlan> LoadPlans(const induction::KnowledgeBase& kb);
/// The stored form of one plan.
ExecutablePlan FromStored(const induction::StoredPlan& stored);

}  // namespace rpd::execution
