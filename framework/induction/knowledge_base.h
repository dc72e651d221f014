#pragma once

// The knowledge base (seed section 3.2, end; DESIGN.md section 10 step 7): induced plans stored
// with every object replaced by a variable, one text-format plan file per plan plus an index,
// loadable by execution. A stored plan is an operator (its pre/postcondition and parameters), so
// it can be called as a macro inside other plans.
//
//   KB/index.yaml          the index (below)
//   KB/NAME.plan           plan NAME(?o1,...) { pre, post, body: NAME_OG1(?o1) ; if C then ... }
//                          then plan NAME_OG1(?o1) { ... } for every group plan
//
//   format: rpd-knowledge-base
//   version: 1
//   plans:
//     - name: paper_case
//       file: paper_case.plan
//       scenario: paper_case
//       parameters: [cyl1, cub1, cyl2]       # object variables of the plan, in order
//       disjuncts: 2                         # of the precondition (the generalization factor)
//       pre: "(on(?cyl1,tray) ^ ...) v (...)"
//       post: "position(?cyl1,(-68 240 530)) ^ ..."
//       groups:                              # what execution needs to recompute BO frames
//         - plan: paper_case_OG1
//           role: intended                   # intended | conditioned | loop
//           object: cyl1                     # the variable standing for the gripped object
//           type: cylinder
//           grasp_offset: [0, 0, 0.02]       # TCP at the grip minus the object's reference point,
//           m place: [-0.068, 0.24, 0.53]      # the object's reference point after the ungrip, m
//           place_support: shelf9            # what it rested on / in there
//           place_meaning: point             # optional (issue 16): point | free | on_top |
//                                            # next_to; absent: the place of its
//                                            # in/position literal (before 16)
//           place_reference: shelf9          # free: the support/compartment; on_top, next_to:
//                                            # previous
//           place_offset: [0, 0, 0]          # on_top: release point minus the reference's top;
//                                            # next_to: minus the reference's reference point
//
// Which symbols are objects: the movable objects of the demonstration's world (supports,
// containers and compartments such as tray and shelf9 stay constants: they are the fixed
// workcell the plan was demonstrated in).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/core/safe_path.h"
#include "framework/core/yaml_archive.h"
#include "framework/induction/induce.h"
#include "framework/language/operator.h"

namespace rpd::induction {

struct KnowledgeGroup {
  std::string plan;
  std::string role;
  std::string object;
  std::string type;
  Eigen::Vector3d grasp_offset = Eigen::Vector3d::Zero();
  Eigen::Vector3d place = Eigen::Vector3d::Zero();
  std::string place_support;
  /// What the place means (dialog::PlaceMeaning): "point", "free", "on_top", "next_to"; empty: as
  /// before issue 16 (the compartment of an in literal of the postcondition, else its position,
  /// else `place`).
  std::string place_meaning;
  std::string place_reference;
  Eigen::Vector3d place_offset = Eigen::Vector3d::Zero();

  /// The demonstrated object's yaw about world z when it was gripped and after the ungrip
  /// (radians; world::YawOf). Execution turns the tool to grasp a turned part as demonstrated
  /// and to place it with the demonstrated yaw (framework/execution/instantiation.h, GraspYaw).
  double pick_yaw = 0.0;
  double place_yaw = 0.0;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("plan", &plan, core::Required{});
    a->Visit("role", &role, core::OneOf{{"intended", "conditioned", "loop"}});
    a->Visit("object", &object, core::Doc{"variable (without '?') or constant of the object"});
    a->Visit("type", &type);
    a->Visit("grasp_offset", &grasp_offset, core::Doc{"TCP minus object reference point, metres"});
    a->Visit("place", &place, core::Doc{"object reference point after the ungrip, metres"});
    a->Visit("place_support", &place_support);
    a->Visit("place_meaning", &place_meaning,
             core::OneOf{{"", "point", "free", "on_top", "next_to"}});
    a->Visit("place_reference", &place_reference);
    a->Visit("place_offset", &place_offset,
             core::Doc{"on_top: release point minus the reference's top centre; next_to: release "
                       "point minus the reference's reference point, metres"});

    a->Visit("pick_yaw", &pick_yaw, core::Doc{"object yaw at the grip, radians (default 0)"});
    a->Visit("place_yaw", &place_yaw,
             core::Doc{"object yaw after the ungrip, radians (default 0)"});
  }
};

/// Whether `name` can name a stored plan: a letter, then letters, digits or '_'.
bool IsPlanName(const std::string& name);

struct KnowledgeEntry {
  std::string name;
  std::string file;
  std::string scenario;
  std::vector<std::string> parameters;
  int disjuncts = 0;
  std::string pre;
  std::string post;
  std::vector<KnowledgeGroup> groups;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &name, core::Required{});
    a->Visit("file", &file, core::Required{});
    // both name files inside the knowledge base: never a path
    if (a->reading() && !IsPlanName(name)) {
      a->Fail("name", fmt::format("expected a plan name (a letter, then letters, digits or _); "
                                  "got '{}'",
                                  name));
    }
    if (a->reading() && !core::IsPlainName(file)) {
      a->Fail("file", fmt::format("expected a file name in the knowledge base ({}); got '{}'",
                                  core::PlainNameRule(), file));
    }
    a->Visit("scenario", &scenario);
    a->Visit("parameters", &parameters);
    a->Visit("disjuncts", &disjuncts, core::Range{0, 1e9});
    a->Visit("pre", &pre);
    a->Visit("post", &post);
    a->Visit("groups", &groups);
  }
};

struct KnowledgeIndex {
  std::string format = "rpd-knowledge-base";
  int version = 1;
  std::vector<KnowledgeEntry> plans;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("format", &format, core::OneOf{{"rpd-knowledge-base"}});
    a->Visit("version", &version, core::Range{1, 1});
    a->Visit("plans", &plans);
  }
};

/// A plan made storable: objects replaced by variables, group plans renamed NAME_OGk with their
/// variables as parameters, calls passing them.
struct StoredPlan {
  language::PlanFile file;  // file.plans[0] is the plan NAME
  KnowledgeEntry entry;
};

/// Builds the stored form of an induced plan. `world` is the demonstration's initial world (its
/// movable objects are the symbols replaced). Throws rpd::DataError for a name that is not an
/// identifier (a letter, then letters, digits or '_').
StoredPlan MakeStoredPlan(const InducedPlan& plan, const world::World& world,
                          const std::string& name, const std::string& scenario = "");

class KnowledgeBase {
 public:
  /// Opens (or, when absent, starts) the knowledge base in `directory`. Reads index.yaml strictly
  /// when it exists (throws rpd::ConfigError / ParseError / IoError).
  explicit KnowledgeBase(std::string directory);

  const std::string& directory() const { return directory_; }
  const std::vector<KnowledgeEntry>& entries() const { return index_.plans; }
  /// nullptr when absent.
  const KnowledgeEntry* Find(const std::string& name) const;

  /// Writes NAME.plan and the updated index (atomically; an entry of the same name is replaced).
  /// Throws rpd::IoError.
  void Store(const StoredPlan& plan);

  /// The plan file of entry `name`, parsed (throws rpd::DataError for an unknown name,
  /// rpd::ParseError / IoError for a damaged file).
  language::PlanFile Load(const std::string& name) const;
  /// Every plan of every entry (for resolving macro calls).
  language::PlanFile Library() const;
  /// The stored plan as a macro step: a call of NAME with its parameters as arguments and its
  /// pre/postcondition (substitute other arguments to bind it). Throws rpd::DataError when absent.
  language::Operator Macro(const std::string& name) const;

 private:
  std::string directory_;
  KnowledgeIndex index_;
};

}  // namespace rpd::induction
