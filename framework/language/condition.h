#pragma once

// Atoms, literals, conjunctions and conditions in disjunctive normal form (DNF), and the
// condition algebra that the induction (the seed's determine-branches) is built on.
//
// Semantics: closed world with negation as failure. A positive literal holds when its atom is in
// the symbolic state, a negative literal `not A` when it is not. A variable that occurs only in
// negative literals of a disjunct is existentially quantified inside the negation
// (`not in(?x,shelf9)`: nothing is in shelf9).
//
// Normal form (kept by every constructor and every operation):
//  - inside a conjunction, a literal that matches an earlier one (TermsMatch: 1 mm tolerance on
//    positions) is removed; a conjunction holding A and not A (A matching) is dropped (false);
//  - a disjunct whose literals include all literals of another disjunct is absorbed (removed);
//    of two disjuncts with equal literal sets the first is kept;
//  - the order of literals and disjuncts is otherwise the order of first appearance, so a
//    condition typed in the seed's order prints in that order. `Canonical()` sorts literals and
//    disjuncts into a canonical order so that equal conditions print equally; `operator==` compares
//    conditions as sets (order-insensitive).
//  - no disjunct = false; one empty disjunct = true (the seed's UPreC := ∅). A condition holding an
//    empty disjunct holds nothing else (it absorbs every other disjunct).
//
// Cost: normalization and the matching operations (Subtract, MetLiterals, Meets,
// DropContradicted) look literals up in indexes (literal_index.h) instead of comparing all pairs:
// linear in the number of literals (expected, hashing), and the absorption test indexes each
// kept disjunct by its rarest literal. Their results are exactly those of comparing all pairs
// (condition_reference.h, cross-checked in tests/language/condition_index_test.cc).

#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "framework/language/term.h"
#include "framework/world/fact.h"

namespace rpd::language {

/// A relation applied to terms: `in(cyl1,shelf9)`, `space(cylinder,(-70 180 530))`.
struct Atom {
  std::string predicate;
  std::vector<Term> args;

  static Atom FromFact(const rpd::world::Fact& fact);
};
/// Same predicate, same arity and pairwise TermsMatch.
bool AtomsMatch(const Atom& a, const Atom& b);
inline bool operator==(const Atom& a, const Atom& b) { return AtomsMatch(a, b); }
/// Strict total order: predicate, arity, then arguments by CompareTerms. Returns <0, 0 or >0.
int CompareAtoms(const Atom& a, const Atom& b);

/// An atom or its negation (negation as failure).
struct Literal {
  Atom atom;
  bool negated = false;

  static Literal Positive(Atom atom) { return Literal{std::move(atom), false}; }
  static Literal Negative(Atom atom) { return Literal{std::move(atom), true}; }
  Literal Negated() const { return Literal{atom, !negated}; }
};
bool LiteralsMatch(const Literal& a, const Literal& b);
inline bool operator==(const Literal& a, const Literal& b) { return LiteralsMatch(a, b); }
/// Order: atom first, then positive before negative.
int CompareLiterals(const Literal& a, const Literal& b);

/// A conjunction of literals (the empty conjunction is true). Plain vector; `Condition` keeps the
/// normal form.
using Conjunction = std::vector<Literal>;

/// Variable bindings: variable name (without '?') -> ground term.
using Binding = std::map<std::string, Term>;

namespace internal {
struct ConditionAccess;
}  // namespace internal

/// A condition in DNF: a disjunction of conjunctions, always normalized (see the file comment).
class Condition {
 public:
  /// The default condition is true.
  Condition();

  static Condition True();
  static Condition False();
  static Condition FromLiteral(Literal literal);
  static Condition FromConjunction(Conjunction conjunction);
  static Condition FromDisjuncts(std::vector<Conjunction> disjuncts);

  const std::vector<Conjunction>& disjuncts() const { return disjuncts_; }
  /// Moves the disjuncts out (in normal form); the condition is left false.
  std::vector<Conjunction> TakeDisjuncts() && {
    std::vector<Conjunction> out = std::move(disjuncts_);
    disjuncts_.clear();
    return out;
  }
  size_t size() const { return disjuncts_.size(); }
  bool is_true() const { return disjuncts_.size() == 1 && disjuncts_[0].empty(); }
  bool is_false() const { return disjuncts_.empty(); }

  /// The same condition with literals sorted (CompareLiterals) inside each disjunct and disjuncts
  /// sorted lexicographically: equal conditions have identical canonical forms.
  Condition Canonical() const;

 private:
  friend struct internal::ConditionAccess;
  void Normalize();
  std::vector<Conjunction> disjuncts_;
};

/// Set equality: the same disjuncts as literal sets (with matching), in any order.
bool operator==(const Condition& a, const Condition& b);

/// Largest number of disjuncts an operation may create before normalization; beyond it the
/// operation throws rpd::DataError (DNF can grow exponentially under conjunction and negation).
inline constexpr size_t kMaxDisjuncts = 4096;

/// a ∧ b, distributed over the disjuncts. Throws rpd::DataError when more than kMaxDisjuncts
/// disjunct pairs would be formed.
Condition Conjoin(const Condition& a, const Condition& b);
/// The same, reusing the literals of its arguments instead of copying them.
Condition Conjoin(Condition&& a, Condition&& b);
/// a ∨ b. Throws rpd::DataError when a and b have more than kMaxDisjuncts disjuncts together.
Condition Disjoin(const Condition& a, const Condition& b);
/// The same, reusing the literals of its arguments instead of copying them.
Condition Disjoin(Condition&& a, Condition&& b);
/// ¬a in DNF (De Morgan, then distribution). Throws rpd::DataError when the result would exceed
/// kMaxDisjuncts disjuncts before normalization.
Condition Negate(const Condition& a);

/// Decides whether two `space` regions overlap: `space(type_a, p_a)` and `space(type_b, p_b)`,
/// positions in metres. The world model provides the geometric test (its SpaceRegionsOverlap).
using SpaceOverlapFn = std::function<bool(std::string_view type_a, const Eigen::Vector3d& p_a,
                                          std::string_view type_b, const Eigen::Vector3d& p_b)>;

/// How a postcondition is matched against a condition by Subtract / MetLiterals / Meets.
struct MatchOptions {
  /// Empty: two space atoms meet only when they match exactly (same type, positions within
  /// kPositionTolerance).
  SpaceOverlapFn space_overlap;
  /// A promise of `space_overlap`: two space atoms whose positions differ by more than this
  /// (metres) along some axis never overlap. Indexes then compare a space atom only with those
  /// near it (IndexedConjunction); the results are the same. Infinity: no promise.
  double space_reach = std::numeric_limits<double>::infinity();
};

/// `space(T, p)` with T a symbol or variable and p a position: the atoms whose regions
/// LiteralSatisfies compares with options.space_overlap.
bool IsSpaceAtom(const Atom& atom);

/// True when `effect` (a literal made true by a postcondition) makes `required` true: the same
/// polarity and matching atoms, or both positive `space(T, p)` atoms (T a symbol or variable, p a
/// position) whose regions overlap according to options.space_overlap. Variables are compared by
/// name (no unification).
bool LiteralSatisfies(const Literal& effect, const Literal& required,
                      const MatchOptions& options = {});

/// The seed's `UPreC − PostC`: removes from every disjunct of `condition` the literals that some
/// literal of `post` satisfies (LiteralSatisfies), then renormalizes (a disjunct that becomes
/// empty makes the result true).
Condition Subtract(const Condition& condition, const Conjunction& post,
                   const MatchOptions& options = {});
/// The same, reusing the literals of `condition` instead of copying them.
Condition Subtract(Condition&& condition, const Conjunction& post,
                   const MatchOptions& options = {});

/// The literals of `condition` (over all disjuncts, first occurrence order, without duplicates)
/// that `post` satisfies: the seed's `PostC ∩ UPreC`.
Conjunction MetLiterals(const Conjunction& post, const Condition& condition,
                        const MatchOptions& options = {});

/// True when `post` satisfies at least one literal of `condition` (direct / indirect contribution).
bool Meets(const Conjunction& post, const Condition& condition, const MatchOptions& options = {});

/// Drops every disjunct of `condition` that holds a literal contradicted by `post` (post makes A
/// true and the disjunct needs not A, or the reverse; exact matching, no overlap): STRIPS
/// regression of a condition through an operator that has `post` as its effect. Not part of the
/// seed's algorithm; offered for callers that want it.
Condition DropContradicted(const Condition& condition, const Conjunction& post);

/// Replaces bound variables by their terms (unbound variables stay).
Condition Substitute(const Condition& condition, const Binding& binding);
Conjunction Substitute(const Conjunction& conjunction, const Binding& binding);
Literal Substitute(const Literal& literal, const Binding& binding);

/// Generalization: replaces every argument matching `from` (TermsMatch) by `to` (typically a
/// constant by a variable: ReplaceTerm(c, Term::Symbol("cyl1"), Term::Variable("x"))).
Condition ReplaceTerm(const Condition& condition, const Term& from, const Term& to);
Conjunction ReplaceTerm(const Conjunction& conjunction, const Term& from, const Term& to);

/// Generalization: removes every literal for which `drop` returns true (from every disjunct).
Condition DropLiterals(const Condition& condition, const std::function<bool(const Literal&)>& drop);
/// Removes every literal matching `literal`.
Condition RemoveLiteral(const Condition& condition, const Literal& literal);

/// Names of all variables (sorted, without '?').
std::set<std::string> Variables(const Condition& condition);
std::set<std::string> Variables(const Conjunction& conjunction);

/// Normalizes a conjunction alone: duplicates removed (first kept); returns false when it is
/// contradictory (then `conjunction` is left unspecified).
bool NormalizeConjunction(Conjunction* conjunction);

}  // namespace rpd::language
