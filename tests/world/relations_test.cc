#include "framework/world/relations.h"

#include <algorithm>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/core/error.h"
#include "framework/world/manipulation.h"
#include "framework/world/scenario.h"
#include "framework/world/world_file.h"

namespace rpd::world {
namespace {

using ::testing::Contains;
using ::testing::ElementsAreArray;
using ::testing::Not;

const std::string kPaperCase = std::string(RPD_SOURCE_DIR) + "/datasets/scenarios/paper_case.yaml";

std::vector<std::string> Texts(const std::vector<Fact>& facts) {
  std::vector<std::string> texts;
  for (const Fact& f : facts) texts.push_back(FormatFact(f));
  return texts;
}

World PaperWorld() { return LoadScenario(kPaperCase).world; }

Eigen::Vector3d Mm(double x, double y, double z) { return Eigen::Vector3d(x, y, z) / 1000.0; }

TEST(WorldRelationsTest, PaperCaseInitialWorldGivesExactlyTheExpectedAtoms) {
  const World world = PaperWorld();
  const std::vector<std::string> expected = {
      "type(tray,tray)",
      "type(case,case)",
      "type(shelf9,shelf)",
      "type(shelf10,shelf)",
      "type(cyl1,cylinder)",
      "position(cyl1,(220 225 460))",
      "on(cyl1,tray)",
      "type(cub1,cube)",
      "position(cub1,(-72 170 530))",
      "in(cub1,shelf10)",
      "type(cub2,cube)",
      "position(cub2,(180 140 460))",
      "on(cub2,tray)",
      "type(cyl2,cylinder)",
      "position(cyl2,(307 65 460))",
      "on(cyl2,tray)",
      // shelf9 is free for either type; shelf10 holds cub1; every object's place is occupied
      "space(cube,(-68 240 530))",
      "space(cylinder,(-68 240 530))",
  };
  EXPECT_THAT(Texts(ExtractRelations(world)), ElementsAreArray(expected));
}

TEST(WorldRelationsTest, ShelfTenHasSpaceForACylinderOnlyAfterCubeOneLeaves) {
  World world = PaperWorld();
  const Eigen::Vector3d shelf9 = world.GetCompartment("shelf9").PlacePose().position;
  const Eigen::Vector3d shelf10 = world.GetCompartment("shelf10").PlacePose().position;
  EXPECT_TRUE(shelf9.isApprox(Mm(-68, 240, 530)));
  EXPECT_TRUE(shelf10.isApprox(Mm(-70, 180, 530)));
  EXPECT_TRUE(HasSpace(world, "cylinder", shelf9));
  EXPECT_FALSE(HasSpace(world, "cylinder", shelf10));
  EXPECT_FALSE(HasSpace(world, "cube", shelf10));
  // ignoring cub1 is what "after moving it out" means
  const std::vector<std::string> ignore = {"cub1"};
  EXPECT_TRUE(HasSpace(world, "cylinder", shelf10, {}, ignore));

  world.MoveObject("cub1", Pose(Mm(225, 205, 460)));
  EXPECT_TRUE(HasSpace(world, "cylinder", shelf10));
  const auto texts = Texts(ExtractRelations(world));
  EXPECT_THAT(texts, Contains("space(cylinder,(-70 180 530))"));
  EXPECT_THAT(texts, Contains("space(cube,(-72 170 530))"));  // the place cub1 left
  EXPECT_THAT(texts, Contains("on(cub1,tray)"));
  EXPECT_THAT(texts, Not(Contains("in(cub1,shelf10)")));
}

TEST(WorldRelationsTest, CubeOneTrayTargetIsFreeAndApartFromCylinderOnesStart) {
  const World world = PaperWorld();
  // the decision that reproduces seed Figure 13 (datasets/scenarios/paper_case.yaml)
  EXPECT_TRUE(HasSpace(world, "cube", Mm(225, 205, 460)));
  EXPECT_FALSE(
      SpaceRegionsOverlap(world, "cylinder", Mm(220, 225, 460), "cube", Mm(225, 205, 460)));
  // the freed place of cub1 makes room for a cylinder at shelf10's place
  EXPECT_TRUE(SpaceRegionsOverlap(world, "cube", Mm(-72, 170, 530), "cylinder", Mm(-70, 180, 530)));
  EXPECT_TRUE(SpaceRegionsOverlap(world, "cylinder", Mm(-70, 180, 530), "cube", Mm(-72, 170, 530)));
  EXPECT_FALSE(SpaceRegionsOverlap(world, "cube", Mm(-68, 240, 530), "cube", Mm(-70, 180, 530)));
  EXPECT_THROW(SpaceRegionsOverlap(world, "sphere", Mm(0, 0, 0), "cube", Mm(0, 0, 0)), DataError);
}

TEST(WorldRelationsTest, GripSequenceGivesEnclosedHoldsAndRemovesOn) {
  World world = PaperWorld();
  const auto cyl1 = world.GetObject("cyl1").X_WO.position;
  // approach with open jaws: the tool between the jaws at half the cylinder's height
  world.SetToolPose(Pose::ToolDown(cyl1 + Eigen::Vector3d(0.002, -0.002, 0.02)));
  EXPECT_EQ(FindObjectAtTool(world), "cyl1");
  EXPECT_THAT(Texts(ExtractRelations(world)), Contains("enclosed(cyl1,manipulator)"));
  // grip
  world.SetOpening(0.018);
  world.Attach("cyl1");
  auto texts = Texts(ExtractRelations(world));
  EXPECT_THAT(texts, Contains("enclosed(cyl1,manipulator)"));
  EXPECT_THAT(texts, Contains("holds(manipulator,cyl1)"));
  EXPECT_THAT(texts, Contains("on(cyl1,tray)"));  // still resting until it is lifted
  // depart: lifted off the tray; its old place is free
  world.SetToolPose(Pose::ToolDown(cyl1 + Eigen::Vector3d(0.002, -0.002, 0.08)));
  texts = Texts(ExtractRelations(world));
  EXPECT_THAT(texts, Not(Contains("on(cyl1,tray)")));
  EXPECT_THAT(texts, Contains("holds(manipulator,cyl1)"));
  EXPECT_THAT(texts, Contains("space(cylinder,(220 225 460))"));
  EXPECT_THAT(texts, Contains("space(cube,(220 225 460))"));
  EXPECT_NEAR(world.GetObject("cyl1").X_WO.position.z(), 0.52, 1e-12);
  // ungrip elsewhere and depart: nothing enclosed or held
  world.SetToolPose(Pose::ToolDown(Mm(-66, 238, 550)));
  world.SetOpening(0.08);
  EXPECT_EQ(world.Detach(), "cyl1");
  ASSERT_TRUE(DropObject(world, "cyl1"));
  texts = Texts(ExtractRelations(world));
  EXPECT_THAT(texts, Contains("in(cyl1,shelf9)"));
  EXPECT_THAT(texts, Contains("position(cyl1,(-68 240 530))"));
  EXPECT_THAT(texts, Contains("enclosed(cyl1,manipulator)"));
  world.SetToolPose(Pose::ToolDown(Mm(-68, 240, 620)));
  texts = Texts(ExtractRelations(world));
  EXPECT_THAT(texts, Not(Contains("enclosed(cyl1,manipulator)")));
}

TEST(WorldRelationsTest, JawsNarrowerThanTheObjectEncloseNothing) {
  World world = PaperWorld();
  const auto cub2 = world.GetObject("cub2").X_WO.position;
  world.SetToolPose(Pose::ToolDown(cub2 + Eigen::Vector3d(0, 0, 0.01)));
  world.SetOpening(0.015);  // the cube is 20 mm wide
  EXPECT_FALSE(IsEnclosed(world, "cub2"));
  world.SetOpening(0.021);
  EXPECT_TRUE(IsEnclosed(world, "cub2"));
  // off-centre across the pads
  world.SetToolPose(Pose::ToolDown(cub2 + Eigen::Vector3d(0.015, 0, 0.01)));
  EXPECT_FALSE(IsEnclosed(world, "cub2"));
  // along the jaw axis the jaws must still reach past the cube
  world.SetOpening(0.08);
  world.SetToolPose(Pose::ToolDown(cub2 + Eigen::Vector3d(0, 0.025, 0.01)));
  EXPECT_TRUE(IsEnclosed(world, "cub2"));
  world.SetToolPose(Pose::ToolDown(cub2 + Eigen::Vector3d(0, 0.035, 0.01)));
  EXPECT_FALSE(IsEnclosed(world, "cub2"));
  // above the cube's top
  world.SetToolPose(Pose::ToolDown(cub2 + Eigen::Vector3d(0, 0, 0.03)));
  EXPECT_FALSE(IsEnclosed(world, "cub2"));
  EXPECT_EQ(FindObjectAtTool(world), std::nullopt);
}

TEST(WorldRelationsTest, FindObjectAtToolFallsBackToTheNearestWithinTolerance) {
  World world = PaperWorld();
  const auto cub2 = world.GetObject("cub2").X_WO.position;
  world.SetOpening(0.0);  // closed: nothing is enclosed
  world.SetToolPose(Pose::ToolDown(cub2 + Eigen::Vector3d(0.012, 0.0, 0.01)));
  EXPECT_EQ(FindObjectAtTool(world), "cub2");
  world.SetToolPose(Pose::ToolDown(cub2 + Eigen::Vector3d(0.025, 0.0, 0.01)));
  EXPECT_EQ(FindObjectAtTool(world), std::nullopt);
}

TEST(WorldRelationsTest, StackedCubesAreOnEachOtherNotOnTheTray) {
  World world = PaperWorld();
  const auto cub2 = world.GetObject("cub2").X_WO.position;
  auto place = FindRestingPlace(world, "cub1", Pose(cub2 + Eigen::Vector3d(0.004, 0.003, 0.05)));
  ASSERT_TRUE(place);
  EXPECT_EQ(place->support, "cub2");
  EXPECT_FALSE(place->in_compartment);
  EXPECT_NEAR(place->X_WO.position.z(), 0.48, 1e-12);
  world.MoveObject("cub1", place->X_WO);
  EXPECT_TRUE(IsOn(world, "cub1", "cub2"));
  EXPECT_FALSE(IsOn(world, "cub1", "tray"));
  EXPECT_TRUE(IsOn(world, "cub2", "tray"));
  EXPECT_FALSE(IsOn(world, "cub2", "cub1"));
  // a cube may not stand where cub1 now is, but the room above the stack is free
  EXPECT_FALSE(HasSpace(world, "cube", place->X_WO.position));
  EXPECT_TRUE(HasSpace(world, "cube", place->X_WO.position + Eigen::Vector3d(0, 0, 0.02)));
}

TEST(WorldRelationsTest, RestingPlaceInCompartmentOnTrayOrNowhere) {
  const World world = PaperWorld();
  auto place = FindRestingPlace(world, "cyl2", Pose(Mm(-68, 240, 560)));
  ASSERT_TRUE(place);
  EXPECT_EQ(place->support, "shelf9");
  EXPECT_TRUE(place->in_compartment);
  EXPECT_NEAR(place->X_WO.position.z(), 0.53, 1e-12);
  // above shelf10 the cylinder lands on cub1
  place = FindRestingPlace(world, "cyl2", Pose(Mm(-70, 180, 560)));
  ASSERT_TRUE(place);
  EXPECT_EQ(place->support, "cub1");
  EXPECT_NEAR(place->X_WO.position.z(), 0.55, 1e-12);
  place = FindRestingPlace(world, "cyl2", Pose(Mm(150, 100, 500)));
  ASSERT_TRUE(place);
  EXPECT_EQ(place->support, "tray");
  EXPECT_NEAR(place->X_WO.position.z(), 0.46, 1e-12);
  // straddling the case's wall between the shelves: on the case's top
  place = FindRestingPlace(world, "cyl2", Pose(Mm(-70, 208, 560)));
  ASSERT_TRUE(place);
  EXPECT_EQ(place->support, "case");
  EXPECT_NEAR(place->X_WO.position.z(), 0.55, 1e-12);
  EXPECT_FALSE(FindRestingPlace(world, "cyl2", Pose(Mm(400, -300, 500))));
  EXPECT_THROW(FindRestingPlace(world, "tray", Pose(Mm(0, 0, 0))), DataError);
}

// The boxes a simulator gets for the fixed objects: each box's top face is where FindSupportBelow
// (the world model's own drop) lands a part released above the box's centre.
TEST(WorldRelationsTest, FixedSurfacesAreTheFixedObjectsAndTheCompartmentFloors) {
  const World world = PaperWorld();
  const std::vector<SurfaceBox> surfaces = FixedSurfaces(world);
  std::vector<std::string> names;
  for (const SurfaceBox& s : surfaces) names.push_back(s.name);
  EXPECT_THAT(names, ElementsAreArray({"tray", "case", "shelf9", "shelf10"}));
  EXPECT_TRUE(surfaces[0].size.isApprox(Eigen::Vector3d(0.24, 0.30, 0.01)));
  EXPECT_NEAR(surfaces[0].X_WC.position.z(), 0.455, 1e-12);
  EXPECT_NEAR(surfaces[2].size.z(), kFloorSlabThickness, 1e-15);
  const Shape part = *world.TypeShape("cylinder");
  for (const SurfaceBox& s : surfaces) {
    const double top = s.X_WC.position.z() + 0.5 * s.size.z();
    const Eigen::Vector3d above(s.X_WC.position.x(), s.X_WC.position.y(), top + 0.01);
    // cub1 sits in shelf10: a part released there lands on it, not on the floor
    if (s.name == "shelf10") continue;
    const auto place = FindSupportBelow(world, part, Pose(above));
    ASSERT_TRUE(place) << s.name;
    EXPECT_EQ(place->support, s.name);
    EXPECT_NEAR(place->X_WO.position.z(), top, 1e-12) << s.name;
  }
}

TEST(WorldRelationsTest, CaseWallsAndTraySlabAreObstacles) {
  const World world = PaperWorld();
  // a cylinder across the wall between shelf9 and shelf10
  EXPECT_FALSE(HasSpace(world, "cylinder", Mm(-70, 208, 530)));
  // sunk into the tray
  EXPECT_FALSE(HasSpace(world, "cube", Mm(150, 100, 455)));
  EXPECT_TRUE(HasSpace(world, "cube", Mm(150, 100, 460)));
  // in shelf9 but below its floor
  EXPECT_FALSE(HasSpace(world, "cube", Mm(-68, 240, 525)));
  EXPECT_THROW(HasSpace(world, "sphere", Mm(150, 100, 460)), DataError);
}

TEST(WorldRelationsTest, PalletSlotsAreContainersOnTopOfTheSlab) {
  World world;
  Object pallet;
  pallet.name = "pal";
  pallet.type = "pallet";
  pallet.role = ObjectRole::kContainer;
  pallet.shape = Shape::Box(0.12, 0.08, 0.01);
  pallet.X_WO = Pose(Eigen::Vector3d(0.0, 0.3, 0.45));
  SlotGrid grid;
  grid.rows = 2;
  grid.cols = 3;
  grid.pitch = Eigen::Vector2d(0.04, 0.04);
  grid.first_C = Eigen::Vector3d(-0.04, -0.02, 0.01);
  grid.size = Eigen::Vector3d(0.035, 0.035, 0.03);
  pallet.compartments = MakeSlotGrid(grid);
  world.AddObject(pallet);
  ASSERT_EQ(world.Compartments().size(), 6u);
  EXPECT_EQ(world.Compartments()[5].compartment->name, "slot6");
  EXPECT_TRUE(world.GetCompartment("slot6").PlacePose().position.isApprox(
      Eigen::Vector3d(0.04, 0.32, 0.46)));
  Object cube;
  cube.name = "c1";
  cube.type = "cube";
  cube.shape = Shape::Box(0.02, 0.02, 0.02);
  cube.X_WO = world.GetCompartment("slot5").PlacePose();
  world.AddObject(cube);
  EXPECT_TRUE(IsIn(world, "c1", "slot5"));
  EXPECT_FALSE(IsIn(world, "c1", "slot4"));
  EXPECT_TRUE(IsOn(world, "c1", "pal"));
  EXPECT_FALSE(HasSpace(world, "cube", world.GetCompartment("slot5").PlacePose().position));
  EXPECT_TRUE(HasSpace(world, "cube", world.GetCompartment("slot4").PlacePose().position));
  auto place = FindRestingPlace(world, "c1", Pose(Eigen::Vector3d(-0.04, 0.28, 0.5)));
  ASSERT_TRUE(place);
  EXPECT_EQ(place->support, "slot1");
  EXPECT_TRUE(place->in_compartment);
}

TEST(WorldRelationsTest, ExtraPlacesAndKnownPlacesAreCandidates) {
  World world = PaperWorld();
  RelationOptions options;
  options.extra_places = {Mm(225, 205, 460), Mm(225, 205, 460.5)};
  const auto places = CandidatePlaces(world, options);
  EXPECT_EQ(places.size(), 7u);  // 4 objects, 2 shelves, 1 extra (the second is a duplicate)
  const auto texts = Texts(ExtractRelations(world, options));
  EXPECT_THAT(texts, Contains("space(cube,(225 205 460))"));
  EXPECT_THAT(texts, Contains("space(cylinder,(225 205 460))"));
  world.AddKnownPlace(Mm(250, 250, 460));
  EXPECT_THAT(Texts(ExtractRelations(world)), Contains("space(cube,(250 250 460))"));
}

TEST(WorldRelationsTest, MutationsRejectMisuse) {
  World world = PaperWorld();
  EXPECT_THROW(world.MoveObject("tray", Pose()), DataError);
  EXPECT_THROW(world.MoveObject("nothing", Pose()), DataError);
  EXPECT_THROW(world.Attach("case"), DataError);
  EXPECT_THROW(world.Detach(), DataError);
  world.Attach("cub2");
  EXPECT_THROW(world.Attach("cyl1"), DataError);
  EXPECT_THROW(world.MoveObject("cub2", Pose()), DataError);
  EXPECT_THROW(DropObject(world, "cub2"), DataError);
  EXPECT_THROW(world.SetOpening(0.09), DataError);
  EXPECT_THROW(world.SetOpening(-0.01), DataError);
  try {
    world.Attach("cyl1");
  } catch (const DataError& e) {
    EXPECT_STREQ(e.what(), "cannot grip 'cyl1': the manipulator already holds 'cub2'");
  }
}

}  // namespace
}  // namespace rpd::world
