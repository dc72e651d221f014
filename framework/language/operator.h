#pragma once

// Operators of the planning language (seed section 3): the five basic operations (BOs), the
// control operators if-then-else, while and repeat, plans (named sequences, also used as operators
// inside other plans: the induction's object groups OG1, OG2, ... are plans) and calls of plans.
// Every operator is STRIPS-like: a precondition that must hold to apply it and a postcondition that
// holds afterwards (both default to true).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "framework/language/condition.h"
#include "framework/language/term.h"
#include "framework/trace/bo_kind.h"

namespace rpd::language {

/// One basic operation (its kind: trace::BoKind, the one BO enum of rpd, shared with the trace
/// and the BO sequence).
///  - approach(s, d), depart(s, d), transfer(s, d): `source` and `destination` are frames
///    (Term::Kind::kFrame) or variables standing for frames.
///  - grip(O), ungrip(O): O is given by any non-empty combination, printed in this order, of
///    `object` (a symbol or a variable) with an optional `selection` condition (the object
///    selection criterion; true = none), `frame` (the TCP frame at the grip, from the analysis)
///    and `width_counts` (the gripper encoder reading in device units, seed: 2692 on a cylinder).
struct BasicOperation {
  trace::BoKind kind = trace::BoKind::kTransfer;
  Term source;
  Term destination;
  std::optional<Term> object;
  Condition selection;
  std::optional<Term> frame;
  std::optional<double> width_counts;

  static BasicOperation Motion(trace::BoKind kind, const Frame& source, const Frame& destination);
  static BasicOperation Grip(trace::BoKind kind, const Frame& frame, double width_counts);
  static BasicOperation GripObject(trace::BoKind kind, Term object, Condition selection = {});
  bool is_motion() const {
    return kind == trace::BoKind::kApproach || kind == trace::BoKind::kDepart ||
           kind == trace::BoKind::kTransfer;
  }
};

/// A node of a plan: a BO, a control operator, a plan definition or a call of a named plan.
struct Operator {
  enum class Kind { kBasic, kIf, kWhile, kRepeat, kPlan, kCall };

  Kind kind = Kind::kPlan;
  Condition pre;   // precondition (true by default)
  Condition post;  // postcondition (true by default)

  BasicOperation basic;             // kBasic
  Condition condition;              // kIf (branch condition), kWhile (loop while), kRepeat (until)
  std::vector<Operator> body;       // kPlan: the sequence; kIf: then; kWhile/kRepeat: loop body
  std::vector<Operator> else_body;  // kIf only (empty: no else)
  std::string name;                 // kPlan: its name; kCall: the called plan
  std::vector<std::string> params;  // kPlan: parameter variable names (without '?')
  std::vector<Term> args;           // kCall: arguments, one per parameter of the called plan
  int line = 0;                     // where the parser found it (1-based; 0: not parsed from text)
  int column = 0;

  static Operator Basic(BasicOperation bo);
  static Operator If(Condition condition, std::vector<Operator> then_body,
                     std::vector<Operator> else_body = {});
  static Operator While(Condition condition, std::vector<Operator> body);
  static Operator Repeat(std::vector<Operator> body, Condition until);
  static Operator Plan(std::string name, std::vector<Operator> body);
  static Operator Call(std::string name, std::vector<Term> args = {});
};

/// Structural equality (conditions as sets, terms with tolerance; source places ignored).
bool operator==(const BasicOperation& a, const BasicOperation& b);
bool operator==(const Operator& a, const Operator& b);

/// The plans of one file (or a knowledge base), in order.
struct PlanFile {
  std::vector<Operator> plans;  // each of Kind::kPlan

  /// The plan named `name`, or nullptr.
  const Operator* Find(std::string_view name) const;
};

/// An instantiated BO program: a flat list of BOs with concrete frames (input of translators).
using Program = std::vector<BasicOperation>;

/// A problem found by Validate, at the operator's place in the text it was parsed from (0:
/// unknown).
struct ValidationIssue {
  int line = 0;
  int column = 0;
  std::string message;
};

/// Checks a plan file: plan names unique and not reserved; every call names a plan of the file
/// (or of `known_plans`) with as many arguments as it has parameters; no plan calls itself
/// directly or indirectly; grip/ungrip have an object, a frame or a width; motions have frames or
/// variables as source and destination. Returns the problems found (empty: valid).
std::vector<ValidationIssue> Validate(const PlanFile& file,
                                      const std::vector<std::string>& known_plans = {});

/// Flattens a plan that holds only BOs and calls (no branches, no loops) into a program, inlining
/// calls from `library` and substituting call arguments for parameters. Throws rpd::DataError
/// naming the plan when it holds a branch or loop, calls an unknown plan, recurses, or leaves a
/// variable in a frame.
Program FlattenStraightLine(const Operator& plan, const PlanFile& library);

}  // namespace rpd::language
