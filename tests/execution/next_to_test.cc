// Issue 16's place meaning next_to (framework/execution/instantiation.h, NextToPlace): hand-made
// worlds for the place at the demonstrated offset, a blocked spot (the nearest free one still
// next to the object, cross-checked by a brute-force search), none (refusal, also when out of
// reach), the object placed before moved (the place follows it), the seeded tie-break, the
// restated space precondition, and the plan induced from tests/data/execution/next_to.yaml run
// in a world with no room beside the base (refused before anything moves) and in worlds where
// the base moved.

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/dialog/session.h"
#include "framework/execution/execution.h"
#include "framework/execution/instantiation.h"
#include "framework/execution/selection.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/text_format.h"
#include "framework/language/world_state.h"
#include "framework/world/relations.h"
#include "framework/world/world_file.h"
#include "oracles/perfect_oracle.h"

namespace rpd::execution {
namespace {

using ::testing::HasSubstr;

// a tray (x 0.10..0.34, y 0.01..0.31, top at 0.46), a plate (x -0.025..0.025) with too little
// room beside c4 for a cube, and 20 mm cubes: c1 is "the object placed before", c2 the one to
// place
constexpr const char* kWorld = R"(
types:
  cube: {box: [0.02, 0.02, 0.02]}
objects:
  - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
  - {name: plate, type: plate, role: support, box: [0.05, 0.03, 0.01], position: [0.0, 0.10, 0.45]}
  - {name: c1, type: cube, box: [0.02, 0.02, 0.02], position: [0.199, 0.199, 0.46]}
  - {name: c2, type: cube, box: [0.02, 0.02, 0.02], position: [0.15, 0.05, 0.46]}
  - {name: c3, type: cube, box: [0.02, 0.02, 0.02], position: [0.30, 0.05, 0.46]}
  - {name: c4, type: cube, box: [0.02, 0.02, 0.02], position: [-0.01, 0.10, 0.46]}
manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
)";

world::World HandMade() { return world::LoadWorldString(kWorld, "hand_made.yaml"); }

language::Operator Group() {
  language::Operator g;
  g.name = "g";
  g.post = language::ParseCondition("on(?o,tray)");
  return g;
}

induction::KnowledgeGroup NextTo(const Eigen::Vector3d& offset) {
  induction::KnowledgeGroup kg;
  kg.plan = "g";
  kg.role = "intended";
  kg.object = "o";
  kg.type = "cube";
  kg.place = Eigen::Vector3d(0.229, 0.199, 0.46);
  kg.place_meaning = "next_to";
  kg.place_reference = "previous";
  kg.place_offset = offset;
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

// independent of the code under test: the gap between two upright 20 mm cubes' footprints
double CubeGap(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double dx = std::max(0.0, std::abs(a.x() - b.x()) - 0.02);
  const double dy = std::max(0.0, std::abs(a.y() - b.y()) - 0.02);
  return std::hypot(dx, dy);
}

// a cube at p, grown by the 4 mm clearance a support's free places keep, overlaps no other cube
// (centres at least 24 mm apart along one axis) and lies on the tray
bool CubeFits(const world::World& w, const Eigen::Vector3d& p, const std::string& self) {
  if (p.x() - 0.014 < 0.10 - 1e-9 || p.x() + 0.014 > 0.34 + 1e-9 || p.y() - 0.014 < 0.01 - 1e-9 ||
      p.y() + 0.014 > 0.31 + 1e-9) {
    return false;
  }
  for (const auto& o : w.objects()) {
    if (o.type != "cube" || o.name == self) continue;
    const Eigen::Vector3d q = o.X_WO.position;
    if (std::abs(p.x() - q.x()) < 0.024 - 1e-9 && std::abs(p.y() - q.y()) < 0.024 - 1e-9) {
      return false;
    }
  }
  return true;
}

TEST(NextToPlaceTest, TheDemonstratedOffsetWhenItIsFree) {
  const world::World w = HandMade();
  std::string why;
  const auto p = internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d(0.03, 0.0, 0.0)),
                                        Bind("c2"), "c1", {}, &why);
  ASSERT_TRUE(p) << why;
  EXPECT_NEAR(p->x(), 0.229, 1e-9);
  EXPECT_NEAR(p->y(), 0.199, 1e-9);
  EXPECT_NEAR(p->z(), 0.46, 1e-9);  // on the tray's top
  EXPECT_NEAR(CubeGap(*p, Eigen::Vector3d(0.199, 0.199, 0.46)), 0.01, 1e-9);
  // the geometry's own gap agrees with the independent one
  const world::Object& c1 = w.GetObject("c1");
  EXPECT_NEAR(world::FootprintGap(c1.shape, world::Pose(*p), c1.shape, c1.X_WO), 0.01, 1e-9);
  world::World after = w;
  MoveTo(&after, "c2", *p);
  EXPECT_TRUE(world::IsOn(after, "c2", "tray"));
}

TEST(NextToPlaceTest, ABlockedSpotGivesTheNearestFreeOneStillNextToTheObject) {
  world::World w = HandMade();
  MoveTo(&w, "c3", Eigen::Vector3d(0.229, 0.199, 0.46));  // on the demonstrated spot
  const Eigen::Vector3d seed(0.229, 0.199, 0.46);
  std::string why;
  const auto p = internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d(0.03, 0.0, 0.0)),
                                        Bind("c2"), "c1", {}, &why);
  ASSERT_TRUE(p) << why;
  EXPECT_TRUE(CubeFits(w, *p, "c2")) << world::FormatPositionMm(*p);
  EXPECT_LE(CubeGap(*p, w.GetObject("c1").X_WO.position), world::kNextToDistance + 1e-9);
  // brute force on a 1 mm grid: the nearest spot that fits and is next to c1; the search's 5 mm
  // grid finds one at most a grid diagonal farther
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 240; ++i) {
    for (int j = 0; j <= 300; ++j) {
      const Eigen::Vector3d q(0.10 + 0.001 * i, 0.01 + 0.001 * j, 0.46);
      if (CubeGap(q, w.GetObject("c1").X_WO.position) > world::kNextToDistance) continue;
      if (!CubeFits(w, q, "c2")) continue;
      best = std::min(best, (q - seed).norm());
    }
  }
  ASSERT_TRUE(std::isfinite(best));
  const double found = (*p - seed).norm();
  EXPECT_GE(found, best - 1e-9);
  EXPECT_LE(found, best + 0.005 * std::sqrt(2.0));
}

TEST(NextToPlaceTest, NoRoomBesideTheObjectIsRefusedWithTheReason) {
  // the plate (50 x 30 mm) holds c4 with 25 mm to spare on one side: too little for a cube and
  // its clearance (28 mm)
  const world::World w = HandMade();
  std::string why;
  const auto p = internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d(0.025, 0.0, 0.0)),
                                        Bind("c2"), "c4", {}, &why);
  EXPECT_FALSE(p);
  EXPECT_THAT(why, HasSubstr("g: no free place for c2 next to c4 on / in plate (within 50 mm"));
  // nothing placed before, or the object itself
  EXPECT_FALSE(internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d::Zero()), Bind("c2"), "",
                                      {}, &why));
  EXPECT_THAT(why, HasSubstr("no object placed before c2 to put it next to"));
  EXPECT_FALSE(internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d::Zero()), Bind("c2"), "c2",
                                      {}, &why));
  EXPECT_THAT(why, HasSubstr("c2 cannot be put next to itself"));
}

TEST(NextToPlaceTest, PlacesOutOfReachAreSkippedAndNoneReachableIsRefused) {
  const world::World w = HandMade();
  internal::PlaceSearch search;
  int asked = 0;
  // only places with y > 0.21 are "reachable": the demonstrated spot (y 0.199) is passed over
  search.reachable = [&](const Eigen::Vector3d& p) {
    ++asked;
    return p.y() > 0.21;
  };
  std::string why;
  const auto p = internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d(0.03, 0.0, 0.0)),
                                        Bind("c2"), "c1", {}, &why, search);
  ASSERT_TRUE(p) << why;
  EXPECT_GT(p->y(), 0.21);
  EXPECT_LE(CubeGap(*p, w.GetObject("c1").X_WO.position), world::kNextToDistance + 1e-9);
  EXPECT_GT(asked, 1);
  search.reachable = [](const Eigen::Vector3d&) { return false; };
  EXPECT_FALSE(internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d(0.03, 0.0, 0.0)),
                                      Bind("c2"), "c1", {}, &why, search));
  EXPECT_THAT(why, HasSubstr("no place for c2 next to c1 on / in tray that the robot reaches"));
}

TEST(NextToPlaceTest, ThePlaceFollowsTheObjectPlacedBeforeWhereItWasMoved) {
  world::World w = HandMade();
  MoveTo(&w, "c1", Eigen::Vector3d(0.15, 0.25, 0.46));
  std::string why;
  const auto p = internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d(0.0, -0.03, 0.0)),
                                        Bind("c2"), "c1", {}, &why);
  ASSERT_TRUE(p) << why;
  EXPECT_NEAR(p->x(), 0.15, 1e-9);
  EXPECT_NEAR(p->y(), 0.22, 1e-9);
  // c1 moved onto the plate: the place is beside it there, on the plate's surface
  MoveTo(&w, "c4", Eigen::Vector3d(0.5, 0.5, 0.46));      // off the plate (onto nothing)
  MoveTo(&w, "c1", Eigen::Vector3d(-0.015, 0.10, 0.46));  // 30 mm to spare on its right
  const auto q = internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d(0.03, 0.0, 0.0)),
                                        Bind("c2"), "c1", {}, &why);
  ASSERT_TRUE(q) << why;
  EXPECT_LE(q->x() + 0.01, 0.025 + 1e-9);  // on the plate (x -0.025..0.025)
  EXPECT_NEAR(q->z(), 0.46, 1e-9);
  EXPECT_LE(CubeGap(*q, w.GetObject("c1").X_WO.position), world::kNextToDistance + 1e-9);
}

TEST(NextToPlaceTest, EquallyNearSpotsAreTakenInASeededOrder) {
  // the demonstrated spot (0.229, 0.199) is taken; three free grid spots are 25 mm from it:
  // (0.254, 0.199), (0.229, 0.174), (0.229, 0.224) (the grid: x 0.114 + 5k mm, y 0.024 + 5k mm)
  world::World w = HandMade();
  MoveTo(&w, "c3", Eigen::Vector3d(0.229, 0.199, 0.46));
  const auto place = [&](std::uint64_t seed) {
    core::RandomGenerator rng(seed);
    internal::PlaceSearch search;
    search.rng = &rng;
    std::string why;
    const auto p = internal::MeaningPlace(w, Group(), NextTo(Eigen::Vector3d(0.03, 0.0, 0.0)),
                                          Bind("c2"), "c1", {}, &why, search);
    EXPECT_TRUE(p) << why;
    return p ? *p : Eigen::Vector3d::Zero();
  };
  std::set<std::pair<long, long>> seen;
  for (std::uint64_t seed = 0; seed < 16; ++seed) {
    const Eigen::Vector3d p = place(seed);
    EXPECT_LT(((p - place(seed)).norm()), 1e-12) << "seed " << seed;  // same seed, same place
    EXPECT_NEAR((p - Eigen::Vector3d(0.229, 0.199, 0.46)).norm(), 0.025, 1e-9) << "seed " << seed;
    seen.insert({std::lround(p.x() * 1000), std::lround(p.y() * 1000)});
  }
  EXPECT_GE(seen.size(), 2u);
  for (const auto& [x, y] : seen) {
    EXPECT_TRUE((x == 254 && y == 199) || (x == 229 && (y == 174 || y == 224))) << x << " " << y;
  }
}

TEST(NextToPlaceTest, TheSpaceAtTheDemonstratedPlaceIsNotRequired) {
  world::World w = HandMade();
  MoveTo(&w, "c3", Eigen::Vector3d(0.229, 0.199, 0.46));
  const language::Condition pre = language::ParseCondition("space(cube,(229 199 460))");
  EXPECT_FALSE(language::Holds(pre, language::StateOf(w, {})));
  const language::Condition re =
      internal::RestatePlaces(pre, {NextTo(Eigen::Vector3d(0.03, 0.0, 0.0))}, w, {});
  EXPECT_TRUE(language::Holds(re, language::StateOf(w, {}))) << language::FormatCondition(re);
}

TEST(NextToPlaceTest, TheKnowledgeBaseIndexKeepsTheMeaningAndRejectsOthers) {
  induction::KnowledgeGroup kg = NextTo(Eigen::Vector3d(0.035, -1.0 / 3.0, 0.0));
  const auto back =
      core::LoadYamlString<induction::KnowledgeGroup>(core::SaveYamlString(kg), "index.yaml");
  EXPECT_EQ(back.place_meaning, "next_to");
  EXPECT_EQ(back.place_reference, "previous");
  EXPECT_EQ(back.place_offset, kg.place_offset);  // exactly: shortest round-trip form
  try {
    core::LoadYamlString<induction::KnowledgeGroup>(
        "plan: g\nrole: intended\nplace_meaning: beside\n", "index.yaml");
    ADD_FAILURE() << "an unknown meaning was read";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("index.yaml:3:"));
    EXPECT_THAT(e.what(), HasSubstr("next_to"));
    EXPECT_THAT(e.what(), HasSubstr("beside"));
  }
}

// --- the induced plan of tests/data/execution/next_to.yaml ----------------------------------

struct Induced {
  world::Scenario s =
      world::LoadScenario(std::string(RPD_SOURCE_DIR) + "/tests/data/execution/next_to.yaml");
  ExecutablePlan plan;
  language::Condition goal;
  Induced() {
    oracles::PerfectOracle perfect(s, {});
    dialog::Session session(perfect);
    const auto r = induction::Induce(s.world, induction::GroundTruthFromScenario(s), session);
    EXPECT_TRUE(r.ok) << r.reason;
    const auto stored = induction::MakeStoredPlan(r.plan, s.world, "next_to", "next_to");
    plan = FromStored(stored);
    goal = TaskGoal(s);
  }
};
const Induced& N() {
  static const Induced n;
  return n;
}

TEST(NextToPlanTest, TheInducedPlanPutsB2NextToB1AtTheDemonstratedOffset) {
  ASSERT_EQ(N().plan.entry.groups.size(), 2u);
  const auto& kg = N().plan.entry.groups[1];
  EXPECT_EQ(kg.place_meaning, "next_to");
  EXPECT_EQ(kg.place_reference, "previous");
  EXPECT_NEAR(kg.place_offset.x(), 0.035, 0.002);
  EXPECT_NEAR(kg.place_offset.y(), 0.0, 0.002);
  const ExecutionOutcome r = ExecuteInWorld({N().plan}, N().s.world, N().goal, {});
  ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  const Eigen::Vector3d b1 = r.final_world.GetObject("b1").X_WO.position;
  const Eigen::Vector3d b2 = r.final_world.GetObject("b2").X_WO.position;
  EXPECT_NEAR(b2.x() - b1.x(), 0.035, 0.002);
  EXPECT_NEAR(b2.y() - b1.y(), 0.0, 0.002);
}

TEST(NextToPlanTest, TheBlockFollowsTheBaseWhereverItGoes) {
  // a cylinder on the station: b1 goes to the free spot nearest to it, b2 beside b1 there
  world::WorldConfig c = world::DescribeWorld(N().s.world);
  world::ObjectConfig k;
  k.name = "k";
  k.type = "cylinder";
  k.cylinder = world::CylinderConfig{0.009, 0.04};
  k.position = Eigen::Vector3d(0.18, 0.19, 0.46);
  c.objects.push_back(k);
  const world::World w = world::LoadWorldString(core::SaveYamlString(c), "station_taken.yaml");
  const ExecutionOutcome r = ExecuteInWorld({N().plan}, w, N().goal, {});
  ASSERT_EQ(r.outcome, OutcomeClass::kSucceeded) << r.reason;
  const world::World& f = r.final_world;
  const Eigen::Vector3d b1 = f.GetObject("b1").X_WO.position;
  EXPECT_GT((b1 - Eigen::Vector3d(0.18, 0.19, 0.46)).norm(), 0.02);  // not on the station
  const double gap = world::FootprintGap(f.GetObject("b1").shape, f.GetObject("b1").X_WO,
                                         f.GetObject("b2").shape, f.GetObject("b2").X_WO);
  EXPECT_GT(gap, 0.0);
  EXPECT_LE(gap, world::kNextToDistance);
  EXPECT_TRUE(world::IsOn(f, "b2", "tray"));
}

TEST(NextToPlanTest, NoRoomBesideTheBaseIsRefusedBeforeAnythingMoves) {
  // a narrow tray (320 x 45 mm) with cylinders 35 mm to either side of the station: b1 fits
  // there, but no block fits within 50 mm of it
  constexpr const char* kNarrow = R"(
types:
  base: {box: [0.03, 0.03, 0.02]}
  block: {box: [0.025, 0.025, 0.02]}
  cylinder: {cylinder: {radius: 0.009, height: 0.04}}
objects:
  - {name: tray, type: tray, role: support, box: [0.32, 0.045, 0.01], position: [0.20, 0.19, 0.45]}
  - {name: b1, type: base, box: [0.03, 0.03, 0.02], position: [0.06, 0.19, 0.46]}
  - {name: b2, type: block, box: [0.025, 0.025, 0.02], position: [0.34, 0.19, 0.46]}
  - {name: k1, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.145, 0.19, 0.46]}
  - {name: k2, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.125, 0.19, 0.46]}
  - {name: k3, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.215, 0.19, 0.46]}
  - {name: k4, type: cylinder, cylinder: {radius: 0.009, height: 0.04}, position: [0.235, 0.19, 0.46]}
manipulator: {position: [0.22, 0.09, 0.55], opening: 0.08}
)";
  const world::World w = world::LoadWorldString(kNarrow, "narrow.yaml");
  const Selection sel = SelectPlan({N().plan}, w, N().goal, {});
  EXPECT_FALSE(sel.applicable);
  EXPECT_EQ(sel.jointly_refused, 1);
  EXPECT_THAT(sel.reason, HasSubstr("dry run"));
  EXPECT_THAT(sel.reason, HasSubstr("no free place for b2 next to b1 on / in tray"));
  const ExecutionOutcome r = ExecuteInWorld({N().plan}, w, N().goal, {});
  EXPECT_EQ(r.outcome, OutcomeClass::kNotApplicable);
  EXPECT_TRUE(r.sequenced.groups.empty());  // nothing moved
  // with the cylinders on the right gone there is room again
  world::WorldConfig c = world::DescribeWorld(w);
  c.objects.erase(
      std::remove_if(c.objects.begin(), c.objects.end(),
                     [](const world::ObjectConfig& o) { return o.name == "k3" || o.name == "k4"; }),
      c.objects.end());
  const world::World roomy = world::LoadWorldString(core::SaveYamlString(c), "roomy.yaml");
  const ExecutionOutcome ok = ExecuteInWorld({N().plan}, roomy, N().goal, {});
  EXPECT_EQ(ok.outcome, OutcomeClass::kSucceeded) << ok.reason;
}

}  // namespace
}  // namespace rpd::execution
