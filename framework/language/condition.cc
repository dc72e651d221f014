#include "framework/language/condition.h"

#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::language {

Atom Atom::FromFact(const rpd::world::Fact& fact) {
  Atom atom;
  atom.predicate = fact.predicate;
  atom.args.reserve(fact.args.size());
  for (const auto& v : fact.args) atom.args.push_back(Term::FromWorldValue(v));
  return atom;
}

bool AtomsMatch(const Atom& a, const Atom& b) {
  if (a.predicate != b.predicate || a.args.size() != b.args.size()) return false;
  for (size_t i = 0; i < a.args.size(); ++i) {
    if (!TermsMatch(a.args[i], b.args[i])) return false;
  }
  return true;
}

int CompareAtoms(const Atom& a, const Atom& b) {
  if (const int c = a.predicate.compare(b.predicate); c != 0) return c < 0 ? -1 : 1;
  if (a.args.size() != b.args.size()) return a.args.size() < b.args.size() ? -1 : 1;
  for (size_t i = 0; i < a.args.size(); ++i) {
    if (const int c = CompareTerms(a.args[i], b.args[i]); c != 0) return c;
  }
  return 0;
}

bool LiteralsMatch(const Literal& a, const Literal& b) {
  return a.negated == b.negated && AtomsMatch(a.atom, b.atom);
}

int CompareLiterals(const Literal& a, const Literal& b) {
  if (const int c = CompareAtoms(a.atom, b.atom); c != 0) return c;
  if (a.negated != b.negated) return a.negated ? 1 : -1;
  return 0;
}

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

int CompareConjunctions(const Conjunction& a, const Conjunction& b) {
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    if (const int c = CompareLiterals(a[i], b[i]); c != 0) return c;
  }
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  return 0;
}

}  // namespace

Condition::Condition() : disjuncts_(1) {}

Condition Condition::True() { return Condition(); }

Condition Condition::False() {
  Condition c;
  c.disjuncts_.clear();
  return c;
}

Condition Condition::FromLiteral(Literal literal) {
  Condition c;
  c.disjuncts_[0].push_back(std::move(literal));
  return c;
}

Condition Condition::FromConjunction(Conjunction conjunction) {
  Condition c;
  c.disjuncts_[0] = std::move(conjunction);
  c.Normalize();
  return c;
}

Condition Condition::FromDisjuncts(std::vector<Conjunction> disjuncts) {
  Condition c;
  c.disjuncts_ = std::move(disjuncts);
  c.Normalize();
  return c;
}

void Condition::Normalize() {
  std::vector<Conjunction> consistent;
  consistent.reserve(disjuncts_.size());
  for (auto& d : disjuncts_) {
    if (NormalizeConjunction(&d)) consistent.push_back(std::move(d));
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
  disjuncts_.clear();
  for (size_t i = 0; i < consistent.size(); ++i) {
    if (keep[i]) disjuncts_.push_back(std::move(consistent[i]));
  }
}

Condition Condition::Canonical() const {
  Condition c = *this;
  for (auto& d : c.disjuncts_) {
    std::stable_sort(d.begin(), d.end(),
                     [](const Literal& a, const Literal& b) { return CompareLiterals(a, b) < 0; });
  }
  std::stable_sort(
      c.disjuncts_.begin(), c.disjuncts_.end(),
      [](const Conjunction& a, const Conjunction& b) { return CompareConjunctions(a, b) < 0; });
  return c;
}

bool operator==(const Condition& a, const Condition& b) {
  if (a.size() != b.size()) return false;
  std::vector<bool> used(b.size(), false);
  for (const auto& da : a.disjuncts()) {
    bool found = false;
    for (size_t j = 0; j < b.size(); ++j) {
      const auto& db = b.disjuncts()[j];
      if (!used[j] && da.size() == db.size() && IsSubset(da, db) && IsSubset(db, da)) {
        used[j] = true;
        found = true;
        break;
      }
    }
    if (!found) return false;
  }
  return true;
}

Condition Conjoin(const Condition& a, const Condition& b) {
  if (a.size() * b.size() > kMaxDisjuncts) {
    throw rpd::DataError(fmt::format(
        "condition too large: conjoining {} and {} disjuncts exceeds the limit of {} disjuncts",
        a.size(), b.size(), kMaxDisjuncts));
  }
  std::vector<Conjunction> out;
  out.reserve(a.size() * b.size());
  for (const auto& da : a.disjuncts()) {
    for (const auto& db : b.disjuncts()) {
      Conjunction c = da;
      c.insert(c.end(), db.begin(), db.end());
      out.push_back(std::move(c));
    }
  }
  return Condition::FromDisjuncts(std::move(out));
}

Condition Disjoin(const Condition& a, const Condition& b) {
  if (a.size() + b.size() > kMaxDisjuncts) {
    throw rpd::DataError(fmt::format(
        "condition too large: disjoining {} and {} disjuncts exceeds the limit of {} disjuncts",
        a.size(), b.size(), kMaxDisjuncts));
  }
  std::vector<Conjunction> out = a.disjuncts();
  out.insert(out.end(), b.disjuncts().begin(), b.disjuncts().end());
  return Condition::FromDisjuncts(std::move(out));
}

Condition Negate(const Condition& a) {
  // ¬(D1 ∨ ... ∨ Dn) = ¬D1 ∧ ... ∧ ¬Dn, each ¬Di a disjunction of negated literals
  Condition result = Condition::True();
  for (const auto& d : a.disjuncts()) {
    std::vector<Conjunction> negated;
    negated.reserve(d.size());
    for (const auto& lit : d) negated.push_back(Conjunction{lit.Negated()});
    result = Conjoin(result, Condition::FromDisjuncts(std::move(negated)));
    if (result.is_false()) break;
  }
  return result;
}

namespace {
// space(T, p) with T a symbol or variable and p a position
bool IsSpaceAtom(const Atom& atom) {
  return atom.predicate == "space" && atom.args.size() == 2 &&
         (atom.args[0].kind() == Term::Kind::kSymbol ||
          atom.args[0].kind() == Term::Kind::kVariable) &&
         atom.args[1].kind() == Term::Kind::kPosition;
}
}  // namespace

bool LiteralSatisfies(const Literal& effect, const Literal& required, const MatchOptions& options) {
  if (effect.negated != required.negated) return false;
  if (AtomsMatch(effect.atom, required.atom)) return true;
  if (!effect.negated && options.space_overlap && IsSpaceAtom(effect.atom) &&
      IsSpaceAtom(required.atom)) {
    return options.space_overlap(effect.atom.args[0].name(), effect.atom.args[1].position(),
                                 required.atom.args[0].name(), required.atom.args[1].position());
  }
  return false;
}

namespace {
bool SatisfiedBy(const Literal& required, const Conjunction& post, const MatchOptions& options) {
  for (const auto& e : post) {
    if (LiteralSatisfies(e, required, options)) return true;
  }
  return false;
}
}  // namespace

Condition Subtract(const Condition& condition, const Conjunction& post,
                   const MatchOptions& options) {
  std::vector<Conjunction> out;
  out.reserve(condition.size());
  for (const auto& d : condition.disjuncts()) {
    Conjunction kept;
    for (const auto& lit : d) {
      if (!SatisfiedBy(lit, post, options)) kept.push_back(lit);
    }
    out.push_back(std::move(kept));
  }
  return Condition::FromDisjuncts(std::move(out));
}

Conjunction MetLiterals(const Conjunction& post, const Condition& condition,
                        const MatchOptions& options) {
  Conjunction met;
  for (const auto& d : condition.disjuncts()) {
    for (const auto& lit : d) {
      if (!SatisfiedBy(lit, post, options)) continue;
      bool seen = false;
      for (const auto& m : met) seen = seen || LiteralsMatch(m, lit);
      if (!seen) met.push_back(lit);
    }
  }
  return met;
}

bool Meets(const Conjunction& post, const Condition& condition, const MatchOptions& options) {
  for (const auto& d : condition.disjuncts()) {
    for (const auto& lit : d) {
      if (SatisfiedBy(lit, post, options)) return true;
    }
  }
  return false;
}

Condition DropContradicted(const Condition& condition, const Conjunction& post) {
  std::vector<Conjunction> out;
  for (const auto& d : condition.disjuncts()) {
    bool contradicted = false;
    for (const auto& lit : d) {
      for (const auto& e : post) {
        if (e.negated != lit.negated && AtomsMatch(e.atom, lit.atom)) contradicted = true;
      }
    }
    if (!contradicted) out.push_back(d);
  }
  return Condition::FromDisjuncts(std::move(out));
}

namespace {
Term SubstituteTerm(const Term& t, const Binding& binding) {
  if (!t.is_variable()) return t;
  auto it = binding.find(t.name());
  return it == binding.end() ? t : it->second;
}
}  // namespace

Literal Substitute(const Literal& literal, const Binding& binding) {
  Literal out = literal;
  for (auto& arg : out.atom.args) arg = SubstituteTerm(arg, binding);
  return out;
}

Conjunction Substitute(const Conjunction& conjunction, const Binding& binding) {
  Conjunction out;
  out.reserve(conjunction.size());
  for (const auto& lit : conjunction) out.push_back(Substitute(lit, binding));
  return out;
}

Condition Substitute(const Condition& condition, const Binding& binding) {
  std::vector<Conjunction> out;
  out.reserve(condition.size());
  for (const auto& d : condition.disjuncts()) out.push_back(Substitute(d, binding));
  return Condition::FromDisjuncts(std::move(out));
}

Conjunction ReplaceTerm(const Conjunction& conjunction, const Term& from, const Term& to) {
  Conjunction out = conjunction;
  for (auto& lit : out) {
    for (auto& arg : lit.atom.args) {
      if (TermsMatch(arg, from)) arg = to;
    }
  }
  return out;
}

Condition ReplaceTerm(const Condition& condition, const Term& from, const Term& to) {
  std::vector<Conjunction> out;
  out.reserve(condition.size());
  for (const auto& d : condition.disjuncts()) out.push_back(ReplaceTerm(d, from, to));
  return Condition::FromDisjuncts(std::move(out));
}

Condition DropLiterals(const Condition& condition,
                       const std::function<bool(const Literal&)>& drop) {
  std::vector<Conjunction> out;
  out.reserve(condition.size());
  for (const auto& d : condition.disjuncts()) {
    Conjunction kept;
    for (const auto& lit : d) {
      if (!drop(lit)) kept.push_back(lit);
    }
    out.push_back(std::move(kept));
  }
  return Condition::FromDisjuncts(std::move(out));
}

Condition RemoveLiteral(const Condition& condition, const Literal& literal) {
  return DropLiterals(condition, [&](const Literal& l) { return LiteralsMatch(l, literal); });
}

std::set<std::string> Variables(const Conjunction& conjunction) {
  std::set<std::string> out;
  for (const auto& lit : conjunction) {
    for (const auto& arg : lit.atom.args) {
      if (arg.is_variable()) out.insert(arg.name());
    }
  }
  return out;
}

std::set<std::string> Variables(const Condition& condition) {
  std::set<std::string> out;
  for (const auto& d : condition.disjuncts()) {
    auto v = Variables(d);
    out.insert(v.begin(), v.end());
  }
  return out;
}

}  // namespace rpd::language
