#include "framework/world/scenario.h"

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/world/manipulation.h"
#include "framework/world/relations.h"
#include "framework/world/world_file.h"

namespace rpd::world {
namespace {

using ::testing::Contains;
using ::testing::Not;

const std::string kScenarios = std::string(RPD_SOURCE_DIR) + "/datasets/scenarios";

std::vector<std::string> ScenarioFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarios)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> Texts(const World& world) {
  std::vector<std::string> texts;
  for (const Fact& f : ExtractRelations(world)) texts.push_back(FormatFact(f));
  return texts;
}

// applies every manipulation of the script with PickAndPlace; fails the test on a failed one
World ApplyScript(const Scenario& scenario) {
  World world = scenario.world;
  for (size_t i = 0; i < scenario.script().size(); ++i) {
    const ManipulationConfig& m = scenario.script()[i];
    const PickAndPlaceResult r = PickAndPlace(world, m.object, ManipulationTarget(world, m));
    EXPECT_TRUE(r.ok) << scenario.name() << " manipulation " << i + 1 << ": " << r.reason;
  }
  return world;
}

TEST(WorldScenarioTest, TheSuiteScenariosExist) {
  const auto files = ScenarioFiles();
  for (const char* name :
       {"paper_case", "sorting", "pallet", "stacking", "kitting", "clear_table"}) {
    EXPECT_THAT(files, Contains(kScenarios + "/" + name + ".yaml"));
  }
}

TEST(WorldScenarioTest, EveryScenarioLoadsAndItsScriptReachesItsTargets) {
  for (const std::string& file : ScenarioFiles()) {
    SCOPED_TRACE(file);
    const Scenario scenario = LoadScenario(file);
    EXPECT_EQ(scenario.name(), std::filesystem::path(file).stem().string());
    EXPECT_FALSE(scenario.intention().goal.empty());
    const World final_world = ApplyScript(scenario);
    for (const ManipulationConfig& m : scenario.script()) {
      const Object& o = final_world.GetObject(m.object);
      const Pose target = ManipulationTarget(scenario.world, m);
      EXPECT_LT((o.X_WO.position - target.position).norm(), 1e-9) << m.object;
      if (m.to_place) {
        EXPECT_TRUE(IsIn(final_world, m.object, *m.to_place)) << m.object;
      }
    }
    EXPECT_FALSE(final_world.manipulator().held);
    // the demonstration achieves the true intention
    const auto texts = Texts(final_world);
    for (const std::string& atom : scenario.intention().goal) EXPECT_THAT(texts, Contains(atom));
  }
}

TEST(WorldScenarioTest, EveryScenarioRoundTripsThroughYaml) {
  for (const std::string& file : ScenarioFiles()) {
    SCOPED_TRACE(file);
    const Scenario scenario = LoadScenario(file);
    const std::string text = core::SaveYamlString(scenario.config);
    const Scenario again = LoadScenarioString(text, "again.yaml");
    EXPECT_EQ(core::SaveYamlString(again.config), text);
    EXPECT_EQ(SaveWorldString(again.world), SaveWorldString(scenario.world));
  }
}

// the seed's PUMA 260 works with the tool pointing down within these bounds
TEST(WorldScenarioTest, PositionsArePlausibleForThePuma) {
  for (const std::string& file : ScenarioFiles()) {
    SCOPED_TRACE(file);
    const Scenario scenario = LoadScenario(file);
    // the seed's own shelf10 positions lie 0.185-0.193 m from the axis (paper_case.yaml)
    const double min_radius = scenario.name() == "paper_case" ? 0.18 : 0.2;
    std::vector<Eigen::Vector3d> points;
    for (const Object& o : scenario.world.objects()) {
      if (o.movable()) points.push_back(o.X_WO.position);
    }
    for (const ManipulationConfig& m : scenario.script()) {
      points.push_back(ManipulationTarget(scenario.world, m).position);
    }
    for (const Eigen::Vector3d& p : points) {
      const double r = p.head<2>().norm();
      EXPECT_GE(r, min_radius) << p.transpose();
      EXPECT_LE(r, 0.45) << p.transpose();
      EXPECT_GE(p.z(), 0.40) << p.transpose();
      EXPECT_LE(p.z(), 0.56) << p.transpose();
    }
  }
}

TEST(WorldScenarioTest, PaperCaseScriptYieldsTheSeedsFinalRelations) {
  const Scenario scenario = LoadScenario(kScenarios + "/paper_case.yaml");
  ASSERT_EQ(scenario.script().size(), 4u);
  EXPECT_EQ(scenario.script()[1].role, "enabling");
  EXPECT_EQ(scenario.script()[1].enables, 4);
  EXPECT_EQ(scenario.script()[2].role, "needless");
  const World world = ApplyScript(scenario);
  const auto texts = Texts(world);
  // seed Figure 10 (with the seed's slips fixed: cyl2, not cyl1, goes into shelf10)
  for (const char* atom :
       {"position(cyl1,(-68 240 530))", "in(cyl1,shelf9)", "type(cyl1,cylinder)",
        "space(cylinder,(220 225 460))", "position(cub1,(225 205 460))", "on(cub1,tray)",
        "type(cub1,cube)", "position(cub2,(125 245 460))", "on(cub2,tray)", "type(cub2,cube)",
        "position(cyl2,(-70 180 530))", "in(cyl2,shelf10)", "type(cyl2,cylinder)",
        "space(cylinder,(307 65 460))"}) {
    EXPECT_THAT(texts, Contains(atom));
  }
  EXPECT_THAT(texts, Not(Contains("in(cub1,shelf10)")));
  EXPECT_THAT(texts, Not(Contains("on(cyl1,tray)")));
  // the place cub1 left was freed by OG2 (Figure 10 lists it) but cyl2 fills it at the end
  EXPECT_THAT(texts, Not(Contains("space(cube,(-72 170 530))")));
  EXPECT_THAT(texts, Not(Contains("space(cylinder,(-70 180 530))")));
}

// what each manipulation adds to and removes from the symbolic state: the lasting changes the
// forward trace fuses into the groups' postconditions (seed Figure 10)
TEST(WorldScenarioTest, PaperCaseGroupsChangeTheRelationsAsInFigureTen) {
  const Scenario scenario = LoadScenario(kScenarios + "/paper_case.yaml");
  World world = scenario.world;
  std::vector<std::vector<std::string>> added;
  std::vector<std::vector<std::string>> removed;
  for (const ManipulationConfig& m : scenario.script()) {
    const auto before = Texts(world);
    ASSERT_TRUE(PickAndPlace(world, m.object, ManipulationTarget(world, m)).ok);
    const auto after = Texts(world);
    added.emplace_back();
    removed.emplace_back();
    for (const auto& a : after) {
      if (std::find(before.begin(), before.end(), a) == before.end()) added.back().push_back(a);
    }
    for (const auto& b : before) {
      if (std::find(after.begin(), after.end(), b) == after.end()) removed.back().push_back(b);
    }
  }
  using ::testing::IsSupersetOf;
  using ::testing::UnorderedElementsAre;
  EXPECT_THAT(added[0],
              UnorderedElementsAre("position(cyl1,(-68 240 530))", "in(cyl1,shelf9)",
                                   "space(cube,(220 225 460))", "space(cylinder,(220 225 460))"));
  EXPECT_THAT(removed[0],
              UnorderedElementsAre("position(cyl1,(220 225 460))", "on(cyl1,tray)",
                                   "space(cube,(-68 240 530))", "space(cylinder,(-68 240 530))"));
  // cub1 leaves shelf10: room for a cube and for a cylinder there
  EXPECT_THAT(added[1], UnorderedElementsAre(
                            "position(cub1,(225 205 460))", "on(cub1,tray)",
                            "space(cube,(-72 170 530))", "space(cube,(-70 180 530))",
                            "space(cylinder,(-72 170 530))", "space(cylinder,(-70 180 530))"));
  EXPECT_THAT(removed[1], UnorderedElementsAre("position(cub1,(-72 170 530))", "in(cub1,shelf10)"));
  EXPECT_THAT(added[2],
              UnorderedElementsAre("position(cub2,(125 245 460))", "space(cube,(180 140 460))",
                                   "space(cylinder,(180 140 460))"));
  EXPECT_THAT(removed[2], UnorderedElementsAre("position(cub2,(180 140 460))"));
  EXPECT_THAT(added[3], IsSupersetOf({"position(cyl2,(-70 180 530))", "in(cyl2,shelf10)",
                                      "space(cylinder,(307 65 460))"}));
  EXPECT_THAT(removed[3], IsSupersetOf({"position(cyl2,(307 65 460))", "on(cyl2,tray)",
                                        "space(cylinder,(-70 180 530))"}));
}

TEST(WorldScenarioTest, PaperCaseIntentionIsTheSeedsFigureEleven) {
  const Scenario scenario = LoadScenario(kScenarios + "/paper_case.yaml");
  const std::vector<std::string> expected = {
      "position(cyl1,(-68 240 530))", "in(cyl1,shelf9)",  "type(cyl1,cylinder)",
      "position(cyl2,(-70 180 530))", "in(cyl2,shelf10)", "type(cyl2,cylinder)"};
  EXPECT_EQ(scenario.intention().goal, expected);
  ASSERT_EQ(scenario.intention().criteria.size(), 3u);
  EXPECT_EQ(scenario.intention().criteria[0].variables, std::vector<std::string>{"(220 225 460)"});
  // variation ranges are distributions
  ASSERT_EQ(scenario.variations().compartments.size(), 2u);
  EXPECT_EQ(scenario.variations().compartments[0].occupied_probability, 0.5);
  EXPECT_EQ(scenario.variations().placements[0].x, core::Distribution::Uniform(0.14, 0.225));
}

// a valid scenario with one line to replace
const std::string kBase = R"yaml(name: t
world:
  objects:
    - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
    - name: case
      type: case
      role: container
      box: [0.05, 0.13, 0.03]
      position: [-0.07, 0.21, 0.52]
      compartments:
        - {name: shelf9, floor: [0, 0.03, 0.01], size: [0.036, 0.044, 0.02]}
    - {name: cub1, type: cube, box: [0.02, 0.02, 0.02], position: [0.2, 0.2, 0.46]}
    - {name: cub2, type: cube, box: [0.02, 0.02, 0.02], position: [0.25, 0.2, 0.46]}
script:
  - {object: cub1, to_position: [0.2, 0.1, 0.46], role: enabling, enables: 2}
  - LINE
intention:
  goal: ["in(cub2,shelf9)"]
  criteria:
    - {object: cub2, keep: ["on(cub2,tray)"]}
variations:
  compartments:
    - {compartment: shelf9, occupied_probability: 0.5, occupant_type: cube}
)yaml";

const std::string kLine = "{object: cub2, to_place: shelf9}";

// the error of the base scenario (its LINE a valid manipulation) with `from` replaced by `to`
std::string ErrorOf(const std::string& from, const std::string& to) {
  std::string text = kBase;
  text.replace(text.find("LINE"), 4, kLine);
  const size_t at = text.find(from);
  if (at == std::string::npos) return "test error: '" + from + "' not in the base";
  text.replace(at, from.size(), to);
  try {
    LoadScenarioString(text, "s.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// the error with the second manipulation replaced by `line`
std::string ErrorOf(const std::string& line) { return ErrorOf(kLine, line); }

// the objects the demonstration moved out of the way: paper_case's manipulation 2 (cub1 out of
// shelf10, enabling manipulation 4); none in a scenario without enabling manipulations
TEST(WorldScenarioTest, EnablingObjectsAreTheScriptsEnablingManipulations) {
  EXPECT_EQ(LoadScenario(kScenarios + "/paper_case.yaml").EnablingObjects(),
            std::vector<std::string>{"cub1"});
  EXPECT_EQ(LoadScenario(kScenarios + "/pallet.yaml").EnablingObjects(),
            std::vector<std::string>{});
}

// kitting: the wrong part (cylw, a cylinder) stands in the cube slot; the cube fits only once it
// is cleared; at the end each typed slot holds a part of its type and cylw is on the tray
TEST(WorldScenarioTest, KittingClearsTheCubeSlotThenFillsEverySlotByType) {
  const Scenario scenario = LoadScenario(kScenarios + "/kitting.yaml");
  const World& start = scenario.world;
  const Eigen::Vector3d cube_place = start.GetCompartment("kslot_cube").PlacePose().position;
  EXPECT_TRUE(IsIn(start, "cylw", "kslot_cube"));
  EXPECT_FALSE(HasSpace(start, "cube", cube_place));
  ASSERT_EQ(scenario.script().size(), 4u);
  EXPECT_EQ(scenario.script()[0].role, "enabling");
  EXPECT_EQ(scenario.script()[0].enables, 2);
  const auto start_texts = Texts(start);
  for (const char* atom :
       {"type(kslot_cube,cube_slot)", "type(kslot_cyl,cylinder_slot)", "type(kslot_bar,bar_slot)",
        "on(cub1,tray)", "on(cyl1,tray)", "on(bar1,tray)"}) {
    EXPECT_THAT(start_texts, Contains(atom));
  }
  // each slot is sized for its own part: the bar does not fit the cube or the cylinder slot
  for (const char* slot : {"kslot_cube", "kslot_cyl"}) {
    const CompartmentRef c = start.GetCompartment(slot);
    EXPECT_FALSE(ShapeInCompartment(start.GetObject("bar1").shape, c.PlacePose(), c)) << slot;
    EXPECT_TRUE(ShapeInCompartment(start.GetObject("cub1").shape, c.PlacePose(), c)) << slot;
  }
  const World end = ApplyScript(scenario);
  for (const auto& [part, slot] : std::vector<std::pair<std::string, std::string>>{
           {"cub1", "kslot_cube"}, {"cyl1", "kslot_cyl"}, {"bar1", "kslot_bar"}}) {
    EXPECT_TRUE(IsIn(end, part, slot)) << part;
  }
  EXPECT_TRUE(IsOn(end, "cylw", "tray"));
}

// clear_table: the cubes go into the bin, the cylinders stay where they were on the table; the bin
// takes the six cubes the test worlds may hold (two rows of three, one after the other)
TEST(WorldScenarioTest, ClearTableMovesTheCubesAndLeavesTheCylinders) {
  const Scenario scenario = LoadScenario(kScenarios + "/clear_table.yaml");
  const World end = ApplyScript(scenario);
  for (const char* cube : {"cub1", "cub2", "cub3"}) {
    EXPECT_TRUE(IsIn(end, cube, "bin")) << cube;
    EXPECT_FALSE(IsOn(end, cube, "table")) << cube;
  }
  for (const char* cyl : {"cyl1", "cyl2"}) {
    EXPECT_TRUE(IsOn(end, cyl, "table")) << cyl;
    EXPECT_LT(
        (end.GetObject(cyl).X_WO.position - scenario.world.GetObject(cyl).X_WO.position).norm(),
        1e-12)
        << cyl;
  }
  World world = scenario.world;
  int k = 0;
  for (const char* cube : {"cub1", "cub2", "cub3"}) {
    for (int copy = 0; copy < 2; ++copy, ++k) {
      const Eigen::Vector3d p(-0.078 + 0.028 * (k % 3), 0.226 + 0.028 * (k / 3), 0.44);
      ASSERT_TRUE(HasSpace(world, "cube", p)) << k;
      Object o = world.GetObject(cube);
      o.name = std::string(cube) + "_in_bin_" + std::to_string(copy);
      o.X_WO = Pose(p);
      world.AddObject(o);
      EXPECT_TRUE(IsIn(world, o.name, "bin")) << o.name;
      EXPECT_LE(p.head<2>().norm(), 0.45);
      EXPECT_GE(p.head<2>().norm(), 0.2);
    }
  }
}

TEST(WorldScenarioTest, IsScenarioFileTellsScenariosFromWorlds) {
  EXPECT_TRUE(IsScenarioFile(kScenarios + "/paper_case.yaml"));
  const std::string world_file =
      (std::filesystem::temp_directory_path() / "rpd_is_scenario_file_world.yaml").string();
  SaveWorldFile(LoadScenario(kScenarios + "/paper_case.yaml").world, world_file);
  EXPECT_FALSE(IsScenarioFile(world_file));
  std::filesystem::remove(world_file);
  EXPECT_THROW(IsScenarioFile(kScenarios + "/nowhere.yaml"), IoError);
}

TEST(WorldScenarioTest, BaseIsValid) { EXPECT_EQ(ErrorOf(kLine), "no error"); }

TEST(WorldScenarioTest, MalformedScenariosGiveLocatedMessages) {
  EXPECT_EQ(ErrorOf("{object: cub3, to_place: shelf9}"),
            "s.yaml:16:14: script[1].object: expected a movable object (one of [cub1, cub2]); got "
            "'cub3'");
  EXPECT_EQ(ErrorOf("{object: tray, to_place: shelf9}"),
            "s.yaml:16:14: script[1].object: expected a movable object (one of [cub1, cub2]); got "
            "'tray'");
  EXPECT_EQ(ErrorOf("{object: cub2, to_place: shelf8}"),
            "s.yaml:16:30: script[1].to_place: expected a compartment or slot name (one of "
            "[shelf9]); got 'shelf8'");
  EXPECT_EQ(ErrorOf("{object: cub2}"),
            "s.yaml:16:5: script[1].to_place: expected a target (to_place or to_position); got "
            "neither");
  EXPECT_EQ(ErrorOf("{object: cub2, to_place: shelf9, to_position: [0, 0, 0]}"),
            "s.yaml:16:51: script[1].to_position: expected either to_place or to_position; got "
            "both");
  EXPECT_EQ(ErrorOf("{object: cub2, to_place: shelf9, role: enabling}"),
            "s.yaml:16:5: script[1].enables: expected the manipulation it enables (role enabling); "
            "got none");
  EXPECT_EQ(ErrorOf("{object: cub2, to_place: shelf9, role: needless, enables: 1}"),
            "s.yaml:16:63: script[1].enables: expected no enables for role needless; got 1");
  EXPECT_EQ(ErrorOf("{object: cub2, to_place: shelf9, role: helpful}"),
            "s.yaml:16:44: script[1].role: expected one of [intended, enabling, needless]; got "
            "'helpful'");
  EXPECT_EQ(ErrorOf("{object: cub2, to_place: shelf9, speed: 2}"),
            "s.yaml:16:38: script[1].speed: unknown key; expected one of [object, to_place, "
            "to_position, to_yaw, role, enables, note]");
  // enables must name a later manipulation
  EXPECT_EQ(ErrorOf("enables: 2}", "enables: 1}"),
            "s.yaml:15:76: script[0].enables: expected the number of a later manipulation (in [2, "
            "2]); got 1");
  EXPECT_EQ(ErrorOf("{object: cub2, keep: [\"on(cub2,tray)\"]}", "{object: cub1, keep: []}"),
            "no error");
  EXPECT_EQ(ErrorOf("{object: cub2, keep: [\"on(cub2,tray)\"]}", "{object: case, keep: []}"),
            "s.yaml:20:16: intention.criteria[0].object: expected an object of the script (one of "
            "[cub1, cub2]); got 'case'");
  EXPECT_EQ(ErrorOf("goal: [\"in(cub2,shelf9)\"]", "goal: []"),
            "s.yaml:18:9: intention.goal: expected at least one goal atom; got none");
  EXPECT_EQ(ErrorOf("occupied_probability: 0.5", "occupied_probability: 1.5"),
            "s.yaml:23:51: variations.compartments[0].occupied_probability: expected a value in "
            "[0, 1]; got 1.5");
  EXPECT_EQ(ErrorOf("occupant_type: cube", "occupant_type: sphere"),
            "s.yaml:23:71: variations.compartments[0].occupant_type: expected a type with a known "
            "shape (one of [cube]); got 'sphere'");
  EXPECT_EQ(ErrorOf("{compartment: shelf9, occupied_probability: 0.5, occupant_type: cube}",
                    "{compartment: shelf9, occupied_probability: 0.5}"),
            "s.yaml:23:7: variations.compartments[0].occupant: expected an occupant or an "
            "occupant_type; got neither");
  EXPECT_EQ(ErrorOf("  criteria:",
                    "  loops: [{manipulations: [1, 3], condition: \"on(?c,tray)\"}]\n  criteria:"),
            "s.yaml:19:27: intention.loops[0].manipulations: expected consecutive numbers; got 3 "
            "after 1");
  EXPECT_EQ(ErrorOf("  criteria:",
                    "  loops: [{manipulations: [2, 3], condition: \"on(?c,tray)\"}]\n  criteria:"),
            "s.yaml:19:27: intention.loops[0].manipulations: expected manipulation numbers in [1, "
            "2]; got 3");
  EXPECT_EQ(
      ErrorOf(
          "  compartments:\n    - {compartment",
          "  grids: [{container: tray, rows: 1, cols: 2}]\n  compartments:\n    - {compartment"),
      "s.yaml:22:23: variations.grids[0].container: expected a container object (one of "
      "[case]); got 'tray'");
  // place meanings (issue 16): next_to and on_top need a manipulation before the object's
  EXPECT_EQ(ErrorOf("  criteria:", "  places: [{object: cub2, meaning: next_to}]\n  criteria:"),
            "no error");
  EXPECT_EQ(ErrorOf("  criteria:", "  places: [{object: cub2, meaning: beside}]\n  criteria:"),
            "s.yaml:19:36: intention.places[0].meaning: expected one of [point, free, on_top, "
            "next_to]; got 'beside'");
  EXPECT_EQ(ErrorOf("  criteria:", "  places: [{object: cub1, meaning: next_to}]\n  criteria:"),
            "s.yaml:19:36: intention.places[0].meaning: expected a manipulation before cub1's "
            "(next_to: relative to the object placed before it); got cub1 manipulated first only");
  // world errors are located under world.
  EXPECT_EQ(ErrorOf("name: cub1,", "name: cub2,"),
            "s.yaml:13:14: world.objects[3].name: expected a unique name; got 'cub2' (already used "
            "by world.objects[2].name)");
  EXPECT_THROW(LoadScenario(kScenarios + "/no_such_scenario.yaml"), IoError);
}

}  // namespace
}  // namespace rpd::world
