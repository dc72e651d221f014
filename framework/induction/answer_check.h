#pragma once

// Checks of the dialog's answers against the demonstration and the earlier answers (issue 16,
// item 4), before the induction uses them. Each check returns the empty string when the answer
// may be used, else the reason it may not; Induce passes them to dialog::Session::AskChecked,
// which asks again with the reason (at most SessionOptions::max_reasks times) and refuses when the
// last answer still fails.
//
// Intention (one group, its object O):
//  - reached: when atoms are chosen, at least one is a relation of O (position, on, in, ...; not
//    its type, not a space) that did not hold in the demonstration's initial world: atoms that
//    held before it began, or only the space O left, are not what the demonstration reached;
//  - whole place: a chosen position of O comes with the offered on/in relations of O (they hold
//    wherever the demonstration put O), and a chosen relation of O with its offered type (the
//    demonstration put an object of that type there);
//  - variables (also criterion): see below.
// Criterion (one kept group, its object O):
//  - holds: the kept relational literals, generalized by the earlier answers and this one, hold
//    for O in the world just before its group (the demonstration's grip), O bound to itself;
//    when O is a variable (of this or an earlier answer), the kept literals mention it (else the
//    plan could not choose the object);
//  - grip frame: grip_frame(O, F) fixes where O is gripped, so it may be kept only when O's
//    position is kept as a constant (not dropped, not a variable of this or an earlier answer);
//  - variables.
// Variables (intention and criterion): a constant made a variable must be something the plan
// chooses anew in each world: an object of the world, a support or compartment, or a position
// where the demonstration gripped an object (a group's start position). Not a type, not a
// position the demonstration only put an object at (the plan's motions go there), not a grip
// measurement (a number, a frame). And consistent with the earlier answers: one constant, one
// variable; one variable, one constant (within the language's tolerance).
// Loop (accepted): the condition parses, and it covers the demonstrated iterations: `while C`:
// C holds in the world before each looped group; `repeat ... until C`: C does not hold after any
// looped group but the last (else the loop would stop before the demonstration did). And it
// agrees with the earlier intention answers: `while C` must not hold for the object of a group
// the answers made needless (dropped), standing where that group found it (the plan does not
// run that group, so the object stays there and the loop would move it too).
// Place (one kept group k, its object O released onto / into S, in the world just after group k):
//  - free on R: R is S;
//  - on_top of previous: S is the object the group before released (q.previous);
//  - next_to previous: there is such an object P, it rests on / in S too (the same support or
//    compartment), and O's footprint lies within world::kNextToDistance of P's
//    (world::FootprintGap): a release that is not beside P contradicts the meaning.
//
// Adding a question type: add a method `std::string NAME(const Q&, const
// A&) const` here, documented above, and pass it to Session::AskChecked where Induce asks the
// question (see framework/dialog/session.h for the session side). A question that makes a
// position variable on purpose (a place meaning: any free place) registers it with
// AllowVariable, so the variables check accepts it afterwards.

#include <string>
#include <utility>
#include <vector>

#include "framework/dialog/question.h"
#include "framework/induction/forward_trace.h"
#include "framework/language/term.h"
#include "framework/trace/bo_sequence.h"
#include "framework/world/world.h"

namespace rpd::induction {

/// The constants the dialog made variables so far, in the order named (constant, name).
using NamedConstants = std::vector<std::pair<language::Term, std::string>>;

class AnswerChecker {
 public:
  /// `initial` and `forward` (the successful forward trace of `bos` from `initial` with
  /// `options`) must outlive the checker. Replays the forward trace group by group for the worlds
  /// between groups (throws rpd::DataError if a replay fails, which a successful trace excludes).
  AnswerChecker(const world::World& initial, const std::vector<trace::DemoBo>& bos,
                const ForwardTrace& forward, const ForwardOptions& options);

  std::string Intention(const dialog::IntentionQuestion& q, const dialog::IntentionAnswer& a,
                        const NamedConstants& earlier) const;
  std::string Criterion(const dialog::CriterionQuestion& q, const dialog::CriterionAnswer& a,
                        const NamedConstants& earlier) const;
  /// `dropped`: the groups the earlier answers made needless (GroupRole::kSuperfluous).
  std::string Loop(const dialog::LoopQuestion& q, const dialog::LoopAnswer& a,
                   const std::vector<int>& dropped = {}) const;
  std::string Place(const dialog::PlaceQuestion& q, const dialog::PlaceAnswer& a) const;

  /// Accepts `constant` as a variable from now on (a question that generalizes it on purpose).
  void AllowVariable(const language::Term& constant);

  /// The world before group k (k = groups: after the last).
  const world::World& WorldBefore(int k) const { return worlds_.at(static_cast<size_t>(k)); }

 private:
  std::string Variables(const std::vector<language::Term>& constants,
                        const std::vector<dialog::VariableChoice>& choices,
                        const NamedConstants& earlier) const;

  const world::World& initial_;
  const ForwardTrace& forward_;
  world::RelationOptions relations_;
  std::vector<world::World> worlds_;         // before each group, then the final world
  std::vector<language::Term> grip_places_;  // the groups' start positions
  std::vector<language::Term> allowed_;      // AllowVariable
};

}  // namespace rpd::induction
