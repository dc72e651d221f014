#pragma once

// The induction (seed section 3.2; DESIGN.md section 10): from a demonstration's BO sequence and
// its initial world to a generalized plan, asking an oracle through a dialog::Session:
//   0. segmentation review (only for segmented input, when `review_segmentation` is set);
//   1. object groups; 2. forward trace (framework/induction/forward_trace.h);
//   3. intention: each group's postcondition atoms that last to the end of the demonstration
//      (those in the demonstration's postcondition) are offered; the oracle picks the intended
//      ones (and may turn constants into variables);
//   4. backward trace, exactly the seed's determine-branches (BackwardTrace below);
//   5. object selection criteria: per kept group, the tightest criterion is offered; dropped
//      relational literals are removed from the plan's precondition (every disjunct), constants
//      the oracle names become variables everywhere in the plan;
//   6. loops: runs of consecutive unconditioned groups with the same BO structure whose
//      pre/postconditions anti-unify (same predicates in the same order) are offered as a loop;
//      the oracle accepts (while / repeat and the end condition) or rejects;
//   7. places (issue 16): per kept group (a loop's body once), what its release place means:
//      the demonstrated point, any free place on/in its support, or on top of the object the
//      group before it released (offered when it was released onto that object). Stored with
//      the plan's group data (KnowledgeGroup), not in the plan text.
// The result is a language::PlanFile: plans[0] is the plan (pre = the final UPreC, post = the
// intention, body: calls of the group plans OG1..., `if C then OGk` for conditioned groups,
// `repeat OGk until C` / `while C do OGk` for loops); then one plan per kept group (named OGk, one
// parameter per object variable is not used: group plans name their objects as the main plan
// does), whose body is its BOs, each annotated with its pre/postcondition.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/dialog/session.h"
#include "framework/induction/bo_sequence.h"
#include "framework/induction/forward_trace.h"
#include "framework/language/operator.h"
#include "framework/trace/bo_sequence.h"
#include "framework/trace/trace.h"
#include "framework/world/world.h"

namespace rpd::induction {

/// What the backward trace decided for a group.
enum class GroupRole { kIntended, kConditioned, kSuperfluous };
std::string_view GroupRoleName(GroupRole role);

/// The seed's determine-branches over the groups' fused effects.
struct BackwardResult {
  std::vector<GroupRole> roles;                 // one per group
  std::vector<language::Condition> conditions;  // branch condition per group (true if none)
  language::Condition precondition;             // the final UPreC
  language::Condition unsatisfied_intention;    // the final UI (empty conjunction: all met)
};
/// I = `intention`, UI := I, UPreC := true; for each group from the last to the first (pre and
/// post of group k: effects[k].pre and effects[k].Post()):
///   Meets(post, UI)    -> intended:    UI := UI - post; UPreC := pre ^ (UPreC - post)
///   Meets(post, UPreC) -> conditioned: BC := not (MetLiterals(post, UPreC));
///                                      UPreC := UPreC v ((UPreC - post) ^ pre)
///   otherwise          -> superfluous (dropped).
/// `-`, Meets and MetLiterals use `match` (its space_overlap: the world's region overlap).
/// Literal order (deterministic, the seed's Figure 13): an intended group's precondition comes
/// first (pre ^ (UPreC - post)); a conditioned group's comes after the later groups' requirements
/// ((UPreC - post) ^ pre), so Figure 13's second disjunct lists cyl1's, cyl2's, then cub1's
/// literals. Throws rpd::DataError when the DNF exceeds language::kMaxDisjuncts.
BackwardResult BackwardTrace(const std::vector<Effects>& effects,
                             const language::Conjunction& intention,
                             const language::MatchOptions& match);

struct InductionOptions {
  world::RelationOptions relations;
  ForwardOptions forward;  // its `relations` is overwritten by `relations`
  /// Ask the segmentation review first (set for input from a segmenter).
  bool review_segmentation = false;
  /// Ask for object selection criteria (step 5).
  bool ask_criteria = true;
  /// Look for loops (step 6).
  bool detect_loops = true;
  /// Ask what each release place means (step 7); without it every place is the demonstrated
  /// point.
  bool ask_places = true;
  /// Check each answer against the demonstration and the earlier answers before it is used
  /// (framework/induction/answer_check.h); a failed check re-asks (dialog::SessionOptions::
  /// max_reasks bounds the re-asks), and the induction refuses when the bound is reached.
  bool check_answers = true;
  /// Shortest run of groups offered as a loop.
  int min_loop_groups = 2;
  /// Name of the induced plan.
  std::string plan_name = "demonstration";
};

/// A loop the oracle confirmed.
struct InducedLoop {
  std::vector<int> groups;  // 0-based, consecutive
  std::string kind;         // "while" or "repeat"
  language::Condition condition;
  std::string body_plan;  // name of the generalized group plan (the first group's name)
};

/// What a group's release place means (step 7).
struct PlaceChoice {
  dialog::PlaceMeaning meaning;  // point / free on REF / on_top of previous / next_to previous
  /// on_top: the demonstrated release point minus the top centre of the object it was put on
  /// (the reference point of that object with z at its top); next_to: minus the reference point
  /// of the object placed before it (where that group released it), metres.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

/// Everything the induction produced.
struct InducedPlan {
  language::PlanFile plans;                            // plans[0]: the plan; then the group plans
  language::Conjunction intention;                     // I, after generalization
  language::Condition precondition;                    // PreC(plan), after generalization
  std::vector<GroupRole> roles;                        // per group
  std::vector<language::Condition> branch_conditions;  // per group (after generalization)
  std::vector<InducedLoop> loops;
  /// Per group: what its release place means (point where not asked).
  std::vector<PlaceChoice> places;
  /// Per group: the term standing for its object in the plan (the object or a variable).
  std::vector<language::Term> object_terms;
  /// Constant -> variable replacements made by the dialog (text of the constant -> name).
  std::map<std::string, std::string> variables;
  /// The BO sequence the plan was induced from: the input, or what the segmentation review made
  /// of it (source "review" when it corrected it).
  trace::BoSequence sequence;
  /// The segmentation review's edits of the input's BOs (empty: accepted or not reviewed) and the
  /// number of BOs it showed (0: not reviewed).
  std::vector<dialog::SegmentationEdit> review_edits;
  int reviewed_bos = 0;
  ForwardTrace forward;  // groups, effects and the demonstration's postcondition

  const language::Operator& main() const { return plans.plans.front(); }
};

/// An expected outcome: ok, or why no plan was induced (not segmentable, no object at a grip, the
/// dialog refused: "the dialog refused: intention OG3 (cub2): no answer passed its check ...").
struct InductionResult {
  bool ok = false;
  std::string reason;
  InducedPlan plan;
};

/// Runs the whole induction on `sequence` (the review shows its BOs in Figure 8 form,
/// trace::FormatBo). `segmented_trace`, when given, is the trace the BOs were segmented from: the
/// review's edits (dialog::ApplyEdits) are applied to the BOs' spans, BOs whose span stays keep
/// their instantiation (a relabelled one only changes kind), the others are re-instantiated from
/// the trace's samples (SequenceFromSpans); without the trace only relabels may be made. Throws
/// what the session throws (oracle input errors, invalid answers: rpd::DataError / ParseError /
/// IoError) and rpd::ParseError when a loop answer's condition is not in the text format.
InductionResult Induce(const world::World& initial, const trace::BoSequence& sequence,
                       dialog::Session& session, const InductionOptions& options = {},
                       const trace::Trace* segmented_trace = nullptr);

/// The seed's Figure 12 form of the plan body: "OG1 ; if not space(cylinder,(-70 180 530)) then
/// OG2 ; OG4".
std::string FormatPlanOutline(const InducedPlan& plan);
/// The seed's Figure 13 form of the precondition: one disjunct per line, "v " between them.
std::string FormatPrecondition(const InducedPlan& plan);
/// The seed's Figure 10: the demonstration's postcondition (the fused lasting adds), one line.
std::string FormatDemonstrationPostcondition(const InducedPlan& plan);

}  // namespace rpd::induction
