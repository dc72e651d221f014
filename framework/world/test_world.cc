#include "framework/world/test_world.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::world {
namespace {

int RoundCount(double x) { return std::max(0, static_cast<int>(std::lround(x))); }

Eigen::Quaterniond OrientationOf(const ObjectConfig& oc) {
  if (oc.orientation) {
    const Eigen::Vector4d& q = *oc.orientation;
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  }
  if (oc.yaw) return Eigen::Quaterniond(Eigen::AngleAxisd(*oc.yaw, Eigen::Vector3d::UnitZ()));
  return Eigen::Quaterniond::Identity();
}

Object MovableFrom(const ObjectConfig& oc) {
  Object o;
  o.name = oc.name;
  o.type = oc.type;
  o.role = ObjectRole::kMovable;
  o.shape =
      oc.box ? Shape::Box(*oc.box) : Shape::Cylinder(oc.cylinder->radius, oc.cylinder->height);
  return o;
}

void ResizeGrid(WorldConfig& cfg, const GridVariation& g, core::RandomGenerator& rng,
                int max_draws) {
  ObjectConfig* oc = nullptr;
  for (ObjectConfig& c : cfg.objects) {
    if (c.name == g.container) oc = &c;
  }
  if (oc == nullptr || !oc->slots) {
    throw DataError(fmt::format("variations.grids: container '{}' has no slot grid", g.container));
  }
  SlotGridConfig& s = *oc->slots;
  int rows = 0;
  int cols = 0;
  bool found = false;
  for (int k = 0; k < max_draws && !found; ++k) {
    rows = std::max(1, RoundCount(g.rows.Sample(rng)));
    cols = std::max(1, RoundCount(g.cols.Sample(rng)));
    found = rows * cols >= g.min_slots && rows * cols <= g.max_slots;
  }
  if (!found) {
    throw DataError(fmt::format("variations.grids: no grid of '{}' with {} to {} slots in {} draws",
                                g.container, g.min_slots, g.max_slots, max_draws));
  }
  const auto span = [&](int r, int c) {
    return Eigen::Vector2d((c - 1) * s.pitch.x(), (r - 1) * s.pitch.y());
  };
  const Eigen::Vector2d centre = s.first.head<2>() + 0.5 * span(s.rows, s.cols);
  const Eigen::Vector2d old_extent = span(s.rows, s.cols) + s.size.head<2>();
  const Eigen::Vector2d new_extent = span(rows, cols) + s.size.head<2>();
  s.first.head<2>() = centre - 0.5 * span(rows, cols);
  if (oc->box) {
    const Eigen::Vector2d body = oc->box->head<2>() - old_extent + new_extent;
    oc->box->head<2>() = body.cwiseMax(new_extent);
  }
  s.rows = rows;
  s.cols = cols;
}

class Sampler {
 public:
  Sampler(World* world, core::RandomGenerator* rng, const TestWorldOptions& options)
      : world_(*world), rng_(*rng), options_(options) {}

  // adds `o` at the first drawn pose where it collides with nothing and rests on a surface
  void Place(Object o, const std::function<Pose()>& draw) {
    for (int k = 0; k < options_.max_draws; ++k) {
      const Pose X = draw();
      if (!Free(o.shape, X)) continue;
      const auto rest = FindSupportBelow(world_, o.shape, X, options_.relations);
      if (!rest ||
          std::abs(rest->X_WO.position.z() - X.position.z()) > options_.relations.rest_tolerance) {
        continue;
      }
      // snap onto the surface, keeping the drawn orientation
      o.X_WO = Pose(rest->X_WO.position, X.rotation);
      if (!Free(o.shape, o.X_WO)) continue;
      world_.AddObject(std::move(o));
      return;
    }
    throw DataError(fmt::format("test world: found no free resting place for '{}' in {} draws",
                                o.name, options_.max_draws));
  }

  std::function<Pose()> InRegion(const RegionConfig& r, double yaw) {
    return [this, &r, yaw] {
      const double x = r.x.Sample(rng_);
      const double y = r.y.Sample(rng_);
      const double z = r.z.Sample(rng_);
      return Pose::FromYaw(Eigen::Vector3d(x, y, z), yaw);
    };
  }

  // name + k for the smallest k >= 1 not in use
  std::string FreshName(const std::string& prefix) const {
    for (int k = 1;; ++k) {
      const std::string name = fmt::format("{}{}", prefix, k);
      if (world_.FindObject(name) == nullptr && !world_.FindCompartment(name)) return name;
    }
  }

 private:
  bool Free(const Shape& shape, const Pose& X) const {
    for (const Object& other : world_.objects()) {
      if (CollidesWith(shape, X, other, options_.relations)) return false;
    }
    return true;
  }

  World& world_;
  core::RandomGenerator& rng_;
  const TestWorldOptions& options_;
};

}  // namespace

World SampleTestWorld(const Scenario& scenario, core::RandomGenerator& rng,
                      const TestWorldOptions& options) {
  const VariationsConfig& v = scenario.variations();
  WorldConfig cfg = scenario.config.world;

  // 1. grids
  for (const GridVariation& g : v.grids) ResizeGrid(cfg, g, rng, options.max_draws);

  // the fixtures (and declared types) as a world of their own
  WorldConfig fixtures = cfg;
  fixtures.objects.clear();
  fixtures.manipulator.reset();
  fixtures.places.clear();
  std::vector<const ObjectConfig*> movables;
  for (const ObjectConfig& oc : cfg.objects) {
    if (oc.role == "movable") {
      movables.push_back(&oc);
    } else {
      fixtures.objects.push_back(oc);
    }
  }
  World world = internal::BuildWorld(fixtures, YAML::Node(), "<test world>", "");
  Sampler sampler(&world, &rng, options);

  // 2. which compartments are occupied; the fate of each movable object
  enum class Fate { kKeep, kOccupant, kFreeOccupant, kRemoved, kPlaced };
  std::map<std::string, Fate> fate;
  std::vector<bool> occupied;
  for (const CompartmentVariation& c : v.compartments) {
    occupied.push_back(core::Bernoulli(rng, c.occupied_probability));
    if (c.occupant) {
      fate[*c.occupant] = occupied.back() ? Fate::kOccupant
                                          : (c.free_region ? Fate::kFreeOccupant : Fate::kRemoved);
    }
  }
  // a count keeps the first n objects of the template's type (the template first, occupants
  // aside) and adds copies for the rest
  std::vector<int> copies;
  for (const CountVariation& c : v.counts) {
    const int n = RoundCount(c.count.Sample(rng));
    const std::string& type = scenario.world.GetObject(c.template_object).type;
    std::vector<std::string> members = {c.template_object};
    for (const ObjectConfig* oc : movables) {
      if (oc->type == type && oc->name != c.template_object) members.push_back(oc->name);
    }
    std::erase_if(members, [&](const std::string& name) {
      return fate.count(name) && fate.at(name) != Fate::kPlaced;
    });
    for (size_t i = static_cast<size_t>(n); i < members.size(); ++i)
      fate[members[i]] = Fate::kRemoved;
    copies.push_back(std::max(0, n - static_cast<int>(members.size())));
  }
  for (const PlacementVariation& p : v.placements) {
    if (!fate.count(p.object)) fate[p.object] = Fate::kPlaced;
  }
  const auto config_of = [&](const std::string& name) -> const ObjectConfig& {
    for (const ObjectConfig* oc : movables) {
      if (oc->name == name) return *oc;
    }
    throw DataError(fmt::format("test world: no movable object named '{}'", name));
  };

  // 3. objects that keep their pose, then the occupants of occupied compartments
  for (const ObjectConfig* oc : movables) {
    if (fate.count(oc->name)) continue;
    Object o = MovableFrom(*oc);
    const Eigen::Vector3d p =
        oc->position ? *oc->position : world.GetCompartment(*oc->at).PlacePose().position;
    o.X_WO = Pose(p, OrientationOf(*oc));
    world.AddObject(std::move(o));
  }
  for (size_t k = 0; k < v.compartments.size(); ++k) {
    const CompartmentVariation& c = v.compartments[k];
    if (!occupied[k]) continue;
    Object o;
    if (c.occupant) {
      o = MovableFrom(config_of(*c.occupant));
    } else {
      o.name = sampler.FreshName(c.compartment + "_occupant");
      o.type = *c.occupant_type;
      o.shape = *scenario.world.TypeShape(o.type);
    }
    // an occupant that starts in the compartment keeps its pose there; others stand at its place
    Pose place = world.GetCompartment(c.compartment).PlacePose();
    if (c.occupant && IsIn(scenario.world, *c.occupant, c.compartment, options.relations)) {
      place = scenario.world.GetObject(*c.occupant).X_WO;
    }
    sampler.Place(std::move(o), [place] { return place; });
  }

  // 4. drawn placements
  for (const PlacementVariation& p : v.placements) {
    if (fate.at(p.object) != Fate::kPlaced) continue;
    const ObjectConfig& oc = config_of(p.object);
    const double z0 = scenario.world.GetObject(p.object).X_WO.position.z();
    sampler.Place(MovableFrom(oc), [&] {
      const double x = p.x.Sample(rng);
      const double y = p.y.Sample(rng);
      const double z = p.z ? p.z->Sample(rng) : z0;
      const double yaw = p.yaw.Sample(rng);
      return Pose::FromYaw(Eigen::Vector3d(x, y, z), yaw);
    });
  }
  for (const CompartmentVariation& c : v.compartments) {
    if (c.occupant && fate.at(*c.occupant) == Fate::kFreeOccupant) {
      const double yaw = YawOf(scenario.world.GetObject(*c.occupant).X_WO);
      sampler.Place(MovableFrom(config_of(*c.occupant)), sampler.InRegion(*c.free_region, yaw));
    }
  }
  for (size_t k = 0; k < v.counts.size(); ++k) {
    const CountVariation& c = v.counts[k];
    const Object& t = scenario.world.GetObject(c.template_object);
    const std::string prefix = c.name_prefix.empty() ? t.type : c.name_prefix;
    for (int i = 0; i < copies[k]; ++i) {
      Object copy;
      copy.name = sampler.FreshName(prefix);
      copy.type = t.type;
      copy.shape = t.shape;
      sampler.Place(std::move(copy), sampler.InRegion(c.region, 0.0));
    }
  }
  for (const DistractorVariation& d : v.distractors) {
    const int n = RoundCount(d.count.Sample(rng));
    for (int i = 0; i < n; ++i) {
      Object o;
      o.name = sampler.FreshName(d.name_prefix);
      o.type = d.type;
      o.shape = *scenario.world.TypeShape(d.type);
      sampler.Place(std::move(o), sampler.InRegion(d.region, 0.0));
    }
  }

  ManipulatorState m = scenario.world.manipulator();
  m.held.reset();
  m.X_TO = Pose();
  world.SetManipulator(m);
  return world;
}

std::string TestWorldName(int index) { return fmt::format("world{}", index); }

World DrawTestWorld(const Scenario& scenario, std::uint64_t world_seed, int index,
                    const TestWorldOptions& options) {
  core::RandomGenerator rng = core::DeriveStream(world_seed, TestWorldName(index), "test_world");
  return SampleTestWorld(scenario, rng, options);
}

}  // namespace rpd::world
