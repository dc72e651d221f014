#include "framework/world/scenario.h"

#include <algorithm>

#include <fmt/format.h>

#include "framework/core/atomic_file.h"
#include "framework/core/error.h"

namespace rpd::world {
namespace {

using internal::Child;
using internal::Element;
using internal::FailAt;

std::string Indexed(std::string_view path, size_t i) { return fmt::format("{}[{}]", path, i); }

std::string Join(const std::vector<std::string>& names) {
  return fmt::format("[{}]", fmt::join(names, ", "));
}

std::vector<std::string> MovableNames(const World& world) {
  std::vector<std::string> names;
  for (const Object& o : world.objects()) {
    if (o.movable()) names.push_back(o.name);
  }
  return names;
}

std::vector<std::string> CompartmentNames(const World& world) {
  std::vector<std::string> names;
  for (const CompartmentRef& c : world.Compartments()) names.push_back(c.compartment->name);
  return names;
}

// the checks that need the world, each located at the offending node
class Checker {
 public:
  Checker(const World& world, const YAML::Node& root, std::string_view file)
      : world_(world), root_(root), file_(file) {}

  void Movable(const YAML::Node& n, const std::string& path, const std::string& name) const {
    const Object* o = world_.FindObject(name);
    if (o == nullptr || !o->movable()) {
      FailAt(n, file_, path,
             fmt::format("expected a movable object (one of {}); got '{}'",
                         Join(MovableNames(world_)), name));
    }
  }

  void Compartment(const YAML::Node& n, const std::string& path, const std::string& name) const {
    if (!world_.FindCompartment(name)) {
      FailAt(n, file_, path,
             fmt::format("expected a compartment or slot name (one of {}); got '{}'",
                         Join(CompartmentNames(world_)), name));
    }
  }

  void Type(const YAML::Node& n, const std::string& path, const std::string& type) const {
    if (!world_.TypeShape(type)) {
      FailAt(n, file_, path,
             fmt::format("expected a type with a known shape (one of {}); got '{}'",
                         Join(world_.MovableTypes()), type));
    }
  }

  void Container(const YAML::Node& n, const std::string& path, const std::string& name) const {
    const Object* o = world_.FindObject(name);
    if (o == nullptr || o->role != ObjectRole::kContainer) {
      std::vector<std::string> names;
      for (const Object& c : world_.objects()) {
        if (c.role == ObjectRole::kContainer) names.push_back(c.name);
      }
      FailAt(n, file_, path,
             fmt::format("expected a container object (one of {}); got '{}'", Join(names), name));
    }
  }

 private:
  const World& world_;
  YAML::Node root_;
  std::string file_;
};

void CheckScenario(const ScenarioConfig& config, const World& world, const YAML::Node& root,
                   std::string_view file) {
  const Checker check(world, root, file);
  const int n = static_cast<int>(config.script.size());

  // the script
  const YAML::Node script = Child(root, "script");
  std::vector<std::string> manipulated;
  for (size_t i = 0; i < config.script.size(); ++i) {
    const ManipulationConfig& m = config.script[i];
    const YAML::Node mn = Element(script, i);
    const std::string mp = Indexed("script", i);
    check.Movable(Child(mn, "object"), mp + ".object", m.object);
    manipulated.push_back(m.object);
    if (m.to_place) check.Compartment(Child(mn, "to_place"), mp + ".to_place", *m.to_place);
    if (m.enables) {
      const int number = static_cast<int>(i) + 1;
      if (!(*m.enables > number && *m.enables <= n)) {
        FailAt(Child(mn, "enables"), file, mp + ".enables",
               fmt::format("expected the number of a later manipulation (in [{}, {}]); got {}",
                           number + 1, n, *m.enables));
      }
    }
  }

  // the intention
  const YAML::Node intention = Child(root, "intention");
  const YAML::Node criteria = Child(intention, "criteria");
  for (size_t k = 0; k < config.intention.criteria.size(); ++k) {
    const CriterionConfig& c = config.intention.criteria[k];
    const YAML::Node cn = Child(Element(criteria, k), "object");
    const std::string cp = Indexed("intention.criteria", k) + ".object";
    if (std::find(manipulated.begin(), manipulated.end(), c.object) == manipulated.end()) {
      FailAt(cn, file, cp,
             fmt::format("expected an object of the script (one of {}); got '{}'",
                         Join(manipulated), c.object));
    }
  }
  const YAML::Node places = Child(intention, "places");
  for (size_t k = 0; k < config.intention.places.size(); ++k) {
    const PlaceConfig& c = config.intention.places[k];
    if (std::find(manipulated.begin(), manipulated.end(), c.object) == manipulated.end()) {
      FailAt(Child(Element(places, k), "object"), file, Indexed("intention.places", k) + ".object",
             fmt::format("expected an object of the script (one of {}); got '{}'",
                         Join(manipulated), c.object));
    }
    // on_top / next_to are relative to the object placed before: the first manipulation has none
    const bool relative = c.meaning == "on_top" || c.meaning == "next_to";
    bool after_another = false;
    for (int i = 1; i < n; ++i) {
      if (config.script[static_cast<size_t>(i)].object == c.object) after_another = true;
    }
    if (relative && !after_another) {
      FailAt(Child(Element(places, k), "meaning"), file,
             Indexed("intention.places", k) + ".meaning",
             fmt::format("expected a manipulation before {}'s ({}: relative to the object placed "
                         "before it); got {} manipulated first only",
                         c.object, c.meaning, c.object));
    }
  }
  const YAML::Node loops = Child(intention, "loops");
  for (size_t k = 0; k < config.intention.loops.size(); ++k) {
    for (int number : config.intention.loops[k].manipulations) {
      if (number < 1 || number > n) {
        FailAt(Child(Element(loops, k), "manipulations"), file,
               Indexed("intention.loops", k) + ".manipulations",
               fmt::format("expected manipulation numbers in [1, {}]; got {}", n, number));
      }
    }
  }

  // the variations
  const YAML::Node variations = Child(root, "variations");
  const VariationsConfig& v = config.variations;
  for (size_t k = 0; k < v.placements.size(); ++k) {
    check.Movable(Child(Element(Child(variations, "placements"), k), "object"),
                  Indexed("variations.placements", k) + ".object", v.placements[k].object);
  }
  for (size_t k = 0; k < v.compartments.size(); ++k) {
    const CompartmentVariation& c = v.compartments[k];
    const YAML::Node cn = Element(Child(variations, "compartments"), k);
    const std::string cp = Indexed("variations.compartments", k);
    check.Compartment(Child(cn, "compartment"), cp + ".compartment", c.compartment);
    if (c.occupant) check.Movable(Child(cn, "occupant"), cp + ".occupant", *c.occupant);
    if (c.occupant_type)
      check.Type(Child(cn, "occupant_type"), cp + ".occupant_type", *c.occupant_type);
  }
  for (size_t k = 0; k < v.distractors.size(); ++k) {
    check.Type(Child(Element(Child(variations, "distractors"), k), "type"),
               Indexed("variations.distractors", k) + ".type", v.distractors[k].type);
  }
  for (size_t k = 0; k < v.counts.size(); ++k) {
    check.Movable(Child(Element(Child(variations, "counts"), k), "template_object"),
                  Indexed("variations.counts", k) + ".template_object",
                  v.counts[k].template_object);
  }
  for (size_t k = 0; k < v.grids.size(); ++k) {
    check.Container(Child(Element(Child(variations, "grids"), k), "container"),
                    Indexed("variations.grids", k) + ".container", v.grids[k].container);
  }
}

}  // namespace

std::string_view ManipulationRoleName(ManipulationRole role) {
  switch (role) {
    case ManipulationRole::kIntended:
      return "intended";
    case ManipulationRole::kEnabling:
      return "enabling";
    case ManipulationRole::kNeedless:
      return "needless";
  }
  return "intended";
}

Scenario LoadScenarioString(std::string_view text, std::string_view file_name) {
  const YAML::Node root = core::ParseYaml(text, file_name);
  Scenario scenario;
  core::LoadYamlNode(root, file_name, "", &scenario.config);
  scenario.world =
      internal::BuildWorld(scenario.config.world, Child(root, "world"), file_name, "world");
  CheckScenario(scenario.config, scenario.world, root, file_name);
  return scenario;
}

Scenario LoadScenario(const std::string& path) {
  return LoadScenarioString(core::ReadFile(path), path);
}

bool IsScenarioFile(const std::string& path) {
  return static_cast<bool>(Child(core::ParseYaml(core::ReadFile(path), path), "world"));
}

std::vector<std::string> Scenario::EnablingObjects() const {
  std::vector<std::string> out;
  for (const ManipulationConfig& m : script()) {
    if (m.role == ManipulationRoleName(ManipulationRole::kEnabling) &&
        std::find(out.begin(), out.end(), m.object) == out.end()) {
      out.push_back(m.object);
    }
  }
  return out;
}

Pose ManipulationTarget(const World& world, const ManipulationConfig& manipulation) {
  const Object& o = world.GetObject(manipulation.object);
  if (manipulation.to_place) {
    const Pose place = world.GetCompartment(*manipulation.to_place).PlacePose();
    if (manipulation.to_yaw) return Pose::FromYaw(place.position, *manipulation.to_yaw);
    return place;
  }
  if (!manipulation.to_position) {
    throw DataError(fmt::format("manipulation of '{}' has no target", manipulation.object));
  }
  return Pose::FromYaw(*manipulation.to_position, manipulation.to_yaw.value_or(YawOf(o.X_WO)));
}

}  // namespace rpd::world
