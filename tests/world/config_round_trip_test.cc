// Full YAML round trips of the world-file and scenario config structs: every field set to a
// non-default value. (scenario_test.cc and world_file_test.cc round-trip the dataset files and
// saved worlds; those leave fields such as orientation, mass, held, places, a slot grid's prefix
// at their defaults, and no test there checks that every field is exercised.)
//
// Where a struct takes exactly one of two alternatives (box or cylinder, position or at, ...), the
// value sets one and the defaults it is compared against set the other, so that both count as
// exercised; each alternative is read back in one of the cases.

#include <string>

#include <gtest/gtest.h>

#include "framework/core/distribution.h"
#include "framework/core/yaml_archive.h"
#include "framework/world/scenario.h"
#include "framework/world/world_file.h"
#include "tests/core/config_round_trip.h"

namespace rpd::world {
namespace {

using core::Distribution;

CylinderConfig Cylinder(double radius, double height) {
  CylinderConfig c;
  c.radius = radius;
  c.height = height;
  return c;
}

CompartmentConfig NonDefaultCompartment() {
  CompartmentConfig c;
  c.name = "shelf9";
  c.type = "shelf";
  c.floor = Eigen::Vector3d(0.0, -0.035, 0.01);
  c.size = Eigen::Vector3d(0.036, 0.044, 0.02);
  c.place = Eigen::Vector3d(0.001, -0.034, 0.011);
  return c;
}

SlotGridConfig NonDefaultSlots() {
  SlotGridConfig s;
  s.rows = 3;
  s.cols = 4;
  s.pitch = Eigen::Vector2d(0.03, 0.035);
  s.first = Eigen::Vector3d(-0.045, -0.0525, 0.01);
  s.size = Eigen::Vector3d(0.025, 0.025, 0.015);
  s.prefix = "cell";
  s.type = "pocket";
  return s;
}

ManipulatorConfig NonDefaultManipulator() {
  ManipulatorConfig m;
  m.position = Eigen::Vector3d(0.1, -0.05, 0.5);
  m.orientation = Eigen::Vector4d(0.0, 1.0, 0.0, 0.0);
  m.opening = 0.02;
  m.max_opening = 0.09;
  m.held = "cub1";
  return m;
}

// a container with box, position, orientation, compartments and a slot grid
ObjectConfig NonDefaultContainer() {
  ObjectConfig o;
  o.name = "case";
  o.type = "case";
  o.role = "container";
  o.box = Eigen::Vector3d(0.05, 0.13, 0.03);
  o.position = Eigen::Vector3d(-0.07, 0.21, 0.52);
  o.orientation = Eigen::Vector4d(0.5, 0.5, 0.5, 0.5);
  o.mass = 0.75;
  o.compartments = {NonDefaultCompartment()};
  o.slots = NonDefaultSlots();
  return o;
}

// the other alternatives: cylinder, at, yaw
ObjectConfig NonDefaultCylinderAtCompartment() {
  ObjectConfig o;
  o.name = "cyl1";
  o.type = "cylinder";
  o.role = "support";
  o.cylinder = Cylinder(0.01, 0.04);
  o.at = "shelf9";
  o.yaw = 0.25;
  o.mass = 0.02;
  return o;
}

TEST(WorldConfigRoundTripTest, CylinderConfig) {
  const auto back =
      core::LoadYamlString<CylinderConfig>(test::ExpectFullRoundTrip(Cylinder(0.0125, 0.04)));
  EXPECT_EQ(back.radius, 0.0125);
  EXPECT_EQ(back.height, 0.04);
}

TEST(WorldConfigRoundTripTest, ShapeConfigBoxAndCylinder) {
  ShapeConfig box;
  box.box = Eigen::Vector3d(0.02, 0.03, 0.04);
  ShapeConfig cylinder;
  cylinder.cylinder = Cylinder(0.01, 0.05);
  // each is compared against defaults holding the other alternative
  const auto b = core::LoadYamlString<ShapeConfig>(test::ExpectFullRoundTrip(box, cylinder));
  ASSERT_TRUE(b.box.has_value());
  EXPECT_EQ(*b.box, *box.box);
  EXPECT_FALSE(b.cylinder.has_value());
  const auto c = core::LoadYamlString<ShapeConfig>(test::ExpectFullRoundTrip(cylinder, box));
  EXPECT_FALSE(c.box.has_value());
  ASSERT_TRUE(c.cylinder.has_value());
  EXPECT_EQ(c.cylinder->radius, 0.01);
  EXPECT_EQ(c.cylinder->height, 0.05);
}

TEST(WorldConfigRoundTripTest, CompartmentAndSlotGridConfig) {
  const CompartmentConfig compartment = NonDefaultCompartment();
  const auto c = core::LoadYamlString<CompartmentConfig>(test::ExpectFullRoundTrip(compartment));
  EXPECT_EQ(c.name, "shelf9");
  EXPECT_EQ(c.type, "shelf");
  EXPECT_EQ(c.floor, compartment.floor);
  EXPECT_EQ(c.size, compartment.size);
  ASSERT_TRUE(c.place.has_value());
  EXPECT_EQ(*c.place, *compartment.place);

  const SlotGridConfig slots = NonDefaultSlots();
  const auto s = core::LoadYamlString<SlotGridConfig>(test::ExpectFullRoundTrip(slots));
  EXPECT_EQ(s.rows, 3);
  EXPECT_EQ(s.cols, 4);
  EXPECT_EQ(s.pitch, slots.pitch);
  EXPECT_EQ(s.first, slots.first);
  EXPECT_EQ(s.size, slots.size);
  EXPECT_EQ(s.prefix, "cell");
  EXPECT_EQ(s.type, "pocket");
}

TEST(WorldConfigRoundTripTest, ObjectConfigWithEitherAlternative) {
  const ObjectConfig container = NonDefaultContainer();
  const ObjectConfig cylinder = NonDefaultCylinderAtCompartment();
  ObjectConfig container_defaults = cylinder;  // holds the alternatives the container leaves out
  container_defaults.name.clear();
  container_defaults.type.clear();
  container_defaults.role = "movable";
  container_defaults.mass.reset();
  const auto a =
      core::LoadYamlString<ObjectConfig>(test::ExpectFullRoundTrip(container, container_defaults));
  EXPECT_EQ(a.role, "container");
  EXPECT_EQ(*a.orientation, *container.orientation);
  EXPECT_EQ(*a.mass, 0.75);
  ASSERT_EQ(a.compartments.size(), 1u);
  EXPECT_EQ(a.compartments[0].type, "shelf");
  ASSERT_TRUE(a.slots.has_value());
  EXPECT_EQ(a.slots->prefix, "cell");

  ObjectConfig cylinder_defaults = container;
  cylinder_defaults.name.clear();
  cylinder_defaults.type.clear();
  cylinder_defaults.role = "movable";
  cylinder_defaults.mass.reset();
  const auto b =
      core::LoadYamlString<ObjectConfig>(test::ExpectFullRoundTrip(cylinder, cylinder_defaults));
  EXPECT_EQ(b.role, "support");
  EXPECT_FALSE(b.box.has_value());
  EXPECT_EQ(b.cylinder->radius, 0.01);
  EXPECT_EQ(*b.at, "shelf9");
  EXPECT_EQ(*b.yaw, 0.25);
  EXPECT_FALSE(b.slots.has_value());
}

TEST(WorldConfigRoundTripTest, ManipulatorConfigWithOrientationOrYaw) {
  const ManipulatorConfig m = NonDefaultManipulator();
  ManipulatorConfig with_yaw = m;
  with_yaw.orientation.reset();
  with_yaw.yaw = -1.5;
  ManipulatorConfig orientation_defaults;
  orientation_defaults.yaw = 0.5;
  const auto a =
      core::LoadYamlString<ManipulatorConfig>(test::ExpectFullRoundTrip(m, orientation_defaults));
  EXPECT_EQ(a.position, m.position);
  EXPECT_EQ(*a.orientation, *m.orientation);
  EXPECT_EQ(a.opening, 0.02);
  EXPECT_EQ(a.max_opening, 0.09);
  EXPECT_EQ(*a.held, "cub1");
  ManipulatorConfig yaw_defaults;
  yaw_defaults.orientation = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0);
  const auto b =
      core::LoadYamlString<ManipulatorConfig>(test::ExpectFullRoundTrip(with_yaw, yaw_defaults));
  EXPECT_FALSE(b.orientation.has_value());
  EXPECT_EQ(*b.yaw, -1.5);
}

WorldConfig NonDefaultWorld() {
  WorldConfig w;
  ShapeConfig cube;
  cube.box = Eigen::Vector3d(0.02, 0.02, 0.02);
  ShapeConfig rod;
  rod.cylinder = Cylinder(0.005, 0.06);
  w.types = {{"cube", cube}, {"rod", rod}};
  w.objects = {NonDefaultContainer(), NonDefaultCylinderAtCompartment()};
  w.manipulator = NonDefaultManipulator();
  w.places = {Eigen::Vector3d(0.225, 0.205, 0.46), Eigen::Vector3d(0.1, 0.0, 1.0 / 3.0)};
  return w;
}

TEST(WorldConfigRoundTripTest, WorldConfig) {
  const WorldConfig w = NonDefaultWorld();
  WorldConfig defaults;  // the manipulator's yaw: the alternative to its orientation
  defaults.manipulator = ManipulatorConfig();
  defaults.manipulator->yaw = 0.5;
  const auto back = core::LoadYamlString<WorldConfig>(test::ExpectFullRoundTrip(w, defaults));
  ASSERT_EQ(back.types.size(), 2u);
  EXPECT_TRUE(back.types.at("rod").cylinder.has_value());
  ASSERT_EQ(back.objects.size(), 2u);
  EXPECT_EQ(back.objects[1].name, "cyl1");
  ASSERT_TRUE(back.manipulator.has_value());
  EXPECT_EQ(*back.manipulator->held, "cub1");
  EXPECT_EQ(back.places, w.places);
}

ManipulationConfig NonDefaultManipulation() {
  ManipulationConfig m;
  m.object = "cub1";
  m.to_position = Eigen::Vector3d(0.22, 0.16, 0.46);
  m.to_yaw = 0.5;
  m.role = "enabling";  // needs enables
  m.enables = 2;
  m.note = "clears shelf10: for cyl1";
  return m;
}

CriterionConfig NonDefaultCriterion() {
  CriterionConfig c;
  c.object = "cyl1";
  c.keep = {"on(cyl1,tray)", "type(cyl1,cylinder)"};
  c.variables = {"cyl1", "(220 225 460)"};
  return c;
}

LoopConfig NonDefaultLoop() {
  LoopConfig l;
  l.manipulations = {2, 3, 4};
  l.kind = "while";
  l.condition = "on(?x,tray)";
  l.over = "the cubes on the tray";
  return l;
}

IntentionConfig NonDefaultIntention() {
  IntentionConfig i;
  i.goal = {"position(cyl1,(-68 240 530))", "in(cyl1,shelf9)"};
  i.criteria = {NonDefaultCriterion()};
  i.loops = {NonDefaultLoop()};
  i.goal_variables = {"cyl1"};
  i.places = {PlaceConfig{"cub1", "free"}};
  return i;
}

RegionConfig NonDefaultRegion() {
  RegionConfig r;
  r.x = Distribution::Uniform(0.15, 0.3);
  r.y = Distribution::TruncatedGaussian(0.2, 0.02, 0.1, 0.3);
  r.z = Distribution::Constant(0.46);
  return r;
}

VariationsConfig NonDefaultVariations() {
  VariationsConfig v;
  PlacementVariation p;
  p.object = "cub1";
  p.x = Distribution::Uniform(0.1, 0.2);
  p.y = Distribution::Gaussian(0.2, 0.01);
  p.z = Distribution::Constant(0.47);
  p.yaw = Distribution::Uniform(-0.5, 0.5);
  v.placements = {p};
  CompartmentVariation c;
  c.compartment = "shelf9";
  c.occupied_probability = 0.25;
  c.occupant = "cub2";
  c.occupant_type = "cube";
  c.free_region = NonDefaultRegion();
  v.compartments = {c};
  DistractorVariation d;
  d.type = "cube";
  d.count = Distribution::Uniform(0.0, 3.0);
  d.region = NonDefaultRegion();
  d.name_prefix = "clutter";
  v.distractors = {d};
  CountVariation n;
  n.template_object = "cub1";
  n.count = Distribution::Uniform(2.0, 5.0);
  n.region = NonDefaultRegion();
  n.name_prefix = "block";
  v.counts = {n};
  GridVariation g;
  g.container = "pallet";
  g.rows = Distribution::Uniform(2.0, 4.0);
  g.cols = Distribution::Constant(3.0);
  g.min_slots = 4;
  g.max_slots = 12;
  v.grids = {g};
  return v;
}

TEST(WorldConfigRoundTripTest, ScriptAndIntentionStructs) {
  const ManipulationConfig m = NonDefaultManipulation();
  ManipulationConfig position_defaults;
  position_defaults.to_place = "shelf10";  // the alternative to to_position
  const auto a =
      core::LoadYamlString<ManipulationConfig>(test::ExpectFullRoundTrip(m, position_defaults));
  EXPECT_EQ(a.object, "cub1");
  EXPECT_FALSE(a.to_place.has_value());
  EXPECT_EQ(*a.to_position, *m.to_position);
  EXPECT_EQ(*a.to_yaw, 0.5);
  EXPECT_EQ(a.role, "enabling");
  EXPECT_EQ(*a.enables, 2);
  EXPECT_EQ(a.note, m.note);
  ManipulationConfig to_place = m;
  to_place.to_position.reset();
  to_place.to_place = "shelf9";
  ManipulationConfig place_defaults;
  place_defaults.to_position = Eigen::Vector3d(0.0, 0.0, 0.5);
  const auto b =
      core::LoadYamlString<ManipulationConfig>(test::ExpectFullRoundTrip(to_place, place_defaults));
  EXPECT_EQ(*b.to_place, "shelf9");
  EXPECT_FALSE(b.to_position.has_value());

  const auto c =
      core::LoadYamlString<CriterionConfig>(test::ExpectFullRoundTrip(NonDefaultCriterion()));
  EXPECT_EQ(c.keep, NonDefaultCriterion().keep);
  EXPECT_EQ(c.variables, NonDefaultCriterion().variables);

  const auto l = core::LoadYamlString<LoopConfig>(test::ExpectFullRoundTrip(NonDefaultLoop()));
  EXPECT_EQ(l.manipulations, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(l.kind, "while");
  EXPECT_EQ(l.over, "the cubes on the tray");

  const auto i =
      core::LoadYamlString<IntentionConfig>(test::ExpectFullRoundTrip(NonDefaultIntention()));
  EXPECT_EQ(i.goal, NonDefaultIntention().goal);
  EXPECT_EQ(i.goal_variables, (std::vector<std::string>{"cyl1"}));
  ASSERT_EQ(i.places.size(), 1u);
  EXPECT_EQ(i.places[0].meaning, "free");
  ASSERT_EQ(i.loops.size(), 1u);
  EXPECT_EQ(i.loops[0].condition, "on(?x,tray)");
}

TEST(WorldConfigRoundTripTest, VariationStructs) {
  const auto r = core::LoadYamlString<RegionConfig>(test::ExpectFullRoundTrip(NonDefaultRegion()));
  EXPECT_EQ(r.x, NonDefaultRegion().x);
  EXPECT_EQ(r.y, NonDefaultRegion().y);
  EXPECT_EQ(r.z, NonDefaultRegion().z);

  const VariationsConfig v = NonDefaultVariations();
  const auto p =
      core::LoadYamlString<PlacementVariation>(test::ExpectFullRoundTrip(v.placements[0]));
  EXPECT_EQ(p.y, v.placements[0].y);
  ASSERT_TRUE(p.z.has_value());
  EXPECT_EQ(*p.z, *v.placements[0].z);
  EXPECT_EQ(p.yaw, v.placements[0].yaw);
  const auto c =
      core::LoadYamlString<CompartmentVariation>(test::ExpectFullRoundTrip(v.compartments[0]));
  EXPECT_EQ(c.occupied_probability, 0.25);
  EXPECT_EQ(*c.occupant, "cub2");
  EXPECT_EQ(*c.occupant_type, "cube");
  ASSERT_TRUE(c.free_region.has_value());
  EXPECT_EQ(c.free_region->y, NonDefaultRegion().y);
  const auto d =
      core::LoadYamlString<DistractorVariation>(test::ExpectFullRoundTrip(v.distractors[0]));
  EXPECT_EQ(d.count, v.distractors[0].count);
  EXPECT_EQ(d.name_prefix, "clutter");
  const auto n = core::LoadYamlString<CountVariation>(test::ExpectFullRoundTrip(v.counts[0]));
  EXPECT_EQ(n.template_object, "cub1");
  EXPECT_EQ(n.name_prefix, "block");
  const auto g = core::LoadYamlString<GridVariation>(test::ExpectFullRoundTrip(v.grids[0]));
  EXPECT_EQ(g.rows, v.grids[0].rows);
  EXPECT_EQ(g.min_slots, 4);
  EXPECT_EQ(g.max_slots, 12);
  const auto all = core::LoadYamlString<VariationsConfig>(test::ExpectFullRoundTrip(v));
  EXPECT_EQ(all.grids.size(), 1u);
  EXPECT_EQ(all.counts[0].count, v.counts[0].count);
}

TEST(WorldConfigRoundTripTest, ScenarioConfig) {
  ScenarioConfig s;
  s.name = "round_trip";
  s.description = "every field: set, written, read, written again";
  s.world = NonDefaultWorld();
  ManipulationConfig second = NonDefaultManipulation();
  second.object = "cyl1";
  second.role = "intended";
  second.enables.reset();
  second.to_yaw.reset();
  s.script = {NonDefaultManipulation(), second};
  s.intention = NonDefaultIntention();
  s.variations = NonDefaultVariations();
  ScenarioConfig defaults;  // the manipulator's yaw: the alternative to its orientation
  defaults.world.manipulator = ManipulatorConfig();
  defaults.world.manipulator->yaw = 0.5;
  const auto back = core::LoadYamlString<ScenarioConfig>(test::ExpectFullRoundTrip(s, defaults));
  EXPECT_EQ(back.name, "round_trip");
  EXPECT_EQ(back.description, s.description);
  EXPECT_EQ(back.world.places, s.world.places);
  ASSERT_EQ(back.script.size(), 2u);
  EXPECT_FALSE(back.script[1].enables.has_value());
  EXPECT_EQ(back.intention.goal, s.intention.goal);
  EXPECT_EQ(*back.variations.compartments[0].occupant, "cub2");
}

}  // namespace
}  // namespace rpd::world
