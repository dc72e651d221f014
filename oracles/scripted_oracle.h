#pragma once

// The scripted oracle: answers read from a YAML answers file (for regression tests), e.g. the
// seed's Figure 11 for paper_case (tests/data/induction/paper_case_answers.yaml):
//
//   segmentation: {accept: true}              # optional; default: accept
//   # or edits of the proposal (BO numbers 1-based, samples 0-based; framework/dialog/review.h):
//   # segmentation:
//   #   accept: false
//   #   edits:
//   #     - {edit: relabel, bo: 3, kind: grip}
//   #     - {edit: delete, bo: 5}
//   #     - {edit: insert, bo: 7, kind: approach, first: 40, last: 52}   # before BO 7
//   #     - {edit: move, bo: 9, to: 88}           # the first sample of BO 9
//   #     - {edit: move, end: true, to: 400}      # the last sample of the last BO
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
//   places:                                   # optional (issue 16); a group without an entry:
//     - {group: OG2, meaning: free}           # point (the proposal); point | free | on_top |
//                                             # next_to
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

#include <fmt/format.h>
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
/// One scripted segmentation edit (the format above).
struct ScriptedEdit {
  std::string edit = "relabel";
  std::optional<int> bo;
  bool end = false;
  std::optional<std::string> kind;
  std::optional<int> first;
  std::optional<int> last;
  std::optional<int> to;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("edit", &edit, core::Required{}, core::OneOf{{"relabel", "insert", "delete", "move"}},
             core::Doc{"the kind of edit"});
    a->Visit("bo", &bo, core::Range{1, 1e9},
             core::Doc{"the BO (1-based; insert: the BO the new one goes before)"});
    a->Visit("end", &end, core::Doc{"move: the last sample of the last BO"});
    a->Visit("kind", &kind, core::OneOf{trace::BoNames()}, core::Doc{"relabel, insert: the kind"});
    a->Visit("first", &first, core::Range{0, 1e9}, core::Doc{"insert: first sample"});
    a->Visit("last", &last, core::Range{0, 1e9}, core::Doc{"insert: last sample"});
    a->Visit("to", &to, core::Range{0, 1e9}, core::Doc{"move: the boundary's new sample"});
    if (!a->reading()) return;
    const auto need = [&](bool present, const char* key) {
      if (!present) a->Fail(key, fmt::format("required key for a {} edit is missing", edit));
    };
    if (edit == "move") {
      if (end == bo.has_value()) {
        a->Fail("bo", "expected either bo (the BO whose start moves) or end: true for a move");
      }
      need(to.has_value(), "to");
    } else {
      need(bo.has_value(), "bo");
    }
    if (edit == "relabel" || edit == "insert") need(kind.has_value(), "kind");
    if (edit == "insert") {
      need(first.has_value(), "first");
      need(last.has_value(), "last");
    }
  }
};
struct ScriptedSegmentation {
  bool accept = true;
  std::vector<ScriptedEdit> edits;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("accept", &accept);
    a->Visit("edits", &edits);
    if (a->reading() && !accept && edits.empty()) {
      a->Fail("edits", "expected the edits of the proposal (accept: false); got none");
    }
  }
};
struct ScriptedPlace {
  std::string group;
  std::string meaning = "point";
  int attempt = 1;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("group", &group, core::Required{});
    a->Visit("attempt", &attempt, core::Range{1, 1e6},
             core::Doc{"which ask this entry answers: 1 the first, 2 the first re-ask, ...; "
                       "later asks reuse the entry of the highest attempt below them"});
    a->Visit("meaning", &meaning, core::Required{},
             core::OneOf{{"point", "free", "on_top", "next_to"}});
  }
};
struct AnswersFile {
  std::optional<ScriptedSegmentation> segmentation;
  std::vector<ScriptedIntention> intention;
  std::vector<ScriptedCriterion> criteria;
  std::vector<ScriptedLoop> loops;
  std::vector<ScriptedPlace> places;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("segmentation", &segmentation);
    a->Visit("intention", &intention);
    a->Visit("criteria", &criteria);
    a->Visit("loops", &loops);
    a->Visit("places", &places);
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
  dialog::PlaceAnswer Answer(const dialog::PlaceQuestion& q) override;

 private:
  std::string file_;
  YAML::Node root_;
  AnswersFile answers_;
  double tolerance_;
  std::map<std::string, NamedConstant> names_;  // variable name -> the constant it was given to
};

}  // namespace rpd::oracles
