#include "framework/language/literal_index.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string_view>

#include "framework/core/error.h"

namespace rpd::language {

namespace {

uint64_t Mix(uint64_t x) {
  // splitmix64's finalizer
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

uint64_t HashText(const std::string& s) { return std::hash<std::string_view>{}(s); }

// two numbers that match (|a - b| <= 1e-9 max(1, |a|, |b|)) are at most 1e-9 apart on this
// scale: its slope is 1 / (1 + |x|)
double LogScale(double x) { return std::copysign(std::log1p(std::abs(x)), x); }

// floor(v / cell), clamped; any monotone function of v would do (queries and insertions use the
// same one)
int64_t CellOf(double v, double cell) {
  const double q = std::clamp(v / cell, -1e15, 1e15);
  const int64_t i = static_cast<int64_t>(q);
  return q < static_cast<double>(i) ? i - 1 : i;
}

// half-widths of the match windows, with slack for the rounding of the tests and of the scale
constexpr double kCoordinateMargin = kPositionTolerance * 1.001;
constexpr double kNumberMargin = 1e-8;

}  // namespace

AtomIndex::AtomIndex(size_t expected) {
  if (expected == 0) return;  // allocated on the first insertion
  size_t n = 16;
  while (n < 2 * expected) n *= 2;
  slots_.resize(n);
  mask_ = n - 1;
}

AtomIndex::Key AtomIndex::KeyOf(const Atom& atom) {
  Key k;
  uint64_t h = Mix(HashText(atom.predicate) + 0x9e3779b97f4a7c15ULL * (atom.args.size() + 1));
  auto value = [&](double v, double cell, double margin) {
    if (!std::isfinite(v)) {
      k.finite = false;
      return;
    }
    if (k.values == kMaxKeyedValues) return;
    k.value[k.values] = v;
    k.cell[k.values] = cell;
    k.margin[k.values] = margin;
    ++k.values;
  };
  auto coordinates = [&](const Eigen::Vector3d& p) {
    for (int i = 0; i < 3; ++i) {
      value(p[i], kCoordinateCell, kCoordinateMargin + std::abs(p[i]) * 1e-12);
    }
  };
  for (const Term& t : atom.args) {
    h = Mix(h + static_cast<uint64_t>(t.kind()) + 1);
    switch (t.kind()) {
      case Term::Kind::kSymbol:
      case Term::Kind::kVariable:
        h = Mix(h ^ HashText(t.name()));
        break;
      case Term::Kind::kNumber:
        value(LogScale(t.number()), kNumberCell, kNumberMargin);
        break;
      case Term::Kind::kPosition:
        coordinates(t.position());
        break;
      case Term::Kind::kFrame:
        coordinates(t.position());
        h = Mix(h ^ (t.frame().q_WT.has_value() ? 2u : 1u));
        break;
    }
  }
  k.discrete = h;
  return k;
}

uint64_t AtomIndex::CellHash(uint64_t discrete, const int64_t* cells, int n) {
  uint64_t h = discrete;
  for (int i = 0; i < n; ++i)
    h = Mix(h ^ (static_cast<uint64_t>(cells[i]) + 0x632be59bd9b4e019ULL));
  return h;
}

AtomIndex::Query::Query(const AtomIndex& index, const Atom& atom)
    : index_(index), key_(KeyOf(atom)) {
  for (int i = 0; i < key_.values; ++i) {
    low_[i] = CellOf(key_.value[i] - key_.margin[i], key_.cell[i]);
    high_[i] = CellOf(key_.value[i] + key_.margin[i], key_.cell[i]);
  }
}

void AtomIndex::Grow() {
  std::vector<Entry> old = std::move(slots_);
  slots_.assign(old.empty() ? 16 : old.size() * 2, Entry{});
  mask_ = slots_.size() - 1;
  for (const Entry& e : old) {
    if (!e.atom) continue;
    size_t s = e.hash & mask_;
    while (slots_[s].atom) s = (s + 1) & mask_;
    slots_[s] = e;
  }
}

void AtomIndex::Insert(const Atom* atom, uint32_t id) { InsertWithKey(KeyOf(*atom), atom, id); }

void AtomIndex::InsertWithKey(const Key& k, const Atom* atom, uint32_t id) {
  if (!k.finite) {
    unkeyed_.push_back(Entry{0, atom, id});
    return;
  }
  if (2 * (size_ + 1) > slots_.size()) Grow();
  int64_t cells[kMaxKeyedValues];
  for (int i = 0; i < k.values; ++i) cells[i] = CellOf(k.value[i], k.cell[i]);
  const uint64_t hash = CellHash(k.discrete, cells, k.values);
  size_t s = hash & mask_;
  while (slots_[s].atom) s = (s + 1) & mask_;
  slots_[s] = Entry{hash, atom, id};
  ++size_;
}

uint64_t AtomIndex::HashOf(const Atom& atom) {
  const Key k = KeyOf(atom);
  int64_t cells[kMaxKeyedValues];
  for (int i = 0; i < k.values; ++i) cells[i] = CellOf(k.value[i], k.cell[i]);
  return CellHash(k.discrete, cells, k.values);
}

uint32_t AtomIndex::FirstMatch(const Atom& query) const {
  uint32_t first = kNone;
  ForEachMatch(query, [&](uint32_t id) { first = std::min(first, id); });
  return first;
}

uint32_t AtomIndex::FirstMatchOrInsert(const Atom* atom, uint32_t id) {
  uint32_t first = kNone;
  const Query q(*this, *atom);
  q.Run([&](const Entry& e) {
    if (e.id < first && AtomsMatch(*e.atom, *atom)) first = e.id;
  });
  if (first == kNone) InsertWithKey(q.key(), atom, id);
  return first;
}

SpaceGrid::SpaceGrid(double cell) : cell_(cell), gridded_(std::isfinite(cell) && cell > 0) {}

int64_t SpaceGrid::CellOf(double v) const { return language::CellOf(v, cell_); }

uint64_t SpaceGrid::Key(int64_t x, int64_t y, int64_t z) {
  return Mix(Mix(Mix(static_cast<uint64_t>(x)) ^ static_cast<uint64_t>(y)) ^
             static_cast<uint64_t>(z));
}

void SpaceGrid::Insert(const Eigen::Vector3d& p, uint32_t id) {
  if (!p.allFinite()) {
    unplaced_.push_back(id);
    return;
  }
  if (!gridded_) {
    cells_[0].push_back(id);
    return;
  }
  cells_[Key(CellOf(p.x()), CellOf(p.y()), CellOf(p.z()))].push_back(id);
}

IndexedConjunction::IndexedConjunction(const Condition& condition, double space_reach)
    : spaces_(space_reach) {
  RPD_DEMAND(condition.size() <= 1, "IndexedConjunction holds one conjunction");
  if (condition.is_false()) {
    false_ = true;
    return;
  }
  const Conjunction& c = condition.disjuncts()[0];
  blocks_.emplace_back(0, c.size());
  for (const auto& l : c) Push(l);
}

void IndexedConjunction::Push(const Literal& literal) {
  items_.push_back(literal);
  const uint32_t id = static_cast<uint32_t>(items_.size() - 1);
  alive_.push_back(1);
  seen_.push_back(0);
  index_.Insert(&items_.back().atom, id);
  if (!literal.negated && IsSpaceAtom(literal.atom)) {
    spaces_.Insert(literal.atom.args[1].position(), id);
  }
  ++alive_count_;
}

template <class Fn>
void IndexedConjunction::ForEachSatisfied(const Conjunction& post, const MatchOptions& options,
                                          Fn&& fn) const {
  // LiteralSatisfies(e, x): the same polarity and matching atoms, or two positive space atoms
  // whose regions overlap
  for (const auto& e : post) {
    index_.ForEachMatch(e.atom, [&](uint32_t id) {
      if (alive_[id] && items_[id].negated == e.negated) fn(id);
    });
    if (e.negated || !options.space_overlap || !IsSpaceAtom(e.atom)) continue;
    const Eigen::Vector3d& p = e.atom.args[1].position();
    spaces_.ForEachNear(p, options.space_reach, [&](uint32_t id) {
      if (!alive_[id]) return;
      const Atom& x = items_[id].atom;
      if (options.space_overlap(e.atom.args[0].name(), p, x.args[0].name(), x.args[1].position())) {
        fn(id);
      }
    });
  }
}

bool IndexedConjunction::Meets(const Conjunction& post, const MatchOptions& options) const {
  if (false_) return false;
  bool met = false;
  ForEachSatisfied(post, options, [&](uint32_t) { met = true; });
  return met;
}

size_t IndexedConjunction::Subtract(const Conjunction& post, const MatchOptions& options) {
  if (false_) return 0;
  size_t removed = 0;
  ForEachSatisfied(post, options, [&](uint32_t id) {
    if (alive_[id]) {
      alive_[id] = 0;
      --alive_count_;
      ++removed;
    }
  });
  return removed;
}

void IndexedConjunction::ConjoinFront(const Condition& pre) {
  RPD_DEMAND(pre.size() <= 1, "ConjoinFront takes one conjunction");
  if (false_) return;
  if (pre.is_false()) {
    false_ = true;
    return;
  }
  // Conjoin(pre, this): pre's literals, then ours that match none of them; one of ours whose
  // first matching literal of pre has the other polarity makes the conjunction false
  const Conjunction& p = pre.disjuncts()[0];
  ++round_;
  std::vector<std::pair<uint32_t, uint32_t>> first;  // (ours, first literal of pre matching it)
  for (size_t j = 0; j < p.size(); ++j) {
    index_.ForEachMatch(p[j].atom, [&](uint32_t id) {
      if (!alive_[id] || seen_[id] == round_) return;
      seen_[id] = round_;
      first.emplace_back(id, static_cast<uint32_t>(j));
    });
  }
  for (const auto& [id, j] : first) {
    if (items_[id].negated != p[j].negated) {
      false_ = true;
      return;
    }
  }
  for (const auto& [id, j] : first) {
    alive_[id] = 0;
    --alive_count_;
  }
  const size_t begin = items_.size();
  for (const auto& l : p) Push(l);
  blocks_.emplace_back(begin, items_.size());
}

Condition IndexedConjunction::ToCondition() const {
  if (false_) return Condition::False();
  Conjunction out;
  out.reserve(alive_count_);
  for (size_t b = blocks_.size(); b-- > 0;) {
    for (size_t i = blocks_[b].first; i < blocks_[b].second; ++i) {
      if (alive_[i]) out.push_back(items_[i]);
    }
  }
  // in normal form already: FromConjunction would keep every literal in this order
  return Condition::FromConjunction(std::move(out));
}

}  // namespace rpd::language
