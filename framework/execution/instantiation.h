#pragma once

// Instantiation: binding a plan's variables in a world (DESIGN.md section 11, the seed's
// section 3.3).
//   in:  a plan's precondition (or a branch's, a loop's, a group's condition), a partial binding,
//        the world's symbolic state (language::StateOf);
//   out: the bindings that make it true (Instantiations), the one an instantiator chooses, and
//        where a group releases its object (its target place).
// The interpreter (sequencing.h) leaves every choice to an Instantiator:
//   Choose     which binding of a branch, loop, macro or group condition it takes;
//   BindGroup  what a group binds before it runs, beyond what its call and its loop bound;
//   Place      where the group releases its object.
// PolicyInstantiator is execution's: the InstantiationPolicy (first / random from a seeded stream;
// cheapest is decided by the caller over whole runs), no extra bindings, and the target place of
// the group's postcondition (TargetPlace). The plan check (plan_check.h) has its own: the
// demonstration's objects and places. Loops that re-bind per iteration and places as variables
// (issue 16) are instantiators that bind more in BindGroup (GroupVisit says which iteration of
// which loop runs) and read the place variable in Place.

#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/core/random.h"
#include "framework/execution/execution_options.h"
#include "framework/induction/knowledge_base.h"
#include "framework/language/condition.h"
#include "framework/language/operator.h"
#include "framework/language/symbolic_state.h"
#include "framework/world/world.h"

namespace rpd::execution {

/// Every binding of `pre` (each disjunct unified with `state`, up to `max_bindings` each) that
/// extends `initial` (whose entries it keeps), sorted by language::CompareBindings, without
/// duplicates. Empty when the precondition does not hold under `initial`.
std::vector<language::Binding> Instantiations(const language::Condition& pre,
                                              const language::Binding& initial,
                                              const language::SymbolicState& state,
                                              std::size_t max_bindings);

/// Maps the variables of a loop condition onto the variables of the loop's body (group) plan by
/// literals of the same predicate whose constants agree: on(?c,tray) ~ on(?v5,tray) maps c -> v5.
/// The loop's positive literals are matched first, against the body's precondition, then its
/// postcondition; each variable on either side is mapped once. The interpreter binds a loop's
/// body by it.
std::map<std::string, std::string> MapLoopVariables(const language::Condition& loop,
                                                    const language::Operator& body);

namespace internal {

/// 0 unless `policy` is random (then a uniform draw from `rng`); n >= 1.
std::size_t ChooseIndex(std::size_t n, InstantiationPolicy policy, core::RandomGenerator* rng);
/// Adds the entries of `from` that `into` lacks.
void MergeBinding(const language::Binding& from, language::Binding* into);
/// Every literal of every disjunct of `c`, in order.
std::vector<language::Literal> AllLiterals(const language::Condition& c);

/// A group the interpreter is about to run.
struct GroupVisit {
  const language::Operator& group;           // its group plan
  const induction::KnowledgeGroup& data;     // its knowledge-base entry (object variable, place)
  const language::Operator* loop = nullptr;  // the innermost loop running it (nullptr: none)
  int iteration = -1;                        // 0-based iteration of that loop (-1: none)
};

/// The interpreter's open choices (see the file comment).
class Instantiator {
 public:
  virtual ~Instantiator() = default;
  /// One of `candidates` (at least one).
  virtual std::size_t Choose(const std::vector<language::Binding>& candidates) = 0;
  /// May add to (or replace in) `binding` the group's bindings before it runs (its parameters
  /// from the call and the loop are in it already). false stops the run with `reason`.
  virtual bool BindGroup(const GroupVisit& visit, const world::World& world,
                         language::Binding* binding, std::string* reason) = 0;
  /// Where the group releases its object (its reference point, metres), given its binding (the
  /// object bound). nullopt stops the run with `reason`.
  virtual std::optional<Eigen::Vector3d> Place(const GroupVisit& visit, const world::World& world,
                                               const language::Binding& binding,
                                               std::string* reason) = 0;
};

/// How a place search decides reachability and ties (NextToPlace).
struct PlaceSearch {
  /// Whether the robot can release the object at a place (empty: every place is).
  std::function<bool(const Eigen::Vector3d&)> reachable;
  /// Draws the order of equally good candidates (nullptr: grid order).
  core::RandomGenerator* rng = nullptr;
};

/// The turn about world z (radians) that maps a shape's footprint onto itself: 0 for a cylinder
/// (every turn does), pi/2 for a box with a square footprint, pi for any other box.
double YawPeriod(const world::Shape& shape);

/// The angle a in (-pi, pi] nearest to `near` among yaw + k * period (k any integer), then the
/// others (at most `count` in all, distinct modulo 2 pi), in order of their angular distance from
/// `near` (ties: the smaller angle first). period 0 (any turn): near, near +- pi/4, +- pi/2, ...
std::vector<double> EquivalentYaws(double yaw, double period, double near, int count = 8);

/// The tool yaw (heading of the tool's x axis, world::YawOf of a tool-down pose; the default tool
/// orientation language::ToolDownOrientation is yaw pi) at a group's grip and release, and the
/// turns about the vertical applied to the demonstrated frames of its pick and its place.
struct GroupYaws {
  double grip = 0.0;        // tool yaw for the frames up to the transfer after the grip
  double release = 0.0;     // tool yaw for the later frames
  double pick_turn = 0.0;   // grip minus the demonstrated tool yaw at the grip, in (-pi/2, pi/2]
  double place_turn = 0.0;  // release minus the demonstrated one at the ungrip, in (-pi/2, pi/2]
  double placed = 0.0;      // the part's yaw after the release
};

/// The demonstrated tool yaw and part yaws of a group (yaws in radians).
struct DemoYaws {
  double tool_grip = 0.0;     // tool yaw at the demonstrated grip
  double tool_release = 0.0;  // at the demonstrated ungrip
  double part_pick = 0.0;     // the part's yaw when gripped (KnowledgeGroup::pick_yaw)
  double part_place = 0.0;    // after the ungrip (KnowledgeGroup::place_yaw)
};

/// The grasp of a part turned in the test world: at the grip the tool takes the part as the
/// demonstration did, relative to the part (demonstrated tool yaw - demonstrated part yaw + the
/// part's yaw now, modulo the part's YawPeriod and the gripper's half turn), the equivalent nearest
/// `tool_yaw` (the tool's yaw now) for which `pick_reachable` holds; carried, the part keeps its
/// pose relative to the tool; at the release the tool yaw is the one that places the part with the
/// demonstrated place yaw (modulo its period), the equivalent nearest the grip yaw for which
/// `place_reachable` holds (the footprint is the same for all of them, so a free place found for
/// the demonstrated place yaw fits). When no candidate is reachable, the nearest is taken (the
/// backend reports ik_unreachable). A cylinder is gripped and released at the tool's yaw now.
GroupYaws ChooseGroupYaws(const world::Object& part, const DemoYaws& demo, double tool_yaw,
                          const std::function<bool(double)>& pick_reachable,
                          const std::function<bool(double)>& place_reachable);

/// The name of the object a group manipulates under `binding`: the binding of the group's object
/// variable (KnowledgeGroup::object), or the object itself when the plan names it as a constant
/// (a group whose object the dialog did not make a variable).
std::string GroupObject(const induction::KnowledgeGroup& data, const language::Binding& binding);

/// The target place of a group: for a postcondition literal in(O, C) with C a compartment of the
/// world, C's place point when that is free, else the free spot nearest to it on C's floor (a bin
/// takes several parts), searched on a 5 mm grid with the object's footprint, turned to the
/// demonstrated place yaw (KnowledgeGroup::place_yaw), inside the floor and free of other objects;
/// else the place of position(O, p) with p ground; else the demonstrated place.
Eigen::Vector3d TargetPlace(const world::World& world, const language::Operator& group,
                            const induction::KnowledgeGroup& data, const language::Binding& binding,
                            const world::RelationOptions& relations);

/// The place a group's place meaning (KnowledgeGroup::place_meaning, issue 16) gives in `world`,
/// for the group's object bound in `binding`:
///   point   the demonstrated place;
///   free    the free spot nearest to the demonstrated place on the support / in the compartment
///           X of the postcondition's in(O,X) / on(O,X) (X bound: a loop's slot; the one named
///           place_reference first), searched on a 5 mm grid with the object's footprint inside
///           the compartment's floor or the support's top face, collision-checked
///           (world::HasSpace, the object itself ignored);
///   on_top  the top centre of `previous` (the object the group run before released; a named
///           object for another reference) plus place_offset, when it has room there;
///   next_to beside `previous` (the reference as for on_top) where it stands now: NextToPlace.
/// An empty meaning is TargetPlace. nullopt with `reason` when no such place exists.
std::optional<Eigen::Vector3d> MeaningPlace(const world::World& world,
                                            const language::Operator& group,
                                            const induction::KnowledgeGroup& data,
                                            const language::Binding& binding,
                                            const std::string& previous,
                                            const world::RelationOptions& relations,
                                            std::string* reason, const PlaceSearch& search = {});

/// The next_to place of `object` (of `type` when the world has no such object; released turned to
/// `yaw`) beside object `beside` where it is now, on the support / in the compartment S it rests
/// on / in (world::FindRestingPlace). Candidates, in this order: the demonstrated spot (beside's
/// reference point plus `offset` in x and y, on S's surface), then every point of a grid over S's
/// top face (5 mm; a compartment's floor 2 mm inside its walls: 2.5 mm) by their distance from the
/// demonstrated spot, equally distant ones in an order drawn from `search.rng` (grid order, x then
/// y, without one). A candidate is taken when the object's footprint there lies on S, is next to
/// beside's (world::FootprintGap at most world::kNextToDistance), collides with nothing
/// (world::CollidesWith of the object's footprint grown by the clearance the free places keep:
/// 4 mm on a support, 1 mm in a compartment; the object itself ignored) and
/// `search.reachable` holds (when set). nullopt with `reason` when none is.
std::optional<Eigen::Vector3d> NextToPlace(const world::World& world, const std::string& object,
                                           const std::string& type, double yaw,
                                           const std::string& beside, const Eigen::Vector3d& offset,
                                           const world::RelationOptions& relations,
                                           const PlaceSearch& search, std::string* reason);

/// Whether the robot reaches a group's release at `place`: every approach of its place phase (the
/// motions after the transfer that follows the grip), moved with the place, has an IK solution
/// (robot::SolveIk from the home configuration) with the tool down at one common yaw among the
/// equivalents of the demonstrated release yaw (EquivalentYaws with the part's YawPeriod, at most
/// 4). A group without such approaches is reachable.
bool ReleaseReachable(const robot::RobotModel& robot, const language::Operator& group,
                      const induction::KnowledgeGroup& data, const world::Shape& part,
                      const Eigen::Vector3d& place);

/// `pre` with every space(T, p) literal at the demonstrated place p of a group whose place is not
/// a point (free / on_top / next_to) stated over the place that group would take now: free, the
/// free spot MeaningPlace finds on / in its reference in `world` (kept as it is when there is
/// none); on_top and next_to, dropped (the place beside or on the object placed before is decided
/// when the group runs, where that object is then).
language::Condition RestatePlaces(const language::Condition& pre,
                                  const std::vector<induction::KnowledgeGroup>& groups,
                                  const world::World& world,
                                  const world::RelationOptions& relations);

/// Execution's instantiator: choices by policy, no extra bindings, MeaningPlace (TargetPlace for
/// groups without a place meaning); it remembers the object each group released, which is the
/// next group's `previous` (a loop's per-iteration binding of "the tower's top"). Place searches
/// (next_to) check reachability with ReleaseReachable when options.robot is set, and break ties
/// from their own stream, core::DeriveStream(seed, key, "places").
class PolicyInstantiator final : public Instantiator {
 public:
  PolicyInstantiator(const ExecutionOptions& options, core::RandomGenerator* rng)
      : o_(options),
        rng_(rng),
        places_rng_(core::DeriveStream(options.seed, options.key, "places")) {}
  std::size_t Choose(const std::vector<language::Binding>& candidates) override {
    return ChooseIndex(candidates.size(), o_.instantiation, rng_);
  }
  bool BindGroup(const GroupVisit&, const world::World&, language::Binding*,
                 std::string*) override {
    return true;
  }
  std::optional<Eigen::Vector3d> Place(const GroupVisit& visit, const world::World& world,
                                       const language::Binding& binding,
                                       std::string* reason) override {
    PlaceSearch search;
    search.rng = &places_rng_;
    const world::Object* part = world.FindObject(GroupObject(visit.data, binding));
    if (o_.robot != nullptr && part != nullptr) {
      search.reachable = [&](const Eigen::Vector3d& p) {
        return ReleaseReachable(*o_.robot, visit.group, visit.data, part->shape, p);
      };
    }
    auto p = MeaningPlace(world, visit.group, visit.data, binding, previous_, o_.relations, reason,
                          search);
    auto it = binding.find(visit.data.object);
    previous_ = it == binding.end() ? visit.data.object : it->second.name();
    return p;
  }

 private:
  const ExecutionOptions& o_;
  core::RandomGenerator* rng_;
  core::RandomGenerator places_rng_;
  std::string previous_;  // the object the last group released
};

}  // namespace internal
}  // namespace rpd::execution
