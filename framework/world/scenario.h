#pragma once

// Scenario files (datasets/scenarios/*.yaml; format in datasets/README.md): the initial world, the
// demonstration script, the true intention with the intended generalization (what the oracles
// answer from), and the variation ranges of test worlds. Plain data: oracles and induction read a
// scenario without any simulator.
//
// Goal atoms, criterion literals and loop conditions are text in the planning language's notation
// (positions in millimetres, as the seed prints them); framework/language parses them. This module
// only checks that they are non-empty.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "framework/core/distribution.h"
#include "framework/core/yaml_archive.h"
#include "framework/world/world.h"
#include "framework/world/world_file.h"

namespace rpd::world {

/// Why a manipulation of the demonstration is there (seed Figure 6).
enum class ManipulationRole { kIntended, kEnabling, kNeedless };
std::string_view ManipulationRoleName(ManipulationRole role);

/// One manipulation of the demonstration script: move `object` to `to_place` (a compartment or
/// slot: its place point) or to `to_position` (the reference point, metres), optionally rotated to
/// `to_yaw` (radians; default: keep the object's yaw).
struct ManipulationConfig {
  std::string object;
  std::optional<std::string> to_place;
  std::optional<Eigen::Vector3d> to_position;
  std::optional<double> to_yaw;
  std::string role = "intended";
  std::optional<int> enables;  // enabling only: the 1-based number of the manipulation it enables
  std::string note;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("object", &object, core::Required{});
    a->Visit("to_place", &to_place, core::Doc{"compartment or slot name"});
    a->Visit("to_position", &to_position, core::Doc{"target reference point, metres"});
    a->Visit("to_yaw", &to_yaw, core::Doc{"target yaw, radians; default: unchanged"});
    a->Visit("role", &role, core::OneOf{{"intended", "enabling", "needless"}});
    a->Visit("enables", &enables, core::Doc{"number (1-based) of the manipulation it enables"});
    a->Visit("note", &note);
    if (!a->reading()) return;
    if (to_place && to_position)
      a->Fail("to_position", "expected either to_place or to_position; got both");
    if (!to_place && !to_position)
      a->Fail("to_place", "expected a target (to_place or to_position); got neither");
    if (role == "enabling" && !enables)
      a->Fail("enables", "expected the manipulation it enables (role enabling); got none");
    if (role != "enabling" && enables)
      a->Fail("enables", fmt::format("expected no enables for role {}; got {}", role, *enables));
  }
};

/// The intended object selection criterion of one manipulated object (seed section 3.2, step 5):
/// `keep` lists the literals of the tightest criterion that stay (every other literal may be
/// dropped: gripper width, tool position, ...); `variables` lists the constants (object names,
/// positions such as "(220 225 460)") that become variables.
struct CriterionConfig {
  std::string object;
  std::vector<std::string> keep;
  std::vector<std::string> variables;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("object", &object, core::Required{});
    a->Visit("keep", &keep,
             core::Doc{"literals of the criterion that stay (planning-language text)"});
    a->Visit("variables", &variables, core::Doc{"constants that become variables (text)"});
  }
};

/// An intended loop over consecutive manipulations (1-based numbers). `kind` while: the body runs
/// while `condition` holds; repeat: the body runs until `condition` holds. `over` names what the
/// loop iterates over (text, for the oracle's "over what").
struct LoopConfig {
  std::vector<int> manipulations;
  std::string kind = "repeat";
  std::string condition;
  std::string over;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("manipulations", &manipulations, core::Required{},
             core::Doc{"1-based numbers, consecutive"});
    a->Visit("kind", &kind, core::OneOf{{"while", "repeat"}});
    a->Visit("condition", &condition, core::Required{},
             core::Doc{"while: go-on condition; repeat: end condition"});
    a->Visit("over", &over, core::Doc{"what varies between iterations"});
    if (!a->reading()) return;
    if (manipulations.empty())
      a->Fail("manipulations", "expected at least one manipulation; got none");
    for (size_t i = 1; i < manipulations.size(); ++i) {
      if (manipulations[i] != manipulations[i - 1] + 1) {
        a->Fail("manipulations", fmt::format("expected consecutive numbers; got {} after {}",
                                             manipulations[i], manipulations[i - 1]));
      }
    }
    if (condition.empty()) a->Fail("condition", "expected a condition; got ''");
  }
};

/// What the release place of a manipulated object means (issue 16; the perfect oracle answers the
/// dialog's place question from it): point (the demonstrated point), free (any free place on/in
/// what the object was released onto / into: a support or a compartment), on_top (on top of the
/// object placed before it: a tower), next_to (beside the object placed before it, on the support
/// it stands on, at the demonstrated offset: world::kNextToDistance). Objects without an entry:
/// point when the goal gives their position, free when the goal puts them in / on a support or
/// compartment, on_top when the goal puts them on the object manipulated before them, else point
/// (no goal relation means next to: the planning language has none, so next_to is only ever
/// chosen by an entry).
struct PlaceConfig {
  std::string object;
  std::string meaning = "point";
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("object", &object, core::Required{}, core::Doc{"an object of the script"});
    a->Visit("meaning", &meaning, core::Required{},
             core::OneOf{{"point", "free", "on_top", "next_to"}},
             core::Doc{"point | free | on_top | next_to"});
  }
};

/// The true intention: goal atoms (text) and the intended generalization.
struct IntentionConfig {
  std::vector<std::string> goal;
  std::vector<CriterionConfig> criteria;
  std::vector<LoopConfig> loops;
  std::vector<std::string> goal_variables;  // constants of the goal that may become variables
  std::vector<PlaceConfig> places;          // what release places mean (optional)
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("goal", &goal, core::Required{},
             core::Doc{"intended atoms, planning-language text, mm"});
    a->Visit("criteria", &criteria);
    a->Visit("loops", &loops);
    a->Visit("goal_variables", &goal_variables,
             core::Doc{"constants of the goal that become variables"});
    a->Visit("places", &places, core::Doc{"what each release place means (issue 16)"});
    if (!a->reading()) return;
    if (goal.empty()) a->Fail("goal", "expected at least one goal atom; got none");
    for (size_t i = 0; i < goal.size(); ++i) {
      if (goal[i].empty())
        a->Fail("goal", fmt::format("expected non-empty atoms; got '' at goal[{}]", i));
    }
  }
};

/// A box-shaped range of positions (metres): each coordinate a Distribution.
struct RegionConfig {
  core::Distribution x;
  core::Distribution y;
  core::Distribution z;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("x", &x, core::Required{});
    a->Visit("y", &y, core::Required{});
    a->Visit("z", &z, core::Required{});
  }
};

/// Where a movable object starts in a test world (x, y, z, yaw: distributions; metres, radians). z
/// absent: the object's initial z.
struct PlacementVariation {
  std::string object;
  core::Distribution x;
  core::Distribution y;
  std::optional<core::Distribution> z;
  core::Distribution yaw;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("object", &object, core::Required{});
    a->Visit("x", &x, core::Required{});
    a->Visit("y", &y, core::Required{});
    a->Visit("z", &z);
    a->Visit("yaw", &yaw, core::Doc{"radians"});
  }
};

/// Whether a compartment is occupied in a test world: with probability `occupied_probability` an
/// object (`occupant`, an object of the initial world, or else a new object of `occupant_type`)
/// stands at its place point; otherwise the occupant stands in `free_region` (absent: it is removed
/// from the world).
struct CompartmentVariation {
  std::string compartment;
  double occupied_probability = 0.0;
  std::optional<std::string> occupant;
  std::optional<std::string> occupant_type;
  std::optional<RegionConfig> free_region;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("compartment", &compartment, core::Required{});
    a->Visit("occupied_probability", &occupied_probability, core::Required{},
             core::Range{0.0, 1.0});
    a->Visit("occupant", &occupant);
    a->Visit("occupant_type", &occupant_type);
    a->Visit("free_region", &free_region);
    if (!a->reading()) return;
    if (!occupant && !occupant_type)
      a->Fail("occupant", "expected an occupant or an occupant_type; got neither");
  }
};

/// Extra objects of `type` scattered over `region` (count: a distribution, rounded to the nearest
/// integer, at least 0); named name_prefix1, name_prefix2, ...
struct DistractorVariation {
  std::string type;
  core::Distribution count;
  RegionConfig region;
  std::string name_prefix = "distractor";
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("type", &type, core::Required{});
    a->Visit("count", &count, core::Required{}, core::Range{0.0, 100.0});
    a->Visit("region", &region, core::Required{});
    a->Visit("name_prefix", &name_prefix);
  }
};

/// The number of objects like `template_object` (same type and shape) in a test world: the template
/// and its copies (named name_prefix1, ...) stand in `region`; count rounded, >= 0.
struct CountVariation {
  std::string template_object;
  core::Distribution count;
  RegionConfig region;
  std::string name_prefix;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("template_object", &template_object, core::Required{});
    a->Visit("count", &count, core::Required{}, core::Range{0.0, 100.0});
    a->Visit("region", &region, core::Required{});
    a->Visit("name_prefix", &name_prefix, core::Doc{"default: the template's type"});
  }
};

/// The slot grid of a container in a test world: rows and cols (distributions, rounded, >= 1),
/// redrawn until rows * cols lies in [min_slots, max_slots].
struct GridVariation {
  std::string container;
  core::Distribution rows;
  core::Distribution cols;
  int min_slots = 1;
  int max_slots = 1000;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("container", &container, core::Required{});
    a->Visit("rows", &rows, core::Required{}, core::Range{1.0, 1000.0});
    a->Visit("cols", &cols, core::Required{}, core::Range{1.0, 1000.0});
    a->Visit("min_slots", &min_slots, core::Range{1, 1e6});
    a->Visit("max_slots", &max_slots, core::Range{1, 1e6});
    if (a->reading() && min_slots > max_slots) {
      a->Fail("max_slots",
              fmt::format("expected a value >= min_slots ({}); got {}", min_slots, max_slots));
    }
  }
};

/// The variation ranges of test worlds.
struct VariationsConfig {
  std::vector<PlacementVariation> placements;
  std::vector<CompartmentVariation> compartments;
  std::vector<DistractorVariation> distractors;
  std::vector<CountVariation> counts;
  std::vector<GridVariation> grids;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("placements", &placements);
    a->Visit("compartments", &compartments);
    a->Visit("distractors", &distractors);
    a->Visit("counts", &counts);
    a->Visit("grids", &grids);
  }
};

/// A whole scenario file.
struct ScenarioConfig {
  std::string name;
  std::string description;
  WorldConfig world;
  std::vector<ManipulationConfig> script;
  IntentionConfig intention;
  VariationsConfig variations;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &name, core::Required{});
    a->Visit("description", &description);
    a->Visit("world", &world, core::Required{});
    a->Visit("script", &script, core::Required{});
    a->Visit("intention", &intention, core::Required{});
    a->Visit("variations", &variations);
    if (a->reading() && script.empty())
      a->Fail("script", "expected at least one manipulation; got none");
  }
};

/// A loaded scenario: the config as read plus the built initial world.
struct Scenario {
  ScenarioConfig config;
  World world;  // the initial world

  const std::string& name() const { return config.name; }
  const std::vector<ManipulationConfig>& script() const { return config.script; }
  const IntentionConfig& intention() const { return config.intention; }
  const VariationsConfig& variations() const { return config.variations; }
  /// The objects of the script's `enabling` manipulations, in script order (each once): what the
  /// demonstration moved out of the way, so what a test world's goal may need moved again
  /// (execution::GoalFeasible's movable blockers).
  std::vector<std::string> EnablingObjects() const;
};

/// Reads a scenario file and checks it against its world: script objects are movable objects,
/// targets are compartments (or positions), `enables` names a later manipulation, criteria and
/// variations name existing objects, compartments and containers. Throws rpd::IoError,
/// rpd::ParseError or rpd::ConfigError (`file:line:col: key: expected ...; got ...`).
Scenario LoadScenario(const std::string& path);
/// The same from text; `file_name` is used in messages.
Scenario LoadScenarioString(std::string_view text, std::string_view file_name = "<string>");
/// Whether the YAML file at `path` is a scenario (its top level is a map with a `world:` key)
/// rather than a world file. Throws rpd::IoError (unreadable) or rpd::ParseError (not YAML).
bool IsScenarioFile(const std::string& path);

/// The target pose of a manipulation in `world`: the compartment's place point (with the
/// container's yaw unless to_yaw is given) or to_position (with to_yaw or the object's current
/// yaw). Throws rpd::DataError for an unknown object or compartment.
Pose ManipulationTarget(const World& world, const ManipulationConfig& manipulation);

}  // namespace rpd::world
