// The language on the world model: the seed's Figure 6 world (datasets/scenarios/paper_case.yaml)
// through relation extraction into a SymbolicState, `space` decided on demand by the world's
// geometry, and the world's SpaceRegionsOverlap plugged into "meets".

#include <string>

#include <gtest/gtest.h>

#include "framework/language/condition.h"
#include "framework/language/symbolic_state.h"
#include "framework/language/text_format.h"
#include "framework/world/relations.h"
#include "framework/world/scenario.h"

namespace rpd::language {
namespace {

class PaperCaseTest : public ::testing::Test {
 protected:
  PaperCaseTest()
      : scenario_(world::LoadScenario(std::string(RPD_SOURCE_DIR) +
                                      "/datasets/scenarios/paper_case.yaml")),
        state_(world::ExtractRelations(scenario_.world)) {
    const world::World& w = scenario_.world;
    state_.SetEvaluator("space", [&w](const Atom& a) {
      return a.args.size() == 2 && a.args[0].is_symbol() &&
             a.args[1].kind() == Term::Kind::kPosition &&
             world::HasSpace(w, a.args[0].name(), a.args[1].position());
    });
    overlap_.space_overlap = [&w](std::string_view ta, const Eigen::Vector3d& pa,
                                  std::string_view tb, const Eigen::Vector3d& pb) {
      return world::SpaceRegionsOverlap(w, ta, pa, tb, pb);
    };
  }

  world::Scenario scenario_;
  SymbolicState state_;
  MatchOptions overlap_;
};

TEST_F(PaperCaseTest, Figure13HoldsThroughItsSecondDisjunct) {
  const Condition first = ParseCondition(
      "on(cyl1,tray) ^ type(cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ "
      "type(cyl2,cylinder) ^ space(cylinder,(-70 180 530))");
  const Condition second = ParseCondition(
      "on(cyl1,tray) ^ type(cyl1,cylinder) ^ space(cylinder,(-68 240 530)) ^ on(cyl2,tray) ^ "
      "type(cyl2,cylinder) ^ in(cub1,shelf10) ^ type(cub1,cube) ^ position(cub1,(-72 170 530)) ^ "
      "space(cube,(225 205 460))");
  EXPECT_FALSE(Holds(first, state_));  // cub1 blocks shelf10
  EXPECT_TRUE(Holds(second, state_));
  EXPECT_TRUE(Holds(Disjoin(first, second), state_));
  // the branch condition of Figure 12 is true in this world: OG2 runs
  EXPECT_TRUE(Holds(ParseCondition("not space(cylinder,(-70 180 530))"), state_));
}

TEST_F(PaperCaseTest, FreedCubePlaceMeetsRequiredCylinderSpace) {
  const Conjunction og2_post = ParseCondition(
      "position(cub1,(225 205 460)) ^ on(cub1,tray) ^ type(cub1,cube) ^ space(cube,(-72 170 530))")
                                   .disjuncts()[0];
  const Condition upre = ParseCondition("on(cyl2,tray) ^ space(cylinder,(-70 180 530))");
  EXPECT_FALSE(Meets(og2_post, upre));  // no overlap test: no match
  EXPECT_TRUE(Meets(og2_post, upre, overlap_));
  EXPECT_EQ(FormatConjunction(MetLiterals(og2_post, upre, overlap_)),
            "space(cylinder,(-70 180 530))");
  // cyl1's freed start does not make room for cub1 at (225 205 460) (the scenario's sizes)
  const Conjunction og1_post = ParseCondition("space(cylinder,(220 225 460))").disjuncts()[0];
  EXPECT_FALSE(Meets(og1_post, ParseCondition("space(cube,(225 205 460))"), overlap_));
}

TEST_F(PaperCaseTest, UnifyFindsTheCylindersOnTheTray) {
  std::vector<std::string> found;
  for (const auto& b : Unify(ParseCondition("type(?o,cylinder) ^ on(?o,tray)"), state_)) {
    found.push_back(b.at("o").name());
  }
  EXPECT_EQ(found, (std::vector<std::string>{"cyl1", "cyl2"}));
}

}  // namespace
}  // namespace rpd::language
