#pragma once

// The condition algebra's normal form and matching operations as they were first written:
// every pair of literals and every pair of disjuncts compared (O(n^2) in the literals of a
// conjunction, O(d^2) subset tests over d disjuncts). Not used by the library; kept as the
// independent reference for the cross-check tests (tests/language/condition_index_test.cc) and
// the old-against-new benchmarks (bench/language). The library's versions (condition.h) use
// indexes (literal_index.h) and must give exactly these results, literal for literal.

#include <vector>

#include "framework/language/condition.h"

namespace rpd::language::reference {

/// NormalizeConjunction by pairwise comparison: duplicates removed (the first of matching
/// literals kept); false when some literal's first match has the opposite polarity.
bool NormalizeConjunction(Conjunction* conjunction);

/// The normal form of a list of disjuncts (what Condition::FromDisjuncts keeps): each disjunct
/// normalized, contradictory ones dropped, absorbed ones removed, the survivors in input order.
std::vector<Conjunction> NormalizeDisjuncts(std::vector<Conjunction> disjuncts);

/// Subtract, MetLiterals, Meets, DropContradicted of condition.h by pairwise comparison;
/// `condition` given as its disjuncts (already in normal form).
std::vector<Conjunction> Subtract(const std::vector<Conjunction>& condition,
                                  const Conjunction& post, const MatchOptions& options = {});
Conjunction MetLiterals(const Conjunction& post, const std::vector<Conjunction>& condition,
                        const MatchOptions& options = {});
bool Meets(const Conjunction& post, const std::vector<Conjunction>& condition,
           const MatchOptions& options = {});
std::vector<Conjunction> DropContradicted(const std::vector<Conjunction>& condition,
                                          const Conjunction& post);

}  // namespace rpd::language::reference
