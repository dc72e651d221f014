// Issue 16: release places as variables (each place meaning instantiated in hand-made worlds),
// joint instantiation on the tower, loops whose body re-binds per iteration for varying part
// counts, and the dialog's place question (offered options, the perfect oracle's answers, the
// knowledge base's place fields).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/dialog/session.h"
#include "framework/execution/execution.h"
#include "framework/execution/instantiation.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/text_format.h"
#include "framework/language/world_state.h"
#include "framework/world/relations.h"
#include "framework/world/world_file.h"
#include "oracles/accept_all_oracle.h"
#include "oracles/perfect_oracle.h"

namespace rpd::execution {
namespace {

using ::testing::HasSubstr;

// a tray, a small plate (room for one cube), a box with a bin, and cubes / blocks
constexpr const char* kWorld = R"(
types:
  cube: {box: [0.02, 0.02, 0.02]}
objects:
  - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
  - {name: plate, type: plate, role: support, box: [0.03, 0.03, 0.01], position: [0.0, 0.10, 0.45]}
  - name: box_a
    type: box
    role: container
    box: [0.10, 0.06, 0.03]
    position: [0.0, 0.30, 0.43]
    compartments:
      - {name: bin_a, type: bin, floor: [0.0, 0.0, 0.01], size: [0.09, 0.05, 0.02]}
  - {name: c1, type: cube, box: [0.02, 0.02, 0.02], position: [0.20, 0.20, 0.46]}
  - {name: c2, type: cube, box: [0.02, 0.02, 0.02], position: [0.15, 0.10, 0.46]}
  - {name: c3, type: cube, box: [0.02, 0.02, 0.02], position: [0.25, 0.10, 0.46]}
  - {name: c4, type: cube, box: [0.02, 0.02, 0.02], position: [0.0, 0.10, 0.46]}
manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
)";

world::World HandMade() { return world::LoadWorldString(kWorld, "hand_made.yaml"); }

language::Operator Group(const std::string& post) {
  language::Operator g;
  g.name = "g";
  g.post = language::ParseCondition(post);
  return g;
}

induction::KnowledgeGroup Data(const std::string& meaning, const std::string& reference,
                               const Eigen::Vector3d& place) {
  induction::KnowledgeGroup kg;
  kg.plan = "g";
  kg.object = "o";
  kg.type = "cube";
  kg.place = place;
  kg.place_meaning = meaning;
  kg.place_reference = reference;
  return kg;
}

language::Binding Bind(const std::string& object) {
  return {{"o", language::Term::Symbol(object)}};
}

void MoveTo(world::World* w, const std::string& name, const Eigen::Vector3d& p) {
  world::WorldConfig c = world::DescribeWorld(*w);
  for (auto& o : c.objects) {
    if (o.name == name) o.position = p;
  }
  *w = world::LoadWorldString(core::SaveYamlString(c), "moved.yaml");
}

TEST(PlaceMeaningTest, PointIsTheDemonstratedPlaceEvenWhenTaken) {
  const world::World w = HandMade();
  const Eigen::Vector3d demo(0.20, 0.20, 0.46);  // c1 stands there
  std::string why;
  const auto p = internal::MeaningPlace(w, Group("on(?o,tray)"), Data("point", "", demo),
                                        Bind("c2"), "", {}, &why);
  ASSERT_TRUE(p);
  EXPECT_LT((*p - demo).norm(), 1e-12);
}

TEST(PlaceMeaningTest, FreeOnSupportFindsTheNearestFreeSpot) {
  const world::World w = HandMade();
  const Eigen::Vector3d demo(0.20, 0.20, 0.46);  // taken by c1
  std::string why;
  const auto p = internal::MeaningPlace(w, Group("on(?o,tray)"), Data("free", "tray", demo),
                                        Bind("c2"), "", {}, &why);
  ASSERT_TRUE(p) << why;
  // not the taken point, but near it (the cubes are 20 mm: 21-30 mm away), on the tray's top
  EXPECT_GT((*p - demo).norm(), 0.020);
  EXPECT_LT((*p - demo).norm(), 0.031);
  EXPECT_NEAR(p->z(), 0.46, 1e-9);
  const std::vector<std::string> ignore = {"c2"};
  EXPECT_TRUE(world::HasSpace(w, "cube", *p, {}, ignore));
  // independent check: the footprint lies on the tray (0.10..0.34 x 0.01..0.31)
  EXPECT_GE(p->x() - 0.01, 0.10 - 1e-9);
  EXPECT_LE(p->x() + 0.01, 0.34 + 1e-9);
  EXPECT_GE(p->y() - 0.01, 0.01 - 1e-9);
  EXPECT_LE(p->y() + 0.01, 0.31 + 1e-9);
  // the spot is free: put c2 there, nothing overlaps
  world::World after = w;
  MoveTo(&after, "c2", *p);
  EXPECT_TRUE(world::IsOn(after, "c2", "tray"));
}

TEST(PlaceMeaningTest, NoMeaningWithAConstantObjectTakesTheCompartmentsFreeSpot) {
  // a plan stored before place meanings, whose group names its object as a constant (not a
  // variable of the binding): TargetPlace reads the object from the postcondition, it does not
  // require a binding for it
  const world::World w = HandMade();
  induction::KnowledgeGroup kg = Data("", "", Eigen::Vector3d(0.5, 0.5, 0.5));
  kg.object = "c2";
  std::string why;
  const auto p = internal::MeaningPlace(w, Group("in(c2,bin_a)"), kg, {}, "", {}, &why);
  ASSERT_TRUE(p) << why;
  // inside bin_a's floor (box_a at 0.0, 0.30; the bin 0.09 x 0.05), not the demonstrated place
  EXPECT_LT(std::abs(p->x() - 0.0), 0.045);
  EXPECT_LT(std::abs(p->y() - 0.30), 0.025);
  // unbound and not in the postcondition: the demonstrated place
  kg.object = "c9";
  const auto q = internal::MeaningPlace(w, Group("in(c2,bin_a)"), kg, {}, "", {}, &why);
  ASSERT_TRUE(q);
  EXPECT_LT((*q - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 1e-12);
}

TEST(PlaceMeaningTest, FreeOnSupportNoneFound) {
  const world::World w = HandMade();  // the plate has room for one cube, c4 stands on it
  std::string why;
  const auto p = internal::MeaningPlace(w, Group("on(?o,plate)"),
                                        Data("free", "plate", Eigen::Vector3d(0.0, 0.10, 0.46)),
                                        Bind("c2"), "", {}, &why);
  EXPECT_FALSE(p);
  EXPECT_THAT(why, HasSubstr("no free place for c2 on / in plate"));
}

TEST(PlaceMeaningTest, FreeInBinPacksFromACornerUntilFull) {
  world::World w = HandMade();
  const Eigen::Vector3d demo(-0.02, 0.29, 0.44);
  int placed = 0;
  std::vector<Eigen::Vector3d> spots;
  for (const std::string c : {"c1", "c2", "c3"}) {
    std::string why;
    const auto p = internal::MeaningPlace(w, Group("in(?o,bin_a)"), Data("free", "bin_a", demo),
                                          Bind(c), "", {}, &why);
    ASSERT_TRUE(p) << why;
    MoveTo(&w, c, *p);
    EXPECT_TRUE(world::IsIn(w, c, "bin_a")) << c;
    ++placed;
    spots.push_back(*p);
  }
  // the first goes to the floor's corner nearest to the demonstrated place (x < 0, y < 0 side)
  EXPECT_LT(spots[0].x(), -0.03);
  EXPECT_LT(spots[0].y(), 0.30);
  // pairwise at least a cube apart (independent of the collision code)
  for (size_t i = 0; i < spots.size(); ++i) {
    for (size_t j = i + 1; j < spots.size(); ++j) {
      const Eigen::Vector2d d = (spots[i] - spots[j]).head<2>().cwiseAbs();
      EXPECT_GE(std::max(d.x(), d.y()), 0.020 - 1e-9) << i << " " << j;
    }
  }
  EXPECT_EQ(placed, 3);
}

TEST(PlaceMeaningTest, OnTopOfTheObjectPlacedBeforeFollowsItWhereItWasMoved) {
  world::World w = HandMade();
  MoveTo(&w, "c1", Eigen::Vector3d(0.14, 0.25, 0.46));  // the "tower's base", moved
  induction::KnowledgeGroup kg = Data("on_top", "previous", Eigen::Vector3d(0.2, 0.2, 0.48));
  kg.place_offset = Eigen::Vector3d(0.001, 0.0, 0.0);
  std::string why;
  const auto p = internal::MeaningPlace(w, Group("on(?o,?b)"), kg, Bind("c2"), "c1", {}, &why);
  ASSERT_TRUE(p) << why;
  EXPECT_NEAR(p->x(), 0.141, 1e-9);
  EXPECT_NEAR(p->y(), 0.25, 1e-9);
  EXPECT_NEAR(p->z(), 0.48, 1e-9);  // c1's top: 0.46 + 0.02
  // without an object placed before, or with c1's top taken, there is no place
  EXPECT_FALSE(internal::MeaningPlace(w, Group("on(?o,?b)"), kg, Bind("c2"), "", {}, &why));
  EXPECT_THAT(why, HasSubstr("no object placed before"));
  MoveTo(&w, "c3", Eigen::Vector3d(0.14, 0.25, 0.48));
  EXPECT_FALSE(internal::MeaningPlace(w, Group("on(?o,?b)"), kg, Bind("c2"), "c1", {}, &why));
  EXPECT_THAT(why, HasSubstr("no room for c2 on top of c1"));
}

TEST(PlaceMeaningTest, SpacePreconditionIsStatedOverTheFreePlace) {
  const world::World w = HandMade();
  // the demonstrated place of a free-on-tray group is taken by c1: its space literal moves
  const auto kg = Data("free", "tray", Eigen::Vector3d(0.20, 0.20, 0.46));
  const language::Condition pre = language::ParseCondition("space(cube,(200 200 460))");
  const language::SymbolicState state = language::StateOf(w, {});
  EXPECT_FALSE(language::Holds(pre, state));
  const language::Condition re = internal::RestatePlaces(pre, {kg}, w, {});
  EXPECT_TRUE(language::Holds(re, state)) << language::FormatCondition(re);
  // a point stays
  const auto point = Data("point", "", Eigen::Vector3d(0.20, 0.20, 0.46));
  EXPECT_EQ(internal::RestatePlaces(pre, {point}, w, {}), pre);
}

// --- the dialog and the knowledge base ---------------------------------------------------------

world::Scenario Load(const std::string& name) {
  return world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/" + name + ".yaml");
}

struct Induced {
  induction::InductionResult r;
  dialog::Transcript transcript;
};
Induced InduceWith(const world::Scenario& s, dialog::Oracle& oracle) {
  dialog::Session session(oracle);
  Induced out;
  out.r = induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
  out.transcript = session.transcript();
  return out;
}

TEST(PlaceQuestionTest, PerfectOracleAnswersFromTheIntention) {
  const world::Scenario s = Load("stacking");
  oracles::PerfectOracle perfect(s, {});
  const Induced in = InduceWith(s, perfect);
  ASSERT_TRUE(in.r.ok) << in.r.reason;
  const auto stored = induction::MakeStoredPlan(in.r.plan, s.world, "stacking", "stacking");
  ASSERT_EQ(stored.entry.groups.size(), 2u);
  // the tower's base anywhere free on the tray (the task does not fix its position), the loop's
  // blocks on top of the block placed before
  EXPECT_EQ(stored.entry.groups[0].place_meaning, "free");
  EXPECT_EQ(stored.entry.groups[0].place_reference, "tray");
  EXPECT_EQ(stored.entry.groups[1].place_meaning, "on_top");
  EXPECT_EQ(stored.entry.groups[1].place_reference, "previous");
  EXPECT_LT(stored.entry.groups[1].place_offset.norm(), 0.002);
  int places = 0;
  for (const auto& e : in.transcript.entries) {
    if (e.kind != "place") continue;
    ++places;
    EXPECT_EQ(e.items_answered, 1);
  }
  EXPECT_EQ(places, 2);
  // the place fields round-trip through the knowledge base's index
  const auto back = core::LoadYamlString<induction::KnowledgeEntry>(
      core::SaveYamlString(stored.entry), "index.yaml");
  EXPECT_EQ(back.groups[1].place_meaning, "on_top");
  EXPECT_EQ(back.groups[1].place_reference, "previous");
}

TEST(PlaceQuestionTest, AcceptAllKeepsThePointsAndPaperCaseFreesCub1) {
  const world::Scenario s = Load("paper_case");
  oracles::AcceptAllOracle all;
  const Induced a = InduceWith(s, all);
  ASSERT_TRUE(a.r.ok);
  for (const auto& g : induction::MakeStoredPlan(a.r.plan, s.world, "p", "p").entry.groups) {
    EXPECT_EQ(g.place_meaning, "point") << g.plan;
  }
  oracles::PerfectOracle perfect(s, {});
  const Induced p = InduceWith(s, perfect);
  ASSERT_TRUE(p.r.ok);
  const auto entry = induction::MakeStoredPlan(p.r.plan, s.world, "p", "p").entry;
  ASSERT_EQ(entry.groups.size(), 3u);
  EXPECT_EQ(entry.groups[0].place_meaning, "point");  // cyl1 into shelf9, Figure 11's point
  EXPECT_EQ(entry.groups[1].place_meaning, "free");   // cub1 anywhere on the tray
  EXPECT_EQ(entry.groups[1].place_reference, "tray");
  EXPECT_EQ(entry.groups[2].place_meaning, "point");
}

TEST(PlaceQuestionTest, AnAnswerOutsideTheOptionsIsRejected) {
  dialog::PlaceQuestion q;
  q.group_name = "OG1";
  q.options = {{"point", ""}, {"free", "tray"}};
  EXPECT_NO_THROW(dialog::ValidateAnswer(q, dialog::PlaceAnswer{1}, "test"));
  EXPECT_THROW(dialog::ValidateAnswer(q, dialog::PlaceAnswer{2}, "test"), DataError);
  EXPECT_THROW(dialog::ValidateAnswer(q, dialog::PlaceAnswer{-1}, "test"), DataError);
}

// --- joint instantiation and per-iteration binding ---------------------------------------------

struct Tower {
  world::Scenario s = Load("stacking");
  ExecutablePlan plan;
  language::Condition goal;
  Tower() {
    oracles::PerfectOracle perfect(s, {});
    const Induced in = InduceWith(s, perfect);
    EXPECT_TRUE(in.r.ok) << in.r.reason;
    plan = FromStored(induction::MakeStoredPlan(in.r.plan, s.world, "stacking", "stacking"));
    goal = TaskGoal(s);
  }
};
const Tower& T() {
  static const Tower t;
  return t;
}

// the stacking world with `n` blocks in a row on the tray (b1..bn) and a cylinder on top of
// `capped` (none: "")
world::World Blocks(int n, const std::string& capped = "") {
  world::WorldConfig c = world::DescribeWorld(T().s.world);
  std::vector<world::ObjectConfig> keep;
  for (const auto& o : c.objects) {
    if (o.type != "block") keep.push_back(o);
  }
  for (int i = 0; i < n; ++i) {
    world::ObjectConfig o;
    o.name = "b" + std::to_string(i + 1);
    o.type = "block";
    o.box = Eigen::Vector3d(0.025, 0.025, 0.02);
    o.position = Eigen::Vector3d(0.14 + 0.04 * (i % 3), 0.06 + 0.04 * (i / 3), 0.46);
    keep.push_back(o);
    if (o.name == capped) {
      world::ObjectConfig k;
      k.name = "cap";
      k.type = "cylinder";
      k.cylinder = world::CylinderConfig{0.009, 0.04};
      k.position = Eigen::Vector3d(o.position->x(), o.position->y(), 0.48);
      keep.push_back(k);
    }
  }
  c.objects = keep;
  return world::LoadWorldString(core::SaveYamlString(c), "blocks.yaml");
}

// every block is on another one or is the base: a tower of n
int TowerHeight(const world::World& w) {
  int on_block = 0;
  for (const auto& o : w.objects()) {
    if (o.type != "block") continue;
    for (const auto& b : w.objects()) {
      if (b.type == "block" && b.name != o.name && world::IsOn(w, o.name, b.name)) ++on_block;
    }
  }
  return on_block + 1;
}

TEST(JointInstantiationTest, TheTowerIsBuiltForEveryBlockCount) {
  for (int n = 3; n <= 6; ++n) {
    ExecutionOptions o;
    o.seed = 7;
    const ExecutionOutcome r = ExecuteInWorld({T().plan}, Blocks(n), T().goal, o);
    EXPECT_EQ(r.outcome, OutcomeClass::kSucceeded) << n << " blocks: " << r.reason;
    EXPECT_EQ(static_cast<int>(r.sequenced.groups.size()), n) << n;
    EXPECT_EQ(TowerHeight(r.final_world), n) << n;
  }
}

TEST(JointInstantiationTest, ABindingWhoseRunFailsIsPassedOver) {
  // b1 carries a cylinder: taking it for the base fails (the tool meets the cylinder); the first
  // binding in CompareBindings order is b1, the joint search takes the next one that works
  const world::World w = Blocks(4, "b1");
  ExecutionOptions o;
  o.instantiation = InstantiationPolicy::kFirst;
  o.joint = false;
  const Selection one = SelectPlan({T().plan}, w, T().goal, o);
  ASSERT_TRUE(one.applicable);
  EXPECT_EQ(one.binding.at("b1").name(), "b1");
  EXPECT_NE(ExecuteInWorld({T().plan}, w, T().goal, o).outcome, OutcomeClass::kSucceeded);
  o.joint = true;
  const Selection joint = SelectPlan({T().plan}, w, T().goal, o);
  ASSERT_TRUE(joint.applicable) << joint.reason;
  EXPECT_NE(joint.binding.at("b1").name(), "b1");
  const ExecutionOutcome r = ExecuteInWorld({T().plan}, w, T().goal, o);
  EXPECT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
}

TEST(JointInstantiationTest, NoConsistentBindingIsRefusedBeforeAnythingMoves) {
  // two blocks: the goal's tower of three cannot be built; the precondition alone holds
  const world::World w = Blocks(2);
  ExecutionOptions o;
  const Selection sel = SelectPlan({T().plan}, w, T().goal, o);
  EXPECT_FALSE(sel.applicable);
  EXPECT_EQ(sel.jointly_refused, 1);
  EXPECT_THAT(sel.reason, HasSubstr("dry run"));
  const ExecutionOutcome r = ExecuteInWorld({T().plan}, w, T().goal, o);
  EXPECT_EQ(r.outcome, OutcomeClass::kNotApplicable);
  EXPECT_TRUE(r.sequenced.groups.empty());
}

TEST(JointInstantiationTest, SameSeedSameBindingDifferentSeedsVary) {
  const world::World w = Blocks(6);
  ExecutionOptions o;
  o.seed = 3;
  const Selection a = SelectPlan({T().plan}, w, T().goal, o);
  const Selection b = SelectPlan({T().plan}, w, T().goal, o);
  ASSERT_TRUE(a.applicable && b.applicable);
  EXPECT_EQ(language::CompareBindings(a.binding, b.binding), 0);
  std::set<std::string> bases;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    o.seed = seed;
    bases.insert(SelectPlan({T().plan}, w, T().goal, o).binding.at("b1").name());
  }
  EXPECT_GT(bases.size(), 1u);  // seeded tie-breaking, not always the first block
}

TEST(LoopBindingTest, SortingPutsEveryPartIntoItsBinForEachCount) {
  const world::Scenario s = Load("sorting");
  oracles::PerfectOracle perfect(s, {});
  const Induced in = InduceWith(s, perfect);
  ASSERT_TRUE(in.r.ok);
  const ExecutablePlan plan =
      FromStored(induction::MakeStoredPlan(in.r.plan, s.world, "sorting", "sorting"));
  const language::Condition goal = TaskGoal(s);
  for (int cubes = 2; cubes <= 4; ++cubes) {
    world::WorldConfig c = world::DescribeWorld(s.world);
    for (int i = 2; i < cubes; ++i) {  // cub1, cub2 are there; more near the tray's middle
      world::ObjectConfig o;
      o.name = "extra" + std::to_string(i);
      o.type = "cube";
      o.box = Eigen::Vector3d(0.02, 0.02, 0.02);
      o.position = Eigen::Vector3d(0.16 + 0.04 * (i - 2), 0.16, 0.46);
      c.objects.push_back(o);
    }
    const world::World w = world::LoadWorldString(core::SaveYamlString(c), "sorting.yaml");
    ExecutionOptions o;
    o.seed = 11;
    const ExecutionOutcome r = ExecuteInWorld({plan}, w, goal, o);
    ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << cubes << " cubes: " << r.reason;
    EXPECT_EQ(static_cast<int>(r.sequenced.groups.size()), cubes + 2);
    for (const auto& ob : r.final_world.objects()) {
      if (ob.type == "cube") {
        EXPECT_TRUE(world::IsIn(r.final_world, ob.name, "bin_a")) << ob.name;
      }
      if (ob.type == "cylinder") {
        EXPECT_TRUE(world::IsIn(r.final_world, ob.name, "bin_b")) << ob.name;
      }
    }
  }
}

// a copy of `w` with `extra` added and the objects named in `remove` left out
world::World With(const world::World& w, const std::vector<world::ObjectConfig>& extra,
                  const std::vector<std::string>& remove = {}) {
  world::WorldConfig c = world::DescribeWorld(w);
  std::vector<world::ObjectConfig> keep;
  for (const auto& o : c.objects) {
    if (std::find(remove.begin(), remove.end(), o.name) == remove.end()) keep.push_back(o);
  }
  for (const auto& o : extra) keep.push_back(o);
  c.objects = keep;
  return world::LoadWorldString(core::SaveYamlString(c), "edited.yaml");
}

world::ObjectConfig Cylinder(const std::string& name, const Eigen::Vector3d& p) {
  world::ObjectConfig o;
  o.name = name;
  o.type = "cylinder";
  o.cylinder = world::CylinderConfig{0.009, 0.04};
  o.position = p;
  return o;
}

// kitting: the wrong part leaves the cube slot for any free place on the tray (intention.places);
// a part standing where it was demonstrated to go no longer makes the plan refuse the world
TEST(KittingPlaceTest, TheWrongPartIsClearedOntoAnyFreePlaceOfTheTray) {
  const world::Scenario s = Load("kitting");
  oracles::PerfectOracle perfect(s, {});
  const Induced in = InduceWith(s, perfect);
  ASSERT_TRUE(in.r.ok) << in.r.reason;
  const induction::StoredPlan stored =
      induction::MakeStoredPlan(in.r.plan, s.world, "kitting", "kitting");
  ASSERT_FALSE(stored.entry.groups.empty());
  EXPECT_EQ(stored.entry.groups[0].object, "cylw");
  EXPECT_EQ(stored.entry.groups[0].place_meaning, "free");
  EXPECT_EQ(stored.entry.groups[0].place_reference, "tray");
  // another cylinder at the demonstrated clearing point (240 150 460)
  const Eigen::Vector3d cleared(0.24, 0.15, 0.46);
  const world::World w = With(s.world, {Cylinder("cyl9", cleared)});
  ExecutionOptions o;
  o.seed = 5;
  const ExecutionOutcome r = ExecuteInWorld({FromStored(stored)}, w, TaskGoal(s), o);
  ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  const world::Object& cylw = r.final_world.GetObject("cylw");
  EXPECT_TRUE(world::IsOn(r.final_world, "cylw", "tray"));
  EXPECT_GT((cylw.X_WO.position - cleared).head<2>().norm(), 0.017);  // beside cyl9, not on it
  EXPECT_TRUE(world::IsIn(r.final_world, "cub1", "kslot_cube"));
}

// sorting's labels: a stray cylinder standing in bin_a is not one of "the cylinders on the tray"
// the goal asks for in bin_b (the intention's criterion on(cyl1,tray) ^ type(cyl1,cylinder));
// a cylinder already in bin_b is
TEST(GoalLabelTest, OnlyTheObjectsTheCriteriaSelectOrAlreadyInPlaceCount) {
  const world::Scenario s = Load("sorting");
  const language::Condition goal = TaskGoal(s);
  std::string why;
  // cyl2 gone, a stray cylinder in bin_a: by type alone there are still two cylinders
  const world::World stray = With(s.world, {Cylinder("stray1", {0.0, 0.30, 0.44})}, {"cyl2"});
  EXPECT_TRUE(GoalFeasible(stray, goal, s.EnablingObjects(), {}, &why)) << why;
  EXPECT_FALSE(GoalFeasible(stray, goal, s.EnablingObjects(), {}, &why,
                            GoalObjectEligibility(s, goal, stray)));
  EXPECT_EQ(why, "2 cylinder object(s) needed, 1 present");
  // cyl2 already in bin_b: it counts (nothing to move)
  const world::World placed = With(s.world, {Cylinder("cyl2", {-0.12, 0.24, 0.44})}, {"cyl2"});
  why.clear();
  EXPECT_TRUE(GoalFeasible(placed, goal, s.EnablingObjects(), {}, &why,
                           GoalObjectEligibility(s, goal, placed)))
      << why;
  // the test worlds are labelled so: every world labelled feasible has two tray-or-bin_b
  // cylinders and two tray-or-bin_a cubes
  for (const LabelledWorld& lw : DrawTestWorlds(s, goal, 40, 5)) {
    if (!*lw.feasible) continue;
    int cubes = 0, cylinders = 0;
    for (const auto& ob : lw.world.objects()) {
      if (!ob.movable()) continue;
      const bool tray = world::IsOn(lw.world, ob.name, "tray");
      if (ob.type == "cube" && (tray || world::IsIn(lw.world, ob.name, "bin_a"))) ++cubes;
      if (ob.type == "cylinder" && (tray || world::IsIn(lw.world, ob.name, "bin_b"))) ++cylinders;
    }
    EXPECT_GE(cubes, 2) << lw.name;
    EXPECT_GE(cylinders, 2) << lw.name;
  }
}

}  // namespace
}  // namespace rpd::execution
