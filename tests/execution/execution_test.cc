// Execution of induced plans (issue 8): the paper_case plan in simulation and on the world model,
// baselines (direct repetition, accept_all), the pallet loop, VAL II output, failure classes.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"
#include "framework/core/yaml_archive.h"
#include "framework/dialog/session.h"
#include "framework/execution/execution.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/symbolic_state.h"
#include "framework/language/text_format.h"
#include "framework/language/world_state.h"
#include "framework/world/test_world.h"
#include "framework/world/world_file.h"
#include "oracles/accept_all_oracle.h"
#include "oracles/perfect_oracle.h"

namespace rpd::execution {
namespace {

using ::testing::HasSubstr;

world::Scenario Scenario(const std::string& name) {
  return world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/" + name + ".yaml");
}

// scenario -> ground-truth BOs -> induction with the oracle -> stored plan (as the induction tests)
ExecutablePlan Induce(const world::Scenario& s, dialog::Oracle& oracle, const std::string& name) {
  dialog::Session session(oracle);
  induction::InductionResult r =
      induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
  EXPECT_TRUE(r.ok) << r.reason;
  return FromStored(induction::MakeStoredPlan(r.plan, s.world, name, s.name()));
}

language::Condition Goal(const world::Scenario& s) {
  std::string text;
  for (const auto& g : s.intention().goal) text += (text.empty() ? "" : " ^ ") + g;
  return language::ParseCondition(text);
}

const robot::RobotModel& Puma() {
  static const robot::RobotModel m =
      robot::LoadRobotModel(std::string(RPD_SOURCE_DIR) + "/robots/puma260/puma260.urdf");
  return m;
}

struct PaperCase {
  world::Scenario s = Scenario("paper_case");
  ExecutablePlan plan;
  ExecutablePlan accept_all;
  language::Condition goal;
  PaperCase() {
    oracles::PerfectOracle perfect(s, {});
    plan = Induce(s, perfect, "paper_case");
    oracles::AcceptAllOracle all;
    accept_all = Induce(s, all, "paper_case_accept_all");
    goal = Goal(s);
  }
};
const PaperCase& Paper() {
  static const PaperCase p;
  return p;
}

ExecutionOptions Options(bool simulate) {
  ExecutionOptions o;
  o.robot = &Puma();
  o.simulate = simulate;
  o.seed = 7;
  return o;
}

// A world edited through its config (objects replaced, added or removed by name).
world::World Edit(const world::World& w, const std::vector<world::ObjectConfig>& replace,
                  const std::vector<std::string>& remove = {}) {
  world::WorldConfig c = world::DescribeWorld(w);
  std::vector<world::ObjectConfig> objects;
  for (const auto& o : c.objects) {
    if (std::find(remove.begin(), remove.end(), o.name) != remove.end()) continue;
    bool replaced = false;
    for (const auto& r : replace) replaced = replaced || r.name == o.name;
    if (!replaced) objects.push_back(o);
  }
  for (const auto& r : replace) objects.push_back(r);
  c.objects = objects;
  return world::LoadWorldString(core::SaveYamlString(c), "edited.yaml");
}

world::ObjectConfig Movable(const std::string& name, const std::string& type,
                            const Eigen::Vector3d& p) {
  world::ObjectConfig o;
  o.name = name;
  o.type = type;
  if (type == "cube") {
    o.box = Eigen::Vector3d(0.02, 0.02, 0.02);
  } else {
    o.cylinder = world::CylinderConfig{0.009, 0.04};
  }
  o.position = p;
  return o;
}

world::ObjectConfig Support(const std::string& name, const Eigen::Vector3d& size,
                            const Eigen::Vector3d& p) {
  world::ObjectConfig o;
  o.name = name;
  o.type = name;
  o.role = "support";
  o.box = size;
  o.position = p;
  return o;
}

world::World CylindersMoved() {
  return Edit(Paper().s.world, {Movable("cyl1", "cylinder", {0.18, 0.26, 0.46}),
                                Movable("cyl2", "cylinder", {0.27, 0.10, 0.46})});
}
world::World Shelf10Free() {
  return Edit(Paper().s.world, {Movable("cub1", "cube", {0.15, 0.18, 0.46})});
}
world::World Shelf9Blocked() {
  return Edit(Paper().s.world, {Movable("blocker", "cube", {-0.068, 0.24, 0.53})});
}

// ------------------------------------------------------------------ paper_case in simulation

TEST(ExecutionPaperCaseTest, DemonstrationWorldSucceedsAndRunsTheBranch) {
  const ExecutionOutcome r =
      ExecutePlanInWorld(Paper().plan, Paper().s.world, Paper().goal, Options(true));
  std::printf("demonstration world: %s, %.3g m, %.3g s simulated, %.3g s wall\n",
              std::string(OutcomeClassName(r.outcome)).c_str(), r.path_length, r.execution_time,
              r.wall_time);
  ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  EXPECT_EQ(r.sequenced.branches_taken, 1);
  ASSERT_EQ(r.sequenced.groups.size(), 3u);
  EXPECT_EQ(r.sequenced.groups[1].object, "cub1");
  EXPECT_EQ(r.needless_manipulations, 0);
  EXPECT_EQ(r.sequenced.program.size(), 24u);
  EXPECT_GT(r.execution_time, 1.0);
  // the final world comes from the simulated geometry
  EXPECT_NEAR(
      (r.final_world.GetObject("cyl1").X_WO.position - Eigen::Vector3d(-0.068, 0.24, 0.53)).norm(),
      0.0, 1e-3);
}

// A stored plan is an operator usable as a macro: a plan whose body calls the knowledge base's
// paper_case plan (KnowledgeBase::Macro) runs it, with its own group data, when the execution has
// the knowledge base's plans; without them the call cannot be resolved.
TEST(ExecutionMacroTest, APlanCallingAKnowledgeBaseMacroExecutes) {
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("rpd_exec_macro_" + std::to_string(getpid())))
          .string();
  std::filesystem::remove_all(dir);
  induction::KnowledgeBase kb(dir);
  {
    oracles::PerfectOracle perfect(Paper().s, {});
    dialog::Session session(perfect);
    const induction::InductionResult r =
        induction::Induce(Paper().s.world, induction::GroundTruthFromScenario(Paper().s), session);
    ASSERT_TRUE(r.ok) << r.reason;
    kb.Store(induction::MakeStoredPlan(r.plan, Paper().s.world, "paper_case", "paper_case"));
  }
  const std::vector<ExecutablePlan> library = LoadPlans(kb);
  ASSERT_EQ(library.size(), 1u);
  const language::Operator call = kb.Macro("paper_case");
  language::Operator outer_main = language::Operator::Plan("outer", {call});
  outer_main.pre = call.pre;
  outer_main.post = call.post;
  ExecutablePlan outer;
  outer.file.plans.push_back(outer_main);
  outer.entry.name = "outer";
  outer.entry.file = "outer.plan";
  // the outer plan as text: one call of the macro with the stored plan's parameters
  EXPECT_NE(language::FormatPlanFile(outer.file).find("paper_case(?cyl1"), std::string::npos)
      << language::FormatPlanFile(outer.file);

  ExecutionOptions o = Options(false);
  o.macros = &library;
  for (const world::World& w : {Paper().s.world, Shelf10Free(), CylindersMoved()}) {
    const ExecutionOutcome r = ExecuteInWorld({outer}, w, Paper().goal, o);
    ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
    EXPECT_EQ(r.plan, "outer");
    ASSERT_GE(r.sequenced.groups.size(), 2u);
    EXPECT_EQ(r.sequenced.groups.front().plan, "paper_case_OG1");
    EXPECT_EQ(r.sequenced.groups.back().plan, "paper_case_OG4");
  }
  {
    const ExecutionOutcome r = ExecuteInWorld({outer}, Paper().s.world, Paper().goal, o);
    EXPECT_EQ(r.sequenced.branches_taken, 1);  // the macro's branch (cub1 out of shelf 10)
    EXPECT_EQ(r.sequenced.groups.size(), 3u);
  }
  // ExecuteInWorld resolves macros among its candidates when not told otherwise
  {
    std::vector<ExecutablePlan> candidates = {outer, library[0]};
    const ExecutionOutcome r =
        ExecuteInWorld(candidates, Shelf10Free(), Paper().goal, Options(false));
    ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
    EXPECT_EQ(r.plan, "outer");
  }
  // no knowledge base: the call names no plan (joint instantiation refuses the plan before
  // anything moves: its dry run stops there; without it the run stops at the call)
  {
    ExecutionOptions one = Options(false);
    one.joint = false;
    const ExecutionOutcome r = ExecuteInWorld({outer}, Paper().s.world, Paper().goal, one);
    EXPECT_EQ(r.outcome, OutcomeClass::kGoalNotReached);
    EXPECT_THAT(r.reason, HasSubstr("no plan named paper_case in the plan's file or the knowledge "
                                    "base"));
    const ExecutionOutcome j =
        ExecuteInWorld({outer}, Paper().s.world, Paper().goal, Options(false));
    EXPECT_EQ(j.outcome, OutcomeClass::kNotApplicable);
    EXPECT_THAT(j.reason, HasSubstr("dry run"));
    EXPECT_TRUE(j.sequenced.groups.empty());
  }
  // the macro's precondition is checked when the call is reached
  {
    const ExecutionOutcome r = ExecuteInstantiated(outer, {}, Shelf9Blocked(), Paper().goal, o);
    EXPECT_EQ(r.outcome, OutcomeClass::kGoalNotReached);
    EXPECT_THAT(r.reason, HasSubstr("macro paper_case: precondition"));
  }
  std::filesystem::remove_all(dir);
}

TEST(ExecutionPaperCaseTest, Shelf10FreeSucceedsAndSkipsTheBranch) {
  const ExecutionOutcome r =
      ExecutePlanInWorld(Paper().plan, Shelf10Free(), Paper().goal, Options(true));
  ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  EXPECT_EQ(r.sequenced.branches_skipped, 1);
  EXPECT_EQ(r.sequenced.branches_taken, 0);
  EXPECT_EQ(r.sequenced.groups.size(), 2u);
  EXPECT_EQ(r.sequenced.program.size(), 16u);
}

TEST(ExecutionPaperCaseTest, CylindersElsewhereOnTheTraySucceed) {
  const ExecutionOutcome r =
      ExecutePlanInWorld(Paper().plan, CylindersMoved(), Paper().goal, Options(true));
  ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  ASSERT_EQ(r.sequenced.groups.size(), 3u);
  EXPECT_LT((r.sequenced.groups[0].from - Eigen::Vector3d(0.18, 0.26, 0.46)).norm(), 1e-9);
  // the grasp follows the object: the approach before the first grip ends 20 mm above its base
  EXPECT_LT(
      (r.sequenced.program[1].destination.position() - Eigen::Vector3d(0.18, 0.26, 0.48)).norm(),
      1e-9);
}

TEST(ExecutionPaperCaseTest, Shelf9BlockedIsCorrectlyRefused) {
  const world::World w = Shelf9Blocked();
  const ExecutionOutcome r = ExecutePlanInWorld(Paper().plan, w, Paper().goal, Options(false));
  EXPECT_EQ(r.outcome, OutcomeClass::kNotApplicable);
  EXPECT_THAT(r.reason, HasSubstr("precondition"));
  std::string why;
  EXPECT_FALSE(GoalFeasible(w, Paper().goal, {"cub1"}, {}, &why));
  EXPECT_THAT(why, HasSubstr("(-68 240 530) mm is not free for cyl1"));
  EXPECT_TRUE(GoalFeasible(Paper().s.world, Paper().goal, {"cub1"}));
  const AggregateMetrics m = Aggregate({r}, {LabelledWorld{"blocked", w, false, ""}});
  EXPECT_EQ(m.correctly_refused, 1);
  EXPECT_EQ(m.refused, 1);
}

// Both paths really run: the symbolic one on the world model (IK checked), the simulated one the
// emitted VAL II program on the Simbody PUMA; same class, same groups, the same goal relations in
// both final worlds, objects within a few millimetres of each other.
TEST(ExecutionPaperCaseTest, SymbolicAndSimulatedRunsAgree) {
  for (const world::World& w : {Paper().s.world, Shelf10Free(), CylindersMoved()}) {
    const ExecutionOutcome sym = ExecutePlanInWorld(Paper().plan, w, Paper().goal, Options(false));
    const ExecutionOutcome sim = ExecutePlanInWorld(Paper().plan, w, Paper().goal, Options(true));
    EXPECT_EQ(sym.outcome, OutcomeClass::kSucceeded) << sym.reason;
    EXPECT_EQ(sim.outcome, sym.outcome) << sim.reason;
    EXPECT_TRUE(sym.valii.empty());
    EXPECT_EQ(sim.valii.rfind(".PROGRAM rpdprogram\n", 0), 0u) << sim.valii;
    ASSERT_EQ(sim.sequenced.groups.size(), sym.sequenced.groups.size());
    for (size_t g = 0; g < sym.sequenced.groups.size(); ++g) {
      EXPECT_EQ(sim.sequenced.groups[g].object, sym.sequenced.groups[g].object);
    }
    // the simulated run's BOs are the ones decoded from the text: as many as the symbolic run's
    ASSERT_EQ(sim.sequenced.program.size(), sym.sequenced.program.size());
    EXPECT_NEAR(sim.path_length, sym.path_length, 1e-3);
    for (const char* atom : {"in(cyl1,shelf9)", "in(cyl2,shelf10)"}) {
      const language::Condition c = language::ParseCondition(atom);
      EXPECT_TRUE(language::Holds(c, language::StateOf(sym.final_world))) << atom;
      EXPECT_TRUE(language::Holds(c, language::StateOf(sim.final_world))) << atom;
    }
    for (const world::Object& obj : sym.final_world.objects()) {
      if (!obj.movable()) continue;
      EXPECT_LT((sim.final_world.GetObject(obj.name).X_WO.position - obj.X_WO.position).norm(),
                5e-3)
          << obj.name;
    }
  }
}

// ------------------------------------------------------------------ baselines

TEST(ExecutionBaselineTest, DirectRepetitionFailsWhenTheCylindersMoved) {
  const trace::BoSequence demo = induction::GroundTruthFromScenario(Paper().s);
  const ExecutionOutcome same =
      ExecuteDirectRepetition(demo, Paper().s.world, Paper().goal, Options(false));
  EXPECT_EQ(same.outcome, OutcomeClass::kSucceeded) << same.reason;
  const ExecutionOutcome moved =
      ExecuteDirectRepetition(demo, CylindersMoved(), Paper().goal, Options(true));
  EXPECT_EQ(moved.outcome, OutcomeClass::kGripMissed) << moved.reason;
  EXPECT_FALSE(moved.succeeded);
  EXPECT_THAT(moved.reason, HasSubstr("closed on nothing"));
}

TEST(ExecutionBaselineTest, AcceptAllPlansAreNeedlessOrNotApplicable) {
  const ExecutionOutcome demo =
      ExecutePlanInWorld(Paper().accept_all, Paper().s.world, Paper().goal, Options(false));
  ASSERT_EQ(demo.outcome, OutcomeClass::kSucceeded) << demo.reason;
  EXPECT_EQ(demo.sequenced.groups.size(), 4u);
  EXPECT_GE(demo.needless_manipulations, 1);  // cub2 is moved for nothing
  for (const world::World& w : {CylindersMoved(), Shelf10Free()}) {
    const ExecutionOutcome r =
        ExecutePlanInWorld(Paper().accept_all, w, Paper().goal, Options(false));
    EXPECT_EQ(r.outcome, OutcomeClass::kNotApplicable);
  }
  // the full system in the same worlds: applicable, nothing needless
  const ExecutionOutcome full =
      ExecutePlanInWorld(Paper().plan, Paper().s.world, Paper().goal, Options(false));
  EXPECT_EQ(full.needless_manipulations, 0);
}

// ------------------------------------------------------------------ selection

TEST(ExecutionSelectionTest, GreedyTakesTheFirstAndCostTheCheapest) {
  // the accept_all plan first: greedy takes it, cost prefers the shorter full plan
  const std::vector<ExecutablePlan> kb = {Paper().accept_all, Paper().plan};
  ExecutionOptions o = Options(false);
  const Selection greedy = SelectPlan(kb, Paper().s.world, Paper().goal, o);
  ASSERT_TRUE(greedy.applicable);
  EXPECT_EQ(greedy.plan_index, 0);
  o.selection = SelectionPolicy::kCost;
  const Selection cost = SelectPlan(kb, Paper().s.world, Paper().goal, o);
  ASSERT_TRUE(cost.applicable);
  EXPECT_EQ(cost.plan_index, 1);
  EXPECT_EQ(cost.applicable_plans, 2);
  // a goal no postcondition meets
  const Selection none =
      SelectPlan(kb, Paper().s.world, language::ParseCondition("in(cub2,shelf7)"), o);
  EXPECT_FALSE(none.applicable);
  EXPECT_THAT(none.reason, HasSubstr("no plan's postcondition matches the goal"));
  EXPECT_THROW(ParseSelectionPolicy("best"), ConfigError);
}

TEST(ExecutionSelectionTest, RandomInstantiationIsSeededAndCheapestIsMinimal) {
  // two cylinders on the tray for cyl2's role: the bindings differ, the seed decides
  world::World w = Edit(Paper().s.world, {Movable("cyl3", "cylinder", {0.16, 0.07, 0.46})});
  ExecutionOptions o = Options(false);
  o.instantiation = InstantiationPolicy::kRandom;
  const Selection a = SelectPlan({Paper().plan}, w, language::ParseCondition("in(cyl1,shelf9)"), o);
  const Selection b = SelectPlan({Paper().plan}, w, language::ParseCondition("in(cyl1,shelf9)"), o);
  ASSERT_TRUE(a.applicable);
  EXPECT_GT(a.bindings, 1u);
  EXPECT_EQ(language::CompareBindings(a.binding, b.binding), 0);
  o.instantiation = InstantiationPolicy::kCheapest;
  const Selection c = SelectPlan({Paper().plan}, w, language::ParseCondition("in(cyl1,shelf9)"), o);
  ASSERT_TRUE(c.applicable);
  EXPECT_LT(c.estimated_cost, 10.0);
}

// ------------------------------------------------------------------ pallet loop

world::World PalletWorld(int rows, int cols, int cubes) {
  world::Scenario s = Scenario("pallet");
  auto& v = s.config.variations;
  v.grids.at(0).rows = core::Distribution::Constant(rows);
  v.grids.at(0).cols = core::Distribution::Constant(cols);
  v.grids.at(0).min_slots = 1;
  v.counts.at(0).count = core::Distribution::Constant(cubes);
  v.compartments.clear();
  core::RandomGenerator rng(1000 + rows * 100 + cols * 10 + cubes);
  return world::SampleTestWorld(s, rng);
}

int CountInSlots(const world::World& w) {
  int n = 0;
  for (const auto& o : w.objects()) {
    if (!o.movable()) continue;
    for (const auto& c : w.Compartments()) {
      if (world::IsIn(w, o.name, c.compartment->name)) ++n;
    }
  }
  return n;
}

struct PalletPlan {
  world::Scenario s = Scenario("pallet");
  ExecutablePlan plan;
  PalletPlan() {
    oracles::PerfectOracle perfect(s, {});
    plan = Induce(s, perfect, "pallet");
  }
};
const PalletPlan& Pallet() {
  static const PalletPlan p;
  return p;
}

TEST(ExecutionPalletTest, LoopFillsPalletsOf2To12SlotsAndStops) {
  const language::Condition goal = language::ParseCondition("in(?c,?s) ^ type(?c,cube)");
  const language::Condition loop = Pallet().plan.main().body.at(0).condition;
  // every grid of the scenario's variation ranges (1-3 rows, 2-4 columns): 2 to 12 slots (longer
  // single rows would overlap the tray since the pallet was moved into the PUMA's reach)
  const std::vector<std::pair<int, int>> grids = {{1, 2}, {1, 3}, {1, 4}, {2, 2}, {2, 3},
                                                  {2, 4}, {3, 2}, {3, 3}, {3, 4}};
  for (const auto& [rows, cols] : grids) {
    const int slots = rows * cols;
    for (const int cubes : {slots + 1, slots - 1}) {
      if (cubes < 1) continue;
      const world::World w = PalletWorld(rows, cols, cubes);
      ExecutionOptions o;  // symbolic, no IK
      o.instantiation = InstantiationPolicy::kFirst;
      const ExecutionOutcome r = ExecutePlanInWorld(Pallet().plan, w, goal, o);
      ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << slots << " slots: " << r.reason;
      EXPECT_EQ(r.sequenced.loop_iterations, std::min(slots, cubes)) << slots << " slots";
      EXPECT_EQ(CountInSlots(r.final_world), std::min(slots, cubes));
      // it stopped by its end condition: the loop condition is false at the end
      EXPECT_FALSE(language::Holds(loop, language::StateOf(r.final_world))) << slots;
    }
  }
}

TEST(ExecutionPalletTest, LoopRunsInSimulation) {
  const language::Condition goal = language::ParseCondition("in(?c,?s) ^ type(?c,cube)");
  const world::World w = PalletWorld(1, 2, 3);
  ExecutionOptions o = Options(true);
  o.instantiation = InstantiationPolicy::kFirst;
  const ExecutionOutcome r = ExecutePlanInWorld(Pallet().plan, w, goal, o);
  ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  EXPECT_EQ(r.sequenced.loop_iterations, 2);
  EXPECT_EQ(CountInSlots(r.final_world), 2);
}

// ------------------------------------------------------------------ VAL II

TEST(ExecutionValIITest, DemonstrationWorldProgramMatchesGolden) {
  const ExecutionOutcome r =
      ExecutePlanInWorld(Paper().plan, Paper().s.world, Paper().goal, Options(false));
  ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  const std::string text = ValIIProgram(r.sequenced.program, "papercase");
  const std::string golden =
      std::string(RPD_SOURCE_DIR) + "/tests/data/execution/paper_case_demonstration.v2";
  if (std::getenv("RPD_UPDATE_GOLDEN")) core::WriteFileAtomically(golden, text);
  EXPECT_EQ(text, core::ReadFile(golden));
}

// The program that is scored is the program that is emitted: the seed example's translated
// program, read back from its text and run on the simulated PUMA, reaches the goal.
TEST(ExecutionValIITest, TranslatedPaperCaseProgramReachesTheGoalOnThePuma) {
  const ExecutionOutcome planned =
      ExecutePlanInWorld(Paper().plan, Paper().s.world, Paper().goal, Options(false));
  ASSERT_EQ(planned.outcome, OutcomeClass::kSucceeded) << planned.reason;
  const std::string text = ValIIProgram(planned.sequenced.program, "papercase");
  const language::ValIIProgram prog = language::ParseValII(text, "papercase.v2");
  const ExecutionOutcome r = RunValII(prog, Paper().s.world, Paper().goal, Options(true));
  ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  EXPECT_EQ(r.plan, "papercase");
  EXPECT_GT(r.execution_time, 1.0);
  const language::SymbolicState end = language::StateOf(r.final_world);
  for (const char* atom : {"in(cyl1,shelf9)", "in(cyl2,shelf10)", "type(cyl1,cylinder)",
                           "type(cyl2,cylinder)", "not in(cub1,shelf10)"}) {
    EXPECT_TRUE(language::Holds(language::ParseCondition(atom), end)) << atom;
  }
  // the same text at half speed: the same outcome, the moves take longer
  std::string slow = text;
  slow.insert(slow.find('\n') + 1, "    SPEED 50\n");
  const ExecutionOutcome s =
      RunValII(language::ParseValII(slow, "slow.v2"), Paper().s.world, Paper().goal, Options(true));
  ASSERT_EQ(s.outcome, OutcomeClass::kSucceeded) << s.reason;
  EXPECT_GT(s.execution_time, 1.3 * r.execution_time);
  // symbolic execution of the same text gives the same class
  EXPECT_EQ(RunValII(prog, Paper().s.world, Paper().goal, Options(false)).outcome,
            OutcomeClass::kSucceeded);
}

TEST(ExecutionValIITest, ProgramsTheRobotCannotRunNameTheirStatement) {
  // a location whose tool points sideways (A = 90)
  const language::ValIIProgram prog = language::ParseValII(
      ".PROGRAM side\n  SET l1 = TRANS(200, 200, 500, 0, 90, 0)\n  MOVE l1\n.END\n", "side.v2");
  try {
    RunValII(prog, Paper().s.world, Paper().goal, Options(true));
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_THAT(e.what(), HasSubstr("side.v2:3:3: expected a location whose tool points down"));
  }
  // a location beyond the reach: a classified outcome, the statement's target named
  const language::ValIIProgram far = language::ParseValII(
      ".PROGRAM far\n  SET l1 = TRANS(900, 0, 500, 0, 180, 0)\n  MOVE l1\n.END\n", "far.v2");
  const ExecutionOutcome r = RunValII(far, Paper().s.world, Paper().goal, Options(true));
  EXPECT_EQ(r.outcome, OutcomeClass::kIkUnreachable) << r.reason;
  EXPECT_THAT(r.reason, HasSubstr("(900 0 500)"));
}

// ------------------------------------------------------------------ failure classes

TEST(ExecutionFailureTest, EveryClassFromAWorldMadeForIt) {
  // the classes of a run that goes ahead: joint instantiation off (it would refuse these worlds
  // after a dry run, tested in places_test.cc)
  ExecutionOptions o = Options(false);
  o.joint = false;
  const auto& p = Paper();
  // IK: the tray extends beyond the reach and cyl2 stands at its far end
  {
    const world::World w = Edit(p.s.world, {Support("tray", {0.9, 0.30, 0.01}, {0.5, 0.16, 0.45}),
                                            Movable("cyl2", "cylinder", {0.80, 0.10, 0.46})});
    const ExecutionOutcome r = ExecutePlanInWorld(p.plan, w, p.goal, o);
    EXPECT_EQ(r.outcome, OutcomeClass::kIkUnreachable) << r.reason;
  }
  // collision: a wall between the tray and the case
  {
    const world::World w =
        Edit(p.s.world, {Support("wall", {0.02, 0.40, 0.25}, {0.07, 0.2, 0.45})});
    const ExecutionOutcome r = ExecutePlanInWorld(p.plan, w, p.goal, o);
    EXPECT_EQ(r.outcome, OutcomeClass::kCollision) << r.reason;
    EXPECT_THAT(r.reason, HasSubstr("wall"));
  }
  // dropped: a short tray; cub1's demonstrated place lies beyond its edge (with the place taken
  // as that point: the perfect oracle's "free on the tray" puts cub1 on the short tray)
  {
    const world::World w = Edit(p.s.world, {Support("tray", {0.24, 0.16, 0.01}, {0.22, 0.09, 0.45}),
                                            Movable("cyl1", "cylinder", {0.22, 0.12, 0.46})});
    ExecutablePlan point = p.plan;
    for (auto& g : point.entry.groups) g.place_meaning = "point";
    const ExecutionOutcome r = ExecutePlanInWorld(point, w, p.goal, o);
    EXPECT_EQ(r.outcome, OutcomeClass::kObjectDropped) << r.reason;
    EXPECT_THAT(r.reason, HasSubstr("cub1"));
  }
  const trace::BoSequence demo = induction::GroundTruthFromScenario(p.s);
  // grip missed: direct repetition with the cylinders moved
  EXPECT_EQ(ExecuteDirectRepetition(demo, CylindersMoved(), p.goal, o).outcome,
            OutcomeClass::kGripMissed);
  // goal not reached: a cube stands where the demonstration found cyl2 (cyl2 is elsewhere)
  {
    const world::World w = Edit(p.s.world, {Movable("cub9", "cube", {0.307, 0.065, 0.46}),
                                            Movable("cyl2", "cylinder", {0.27, 0.12, 0.46})});
    const ExecutionOutcome r = ExecuteDirectRepetition(demo, w, p.goal, o);
    EXPECT_EQ(r.outcome, OutcomeClass::kGoalNotReached) << r.reason;
  }
  // simulation failed: cyl2 is a 20 kg steel slug, which the arm with its servo torques clamped
  // to the URDF effort limits cannot lift to the transfer height (it sags and never settles)
  {
    world::ObjectConfig slug = Movable("cyl2", "cylinder", {0.307, 0.065, 0.46});
    slug.mass = 20.0;
    const world::World w = Edit(p.s.world, {slug});
    ASSERT_EQ(w.GetObject("cyl2").mass, 20.0);
    ExecutionOptions heavy = Options(true);
    heavy.simulation.effort_limits = true;
    const ExecutionOutcome r = ExecutePlanInWorld(p.plan, w, p.goal, heavy);
    EXPECT_EQ(r.outcome, OutcomeClass::kSimulationFailed) << r.reason;
    EXPECT_THAT(r.reason, HasSubstr("not_settled")) << r.reason;
    // the same world with the default 0.05 kg part succeeds under the same limits
    const ExecutionOutcome light = ExecutePlanInWorld(p.plan, p.s.world, p.goal, heavy);
    EXPECT_EQ(light.outcome, OutcomeClass::kSucceeded) << light.reason;
  }
  // not applicable: shelf9 blocked
  EXPECT_EQ(ExecutePlanInWorld(p.plan, Shelf9Blocked(), p.goal, o).outcome,
            OutcomeClass::kNotApplicable);
  // collision with an object: direct repetition puts cyl1 into the blocked shelf9
  {
    const ExecutionOutcome r = ExecuteDirectRepetition(demo, Shelf9Blocked(), p.goal, o);
    EXPECT_EQ(r.outcome, OutcomeClass::kCollision) << r.reason;
    EXPECT_THAT(r.reason, HasSubstr("released into blocker"));
  }
}

TEST(ExecutionMetricsTest, AggregateCountsOutcomes) {
  const auto& p = Paper();
  std::vector<LabelledWorld> worlds = {{"demo", p.s.world, true, ""},
                                       {"free", Shelf10Free(), true, ""},
                                       {"blocked", Shelf9Blocked(), false, ""}};
  std::vector<ExecutionOutcome> outcomes;
  const AggregateMetrics m = EvaluatePlans({p.plan}, worlds, p.goal, Options(false), &outcomes);
  EXPECT_EQ(m.worlds, 3);
  EXPECT_EQ(m.succeeded, 2);
  EXPECT_EQ(m.applicable, 2);
  EXPECT_EQ(m.correctly_refused, 1);
  EXPECT_EQ(m.outcomes.at("succeeded"), 2);
  EXPECT_GT(m.mean_path_length, 0.5);
  EXPECT_LT(outcomes[1].path_length, outcomes[0].path_length);
}

}  // namespace
}  // namespace rpd::execution

namespace rpd::execution {
namespace {

// Test worlds drawn from paper_case's variation ranges, labelled by GoalFeasible: no infeasible
// world is ever reported a success, refusals of infeasible worlds are counted as correct.
// The task of the test worlds: goal_variables generalized, placed objects' positions dropped.
TEST(ExecutionTaskGoalTest, GeneralizesGoalVariablesAndChecksDistinctBindings) {
  EXPECT_EQ(language::FormatCondition(TaskGoal(Pallet().s)),
            "in(?cub1,?slot1) ^ type(?cub1,cube) ^ in(?cub2,?slot2) ^ type(?cub2,cube) ^ "
            "in(?cub3,?slot3) ^ type(?cub3,cube)");
  const std::string paper = language::FormatCondition(TaskGoal(Paper().s));
  EXPECT_EQ(paper.find('?'), std::string::npos) << paper;  // paper_case names no goal variables
  EXPECT_EQ(paper.find("position(cyl1"), std::string::npos) << paper;
  EXPECT_NE(paper.find("in(cyl1,shelf9)"), std::string::npos) << paper;
  // distinct variables need distinct objects: one cube in one slot is not two cubes in two slots
  const language::Condition two = language::ParseCondition("in(?a,?s) ^ in(?b,?t)");
  language::SymbolicState one_cube, two_cubes;
  const auto atom = [](const char* text) {
    return language::ParseCondition(text).disjuncts().at(0).at(0).atom;
  };
  one_cube.Add(atom("in(cub1,slot1)"));
  two_cubes.Add(atom("in(cub1,slot1)"));
  two_cubes.Add(atom("in(cub2,slot2)"));
  EXPECT_TRUE(language::Holds(two, one_cube));  // plain unification may reuse a binding
  EXPECT_FALSE(GoalHolds(two, one_cube));
  EXPECT_TRUE(GoalHolds(two, two_cubes));
  // feasibility counts objects of the required type and free compartments
  const language::Condition goal = TaskGoal(Pallet().s);
  std::string why;
  EXPECT_TRUE(GoalFeasible(PalletWorld(2, 3, 4), goal, {}, {}, &why)) << why;
  EXPECT_FALSE(GoalFeasible(PalletWorld(2, 3, 2), goal, {}, {}, &why));
  EXPECT_EQ(why, "3 cube object(s) needed, 2 present");
  EXPECT_FALSE(GoalFeasible(PalletWorld(1, 2, 5), goal, {}, {}, &why));
  EXPECT_EQ(why, "3 free compartment(s) needed, 2 available");
}

TEST(ExecutionTestWorldsTest, LabelledDrawsAreRefusedOrExecuted) {
  std::uint64_t seed = 11;
  if (const char* env = std::getenv("RPD_TEST_SEED")) seed = std::strtoull(env, nullptr, 10);
  std::printf("RPD_TEST_SEED=%llu\n", static_cast<unsigned long long>(seed));
  const auto& p = Paper();
  const std::vector<LabelledWorld> worlds = DrawTestWorlds(p.s, p.goal, 40, seed);
  std::vector<ExecutionOutcome> outcomes;
  const AggregateMetrics m = EvaluatePlans({p.plan}, worlds, p.goal, Options(false), &outcomes);
  int feasible = 0, refused_infeasible = 0;
  for (size_t i = 0; i < worlds.size(); ++i) {
    feasible += *worlds[i].feasible ? 1 : 0;
    if (*worlds[i].feasible) continue;
    EXPECT_FALSE(outcomes[i].succeeded) << worlds[i].name;
    refused_infeasible += outcomes[i].outcome == OutcomeClass::kNotApplicable ? 1 : 0;
  }
  std::printf("%d feasible of %d; succeeded %d, refused %d (correctly %d)\n", feasible, m.worlds,
              m.succeeded, m.refused, m.correctly_refused);
  EXPECT_EQ(m.correctly_refused, refused_infeasible);
  EXPECT_LT(feasible, m.worlds);  // the variations do make some goals impossible
  for (const auto& [name, count] : m.outcomes) std::printf("  %s: %d\n", name.c_str(), count);
  // (the scenario's placement ranges reach beyond the PUMA's workspace: ik_unreachable is real)
  EXPECT_GT(m.succeeded, 0);
}

}  // namespace
}  // namespace rpd::execution
