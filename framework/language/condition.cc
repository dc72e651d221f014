#include "framework/language/condition.h"

#include <algorithm>
#include <numeric>
#include <unordered_map>

#include <fmt/format.h>

#include "framework/core/error.h"
#include "framework/language/literal_index.h"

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

namespace {

// Below these sizes the pairwise comparisons are cheaper than hashing.
constexpr size_t kPairwiseLiterals = 12;   // a conjunction normalized by comparing all pairs
constexpr size_t kPairwiseSet = 8;         // membership in a conjunction of this size: a scan
constexpr size_t kPairwiseDisjuncts = 32;  // absorption among this many disjuncts: every pair
constexpr size_t kPairwisePost = 8;        // a postcondition of this size is scanned

// the first literal of `kept` whose atom matches `atom`, or kept.size()
size_t FirstAtomMatch(const Conjunction& kept, size_t n, const Atom& atom) {
  for (size_t i = 0; i < n; ++i) {
    if (AtomsMatch(kept[i].atom, atom)) return i;
  }
  return n;
}

// membership of literals (LiteralsMatch) in one conjunction: a scan while it is small, else an
// index built on the first query
class LiteralSet {
 public:
  explicit LiteralSet(const Conjunction& c) : c_(c) {}
  bool Contains(const Literal& l) {
    if (c_.size() <= kPairwiseSet) {
      for (const auto& x : c_) {
        if (LiteralsMatch(x, l)) return true;
      }
      return false;
    }
    if (!built_) {
      index_ = AtomIndex(c_.size());
      for (size_t i = 0; i < c_.size(); ++i) index_.Insert(&c_[i].atom, static_cast<uint32_t>(i));
      built_ = true;
    }
    return index_.AnyMatch(l.atom, [&](uint32_t id) { return c_[id].negated == l.negated; });
  }
  const Conjunction& literals() const { return c_; }

 private:
  const Conjunction& c_;
  AtomIndex index_{0};
  bool built_ = false;
};

// every literal of `small` matches a literal of `big`
bool IsSubset(const Conjunction& small, LiteralSet& big) {
  if (small.size() > big.literals().size()) return false;
  for (const auto& s : small) {
    if (!big.Contains(s)) return false;
  }
  return true;
}

uint64_t LiteralHash(const Literal& l) {
  return AtomIndex::HashOf(l.atom) ^ (l.negated ? 0x5851f42d4c957f2dULL : 0);
}

// Absorption over disjuncts that are each in normal form: a disjunct that holds every literal of
// another is removed (of equal ones the first stays). Disjuncts are visited by size (stable), so
// one can only be absorbed by one already kept; the survivors keep their input order. Among many
// disjuncts each kept one is indexed by its rarest literal (fewest occurrences over all
// disjuncts): a disjunct that absorbs a candidate has that literal matched in the candidate, so
// looking up the candidate's literals finds every kept disjunct that may absorb it.
std::vector<Conjunction> Absorb(std::vector<Conjunction> ds) {
  const size_t n = ds.size();
  if (n <= 1) return ds;
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return ds[a].size() < ds[b].size(); });
  std::vector<char> keep(n, 0);
  if (ds[order[0]].empty()) {
    // the empty disjunct (true) absorbs every other one
    keep[order[0]] = 1;
  } else if (n <= kPairwiseDisjuncts) {
    std::vector<size_t> kept;
    for (size_t idx : order) {
      LiteralSet big(ds[idx]);
      bool absorbed = false;
      for (size_t k : kept) {
        if (IsSubset(ds[k], big)) {
          absorbed = true;
          break;
        }
      }
      if (!absorbed) {
        keep[idx] = 1;
        kept.push_back(idx);
      }
    }
  } else {
    size_t total = 0;
    for (const auto& d : ds) total += d.size();
    std::vector<uint64_t> hashes;
    hashes.reserve(total);
    std::vector<size_t> offset(n + 1, 0);
    std::unordered_map<uint64_t, uint32_t> frequency;
    frequency.reserve(total);
    for (size_t i = 0; i < n; ++i) {
      offset[i] = hashes.size();
      for (const auto& l : ds[i]) {
        hashes.push_back(LiteralHash(l));
        ++frequency[hashes.back()];
      }
    }
    offset[n] = hashes.size();
    std::vector<size_t> kept;                // kept disjuncts (indices into ds)
    std::vector<const Literal*> designated;  // per kept disjunct, its indexed literal
    std::vector<size_t> visited;             // per kept disjunct, the last candidate tested
    AtomIndex index(n);
    for (size_t idx : order) {
      LiteralSet big(ds[idx]);
      bool absorbed = false;
      for (const auto& l : ds[idx]) {
        index.ForEachMatch(l.atom, [&](uint32_t slot) {
          if (absorbed || designated[slot]->negated != l.negated || visited[slot] == idx) return;
          visited[slot] = idx;
          if (IsSubset(ds[kept[slot]], big)) absorbed = true;
        });
        if (absorbed) break;
      }
      if (absorbed) continue;
      keep[idx] = 1;
      size_t rarest = 0;
      for (size_t j = 1; j < ds[idx].size(); ++j) {
        if (frequency[hashes[offset[idx] + j]] < frequency[hashes[offset[idx] + rarest]]) {
          rarest = j;
        }
      }
      const uint32_t slot = static_cast<uint32_t>(kept.size());
      kept.push_back(idx);
      designated.push_back(&ds[idx][rarest]);
      visited.push_back(n);
      index.Insert(&ds[idx][rarest].atom, slot);
    }
  }
  std::vector<Conjunction> out;
  for (size_t i = 0; i < n; ++i) {
    if (keep[i]) out.push_back(std::move(ds[i]));
  }
  return out;
}

// a (in normal form) followed by b (in normal form) in normal form: b's literals that match an
// earlier literal of a are dropped; false when that literal of a has the other polarity.
// `index_a`, when not null, indexes a's atoms by position.
bool AppendNormal(const Conjunction& a, const AtomIndex* index_a, const Conjunction& b,
                  Conjunction* out) {
  for (const auto& x : b) {
    size_t first;
    if (index_a) {
      const uint32_t f = index_a->FirstMatch(x.atom);
      first = f == AtomIndex::kNone ? a.size() : f;
    } else {
      first = FirstAtomMatch(a, a.size(), x.atom);
    }
    if (first < a.size()) {
      if (a[first].negated != x.negated) return false;
      continue;
    }
    out->push_back(x);
  }
  return true;
}

bool UseIndex(size_t a, size_t b) { return a > 2 && a * b > 64; }

AtomIndex IndexOf(const Conjunction& c) {
  AtomIndex index(c.size());
  for (size_t i = 0; i < c.size(); ++i) index.Insert(&c[i].atom, static_cast<uint32_t>(i));
  return index;
}

}  // namespace

bool NormalizeConjunction(Conjunction* conjunction) {
  Conjunction& c = *conjunction;
  const size_t n = c.size();
  size_t w = 0;  // literals [0, w) are kept; compacted in place
  if (n <= kPairwiseLiterals) {
    for (size_t r = 0; r < n; ++r) {
      const size_t first = FirstAtomMatch(c, w, c[r].atom);
      if (first < w) {
        if (c[first].negated != c[r].negated) return false;  // A and not A
        continue;
      }
      if (w != r) c[w] = std::move(c[r]);
      ++w;
    }
  } else {
    AtomIndex index(n);
    for (size_t r = 0; r < n; ++r) {
      // moved to the next free place first (a duplicate there is overwritten or cut off), so
      // that the index can point at it when it is kept
      if (w != r) c[w] = std::move(c[r]);
      const uint32_t first = index.FirstMatchOrInsert(&c[w].atom, static_cast<uint32_t>(w));
      if (first != AtomIndex::kNone) {
        if (c[first].negated != c[w].negated) return false;  // A and not A
        continue;
      }
      ++w;
    }
  }
  c.resize(w);
  return true;
}

namespace {

int CompareConjunctions(const Conjunction& a, const Conjunction& b) {
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    if (const int c = CompareLiterals(a[i], b[i]); c != 0) return c;
  }
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  return 0;
}

}  // namespace

namespace internal {
// builds conditions from disjuncts already in normal form (only absorption is left to do)
struct ConditionAccess {
  static Condition FromNormalDisjuncts(std::vector<Conjunction> disjuncts) {
    Condition c;
    c.disjuncts_ = Absorb(std::move(disjuncts));
    return c;
  }
  // disjuncts that are already a normalized condition's (a subset of them, in order)
  static Condition FromNormalCondition(std::vector<Conjunction> disjuncts) {
    Condition c;
    c.disjuncts_ = std::move(disjuncts);
    return c;
  }
  static std::vector<Conjunction> Take(Condition& c) { return std::move(c).TakeDisjuncts(); }
};
}  // namespace internal

using internal::ConditionAccess;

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
  disjuncts_ = Absorb(std::move(consistent));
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
    LiteralSet sa(da);
    bool found = false;
    for (size_t j = 0; j < b.size(); ++j) {
      const auto& db = b.disjuncts()[j];
      if (used[j] || da.size() != db.size()) continue;
      LiteralSet sb(db);
      if (IsSubset(da, sb) && IsSubset(db, sa)) {
        used[j] = true;
        found = true;
        break;
      }
    }
    if (!found) return false;
  }
  return true;
}

namespace {
void CheckConjoinSize(const Condition& a, const Condition& b) {
  if (a.size() * b.size() > kMaxDisjuncts) {
    throw rpd::DataError(fmt::format(
        "condition too large: conjoining {} and {} disjuncts exceeds the limit of {} disjuncts",
        a.size(), b.size(), kMaxDisjuncts));
  }
}
void CheckDisjoinSize(const Condition& a, const Condition& b) {
  if (a.size() + b.size() > kMaxDisjuncts) {
    throw rpd::DataError(fmt::format(
        "condition too large: disjoining {} and {} disjuncts exceeds the limit of {} disjuncts",
        a.size(), b.size(), kMaxDisjuncts));
  }
}
}  // namespace

Condition Conjoin(const Condition& a, const Condition& b) {
  CheckConjoinSize(a, b);
  std::vector<Conjunction> out;
  out.reserve(a.size() * b.size());
  for (const auto& da : a.disjuncts()) {
    size_t longest = 0;
    for (const auto& db : b.disjuncts()) longest = std::max(longest, db.size());
    const bool indexed = UseIndex(da.size(), longest);
    const AtomIndex index = indexed ? IndexOf(da) : AtomIndex(0);
    for (const auto& db : b.disjuncts()) {
      Conjunction c;
      c.reserve(da.size() + db.size());
      c.insert(c.end(), da.begin(), da.end());
      if (AppendNormal(da, indexed ? &index : nullptr, db, &c)) out.push_back(std::move(c));
    }
  }
  return ConditionAccess::FromNormalDisjuncts(std::move(out));
}

Condition Conjoin(Condition&& a, Condition&& b) {
  if (a.size() != 1 || b.size() != 1) return Conjoin(static_cast<const Condition&>(a), b);
  // one disjunct each: a's literals move into the result, b's that a lacks follow
  std::vector<Conjunction> da = ConditionAccess::Take(a);
  std::vector<Conjunction> db = ConditionAccess::Take(b);
  Conjunction& first = da[0];
  Conjunction& second = db[0];
  first.reserve(first.size() + second.size());  // before the index: its pointers stay valid
  const size_t n = first.size();
  const bool indexed = UseIndex(n, second.size());
  const AtomIndex index = indexed ? IndexOf(first) : AtomIndex(0);
  for (auto& x : second) {
    size_t match;
    if (indexed) {
      const uint32_t f = index.FirstMatch(x.atom);
      match = f == AtomIndex::kNone ? n : f;
    } else {
      match = FirstAtomMatch(first, n, x.atom);
    }
    if (match < n) {
      if (first[match].negated != x.negated) return Condition::False();
      continue;
    }
    first.push_back(std::move(x));
  }
  return ConditionAccess::FromNormalCondition(std::move(da));
}

Condition Disjoin(const Condition& a, const Condition& b) {
  CheckDisjoinSize(a, b);
  std::vector<Conjunction> out = a.disjuncts();
  out.insert(out.end(), b.disjuncts().begin(), b.disjuncts().end());
  return ConditionAccess::FromNormalDisjuncts(std::move(out));
}

Condition Disjoin(Condition&& a, Condition&& b) {
  CheckDisjoinSize(a, b);
  std::vector<Conjunction> out = ConditionAccess::Take(a);
  std::vector<Conjunction> more = ConditionAccess::Take(b);
  out.insert(out.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  return ConditionAccess::FromNormalDisjuncts(std::move(out));
}

Condition Negate(const Condition& a) {
  // ¬(D1 ∨ ... ∨ Dn) = ¬D1 ∧ ... ∧ ¬Dn, each ¬Di a disjunction of negated literals
  Condition result = Condition::True();
  for (const auto& d : a.disjuncts()) {
    std::vector<Conjunction> negated;
    negated.reserve(d.size());
    for (const auto& lit : d) negated.push_back(Conjunction{lit.Negated()});
    result = Conjoin(std::move(result), Condition::FromDisjuncts(std::move(negated)));
    if (result.is_false()) break;
  }
  return result;
}

bool IsSpaceAtom(const Atom& atom) {
  return atom.predicate == "space" && atom.args.size() == 2 &&
         (atom.args[0].kind() == Term::Kind::kSymbol ||
          atom.args[0].kind() == Term::Kind::kVariable) &&
         atom.args[1].kind() == Term::Kind::kPosition;
}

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

// what a postcondition satisfies or contradicts: a scan of a small one, an index of a large one
class PostMatcher {
 public:
  PostMatcher(const Conjunction& post, const MatchOptions& options)
      : post_(post), options_(options), indexed_(post.size() > kPairwisePost) {
    if (!indexed_) return;
    index_ = IndexOf(post);
    if (options_.space_overlap) {
      for (const auto& e : post) {
        if (!e.negated && IsSpaceAtom(e.atom)) spaces_.push_back(&e);
      }
    }
  }

  // some literal of post satisfies `required` (LiteralSatisfies)
  bool Satisfies(const Literal& required) const {
    if (!indexed_) {
      for (const auto& e : post_) {
        if (LiteralSatisfies(e, required, options_)) return true;
      }
      return false;
    }
    if (index_.AnyMatch(required.atom,
                        [&](uint32_t id) { return post_[id].negated == required.negated; })) {
      return true;
    }
    if (spaces_.empty() || required.negated || !IsSpaceAtom(required.atom)) return false;
    for (const Literal* e : spaces_) {
      if (options_.space_overlap(e->atom.args[0].name(), e->atom.args[1].position(),
                                 required.atom.args[0].name(), required.atom.args[1].position())) {
        return true;
      }
    }
    return false;
  }

  // some literal of post has a matching atom and the other polarity
  bool Contradicts(const Literal& l) const {
    if (!indexed_) {
      for (const auto& e : post_) {
        if (e.negated != l.negated && AtomsMatch(e.atom, l.atom)) return true;
      }
      return false;
    }
    return index_.AnyMatch(l.atom, [&](uint32_t id) { return post_[id].negated != l.negated; });
  }

 private:
  const Conjunction& post_;
  const MatchOptions& options_;
  bool indexed_;
  AtomIndex index_{0};
  std::vector<const Literal*> spaces_;  // positive space atoms (for the overlap test)
};

}  // namespace

Condition Subtract(const Condition& condition, const Conjunction& post,
                   const MatchOptions& options) {
  const PostMatcher matcher(post, options);
  std::vector<Conjunction> out;
  out.reserve(condition.size());
  for (const auto& d : condition.disjuncts()) {
    Conjunction kept;
    kept.reserve(d.size());
    for (const auto& lit : d) {
      if (!matcher.Satisfies(lit)) kept.push_back(lit);
    }
    out.push_back(std::move(kept));
  }
  // a subset of a disjunct in normal form is in normal form: only absorption is left
  return ConditionAccess::FromNormalDisjuncts(std::move(out));
}

Condition Subtract(Condition&& condition, const Conjunction& post, const MatchOptions& options) {
  const PostMatcher matcher(post, options);
  std::vector<Conjunction> out = ConditionAccess::Take(condition);
  for (auto& d : out) {
    d.erase(std::remove_if(d.begin(), d.end(),
                           [&](const Literal& lit) { return matcher.Satisfies(lit); }),
            d.end());
  }
  return ConditionAccess::FromNormalDisjuncts(std::move(out));
}

Conjunction MetLiterals(const Conjunction& post, const Condition& condition,
                        const MatchOptions& options) {
  const PostMatcher matcher(post, options);
  size_t total = 0;
  for (const auto& d : condition.disjuncts()) total += d.size();
  Conjunction met;
  met.reserve(total);  // the index below points into it
  AtomIndex seen(0);
  bool indexed = false;
  for (const auto& d : condition.disjuncts()) {
    for (const auto& lit : d) {
      if (!matcher.Satisfies(lit)) continue;
      bool found = false;
      if (!indexed && met.size() < kPairwiseSet) {
        for (const auto& m : met) found = found || LiteralsMatch(m, lit);
      } else {
        if (!indexed) {
          seen = IndexOf(met);
          indexed = true;
        }
        found =
            seen.AnyMatch(lit.atom, [&](uint32_t id) { return met[id].negated == lit.negated; });
      }
      if (found) continue;
      met.push_back(lit);
      if (indexed) seen.Insert(&met.back().atom, static_cast<uint32_t>(met.size() - 1));
    }
  }
  return met;
}

bool Meets(const Conjunction& post, const Condition& condition, const MatchOptions& options) {
  const PostMatcher matcher(post, options);
  for (const auto& d : condition.disjuncts()) {
    for (const auto& lit : d) {
      if (matcher.Satisfies(lit)) return true;
    }
  }
  return false;
}

Condition DropContradicted(const Condition& condition, const Conjunction& post) {
  const MatchOptions exact;
  const PostMatcher matcher(post, exact);
  std::vector<Conjunction> out;
  for (const auto& d : condition.disjuncts()) {
    const bool contradicted =
        std::any_of(d.begin(), d.end(), [&](const Literal& l) { return matcher.Contradicts(l); });
    if (!contradicted) out.push_back(d);
  }
  // some of a normalized condition's disjuncts, in order: still in normal form
  return ConditionAccess::FromNormalCondition(std::move(out));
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
  return ConditionAccess::FromNormalDisjuncts(std::move(out));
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
