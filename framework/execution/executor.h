#pragma once

// The executor (internal to framework/execution): runs BOs one at a time on a world model that
// mirrors a backend, checking what the backend does not.
//   in:  the initial world, ExecutionOptions, a Backend; then one language::BasicOperation per
//        Step (motions with frames, grips, ungrips);
//   out: the world model as it is now (tool pose, held object, released objects settled on the
//        support below), the BO program as run, path length (m) and time (s), and the first
//        failure: an abort (collision, ik_unreachable, simulation_failed, goal_not_reached) that
//        stops the run, or a missed grip / a dropped object that lets it run on.
// A motion's frame gives the tool's pose (its orientation, or language::ToolDownOrientation when it
// has none): a held object keeps its pose relative to the tool, so it turns with the tool.
// Checks: every motion's straight line is sampled every collision_step metres against the fixed
// objects (the held object, at the tool's interpolated orientation, and a 4 mm tool-tip box, with a
// contact margin of at least 1 mm); a
// released object must not overlap another movable object; a grip that names an object must
// close on it. A depart or transfer target just beyond the arm's reach is lowered (WithinReach).

#include <optional>
#include <string>

#include <Eigen/Core>

#include "framework/execution/backend.h"
#include "framework/execution/execution_options.h"
#include "framework/execution/outcome.h"
#include "framework/language/operator.h"
#include "framework/world/relations.h"
#include "framework/world/world.h"

namespace rpd::execution::internal {

class Executor {
 public:
  Executor(const world::World& initial, const ExecutionOptions& o, Backend* backend);

  /// Puts the tool down at the world's tool position and starts the backend. false when aborted.
  bool Start();

  /// A demonstrated depart or transfer height that lies just beyond the arm's reach (a person's
  /// lift overshoots at full stretch; the demonstrated arm got there, the IK's boundary is a hair
  /// closer) is lowered to the highest reachable one, by at most max_reach_lowering: the move
  /// still lifts and travels, and the collision check judges the lower path. Approaches and the
  /// places themselves are never moved.
  /// `q_WT` is the tool's orientation at the target.
  Eigen::Vector3d WithinReach(trace::BoKind kind, const Eigen::Vector3d& from,
                              const Eigen::Vector3d& to, const Eigen::Quaterniond& q_WT) const;

  /// Runs one BO. false when the run is aborted (the outcome is set).
  bool Step(const language::BasicOperation& bo);

  /// Stops the run with `c` (the first abort wins). Always false.
  bool Abort(OutcomeClass c, std::string reason);

  const world::World& world() const { return w_; }
  language::Program& program() { return program_; }
  double path_length() const { return path_length_; }
  double time() const { return time_; }
  const std::optional<OutcomeClass>& aborted() const { return aborted_; }
  const std::string& reason() const { return reason_; }
  const std::optional<std::string>& missed() const { return missed_; }
  const std::optional<std::string>& dropped() const { return dropped_; }

 private:
  // The held object (and the tool tip) along the straight line from -> to against every support
  // and container.
  bool CheckPath(const world::Pose& from, const world::Pose& to);
  bool Grip(const language::BasicOperation& bo);
  bool Ungrip();

  world::World w_;
  const ExecutionOptions& o_;
  world::RelationOptions collision_options_;
  Backend* backend_;
  language::Program program_;
  double path_length_ = 0.0;
  double time_ = 0.0;
  std::optional<OutcomeClass> aborted_;
  std::string reason_;
  std::optional<std::string> missed_;
  std::optional<std::string> dropped_;
};

}  // namespace rpd::execution::internal
