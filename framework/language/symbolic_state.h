#pragma once

// A symbolic state (a set of ground atoms: the world model of the seed under the closed-world
// assumption) with indexes, and unification of conditions against it.
//
// Indexes: by predicate, and by (predicate, argument position, value) for symbol arguments and
// for position/frame arguments (a grid of 2 mm cells, so a query within the 1 mm tolerance looks
// at no more than 8 cells). Number arguments are not indexed (they match with a relative
// tolerance). A literal's candidates come from the smallest list among its bound arguments, so no
// literal scans all atoms unless none of its arguments is bound.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "framework/language/condition.h"
#include "framework/world/fact.h"

namespace rpd::language {

class SymbolicState {
 public:
  SymbolicState() = default;
  /// Converts each fact to a ground atom (world::Value -> Term) and adds it.
  explicit SymbolicState(const std::vector<rpd::world::Fact>& facts);

  /// Adds a ground atom; an atom matching one already present (1 mm tolerance) is ignored.
  /// Throws rpd::DataError when `atom` holds a variable.
  void Add(Atom atom);
  /// Removes every atom matching `atom` (ground). Rebuilds the indexes: O(size).
  void Remove(const Atom& atom);

  /// Decides ground atoms of `predicate` that are not stored as facts, on demand (for example
  /// `space(T, p)` at any p, from the world's geometry). A ground literal of that predicate holds
  /// when it is stored or `evaluator` returns true; literals with unbound variables still
  /// enumerate the stored atoms only.
  void SetEvaluator(std::string predicate, std::function<bool(const Atom&)> evaluator);

  const std::vector<Atom>& atoms() const { return atoms_; }
  size_t size() const { return atoms_.size(); }

  /// True when the ground atom is stored (or its predicate's evaluator accepts it).
  bool Contains(const Atom& ground) const;

  /// Indexes of stored atoms that may match `pattern` (a superset of the matches; variables in
  /// `pattern` are unbound). Uses the smallest index list among the bound arguments.
  std::vector<int> Candidates(const Atom& pattern) const;
  /// Size of the list Candidates would return, without building it.
  size_t CountCandidates(const Atom& pattern) const;

 private:
  void Index(int id);

  std::vector<Atom> atoms_;
  std::unordered_map<std::string, std::vector<int>> by_predicate_;
  std::unordered_map<std::string, std::vector<int>> by_argument_;
  std::unordered_map<std::string, std::function<bool(const Atom&)>> evaluators_;
};

struct UnifyOptions {
  /// Stop after this many bindings (before deduplication across disjuncts).
  size_t max_bindings = std::numeric_limits<size_t>::max();
};

/// Every binding of the variables of `condition` that makes it true in `state`, deduplicated and
/// sorted (by variable name, then CompareTerms). A binding binds exactly the variables of the
/// positive literals of the disjunct that produced it (variables only in negative literals are
/// existential inside the negation). A ground condition that holds yields one empty binding; a
/// condition that does not hold yields none. Disjunction: the union over the disjuncts.
std::vector<Binding> Unify(const Condition& condition, const SymbolicState& state,
                           const UnifyOptions& options = {});

/// The bindings of one conjunction, extending `initial` (its variables are treated as bound).
std::vector<Binding> Unify(const Conjunction& conjunction, const SymbolicState& state,
                           const Binding& initial = {}, const UnifyOptions& options = {});

/// True when some binding makes `condition` true (stops at the first one).
bool Holds(const Condition& condition, const SymbolicState& state);

/// Strict total order on bindings (size, then names, then terms); 0 when identical.
int CompareBindings(const Binding& a, const Binding& b);

}  // namespace rpd::language
