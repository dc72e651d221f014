#pragma once

// The questions the induction asks and the answers an Oracle gives (DESIGN.md section 9):
//  - segmentation review: here is the BO sequence found by a segmenter, correct it;
//  - intention: here are the postcondition atoms of one object group, which did you intend (and
//    which constants of them may become variables);
//  - object selection criterion: here is the tightest criterion of the object gripped in a group,
//    which literals may go, which constants become variables;
//  - loop: these consecutive groups look like repetitions; a loop? while or repeat, until when?
//  - place: here is where the object of a group was released; what does that place mean: this
//    exact point, any free place on/in its support, or on top of the object placed before?
// Every question offers numbered items (0-based in memory, shown 1-based to people); an answer
// refers to offered items by index. Answers are checked against their question by the Session
// (framework/dialog/session.h): an index that was not offered is an rpd::DataError.

#include <optional>
#include <string>
#include <vector>

#include "framework/language/condition.h"
#include "framework/language/term.h"
#include "framework/trace/bo_kind.h"

namespace rpd::dialog {

/// The kinds of question, named "segmentation", "intention", "criterion", "loop", "place" in files.
enum class QuestionKind { kSegmentation, kIntention, kCriterion, kLoop, kPlace };
std::string_view QuestionKindName(QuestionKind kind);
/// Every kind's name, in enum order (what a transcript's `kind` may be).
std::vector<std::string> QuestionKindNames();

/// How often a question has been asked: the Session sets it when it asks again because the
/// previous answer failed its check (framework/dialog/session.h, Session::AskChecked). Oracles
/// may use it: the noisy one draws a fresh answer per attempt, the console shows the reason, the
/// scripted one reads the entry for that attempt.
struct Reask {
  int attempt = 0;     ///< 0: the first ask; n: the n-th re-ask
  std::string reason;  ///< why the previous answer was not used (empty on the first ask)
};

/// One BO of a segmentation as the review shows it: its kind and its span of trace samples
/// (inclusive; -1 when unknown).
struct ReviewItem {
  trace::BoKind kind = trace::BoKind::kTransfer;
  int first = -1;
  int last = -1;
  bool operator==(const ReviewItem&) const = default;
};

/// "Here is the BO sequence; correct it."
struct SegmentationQuestion {
  std::vector<ReviewItem> items;
  /// One line per item in the seed's Figure 8 form (for display), same size as `items`.
  std::vector<std::string> lines;
  /// The trace's sampling rate (Hz; 0: unknown), for boundary tolerances in seconds.
  double sample_rate_hz = 0.0;
  Reask reask;
};
/// One edit of a segmentation review (semantics: framework/dialog/review.h).
enum class EditKind { kRelabel, kInsert, kDelete, kMove };
inline constexpr int kEditKinds = 4;
struct SegmentationEdit {
  EditKind kind = EditKind::kRelabel;
  /// relabel, delete: the BO; insert: the new BO goes before this BO (n: at the end); move: the
  /// boundary (0..n: the first sample of BO index; n: the last sample of the last BO).
  int index = 0;
  /// relabel, insert: the BO kind.
  trace::BoKind bo = trace::BoKind::kTransfer;
  /// insert: the new BO's span of samples (inclusive); move: `first` is the boundary's new sample.
  int first = -1;
  int last = -1;
  bool operator==(const SegmentationEdit&) const = default;
};
/// Accept, or the edits that correct the proposal (relabel, insert, delete, move a boundary;
/// framework/dialog/review.h; applied with ApplyEdits).
struct SegmentationAnswer {
  bool accept = true;
  std::vector<SegmentationEdit> edits;  // when !accept
};

/// "Here are the postcondition atoms of group `group` (OG1, ...); which did you intend?"
struct IntentionQuestion {
  int group = 0;                         // 0-based group index
  std::string group_name;                // "OG1"
  std::string object;                    // the object manipulated by the group
  std::vector<language::Literal> atoms;  // the offered atoms (positive literals)
  /// Constants occurring in the atoms that could become variables (object names, positions).
  std::vector<language::Term> constants;
  /// A variable name proposed for each constant (same size as `constants`, without '?').
  std::vector<std::string> suggested_names;
  Reask reask;
};
/// A constant that becomes a variable.
struct VariableChoice {
  int constant = 0;      // index into the question's `constants`
  std::string variable;  // variable name without '?'
  bool operator==(const VariableChoice&) const = default;
};
struct IntentionAnswer {
  std::vector<int> selected;  // indices into atoms, increasing, unique
  std::vector<VariableChoice> variables;
};

/// "Here is the tightest object selection criterion of the object gripped in group `group`."
struct CriterionQuestion {
  int group = 0;
  std::string group_name;
  std::string object;
  /// The criterion's literals: sensor literals grip_counts(O,n) and grip_frame(O,(x,y,z)) first,
  /// then every relation of the object at the grip (type, on/in, position).
  std::vector<language::Literal> literals;
  std::vector<language::Term> constants;     // constants that could become variables
  std::vector<std::string> suggested_names;  // one per constant, without '?'
  Reask reask;
};
struct CriterionAnswer {
  std::vector<int> keep;  // indices into literals, increasing, unique
  std::vector<VariableChoice> variables;
};

/// "Groups first..last look like repetitions of one group; a loop?"
struct LoopQuestion {
  std::vector<int> groups;               // consecutive 0-based group indices
  std::vector<std::string> group_names;  // "OG1", ...
  std::string body;                      // the generalized body, in the text format (for display)
  std::string proposal;                  // the proposed end condition (text format), may be empty
  std::string object_type;
  Reask reask;
};
struct LoopAnswer {
  bool accept = false;
  std::string kind = "repeat";  // "while" or "repeat"
  /// while: the go-on condition; repeat: the end condition (text format, may hold variables).
  std::string condition;
};

/// What a release place means (issue 16):
///   point   the demonstrated point itself (the seed: a constant place);
///   free    any free place on/in `reference`, the support or compartment the object rested on /
///           in after the release (a compartment bound by a loop counts as the same meaning);
///   on_top  on top of the object `reference` names, "previous": the object the group run before
///           released (the tower's current top), at the demonstrated offset from it;
///   next_to beside the object `reference` names, "previous" (as for on_top), on the support it
///           stands on, at the demonstrated horizontal offset from it (world::kNextToDistance
///           says how near "beside" is).
struct PlaceMeaning {
  std::string kind = "point";
  std::string reference;  // empty for point
  bool operator==(const PlaceMeaning&) const = default;
};
/// "point", "free on tray", "on_top of previous", "next_to previous" (for display and
/// transcripts).
std::string FormatPlaceMeaning(const PlaceMeaning& meaning);

/// "Group `group` released `object` at `place`, resting on/in `support`; what does that place
/// mean?" options[0] is always point (the proposal).
struct PlaceQuestion {
  int group = 0;
  std::string group_name;
  std::string object;
  language::Term place;  // the release place (a position)
  std::string support;   // what the object rested on / in there
  /// The object the group before it released ("previous" of on_top / next_to; empty: none)
  std::string previous;
  std::vector<PlaceMeaning> options;
  Reask reask;
};
struct PlaceAnswer {
  int choice = 0;  // index into options
};

}  // namespace rpd::dialog
