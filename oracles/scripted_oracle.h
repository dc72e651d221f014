#pragma once

// The scripted oracle: answers read from a YAML answers file (for regression tests), e.g. the
// seed's Figure 11 for paper_case (tests/data/induction/paper_case_answers.yaml):
//
//   segmentation: {accept: true}              # optional; default: accept
//   intention:                                # one entry per group asked (every group)
//     - group: OG1
//       select: ["position(cyl1,(-68 240 530))", "in(cyl1,shelf9)", "type(cyl1,cylinder)"]
//       reject: ["space(cylinder,(220 225 460))"]   # optional: explicitly not intended
//       variables: [{constant: "cyl1", name: c}]    # optional
//     - {group: OG2, select: []}
//   criteria:                                 # one entry per kept group
//     - group: OG1
//       keep: ["on(cyl1,tray)", "type(cyl1,cylinder)"]
//       drop: ["grip_counts(cyl1,2692)"]      # optional: explicitly dropped
//       variables: [{constant: "(220 225 460)", name: p1}]
//   loops:
//     - {groups: [OG1, OG2, OG3], accept: true, kind: repeat, condition: "not on(?x,tray)"}
//
// Re-asks (an answer that failed its check, dialog::Session::AskChecked): an entry may carry
// `attempt: N` (default 1): it answers the N-th ask of its question (2: the first re-ask). An ask
// uses the entry of its group (loop: groups) with the highest attempt not above its own, so an
// entry without later ones answers every re-ask the same way (a user who insists).
//
// Reading is strict (core archive): unknown keys, wrong types: `FILE:LINE:COL: key: ...`. When a
// question is asked, its entry is checked against what the question offers; rpd::ConfigError
// naming FILE:LINE:COL of the offending item for: an atom, literal or constant that was not
// offered (the message lists what was); text that is not one literal / term of the planning
// language; contradictory answers (an item both selected and rejected, kept and dropped, listed
// twice, a constant given two names, two constants given one name, also across questions, a group
// answered by two entries for the same attempt); and "FILE: no answer for the intention question
// about OG3 (cub2)" when an asked question has no entry.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "framework/core/yaml_archive.h"
#include "framework/dialog/oracle.h"
#include "framework/language/term.h"
#include "framework/trace/bo_kind.h"

namespace rpd::oracles {

struct ScriptedVariable {
  std::string constant;
  std::string name;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("constant", &constant, core::Required{}, core::Doc{"a constant, text format"});
    a->Visit("name", &name, core::Required{}, core::Doc{"variable name, without '?'"});
  }
};
struct ScriptedIntention {
  std::string group;
  std::vector<std::string> select;
  std::vector<std::string> reject;
  std::vector<ScriptedVariable> variables;
  int attempt = 1;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("group", &group, core::Required{}, core::Doc{"OG1, OG2, ..."});
    a->Visit("attempt", &attempt, core::Range{1, 1e6},
             core::Doc{"which ask this entry answers: 1 the first, 2 the first re-ask, ...; "
                       "later asks reuse the entry of the highest attempt below them"});
    a->Visit("select", &select, core::Required{}, core::Doc{"intended atoms"});
    a->Visit("reject", &reject, core::Doc{"atoms explicitly not intended"});
    a->Visit("variables", &variables);
  }
};
struct ScriptedCriterion {
  std::string group;
  std::vector<std::string> keep;
  std::vector<std::string> drop;
  std::vector<ScriptedVariable> variables;
  int attempt = 1;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("group", &group, core::Required{});
    a->Visit("attempt", &attempt, core::Range{1, 1e6},
             core::Doc{"which ask this entry answers: 1 the first, 2 the first re-ask, ...; "
                       "later asks reuse the entry of the highest attempt below them"});
    a->Visit("keep", &keep, core::Required{}, core::Doc{"literals of the criterion that stay"});
    a->Visit("drop", &drop, core::Doc{"literals explicitly dropped"});
    a->Visit("variables", &variables);
  }
};
struct ScriptedLoop {
  std::vector<std::string> groups;
  bool accept = true;
  std::string kind = "repeat";
  std::string condition;
  int attempt = 1;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("groups", &groups, core::Required{});
    a->Visit("attempt", &attempt, core::Range{1, 1e6},
             core::Doc{"which ask this entry answers: 1 the first, 2 the first re-ask, ...; "
                       "later asks reuse the entry of the highest attempt below them"});
    a->Visit("accept", &accept);
    a->Visit("kind", &kind, core::OneOf{{"while", "repeat"}});
    a->Visit("condition", &condition);
  }
};
struct ScriptedReviewItem {
  std::string kind;
  int first = -1;
  int last = -1;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind, core::Required{}, core::OneOf{trace::BoNames()});
    a->Visit("first", &first);
    a->Visit("last", &last);
  }
};
struct ScriptedSegmentation {
  bool accept = true;
  std::vector<ScriptedReviewItem> corrected;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("accept", &accept);
    a->Visit("corrected", &corrected);
    if (a->reading() && !accept && corrected.empty()) {
      a->Fail("corrected", "expected the corrected BO sequence (accept: false); got none");
    }
  }
};
struct AnswersFile {
  std::optional<ScriptedSegmentation> segmentation;
  std::vector<ScriptedIntention> intention;
  std::vector<ScriptedCriterion> criteria;
  std::vector<ScriptedLoop> loops;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("segmentation", &segmentation);
    a->Visit("intention", &intention);
    a->Visit("criteria", &criteria);
    a->Visit("loops", &loops);
  }
};

struct ScriptedOracleOptions {
  std::string answers;  // path of the answers file
  double position_tolerance = 0.002;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("answers", &answers, core::Doc{"path of the YAML answers file"});
    a->Visit("position_tolerance", &position_tolerance, core::Range{0.0, 1.0},
             core::Doc{"metres within which a written position names an offered one"});
  }
};

/// A constant an answer named, and where (FILE:LINE:COL).
struct NamedConstant {
  language::Term constant;
  std::string where;
};

class ScriptedOracle : public dialog::Oracle {
 public:
  /// Reads the file (throws rpd::IoError, ParseError, ConfigError).
  explicit ScriptedOracle(const ScriptedOracleOptions& options);
  /// From text; `file_name` is used in messages.
  ScriptedOracle(std::string_view text, std::string file_name, double position_tolerance = 0.002);

  std::string name() const override { return "scripted"; }
  dialog::SegmentationAnswer Answer(const dialog::SegmentationQuestion& q) override;
  dialog::IntentionAnswer Answer(const dialog::IntentionQuestion& q) override;
  dialog::CriterionAnswer Answer(const dialog::CriterionQuestion& q) override;
  dialog::LoopAnswer Answer(const dialog::LoopQuestion& q) override;

 private:
  std::string file_;
  YAML::Node root_;
  AnswersFile answers_;
  double tolerance_;
  std::map<std::string, NamedConstant> names_;  // variable name -> the constant it was given to
};

}  // namespace rpd::oracles
