#include "framework/world/world_file.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/world/relations.h"
#include "framework/world/scenario.h"

namespace rpd::world {
namespace {

const std::string kPaperCase = std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml";

void ExpectSameWorld(const World& a, const World& b) {
  ASSERT_EQ(a.objects().size(), b.objects().size());
  for (size_t i = 0; i < a.objects().size(); ++i) {
    const Object& x = a.objects()[i];
    const Object& y = b.objects()[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.role, y.role);
    EXPECT_TRUE(x.shape == y.shape) << x.name;
    EXPECT_TRUE(x.X_WO.position.isApprox(y.X_WO.position, 1e-12)) << x.name;
    EXPECT_LT(x.X_WO.rotation.angularDistance(y.X_WO.rotation), 1e-9) << x.name;
    EXPECT_EQ(x.compartments, y.compartments) << x.name;
  }
  EXPECT_EQ(a.declared_types().size(), b.declared_types().size());
  for (const auto& [type, shape] : a.declared_types()) {
    ASSERT_TRUE(b.declared_types().count(type)) << type;
    EXPECT_TRUE(b.declared_types().at(type) == shape) << type;
  }
  const ManipulatorState& m = a.manipulator();
  const ManipulatorState& n = b.manipulator();
  EXPECT_TRUE(m.X_WT.position.isApprox(n.X_WT.position, 1e-12));
  EXPECT_LT(m.X_WT.rotation.angularDistance(n.X_WT.rotation), 1e-9);
  EXPECT_EQ(m.opening, n.opening);
  EXPECT_EQ(m.max_opening, n.max_opening);
  EXPECT_EQ(m.held, n.held);
  EXPECT_EQ(a.known_places(), b.known_places());
  // the symbolic states agree too
  const auto fa = ExtractRelations(a);
  const auto fb = ExtractRelations(b);
  ASSERT_EQ(fa.size(), fb.size());
  for (size_t i = 0; i < fa.size(); ++i)
    EXPECT_TRUE(SameFact(fa[i], fb[i], 1e-9)) << FormatFact(fa[i]);
}

TEST(WorldFileTest, PaperCaseWorldRoundTrips) {
  const World world = LoadScenario(kPaperCase).world;
  const std::string text = SaveWorldString(world);
  const World again = LoadWorldString(text, "round_trip.yaml");
  ExpectSameWorld(world, again);
  EXPECT_EQ(SaveWorldString(again), text);
}

TEST(WorldFileTest, MutatedWorldWithHeldObjectAndSlotsRoundTripsThroughAFile) {
  World world = LoadWorldString(R"(
types:
  cube: {box: [0.02, 0.02, 0.02]}
objects:
  - {name: tray, type: tray, role: support, box: [0.24, 0.30, 0.01], position: [0.22, 0.16, 0.45]}
  - name: pal
    type: pallet
    role: container
    box: [0.12, 0.08, 0.01]
    position: [0.0, 0.3, 0.45]
    yaw: 0.3
    slots: {rows: 2, cols: 3, pitch: [0.04, 0.04], first: [-0.04, -0.02, 0.01], size: [0.035, 0.035, 0.03]}
  - {name: c1, type: cube, box: [0.02, 0.02, 0.02], at: slot2}
  - {name: c2, type: cube, box: [0.02, 0.02, 0.02], position: [0.2, 0.1, 0.46], yaw: 0.5}
  - {name: k1, type: cylinder, cylinder: {radius: 0.01, height: 0.03}, position: [0.25, 0.2, 0.46]}
places: [[0.3, 0.3, 0.46]]
)",
                                "mutated.yaml");
  EXPECT_TRUE(IsIn(world, "c1", "slot2"));
  world.SetToolPose(Pose::ToolDown(Eigen::Vector3d(0.2, 0.1, 0.47), 0.5));
  world.SetOpening(0.02);
  world.Attach("c2");
  world.SetToolPose(Pose::ToolDown(Eigen::Vector3d(0.1, 0.2, 0.52), 0.2));
  world.MoveObject("k1", Pose(Eigen::Vector3d(0.3, 0.25, 0.46)));
  const std::string path =
      (std::filesystem::temp_directory_path() / "rpd_world_file_test.yaml").string();
  SaveWorldFile(world, path);
  const World again = LoadWorldFile(path);
  std::filesystem::remove(path);
  ExpectSameWorld(world, again);
  EXPECT_EQ(again.manipulator().held, "c2");
  EXPECT_TRUE(again.manipulator().X_TO.position.isApprox(world.manipulator().X_TO.position, 1e-12));
}

// a valid world with one line to replace, for the malformed-file cases
const std::string kBase = R"(types:
  cube: {box: [0.02, 0.02, 0.02]}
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
  - LINE
manipulator: {position: [0.2, 0.0, 0.55], opening: 0.08}
)";

std::string WithLine(const std::string& line) {
  std::string text = kBase;
  text.replace(text.find("LINE"), 4, line);
  return text;
}

std::string ErrorOf(const std::string& text) {
  try {
    LoadWorldString(text, "w.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(WorldFileTest, BaseIsValid) {
  const World world =
      LoadWorldString(WithLine("{name: cub2, type: cube, box: [0.02, 0.02, 0.02], at: shelf9}"));
  EXPECT_TRUE(IsIn(world, "cub2", "shelf9"));
}

TEST(WorldFileTest, MalformedFilesGiveLocatedMessages) {
  const std::string cube = "type: cube, box: [0.02, 0.02, 0.02]";
  // structural errors (the core archive)
  EXPECT_EQ(ErrorOf(WithLine("{name: x, " + cube + ", position: [0, 0, 0], colour: red}")),
            "w.yaml:13:73: objects[3].colour: unknown key; expected one of [name, type, role, box, "
            "cylinder, position, at, orientation, yaw, mass, compartments, slots]");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, " + cube + ", position: [0, 0]}")),
            "w.yaml:13:62: objects[3].position: expected 3 numbers; got 2");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, " + cube + ", position: [0, 0, zero]}")),
            "w.yaml:13:69: objects[3].position[2]: expected a number; got 'zero'");
  EXPECT_EQ(ErrorOf(WithLine("{" + cube + ", position: [0, 0, 0]}")),
            "w.yaml:13:5: objects[3].name: required key is missing");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, " + cube + ", position: [0, 0, 0], role: fixture}")),
            "w.yaml:13:79: objects[3].role: expected one of [movable, support, container]; got "
            "'fixture'");
  // semantic errors
  EXPECT_EQ(ErrorOf(WithLine("{name: cub1, " + cube + ", position: [0, 0, 0]}")),
            "w.yaml:13:12: objects[3].name: expected a unique name; got 'cub1' (already used by "
            "objects[2].name)");
  EXPECT_EQ(ErrorOf(WithLine("{name: shelf9, " + cube + ", position: [0, 0, 0]}")),
            "w.yaml:13:12: objects[3].name: expected a unique name; got 'shelf9' (already used by "
            "objects[1].compartments[0].name)");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, " + cube + ", at: shelf11}")),
            "w.yaml:13:56: objects[3].at: expected a compartment or slot name (one of [shelf9]); "
            "got 'shelf11'");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, type: cube, box: [0.02, 0, 0.02], position: [0, 0, 0]}")),
            "w.yaml:13:32: objects[3].box: expected positive sizes; got [0.02, 0, 0.02]");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, type: rod, cylinder: {radius: -0.01, height: 0.04}, "
                             "position: [0, 0, 0]}")),
            "w.yaml:13:45: objects[3].cylinder.radius: expected a positive value; got -0.01");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, " + cube +
                             ", cylinder: {radius: 0.01, height: 0.04}, position: [0, 0, 0]}")),
            "w.yaml:13:62: objects[3].cylinder: expected either box or cylinder; got both");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, type: cube, position: [0, 0, 0]}")),
            "w.yaml:13:5: objects[3].box: expected a shape (box or cylinder); got neither");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, " + cube + ", position: [0, 0, 0], at: shelf9}")),
            "w.yaml:13:77: objects[3].at: expected either position or at; got both");
  EXPECT_EQ(ErrorOf(WithLine("{name: x, " + cube + "}")),
            "w.yaml:13:5: objects[3].position: expected a place (position or at); got neither");
  EXPECT_EQ(
      ErrorOf(WithLine("{name: x, " + cube + ", position: [0, 0, 0], orientation: [1, 1, 0, 0]}")),
      "w.yaml:13:86: objects[3].orientation: expected a unit quaternion [w, x, y, z]; got "
      "[1, 1, 0, 0] (norm 1.4142135623730951)");
  EXPECT_EQ(
      ErrorOf(WithLine("{name: x, " + cube +
                       ", position: [0, 0, 0], compartments: [{name: "
                       "s, floor: [0, 0, 0], size: [0.01, 0.01, 0.01]}]}")),
      "w.yaml:13:87: objects[3].compartments: expected no compartments for role movable; got 1");
  EXPECT_EQ(
      ErrorOf(WithLine("{name: r1, type: rod, cylinder: {radius: 0.01, height: 0.04}, position: "
                       "[0, 0, 0]}\n  - {name: r2, type: rod, cylinder: {radius: 0.01, height: "
                       "0.05}, position: [0.1, 0, 0]}")),
      "w.yaml:14:5: objects[4]: object 'r2': type rod has shape cylinder r 0.01 h 0.04 (from "
      "object 'r1'); got cylinder r 0.01 h 0.05 (declare the type's shape under types: to mix "
      "sizes)");
}

TEST(WorldFileTest, MassIsReadWrittenAndChecked) {
  const World world = LoadWorldString(
      WithLine("{name: slug, type: slug, box: [0.02, 0.02, 0.02], position: [0.1, 0.2, 0.46], "
               "mass: 2.5}"));
  EXPECT_EQ(world.GetObject("slug").mass, 2.5);
  EXPECT_EQ(world.GetObject("cub1").mass, 0.0);  // not given
  const World again = LoadWorldString(SaveWorldString(world), "again.yaml");
  EXPECT_EQ(again.GetObject("slug").mass, 2.5);
  EXPECT_EQ(SaveWorldString(again), SaveWorldString(world));
  EXPECT_EQ(ErrorOf(WithLine("{name: x, type: cube, box: [0.02, 0.02, 0.02], position: [0, 0, 0], "
                             "mass: -1}")),
            "w.yaml:13:79: objects[3].mass: expected a value in [1e-06, 10000]; got -1");
  EXPECT_EQ(ErrorOf(WithLine("{name: t2, type: t2, role: support, box: [0.1, 0.1, 0.01], "
                             "position: [0, 0, 0], mass: 3}")),
            "w.yaml:13:91: objects[3].mass: expected no mass for role support (only movable "
            "objects are carried); got 3");
}

TEST(WorldFileTest, ManipulatorAndTopLevelErrors) {
  std::string text =
      WithLine("{name: cub2, type: cube, box: [0.02, 0.02, 0.02], position: [0.1, 0.2, 0.46]}");
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return ErrorOf(t);
  };
  EXPECT_EQ(replace("opening: 0.08}", "opening: 0.08, held: tray}"),
            "w.yaml:14:64: manipulator.held: expected a movable object (one of [cub1, cub2]); got "
            "'tray'");
  EXPECT_EQ(replace("opening: 0.08}", "opening: 0.1}"),
            "w.yaml:14:52: manipulator.opening: expected a value in [0, 0.08]; got 0.1");
  EXPECT_EQ(
      replace("types:", "typos:"),
      "w.yaml:1:1: typos: unknown key; expected one of [types, objects, manipulator, places]");
  EXPECT_EQ(ErrorOf("types: {}\n"), "w.yaml:1:1: objects: required key is missing");
  EXPECT_EQ(replace("{box: [0.02, 0.02, 0.02]}", "{box: [0.02, 0.02, -1]}"),
            "w.yaml:2:15: types.cube.box: expected positive sizes; got [0.02, 0.02, -1]");
  EXPECT_EQ(replace("size: [0.036, 0.044, 0.02]", "size: [0.036, 0.044, 0]"),
            "w.yaml:11:54: objects[1].compartments[0].size: expected positive sizes; got [0.036, "
            "0.044, 0]");
  EXPECT_THROW(LoadWorldString("objects: [\n", "w.yaml"), ParseError);
  EXPECT_THROW(LoadWorldFile("/nonexistent/w.yaml"), IoError);
}

}  // namespace
}  // namespace rpd::world
