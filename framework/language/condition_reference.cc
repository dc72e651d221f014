#include "framework/language/condition_reference.h"

#include <algorithm>
#include <numeric>

namespace rpd::language::reference {

bool NormalizeConjunction(Conjunction* conjunction) {
  Conjunction out;
  out.reserve(conjunction->size());
  for (auto& lit : *conjunction) {
    bool duplicate = false;
    for (const auto& kept : out) {
      if (AtomsMatch(kept.atom, lit.atom)) {
        if (kept.negated != lit.negated) return false;  // A and not A
        duplicate = true;
        break;
      }
    }
    if (!duplicate) out.push_back(std::move(lit));
  }
  *conjunction = std::move(out);
  return true;
}

namespace {

// every literal of `small` matches a literal of `big`
bool IsSubset(const Conjunction& small, const Conjunction& big) {
  if (small.size() > big.size()) return false;
  for (const auto& s : small) {
    bool found = false;
    for (const auto& b : big) {
      if (LiteralsMatch(s, b)) {
        found = true;
        break;
      }
    }
    if (!found) return false;
  }
  return true;
}

bool SatisfiedBy(const Literal& required, const Conjunction& post, const MatchOptions& options) {
  for (const auto& e : post) {
    if (LiteralSatisfies(e, required, options)) return true;
  }
  return false;
}

}  // namespace

std::vector<Conjunction> NormalizeDisjuncts(std::vector<Conjunction> disjuncts) {
  std::vector<Conjunction> consistent;
  consistent.reserve(disjuncts.size());
  for (auto& d : disjuncts) {
    if (reference::NormalizeConjunction(&d)) consistent.push_back(std::move(d));
  }
  // absorption: visit disjuncts by size (stable), so a disjunct can only be absorbed by one
  // already kept; then restore the original order of the survivors
  std::vector<size_t> order(consistent.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return consistent[a].size() < consistent[b].size(); });
  std::vector<bool> keep(consistent.size(), false);
  std::vector<size_t> kept;
  for (size_t idx : order) {
    bool absorbed = false;
    for (size_t k : kept) {
      if (IsSubset(consistent[k], consistent[idx])) {
        absorbed = true;
        break;
      }
    }
    if (!absorbed) {
      keep[idx] = true;
      kept.push_back(idx);
    }
  }
  std::vector<Conjunction> out;
  for (size_t i = 0; i < consistent.size(); ++i) {
    if (keep[i]) out.push_back(std::move(consistent[i]));
  }
  return out;
}

std::vector<Conjunction> Subtract(const std::vector<Conjunction>& condition,
                                  const Conjunction& post, const MatchOptions& options) {
  std::vector<Conjunction> out;
  out.reserve(condition.size());
  for (const auto& d : condition) {
    Conjunction kept;
    for (const auto& lit : d) {
      if (!SatisfiedBy(lit, post, options)) kept.push_back(lit);
    }
    out.push_back(std::move(kept));
  }
  return NormalizeDisjuncts(std::move(out));
}

Conjunction MetLiterals(const Conjunction& post, const std::vector<Conjunction>& condition,
                        const MatchOptions& options) {
  Conjunction met;
  for (const auto& d : condition) {
    for (const auto& lit : d) {
      if (!SatisfiedBy(lit, post, options)) continue;
      bool seen = false;
      for (const auto& m : met) seen = seen || LiteralsMatch(m, lit);
      if (!seen) met.push_back(lit);
    }
  }
  return met;
}

bool Meets(const Conjunction& post, const std::vector<Conjunction>& condition,
           const MatchOptions& options) {
  for (const auto& d : condition) {
    for (const auto& lit : d) {
      if (SatisfiedBy(lit, post, options)) return true;
    }
  }
  return false;
}

std::vector<Conjunction> DropContradicted(const std::vector<Conjunction>& condition,
                                          const Conjunction& post) {
  std::vector<Conjunction> out;
  for (const auto& d : condition) {
    bool contradicted = false;
    for (const auto& lit : d) {
      for (const auto& e : post) {
        if (e.negated != lit.negated && AtomsMatch(e.atom, lit.atom)) contradicted = true;
      }
    }
    if (!contradicted) out.push_back(d);
  }
  return NormalizeDisjuncts(std::move(out));
}

}  // namespace rpd::language::reference
