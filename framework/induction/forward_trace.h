#pragma once

// Object groups and the forward trace (seed section 3.2, steps 1 and 2; DESIGN.md section 10).
//
// Object groups follow the BO graph (seed Figure 4): a group starts with the first transfer or
// approach after the previous group (gripper free), holds one grip, any number of interactions
// (depart / transfer / approach while holding) and one ungrip, and ends with the depart after the
// ungrip. A free approach followed by a depart before the grip (hovering over a place without
// gripping) belongs to the group it opened and has no effects. Motions after the last group that
// lead nowhere (a final transfer home) belong to no group.
//
// clang-format off
// The forward trace applies every BO virtually to a copy of the initial world (framework/world
// mutations) and records its fully parametrized pre- and postcondition as STRIPS effects:
//   approach, gripper free   pre: the object's relations (on/in, type, position)   add: enclosed(O,manipulator)
//   grip                     pre: enclosed(O,manipulator)                          add: holds(manipulator,O)
//   depart, first after grip pre: holds(manipulator,O)   del: on/in/position at the old place
//                            add: space(T, old place) when a T fits there (the held object ignored)
//   approach before ungrip   pre: space(T, place)      (the place the object will be released at)
//   ungrip                   pre: holds(manipulator,O), and position(S, p_S) when O comes to rest
//                            on a movable object S (stacking: the place exists because S is there)
//                            del: holds, space(T, place)
//                            add: every relation of O at its new place (position, on/in, type)
//   depart, gripper free     del: enclosed(O,manipulator)
//   transfer                 (none)
// clang-format on
// Effects fuse in sequence: a later BO's precondition that an earlier one produced is internal; a
// later delete cancels an earlier add and the reverse; an occupied place (del space(T,p)) also
// cancels every earlier add space(T',p') whose region overlaps it (geometric, as `meets`). The
// group's effects fuse its BOs'; the demonstration's fuse all groups' (seed Figure 10).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "framework/induction/bo_sequence.h"
#include "framework/language/condition.h"
#include "framework/world/relations.h"
#include "framework/world/world.h"

namespace rpd::induction {

/// A contiguous run of BOs [first_bo, last_bo] (indices into the BO sequence, inclusive).
struct ObjectGroup {
  int first_bo = 0;
  int last_bo = 0;
  int grip_bo = 0;    // index of the grip
  int ungrip_bo = 0;  // index of the ungrip
};

/// An expected outcome: ok, or why the sequence does not follow the BO graph.
struct GroupingResult {
  bool ok = false;
  std::string reason;
  std::vector<ObjectGroup> groups;
};

/// Splits a BO sequence into object groups along the BO graph. Fails (ok = false) on a grip
/// while holding, a grip without an approach before it, an ungrip while free, a depart with a
/// free gripper that follows neither an ungrip nor a free approach, or a sequence that ends while
/// holding.
GroupingResult FormObjectGroups(const std::vector<trace::DemoBo>& bos);

/// STRIPS effects: `pre` must hold before, `add` holds after, `del` (positive atoms) no longer
/// holds after.
struct Effects {
  language::Conjunction pre;
  language::Conjunction add;
  language::Conjunction del;

  /// add ^ not del (the full postcondition; del atoms as negative literals).
  language::Conjunction Post() const;
};

/// Decides whether the regions of two `space` atoms overlap (see language::SpaceOverlapFn).
using SpaceOverlap = language::SpaceOverlapFn;

/// `first` then `second` (see the file comment). `overlap` may be empty (exact matching only).
Effects Fuse(const Effects& first, const Effects& second, const SpaceOverlap& overlap);

/// What the forward trace found for one group.
struct GroupTrace {
  std::string name;  // "OG1", ...
  ObjectGroup span;
  std::string object;  // the manipulated object
  std::string type;    // its type
  Effects effects;     // fused over the group's BOs
  /// The tightest object selection criterion at the grip: grip_counts(O, counts),
  /// grip_frame(O, (x,y,z)) (TCP frame), then the object's relations then (on/in, type,
  /// position).
  language::Conjunction criterion;
  world::Pose X_WO_start;                              // the object's pose when gripped
  world::Pose X_WO_end;                                // its pose at rest after the ungrip
  Eigen::Vector3d p_grip_W = Eigen::Vector3d::Zero();  // TCP at the grip (metres)
  double grip_counts = 0.0;
  std::string support_start;  // what it stood on / in before (object or compartment name)
  std::string support_end;    // after
};

struct ForwardTrace {
  bool ok = false;
  std::string reason;        // when !ok: the BO and what went wrong
  std::vector<Effects> bos;  // one per BO of the sequence
  std::vector<GroupTrace> groups;
  Effects demonstration;  // fused over all groups (seed Figure 10: demonstration.add)
  world::World final_world;
};

struct ForwardOptions {
  world::RelationOptions relations;
  /// When the demonstration's grip_width is unknown, it is derived from grip_counts with this.
  GripperEncoder encoder;
};

/// Runs the forward trace. Fails (ok = false, an expected outcome) when an approach with a free
/// gripper ends with no object between the jaws (and a grip finds none either), or the world
/// model rejects a mutation.
ForwardTrace TraceForward(const world::World& initial, const std::vector<trace::DemoBo>& bos,
                          const std::vector<ObjectGroup>& groups,
                          const ForwardOptions& options = {});

/// The relations of movable object `object` in `world` in the order `on`/`in`, `type`,
/// `position` (the order of the seed's Figure 13).
language::Conjunction ObjectRelations(const world::World& world, const std::string& object,
                                      const world::RelationOptions& options = {});

/// The world's space-overlap test (world::SpaceRegionsOverlap) as a language::SpaceOverlapFn;
/// unknown types or variables never overlap. The shapes of the world's types are read when the
/// function is made (it does not refer to `world` afterwards).
SpaceOverlap WorldSpaceOverlap(const world::World& world,
                               const world::RelationOptions& options = {});
/// A reach for WorldSpaceOverlap (language::MatchOptions::space_reach): two space atoms of the
/// world's types further apart than this along some axis never overlap (twice the largest extent
/// of a type's bounding box from its base centre, plus 1 mm and any negative contact margin).
double WorldSpaceReach(const world::World& world, const world::RelationOptions& options = {});

/// "OG1", "OG2", ... for 0-based `index`.
std::string GroupName(int index);

}  // namespace rpd::induction
