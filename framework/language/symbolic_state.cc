#include "framework/language/symbolic_state.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "framework/core/error.h"

namespace rpd::language {

namespace {

constexpr double kCellSize = 2.0 * kPositionTolerance;  // metres

int64_t CellIndex(double x) {
  const double c = std::floor(x / kCellSize);
  return static_cast<int64_t>(std::clamp(c, -1e15, 1e15));
}

std::string ArgumentKeyPrefix(const std::string& predicate, size_t position, char kind) {
  std::string key = predicate;
  key += '\x1f';
  key += std::to_string(position);
  key += '\x1f';
  key += kind;
  return key;
}

std::string SymbolKey(const std::string& predicate, size_t position, const std::string& symbol) {
  return ArgumentKeyPrefix(predicate, position, 's') + symbol;
}

std::string CellKey(const std::string& predicate, size_t position, char kind, int64_t ix,
                    int64_t iy, int64_t iz) {
  return ArgumentKeyPrefix(predicate, position, kind) + fmt::format("{},{},{}", ix, iy, iz);
}

bool HasVariable(const Atom& atom) {
  return std::any_of(atom.args.begin(), atom.args.end(),
                     [](const Term& t) { return t.is_variable(); });
}

// matches pattern (variables resolved through binding, new ones bound) against a ground atom
bool MatchAtom(const Atom& pattern, const Atom& ground, Binding* binding) {
  if (pattern.predicate != ground.predicate || pattern.args.size() != ground.args.size()) {
    return false;
  }
  for (size_t i = 0; i < pattern.args.size(); ++i) {
    const Term& p = pattern.args[i];
    if (p.is_variable()) {
      auto it = binding->find(p.name());
      if (it == binding->end()) {
        binding->emplace(p.name(), ground.args[i]);
      } else if (!TermsMatch(it->second, ground.args[i])) {
        return false;
      }
    } else if (!TermsMatch(p, ground.args[i])) {
      return false;
    }
  }
  return true;
}

Atom Resolve(const Atom& atom, const Binding& binding) {
  return Substitute(Literal::Positive(atom), binding).atom;
}

}  // namespace

SymbolicState::SymbolicState(const std::vector<rpd::world::Fact>& facts) {
  for (const auto& f : facts) Add(Atom::FromFact(f));
}

void SymbolicState::Add(Atom atom) {
  if (HasVariable(atom)) {
    throw rpd::DataError(fmt::format(
        "symbolic state: expected a ground atom; got one with a variable (predicate '{}')",
        atom.predicate));
  }
  for (int id : Candidates(atom)) {
    if (AtomsMatch(atoms_[id], atom)) return;
  }
  atoms_.push_back(std::move(atom));
  Index(static_cast<int>(atoms_.size()) - 1);
}

void SymbolicState::Remove(const Atom& atom) {
  std::vector<Atom> kept;
  kept.reserve(atoms_.size());
  for (auto& a : atoms_) {
    if (!AtomsMatch(a, atom)) kept.push_back(std::move(a));
  }
  atoms_ = std::move(kept);
  by_predicate_.clear();
  by_argument_.clear();
  for (size_t i = 0; i < atoms_.size(); ++i) Index(static_cast<int>(i));
}

void SymbolicState::SetEvaluator(std::string predicate,
                                 std::function<bool(const Atom&)> evaluator) {
  evaluators_[std::move(predicate)] = std::move(evaluator);
}

void SymbolicState::Index(int id) {
  const Atom& atom = atoms_[id];
  by_predicate_[atom.predicate].push_back(id);
  for (size_t i = 0; i < atom.args.size(); ++i) {
    const Term& t = atom.args[i];
    switch (t.kind()) {
      case Term::Kind::kSymbol:
        by_argument_[SymbolKey(atom.predicate, i, t.name())].push_back(id);
        break;
      case Term::Kind::kPosition:
      case Term::Kind::kFrame: {
        const char kind = t.kind() == Term::Kind::kPosition ? 'p' : 'f';
        const Eigen::Vector3d& p = t.position();
        by_argument_[CellKey(atom.predicate, i, kind, CellIndex(p.x()), CellIndex(p.y()),
                             CellIndex(p.z()))]
            .push_back(id);
        break;
      }
      case Term::Kind::kNumber:
      case Term::Kind::kVariable:
        break;
    }
  }
}

namespace {
struct CandidateSource {
  const std::vector<int>* single = nullptr;      // one index list
  std::vector<const std::vector<int>*> several;  // position cells
  size_t count = 0;
  bool empty_match = false;  // a bound argument has no entry: nothing can match
};
}  // namespace

// picks the smallest index source for a pattern
static CandidateSource PickSource(
    const Atom& pattern, const std::unordered_map<std::string, std::vector<int>>& by_predicate,
    const std::unordered_map<std::string, std::vector<int>>& by_argument) {
  CandidateSource best;
  auto pit = by_predicate.find(pattern.predicate);
  if (pit == by_predicate.end()) {
    best.empty_match = true;
    return best;
  }
  best.single = &pit->second;
  best.count = pit->second.size();
  for (size_t i = 0; i < pattern.args.size(); ++i) {
    const Term& t = pattern.args[i];
    if (t.kind() == Term::Kind::kSymbol) {
      auto it = by_argument.find(SymbolKey(pattern.predicate, i, t.name()));
      if (it == by_argument.end()) {
        best = CandidateSource{};
        best.empty_match = true;
        return best;
      }
      if (it->second.size() < best.count) {
        best = CandidateSource{};
        best.single = &it->second;
        best.count = it->second.size();
      }
    } else if (t.kind() == Term::Kind::kPosition || t.kind() == Term::Kind::kFrame) {
      const char kind = t.kind() == Term::Kind::kPosition ? 'p' : 'f';
      const Eigen::Vector3d& p = t.position();
      CandidateSource cells;
      for (int64_t ix = CellIndex(p.x() - kPositionTolerance);
           ix <= CellIndex(p.x() + kPositionTolerance); ++ix) {
        for (int64_t iy = CellIndex(p.y() - kPositionTolerance);
             iy <= CellIndex(p.y() + kPositionTolerance); ++iy) {
          for (int64_t iz = CellIndex(p.z() - kPositionTolerance);
               iz <= CellIndex(p.z() + kPositionTolerance); ++iz) {
            auto it = by_argument.find(CellKey(pattern.predicate, i, kind, ix, iy, iz));
            if (it != by_argument.end()) {
              cells.several.push_back(&it->second);
              cells.count += it->second.size();
            }
          }
        }
      }
      if (cells.count == 0) {
        best = CandidateSource{};
        best.empty_match = true;
        return best;
      }
      if (cells.count < best.count) best = std::move(cells);
    }
  }
  return best;
}

std::vector<int> SymbolicState::Candidates(const Atom& pattern) const {
  CandidateSource s = PickSource(pattern, by_predicate_, by_argument_);
  if (s.empty_match) return {};
  if (s.single) return *s.single;
  std::vector<int> out;
  out.reserve(s.count);
  for (const auto* list : s.several) out.insert(out.end(), list->begin(), list->end());
  std::sort(out.begin(), out.end());
  return out;
}

size_t SymbolicState::CountCandidates(const Atom& pattern) const {
  CandidateSource s = PickSource(pattern, by_predicate_, by_argument_);
  return s.empty_match ? 0 : s.count;
}

bool SymbolicState::Contains(const Atom& ground) const {
  for (int id : Candidates(ground)) {
    if (AtomsMatch(atoms_[id], ground)) return true;
  }
  auto it = evaluators_.find(ground.predicate);
  return it != evaluators_.end() && it->second(ground);
}

namespace {

class ConjunctionSolver {
 public:
  ConjunctionSolver(const SymbolicState& state, const Conjunction& conjunction,
                    const UnifyOptions& options, std::vector<Binding>* out)
      : state_(state), options_(options), out_(out) {
    for (const auto& lit : conjunction) (lit.negated ? negatives_ : positives_).push_back(&lit);
    done_.assign(positives_.size(), false);
  }

  void Solve(Binding* binding, size_t remaining) {
    if (out_->size() >= options_.max_bindings) return;
    if (!NegativesHold(*binding, remaining == 0)) return;
    if (remaining == 0) {
      out_->push_back(*binding);
      return;
    }
    // most constrained positive literal next
    size_t best = positives_.size();
    size_t best_count = 0;
    Atom best_atom;
    for (size_t i = 0; i < positives_.size(); ++i) {
      if (done_[i]) continue;
      Atom a = Resolve(positives_[i]->atom, *binding);
      const size_t count = state_.CountCandidates(a);
      if (best == positives_.size() || count < best_count) {
        best = i;
        best_count = count;
        best_atom = std::move(a);
      }
    }
    done_[best] = true;
    if (!HasVariable(best_atom)) {
      if (state_.Contains(best_atom)) Solve(binding, remaining - 1);
    } else {
      for (int id : state_.Candidates(best_atom)) {
        Binding extended = *binding;
        if (MatchAtom(best_atom, state_.atoms()[id], &extended)) Solve(&extended, remaining - 1);
        if (out_->size() >= options_.max_bindings) break;
      }
    }
    done_[best] = false;
  }

 private:
  // negative literals: checked as soon as ground; at the end, unbound variables are existential
  bool NegativesHold(const Binding& binding, bool final) const {
    for (const Literal* lit : negatives_) {
      Atom a = Resolve(lit->atom, binding);
      if (!HasVariable(a)) {
        if (state_.Contains(a)) return false;
      } else if (final) {
        for (int id : state_.Candidates(a)) {
          Binding scratch = binding;
          if (MatchAtom(a, state_.atoms()[id], &scratch)) return false;
        }
      }
    }
    return true;
  }

  const SymbolicState& state_;
  const UnifyOptions& options_;
  std::vector<Binding>* out_;
  std::vector<const Literal*> positives_;
  std::vector<const Literal*> negatives_;
  std::vector<bool> done_;
};

void SortUnique(std::vector<Binding>* bindings) {
  std::sort(bindings->begin(), bindings->end(),
            [](const Binding& a, const Binding& b) { return CompareBindings(a, b) < 0; });
  bindings->erase(
      std::unique(bindings->begin(), bindings->end(),
                  [](const Binding& a, const Binding& b) { return CompareBindings(a, b) == 0; }),
      bindings->end());
}

}  // namespace

int CompareBindings(const Binding& a, const Binding& b) {
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  auto ia = a.begin();
  auto ib = b.begin();
  for (; ia != a.end(); ++ia, ++ib) {
    if (const int c = ia->first.compare(ib->first); c != 0) return c < 0 ? -1 : 1;
    if (const int c = CompareTerms(ia->second, ib->second); c != 0) return c;
  }
  return 0;
}

std::vector<Binding> Unify(const Conjunction& conjunction, const SymbolicState& state,
                           const Binding& initial, const UnifyOptions& options) {
  std::vector<Binding> out;
  ConjunctionSolver solver(state, conjunction, options, &out);
  Binding binding = initial;
  size_t positives = 0;
  for (const auto& lit : conjunction) positives += lit.negated ? 0 : 1;
  solver.Solve(&binding, positives);
  SortUnique(&out);
  return out;
}

std::vector<Binding> Unify(const Condition& condition, const SymbolicState& state,
                           const UnifyOptions& options) {
  std::vector<Binding> out;
  for (const auto& d : condition.disjuncts()) {
    if (out.size() >= options.max_bindings) break;
    UnifyOptions rest = options;
    rest.max_bindings = options.max_bindings - out.size();
    auto part = Unify(d, state, Binding{}, rest);
    out.insert(out.end(), part.begin(), part.end());
  }
  SortUnique(&out);
  return out;
}

bool Holds(const Condition& condition, const SymbolicState& state) {
  UnifyOptions first;
  first.max_bindings = 1;
  return !Unify(condition, state, first).empty();
}

}  // namespace rpd::language
